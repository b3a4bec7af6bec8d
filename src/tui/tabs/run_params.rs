//! The run parameters shared by the Response and Ride sim tabs: ride model,
//! ISO 8608 road class, speed (and, for the time domain, road length and
//! seed). Up/down select a parameter, +/- change it. Also the plumbing both
//! tabs share: submitting a run (and its baseline) to the worker, reading the
//! finished pair, and the metrics table.

use std::marker::PhantomData;

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::widgets::{Block, Borders, Cell, Paragraph, Row, Table};

use super::Tab;
use super::plot::{ParamRow, render_params};

use crate::dynamics::ModelKind;
use crate::dynamics::metrics::RideMetrics;
use crate::dynamics::scenario::RoadRun;
use crate::kinematics::Resolved;
use crate::road::{FrequencyBand, RoadClass, RoadPsd};
use crate::tui::action::Action;
use crate::tui::app::Model;
use crate::tui::worker::JobKey;

/// Which parameters a tab shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ParamSet {
    /// Model, road class, speed.
    Spectral,
    /// Also road length and seed.
    TimeDomain,
}

/// Run parameters and the selected row.
#[derive(Debug, Clone, PartialEq)]
pub struct RunParams {
    pub set: ParamSet,
    pub model: ModelKind,
    pub class: RoadClass,
    /// Speed [km/h].
    pub speed_kmh: f64,
    /// Road length [m].
    pub length: f64,
    pub seed: u64,
    pub selected: usize,
}

const MODELS: [ModelKind; 3] = [ModelKind::Quarter, ModelKind::Half, ModelKind::Full];

impl RunParams {
    /// The thesis's chapter 3 defaults: full car, class B, 60 km/h.
    pub fn new(set: ParamSet) -> Self {
        RunParams {
            set,
            model: ModelKind::Full,
            class: RoadClass::B,
            speed_kmh: 60.0,
            length: 500.0,
            seed: 1,
            selected: 0,
        }
    }

    fn rows(&self) -> usize {
        match self.set {
            ParamSet::Spectral => 3,
            ParamSet::TimeDomain => 5,
        }
    }

    /// The road and speed as the dynamics module takes them.
    pub fn road_run(&self) -> RoadRun {
        RoadRun {
            psd: RoadPsd::iso_class(self.class),
            band: FrequencyBand::ISO,
            speed: self.speed_kmh / 3.6,
            length: self.length,
            dx: 0.05,
            seed: self.seed,
        }
    }

    /// Apply an action; true when a parameter changed (the run must be redone).
    pub fn update(&mut self, action: &Action) -> bool {
        let step = |up: bool| if up { 1 } else { -1 };
        match action {
            Action::Up => self.selected = (self.selected + self.rows() - 1) % self.rows(),
            Action::Down => self.selected = (self.selected + 1) % self.rows(),
            Action::NudgeUp | Action::NudgeDown => {
                let dir = step(*action == Action::NudgeUp);
                match self.selected {
                    0 => {
                        let i = MODELS.iter().position(|m| *m == self.model).unwrap_or(2) as i64;
                        self.model = MODELS[(i + dir).rem_euclid(3) as usize];
                    }
                    1 => {
                        let i = RoadClass::ALL.iter().position(|c| *c == self.class).unwrap_or(1) as i64;
                        self.class = RoadClass::ALL[(i + dir).clamp(0, 7) as usize];
                    }
                    2 => self.speed_kmh = (self.speed_kmh + 10.0 * dir as f64).clamp(10.0, 300.0),
                    3 => self.length = (self.length + 100.0 * dir as f64).clamp(100.0, 5000.0),
                    _ => self.seed = (self.seed as i64 + dir).max(1) as u64,
                }
                return true;
            }
            _ => {}
        }
        false
    }

    /// Draw the parameter panel.
    pub fn render(&self, frame: &mut Frame, area: Rect) {
        let model = match self.model {
            ModelKind::Quarter => "quarter car (front)",
            ModelKind::Half => "half car",
            ModelKind::Full => "full car",
        };
        let mut rows = vec![
            ("model", model.to_string()),
            ("road", format!("ISO 8608 class {} (w = 2)", self.class.letter())),
            ("speed", format!("{:.0} km/h", self.speed_kmh)),
        ];
        if self.set == ParamSet::TimeDomain {
            rows.push(("length", format!("{:.0} m", self.length)));
            rows.push(("seed", self.seed.to_string()));
        }
        let rows: Vec<ParamRow> = rows.into_iter().map(|(name, value)| ParamRow::new(name, value)).collect();
        render_params(frame, area, "run", &rows, self.selected);
    }
}

/// What a run tab's job delivers: the setup's result and, with a baseline
/// marked, the baseline's (same run parameters).
pub type RunPair<T> = (Result<T, String>, Option<Result<T, String>>);

/// Submit the run of `params` for the current setup (and the baseline) to
/// the worker under `tab`.
pub fn submit_run<T: Send + 'static>(
    model: &mut Model,
    tab: &'static str,
    params: &RunParams,
    compute: fn(&Resolved, ModelKind, &RoadRun) -> Result<T, String>,
) {
    let setup = model.resolved.clone();
    let baseline = model.baseline.as_ref().and_then(|b| b.resolved.clone());
    let (kind, run) = (params.model, params.road_run());
    model.worker.submit(
        JobKey { tab, revision: model.revision },
        Box::new(move || {
            let pair: RunPair<T> =
                (setup.and_then(|s| compute(&s, kind, &run)), baseline.map(|b| compute(&b, kind, &run)));
            Box::new(pair)
        }),
    );
}

