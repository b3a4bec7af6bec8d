//! The metrics a study can report, named as the single-point commands'
//! JSON names them:
//!
//! - static ride (`setupbench ride`, `ride::ride_report`): every per-axle
//!   quantity as `KEY_front` / `KEY_rear` (`sprung_frequency_front`,
//!   `wheel_rate_heave_rear`, ...; the JSON nests them as `front.KEY`) and
//!   every whole-car quantity as `KEY` (`roll_gradient_deg_per_g`,
//!   `lltd_front`, `heave_frequency`, ...), the keys of `ride::quantities`;
//! - ride dynamics of the full car on a scenario (`setupbench response`
//!   spectral, `setupbench simulate` time domain, `dynamics::scenario`):
//!   the body keys (`body_accel_weighted_rms`, ...) and per corner
//!   `CORNER_KEY` (`fl_tyre_load_rms_ratio`; the JSON nests them as
//!   `fl.tyre_load_rms_ratio`), plus `travel_3sigma_front` / `_rear`:
//!   three times the larger RMS travel of the axle's two corners [m].
//!
//! In the time domain on K seeds a dynamic metric is the mean over the
//! seeds, and `KEY_se` its standard error (sample standard deviation over
//! sqrt K; empty for K = 1).

use super::StudyError;
use crate::dynamics::metrics::RideMetrics;
use crate::ride::RideReport;
use crate::ride::quantities::{axle_quantities, car_quantities};
use crate::setup::Targets;

/// Which domain the ride dynamics are computed in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Domain {
    /// Spectral RMS of the linear full car (`response`).
    Spectral,
    /// Time-domain runs on `seeds` generated roads (`simulate`), seeds
    /// `s, s + 1, ...` from the scenario's seed `s`.
    Time {
        /// Number of road seeds K (>= 1).
        seeds: usize,
    },
}

/// Where a metric's value comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Source {
    /// Index into [`static_values`].
    Static(usize),
    /// Index into [`dynamic_values`].
    Dynamic(usize),
}

/// One reported metric.
#[derive(Debug, Clone, PartialEq)]
pub struct Metric {
    /// Its key (column name).
    pub key: String,
    pub(crate) source: Source,
}

impl Metric {
    /// True for a metric of the ride dynamics (needs a scenario run).
    pub fn is_dynamic(&self) -> bool {
        matches!(self.source, Source::Dynamic(_))
    }
}

/// Corners of the full car, in the model's order.
const CORNERS: [&str; 4] = ["fl", "fr", "rl", "rr"];
const BODY: [&str; 5] =
    ["body_accel_rms", "body_accel_peak", "body_accel_weighted_rms", "pitch_accel_rms", "roll_accel_rms"];
const CORNER: [&str; 5] = ["travel_rms", "travel_max", "tyre_load_rms", "tyre_load_rms_ratio", "lift_off_fraction"];

/// Metrics a study reports when `--metrics` is not given.
pub const DEFAULT_METRICS: [&str; 11] = [
    "sprung_frequency_front",
    "sprung_frequency_rear",
    "heave_frequency",
    "pitch_frequency",
    "roll_gradient_deg_per_g",
    "lltd_front",
    "body_accel_weighted_rms",
    "fl_tyre_load_rms_ratio",
    "rl_tyre_load_rms_ratio",
    "travel_3sigma_front",
    "travel_3sigma_rear",
];

/// Keys and values of every static metric of `report` [SI; `_deg_per_g` in deg/g].
pub(crate) fn static_values(report: &RideReport, targets: &Targets) -> Vec<(String, f64)> {
    let mut out = Vec::new();
    for q in axle_quantities(report, targets) {
        out.push((format!("{}_front", q.key), q.front));
        out.push((format!("{}_rear", q.key), q.rear));
    }
    out.extend(car_quantities(report, targets).into_iter().map(|q| (q.key.to_string(), q.value)));
    out
}

