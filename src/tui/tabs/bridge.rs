//! The Bridge tab: the thesis's vehicle-bridge interaction (chapter 2) on the
//! Table 2.3 bridge (`setups/vbi_table_2_3.toml`, compiled in): bridge and
//! vehicle parameters, the midspan response and the vehicle's body
//! acceleration during the crossing, and the dynamic amplification factor
//! against speed. The vehicle may be the thesis's force, sprung mass,
//! one-wheel or two-wheel vehicle, or the half car of the setup being
//! edited. Up/down pick a parameter, +/- change it. Computed on the worker.

use std::path::Path;

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::Span;
use ratatui::widgets::{Axis, Block, Borders, Chart, Dataset, GraphType, Paragraph, Row, Table};

use super::Tab;
use super::plot::{ParamRow, render_params};
use crate::bridge::config::parse_config;
use crate::bridge::outputs::{VbiSummary, run, speed_sweep};
use crate::bridge::vehicles::Vehicle;
use crate::bridge::vehicles::VehicleKind;
use crate::kinematics::Resolved;
use crate::road::RoadClass;
use crate::tui::action::Action;
use crate::tui::app::Model;
use crate::tui::worker::JobKey;

const TITLE: &str = "Bridge";
const CONFIG: &str = include_str!("../../../setups/vbi_table_2_3.toml");
/// Speeds of the DAF sweep [km/h].
const SWEEP_KMH: [f64; 5] = [40.0, 80.0, 120.0, 160.0, 200.0];
const VEHICLES: [&str; 5] = ["force", "sprung mass", "one-wheel", "two-wheel", "this setup's half car"];
const CLASSES: [Option<RoadClass>; 4] = [None, Some(RoadClass::A), Some(RoadClass::B), Some(RoadClass::C)];

/// One crossing and the sweep.
#[derive(Debug, Clone)]
pub struct BridgeResult {
    pub summary: VbiSummary,
    /// (time [s], midspan displacement [mm], upward positive).
    pub midspan: Vec<(f64, f64)>,
    /// (time [s], body acceleration [m/s^2]); empty for the moving force.
    pub body_accel: Vec<(f64, f64)>,
    /// (speed [km/h], DAF [-]).
    pub daf: Vec<(f64, f64)>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Params {
    vehicle: usize,
    class: usize,
    /// Speed [km/h].
    speed_kmh: f64,
    selected: usize,
}

fn thin(t: &[f64], v: &[f64], scale: f64) -> Vec<(f64, f64)> {
    let stride = (t.len() / 600).max(1);
    t.iter().zip(v).step_by(stride).map(|(t, v)| (*t, v * scale)).collect()
}

/// Run the Table 2.3 bridge with vehicle `vehicle` (index into the list; 4
/// = the half car of `setup`), road `class`, at `speed_kmh`.
fn compute(setup: &Resolved, vehicle: usize, class: Option<RoadClass>, speed_kmh: f64) -> Result<BridgeResult, String> {
    let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("setups");
    let config = parse_config(CONFIG, "setups/vbi_table_2_3.toml", &folder).map_err(|e| e.to_string())?;
    let vehicle = match vehicle {
        0 => config.vehicle(&VehicleKind::Force),
        1 => config.vehicle(&VehicleKind::SprungMass),
        2 => config.vehicle(&VehicleKind::OneWheel),
        3 => config.vehicle(&VehicleKind::TwoWheel),
        _ => Vehicle::from_setup(setup),
    }
    .map_err(|e| e.to_string())?;
    let mut scenario = config.scenario_with(vehicle, class).map_err(|e| e.to_string())?;
    scenario.crossing.speed = speed_kmh / 3.6;
    let one =
        run(&scenario.bridge, &scenario.vehicle, &scenario.road, &scenario.crossing).map_err(|e| e.to_string())?;
    let speeds: Vec<f64> = SWEEP_KMH.iter().map(|v| v / 3.6).collect();
    let sweep = speed_sweep(&scenario.bridge, &scenario.vehicle, &scenario.road, &scenario.crossing, &speeds)
        .map_err(|e| e.to_string())?;
    let h = &one.history;
    Ok(BridgeResult {
        summary: one.summary.clone(),
        midspan: thin(&h.time, &h.displacement[1], 1e3),
        body_accel: thin(&h.time, &h.body_accel, 1.0),
        daf: sweep.iter().map(|p| (p.speed * 3.6, p.daf)).collect(),
    })
}

/// The Bridge tab.
#[derive(Debug)]
pub struct BridgeTab {
    params: Params,
}

impl Default for BridgeTab {
    fn default() -> Self {
        BridgeTab { params: Params { vehicle: 3, class: 1, speed_kmh: 100.0, selected: 0 } }
    }
}

impl BridgeTab {
    fn submit(&self, model: &mut Model) {
        let setup = model.resolved.clone();
        let p = self.params;
        model.worker.submit(
            JobKey { tab: TITLE, revision: model.revision },
            Box::new(move || Box::new(setup.and_then(|s| compute(&s, p.vehicle, CLASSES[p.class], p.speed_kmh)))),
        );
    }
}

fn chart<'a>(title: String, data: &'a [(f64, f64)], x_label: [String; 2]) -> Chart<'a> {
    let (xmin, xmax) = data.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (x, _)| (a.min(*x), b.max(*x)));
    let (ymin, ymax) = data.iter().fold((0.0f64, 0.0f64), |(a, b), (_, y)| (a.min(*y), b.max(*y)));
    let (xmin, xmax) = if xmin.is_finite() { (xmin, xmax.max(xmin + 1e-9)) } else { (0.0, 1.0) };
    let span = (ymax - ymin).max(1e-12);
    let dataset = Dataset::default()
        .marker(Marker::Braille)
        .graph_type(GraphType::Line)
        .style(Style::new().fg(Color::Cyan))
        .data(data);
    let [lo, hi] = x_label;
    Chart::new(vec![dataset])
        .block(Block::new().borders(Borders::ALL).title(title))
        .x_axis(Axis::default().bounds([xmin, xmax]).labels(vec![Span::raw(lo), Span::raw(hi)]))
        .y_axis(
            Axis::default()
                .bounds([ymin - 0.05 * span, ymax + 0.05 * span])
                .labels(vec![Span::raw(format!("{ymin:.3}")), Span::raw(format!("{ymax:.3}"))]),
        )
}

