//! `setupbench optimise --method sqp` (the default): the full-car problem
//! from the arguments, solved by `optimise::optimise`, reported as JSON,
//! CSV or tables, and optionally written as a new setup.

use std::io::Write;
use std::time::Instant;

use serde_json::{Map, Value, json};

use super::CliError;
use super::format::{OutputFormat, Table, write_csv, write_json};
use super::optimise::{OptimiseArgs, pairs, parse_weights, travel_arg};
use super::road::parse_class;
use super::vehicle_args::speed;
use crate::optimise::catalogue::{CatalogueOutcome, SIGNIFICANT_DIGITS, Step};
use crate::optimise::objective::ScenarioMetrics;
use crate::optimise::pareto::{ParetoPoint, pareto_front};
use crate::optimise::posing::{
    bump_stop_travel, default_step, default_variables, file_scenarios, own_road, road_scenario,
};
use crate::optimise::quarter_car_conic::BoundKind;
use crate::optimise::quarter_car_conic::SolveStatus;
use crate::optimise::sqp::SqpOptions;
use crate::optimise::verify::{ScenarioCheck, verify};
use crate::optimise::{FullCarOutcome, FullCarProblem, Limits, ObjectiveWeights, Scenario, Variable, optimise};
use crate::road::{ClassLevel, RoadPsd};
use crate::setup::{Setup, SetupDocument};
use crate::units::{self, DEG_PER_RAD, Dimension, STANDARD_GRAVITY};

/// `NAME[=LOW..HIGH[@STEP]]`, comma separated; without `--vars`, every
/// element of the layout. Variables without `@STEP` get their default step
/// (`posing::default_step`: the setup's spring catalogue or click map, else
/// 25 lbf/in or 2 %) unless `--continuous`.
fn parse_vars(text: Option<&str>, setup: &Setup, continuous: bool) -> Result<Vec<Variable>, CliError> {
    let Some(text) = text else {
        let mut vars = default_variables(setup);
        if continuous {
            vars.iter_mut().for_each(|v| v.step = None);
        }
        return Ok(vars);
    };
    text.split(',')
        .map(|item| {
            let (name, spec) = match item.split_once('=') {
                None => (item.trim(), None),
                Some((n, s)) => (n.trim(), Some(s.trim())),
            };
            let probe = Variable::new(name, None, None)?;
            let dim = probe.element.dimension();
            let parse = |t: &str| units::parse(t.trim(), dim).map_err(|e| CliError::bad(format!("--vars {item}: {e}")));
            let (bounds, step) = match spec {
                None => (None, None),
                Some(spec) => {
                    let (range, step) = match spec.split_once('@') {
                        Some((r, s)) => (r, Some(parse(s)?)),
                        None => (spec, None),
                    };
                    let (lo, hi) = range.split_once("..").ok_or_else(|| {
                        CliError::bad(format!(
                            "--vars {item}: give NAME=LOW..HIGH or NAME=LOW..HIGH@STEP, \
                             e.g. front_heave_spring=10N/mm..60N/mm@2.5N/mm"
                        ))
                    })?;
                    let (lo, hi) = (parse(lo)?, parse(hi)?);
                    // A catalogue of more than the range bound's steps is a
                    // typo (a step in the wrong unit), refused before posing.
                    if let Some(step) = step
                        && step > 0.0
                        && hi >= lo
                    {
                        super::quantity_arg::range_count(lo, hi, step)
                            .map_err(|e| CliError::bad(format!("--vars {item}: LOW..HIGH@STEP: {e}")))?;
                    }
                    (Some((lo, hi)), step)
                }
            };
            let mut v = Variable::new(name, bounds, step)?;
            if v.step.is_none() && !continuous {
                v.step = Some(default_step(setup, &v));
            }
            Ok(v)
        })
        .collect()
}

