//! One point of a study: the setup with the point's values, its static
//! ride report (`ride::ride_report`, as `setupbench ride`), and per
//! scenario the full car's spectral run (`dynamics::scenario::spectral_run`,
//! as `setupbench response`) or time runs (`dynamics::scenario::time_metrics`,
//! as `setupbench simulate`). A row depends on nothing but its point, so
//! rows are the same whatever thread computes them.
//!
//! A point is infeasible when the setup refuses its values (the
//! validation's reason), when a model cannot be built or a run fails, or
//! when a wheel lifts off: spectrally, a corner's RMS dynamic load above a
//! third of its static load (the 3 sigma load exceeds the static load); in
//! the time domain, a corner below 10 % of its static load at any sample.
//! Infeasible rows keep the metrics that could be computed.

use super::metric::{Domain, Source, dynamic_values, mean_and_standard_error, static_values};
use super::parameter::apply;
use super::plan::Study;
use crate::dynamics::ModelKind;
use crate::dynamics::metrics::RideMetrics;
use crate::dynamics::scenario::{RoadRun, RunGrid, spectral_run, spectral_runs, time_metrics};
use crate::kinematics::Resolved;
use crate::ride::ride_report;

/// Whether a row could be evaluated as posed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// Every metric computed, no wheel lifts off.
    Ok,
    /// See the row's reason.
    Infeasible,
}

impl Status {
    /// `ok` or `infeasible`, as written in the `status` column.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::Infeasible => "infeasible",
        }
    }
}

/// One row: a point on a scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Point index (0-based, design order).
    pub point: usize,
    /// Scenario index (0-based, as given).
    pub scenario: usize,
    /// Parameter values [SI].
    pub values: Vec<f64>,
    /// Metric columns (see `Study::metric_columns`) [SI]; `None` where not computed.
    pub metrics: Vec<Option<f64>>,
    /// Ok or infeasible.
    pub status: Status,
    /// Why a row is infeasible (empty when ok).
    pub reason: String,
}

/// Lift-off criterion: largest share of time below 10 % of static load [-].
const LIFT_OFF: f64 = 0.05;

fn lift_off(m: &RideMetrics) -> Option<String> {
    m.corners.iter().find(|c| c.lift_off_fraction > LIFT_OFF).map(|c| {
        format!(
            "wheel lifts off: {} below 10 % of its static load {:.1} % of the time (more than {:.0} %)",
            c.name,
            100.0 * c.lift_off_fraction,
            100.0 * LIFT_OFF
        )
    })
}

/// Each dynamic metric's value and standard error, and a lift-off reason.
type Dynamic = (Vec<(Option<f64>, Option<f64>)>, Option<String>);

/// The full car's spectral metrics of `setup` on the study's scenarios
/// `scenarios`, computed together on their sampled roads
/// (`dynamics::scenario::spectral_runs`: one solve of the car per frequency
/// for scenarios at one speed); a scenario whose road could not be sampled
/// runs alone and reports the road's error.
fn spectral_metrics(study: &Study, setup: &Resolved, scenarios: &[usize]) -> Vec<Result<RideMetrics, String>> {
    let sampled: Vec<&RunGrid> = scenarios.iter().filter_map(|&s| study.grids[s].as_ref()).collect();
    let mut shared: std::vec::IntoIter<Result<RideMetrics, String>> = match spectral_runs(&sampled, setup, true) {
        Ok(all) => all.into_iter().map(Ok).collect::<Vec<_>>().into_iter(),
        Err(e) => vec![Err(e.to_string()); sampled.len()].into_iter(),
    };
    scenarios
        .iter()
        .map(|&s| match study.grids[s] {
            Some(_) => shared.next().unwrap_or_else(|| Err("no spectral result".into())),
            None => spectral_run(setup, ModelKind::Full, true, &study.scenarios[s].run)
                .map(|(_, m)| m)
                .map_err(|e| e.to_string()),
        })
        .collect()
}

