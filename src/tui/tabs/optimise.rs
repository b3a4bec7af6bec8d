//! The Optimise tab: the full-car optimiser of `optimise::full_car` on the
//! current setup. The panel chooses the free elements (each of the
//! layout's variables on or off), their bounds (1/f .. f times the setup's
//! value, f = 4 the CLI's default), the road (the setup's own `[scenario]`,
//! an ISO 8608 class and speed, or the thesis's chapter 3 scenario file),
//! the objective weights and the available travel. Each variable is rounded
//! to its default step as the CLI rounds it (`posing::default_step`: the
//! setup's spring catalogue and click maps, else 25 lbf/in and 2 %). `r`
//! runs on the worker; the result shows before, continuous and rounded
//! values (variables, objective, per-scenario metrics, constraints with
//! active marks, SQP and Clarabel status) and the body-acceleration FRF
//! before vs after. `a` accepts the rounded optimum of a solved result as
//! one undoable edit (a variable the rounding left at its baseline is not
//! touched), `x` discards it.
//! `P` solves the comfort/grip trade-off front instead (`optimise::pareto`,
//! [`PARETO_POINTS`] weightings); `[` / `]` choose a point, whose result the
//! table shows and `a` accepts (its rounded values, one undoable edit); the
//! plot shows the front with the chosen point.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::Line;
use ratatui::text::Span;
use ratatui::widgets::{Axis, Block, Borders, Chart, Dataset, GraphType, Paragraph, Row, Table, Wrap};

use super::Tab;
use super::cursor::{PanelInput, panel_input};
use super::plot::{ParamRow, render_params};
use super::response::{self, Curve, ResponseResult, chart, log_points};
use crate::dynamics::ModelKind;
use crate::kinematics::Resolved;
use crate::optimise::pareto::{ParetoPoint, pareto_front};
use crate::optimise::posing::{
    bump_stop_travel, default_step, file_scenarios, layout_variables, own_road, road_scenario,
};
use crate::optimise::sqp::SqpOptions;
use crate::optimise::{FullCarOutcome, FullCarProblem, Limits, ObjectiveWeights, SolveStatus, Variable, optimise};
use crate::road::{RoadClass, RoadPsd};
use crate::setup::Setup;
use crate::tui::action::Action;
use crate::tui::app::Model;
use crate::tui::worker::JobKey;
use crate::units::{self, Dimension};

/// The thesis's chapter 3 roads (three Table 3.2 roads at 60 km/h): the
/// "thesis" road choice (the sheet runs the car's own road instead).
const THESIS_SCENARIO: &str = include_str!("../../../setups/scenarios/thesis_chapter3.toml");
/// Name of [`THESIS_SCENARIO`] in notes and errors.
const THESIS_SCENARIO_NAME: &str = "setups/scenarios/thesis_chapter3.toml";

const TITLE: &str = "Optimise";

/// Bound factors f offered: each variable ranges over base/f .. base*f.
const BOUND_FACTORS: [f64; 5] = [2.0, 3.0, 4.0, 6.0, 10.0];
/// Available travel when the setup has no bump stops and none is chosen [m].
const FALLBACK_TRAVEL: f64 = 0.025;
/// Standard deviations of travel that must fit (the CLI's default) [-].
const TRAVEL_SIGMAS: f64 = 3.0;
/// Weightings of the tab's trade-off front [-].
pub const PARETO_POINTS: usize = 7;

/// Which road the problem is posed on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Road {
    /// The setup's own `[scenario]` (offered when the setup names one).
    Own,
    /// An ISO 8608 class at its geometric mean (w = 2) at a speed [km/h].
    Iso { class: RoadClass, speed_kmh: f64 },
    /// The weighted runs of `setups/scenarios/thesis_chapter3.toml`.
    ThesisChapter3,
}

/// The user's choices.
#[derive(Debug, Clone, PartialEq)]
pub struct Choices {
    /// The setup layout's variable names and whether each is free.
    pub variables: Vec<(String, bool)>,
    /// Bound factor f [-]: base/f .. base*f.
    pub bound_factor: f64,
    pub road: Road,
    pub weights: ObjectiveWeights,
    /// Available travel for both axles [m]; `None`: each axle's bump-stop gap.
    pub travel: Option<f64>,
}