/// One `--scenario`: KEY=VALUE list or a scenario file.
fn parse_scenarios(text: &str, index: usize) -> Result<Vec<Scenario>, CliError> {
    if !text.contains('=') {
        let body = std::fs::read_to_string(text).map_err(|e| CliError::bad(format!("--scenario {text}: {e}")))?;
        return file_scenarios(&body, text).map_err(CliError::bad);
    }
    let (mut class, mut gd, mut w, mut v, mut weight, mut name) = (None, None, 2.0, 60.0 / 3.6, 1.0, None);
    let number = |key: &str, value: &str| -> Result<f64, CliError> {
        value
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| CliError::bad(format!("--scenario {text}: {key} = `{value}` is not a number")))
    };
    for (key, value) in pairs("--scenario", text)? {
        match key {
            "class" => class = Some(parse_class(value).map_err(|e| CliError::bad(format!("--scenario {text}: {e}")))?),
            "gd" => gd = Some(number(key, value)?),
            "w" => w = number(key, value)?,
            "speed" => v = speed(value).map_err(|e| CliError::bad(format!("--scenario {text}: {e}")))?,
            "weight" => weight = number(key, value)?,
            "name" => name = Some(value.to_string()),
            _ => {
                return Err(CliError::bad(format!(
                    "--scenario {text}: unknown key `{key}`; allowed: class, gd, w, speed, weight, name"
                )));
            }
        }
    }
    if weight < 0.0 {
        return Err(CliError::bad(format!("--scenario {text}: weight {weight} must be >= 0")));
    }
    let psd = match (class, gd) {
        (Some(c), None) => RoadPsd::from_class(c, ClassLevel::GeometricMean, w),
        (None, Some(g)) => RoadPsd::new(g, w),
        (None, None) => RoadPsd::from_class(crate::road::RoadClass::C, ClassLevel::GeometricMean, w),
        (Some(_), Some(_)) => return Err(CliError::bad(format!("--scenario {text}: give class or gd, not both"))),
    }
    .map_err(|e| CliError::bad(format!("--scenario {text}: {e}")))?;
    Ok(vec![road_scenario(psd, class, v, weight, name, index)])
}

/// Available travel per axle: `--travel`, else each axle's `available_travel`, else its bump-stop gap.
fn available_travel(args: &OptimiseArgs, setup: &Setup) -> Result<(f64, f64), CliError> {
    if let Some(t) = travel_arg(args)? {
        return Ok((t, t));
    }
    let gaps = bump_stop_travel(setup);
    let gap = |front: bool| {
        let gap = if front { gaps.0 } else { gaps.1 };
        gap.ok_or_else(|| {
            CliError::bad(format!(
                "{}: the {} axle has no available_travel and no bump stop; give {}.available_travel in the \
                 setup or --travel (e.g. --travel 25mm)",
                args.file.display(),
                if front { "front" } else { "rear" },
                if front { "front" } else { "rear" }
            ))
        })
    };
    Ok((gap(true)?, gap(false)?))
}

/// The problem the arguments pose.
fn problem(args: &OptimiseArgs, setup: &Setup) -> Result<FullCarProblem, CliError> {
    let w = parse_weights(&args.weights)?;
    let mut scenarios = Vec::new();
    for (i, text) in args.scenario.iter().enumerate() {
        scenarios.extend(parse_scenarios(text, i)?);
    }
    if scenarios.is_empty() {
        // The setup's own road, else class C at 60 km/h.
        scenarios.push(own_road(setup).map_err(|e| CliError::bad(format!("{}: {e}", args.file.display())))?);
    }
    let max_static_sag = args
        .max_sag
        .as_deref()
        .map(|t| units::parse(t, Dimension::Length).map_err(|e| CliError::bad(format!("--max-sag {t}: {e}"))))
        .transpose()?;
    if !(args.travel_sigmas.is_finite() && args.travel_sigmas > 0.0) {
        return Err(CliError::bad(format!("--travel-sigmas {}: must be positive", args.travel_sigmas)));
    }
    Ok(FullCarProblem {
        grids: Default::default(),
        baseline: crate::kinematics::resolve(setup).map_err(CliError::bad)?,
        variables: parse_vars(args.vars.as_deref(), setup, args.continuous)?,
        scenarios,
        weights: ObjectiveWeights { comfort: w.comfort, grip: w.road_holding, travel: w.travel },
        limits: Limits {
            available_travel: available_travel(args, setup)?,
            travel_sigmas: args.travel_sigmas,
            max_static_sag,
        },
    })
}

