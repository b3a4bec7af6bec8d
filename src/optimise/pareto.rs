//! The comfort / road-holding trade-off: N weightings of the two terms,
//! each solved by the full-car SQP, travel held by its constraint at every
//! point (its weight in the objective is zero here).
//!
//! Point k of N weighs t_k = (k + 1/2) / N: w_comfort = (1 - t_k) / C_0 and
//! w_grip = t_k / G_0, with C_0, G_0 the baseline's comfort and grip terms
//! (so both terms are O(1) and the points spread along the front instead of
//! bunching where one term dominates). Each point starts from its
//! neighbour's optimum (warm start, comfort end first); a point that is not
//! solved is tried again from its grip-side neighbour's optimum. For exact minima of
//! a weighted sum of two terms, comfort never improves as t grows and grip
//! never worsens (add the two optimality inequalities of points k and k+1),
//! so a solved front is monotone; `dominated` flags a point another point
//! beats in both terms (a local minimum), which the tests require not to
//! happen on the shipped setups.

use super::OptimiseError;
use super::full_car::{FullCarOutcome, optimise_from};
use super::objective::ObjectiveTerms;
use super::problem::{FullCarProblem, ObjectiveWeights};
use super::quarter_car_conic::SolveStatus;
use super::sqp::SqpOptions;

/// One point of the front.
#[derive(Debug, Clone, PartialEq)]
pub struct ParetoPoint {
    /// The weights this point minimised (travel weight zero) [-].
    pub weights: ObjectiveWeights,
    /// The unweighted terms at the continuous optimum (`None` unless solved).
    pub terms: Option<ObjectiveTerms>,
    /// Another point is at least as good in both terms and better in one.
    pub dominated: bool,
    /// The full outcome (variables, constraints, catalogue point).
    pub outcome: FullCarOutcome,
}

/// The trade-off of `problem` in `points` weightings.
pub fn pareto_front(
    problem: &FullCarProblem,
    points: usize,
    options: &SqpOptions,
    progress: &mut dyn FnMut(usize, usize, f64, f64),
) -> Result<Vec<ParetoPoint>, OptimiseError> {
    if points == 0 {
        return Err(OptimiseError::BadParameter { name: "pareto points".into(), value: 0.0 });
    }
    problem.check()?;
    let baseline =
        super::objective::evaluate(problem, &problem.baseline_values()?, super::objective::OBJECTIVE_POINTS)?;
    let t0 = ObjectiveTerms::mean(&baseline.scenarios);
    if !(t0.comfort > 0.0 && t0.grip > 0.0) {
        return Err(OptimiseError::BadParameter {
            name: "baseline comfort or grip term".into(),
            value: t0.comfort.min(t0.grip),
        });
    }
    let mut front: Vec<ParetoPoint> = Vec::with_capacity(points);
    let mut start: Option<Vec<f64>> = None;
    for k in 0..points {
        let t = (k as f64 + 0.5) / points as f64;
        let weights = ObjectiveWeights { comfort: (1.0 - t) / t0.comfort, grip: t / t0.grip, travel: 0.0 };
        let posed = FullCarProblem { weights, ..problem.clone() };
        let outcome = optimise_from(&posed, start.as_deref(), options, &mut |i, j, v| progress(k, i, j, v))?;
        if outcome.status == SolveStatus::Solved {
            start = outcome.after.clone();
        }
        let terms = outcome.evaluation_after.as_ref().map(|e| ObjectiveTerms::mean(&e.scenarios));
        front.push(ParetoPoint { weights, terms, dominated: false, outcome });
    }
    // A point that failed (from its comfort-side neighbour or, first, from
    // the baseline) is solved again from its grip-side neighbour's optimum.
    for k in (0..points.saturating_sub(1)).rev() {
        if front[k].outcome.status == SolveStatus::Solved || front[k + 1].outcome.status != SolveStatus::Solved {
            continue;
        }
        let posed = FullCarProblem { weights: front[k].weights, ..problem.clone() };
        let start = front[k + 1].outcome.after.clone();
        let outcome = optimise_from(&posed, start.as_deref(), options, &mut |i, j, v| progress(k, i, j, v))?;
        front[k].terms = outcome.evaluation_after.as_ref().map(|e| ObjectiveTerms::mean(&e.scenarios));
        front[k].outcome = outcome;
    }
    let terms: Vec<Option<ObjectiveTerms>> = front.iter().map(|p| p.terms).collect();
    for (i, p) in front.iter_mut().enumerate() {
        let Some(a) = terms[i] else { continue };
        p.dominated = terms.iter().enumerate().any(|(j, b)| {
            b.is_some_and(|b| {
                j != i && b.comfort <= a.comfort && b.grip <= a.grip && (b.comfort < a.comfort || b.grip < a.grip)
            })
        });
    }
    Ok(front)
}
