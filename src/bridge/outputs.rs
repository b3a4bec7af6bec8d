//! What a crossing shows: the dynamic amplification factor, maxima, RMS
//! and contact-force minimum of one run, and the thesis's comparisons
//! (section 2.8): a speed sweep, the one-wheel vs two-wheel relative error
//! (Figs. 2.38–2.40), and the effect of EI and of gravity.
//!
//! DAF = max |w_mid(t)| / |w_static| with w_mid the vehicle-induced
//! midspan displacement (self-weight removed) and w_static the static
//! midspan deflection under the vehicle's whole weight (or the force) at
//! midspan, P L^3 / (48 EI) (computed on the FE beam, which is exact for a
//! nodal load). Without gravity only the road-induced interaction loads the
//! bridge and the DAF is the ratio of that response to the static deflection.
//! Vehicle RMS values are over the time any contact is on the deck.

use serde::Serialize;

use super::BridgeError;
use super::coupled::{Crossing, CrossingHistory, simulate};
use super::road_path::RoadPath;
use super::structure::Bridge;
use super::vehicles::Vehicle;
use crate::dynamics::metrics::{peak, rms};

/// Number of bridge frequencies reported.
pub const REPORTED_FREQUENCIES: usize = 5;

/// Summary of one crossing (the CLI's JSON keys).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VbiSummary {
    /// Vehicle name.
    pub vehicle: String,
    /// Speed [m/s].
    pub speed: f64,
    /// Road class letter, None for a smooth road.
    pub road_class: Option<String>,
    /// First bridge natural frequencies (FE) [Hz].
    pub bridge_frequencies: Vec<f64>,
    /// Rayleigh coefficients alpha [1/s] and beta [s].
    pub rayleigh_alpha: f64,
    /// Rayleigh beta [s] (see `rayleigh_alpha`).
    pub rayleigh_beta: f64,
    /// Static midspan deflection under the vehicle's weight at midspan, positive down [m].
    pub static_midspan_deflection: f64,
    /// Largest magnitude of the vehicle-induced midspan displacement [m].
    pub midspan_displacement_max: f64,
    /// Largest magnitude of the midspan acceleration [m/s^2].
    pub midspan_acceleration_max: f64,
    /// Dynamic amplification factor [-].
    pub daf: f64,
    /// RMS body vertical acceleration while on the deck [m/s^2]; None without a body.
    pub vehicle_body_accel_rms: Option<f64>,
    /// RMS pitch acceleration while on the deck [rad/s^2]; None without pitch.
    pub vehicle_pitch_accel_rms: Option<f64>,
    /// Smallest contact force over the run, compression positive [N].
    pub contact_force_min: f64,
    /// True when a contact force went below zero (the model keeps contact; a real tyre would lift off).
    pub contact_lost: bool,
    /// Time step [s].
    pub time_step: f64,
    /// Number of steps.
    pub steps: usize,
}

/// A crossing's summary and histories.
#[derive(Debug, Clone, PartialEq)]
pub struct VbiRun {
    /// Scalar results of the crossing.
    pub summary: VbiSummary,
    /// Time histories of the crossing.
    pub history: CrossingHistory,
}

fn on_deck(history: &CrossingHistory, values: &[f64]) -> Vec<f64> {
    values.iter().zip(&history.on_bridge).filter(|(_, on)| **on).map(|(v, _)| *v).collect()
}

/// Summarise a history.
pub fn summarise(
    bridge: &Bridge,
    vehicle: &Vehicle,
    road: &RoadPath,
    crossing: &Crossing,
    history: &CrossingHistory,
) -> Result<VbiSummary, BridgeError> {
    let static_deflection = -bridge.static_midspan_displacement(vehicle.weight())?;
    let displacement_max = peak(&history.displacement[1]);
    let contact_force_min = history.contact_force.iter().flatten().copied().fold(f64::INFINITY, f64::min);
    Ok(VbiSummary {
        vehicle: vehicle.name().to_string(),
        speed: crossing.speed,
        road_class: road.class.map(|c| c.to_string()),
        bridge_frequencies: bridge.frequencies.iter().take(REPORTED_FREQUENCIES).copied().collect(),
        rayleigh_alpha: bridge.rayleigh.alpha,
        rayleigh_beta: bridge.rayleigh.beta,
        static_midspan_deflection: static_deflection,
        midspan_displacement_max: displacement_max,
        midspan_acceleration_max: peak(&history.acceleration[1]),
        daf: if static_deflection > 0.0 { displacement_max / static_deflection } else { 0.0 },
        vehicle_body_accel_rms: (!history.body_accel.is_empty()).then(|| rms(&on_deck(history, &history.body_accel))),
        vehicle_pitch_accel_rms: (!history.pitch_accel.is_empty())
            .then(|| rms(&on_deck(history, &history.pitch_accel))),
        contact_force_min,
        contact_lost: contact_force_min < 0.0,
        time_step: history.dt,
        steps: history.time.len() - 1,
    })
}

