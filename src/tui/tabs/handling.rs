//! The Handling tab: the yaw moment diagram of the setup with its axles'
//! .tir tyres (lines of constant steer and of constant body slip in the
//! (a_y, N) plane, broken where points did not converge; maximum a_y and
//! trim marked; the baseline's diagram behind it), the derived values, and
//! the steady-state load table at a chosen lateral acceleration. Up/down
//! pick a parameter, +/- change it. Computed on the worker.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::Span;
use ratatui::widgets::{Axis, Block, Borders, Chart, Dataset, GraphType, Paragraph, Row, Table};

use super::Tab;
use super::plot::{ParamRow, render_params};
use crate::handling::{HandlingCar, LoadState, YmdMode, YmdRequest, YmdSummary, yaw_moment_diagram};
use crate::kinematics::Resolved;
use crate::setup::SetupOrigin;
use crate::tui::action::Action;
use crate::tui::app::Model;
use crate::tui::worker::JobKey;
use crate::units::STANDARD_GRAVITY;

const TITLE: &str = "Handling";

/// A diagram ready to draw.
#[derive(Debug, Clone)]
pub struct Diagram {
    /// Polylines (a_y [g], N [N m]) of constant steer, then of constant slip.
    pub delta_lines: Vec<Vec<(f64, f64)>>,
    pub beta_lines: Vec<Vec<(f64, f64)>>,
    pub summary: YmdSummary,
    /// Steady-state loads at the tab's lateral acceleration.
    pub loads: LoadState,
}

/// The job's output: the setup's diagram and the baseline's.
pub type DiagramPair = (Result<Diagram, String>, Option<Result<Diagram, String>>);

/// Tab parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Params {
    /// Speed [m/s].
    speed: f64,
    /// Lateral acceleration of the load table [g].
    ay_g: f64,
    selected: usize,
}

/// The diagram of `setup` at `speed` [m/s] over beta -8..8 deg and delta
/// -12..12 deg (17 x 25, the benchmarked grid), and loads at `ay` [m/s^2].
pub fn compute(setup: &Resolved, origin: &SetupOrigin, speed: f64, ay: f64) -> Result<Diagram, String> {
    let car = HandlingCar::from_setup(setup, origin).map_err(|e| e.to_string())?;
    let deg = std::f64::consts::PI / 180.0;
    let betas = (-8..=8).map(|b| b as f64 * deg).collect();
    let deltas = (-12..=12).map(|d| d as f64 * deg).collect();
    let ymd = yaw_moment_diagram(&car, &YmdRequest::new(YmdMode::ConstantSpeed { speed }, betas, deltas))
        .map_err(|e| e.to_string())?;
    let to_g = |lines: Vec<crate::handling::ymd::DiagramLine>| -> Vec<Vec<(f64, f64)>> {
        lines
            .iter()
            .flat_map(|l| l.segments())
            .map(|seg| seg.into_iter().map(|(a, n)| (a / STANDARD_GRAVITY, n)).collect())
            .collect()
    };
    Ok(Diagram {
        delta_lines: to_g(ymd.lines_constant_delta()),
        beta_lines: to_g(ymd.lines_constant_beta()),
        summary: ymd.summary.clone(),
        loads: car.load_state(ay, 0.0, speed),
    })
}

/// The Handling tab.
#[derive(Debug)]
pub struct HandlingTab {
    params: Params,
}

impl Default for HandlingTab {
    fn default() -> Self {
        HandlingTab { params: Params { speed: 15.0, ay_g: 1.0, selected: 0 } }
    }
}

impl HandlingTab {
    fn submit(&self, model: &mut Model) {
        let (setup, origin) = (model.resolved.clone(), model.origin());
        let baseline = model.baseline.as_ref().and_then(|b| b.resolved.clone());
        let (speed, ay) = (self.params.speed, self.params.ay_g * STANDARD_GRAVITY);
        model.worker.submit(
            JobKey { tab: TITLE, revision: model.revision },
            Box::new(move || {
                let pair: DiagramPair = (
                    setup.and_then(|s| compute(&s, &origin, speed, ay)),
                    baseline.map(|b| compute(&b, &origin, speed, ay)),
                );
                Box::new(pair)
            }),
        );
    }
}