impl Choices {
    /// The CLI's defaults: every variable of the layout free, 1/4..4 bounds,
    /// the setup's own road (else class C at 60 km/h), weights comfort 1,
    /// grip 1, travel 0.2, the bump-stop gaps.
    pub fn defaults(setup: &Setup) -> Choices {
        Choices {
            variables: layout_variables(setup).into_iter().map(|n| (n, true)).collect(),
            bound_factor: 4.0,
            road: if setup.scenario.is_some() { Road::Own } else { Road::Iso { class: RoadClass::C, speed_kmh: 60.0 } },
            weights: ObjectiveWeights { comfort: 1.0, grip: 1.0, travel: 0.2 },
            travel: None,
        }
    }

    /// Available travel front and rear [m]: the chosen value, else the
    /// bump-stop gaps, else [`FALLBACK_TRAVEL`].
    pub fn available_travel(&self, setup: &Setup) -> (f64, f64) {
        let gaps = bump_stop_travel(setup);
        match self.travel {
            Some(t) => (t, t),
            None => (gaps.0.unwrap_or(FALLBACK_TRAVEL), gaps.1.unwrap_or(FALLBACK_TRAVEL)),
        }
    }

    /// The problem these choices pose on `setup`.
    pub fn problem(&self, setup: &Resolved) -> Result<FullCarProblem, String> {
        let mut variables = Vec::new();
        for (name, _) in self.variables.iter().filter(|(_, on)| *on) {
            let probe = Variable::new(name, None, None).map_err(|e| e.to_string())?;
            let bounds = if self.bound_factor == 4.0 {
                None // the optimiser's default range, as the CLI
            } else {
                let base = probe.get(setup).map_err(|e| e.to_string())?;
                Some((base / self.bound_factor, base * self.bound_factor))
            };
            let v = Variable::new(name, bounds, None).map_err(|e| e.to_string())?;
            variables.push(Variable { step: Some(default_step(setup, &v)), ..v });
        }
        if variables.is_empty() {
            return Err("no variable is free: switch one on (+/-)".into());
        }
        let scenarios = match self.road {
            Road::Own => vec![own_road(setup).map_err(|e| e.to_string())?],
            Road::Iso { class, speed_kmh } => {
                let psd = RoadPsd::iso_class(class);
                vec![road_scenario(psd, Some(class), speed_kmh / 3.6, 1.0, None, 0)]
            }
            Road::ThesisChapter3 => file_scenarios(THESIS_SCENARIO, THESIS_SCENARIO_NAME)?,
        };
        Ok(FullCarProblem {
            grids: Default::default(),
            baseline: setup.clone(),
            variables,
            scenarios,
            weights: self.weights,
            limits: Limits {
                available_travel: self.available_travel(setup),
                travel_sigmas: TRAVEL_SIGMAS,
                max_static_sag: None,
            },
        })
    }
}

/// One finished run.
#[derive(Debug, Clone)]
pub struct OptimiseRun {
    /// Counts the tab's runs; the tab shows only its newest.
    pub id: u64,
    pub problem: FullCarProblem,
    pub outcome: Result<FullCarOutcome, String>,
    /// Full-car response on the first scenario's speed, before and after (solved runs only).
    pub frf: Option<(ResponseResult, ResponseResult)>,
    /// The trade-off front of a `P` run (empty for a single run).
    pub front: Vec<ParetoPoint>,
}

/// Solve the comfort/grip front of `problem` in [`PARETO_POINTS`] weightings.
pub fn run_pareto(id: u64, problem: FullCarProblem) -> OptimiseRun {
    match pareto_front(&problem, PARETO_POINTS, &SqpOptions::default(), &mut |_, _, _, _| {}) {
        Ok(front) => {
            let outcome = Ok(front[front.len() / 2].outcome.clone());
            OptimiseRun { id, problem, outcome, frf: None, front }
        }
        Err(e) => OptimiseRun { id, problem, outcome: Err(e.to_string()), frf: None, front: Vec::new() },
    }
}