/// Simulate and summarise one crossing.
pub fn run(bridge: &Bridge, vehicle: &Vehicle, road: &RoadPath, crossing: &Crossing) -> Result<VbiRun, BridgeError> {
    let history = simulate(bridge, vehicle, road, crossing)?;
    let summary = summarise(bridge, vehicle, road, crossing, &history)?;
    Ok(VbiRun { summary, history })
}

/// One point of a speed sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpeedPoint {
    /// Speed [m/s].
    pub speed: f64,
    /// Speed parameter alpha = V / (2 f_1 L) (1 at the critical speed of the moving force) [-].
    pub speed_parameter: f64,
    /// Dynamic amplification factor: largest midspan displacement over the static one [-].
    pub daf: f64,
    /// [m]
    pub midspan_displacement_max: f64,
    /// [m/s^2]
    pub midspan_acceleration_max: f64,
    /// [m/s^2]
    pub vehicle_body_accel_rms: Option<f64>,
    /// [N]
    pub contact_force_min: f64,
}

/// DAF and maxima at each of `speeds` [m/s] (the road and everything else as in `crossing`).
pub fn speed_sweep(
    bridge: &Bridge,
    vehicle: &Vehicle,
    road: &RoadPath,
    crossing: &Crossing,
    speeds: &[f64],
) -> Result<Vec<SpeedPoint>, BridgeError> {
    let f1 = bridge.frequencies.first().copied().unwrap_or(0.0);
    speeds
        .iter()
        .map(|&speed| {
            let c = Crossing { speed, ..*crossing };
            let s = run(bridge, vehicle, road, &c)?.summary;
            Ok(SpeedPoint {
                speed,
                speed_parameter: speed / (2.0 * f1 * bridge.beam().length),
                daf: s.daf,
                midspan_displacement_max: s.midspan_displacement_max,
                midspan_acceleration_max: s.midspan_acceleration_max,
                vehicle_body_accel_rms: s.vehicle_body_accel_rms,
                contact_force_min: s.contact_force_min,
            })
        })
        .collect()
}

/// Relative difference between two runs' midspan histories (thesis Fig. 2.40).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunComparison {
    /// Names of the two runs (a is the reference).
    pub a: String,
    /// Name of the run compared with `a`.
    pub b: String,
    /// max |w_a - w_b| / max |w_a| over the common samples, midspan displacement [-].
    pub displacement_relative_error: f64,
    /// max |acc_a - acc_b| / max |acc_a|, midspan acceleration [-].
    pub acceleration_relative_error: f64,
    /// |DAF_b - DAF_a| / DAF_a [-].
    pub daf_relative_error: f64,
    /// Per sample |w_a - w_b| / max |w_a| [-].
    pub displacement_error_history: Vec<f64>,
}

/// Compare two runs sampled at the same times (same speed and time step).
pub fn compare(a: &VbiRun, b: &VbiRun) -> RunComparison {
    let n = a.history.time.len().min(b.history.time.len());
    let relative = |x: &[f64], y: &[f64]| {
        let scale = peak(&x[..n]).max(f64::MIN_POSITIVE);
        (0..n).map(|i| (x[i] - y[i]).abs() / scale).collect::<Vec<f64>>()
    };
    let d = relative(&a.history.displacement[1], &b.history.displacement[1]);
    let acc = relative(&a.history.acceleration[1], &b.history.acceleration[1]);
    RunComparison {
        a: a.summary.vehicle.clone(),
        b: b.summary.vehicle.clone(),
        displacement_relative_error: d.iter().copied().fold(0.0, f64::max),
        acceleration_relative_error: acc.iter().copied().fold(0.0, f64::max),
        daf_relative_error: (b.summary.daf - a.summary.daf).abs() / a.summary.daf.max(f64::MIN_POSITIVE),
        displacement_error_history: d,
    }
}