/// Keys of every dynamic metric, in [`dynamic_values`] order.
pub(crate) fn dynamic_keys() -> Vec<String> {
    let mut keys: Vec<String> = BODY.iter().map(|k| k.to_string()).collect();
    for c in CORNERS {
        keys.extend(CORNER.iter().map(|k| format!("{c}_{k}")));
    }
    keys.push("travel_3sigma_front".into());
    keys.push("travel_3sigma_rear".into());
    keys
}

/// Values of every dynamic metric of a run, in [`dynamic_keys`] order [SI];
/// `None` where the run has no such value (peaks in the spectral domain).
pub(crate) fn dynamic_values(m: &RideMetrics) -> Vec<Option<f64>> {
    let mut out =
        vec![Some(m.body_accel_rms), m.body_accel_peak, Some(m.body_accel_weighted_rms), Some(m.pitch_accel_rms)];
    out.push(Some(m.roll_accel_rms));
    let corner = |name: &str| m.corners.iter().find(|c| c.name == name);
    for name in CORNERS {
        match corner(name) {
            Some(c) => out.extend([
                Some(c.travel_rms),
                c.travel_max,
                Some(c.tyre_load_rms),
                Some(c.tyre_load_rms_ratio),
                Some(c.lift_off_fraction),
            ]),
            None => out.extend([None; 5]),
        }
    }
    for pair in [["fl", "fr"], ["rl", "rr"]] {
        let t = pair
            .iter()
            .filter_map(|n| corner(n))
            .map(|c| c.travel_rms)
            .fold(None, |a: Option<f64>, t| Some(a.map_or(t, |a| a.max(t))));
        out.push(t.map(|t| 3.0 * t));
    }
    out
}

/// The metrics named `keys` (empty: [`DEFAULT_METRICS`]; `all`: every
/// metric); `report` is any ride report (only its keys are read).
pub(crate) fn select(keys: &[String], report: &RideReport, targets: &Targets) -> Result<Vec<Metric>, StudyError> {
    let statics: Vec<String> = static_values(report, targets).into_iter().map(|(k, _)| k).collect();
    let dynamics = dynamic_keys();
    let find = |key: &str| -> Option<Metric> {
        if let Some(i) = statics.iter().position(|k| k == key) {
            return Some(Metric { key: key.into(), source: Source::Static(i) });
        }
        dynamics.iter().position(|k| k == key).map(|i| Metric { key: key.into(), source: Source::Dynamic(i) })
    };
    let wanted: Vec<String> = match keys {
        [] => DEFAULT_METRICS.iter().map(|k| k.to_string()).collect(),
        [all] if all == "all" => statics.iter().chain(&dynamics).cloned().collect(),
        _ => keys.to_vec(),
    };
    let mut out: Vec<Metric> = Vec::new();
    for key in &wanted {
        let m = find(key).ok_or_else(|| StudyError::UnknownMetric {
            name: key.clone(),
            allowed: format!("all, {}, {}", statics.join(", "), dynamics.join(", ")),
        })?;
        if !out.iter().any(|o| o.key == m.key) {
            out.push(m);
        }
    }
    Ok(out)
}

/// Mean and standard error of `samples` (`None` for the error of one sample).
pub(crate) fn mean_and_standard_error(samples: &[f64]) -> (f64, Option<f64>) {
    let n = samples.len() as f64;
    let mean = samples.iter().sum::<f64>() / n;
    if samples.len() < 2 {
        return (mean, None);
    }
    let variance = samples.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, Some((variance / n).sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three samples 1, 2, 6: mean 3, sample variance 7, SE sqrt(7/3).
    #[test]
    fn standard_error_by_hand() {
        let (m, se) = mean_and_standard_error(&[1.0, 2.0, 6.0]);
        assert!((m - 3.0).abs() < 1e-15);
        assert!((se.unwrap() - (7.0_f64 / 3.0).sqrt()).abs() < 1e-15);
        assert_eq!(mean_and_standard_error(&[4.0]), (4.0, None));
    }
}