/// Solve `problem` and, when solved, compute the FRF before and after (at
/// the rounded optimum, the values `a` writes).
pub fn run(id: u64, problem: FullCarProblem) -> OptimiseRun {
    let outcome = optimise(&problem, &SqpOptions::default(), &mut |_, _, _| {}).map_err(|e| e.to_string());
    let chosen = outcome.as_ref().ok().filter(|o| o.status == SolveStatus::Solved).and_then(|o| o.chosen());
    let frf = match (chosen, problem.scenarios.first()) {
        (Some((after, _)), Some(s)) => {
            let before = response::compute(&problem.baseline, ModelKind::Full, &s.run);
            let after = problem
                .setup_at(&after)
                .map_err(|e| e.to_string())
                .and_then(|a| response::compute(&a, ModelKind::Full, &s.run));
            before.ok().zip(after.ok())
        }
        _ => None,
    };
    OptimiseRun { id, problem, outcome, frf, front: Vec::new() }
}

/// The Optimise tab.
#[derive(Debug, Default)]
pub struct OptimiseTab {
    /// `None` until the first setup is seen.
    choices: Option<Choices>,
    selected: usize,
    /// Id of the last submitted run.
    last_run: u64,
    /// Id of the run to show; `None` after accept or discard.
    shown: Option<u64>,
    /// The chosen point of a front.
    point: usize,
}

impl OptimiseTab {
    fn rows(&self, model: &Model) -> Vec<ParamRow> {
        let Some(c) = &self.choices else { return Vec::new() };
        let mut rows: Vec<ParamRow> = c
            .variables
            .iter()
            .map(|(name, on)| ParamRow::new(short_name(name), if *on { "free" } else { "fixed" }))
            .collect();
        let f = c.bound_factor;
        rows.push(ParamRow::new("bounds", format!("1/{f} .. {f} x setup")));
        let (road, class, speed) = match c.road {
            Road::Own => {
                let own = model.setup().scenario.as_ref();
                let class = own.and_then(|r| r.class.clone()).unwrap_or_else(|| "(PSD)".into());
                let speed = own.and_then(|r| r.speed).map_or_else(String::new, |v| format!("{:.0} km/h", v.si() * 3.6));
                ("setup [scenario]".to_string(), class, speed)
            }
            Road::Iso { class, speed_kmh } => {
                ("ISO 8608 (w = 2)".to_string(), class.letter().to_string(), format!("{speed_kmh:.0} km/h"))
            }
            Road::ThesisChapter3 => ("thesis ch. 3 file".to_string(), "(file)".into(), "(file)".into()),
        };
        rows.push(ParamRow::new("road", road));
        rows.push(ParamRow::new("class", class));
        rows.push(ParamRow::new("speed", speed));
        rows.push(ParamRow::new("w comfort", format!("{:.1}", c.weights.comfort)));
        rows.push(ParamRow::new("w grip", format!("{:.1}", c.weights.grip)));
        rows.push(ParamRow::new("w travel", format!("{:.1}", c.weights.travel)));
        let (tf, tr) = c.available_travel(model.setup());
        let source = match (c.travel, bump_stop_travel(model.setup())) {
            (Some(_), _) => "",
            (None, (Some(_), Some(_))) => " (setup)",
            (None, _) => " (default)",
        };
        rows.push(ParamRow::new("travel", format!("{:.0}/{:.0} mm{source}", tf * 1e3, tr * 1e3)));
        rows
    }

