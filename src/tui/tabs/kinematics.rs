//! The Kinematics tab: the curves of the axle's hardpoints (camber, toe,
//! motion ratio and roll-centre height against the sweep variable, from
//! `kinematics::sweep`, the same call the `kinematics` command makes) and a
//! front view (both corners) and side view (left corner) of the linkage at
//! the scrubbed position, drawn on a Canvas. Rows: axle, sweep (bump, heave,
//! roll, steer), position (scrubbed with +/-). An edit of a hardpoint on the
//! Setup tab re-sweeps (`setup_changed`).

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Color;
use ratatui::widgets::canvas::{Canvas, Line as CanvasLine};
use ratatui::widgets::{Block, Borders, Chart, Paragraph, Wrap};

use super::Tab;
use super::plot::{PALETTE, ParamRow, line, linear_x_axis, linear_y_axis, range, render_params};
use crate::kinematics::constraints::position;
use crate::kinematics::resolve::context;
use crate::kinematics::sweep::inputs_at;
use crate::kinematics::{AxleKinematics, AxlePosition, Sweep, SweepKind, sweep};
use crate::tui::action::Action;
use crate::tui::app::Model;
use crate::units::DEG_PER_RAD;

const ROWS: [&str; 3] = ["axle", "sweep", "position"];
const KINDS: [SweepKind; 4] = [SweepKind::Bump, SweepKind::Heave, SweepKind::Roll, SweepKind::Steer];
/// Points either side of static (61 in all).
const HALF: usize = 30;

/// The Kinematics tab's state and its last sweep.
pub struct KinematicsTab {
    selected: usize,
    rear: bool,
    kind: usize,
    /// Index of the scrubbed point, 0..=2 HALF.
    index: usize,
    result: Result<(AxleKinematics, Sweep), String>,
}

impl Default for KinematicsTab {
    fn default() -> Self {
        KinematicsTab { selected: 2, rear: false, kind: 0, index: HALF, result: Err(String::new()) }
    }
}

/// Step of the sweep variable: 1 mm, or 0.1 deg of roll.
fn step(kind: SweepKind) -> f64 {
    if kind == SweepKind::Roll { 0.1 / DEG_PER_RAD } else { 1e-3 }
}

impl KinematicsTab {
    fn recompute(&mut self, model: &Model) {
        let setup = model.setup();
        let (name, axle) = if self.rear { ("rear", &setup.rear) } else { ("front", &setup.front) };
        self.result = match &axle.hardpoints {
            None => Err(format!("The setup has no [{name}.hardpoints]: see docs/kinematics.md.")),
            Some(h) => {
                let k = AxleKinematics::new(h, &axle.suspension);
                let kind = KINDS[self.kind];
                let s = step(kind);
                let sw = sweep(&k, &context(setup, !self.rear), kind, -(HALF as f64) * s, HALF as f64 * s, s);
                Ok((k, sw))
            }
        };
    }

    fn value(&self) -> f64 {
        (self.index as f64 - HALF as f64) * step(KINDS[self.kind])
    }

    fn change(&mut self, model: &mut Model, up: bool) {
        match self.selected {
            0 => self.rear = !self.rear,
            1 => self.kind = (self.kind + if up { 1 } else { KINDS.len() - 1 }) % KINDS.len(),
            _ => {
                self.index = if up { (self.index + 1).min(2 * HALF) } else { self.index.saturating_sub(1) };
                return;
            }
        }
        self.index = HALF;
        self.recompute(model);
    }

    fn param_rows(&self) -> Vec<ParamRow> {
        let kind = KINDS[self.kind];
        let pos = if kind == SweepKind::Roll {
            format!("{:.1} deg", self.value() * DEG_PER_RAD)
        } else {
            format!("{:.0} mm", self.value() * 1e3)
        };
        vec![
            ParamRow::new(ROWS[0], if self.rear { "rear" } else { "front" }),
            ParamRow::new(ROWS[1], format!("{kind:?}").to_lowercase()),
            ParamRow::new(ROWS[2], pos),
        ]
    }
}

