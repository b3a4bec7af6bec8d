//! The Ride sim tab: a time-domain run of the chosen model on a generated
//! ISO 8608 road at a speed (Newmark with tyre lift-off, bump stops and the
//! setup's damper curves); traces of body acceleration, front suspension
//! travel and front tyre load, and the metrics table against the baseline
//! (same road and seed). Computed on the worker.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::Span;
use ratatui::widgets::{Axis, Block, Borders, Chart, Dataset, GraphType};

use super::run_params::{ParamSet, RunParams, RunTab, RunView, metrics_table};
use crate::dynamics::ModelKind;
use crate::dynamics::metrics::RideMetrics;
use crate::dynamics::scenario::{RoadRun, time_run};
use crate::kinematics::Resolved;

/// Points kept per trace for drawing (a 500 m run has ~10^4 steps).
const TRACE_POINTS: usize = 600;

/// Traces and metrics of one run.
#[derive(Debug, Clone)]
pub struct SimResult {
    /// (time [s], body acceleration [m/s^2]).
    pub body_accel: Vec<(f64, f64)>,
    /// (time [s], front suspension travel [mm]).
    pub travel: Vec<(f64, f64)>,
    /// (time [s], front dynamic tyre load [N]).
    pub tyre_load: Vec<(f64, f64)>,
    pub metrics: RideMetrics,
    /// Newton steps that did not converge.
    pub unconverged_steps: usize,
}

fn thin(time: &[f64], values: &[f64], scale: f64) -> Vec<(f64, f64)> {
    let stride = (time.len() / TRACE_POINTS).max(1);
    time.iter().zip(values).step_by(stride).map(|(t, v)| (*t, v * scale)).collect()
}

/// Run `setup` for `kind` on `run`.
pub fn compute(setup: &Resolved, kind: ModelKind, run: &RoadRun) -> Result<SimResult, String> {
    let (_, h, metrics) = time_run(setup, kind, true, run).map_err(|e| e.to_string())?;
    Ok(SimResult {
        body_accel: thin(&h.time, &h.body_accel, 1.0),
        travel: thin(&h.time, &h.travel[0], 1e3),
        tyre_load: thin(&h.time, &h.tyre_load[0], 1.0),
        metrics,
        unconverged_steps: h.unconverged_steps,
    })
}

/// The Ride sim tab.
pub type RideSimTab = RunTab<SimResult>;

fn trace<'a>(title: String, now: &'a [(f64, f64)], base: Option<&'a [(f64, f64)]>) -> Chart<'a> {
    let all = now.iter().chain(base.unwrap_or(&[]));
    let (lo, hi) = all.fold((0.0f64, 0.0f64), |(lo, hi), (_, y)| (lo.min(*y), hi.max(*y)));
    let span = (hi - lo).max(1e-9);
    let t_end = now.last().map_or(1.0, |p| p.0);
    let mut datasets = Vec::new();
    if let Some(b) = base {
        datasets.push(
            Dataset::default()
                .name("baseline")
                .marker(Marker::Braille)
                .graph_type(GraphType::Line)
                .style(Style::new().fg(Color::DarkGray))
                .data(b),
        );
    }
    datasets.push(
        Dataset::default()
            .name("setup")
            .marker(Marker::Braille)
            .graph_type(GraphType::Line)
            .style(Style::new().fg(Color::Cyan))
            .data(now),
    );
    Chart::new(datasets)
        .block(Block::new().borders(Borders::ALL).title(title))
        .x_axis(Axis::default().bounds([0.0, t_end]).labels(vec![Span::raw("0 s"), Span::raw(format!("{t_end:.1} s"))]))
        .y_axis(
            Axis::default()
                .bounds([lo - 0.05 * span, hi + 0.05 * span])
                .labels(vec![Span::raw(format!("{lo:.2}")), Span::raw(format!("{hi:.2}"))]),
        )
}

impl RunView for SimResult {
    const TITLE: &'static str = "Ride sim";
    const PARAMS: ParamSet = ParamSet::TimeDomain;

    fn compute(setup: &Resolved, kind: ModelKind, run: &RoadRun) -> Result<Self, String> {
        compute(setup, kind, run)
    }

    fn render(now: &Self, base: Option<&Self>, params: &RunParams, frame: &mut Frame, left: Rect, right: Rect) {
        let [a, b, c] = Layout::vertical([Constraint::Ratio(1, 3); 3]).areas(left);
        frame.render_widget(
            trace(" body acceleration [m/s^2] ".into(), &now.body_accel, base.map(|b| b.body_accel.as_slice())),
            a,
        );
        frame.render_widget(trace(" front travel [mm] ".into(), &now.travel, base.map(|b| b.travel.as_slice())), b);
        frame.render_widget(
            trace(" front dynamic tyre load [N] ".into(), &now.tyre_load, base.map(|b| b.tyre_load.as_slice())),
            c,
        );
        let [params_area, table_area] = Layout::vertical([Constraint::Length(7), Constraint::Min(5)]).areas(right);
        params.render(frame, params_area);
        let mut title = format!(" metrics, class {} at {:.0} km/h ", params.class.letter(), params.speed_kmh);
        if now.unconverged_steps > 0 {
            title.push_str(&format!("({} unconverged steps) ", now.unconverged_steps));
        }
        frame.render_widget(metrics_table(title, &now.metrics, base.map(|b| &b.metrics)), table_area);
    }
}
