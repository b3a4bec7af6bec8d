//! Ride metrics, shared by the spectral estimates and the time simulation:
//! RMS and peak body acceleration, its ISO 2631-1 Wk-weighted RMS, pitch
//! and roll acceleration RMS, and per corner the suspension travel, the
//! dynamic tyre load over static load and the share of time a wheel carries
//! less than 10 % of its static load.

use serde::Serialize;

/// Metrics of one corner.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CornerMetrics {
    /// Corner name (`fl`, `fr`, `rl`, `rr`, or `front`/`rear` for lumped axles).
    pub name: String,
    /// RMS suspension travel (compression about static) [m].
    pub travel_rms: f64,
    /// Largest suspension compression or extension magnitude [m]; time domain only.
    pub travel_max: Option<f64>,
    /// RMS dynamic tyre load [N].
    pub tyre_load_rms: f64,
    /// RMS dynamic tyre load over static load [-].
    pub tyre_load_rms_ratio: f64,
    /// Share of time the tyre load is below 10 % of static [-].
    pub lift_off_fraction: f64,
}

/// Ride metrics of a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RideMetrics {
    /// RMS body vertical acceleration at the sprung CG [m/s^2].
    pub body_accel_rms: f64,
    /// Peak body vertical acceleration magnitude [m/s^2]; time domain only.
    pub body_accel_peak: Option<f64>,
    /// Wk-weighted RMS body vertical acceleration [m/s^2].
    pub body_accel_weighted_rms: f64,
    /// RMS pitch acceleration [rad/s^2].
    pub pitch_accel_rms: f64,
    /// RMS roll acceleration [rad/s^2].
    pub roll_accel_rms: f64,
    /// Per-corner metrics, in the model's corner order.
    pub corners: Vec<CornerMetrics>,
}

/// Root mean square about zero.
pub fn rms(values: &[f64]) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    (values.iter().map(|v| v * v).sum::<f64>() / values.len() as f64).sqrt()
}

/// Largest magnitude.
pub fn peak(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |a, v| a.max(v.abs()))
}
