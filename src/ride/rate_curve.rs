//! Wheel rates against travel: the energy-balance wheel rates of
//! `ride::installation` evaluated with the motion ratios of each position of
//! a kinematic sweep (`kinematics::sweep`), so a rising- or falling-rate
//! linkage shows as the rates it gives the wheel.
//!
//! At a position with heave motion ratio MR_h (wheel travel per unit element
//! travel) a decoupled heave element of rate k gives the per-wheel heave
//! rate k / (2 MR_h^2) and a corner spring k / MR^2 (`docs/ride.md`); the
//! roll rates follow in the same way from the roll ratios and the bar.

use serde::Serialize;

use super::installation::{AxleInstallation, heave_rate, roll_rate};
use crate::kinematics::resolve::set_motion_ratios;
use crate::kinematics::{AxleKinematics, AxleOutputs};
use crate::setup::Axle;

/// Wheel rates at one position of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelRatePoint {
    /// The sweep's travel at this position [m] (roll sweeps: roll angle [rad]).
    pub travel: f64,
    /// Per-wheel wheel rate in heave with this position's motion ratios [N/m].
    pub heave: f64,
    /// Per-wheel wheel rate in roll (springs and bar) with this position's ratios [N/m].
    pub roll: f64,
}

/// Wheel rates of `axle` (named `name`, with the kinematics `k`) at each
/// position of `points`.
pub fn wheel_rates_along(axle: &Axle, name: &str, k: &AxleKinematics, points: &[AxleOutputs]) -> Vec<WheelRatePoint> {
    points
        .iter()
        .map(|o| {
            let mut at = axle.clone();
            // The typed values are replaced here on purpose; the differences
            // are reported once, by `kinematics::resolve`, at the static position.
            set_motion_ratios(&mut at, name, k.layout, o, &mut Vec::new());
            let kw = AxleInstallation::of(&at).stiffness_matrix();
            WheelRatePoint { travel: o.travel, heave: heave_rate(&kw), roll: roll_rate(&kw) }
        })
        .collect()
}