    /// Change the selected choice one step up (`up`) or down.
    fn nudge(&mut self, model: &Model, up: bool) {
        let Some(c) = self.choices.as_mut() else { return };
        let dir = if up { 1.0 } else { -1.0 };
        let n = c.variables.len();
        let step_weight = |w: &mut f64| *w = ((*w + 0.1 * dir) * 10.0).round().max(0.0) / 10.0;
        match self.selected {
            i if i < n => c.variables[i].1 = !c.variables[i].1,
            i if i == n => {
                let k = BOUND_FACTORS.iter().position(|f| *f == c.bound_factor).unwrap_or(2) as i64;
                c.bound_factor = BOUND_FACTORS[(k + dir as i64).clamp(0, 4) as usize];
            }
            i if i == n + 1 => {
                let own = model.setup().scenario.is_some();
                c.road = match c.road {
                    Road::Own => Road::Iso { class: RoadClass::C, speed_kmh: 60.0 },
                    Road::Iso { .. } => Road::ThesisChapter3,
                    Road::ThesisChapter3 if own => Road::Own,
                    Road::ThesisChapter3 => Road::Iso { class: RoadClass::C, speed_kmh: 60.0 },
                }
            }
            i if i == n + 2 || i == n + 3 => {
                if let Road::Iso { class, speed_kmh } = &mut c.road {
                    if i == n + 2 {
                        let k = RoadClass::ALL.iter().position(|x| x == class).unwrap_or(2) as i64;
                        *class = RoadClass::ALL[(k + dir as i64).clamp(0, 7) as usize];
                    } else {
                        *speed_kmh = (*speed_kmh + 10.0 * dir).clamp(10.0, 300.0);
                    }
                }
            }
            i if i == n + 4 => step_weight(&mut c.weights.comfort),
            i if i == n + 5 => step_weight(&mut c.weights.grip),
            i if i == n + 6 => step_weight(&mut c.weights.travel),
            _ => {
                let now = c.available_travel(model.setup()).0;
                let mm = ((now * 1e3 / 5.0).round() * 5.0 + 5.0 * dir).clamp(5.0, 200.0);
                c.travel = Some(mm * 1e-3);
            }
        }
    }

    /// The shown run, if it is finished.
    fn shown_run<'a>(&self, model: &'a Model) -> Option<(u64, &'a OptimiseRun)> {
        let id = self.shown?;
        model.worker.result::<OptimiseRun>(TITLE).filter(|(_, r)| r.id == id)
    }

    /// The outcome the table shows and `a` accepts: the chosen point of a
    /// front, else the run's own.
    fn shown_outcome<'a>(&self, run: &'a OptimiseRun) -> Result<&'a FullCarOutcome, &'a str> {
        match run.front.get(self.point.min(run.front.len().saturating_sub(1))) {
            Some(p) => Ok(&p.outcome),
            None => run.outcome.as_ref().map_err(String::as_str),
        }
    }

    fn submit(&mut self, model: &mut Model, front: bool) {
        let Some(c) = &self.choices else { return };
        match model.resolved().and_then(|r| c.problem(r)) {
            Ok(problem) => {
                self.last_run += 1;
                self.shown = Some(self.last_run);
                self.point = PARETO_POINTS / 2;
                let id = self.last_run;
                let job: crate::tui::worker::Job = if front {
                    Box::new(move || Box::new(run_pareto(id, problem)))
                } else {
                    Box::new(move || Box::new(run(id, problem)))
                };
                model.worker.submit(JobKey { tab: TITLE, revision: model.revision }, job);
                let what = if front { "trade-off front" } else { "optimisation" };
                model.info(format!("{what} run {id} submitted to the worker"));
            }
            Err(e) => model.refuse(format!("not run: {e}"), None),
        }
    }

    fn accept(&mut self, model: &mut Model) {
        let Some((revision, run)) = self.shown_run(model) else {
            model.refuse("nothing to accept: run the optimiser first (r)", None);
            return;
        };
        if revision != model.revision {
            model.refuse("not applied: the setup changed since this run; run again (r)", None);
            return;
        }
        let outcome = match self.shown_outcome(run) {
            Ok(o) => o,
            Err(e) => {
                model.refuse(format!("not applied: the run failed: {e}"), None);
                return;
            }
        };
        if outcome.status != SolveStatus::Solved {
            model.refuse(
                format!("not applied: status is {:?} (SQP {:?}), not Solved", outcome.status, outcome.sqp_status),
                None,
            );
            return;
        }
        let Some((values, _)) = outcome.chosen() else {
            model.refuse("not applied: no catalogue point near the optimum meets the constraints", None);
            return;
        };
        let changes = accepted_changes(&run.problem, outcome, &values);
        if changes.is_empty() {
            model.info("optimiser result: every variable stays within half a step of the setup; nothing to change");
            self.shown = None;
        } else if model.set_fields_si("optimiser result", &changes) {
            self.shown = None;
        }
    }
}

