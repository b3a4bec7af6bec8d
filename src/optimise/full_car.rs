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
use super::gradient::Linearisation;
use super::objective::{Evaluation, OBJECTIVE_POINTS, evaluate, evaluate_with_gradient};
use super::problem::FullCarProblem;
use super::quarter_car_conic::{BoundKind, SolveStatus};
use super::sqp::{self, SqpOptions, SqpStatus};

/// Constraint at the reported point, with its SQP role.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ConstraintReport {
    /// Constraint name, e.g. `ride_frequency_front_min`, `travel_rear[Class C 60 km/h]`.
    pub name: String,
    /// Value [SI of the quantity].
    pub value: f64,
    /// Bound [same unit].
    pub bound: f64,
    /// Minimum or maximum.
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
    /// Solved, infeasible or not solved.
    pub status: SolveStatus,
    /// How the SQP ended.
    pub sqp_status: SqpStatus,
    /// SQP iterations.
    pub iterations: usize,
    /// Clarabel's status of the last QP subproblem.
    pub clarabel_status: String,
    /// Lagrangian-gradient residual at the end [scaled].
    pub kkt_residual: f64,
    /// Objective/constraint evaluations (values only): SQP trial points,
    /// the baseline and the catalogue search.
    pub evaluations: usize,
    /// Evaluations with the analytic gradient (one per accepted SQP point,
    /// and one at the baseline to find the posed constraints).
    pub gradient_evaluations: usize,
    /// Variable values at the baseline [SI].
    pub before: Vec<f64>,
    /// Continuous optimum [SI]; `None` unless solved.
    pub after: Option<Vec<f64>>,
    /// Objective, metrics and constraints at the baseline.
    pub evaluation_before: Evaluation,
    /// The same at the continuous optimum (`None` unless solved).
    pub evaluation_after: Option<Evaluation>,
    /// Constraints at the optimum (or at the last point when not solved).
    pub constraints: Vec<ConstraintReport>,
    /// Names of the conflicting constraints when infeasible.
    pub conflicting: Vec<String>,
    /// Rounding to the catalogue, when any variable has a step.
    pub catalogue: Option<CatalogueOutcome>,
    /// Evaluation at the catalogue point, when one was found.
    pub evaluation_catalogue: Option<Evaluation>,
    /// Per variable: the bound the continuous optimum sits on (within
    /// 1e-6 relative), if any.
    pub on_bound: Vec<Option<BoundKind>>,
    /// The posed constraint or variable bound (`NAME_min`/`NAME_max`) with
    /// the largest multiplier at the optimum: what limits the result.
    pub limiting: Option<String>,
}

impl FullCarOutcome {
    /// The values to use [SI] and their objective: the catalogue point when
    /// any variable has a step, else the continuous optimum.
    pub fn chosen(&self) -> Option<(Vec<f64>, f64)> {
        match &self.catalogue {
            Some(c) => c.chosen().map(|(v, j)| (v.to_vec(), j)),
            None => self.after.clone().zip(self.evaluation_after.as_ref().map(|e| e.objective)),
        }
    }

    /// Evaluation at the chosen values.
    pub fn evaluation_chosen(&self) -> Option<&Evaluation> {
        match &self.catalogue {
            Some(_) => self.evaluation_catalogue.as_ref(),
            None => self.evaluation_after.as_ref(),
        }
    }
}

/// Relative closeness to a bound that counts as active [-].
const ACTIVE_TOLERANCE: f64 = 1e-5;

