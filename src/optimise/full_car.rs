//! The full-car optimisation: a [`FullCarProblem`] solved by the
//! trust-region SQP ([`super::sqp`]) on the spectral objective
//! ([`super::objective`]), then rounded to the catalogue where steps are
//! given ([`super::catalogue`]).
//!
//! Scaling: variable i is x_i = v_i / v_i,baseline (bounds likewise), the
//! objective is J / J_baseline, each constraint its relative violation
//! (`ConstraintValue::scaled`). A constraint no chosen variable moves (a
//! relative change below 1e-9 when each variable is raised by 10 %) is not
//! posed to the SQP; it is reported with `posed = false`.
//!
//! Infeasible sets: when the SQP ends at a stationary point of the
//! violation, the conflicting constraints are those still violated there
//! together with the constraints and variable bounds whose multipliers are
//! positive (they are what stops the violation from shrinking).

use super::OptimiseError;
use super::catalogue::{CatalogueOutcome, round_to_catalogue};
use super::objective::{Evaluation, OBJECTIVE_POINTS, evaluate};
use super::problem::FullCarProblem;
use super::quarter_car_conic::{BoundKind, SolveStatus};
use super::sqp::{self, SqpOptions, SqpStatus};

/// Constraint at the reported point, with its SQP role.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ConstraintReport {
    pub name: String,
    /// Value [SI of the quantity].
    pub value: f64,
    /// Bound [same unit].
    pub bound: f64,
    pub kind: BoundKind,
    /// Within 1e-5 (relative) of the bound, or with a positive multiplier.
    pub active: bool,
    /// Whether any chosen variable moves it (only posed constraints are enforced).
    pub posed: bool,
    /// QP multiplier at the solution [-, per unit scaled violation].
    pub multiplier: f64,
}

/// What the full-car optimisation found.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FullCarOutcome {
    pub status: SolveStatus,
    pub sqp_status: SqpStatus,
    pub iterations: usize,
    /// Clarabel's status of the last QP subproblem.
    pub clarabel_status: String,
    /// Lagrangian-gradient residual at the end [scaled].
    pub kkt_residual: f64,
    pub evaluations: usize,
    /// Variable values at the baseline [SI].
    pub before: Vec<f64>,
    /// Continuous optimum [SI]; `None` unless solved.
    pub after: Option<Vec<f64>>,
    pub evaluation_before: Evaluation,
    pub evaluation_after: Option<Evaluation>,
    /// Constraints at the optimum (or at the last point when not solved).
    pub constraints: Vec<ConstraintReport>,
    /// Names of the conflicting constraints when infeasible.
    pub conflicting: Vec<String>,
    /// Rounding to the catalogue, when any variable has a step.
    pub catalogue: Option<CatalogueOutcome>,
    /// Evaluation at the catalogue point, when one was found.
    pub evaluation_catalogue: Option<Evaluation>,
}

/// Relative closeness to a bound that counts as active [-].
const ACTIVE_TOLERANCE: f64 = 1e-5;