/// The edits `a` makes: each variable's rounded value (`values`, the
/// catalogue point) at its setup path, except those the rounding left at
/// the baseline (the file keeps what it had), as the CLI's `--out` writes.
pub fn accepted_changes(problem: &FullCarProblem, outcome: &FullCarOutcome, values: &[f64]) -> Vec<(String, f64)> {
    problem
        .variables
        .iter()
        .zip(values)
        .zip(&outcome.before)
        .filter(|((_, x), b)| x != b)
        .map(|((v, x), _)| (v.setup_path(), *x))
        .collect()
}

/// The run's status (first line: the verdict and what the user can do;
/// then the SQP and Clarabel details), green only when it can be accepted.
fn status_text(
    outcome: Result<&FullCarOutcome, &str>,
    stale: bool,
    front: Option<(usize, usize)>,
) -> Paragraph<'static> {
    let ok = matches!(outcome, Ok(o) if o.status == SolveStatus::Solved);
    let point = front.map_or_else(String::new, |(k, n)| format!("point {} of {n} ([ ] choose), ", k + 1));
    let verdict = match outcome {
        Ok(o) if stale => format!("{:?}, but the setup changed since this run: run again (r)", o.status),
        Ok(o) if ok => format!("{point}{:?}: a accept, x discard", o.status),
        Ok(o) => format!("{:?}, not Solved: cannot accept (x discard)", o.status),
        Err(e) => format!("cannot optimise: {e}"),
    };
    let mut lines = vec![Line::styled(verdict, Style::new().fg(if ok && !stale { Color::Green } else { Color::Red }))];
    if let Ok(o) = outcome {
        let mut details = format!(
            "SQP {:?}, Clarabel {}, {} iterations, {} evaluations, KKT residual {:.1e}",
            o.sqp_status, o.clarabel_status, o.iterations, o.evaluations, o.kkt_residual
        );
        if !o.conflicting.is_empty() {
            details.push_str(&format!("; conflicting: {}", o.conflicting.join(", ")));
        }
        lines.push(Line::raw(details));
    }
    Paragraph::new(lines).wrap(Wrap { trim: true })
}

/// A constraint's value in engineering units: travel and sag in mm, roll
/// gradient in deg/g, others as the optimiser gives them (Hz, -, fraction).
fn constraint_display(name: &str, si: f64) -> String {
    if name.starts_with("travel") || name.starts_with("static_sag") {
        format!("{:.2} mm", si * 1e3)
    } else if name.starts_with("roll_gradient") {
        format!("{:.3} deg/g", si.to_degrees() * 9.80665)
    } else {
        format!("{si:.4}")
    }
}

/// `si` in the dimension's display unit to 4 significant digits (the
/// file keeps 10; the table is for reading).
fn engineering(si: f64, dim: Dimension) -> String {
    format!("{} {}", units::round_significant(dim.to_display(si), 4), dim.display_unit())
}

/// `front_heave_spring` as `F heave spring` (fits the panel's label column).
fn short_name(name: &str) -> String {
    let short = name.replacen("front_", "F ", 1).replacen("rear_", "R ", 1);
    short.replace('_', " ")
}