impl Tab for BridgeTab {
    fn title(&self) -> &'static str {
        TITLE
    }

    fn update(&mut self, model: &mut Model, action: &Action) {
        let p = &mut self.params;
        match action {
            Action::Up => p.selected = (p.selected + 2) % 3,
            Action::Down => p.selected = (p.selected + 1) % 3,
            Action::NudgeUp | Action::NudgeDown => {
                let up = *action == Action::NudgeUp;
                match p.selected {
                    0 => {
                        p.vehicle = if up {
                            (p.vehicle + 1) % VEHICLES.len()
                        } else {
                            (p.vehicle + VEHICLES.len() - 1) % VEHICLES.len()
                        }
                    }
                    1 => p.class = if up { (p.class + 1).min(CLASSES.len() - 1) } else { p.class.saturating_sub(1) },
                    _ => p.speed_kmh = (p.speed_kmh + if up { 10.0 } else { -10.0 }).clamp(10.0, 250.0),
                }
                self.submit(model);
            }
            _ => {}
        }
    }

    fn setup_changed(&mut self, model: &mut Model) {
        // Only the setup's own half car depends on the setup; the thesis's
        // vehicles need one run (the first call) and then none per edit.
        let has_result =
            model.worker.result::<Result<BridgeResult, String>>(TITLE).is_some() || model.worker.is_computing(TITLE);
        if self.params.vehicle == VEHICLES.len() - 1 || !has_result {
            self.submit(model);
        }
    }

    fn render(&self, model: &Model, frame: &mut Frame, area: Rect) {
        let Some((_, result)) = model.worker.result::<Result<BridgeResult, String>>(TITLE) else {
            frame.render_widget(Paragraph::new("simulating the crossing..."), area);
            return;
        };
        let r = match result {
            Ok(r) => r,
            Err(e) => {
                frame.render_widget(Paragraph::new(format!("The crossing cannot be computed: {e}")), area);
                return;
            }
        };
        let [left, right] = Layout::horizontal([Constraint::Percentage(58), Constraint::Percentage(42)]).areas(area);
        let [a, b, c] = Layout::vertical([Constraint::Ratio(1, 3); 3]).areas(left);
        let t_end = r.midspan.last().map_or(0.0, |p| p.0);
        let times = || ["0 s".to_string(), format!("{t_end:.2} s")];
        frame.render_widget(chart(" midspan displacement [mm], up positive ".into(), &r.midspan, times()), a);
        if r.body_accel.is_empty() {
            frame.render_widget(
                Paragraph::new("(a moving force has no body)").block(Block::new().borders(Borders::ALL)),
                b,
            );
        } else {
            frame.render_widget(chart(" vehicle body acceleration [m/s^2] ".into(), &r.body_accel, times()), b);
        }
        frame.render_widget(chart(" DAF [-] vs speed [km/h] ".into(), &r.daf, ["40".into(), "200".into()]), c);

        let [params_area, table_area] = Layout::vertical([Constraint::Length(5), Constraint::Min(5)]).areas(right);
        let class =
            CLASSES[self.params.class].map_or("smooth deck".to_string(), |c| format!("ISO 8608 class {}", c.letter()));
        let rows = [
            ("vehicle", VEHICLES[self.params.vehicle].to_string()),
            ("road", class),
            ("speed", format!("{:.0} km/h", self.params.speed_kmh)),
        ];
        let rows: Vec<ParamRow> = rows.iter().map(|(n, v)| ParamRow::new(*n, v.clone())).collect();
        render_params(frame, params_area, "crossing", &rows, self.params.selected);
        let s = &r.summary;
        let freqs: Vec<String> = s.bridge_frequencies.iter().take(3).map(|f| format!("{f:.2}")).collect();
        let opt = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.4}"));
        let table_rows = vec![
            Row::new(vec!["bridge frequencies [Hz]".to_string(), freqs.join(", ")]),
            Row::new(vec![
                "static midspan deflection [mm]".to_string(),
                format!("{:.4}", s.static_midspan_deflection * 1e3),
            ]),
            Row::new(vec![
                "midspan displacement max [mm]".to_string(),
                format!("{:.4}", s.midspan_displacement_max * 1e3),
            ]),
            Row::new(vec![
                "midspan acceleration max [m/s^2]".to_string(),
                format!("{:.4}", s.midspan_acceleration_max),
            ]),
            Row::new(vec!["DAF".to_string(), format!("{:.4}", s.daf)]),
            Row::new(vec!["vehicle body accel RMS [m/s^2]".to_string(), opt(s.vehicle_body_accel_rms)]),
            Row::new(vec!["contact force min [N]".to_string(), format!("{:.0}", s.contact_force_min)]),
            Row::new(vec![
                "contact lost".to_string(),
                if s.contact_lost { "yes (model keeps contact)".into() } else { "no".into() },
            ]),
        ];
        let table = Table::new(table_rows, [Constraint::Length(33), Constraint::Min(10)])
            .block(Block::new().borders(Borders::ALL).title(" Table 2.3 bridge (30 m, EI 2.5e12 N m^2) "));
        frame.render_widget(table, table_area);
    }
}
