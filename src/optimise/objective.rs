//! The spectral objective and the constraints of a [`FullCarProblem`] at one
//! set of variable values.
//!
//! Per scenario s (road PSD at speed V, two tracks with the isotropic
//! coherence), the full-car model of `dynamics::build_model` is integrated
//! against the road spectrum (`dynamics::spectral`, the same path as
//! `simulate --spectral`), giving the Wk-weighted RMS body acceleration a_w
//! (ISO 2631-1), and per corner the RMS dynamic tyre load sigma_F and travel
//! sigma_s. Axle mean squares average the axle's two corners. Then
//!
//!   J_s = w_c (a_w / g)^2 + w_g 1/2 sum_axles (sigma_F / F_static)^2
//!         + w_t 1/2 sum_axles (sigma_s / s_available)^2,
//!   J = sum_s W_s J_s / sum_s W_s.
//!
//! Mean squares, not RMS values, as in the quarter-car conic problem: they
//! are what the variances are (and convex there).
//!
//! Constraints, each `value` against `bound` (`min` or `max`), from the
//! setup's `[targets]` where given and from [`Limits`]: ride frequency per
//! axle (quarter-car sprung frequency, eq. 3.5), front/rear frequency ratio,
//! damping ratio per mode (heave and roll, per axle), roll gradient (max),
//! LLTD, n-sigma travel per axle and scenario, static spring sag (max).

use super::OptimiseError;
use super::problem::{FullCarProblem, Limits, ObjectiveWeights, Scenario};
use super::quarter_car_conic::BoundKind;
use super::spectral_gradient::{mean_squares_with_gradient, model_derivatives};
use crate::dynamics::ModelKind;
use crate::dynamics::metrics::RideMetrics;
use crate::dynamics::spectral::normal_cdf;
use crate::kinematics::Resolved;
use crate::ride::ride_report;
use crate::setup::Band;
use crate::units::{DEG_PER_RAD, Dim, STANDARD_GRAVITY};

/// Spectral grid of the optimiser's objective: 400 logarithmic points over
/// the ISO band (2.4 decades); the objective differs from the 1200-point
/// `spectral_run` by < 1e-4 relative on the shipped setups (tested).
pub const OBJECTIVE_POINTS: usize = 400;

/// The metrics of one scenario.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ScenarioMetrics {
    /// Scenario name.
    pub name: String,
    /// Weight [-].
    pub weight: f64,
    /// Wk-weighted RMS body acceleration [m/s^2].
    pub body_accel_weighted_rms: f64,
    /// RMS dynamic tyre load over static, front and rear axle [-].
    pub tyre_load_ratio: (f64, f64),
    /// RMS suspension travel, front and rear axle [m].
    pub travel_rms: (f64, f64),
    /// Largest share of time a tyre carries less than 10 % of its static
    /// load (spectral: Gaussian estimate; the linear model is only valid
    /// while this is small) [-].
    pub lift_off_fraction: f64,
    /// J_s of this scenario [-].
    pub objective: f64,
    /// The unweighted terms of J_s [-].
    pub terms: ObjectiveTerms,
}

/// A constraint's value at a point.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ConstraintValue {
    /// `ride_frequency_front_min`, `travel_rear[Class C 60 km/h]`, ...
    pub name: String,
    /// Value [SI of the quantity: Hz, -, rad/(m/s^2), fraction, m].
    pub value: f64,
    /// Bound [same unit].
    pub bound: f64,
    /// Whether `bound` is a minimum or a maximum.
    pub kind: BoundKind,
}

impl ConstraintValue {
    /// Scaled violation g = (value - bound) / |bound| for a max, the
    /// opposite for a min: feasible where g <= 0 [-].
    pub fn scaled(&self) -> f64 {
        let scale = self.bound.abs().max(1e-12);
        match self.kind {
            BoundKind::Max => (self.value - self.bound) / scale,
            BoundKind::Min => (self.bound - self.value) / scale,
        }
    }
}

/// Objective, metrics and constraints at one point.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Evaluation {
    /// J [-].
    pub objective: f64,
    /// Metrics per scenario, in the problem's order.
    pub scenarios: Vec<ScenarioMetrics>,
    /// Every constraint: static ones first, then travel per scenario.
    pub constraints: Vec<ConstraintValue>,
}