fn result_rows(run: &OptimiseRun, o: &FullCarOutcome) -> Vec<Row<'static>> {
    let mut rows = Vec::new();
    let after = o.after.as_ref();
    let rounded = o.chosen();
    for (i, v) in run.problem.variables.iter().enumerate() {
        let dim = v.element.dimension();
        rows.push(Row::new(vec![
            v.name.clone(),
            engineering(o.before[i], dim),
            after.map_or("-".into(), |x| engineering(x[i], dim)),
            rounded.as_ref().map_or("-".into(), |(x, _)| {
                if x[i] == o.before[i] { "(unchanged)".into() } else { engineering(x[i], dim) }
            }),
        ]));
    }
    let after_eval = o.evaluation_after.as_ref();
    rows.push(Row::new(vec![
        "objective J".to_string(),
        format!("{:.5}", o.evaluation_before.objective),
        after_eval.map_or("-".into(), |e| format!("{:.5}", e.objective)),
        rounded.as_ref().map_or("-".into(), |(_, j)| format!("{j:.5}")),
    ]));
    let rounded_eval = o.evaluation_chosen();
    for (k, b) in o.evaluation_before.scenarios.iter().enumerate() {
        let a = after_eval.and_then(|e| e.scenarios.get(k));
        let r = rounded_eval.and_then(|e| e.scenarios.get(k));
        rows.push(Row::new(vec![b.name.clone(), String::new(), String::new()]).style(Style::new().fg(Color::Cyan)));
        let mut push = |label: &str, value: &dyn Fn(&crate::optimise::objective::ScenarioMetrics) -> String| {
            rows.push(Row::new(vec![
                format!("  {label}"),
                value(b),
                a.map_or("-".into(), value),
                r.map_or("-".into(), value),
            ]));
        };
        push("a_w Wk RMS [m/s^2]", &|m| format!("{:.4}", m.body_accel_weighted_rms));
        push("tyre load RMS/static F", &|m| format!("{:.4}", m.tyre_load_ratio.0));
        push("tyre load RMS/static R", &|m| format!("{:.4}", m.tyre_load_ratio.1));
        push("travel RMS F [mm]", &|m| format!("{:.2}", m.travel_rms.0 * 1e3));
        push("travel RMS R [mm]", &|m| format!("{:.2}", m.travel_rms.1 * 1e3));
    }
    rows.push(Row::new(vec!["constraint (* active)", "value at end", "bound"]).style(Style::new().fg(Color::Cyan)));
    // Active constraints first (they shape the optimum), each group in the optimiser's order.
    let mut posed: Vec<_> = o.constraints.iter().filter(|c| c.posed).collect();
    posed.sort_by_key(|c| !c.active);
    for c in posed {
        let mark = if c.active { "*" } else { " " };
        rows.push(Row::new(vec![
            format!("{mark} {}", c.name),
            constraint_display(&c.name, c.value),
            constraint_display(&c.name, c.bound),
        ]));
    }
    rows
}

/// Points (comfort, grip) of a front [-].
type FrontPoints = Vec<(f64, f64)>;

/// A front's solved points in (comfort, grip) terms, and the chosen point `k`'s.
fn front_points(front: &[ParetoPoint], k: usize) -> (FrontPoints, FrontPoints) {
    let points = front.iter().filter_map(|p| p.terms.map(|t| (t.comfort, t.grip))).collect();
    let chosen = front.get(k).and_then(|p| p.terms).map(|t| vec![(t.comfort, t.grip)]).unwrap_or_default();
    (points, chosen)
}

/// The front (`points`) with the `chosen` point marked.
fn front_chart<'a>(points: &'a [(f64, f64)], chosen: &'a [(f64, f64)]) -> Chart<'a> {
    let (x0, x1) = super::plot::range(points.iter().map(|p| p.0));
    let (y0, y1) = super::plot::range(points.iter().map(|p| p.1));
    let pad = |a: f64, b: f64| {
        let d = ((b - a) * 0.05).max(1e-12 * b.abs().max(1e-12));
        [a - d, b + d]
    };
    let label = |v: f64| Span::raw(format!("{v:.3e}"));
    let datasets = vec![
        Dataset::default()
            .name("front")
            .marker(Marker::Braille)
            .graph_type(GraphType::Line)
            .style(Style::new().fg(Color::Cyan))
            .data(points),
        Dataset::default()
            .name("chosen")
            .marker(Marker::Block)
            .graph_type(GraphType::Scatter)
            .style(Style::new().fg(Color::Yellow))
            .data(chosen),
    ];
    Chart::new(datasets)
        .block(Block::new().borders(Borders::ALL).title(" grip vs comfort (mean squares, lower is better) "))
        .x_axis(Axis::default().bounds(pad(x0, x1)).labels(vec![label(x0), label(x1)]))
        .y_axis(Axis::default().bounds(pad(y0, y1)).labels(vec![label(y0), label(y1)]))
}