fn solve_status_name(status: SolveStatus) -> &'static str {
    match status {
        SolveStatus::Solved => "solved",
        SolveStatus::Infeasible => "infeasible",
        SolveStatus::Unbounded => "unbounded",
        SolveStatus::NotSolved => "not_solved",
    }
}

fn status_name(outcome: &FullCarOutcome) -> &'static str {
    match (outcome.status, &outcome.catalogue) {
        (SolveStatus::Solved, Some(CatalogueOutcome::Infeasible { .. })) => "catalogue_infeasible",
        (SolveStatus::Solved, _) => "solved",
        (SolveStatus::Infeasible, _) => "infeasible",
        (SolveStatus::Unbounded, _) => "unbounded",
        (SolveStatus::NotSolved, _) => "not_solved",
    }
}

fn metrics_json(m: &ScenarioMetrics) -> Value {
    json!({
        "objective": m.objective,
        "terms": m.terms,
        "body_accel_weighted_rms": m.body_accel_weighted_rms,
        "tyre_load_ratio_front": m.tyre_load_ratio.0,
        "tyre_load_ratio_rear": m.tyre_load_ratio.1,
        "travel_rms_front": m.travel_rms.0,
        "travel_rms_rear": m.travel_rms.1,
        "lift_off_fraction": m.lift_off_fraction,
    })
}

fn bound_name(kind: Option<BoundKind>) -> Option<&'static str> {
    kind.map(|k| if k == BoundKind::Min { "min" } else { "max" })
}

fn step_json(step: &Option<Step>) -> Value {
    match step {
        Some(Step::Multiple(s)) => json!({"multiple": s}),
        Some(Step::Ratio(r)) => json!({"ratio": r}),
        Some(Step::Values(v)) => json!({"values": v}),
        None => Value::Null,
    }
}

fn report_json(problem: &FullCarProblem, outcome: &FullCarOutcome, options: &SqpOptions) -> Value {
    let pick = outcome.chosen();
    let after_eval = outcome.evaluation_chosen();
    let bounds = problem.bounds().unwrap_or_default();
    let mut variables = Map::new();
    for (i, v) in problem.variables.iter().enumerate() {
        variables.insert(
            v.name.clone(),
            json!({
                "before": outcome.before[i],
                "after": pick.as_ref().map(|(x, _)| x[i]),
                "continuous": outcome.after.as_ref().map(|x| x[i]),
                "moved": pick.as_ref().map(|(x, _)| x[i] != outcome.before[i]),
                "bounds": bounds.get(i).map(|(lo, hi)| [*lo, *hi]),
                "at_bound": bound_name(outcome.on_bound.get(i).copied().flatten()),
                "step": step_json(&v.step),
                "setup_path": v.setup_path(),
            }),
        );
    }
    let mut constraints = Map::new();
    for c in &outcome.constraints {
        constraints.insert(
            c.name.clone(),
            json!({"value": c.value, "bound": c.bound, "kind": c.kind, "active": c.active, "posed": c.posed,
                   "multiplier": c.multiplier}),
        );
    }
    let scenarios: Vec<Value> = problem
        .scenarios
        .iter()
        .enumerate()
        .map(|(i, s)| {
            json!({
                "name": s.name,
                "weight": s.weight,
                "speed": s.run.speed,
                "gd_n0": s.run.psd.gd_n0,
                "w": s.run.psd.w,
                "before": metrics_json(&outcome.evaluation_before.scenarios[i]),
                "after": after_eval.map(|e| metrics_json(&e.scenarios[i])),
            })
        })
        .collect();
    let continuous = outcome.evaluation_after.as_ref().map(|e| e.objective);
    json!({
        "status": status_name(outcome),
        "method": "full_car_sqp",
        "iterations": outcome.iterations,
        "solver_status": outcome.clarabel_status,
        "sqp_status": outcome.sqp_status,
        "kkt_residual": outcome.kkt_residual,
        "kkt_tolerance": options.kkt_tolerance,
        "evaluations": outcome.evaluations,
        "gradient_evaluations": outcome.gradient_evaluations,
        "objective_before": outcome.evaluation_before.objective,
        "objective_after": pick.as_ref().map(|(_, j)| *j),
        "objective_continuous": continuous,
        "rounding_cost": pick.as_ref().zip(continuous).map(|((_, j), c)| j - c),
        "limited_by": outcome.limiting,
        "variables": variables,
        "constraints": constraints,
        "conflicting_constraints": outcome.conflicting,
        "catalogue": outcome.catalogue,
        "scenarios": scenarios,
    })
}