/// The mean squares the objective is linear in (or their derivatives with
/// respect to one variable): spectral (`spectral_gradient`) or from a run's
/// metrics ([`MeanSquares::of`]).
#[derive(Debug, Clone, PartialEq)]
pub struct MeanSquares {
    /// Wk-weighted body acceleration a_w^2 [m^2/s^4].
    pub weighted_accel: f64,
    /// Per corner: (sigma_F / F_static)^2 [-].
    pub tyre_load_ratio: Vec<f64>,
    /// Per corner: suspension travel sigma_s^2 [m^2].
    pub travel: Vec<f64>,
    /// Per corner: whether it is a front corner.
    pub fronts: Vec<bool>,
}

impl MeanSquares {
    /// The mean squares of a run's metrics (spectral or time domain).
    pub fn of(m: &RideMetrics) -> MeanSquares {
        MeanSquares {
            weighted_accel: m.body_accel_weighted_rms.powi(2),
            tyre_load_ratio: m.corners.iter().map(|c| c.tyre_load_rms_ratio.powi(2)).collect(),
            travel: m.corners.iter().map(|c| c.travel_rms.powi(2)).collect(),
            fronts: m.corners.iter().map(|c| c.name.starts_with('f')).collect(),
        }
    }

    /// Mean of a per-corner quantity over an axle's corners.
    pub fn axle_mean(&self, values: &[f64], front: bool) -> f64 {
        let axle: Vec<f64> = values.iter().zip(&self.fronts).filter(|(_, f)| **f == front).map(|(v, _)| *v).collect();
        axle.iter().sum::<f64>() / axle.len().max(1) as f64
    }

    /// The unweighted objective terms (linear in the mean squares, so this
    /// maps derivatives of mean squares to derivatives of the terms).
    pub fn terms(&self, available_travel: (f64, f64)) -> ObjectiveTerms {
        let grip = [true, false].map(|front| self.axle_mean(&self.tyre_load_ratio, front));
        let travel = [true, false].map(|front| self.axle_mean(&self.travel, front));
        ObjectiveTerms {
            comfort: self.weighted_accel / STANDARD_GRAVITY.powi(2),
            grip: 0.5 * (grip[0] + grip[1]),
            travel: 0.5 * (travel[0] / available_travel.0.powi(2) + travel[1] / available_travel.1.powi(2)),
        }
    }
}

/// The three unweighted mean-square terms of the objective, lower is better [-]:
/// comfort (a_w / g)^2, grip 1/2 sum_axles (sigma_F / F_static)^2, travel
/// 1/2 sum_axles (sigma_s / s_available)^2.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct ObjectiveTerms {
    /// (a_w / g)^2 [-].
    pub comfort: f64,
    /// Mean over the axles of (sigma_F / F_static)^2 [-].
    pub grip: f64,
    /// Mean over the axles of (sigma_s / s_available)^2 [-].
    pub travel: f64,
}

impl ObjectiveTerms {
    /// The weighted sum w_c comfort + w_g grip + w_t travel [-].
    pub fn weighted(&self, w: &ObjectiveWeights) -> f64 {
        w.comfort * self.comfort + w.grip * self.grip + w.travel * self.travel
    }

    /// The scenario-weighted mean of per-scenario terms.
    pub fn mean(scenarios: &[ScenarioMetrics]) -> ObjectiveTerms {
        let total: f64 = scenarios.iter().map(|s| s.weight).sum();
        let sum = |f: fn(&ObjectiveTerms) -> f64| scenarios.iter().map(|s| s.weight * f(&s.terms)).sum::<f64>() / total;
        ObjectiveTerms { comfort: sum(|t| t.comfort), grip: sum(|t| t.grip), travel: sum(|t| t.travel) }
    }
}

fn band_si<D: Dim>(b: &Option<Band<D>>) -> Option<(f64, f64)> {
    b.as_ref().map(|b| (b.min.si(), b.max.si()))
}

/// The objective terms of one scenario from its ride metrics (spectral, or
/// a time-domain run's: the same formula serves the check in the time domain).
pub fn scenario_metrics(problem: &FullCarProblem, scenario: &Scenario, m: &RideMetrics) -> ScenarioMetrics {
    let lift_off = m.corners.iter().fold(0.0_f64, |a, c| a.max(c.lift_off_fraction));
    metrics_of(problem, scenario, &MeanSquares::of(m), lift_off)
}

