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
use crate::optimise::catalogue::CatalogueOutcome;
use crate::optimise::objective::ScenarioMetrics;
use crate::optimise::posing::{bump_stop_travel, file_scenarios, road_scenario};
use crate::optimise::quarter_car_conic::SolveStatus;
use crate::optimise::sqp::SqpOptions;
use crate::optimise::{FullCarOutcome, FullCarProblem, Limits, ObjectiveWeights, Scenario, Variable, optimise};
use crate::road::{ClassLevel, RoadPsd};
use crate::setup::{Setup, SetupDocument};
use crate::units::{self, Dimension};

/// `NAME[=LOW..HIGH[@STEP]]`, comma separated.
fn parse_vars(text: &str) -> Result<Vec<Variable>, CliError> {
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
                    (Some((parse(lo)?, parse(hi)?)), step)
                }
            };
            Ok(Variable::new(name, bounds, step)?)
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

/// Available travel per axle: `--travel`, else each axle's bump-stop gap.
fn available_travel(args: &OptimiseArgs, setup: &Setup) -> Result<(f64, f64), CliError> {
    if let Some(t) = travel_arg(args)? {
        return Ok((t, t));
    }
    let gaps = bump_stop_travel(setup);
    let gap = |front: bool| {
        let gap = if front { gaps.0 } else { gaps.1 };
        gap.ok_or_else(|| {
            CliError::bad(format!(
                "{}: the {} axle has no bump stop; give the available travel with --travel (e.g. --travel 25mm)",
                args.file.display(),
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
    let max_static_sag = args
        .max_sag
        .as_deref()
        .map(|t| units::parse(t, Dimension::Length).map_err(|e| CliError::bad(format!("--max-sag {t}: {e}"))))
        .transpose()?;
    if !(args.travel_sigmas.is_finite() && args.travel_sigmas > 0.0) {
        return Err(CliError::bad(format!("--travel-sigmas {}: must be positive", args.travel_sigmas)));
    }
    Ok(FullCarProblem {
        baseline: crate::kinematics::resolve(setup).map_err(CliError::bad)?,
        variables: parse_vars(&args.vars)?,
        scenarios,
        weights: ObjectiveWeights { comfort: w.comfort, grip: w.road_holding, travel: w.travel },
        limits: Limits {
            available_travel: available_travel(args, setup)?,
            travel_sigmas: args.travel_sigmas,
            max_static_sag,
        },
    })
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

/// The values to use: the catalogue point when steps were given, else the continuous optimum.
fn chosen(outcome: &FullCarOutcome) -> Option<(Vec<f64>, f64)> {
    match &outcome.catalogue {
        Some(c) => c.chosen().map(|(v, j)| (v.to_vec(), j)),
        None => outcome.after.clone().zip(outcome.evaluation_after.as_ref().map(|e| e.objective)),
    }
}

fn metrics_json(m: &ScenarioMetrics) -> Value {
    json!({
        "objective": m.objective,
        "body_accel_weighted_rms": m.body_accel_weighted_rms,
        "tyre_load_ratio_front": m.tyre_load_ratio.0,
        "tyre_load_ratio_rear": m.tyre_load_ratio.1,
        "travel_rms_front": m.travel_rms.0,
        "travel_rms_rear": m.travel_rms.1,
        "lift_off_fraction": m.lift_off_fraction,
    })
}

fn report_json(problem: &FullCarProblem, outcome: &FullCarOutcome, options: &SqpOptions) -> Value {
    let pick = chosen(outcome);
    let after_eval = match &outcome.catalogue {
        Some(_) => outcome.evaluation_catalogue.as_ref(),
        None => outcome.evaluation_after.as_ref(),
    };
    let bounds = problem.bounds().unwrap_or_default();
    let mut variables = Map::new();
    for (i, v) in problem.variables.iter().enumerate() {
        variables.insert(
            v.name.clone(),
            json!({
                "before": outcome.before[i],
                "after": pick.as_ref().map(|(x, _)| x[i]),
                "continuous": outcome.after.as_ref().map(|x| x[i]),
                "bounds": bounds.get(i).map(|(lo, hi)| [*lo, *hi]),
                "step": v.step,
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
    json!({
        "status": status_name(outcome),
        "method": "full_car_sqp",
        "iterations": outcome.iterations,
        "solver_status": outcome.clarabel_status,
        "sqp_status": outcome.sqp_status,
        "kkt_residual": outcome.kkt_residual,
        "kkt_tolerance": options.kkt_tolerance,
        "evaluations": outcome.evaluations,
        "objective_before": outcome.evaluation_before.objective,
        "objective_after": pick.as_ref().map(|(_, j)| *j),
        "objective_continuous": outcome.evaluation_after.as_ref().map(|e| e.objective),
        "variables": variables,
        "constraints": constraints,
        "conflicting_constraints": outcome.conflicting,
        "catalogue": outcome.catalogue,
        "scenarios": scenarios,
    })
}

fn write_table(out: &mut dyn Write, problem: &FullCarProblem, outcome: &FullCarOutcome) -> Result<(), CliError> {
    writeln!(
        out,
        "status: {} (SQP {:?}, {} iterations, Clarabel {}, KKT residual {:.2e})",
        status_name(outcome),
        outcome.sqp_status,
        outcome.iterations,
        outcome.clarabel_status,
        outcome.kkt_residual
    )?;
    if !outcome.conflicting.is_empty() {
        writeln!(out, "conflicting constraints: {}", outcome.conflicting.join(", "))?;
    }
    let pick = chosen(outcome);
    let mut table = Table::new(["variable", "before", "after"]);
    for (i, v) in problem.variables.iter().enumerate() {
        let dim = v.element.dimension();
        table.row([
            v.name.clone(),
            units::format_display(outcome.before[i], dim),
            pick.as_ref().map_or_else(|| "-".to_string(), |(x, _)| units::format_display(x[i], dim)),
        ]);
    }
    table.row([
        "objective".to_string(),
        format!("{:.6}", outcome.evaluation_before.objective),
        pick.as_ref().map_or_else(|| "-".to_string(), |(_, j)| format!("{j:.6}")),
    ]);
    write!(out, "{}", table.render())?;
    let mut t = Table::new(["constraint", "value", "bound", "active"]);
    for c in outcome.constraints.iter().filter(|c| c.posed) {
        t.row([c.name.clone(), format!("{:.6}", c.value), format!("{:.6}", c.bound), c.active.to_string()]);
    }
    write!(out, "{}", t.render())?;
    Ok(())
}

/// Run the full-car optimisation.
pub fn run(args: &OptimiseArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let doc = SetupDocument::load(&args.file)?;
    let problem = problem(args, doc.setup())?;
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
    if let (Some(path), Some((values, _))) = (&args.out, chosen(&outcome)) {
        let mut tuned = doc.clone();
        for (v, x) in problem.variables.iter().zip(&values) {
            tuned.set_quantity(&v.setup_path(), *x, v.element.dimension())?;
        }
        tuned.save(path, args.overwrite)?;
    }
    match args.format {
        OutputFormat::Json => write_json(out, &report_json(&problem, &outcome, &options)),
        OutputFormat::Csv => {
            let pick = chosen(&outcome);
            write_csv(
                out,
                &["variable", "before", "after"],
                problem.variables.iter().enumerate().map(|(i, v)| {
                    let after = pick.as_ref().map(|(x, _)| x[i].to_string()).unwrap_or_default();
                    vec![v.name.clone(), outcome.before[i].to_string(), after]
                }),
            )
        }
        OutputFormat::Table => write_table(out, &problem, &outcome),
    }
}