/// Display unit and factor (display = SI x factor) of a constraint's quantity.
fn constraint_unit(name: &str) -> (&'static str, f64) {
    if name.starts_with("ride_frequency") {
        ("Hz", 1.0)
    } else if name.starts_with("roll_gradient") {
        ("deg/g", DEG_PER_RAD * STANDARD_GRAVITY)
    } else if name.starts_with("lltd") {
        ("%", 100.0)
    } else if name.starts_with("static_sag") || name.starts_with("travel") {
        ("mm", 1e3)
    } else {
        ("-", 1.0)
    }
}

fn write_table(out: &mut dyn Write, problem: &FullCarProblem, outcome: &FullCarOutcome) -> Result<(), CliError> {
    writeln!(
        out,
        "status: {} (SQP {:?}, {} iterations, Clarabel {}, KKT residual {:.2e}; {} evaluations, {} with gradient)",
        status_name(outcome),
        outcome.sqp_status,
        outcome.iterations,
        outcome.clarabel_status,
        outcome.kkt_residual,
        outcome.evaluations,
        outcome.gradient_evaluations
    )?;
    if !outcome.conflicting.is_empty() {
        writeln!(out, "conflicting constraints: {}", outcome.conflicting.join(", "))?;
    }
    if let Some(name) = &outcome.limiting {
        writeln!(out, "limited by: {name}")?;
    }
    let pick = outcome.chosen();
    let mut table = Table::new(["variable", "before", "continuous", "after", "step", "at bound"]);
    let show = |x: Option<f64>, dim| x.map_or_else(|| "-".to_string(), |x| units::format_display(x, dim));
    for (i, v) in problem.variables.iter().enumerate() {
        let dim = v.element.dimension();
        let after = pick.as_ref().map(|(x, _)| x[i]);
        let moved = after.is_some_and(|a| a != outcome.before[i]);
        table.row([
            v.name.clone(),
            units::format_display(outcome.before[i], dim),
            show(outcome.after.as_ref().map(|x| x[i]), dim),
            if after.is_some() && !moved { "(unchanged)".to_string() } else { show(after, dim) },
            match &v.step {
                Some(Step::Multiple(s)) => units::format_display(units::round_significant(*s, 4), dim),
                Some(Step::Ratio(r)) => format!("{} %", r * 100.0),
                Some(Step::Values(list)) => format!("{} values", list.len()),
                None => "-".to_string(),
            },
            bound_name(outcome.on_bound.get(i).copied().flatten()).unwrap_or("").to_string(),
        ]);
    }
    let objective = |x: Option<f64>| x.map_or_else(|| "-".to_string(), |j| format!("{j:.6}"));
    let continuous = outcome.evaluation_after.as_ref().map(|e| e.objective);
    table.row([
        "objective".to_string(),
        objective(Some(outcome.evaluation_before.objective)),
        objective(continuous),
        objective(pick.as_ref().map(|(_, j)| *j)),
        String::new(),
        String::new(),
    ]);
    write!(out, "{}", table.render())?;
    if let (Some((_, j)), Some(c)) = (&pick, continuous) {
        writeln!(out, "rounding to the steps costs {:.6} ({:.2} % of the continuous gain)", j - c, {
            let gain = outcome.evaluation_before.objective - c;
            if gain > 0.0 { 100.0 * (j - c) / gain } else { 0.0 }
        })?;
    }
    let mut t = Table::new(["constraint [unit]", "value", "bound", "active"]);
    for c in outcome.constraints.iter().filter(|c| c.posed) {
        let (unit, factor) = constraint_unit(&c.name);
        t.row([
            format!("{} [{unit}]", c.name),
            format!("{:.4}", c.value * factor),
            format!("{:.4}", c.bound * factor),
            if c.active { "* active".to_string() } else { String::new() },
        ]);
    }
    write!(out, "{}", t.render())?;
    Ok(())
}