/// Solve `problem`; `progress(iteration, objective / objective_before, violation)`.
pub fn optimise(
    problem: &FullCarProblem,
    options: &SqpOptions,
    progress: &mut dyn FnMut(usize, f64, f64),
) -> Result<FullCarOutcome, OptimiseError> {
    problem.check()?;
    let base = problem.baseline_values()?;
    let bounds = problem.bounds()?;
    let points = OBJECTIVE_POINTS;
    let before = evaluate(problem, &base, points)?;
    let j0 = before.objective;
    if !(j0.is_finite() && j0 > 0.0) {
        return Err(OptimiseError::BadParameter { name: "objective at the baseline".into(), value: j0 });
    }
    // Which constraints the variables move.
    let g0: Vec<f64> = before.constraints.iter().map(|c| c.scaled()).collect();
    let mut posed = vec![false; g0.len()];
    for i in 0..base.len() {
        let mut v = base.clone();
        v[i] *= 1.1;
        let e = evaluate(problem, &v, points)?;
        for (k, c) in e.constraints.iter().enumerate() {
            if (c.scaled() - g0[k]).abs() > 1e-9 * (1.0 + g0[k].abs()) {
                posed[k] = true;
            }
        }
        if e.objective == j0 {
            return Err(OptimiseError::UnsupportedVariable {
                name: problem.variables[i].name.clone(),
                reason: "it does not change the objective (a [dampers] curve overrides the linear coefficient?)".into(),
            });
        }
    }
    let posed_index: Vec<usize> = (0..posed.len()).filter(|&k| posed[k]).collect();
    let scale = |v: &[f64]| -> Vec<f64> { v.iter().zip(&base).map(|(a, b)| a / b).collect() };
    let unscale = |x: &[f64]| -> Vec<f64> { x.iter().zip(&base).map(|(a, b)| a * b).collect() };
    let scaled_eval = |x: &[f64]| -> Result<Vec<f64>, OptimiseError> {
        let e = evaluate(problem, &unscale(x), points)?;
        let mut out = vec![e.objective / j0];
        out.extend(posed_index.iter().map(|&k| e.constraints[k].scaled()));
        Ok(out)
    };
    let scaled_bounds: Vec<(f64, f64)> = bounds.iter().zip(&base).map(|((lo, hi), b)| (lo / b, hi / b)).collect();
    let outcome = sqp::solve(&scaled_eval, &scale(&base), &scaled_bounds, options, progress)?;
    let values = unscale(&outcome.x);
    let at_end = evaluate(problem, &values, points)?;
    let mut multipliers = vec![0.0; posed.len()];
    for (j, &k) in posed_index.iter().enumerate() {
        multipliers[k] = outcome.multipliers[j];
    }
    let constraints: Vec<ConstraintReport> = at_end
        .constraints
        .iter()
        .enumerate()
        .map(|(k, c)| ConstraintReport {
            name: c.name.clone(),
            value: c.value,
            bound: c.bound,
            kind: c.kind,
            active: posed[k] && (c.scaled().abs() <= ACTIVE_TOLERANCE || multipliers[k] > 1e-6),
            posed: posed[k],
            multiplier: multipliers[k],
        })
        .collect();
    let status = match outcome.status {
        SqpStatus::Solved => SolveStatus::Solved,
        SqpStatus::Infeasible => SolveStatus::Infeasible,
        _ => SolveStatus::NotSolved,
    };
    let mut conflicting = Vec::new();
    if status == SolveStatus::Infeasible {
        for (k, c) in at_end.constraints.iter().enumerate() {
            if posed[k] && (c.scaled() > options.feasibility_tolerance || multipliers[k] > 1e-6) {
                conflicting.push(c.name.clone());
            }
        }
        for (v, (lo, hi)) in problem.variables.iter().zip(&outcome.bound_multipliers) {
            if *lo > 1e-6 {
                conflicting.push(format!("{}_min", v.name));
            }
            if *hi > 1e-6 {
                conflicting.push(format!("{}_max", v.name));
            }
        }
    }
    let solved = status == SolveStatus::Solved;
    let steps: Vec<Option<f64>> = problem.variables.iter().map(|v| v.step).collect();
    let catalogue = if solved && steps.iter().any(Option::is_some) {
        let check = |v: &[f64]| -> Result<(f64, bool), OptimiseError> {
            let e = evaluate(problem, v, points)?;
            let feasible = posed_index.iter().all(|&k| e.constraints[k].scaled() <= options.feasibility_tolerance);
            Ok((e.objective, feasible))
        };
        Some(round_to_catalogue(&values, &steps, &bounds, &check)?)
    } else {
        None
    };
    let evaluation_catalogue =
        catalogue.as_ref().and_then(|c| c.chosen()).map(|(v, _)| evaluate(problem, v, points)).transpose()?;
    Ok(FullCarOutcome {
        status,
        sqp_status: outcome.status,
        iterations: outcome.iterations,
        clarabel_status: outcome.clarabel_status,
        kkt_residual: outcome.kkt_residual,
        evaluations: outcome.evaluations + base.len() + 1,
        before: base,
        after: solved.then(|| values.clone()),
        evaluation_before: before,
        evaluation_after: solved.then_some(at_end),
        constraints,
        conflicting,
        catalogue,
        evaluation_catalogue,
    })
}