fn opt(v: Option<f64>, scale: f64, digits: usize) -> String {
    v.map_or("-".into(), |v| format!("{:.*}", digits, v * scale))
}

impl Tab for HandlingTab {
    fn title(&self) -> &'static str {
        TITLE
    }

    fn update(&mut self, model: &mut Model, action: &Action) {
        let p = &mut self.params;
        match action {
            Action::Up | Action::Down => p.selected = 1 - p.selected,
            Action::NudgeUp | Action::NudgeDown => {
                let dir = if *action == Action::NudgeUp { 1.0 } else { -1.0 };
                if p.selected == 0 {
                    p.speed = (p.speed + 5.0 * dir).clamp(5.0, 80.0);
                } else {
                    p.ay_g = (p.ay_g + 0.25 * dir).clamp(0.0, 4.0);
                }
                self.submit(model);
            }
            _ => {}
        }
    }

    fn setup_changed(&mut self, model: &mut Model) {
        self.submit(model);
    }

    fn render(&self, model: &Model, frame: &mut Frame, area: Rect) {
        let Some((_, (now, base))) = model.worker.result::<DiagramPair>(TITLE) else {
            frame.render_widget(Paragraph::new("computing the yaw moment diagram..."), area);
            return;
        };
        let now = match now {
            Ok(d) => d,
            Err(e) => {
                frame.render_widget(Paragraph::new(format!("The diagram cannot be computed: {e}")), area);
                return;
            }
        };
        let base = base.as_ref().and_then(|b| b.as_ref().ok());
        let [left, right] = Layout::horizontal([Constraint::Percentage(60), Constraint::Percentage(40)]).areas(area);

        let mut datasets = Vec::new();
        let all_lines = |d: &Diagram| d.delta_lines.iter().chain(&d.beta_lines).cloned().collect::<Vec<_>>();
        let base_lines = base.map(all_lines).unwrap_or_default();
        for line in &base_lines {
            datasets.push(
                Dataset::default()
                    .marker(Marker::Braille)
                    .graph_type(GraphType::Line)
                    .style(Style::new().fg(Color::DarkGray))
                    .data(line),
            );
        }
        for line in &now.delta_lines {
            datasets.push(
                Dataset::default()
                    .marker(Marker::Braille)
                    .graph_type(GraphType::Line)
                    .style(Style::new().fg(Color::Cyan))
                    .data(line),
            );
        }
        for line in &now.beta_lines {
            datasets.push(
                Dataset::default()
                    .marker(Marker::Braille)
                    .graph_type(GraphType::Line)
                    .style(Style::new().fg(Color::Yellow))
                    .data(line),
            );
        }
        let key: Vec<(f64, f64)> = [now.summary.max_ay_point.as_ref(), now.summary.trim_point.as_ref()]
            .into_iter()
            .flatten()
            .map(|p| (p.ay / STANDARD_GRAVITY, p.n))
            .collect();
        datasets.push(
            Dataset::default()
                .marker(Marker::Block)
                .graph_type(GraphType::Scatter)
                .style(Style::new().fg(Color::Red))
                .data(&key),
        );
        let points =
            all_lines(now).into_iter().flatten().chain(base_lines.iter().flatten().copied()).collect::<Vec<_>>();
        let (amin, amax, nmin, nmax) = points.iter().fold((0.0f64, 0.0f64, 0.0f64, 0.0f64), |(a, b, c, d), (x, y)| {
            (a.min(*x), b.max(*x), c.min(*y), d.max(*y))
        });
        let chart = Chart::new(datasets)
            .block(Block::new().borders(Borders::ALL).title(
                " yaw moment N [N m] vs a_y [g]: cyan constant steer, yellow constant slip, red max a_y / trim ",
            ))
            .x_axis(
                Axis::default()
                    .bounds([amin, amax.max(amin + 0.1)])
                    .labels(vec![Span::raw(format!("{amin:.2}")), Span::raw(format!("{amax:.2}"))]),
            )
            .y_axis(
                Axis::default()
                    .bounds([nmin, nmax.max(nmin + 1.0)])
                    .labels(vec![Span::raw(format!("{nmin:.0}")), Span::raw(format!("{nmax:.0}"))]),
            );
        frame.render_widget(chart, left);

        let [params_area, summary_area, loads_area] =
            Layout::vertical([Constraint::Length(4), Constraint::Length(11), Constraint::Min(6)]).areas(right);
        let rows = [
            ("speed", format!("{:.0} m/s ({:.0} km/h)", self.params.speed, self.params.speed * 3.6)),
            ("loads at", format!("{:.2} g", self.params.ay_g)),
        ];
        let rows: Vec<ParamRow> = rows.iter().map(|(n, v)| ParamRow::new(*n, v.clone())).collect();
        render_params(frame, params_area, "YMD", &rows, self.params.selected);

        let s = &now.summary;
        let b = base.map(|b| &b.summary);
        let g = 1.0 / STANDARD_GRAVITY;
        // Yaw-moment derivatives in N m/deg, as in the `ymd` table and the sheet.
        let per_deg = 1.0 / crate::units::DEG_PER_RAD;
        let srow =
            |name: &str, v: String, bv: Option<String>| Row::new(vec![name.to_string(), v, bv.unwrap_or_default()]);
        let summary = vec![
            srow("max a_y [g]", opt(s.max_ay, g, 3), b.map(|b| opt(b.max_ay, g, 3))),
            srow("N at max a_y [N m]", opt(s.balance_at_max_ay, 1.0, 1), b.map(|b| opt(b.balance_at_max_ay, 1.0, 1))),
            srow("trim a_y [g]", opt(s.trim_ay, g, 3), b.map(|b| opt(b.trim_ay, g, 3))),
            srow(
                "stability origin [N m/deg]",
                opt(s.stability.origin, per_deg, 1),
                b.map(|b| opt(b.stability.origin, per_deg, 1)),
            ),
            srow(
                "control origin [N m/deg]",
                opt(s.control.origin, per_deg, 1),
                b.map(|b| opt(b.control.origin, per_deg, 1)),
            ),
            srow(
                "stability trim [N m/deg]",
                opt(s.stability.trim, per_deg, 1),
                b.map(|b| opt(b.stability.trim, per_deg, 1)),
            ),
            srow(
                "converged [%]",
                format!("{:.1}", s.converged_fraction * 100.0),
                b.map(|b| format!("{:.1}", b.converged_fraction * 100.0)),
            ),
        ];
        let widths = [Constraint::Length(27), Constraint::Length(10), Constraint::Length(10)];
        let table = Table::new(summary, widths)
            .header(Row::new(vec!["", "setup", "baseline"]).style(Style::new().fg(Color::Cyan)))
            .block(Block::new().borders(Borders::ALL).title(" derived "));
        frame.render_widget(table, summary_area);

        let l = &now.loads;
        let mut rows: Vec<Row> =
            l.wheel_rows().map(|(w, load)| Row::new(vec![format!("{w} load [N]"), format!("{load:.0}")])).collect();
        for (axle, t) in [("front", &l.front_lateral), ("rear", &l.rear_lateral)] {
            rows.push(Row::new(vec![
                format!("{axle} transfer geo/ela/uns [N]"),
                format!("{:.0}/{:.0}/{:.0}", t.geometric, t.elastic, t.unsprung),
            ]));
        }
        rows.push(Row::new(vec!["roll [deg]".to_string(), format!("{:.2}", l.roll.to_degrees())]));
        if l.wheel_lift {
            rows.push(Row::new(vec![
                "inner wheel lifted".to_string(),
                if l.rollover { "rollover".into() } else { "yes".into() },
            ]));
        }
        // Warnings are in the status line and the `w` popup, in full.
        let title = format!(" loads at {:.2} g ", self.params.ay_g);
        let table = Table::new(rows, [Constraint::Length(30), Constraint::Length(16)])
            .block(Block::new().borders(Borders::ALL).title(title));
        frame.render_widget(table, loads_area);
    }
}