fn write_verification(out: &mut dyn Write, checks: &[ScenarioCheck]) -> Result<(), CliError> {
    for c in checks {
        writeln!(out, "time-domain check, {} ({} roads of {} km):", c.scenario, c.seeds.len(), c.length / 1e3)?;
        let mut t = Table::new(["metric", "predicted change", "simulated change", "std error", "agrees"]);
        for m in &c.metrics {
            t.row([
                m.name.clone(),
                format!("{:.4e}", m.predicted),
                format!("{:.4e}", m.simulated),
                format!("{:.1e}", m.standard_error),
                if m.agrees { "yes".to_string() } else { format!("NO ({:.1} %)", 100.0 * m.disagreement) },
            ]);
        }
        write!(out, "{}", t.render())?;
    }
    Ok(())
}

fn warn_disagreements(checks: &[ScenarioCheck]) {
    for c in checks {
        for m in c.metrics.iter().filter(|m| !m.agrees) {
            eprintln!(
                "optimise: warning: {} {}: the time domain changes it by {:.4e} +- {:.1e}, the prediction says {:.4e} \
                 ({:.1} % apart; a wheel lifting off leaves the linear model)",
                c.scenario,
                m.name,
                m.simulated,
                m.standard_error,
                m.predicted,
                100.0 * m.disagreement
            );
        }
    }
}

/// Write the chosen values: a variable that stayed at its baseline is left
/// untouched, the others get at most 4 significant digits.
fn write_setup(
    args: &OptimiseArgs,
    doc: &SetupDocument,
    problem: &FullCarProblem,
    values: &[f64],
    before: &[f64],
) -> Result<(), CliError> {
    let Some(path) = &args.out else { return Ok(()) };
    let mut tuned = doc.clone();
    for ((v, x), b) in problem.variables.iter().zip(values).zip(before) {
        if x != b {
            tuned.set_quantity(
                &v.setup_path(),
                units::round_significant(*x, SIGNIFICANT_DIGITS),
                v.element.dimension(),
            )?;
        }
    }
    tuned.save(path, args.force)?;
    Ok(())
}

fn pareto_json(problem: &FullCarProblem, front: &[ParetoPoint]) -> Value {
    let names = |values: Option<&[f64]>| -> Value {
        values.map_or(Value::Null, |x| {
            Value::Object(problem.variables.iter().zip(x).map(|(v, x)| (v.name.clone(), json!(x))).collect())
        })
    };
    let points: Vec<Value> = front
        .iter()
        .map(|p| {
            json!({
                // The front is the continuous one: its status is the solve's.
                "status": solve_status_name(p.outcome.status),
                "weights": p.weights,
                "terms": p.terms,
                "variables": names(p.outcome.after.as_deref()),
                "catalogue_variables": names(p.outcome.chosen().as_ref().map(|(x, _)| x.as_slice())),
                "dominated": p.dominated,
                "limited_by": p.outcome.limiting,
                "iterations": p.outcome.iterations,
                "evaluations": p.outcome.evaluations,
                "gradient_evaluations": p.outcome.gradient_evaluations,
            })
        })
        .collect();
    json!({ "method": "full_car_sqp", "pareto": points })
}