/// When no neighbouring catalogue point is feasible (coarse spring steps
/// move the ride frequencies, and the dampers must follow them further than
/// one of their own steps): round the springs (multiple steps, or a
/// listed spring catalogue) to their catalogue, hold them there, and solve again for the other variables,
/// which are then rounded to their own steps. `None` if that fails too.
fn round_coarse_then_resolve(
    problem: &FullCarProblem,
    values: &[f64],
    base: &[f64],
    options: &SqpOptions,
) -> Result<Option<CatalogueOutcome>, OptimiseError> {
    use super::catalogue::Step;
    let n = values.len();
    // Coarse: multiples of a step (a spring catalogue, or any `@STEP`), and
    // springs rounded to a listed catalogue; dampers on ratio steps or a
    // click map follow the springs.
    let coarse_step = |v: &super::problem::Variable| match &v.step {
        Some(Step::Multiple(_)) => true,
        Some(Step::Values(_)) => v.element.is_spring(),
        _ => false,
    };
    let coarse: Vec<usize> = (0..n).filter(|&i| coarse_step(&problem.variables[i])).collect();
    if coarse.is_empty() || coarse.len() == n {
        return Ok(None);
    }
    let mut point = values.to_vec();
    for &i in &coarse {
        if let Some(step) = &problem.variables[i].step {
            point[i] = step.nearest(values[i], base[i]);
        }
    }
    let held = problem
        .baseline
        .edited(|s| {
            for &i in &coarse {
                problem.variables[i].set(s, point[i]);
            }
        })
        .map_err(|e| OptimiseError::Model(crate::dynamics::model::ModelError::from(e)))?;
    let rest: Vec<usize> = (0..n).filter(|i| !coarse.contains(i)).collect();
    let sub = FullCarProblem {
        baseline: held,
        variables: rest.iter().map(|&i| problem.variables[i].clone()).collect(),
        ..problem.clone()
    };
    let out = optimise(&sub, options, &mut |_, _, _| {})?;
    let Some((sub_values, objective)) = out.chosen() else { return Ok(None) };
    for (&i, x) in rest.iter().zip(sub_values) {
        point[i] = x;
    }
    Ok(Some(CatalogueOutcome::Neighbour { values: point, objective, checked: out.evaluations }))
}

/// Solve `problem` from its baseline; `progress(iteration, objective /
/// objective_before, violation)`.
pub fn optimise(
    problem: &FullCarProblem,
    options: &SqpOptions,
    progress: &mut dyn FnMut(usize, f64, f64),
) -> Result<FullCarOutcome, OptimiseError> {
    optimise_from(problem, None, options, progress)
}

