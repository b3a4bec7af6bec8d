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
use super::problem::{FullCarProblem, Limits, Scenario};
use super::quarter_car_conic::BoundKind;
use crate::dynamics::ModelKind;
use crate::dynamics::metrics::RideMetrics;
use crate::dynamics::scenario::spectral_run_with_points;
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
    pub scenarios: Vec<ScenarioMetrics>,
    pub constraints: Vec<ConstraintValue>,
}

/// Mean over an axle's two corners of a corner quantity's square.
fn axle_mean_square(m: &RideMetrics, front: bool, f: impl Fn(&crate::dynamics::metrics::CornerMetrics) -> f64) -> f64 {
    let prefix = if front { 'f' } else { 'r' };
    let corners: Vec<f64> = m.corners.iter().filter(|c| c.name.starts_with(prefix)).map(|c| f(c).powi(2)).collect();
    corners.iter().sum::<f64>() / corners.len().max(1) as f64
}

fn band_si<D: Dim>(b: &Option<Band<D>>) -> Option<(f64, f64)> {
    b.as_ref().map(|b| (b.min.si(), b.max.si()))
}

/// The objective terms of one scenario from its ride metrics (spectral, or
/// a time-domain run's: the same formula serves the check in the time domain).
pub fn scenario_metrics(problem: &FullCarProblem, scenario: &Scenario, m: &RideMetrics) -> ScenarioMetrics {
    let w = problem.weights;
    let available = problem.limits.available_travel;
    let grip = [true, false].map(|front| axle_mean_square(m, front, |c| c.tyre_load_rms_ratio));
    let travel = [true, false].map(|front| axle_mean_square(m, front, |c| c.travel_rms));
    let comfort = (m.body_accel_weighted_rms / STANDARD_GRAVITY).powi(2);
    let travel_use = 0.5 * (travel[0] / available.0.powi(2) + travel[1] / available.1.powi(2));
    let objective = w.comfort * comfort + w.grip * 0.5 * (grip[0] + grip[1]) + w.travel * travel_use;
    ScenarioMetrics {
        name: scenario.name.clone(),
        weight: scenario.weight,
        body_accel_weighted_rms: m.body_accel_weighted_rms,
        tyre_load_ratio: (grip[0].sqrt(), grip[1].sqrt()),
        travel_rms: (travel[0].sqrt(), travel[1].sqrt()),
        lift_off_fraction: m.corners.iter().fold(0.0, |a, c| a.max(c.lift_off_fraction)),
        objective,
    }
}

/// The weighted objective J of scenario metrics [-].
pub fn weighted_objective(scenarios: &[ScenarioMetrics]) -> f64 {
    let total_weight: f64 = scenarios.iter().map(|s| s.weight).sum();
    scenarios.iter().map(|s| s.weight * s.objective).sum::<f64>() / total_weight
}

/// Evaluate `setup` (the problem's baseline with the variables set) on the problem's scenarios.
pub fn evaluate_setup(problem: &FullCarProblem, setup: &Resolved, points: usize) -> Result<Evaluation, OptimiseError> {
    let Limits { available_travel, travel_sigmas, max_static_sag } = problem.limits;
    let mut scenarios = Vec::new();
    let mut travel_constraints = Vec::new();
    for s in &problem.scenarios {
        let (_, m) = spectral_run_with_points(setup, ModelKind::Full, true, &s.run, points)
            .map_err(|e| OptimiseError::Road { reason: e.to_string() })?;
        let metrics = scenario_metrics(problem, s, &m);
        for (axle, rms, available) in
            [("front", metrics.travel_rms.0, available_travel.0), ("rear", metrics.travel_rms.1, available_travel.1)]
        {
            travel_constraints.push(ConstraintValue {
                name: format!("travel_{axle}[{}]", s.name),
                value: travel_sigmas * rms,
                bound: available,
                kind: BoundKind::Max,
            });
        }
        scenarios.push(metrics);
    }
    let objective = weighted_objective(&scenarios);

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
    band("damping_ratio_heave_front", report.front.damping_ratio, zeta);
    band("damping_ratio_heave_rear", report.rear.damping_ratio, zeta);
    band("damping_ratio_roll_front", report.front.damping_ratio_roll, zeta);
    band("damping_ratio_roll_rear", report.rear.damping_ratio_roll, zeta);
    band("lltd_front", report.lltd_front, band_si(&t.lltd_front));
    if let Some(b) = &t.roll_gradient {
        constraints.push(ConstraintValue {
            name: "roll_gradient_max".into(),
            value: report.roll_gradient_deg_per_g / DEG_PER_RAD / STANDARD_GRAVITY,
            bound: b.max.si(),
            kind: BoundKind::Max,
        });
    }
    if let Some(sag) = max_static_sag {
        for (axle, a) in [("front", &report.front), ("rear", &report.rear)] {
            constraints.push(ConstraintValue {
                name: format!("static_sag_{axle}"),
                value: a.spring_sag,
                bound: sag,
                kind: BoundKind::Max,
            });
        }
    }
    constraints.extend(travel_constraints);
    Ok(Evaluation { objective, scenarios, constraints })
}

/// Evaluate the problem at variable `values` [SI].
pub fn evaluate(problem: &FullCarProblem, values: &[f64], points: usize) -> Result<Evaluation, OptimiseError> {
    evaluate_setup(problem, &problem.setup_at(values)?, points)
}