/// A scenario's metrics from its mean squares and lift-off share [-].
pub(crate) fn metrics_of(
    problem: &FullCarProblem,
    scenario: &Scenario,
    ms: &MeanSquares,
    lift_off_fraction: f64,
) -> ScenarioMetrics {
    let terms = ms.terms(problem.limits.available_travel);
    let axle = |v: &[f64]| (ms.axle_mean(v, true).sqrt(), ms.axle_mean(v, false).sqrt());
    ScenarioMetrics {
        name: scenario.name.clone(),
        weight: scenario.weight,
        body_accel_weighted_rms: ms.weighted_accel.sqrt(),
        tyre_load_ratio: axle(&ms.tyre_load_ratio),
        travel_rms: axle(&ms.travel),
        lift_off_fraction,
        objective: terms.weighted(&problem.weights),
        terms,
    }
}

/// The weighted objective J of scenario metrics [-].
pub fn weighted_objective(scenarios: &[ScenarioMetrics]) -> f64 {
    let total_weight: f64 = scenarios.iter().map(|s| s.weight).sum();
    scenarios.iter().map(|s| s.weight * s.objective).sum::<f64>() / total_weight
}

/// The n-sigma travel constraints of a scenario, front and rear.
fn travel_constraints(problem: &FullCarProblem, metrics: &ScenarioMetrics) -> [ConstraintValue; 2] {
    let Limits { available_travel, travel_sigmas, .. } = problem.limits;
    let c = |axle: &str, rms: f64, available: f64| ConstraintValue {
        name: format!("travel_{axle}[{}]", metrics.name),
        value: travel_sigmas * rms,
        bound: available,
        kind: BoundKind::Max,
    };
    [c("front", metrics.travel_rms.0, available_travel.0), c("rear", metrics.travel_rms.1, available_travel.1)]
}

/// Evaluate `setup` (the problem's baseline with the variables set) on the problem's scenarios.
pub fn evaluate_setup(problem: &FullCarProblem, setup: &Resolved, points: usize) -> Result<Evaluation, OptimiseError> {
    let mut scenarios = Vec::new();
    let mut travel = Vec::new();
    for s in &problem.scenarios {
        let road_error = |e: String| OptimiseError::Road { reason: e };
        let grid = problem.grids.get(setup, ModelKind::Full, &s.run, points).map_err(|e| road_error(e.to_string()))?;
        let (_, m) = grid.spectral_run(setup, true).map_err(|e| road_error(e.to_string()))?;
        let metrics = scenario_metrics(problem, s, &m);
        travel.extend(travel_constraints(problem, &metrics));
        scenarios.push(metrics);
    }
    let objective = weighted_objective(&scenarios);
    let mut constraints = static_constraints(problem, setup)?;
    constraints.extend(travel);
    Ok(Evaluation { objective, scenarios, constraints })
}

/// The constraints from the static ride report (targets and sag), in the
/// order of [`Evaluation::constraints`] (the travel constraints follow them).
pub(crate) fn static_constraints(
    problem: &FullCarProblem,
    setup: &Resolved,
) -> Result<Vec<ConstraintValue>, OptimiseError> {
    let report =
        ride_report(setup).map_err(|_| OptimiseError::Model(crate::dynamics::model::ModelError::UnresolvedMass))?;
    let t = &setup.targets;
    let mut constraints = Vec::new();
    let mut band = |name: &str, value: f64, b: Option<(f64, f64)>| {
        if let Some((lo, hi)) = b {
            constraints.push(ConstraintValue { name: format!("{name}_min"), value, bound: lo, kind: BoundKind::Min });
            constraints.push(ConstraintValue { name: format!("{name}_max"), value, bound: hi, kind: BoundKind::Max });
        }
    };
    band("ride_frequency_front", report.front.sprung_frequency, band_si(&t.ride_frequency_front));
    band("ride_frequency_rear", report.rear.sprung_frequency, band_si(&t.ride_frequency_rear));
    band("frequency_ratio", report.frequency_ratio, band_si(&t.frequency_ratio));
    let zeta = band_si(&t.damping_ratio);
    band("quarter_car_damping_ratio_heave_front", report.front.damping_ratio, zeta);
    band("quarter_car_damping_ratio_heave_rear", report.rear.damping_ratio, zeta);
    band("quarter_car_damping_ratio_roll_front", report.front.damping_ratio_roll, zeta);
    band("quarter_car_damping_ratio_roll_rear", report.rear.damping_ratio_roll, zeta);
    band("lltd_front", report.lltd_front, band_si(&t.lltd_front));
    if let Some(b) = &t.roll_gradient {
        constraints.push(ConstraintValue {
            name: "roll_gradient_max".into(),
            value: report.roll_gradient_deg_per_g / DEG_PER_RAD / STANDARD_GRAVITY,
            bound: b.max.si(),
            kind: BoundKind::Max,
        });
    }
    if let Some(sag) = problem.limits.max_static_sag {
        for (axle, a) in [("front", &report.front), ("rear", &report.rear)] {
            constraints.push(ConstraintValue {
                name: format!("static_sag_{axle}"),
                value: a.spring_sag,
                bound: sag,
                kind: BoundKind::Max,
            });
        }
    }
    Ok(constraints)
}