/// The finished run of `tab` and its baseline, or `None` after drawing why
/// there is none (still computing, or the run failed).
pub fn finished_run<'a, T: 'static>(
    model: &'a Model,
    tab: &str,
    frame: &mut Frame,
    area: Rect,
) -> Option<(&'a T, Option<&'a T>)> {
    let Some((_, (now, base))) = model.worker.result::<RunPair<T>>(tab) else {
        frame.render_widget(Paragraph::new("computing..."), area);
        return None;
    };
    match now {
        Ok(now) => Some((now, base.as_ref().and_then(|b| b.as_ref().ok()))),
        Err(e) => {
            frame.render_widget(Paragraph::new(format!("This run cannot be computed: {e}")), area);
            None
        }
    }
}

/// What a run tab shows: a result computed on the worker from the setup,
/// the model and the road of the tab's [`RunParams`], drawn beside them.
pub trait RunView: std::fmt::Debug + Send + Sized + 'static {
    /// The tab's title, also its key for worker jobs.
    const TITLE: &'static str;
    /// The parameters the tab offers.
    const PARAMS: ParamSet;
    /// The result of `setup` for `kind` on `run` (on the worker).
    fn compute(setup: &Resolved, kind: ModelKind, run: &RoadRun) -> Result<Self, String>;
    /// Draw `now` (against `base`) as plots into `plots` and the
    /// parameters with the tables into `panel`.
    fn render(now: &Self, base: Option<&Self>, params: &RunParams, frame: &mut Frame, plots: Rect, panel: Rect);
}

/// A tab of one run: its parameters, the worker job that a change of them
/// or of the setup submits, and the layout (plots left, panel right).
#[derive(Debug)]
pub struct RunTab<V> {
    params: RunParams,
    view: PhantomData<V>,
}

impl<V: RunView> Default for RunTab<V> {
    fn default() -> Self {
        RunTab { params: RunParams::new(V::PARAMS), view: PhantomData }
    }
}

impl<V: RunView> Tab for RunTab<V> {
    fn title(&self) -> &'static str {
        V::TITLE
    }

    fn update(&mut self, model: &mut Model, action: &Action) {
        if self.params.update(action) {
            submit_run(model, V::TITLE, &self.params, V::compute);
        }
    }

    fn setup_changed(&mut self, model: &mut Model) {
        submit_run(model, V::TITLE, &self.params, V::compute);
    }

    fn render(&self, model: &Model, frame: &mut Frame, area: Rect) {
        let [plots, panel] = Layout::horizontal([Constraint::Percentage(58), Constraint::Percentage(42)]).areas(area);
        let Some((now, base)) = finished_run::<V>(model, V::TITLE, frame, area) else { return };
        V::render(now, base, &self.params, frame, plots, panel);
    }
}

/// The metrics table of a run against its baseline, titled `title`.
pub fn metrics_table<'a>(title: String, now: &RideMetrics, base: Option<&RideMetrics>) -> Table<'a> {
    let widths = [Constraint::Length(28), Constraint::Length(9), Constraint::Length(9)];
    Table::new(metric_rows(now, base), widths)
        .header(Row::new(vec!["", "value", "Δ base"]).style(Style::new().fg(Color::Cyan)))
        .block(Block::new().borders(Borders::ALL).title(title))
}

/// Rows of a metrics table with the change from the baseline; peaks and
/// the low-load share only where the run has them (time domain).
pub fn metric_rows<'a>(now: &RideMetrics, base: Option<&RideMetrics>) -> Vec<Row<'a>> {
    let mut rows = Vec::new();
    let mut push = |name: String, v: f64, b: Option<f64>| {
        let delta = b.map_or(String::new(), |b| format!("{:+.3}", v - b));
        rows.push(Row::new(vec![
            Cell::from(name),
            Cell::from(format!("{v:.3}")),
            Cell::from(delta).style(Style::new().fg(Color::Yellow)),
        ]));
    };
    push("body accel RMS [m/s^2]".into(), now.body_accel_rms, base.map(|b| b.body_accel_rms));
    if let Some(peak) = now.body_accel_peak {
        push("body accel peak [m/s^2]".into(), peak, base.and_then(|b| b.body_accel_peak));
    }
    push("body accel Wk RMS [m/s^2]".into(), now.body_accel_weighted_rms, base.map(|b| b.body_accel_weighted_rms));
    push("pitch accel RMS [rad/s^2]".into(), now.pitch_accel_rms, base.map(|b| b.pitch_accel_rms));
    push("roll accel RMS [rad/s^2]".into(), now.roll_accel_rms, base.map(|b| b.roll_accel_rms));
    for (i, c) in now.corners.iter().enumerate() {
        let bc = base.and_then(|b| b.corners.get(i));
        push(format!("{} travel RMS [mm]", c.name), c.travel_rms * 1e3, bc.map(|b| b.travel_rms * 1e3));
        if let Some(max) = c.travel_max {
            push(format!("{} travel max [mm]", c.name), max * 1e3, bc.and_then(|b| b.travel_max.map(|t| t * 1e3)));
        }
        push(format!("{} tyre load RMS / static", c.name), c.tyre_load_rms_ratio, bc.map(|b| b.tyre_load_rms_ratio));
        if c.travel_max.is_some() {
            push(
                format!("{} below 10 % load [%]", c.name),
                c.lift_off_fraction * 100.0,
                bc.map(|b| b.lift_off_fraction * 100.0),
            );
        }
    }
    rows
}