impl Tab for OptimiseTab {
    fn title(&self) -> &'static str {
        TITLE
    }

    fn setup_changed(&mut self, model: &mut Model) {
        let names = layout_variables(model.setup());
        let same_layout = self.choices.as_ref().is_some_and(|c| c.variables.iter().map(|(n, _)| n).eq(names.iter()));
        if !same_layout {
            self.choices = Some(Choices::defaults(model.setup()));
            self.selected = 0;
        }
    }

    fn update(&mut self, model: &mut Model, action: &Action) {
        let rows = self.rows(model).len().max(1);
        let action = match panel_input(&mut self.selected, rows, action) {
            PanelInput::Moved => return,
            PanelInput::Step { up } => return self.nudge(model, up),
            PanelInput::Other(action) => action,
        };
        match action {
            Action::RunOptimisation => self.submit(model, false),
            Action::RunPareto => self.submit(model, true),
            Action::NextParetoPoint | Action::PrevParetoPoint => {
                let n = self.shown_run(model).map_or(0, |(_, r)| r.front.len());
                if n == 0 {
                    model.info("no trade-off front: press P to solve one");
                } else {
                    let up = *action == Action::NextParetoPoint;
                    self.point = if up { (self.point + 1).min(n - 1) } else { self.point.saturating_sub(1) };
                }
            }
            Action::AcceptOptimisation => self.accept(model),
            Action::DiscardOptimisation => match self.shown.take() {
                Some(_) => model.info("optimiser result discarded; the setup is unchanged"),
                None => model.info("no optimiser result to discard"),
            },
            _ => {}
        }
    }

    fn render(&self, model: &Model, frame: &mut Frame, area: Rect) {
        let [left, right] = Layout::horizontal([Constraint::Length(44), Constraint::Min(20)]).areas(area);
        let rows = self.rows(model);
        let [params, plot] =
            Layout::vertical([Constraint::Length(rows.len() as u16 + 2), Constraint::Min(0)]).areas(left);
        render_params(frame, params, "r run", &rows, self.selected);
        let Some(id) = self.shown else {
            let text = "Choose the free elements, bounds, road, weights and travel, then press r to optimise \
                        (full car, trust-region SQP on Clarabel QPs).";
            let hint = Paragraph::new(text).wrap(Wrap { trim: true }).block(Block::new().borders(Borders::ALL));
            frame.render_widget(hint, right);
            return;
        };
        let Some((revision, run)) = self.shown_run(model) else {
            frame.render_widget(Paragraph::new(format!("run {id}: computing...")), right);
            return;
        };
        let [status, table_area] = Layout::vertical([Constraint::Length(3), Constraint::Min(8)]).areas(right);
        let front = (!run.front.is_empty()).then(|| (self.point.min(run.front.len() - 1), run.front.len()));
        frame.render_widget(status_text(self.shown_outcome(run), revision != model.revision, front), status);
        let Ok(outcome) = self.shown_outcome(run) else { return };
        let widths = [Constraint::Length(30), Constraint::Length(13), Constraint::Length(13), Constraint::Length(13)];
        let table = Table::new(result_rows(run, outcome), widths)
            .header(Row::new(vec!["", "before", "continuous", "rounded"]).style(Style::new().fg(Color::Cyan)))
            .block(Block::new().borders(Borders::ALL).title(" before / after "));
        frame.render_widget(table, table_area);
        if let Some((k, _)) = front {
            let (points, chosen) = front_points(&run.front, k);
            frame.render_widget(front_chart(&points, &chosen), plot);
        }
        if let Some((before, after)) = &run.frf {
            let curves: Vec<Curve> = vec![
                (log_points(&before.frequency, &before.body_gain), Color::DarkGray, "before"),
                (log_points(&after.frequency, &after.body_gain), Color::Cyan, "after"),
            ];
            let speed = run.problem.scenarios.first().map_or(0.0, |s| s.run.speed * 3.6);
            let title = format!("body accel / road, {speed:.0} km/h");
            frame.render_widget(chart(&title, "1/s^2", &curves), plot);
        }
    }
}