/// Derivatives of the objective and of every constraint's value with respect
/// to each variable, at one point [per SI unit of the variable].
#[derive(Debug, Clone, PartialEq)]
pub struct Gradient {
    /// dJ / dv_i.
    pub objective: Vec<f64>,
    /// d value_k / dv_i, in the order of [`Evaluation::constraints`].
    pub constraints: Vec<Vec<f64>>,
}

/// Relative step of the central differences of the static constraints
/// (ride report: closed forms, microseconds each): truncation ~ h^2 = 1e-10
/// relative, round-off ~ eps / h = 2e-11 [-].
const STATIC_STEP: f64 = 1e-5;

/// The evaluation at `values` [SI] and its gradient: the spectral objective
/// and travel constraints analytically (`spectral_gradient`), the static
/// constraints (ride report) by central differences of their closed forms.
pub fn evaluate_with_gradient(
    problem: &FullCarProblem,
    values: &[f64],
    points: usize,
) -> Result<(Evaluation, Gradient), OptimiseError> {
    let n = values.len();
    let setup = problem.setup_at(values)?;
    let setup_at = |v: &[f64]| problem.setup_at(v);
    let (model, derivatives) = model_derivatives(&setup_at, values)?;
    let road_error = |e: crate::road::RoadError| OptimiseError::Road { reason: e.to_string() };
    let (mut scenarios, mut travel) = (Vec::new(), Vec::new());
    let mut objective_gradient = vec![0.0; n];
    let mut travel_gradient = Vec::new();
    let total_weight: f64 = problem.scenarios.iter().map(|s| s.weight).sum();
    let Limits { available_travel, travel_sigmas, .. } = problem.limits;
    for s in &problem.scenarios {
        let grid = problem.grids.get(&setup, ModelKind::Full, &s.run, points).map_err(road_error)?;
        let (ms, dms) =
            mean_squares_with_gradient(&model, &derivatives, grid.for_setup(&setup).map_err(road_error)?.as_ref());
        let lift_off = ms.tyre_load_ratio.iter().fold(0.0_f64, |a, r2| {
            let r = r2.sqrt();
            a.max(if r > 0.0 { normal_cdf(-0.9 / r) } else { 0.0 })
        });
        let metrics = metrics_of(problem, s, &ms, lift_off);
        for (g, d) in objective_gradient.iter_mut().zip(&dms) {
            *g += s.weight * d.terms(available_travel).weighted(&problem.weights) / total_weight;
        }
        // value = n sqrt(mean travel^2): d value = n d(mean) / (2 sqrt(mean)).
        for front in [true, false] {
            let mean = ms.axle_mean(&ms.travel, front);
            travel_gradient.push(
                dms.iter().map(|d| travel_sigmas * d.axle_mean(&d.travel, front) / (2.0 * mean.sqrt())).collect(),
            );
        }
        travel.extend(travel_constraints(problem, &metrics));
        scenarios.push(metrics);
    }
    let objective = weighted_objective(&scenarios);
    let mut constraints = static_constraints(problem, &setup)?;
    let mut gradient = vec![vec![0.0; n]; constraints.len()];
    let mut probe = values.to_vec();
    for i in 0..n {
        let h = STATIC_STEP * values[i].abs().max(1e-9);
        probe[i] = values[i] + h;
        let plus = static_constraints(problem, &problem.setup_at(&probe)?)?;
        probe[i] = values[i] - h;
        let minus = static_constraints(problem, &problem.setup_at(&probe)?)?;
        probe[i] = values[i];
        for (row, (p, m)) in gradient.iter_mut().zip(plus.iter().zip(&minus)) {
            row[i] = (p.value - m.value) / (2.0 * h);
        }
    }
    constraints.extend(travel);
    gradient.extend(travel_gradient);
    Ok((
        Evaluation { objective, scenarios, constraints },
        Gradient { objective: objective_gradient, constraints: gradient },
    ))
}

/// Evaluate the problem at variable `values` [SI].
pub fn evaluate(problem: &FullCarProblem, values: &[f64], points: usize) -> Result<Evaluation, OptimiseError> {
    evaluate_setup(problem, &problem.setup_at(values)?, points)
}
