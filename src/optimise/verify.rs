//! The gain of an optimisation checked in the time domain on road seeds the
//! optimiser never saw (the spectral objective uses no seed at all).
//!
//! For each scenario and seed, the baseline and the chosen setup run on the
//! same generated road (`dynamics::scenario::time_metrics`: Newmark, nonlinear
//! tyre contact that can lift off); the change of each metric is a paired
//! difference, so the road's own randomness largely cancels. Reported per
//! metric: the predicted (spectral) change, the mean simulated change over
//! the seeds and its standard error s / sqrt(n). They disagree when the
//! simulated change differs from the predicted one by more than 5 % of the
//! predicted change; a wheel lifting off (the linear model's limit) is the
//! usual cause.

use super::OptimiseError;
use super::objective::{Evaluation, ScenarioMetrics, scenario_metrics};
use super::problem::{FullCarProblem, Scenario};
use crate::dynamics::ModelKind;
use crate::dynamics::scenario::{RoadRun, time_metrics};

/// First seed of the check (the scenarios' own seeds start at 1) [-].
pub const FIRST_SEED: u64 = 1001;
/// Road length of each check run [m].
pub const VERIFY_LENGTH: f64 = 2000.0;
/// Largest disagreement of simulated and predicted change, relative to the predicted change [-].
pub const AGREEMENT: f64 = 0.05;

/// One metric's predicted and simulated change.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MetricCheck {
    /// `objective`, `body_accel_weighted_rms`, `tyre_load_ratio_front`, ...
    pub name: String,
    /// Spectral change, after minus before [unit of the metric].
    pub predicted: f64,
    /// Mean time-domain change over the seeds [unit of the metric].
    pub simulated: f64,
    /// Standard error of `simulated` (NaN with one seed) [unit of the metric].
    pub standard_error: f64,
    /// |simulated - predicted| / |predicted| [-].
    pub disagreement: f64,
    /// Whether `disagreement` is within [`AGREEMENT`].
    pub agrees: bool,
}

/// The check of one scenario.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ScenarioCheck {
    /// Scenario name.
    pub scenario: String,
    /// Road seeds used.
    pub seeds: Vec<u64>,
    /// Road length of each run [m].
    pub length: f64,
    /// Per metric.
    pub metrics: Vec<MetricCheck>,
}

fn metric_values(m: &ScenarioMetrics) -> [(&'static str, f64); 6] {
    [
        ("objective", m.objective),
        ("body_accel_weighted_rms", m.body_accel_weighted_rms),
        ("tyre_load_ratio_front", m.tyre_load_ratio.0),
        ("tyre_load_ratio_rear", m.tyre_load_ratio.1),
        ("travel_rms_front", m.travel_rms.0),
        ("travel_rms_rear", m.travel_rms.1),
    ]
}

/// Check the change from the baseline to `after` [SI variable values]
/// (spectral evaluations `before`, `predicted`) on `seeds` fresh roads per scenario.
pub fn verify(
    problem: &FullCarProblem,
    after: &[f64],
    before: &Evaluation,
    predicted: &Evaluation,
    seeds: usize,
) -> Result<Vec<ScenarioCheck>, OptimiseError> {
    let tuned = problem.setup_at(after)?;
    let seed_list: Vec<u64> = (0..seeds as u64).map(|k| FIRST_SEED + k).collect();
    let mut out = Vec::new();
    for (index, scenario) in problem.scenarios.iter().enumerate() {
        let mut changes: Vec<[f64; 6]> = Vec::new();
        for &seed in &seed_list {
            let run = RoadRun { seed, length: VERIFY_LENGTH, ..scenario.run };
            let seeded = Scenario { run, ..scenario.clone() };
            let metrics = |setup| -> Result<ScenarioMetrics, OptimiseError> {
                let (_, m) = time_metrics(setup, ModelKind::Full, true, &run)
                    .map_err(|e| OptimiseError::Road { reason: e.to_string() })?;
                Ok(scenario_metrics(problem, &seeded, &m))
            };
            let (b, a) = (metric_values(&metrics(&problem.baseline)?), metric_values(&metrics(&tuned)?));
            changes.push(std::array::from_fn(|i| a[i].1 - b[i].1));
        }
        let p_before = metric_values(&before.scenarios[index]);
        let p_after = metric_values(&predicted.scenarios[index]);
        let n = changes.len() as f64;
        let metrics = (0..6)
            .map(|i| {
                let mean = changes.iter().map(|c| c[i]).sum::<f64>() / n;
                let variance = changes.iter().map(|c| (c[i] - mean).powi(2)).sum::<f64>() / (n - 1.0);
                let predicted = p_after[i].1 - p_before[i].1;
                let disagreement = (mean - predicted).abs() / predicted.abs();
                MetricCheck {
                    name: p_before[i].0.to_string(),
                    predicted,
                    simulated: mean,
                    standard_error: (variance / n).sqrt(),
                    disagreement,
                    agrees: disagreement <= AGREEMENT,
                }
            })
            .collect();
        out.push(ScenarioCheck {
            scenario: scenario.name.clone(),
            seeds: seed_list.clone(),
            length: VERIFY_LENGTH,
            metrics,
        });
    }
    Ok(out)
}