/// Dynamic metric values of `setup` on `run` (mean and standard error in
/// the time domain), or why the run failed; and a lift-off reason.
/// `spectral` is the run's spectral result, computed with the point's other
/// scenarios ([`spectral_metrics`]).
fn dynamic(
    setup: &Resolved,
    run: &RoadRun,
    spectral: Option<Result<RideMetrics, String>>,
    domain: Domain,
) -> Result<Dynamic, String> {
    match domain {
        Domain::Spectral => {
            let m = spectral.unwrap_or_else(|| Err("no spectral result".into()))?;
            Ok((dynamic_values(&m).into_iter().map(|v| (v, None)).collect(), lift_off(&m)))
        }
        Domain::Time { seeds } => {
            let mut runs = Vec::with_capacity(seeds);
            for k in 0..seeds as u64 {
                let seeded = RoadRun { seed: run.seed + k, ..*run };
                let (_, m) = time_metrics(setup, ModelKind::Full, true, &seeded).map_err(|e| e.to_string())?;
                runs.push(m);
            }
            let reason = runs.iter().find_map(lift_off);
            let per_run: Vec<Vec<Option<f64>>> = runs.iter().map(dynamic_values).collect();
            let values = (0..per_run[0].len())
                .map(|i| {
                    let samples: Option<Vec<f64>> = per_run.iter().map(|r| r[i]).collect();
                    match samples {
                        Some(s) => {
                            let (mean, se) = mean_and_standard_error(&s);
                            (Some(mean), se)
                        }
                        None => (None, None),
                    }
                })
                .collect();
            Ok((values, reason))
        }
    }
}

/// The rows of point `point` on the scenarios `scenarios` (indices).
pub(crate) fn evaluate_point(study: &Study, point: usize, scenarios: &[usize]) -> Vec<Row> {
    evaluate_values(study, point, study.point(point), scenarios)
}

/// The rows of parameter values `values` [SI], numbered `point`, on the
/// scenarios `scenarios` (indices).
pub(crate) fn evaluate_values(study: &Study, point: usize, values: Vec<f64>, scenarios: &[usize]) -> Vec<Row> {
    let columns = study.metric_columns().len();
    let row = |scenario: usize, metrics: Vec<Option<f64>>, reason: Option<String>| Row {
        point,
        scenario,
        values: values.clone(),
        metrics,
        status: if reason.is_some() { Status::Infeasible } else { Status::Ok },
        reason: reason.unwrap_or_default(),
    };
    let infeasible =
        |reason: String| scenarios.iter().map(|&s| row(s, vec![None; columns], Some(reason.clone()))).collect();
    let applied = apply(study.start.source(), &study.tree, &study.parameters, &values)
        .and_then(|point| study.start.edited(|s| *s = point).map_err(|e| e.to_string()));
    let setup = match applied {
        Ok(s) => s,
        Err(reason) => return infeasible(reason),
    };
    let statics = match ride_report(&setup) {
        Ok(report) => static_values(&report, &setup.targets),
        Err(e) => return infeasible(e.to_string()),
    };
    let time = matches!(study.domain, Domain::Time { .. });
    let mut spectral = match study.domain {
        Domain::Spectral if study.has_dynamic_metrics() => spectral_metrics(study, &setup, scenarios),
        _ => Vec::new(),
    }
    .into_iter();
    scenarios
        .iter()
        .map(|&s| {
            let run = study
                .has_dynamic_metrics()
                .then(|| dynamic(&setup, &study.scenarios[s].run, spectral.next(), study.domain));
            let (dynamics, mut reason) = match run {
                Some(Ok((d, r))) => (d, r),
                Some(Err(e)) => (Vec::new(), Some(e)),
                None => (Vec::new(), None),
            };
            let mut metrics = Vec::with_capacity(columns);
            for m in &study.metrics {
                match m.source {
                    Source::Static(i) => metrics.push(Some(statics[i].1)),
                    Source::Dynamic(i) => {
                        let (value, se) = dynamics.get(i).copied().unwrap_or((None, None));
                        metrics.push(value);
                        if time {
                            metrics.push(se);
                        }
                    }
                }
            }
            if reason.is_none() && metrics.iter().flatten().any(|v| !v.is_finite()) {
                reason = Some("a metric is not finite".into());
            }
            row(s, metrics, reason)
        })
        .collect()
}
