//! The Response tab: the ride model's frequency response to a single-profile
//! road at the chosen speed (body acceleration and front tyre load gains on
//! log axes, against the baseline when one is marked), its modes, and the
//! spectral RMS estimates on the chosen ISO road. Computed on the worker.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::Span;
use ratatui::widgets::{Axis, Block, Borders, Chart, Dataset, GraphType, Row, Table};

use super::run_params::{ParamSet, RunParams, RunTab, RunView, metrics_table};
use crate::dynamics::ModelKind;
use crate::dynamics::damped_modes::{DampedMode, damped_modes};
use crate::dynamics::frf::road_gain_curves;
use crate::dynamics::metrics::RideMetrics;
use crate::dynamics::scenario::{RoadRun, spectral_run};
use crate::dynamics::spectral::log_grid;
use crate::kinematics::Resolved;

/// What one setup gives.
#[derive(Debug, Clone)]
pub struct ResponseResult {
    /// Frequencies of the curves [Hz].
    pub frequency: Vec<f64>,
    /// Body acceleration per road elevation [m/s^2 per m].
    pub body_gain: Vec<f64>,
    /// Front-left (or front) tyre load per road elevation [N/m].
    pub tyre_gain: Vec<f64>,
    /// Damped modes of the model (state-space eigenvalues).
    pub modes: Vec<DampedMode>,
    pub metrics: RideMetrics,
}

/// Compute the response of `setup` for `kind` on `run`.
pub fn compute(setup: &Resolved, kind: ModelKind, run: &RoadRun) -> Result<ResponseResult, String> {
    let (model, metrics) = spectral_run(setup, kind, true, run).map_err(|e| e.to_string())?;
    let frequency = log_grid(0.5, 30.0, 160);
    let curves = road_gain_curves(&model, run.speed, &frequency);
    let find = |prefix: &str| {
        curves.iter().find(|c| c.name.starts_with(prefix)).map(|c| c.magnitude.clone()).unwrap_or_default()
    };
    Ok(ResponseResult {
        body_gain: find("body_accel"),
        tyre_gain: find("tyre_load_"),
        frequency,
        modes: damped_modes(&model),
        metrics,
    })
}

/// The Response tab.
pub type ResponseTab = RunTab<ResponseResult>;

/// Points (log10 f, log10 gain) of a gain curve; non-positive gains dropped.
pub(super) fn log_points(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    x.iter().zip(y).filter(|(_, v)| **v > 0.0 && v.is_finite()).map(|(f, v)| (f.log10(), v.log10())).collect()
}

/// One plotted curve: points (log10 f, log10 gain), colour, legend name.
pub(super) type Curve<'a> = (Vec<(f64, f64)>, Color, &'a str);

/// A log-log gain chart of `data` over 0.5..30 Hz.
pub(super) fn chart<'a>(title: &'a str, unit: &'a str, data: &'a [Curve<'a>]) -> Chart<'a> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (points, _, _) in data {
        for (_, y) in points {
            lo = lo.min(*y);
            hi = hi.max(*y);
        }
    }
    if !lo.is_finite() {
        (lo, hi) = (0.0, 1.0);
    }
    let (lo, hi) = (lo.floor(), hi.ceil().max(lo.floor() + 1.0));
    let datasets = data
        .iter()
        .map(|(points, color, name)| {
            Dataset::default()
                .name(*name)
                .marker(Marker::Braille)
                .graph_type(GraphType::Line)
                .style(Style::new().fg(*color))
                .data(points)
        })
        .collect();
    let ticks = |a: f64, b: f64| {
        let mut v: Vec<Span> = Vec::new();
        let mut e = a;
        while e <= b + 1e-9 {
            v.push(Span::raw(format!("1e{e:.0}")));
            e += 1.0;
        }
        v
    };
    Chart::new(datasets)
        .block(Block::new().borders(Borders::ALL).title(format!(" {title} [{unit}] vs frequency [Hz] ")))
        .x_axis(Axis::default().bounds([0.5f64.log10(), 30f64.log10()]).labels(vec![
            Span::raw("0.5"),
            Span::raw("3"),
            Span::raw("30"),
        ]))
        .y_axis(Axis::default().bounds([lo, hi]).labels(ticks(lo, hi)))
}

impl RunView for ResponseResult {
    const TITLE: &'static str = "Response";
    const PARAMS: ParamSet = ParamSet::Spectral;

    fn compute(setup: &Resolved, kind: ModelKind, run: &RoadRun) -> Result<Self, String> {
        compute(setup, kind, run)
    }

    fn render(now: &Self, base: Option<&Self>, params: &RunParams, frame: &mut Frame, left: Rect, right: Rect) {
        let [top, bottom] = Layout::vertical([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(left);
        let mut body = vec![(log_points(&now.frequency, &now.body_gain), Color::Cyan, "setup")];
        let mut tyre = vec![(log_points(&now.frequency, &now.tyre_gain), Color::Cyan, "setup")];
        if let Some(b) = base {
            body.push((log_points(&b.frequency, &b.body_gain), Color::DarkGray, "baseline"));
            tyre.push((log_points(&b.frequency, &b.tyre_gain), Color::DarkGray, "baseline"));
        }
        frame.render_widget(chart("body acceleration / road", "1/s^2", &body), top);
        frame.render_widget(chart("front tyre load / road", "N/m", &tyre), bottom);

        // Every mode gets a row (a full car has seven, more when a pair is
        // overdamped); the metrics keep at least 5 lines, and a list the
        // window cannot hold says how many it shows.
        let (params_height, metrics_min) = (5, 5);
        let room = right.height.saturating_sub(params_height + metrics_min).saturating_sub(3) as usize;
        let shown = now.modes.len().min(room);
        let [params_area, modes_area, metrics_area] = Layout::vertical([
            Constraint::Length(params_height),
            Constraint::Length(shown as u16 + 3),
            Constraint::Min(metrics_min),
        ])
        .areas(right);
        params.render(frame, params_area);
        let modes_title = if shown < now.modes.len() {
            format!(" damped modes, modal zeta ({shown} of {}: taller window for all) ", now.modes.len())
        } else {
            " damped modes, modal zeta ".to_string()
        };
        let mode_rows: Vec<Row> = now
            .modes
            .iter()
            .take(shown)
            .map(|m| {
                let f = m.frequency.map_or_else(|| "overdamp".to_string(), |f| format!("{f:.2}"));
                Row::new(vec![m.name.clone(), f, format!("{:.3}", m.damping_ratio)])
            })
            .collect();
        let widths = [Constraint::Length(18), Constraint::Length(9), Constraint::Length(8)];
        let modes_table = Table::new(mode_rows, widths)
            .header(Row::new(vec!["mode", "f_d [Hz]", "zeta"]).style(Style::new().fg(Color::Cyan)))
            .block(Block::new().borders(Borders::ALL).title(modes_title));
        frame.render_widget(modes_table, modes_area);
        let title = format!(" spectral RMS, class {} at {:.0} km/h ", params.class.letter(), params.speed_kmh);
        frame.render_widget(metrics_table(title, &now.metrics, base.map(|b| &b.metrics)), metrics_area);
    }
}