/// The axle solved at sweep value `x`, walking out from static.
fn position_at(k: &AxleKinematics, kind: SweepKind, x: f64) -> Option<AxlePosition> {
    let track = k.static_track();
    let mut state = k.design();
    let mut last = None;
    for i in 1..=5 {
        let (inputs, _) = inputs_at(kind, x * i as f64 / 5.0, track);
        let p = k.solve(&state, inputs).ok()?;
        state = p.corners;
        last = Some(p);
    }
    last
}

/// Segments of the linkage of corner `i`: (a, b) in metres.
fn segments(k: &AxleKinematics, p: &AxlePosition, i: usize) -> Vec<([f64; 3], [f64; 3])> {
    let c = k.corners()[i];
    let g = &c.geometry;
    let q = &p.corners[i];
    let v = |x: nalgebra::Vector3<f64>| [x.x, x.y, x.z];
    let mut out: Vec<([f64; 3], [f64; 3])> =
        c.links.iter().map(|l| (v(position(g, q, p.inputs[i], l.a)), v(position(g, q, p.inputs[i], l.b)))).collect();
    let (up, lo, wc) = (q.upright(g, g.upper_outer), q.upright(g, g.lower_outer), q.wheel_centre);
    out.push((v(up), v(lo)));
    let cp = q.contact_patch(g);
    out.push((v(wc), v(cp)));
    let top = wc + (wc - cp);
    out.push((v(cp), v(top)));
    out
}

fn view<'a>(
    title: &'a str,
    lines: Vec<(f64, f64, f64, f64, Color)>,
    x: [f64; 2],
    y: [f64; 2],
) -> Canvas<'a, impl Fn(&mut ratatui::widgets::canvas::Context<'_>) + 'a> {
    Canvas::default()
        .block(Block::new().borders(Borders::ALL).title(format!(" {title} ")))
        .x_bounds(x)
        .y_bounds(y)
        .paint(move |ctx| {
            for &(x1, y1, x2, y2, color) in &lines {
                ctx.draw(&CanvasLine { x1, y1, x2, y2, color });
            }
        })
}