/// Solve `problem` starting from `start` [SI] (a warm start, e.g. a
/// neighbour's optimum) or from the baseline when `None`. Scaling, posed
/// constraints and the reported `before` stay those of the baseline.
pub fn optimise_from(
    problem: &FullCarProblem,
    start: Option<&[f64]>,
    options: &SqpOptions,
    progress: &mut dyn FnMut(usize, f64, f64),
) -> Result<FullCarOutcome, OptimiseError> {
    problem.check()?;
    let base = problem.baseline_values()?;
    let bounds = problem.bounds()?;
    let points = OBJECTIVE_POINTS;
    let (before, gradient) = evaluate_with_gradient(problem, &base, points)?;
    let j0 = before.objective;
    if !(j0.is_finite() && j0 > 0.0) {
        return Err(OptimiseError::BadParameter { name: "objective at the baseline".into(), value: j0 });
    }
    // Which constraints the variables move: a change of more than 1e-9
    // (relative) when a variable is raised by 10 %, to first order.
    let g0: Vec<f64> = before.constraints.iter().map(|c| c.scaled()).collect();
    let scaled_derivative = |c: &super::objective::ConstraintValue| -> f64 {
        let sign = if c.kind == BoundKind::Max { 1.0 } else { -1.0 };
        sign / c.bound.abs().max(1e-12)
    };
    let posed: Vec<bool> = before
        .constraints
        .iter()
        .zip(&gradient.constraints)
        .zip(&g0)
        .map(|((c, row), g)| {
            row.iter().zip(&base).any(|(d, b)| (0.1 * d * b * scaled_derivative(c)).abs() > 1e-9 * (1.0 + g.abs()))
        })
        .collect();
    for (i, d) in gradient.objective.iter().enumerate() {
        if *d == 0.0 {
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
    // d(J / J0)/dx_i = b_i dJ/dv_i / J0; d g_k / dx_i = b_i (+-1 / |bound|) d value_k / dv_i.
    let scaled_linearise = |x: &[f64]| -> Result<Linearisation, OptimiseError> {
        let (e, g) = evaluate_with_gradient(problem, &unscale(x), points)?;
        let mut values = vec![e.objective / j0];
        values.extend(posed_index.iter().map(|&k| e.constraints[k].scaled()));
        let mut jacobian = vec![g.objective.iter().zip(&base).map(|(d, b)| d * b / j0).collect::<Vec<f64>>()];
        for &k in &posed_index {
            let s = scaled_derivative(&e.constraints[k]);
            jacobian.push(g.constraints[k].iter().zip(&base).map(|(d, b)| s * d * b).collect());
        }
        Ok(Linearisation { values, jacobian })
    };
    let scaled_bounds: Vec<(f64, f64)> = bounds.iter().zip(&base).map(|((lo, hi), b)| (lo / b, hi / b)).collect();
    let x0 = scale(start.unwrap_or(&base));
    let outcome = sqp::solve(&scaled_eval, Some(&scaled_linearise), &x0, &scaled_bounds, options, progress)?;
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
    let steps: Vec<_> = problem.variables.iter().map(|v| v.step.clone()).collect();
    let catalogue = if solved && steps.iter().any(Option::is_some) {
        let check = |v: &[f64]| -> Result<(f64, bool), OptimiseError> {
            let e = evaluate(problem, v, points)?;
            let feasible = posed_index.iter().all(|&k| e.constraints[k].scaled() <= options.feasibility_tolerance);
            Ok((e.objective, feasible))
        };
        match round_to_catalogue(&values, &base, &steps, &bounds, &check)? {
            CatalogueOutcome::Infeasible { checked } => Some(
                round_coarse_then_resolve(problem, &values, &base, options)?
                    .unwrap_or(CatalogueOutcome::Infeasible { checked }),
            ),
            found => Some(found),
        }
    } else {
        None
    };
    let evaluation_catalogue =
        catalogue.as_ref().and_then(|c| c.chosen()).map(|(v, _)| evaluate(problem, v, points)).transpose()?;
    let catalogue_evaluations = match &catalogue {
        Some(CatalogueOutcome::Nearest { .. }) => 2,
        Some(CatalogueOutcome::Neighbour { checked, .. }) => checked + 2,
        Some(CatalogueOutcome::Infeasible { checked }) => checked + 1,
        None => 0,
    };
    let on_bound: Vec<Option<BoundKind>> = values
        .iter()
        .zip(&bounds)
        .map(|(v, (lo, hi))| {
            if (v - lo).abs() <= 1e-6 * lo.abs() {
                Some(BoundKind::Min)
            } else if (v - hi).abs() <= 1e-6 * hi.abs() {
                Some(BoundKind::Max)
            } else {
                None
            }
        })
        .collect();
    let mut limits: Vec<(f64, String)> =
        constraints.iter().filter(|c| c.posed).map(|c| (c.multiplier, c.name.clone())).collect();
    for (v, (lo, hi)) in problem.variables.iter().zip(&outcome.bound_multipliers) {
        limits.push((*lo, format!("{}_min", v.name)));
        limits.push((*hi, format!("{}_max", v.name)));
    }
    let limiting = limits
        .into_iter()
        .filter(|(m, _)| *m > 1e-6)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .filter(|_| solved)
        .map(|(_, name)| name);
    Ok(FullCarOutcome {
        status,
        sqp_status: outcome.status,
        iterations: outcome.iterations,
        clarabel_status: outcome.clarabel_status,
        kkt_residual: outcome.kkt_residual,
        evaluations: outcome.evaluations + 1 + catalogue_evaluations,
        gradient_evaluations: outcome.gradient_evaluations + 1,
        before: base,
        after: solved.then(|| values.clone()),
        evaluation_before: before,
        evaluation_after: solved.then_some(at_end),
        constraints,
        conflicting,
        catalogue,
        evaluation_catalogue,
        on_bound,
        limiting,
    })
}