fn run_pareto(args: &OptimiseArgs, problem: &FullCarProblem, n: usize, out: &mut dyn Write) -> Result<(), CliError> {
    let quiet = args.format == OutputFormat::Json;
    let start = Instant::now();
    let mut progress = |point: usize, iteration: usize, _: f64, _: f64| {
        if !quiet && start.elapsed().as_secs_f64() > 1.0 && iteration == 1 {
            eprintln!("optimise: pareto point {} of {n}", point + 1);
        }
    };
    let front = pareto_front(problem, n, &SqpOptions::default(), &mut progress)?;
    let mut header = vec![
        "point".to_string(),
        "status".into(),
        "grip weight share".into(),
        "comfort".into(),
        "grip".into(),
        "travel".into(),
    ];
    header.extend(problem.variables.iter().map(|v| v.name.clone()));
    let rows: Vec<Vec<String>> = front
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let t = (k as f64 + 0.5) / n as f64;
            let mut row = vec![(k + 1).to_string(), solve_status_name(p.outcome.status).to_string(), format!("{t:.3}")];
            row.extend([p.terms.map(|t| t.comfort), p.terms.map(|t| t.grip), p.terms.map(|t| t.travel)].map(|x| {
                x.map_or_else(String::new, |x| {
                    if args.format == OutputFormat::Csv { x.to_string() } else { format!("{x:.4e}") }
                })
            }));
            for (i, v) in problem.variables.iter().enumerate() {
                let x = p.outcome.after.as_ref().map(|x| x[i]);
                row.push(x.map_or_else(String::new, |x| match args.format {
                    OutputFormat::Csv => x.to_string(),
                    _ => units::format_display(units::round_significant(x, 4), v.element.dimension()),
                }));
            }
            row
        })
        .collect();
    match args.format {
        OutputFormat::Json => write_json(out, &pareto_json(problem, &front)),
        OutputFormat::Csv => {
            let header: Vec<&str> = header.iter().map(String::as_str).collect();
            write_csv(out, &header, rows)
        }
        OutputFormat::Table => {
            writeln!(
                out,
                "comfort vs grip, {n} weightings (terms: mean squares, lower is better; travel held by its constraint)"
            )?;
            let mut t = Table::new(header);
            for r in rows {
                t.row(r);
            }
            write!(out, "{}", t.render())?;
            Ok(())
        }
    }
}

/// Run the full-car optimisation.
pub fn run(args: &OptimiseArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let doc = SetupDocument::load(&args.file)?;
    let problem = problem(args, doc.setup())?;
    if let Some(n) = args.pareto {
        if n == 0 {
            return Err(CliError::bad("--pareto 0: give the number of weightings, at least 1"));
        }
        return run_pareto(args, &problem, n, out);
    }
    let options = SqpOptions::default();
    let start = Instant::now();
    let quiet = args.format == OutputFormat::Json;
    let mut progress = |iteration: usize, objective: f64, violation: f64| {
        if !quiet && start.elapsed().as_secs_f64() > 1.0 {
            eprintln!(
                "optimise: iteration {iteration}, objective {objective:.6} of baseline, violation {violation:.2e}"
            );
        }
    };
    let outcome = optimise(&problem, &options, &mut progress)?;
    let checks = match (outcome.chosen(), outcome.evaluation_chosen()) {
        (Some((values, _)), Some(predicted)) if args.verify > 0 => {
            write_setup(args, &doc, &problem, &values, &outcome.before)?;
            let checks = verify(&problem, &values, &outcome.evaluation_before, predicted, args.verify)?;
            warn_disagreements(&checks);
            checks
        }
        (Some((values, _)), _) => {
            write_setup(args, &doc, &problem, &values, &outcome.before)?;
            Vec::new()
        }
        _ => Vec::new(),
    };
    match args.format {
        OutputFormat::Json => {
            let mut report = report_json(&problem, &outcome, &options);
            report["verify"] = json!(checks);
            write_json(out, &report)
        }
        OutputFormat::Csv => {
            let pick = outcome.chosen();
            write_csv(
                out,
                &["variable", "before", "continuous", "after"],
                problem.variables.iter().enumerate().map(|(i, v)| {
                    let after = pick.as_ref().map(|(x, _)| x[i].to_string()).unwrap_or_default();
                    let continuous = outcome.after.as_ref().map(|x| x[i].to_string()).unwrap_or_default();
                    vec![v.name.clone(), outcome.before[i].to_string(), continuous, after]
                }),
            )
        }
        OutputFormat::Table => {
            write_table(out, &problem, &outcome)?;
            write_verification(out, &checks)
        }
    }
}