impl Tab for KinematicsTab {
    fn title(&self) -> &'static str {
        "Kinematics"
    }

    fn update(&mut self, model: &mut Model, action: &Action) {
        match action {
            Action::Up => self.selected = self.selected.saturating_sub(1),
            Action::Down => self.selected = (self.selected + 1).min(ROWS.len() - 1),
            Action::NudgeUp => self.change(model, true),
            Action::NudgeDown => self.change(model, false),
            _ => {}
        }
    }

    fn setup_changed(&mut self, model: &mut Model) {
        self.recompute(model);
    }

    fn render(&self, _model: &Model, frame: &mut Frame, area: Rect) {
        let [left, right] = Layout::horizontal([Constraint::Percentage(55), Constraint::Min(0)]).areas(area);
        let [params_area, numbers_area, charts_area] =
            Layout::vertical([Constraint::Length(5), Constraint::Length(6), Constraint::Min(0)]).areas(left);
        render_params(frame, params_area, "kinematics", &self.param_rows(), self.selected);
        let (k, sw) = match &self.result {
            Ok(r) => r,
            Err(e) => {
                let p = Paragraph::new(e.clone()).wrap(Wrap { trim: false }).block(Block::new().borders(Borders::ALL));
                frame.render_widget(p, Rect { height: area.height.saturating_sub(5), y: area.y + 5, ..left });
                return;
            }
        };
        let kind = KINDS[self.kind];
        let x_scale = if kind == SweepKind::Roll { DEG_PER_RAD } else { 1e3 };
        let x_title = if kind == SweepKind::Roll { "roll deg" } else { "travel mm" };
        let here =
            sw.points.iter().min_by(|a, b| (a.travel - self.value()).abs().total_cmp(&(b.travel - self.value()).abs()));
        let mut text = match here {
            Some(o) => format!(
                "camber {:.2} deg  toe {:.3} deg  caster {:.2} deg  KPI {:.2} deg\n\
                 scrub {:.1} mm  trail {:.1} mm  track chg {:.2} mm  spring {:.1} mm\n\
                 MR {:.4}  RC {:.1} mm high, {:.1} mm left  anti-dive {:.0} %  anti-squat {:.0} %",
                o.camber * DEG_PER_RAD,
                o.toe * DEG_PER_RAD,
                o.caster * DEG_PER_RAD,
                o.kpi * DEG_PER_RAD,
                o.scrub * 1e3,
                o.trail * 1e3,
                o.track_change * 1e3,
                o.spring_length * 1e3,
                o.motion_ratio,
                o.rc_height * 1e3,
                o.rc_lateral * 1e3,
                o.anti_dive * 100.0 + 0.0,
                o.anti_squat * 100.0 + 0.0,
            ),
            None => "no reachable position".into(),
        };
        for (side, limit) in [("below", sw.lower_limit), ("above", sw.upper_limit)] {
            if let Some(l) = limit {
                text.push_str(&format!("\nunreachable {side} {:.1}: {}", l.at * x_scale, l.reason));
            }
        }
        frame.render_widget(
            Paragraph::new(text)
                .wrap(Wrap { trim: false })
                .block(Block::new().borders(Borders::ALL).title(" at position ")),
            numbers_area,
        );
        let series = |f: fn(&crate::kinematics::AxleOutputs) -> f64, scale: f64| -> Vec<(f64, f64)> {
            sw.points.iter().map(|o| (o.travel * x_scale, f(o) * scale)).collect()
        };
        let curves = [
            ("camber deg", series(|o| o.camber, DEG_PER_RAD)),
            ("toe deg", series(|o| o.toe, DEG_PER_RAD)),
            ("motion ratio", series(|o| o.motion_ratio, 1.0)),
            ("RC height mm", series(|o| o.rc_height, 1e3)),
        ];
        let [top, bottom] = Layout::vertical([Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)]).areas(charts_area);
        let [a, b] = Layout::horizontal([Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)]).areas(top);
        let [c, d] = Layout::horizontal([Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)]).areas(bottom);
        let (x_lo, x_hi) = range(curves[0].1.iter().map(|p| p.0));
        for (((name, pts), area), color) in curves.iter().zip([a, b, c, d]).zip(PALETTE) {
            let (y_lo, y_hi) = range(pts.iter().map(|p| p.1));
            let chart = Chart::new(vec![line(name.to_string(), pts, color)])
                .block(Block::new().borders(Borders::ALL).title(format!(" {name} ")))
                .x_axis(linear_x_axis(x_title, x_lo, x_hi))
                .y_axis(linear_y_axis("", y_lo, y_hi));
            frame.render_widget(chart, area);
        }
        // Linkage drawings at the scrubbed position.
        let [front_area, side_area] = Layout::vertical([Constraint::Percentage(55), Constraint::Min(0)]).areas(right);
        let Some(p) = position_at(k, kind, self.value()) else {
            frame
                .render_widget(Paragraph::new("unreachable position").block(Block::new().borders(Borders::ALL)), right);
            return;
        };
        let colour = |i: usize| {
            if i < 4 {
                Color::Cyan
            } else if i == 4 {
                Color::Yellow
            } else if i < 7 {
                Color::Magenta
            } else {
                Color::Gray
            }
        };
        let mut front = Vec::new();
        for corner in 0..2 {
            for (i, (a, b)) in segments(k, &p, corner).into_iter().enumerate() {
                front.push((a[1], a[2], b[1], b[2], colour(i)));
            }
        }
        let half_track = k.static_track() / 2.0 + 0.1;
        front.push((-half_track, 0.0, half_track, 0.0, Color::DarkGray));
        let height = 2.0 * half_track * f64::from(front_area.height) * 2.0 / f64::from(front_area.width.max(1));
        frame.render_widget(
            view("front view (y-z)", front, [-half_track, half_track], [-0.05, height.max(0.4) - 0.05]),
            front_area,
        );
        let side: Vec<_> =
            segments(k, &p, 0).into_iter().enumerate().map(|(i, (a, b))| (a[0], a[2], b[0], b[2], colour(i))).collect();
        frame.render_widget(view("side view, left (x-z)", side, [-0.4, 0.4], [-0.05, 0.6]), side_area);
    }
}
