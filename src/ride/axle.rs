//! Per-axle ride quantities: motion ratios, wheel and ride rates, sprung and
//! unsprung frequencies, critical damping and damping ratios (thesis eqs.
//! 3.1-3.6, 3.15-3.17), roll stiffness (corrected eqs. 3.37-3.38) and the
//! static corner loads and sag.
//!
//! Per-corner values treat the axle as two quarter cars with the sprung
//! mass m_s,axle / 2 each. Frequencies in heave use the heave wheel rate;
//! roll-mode damping uses the roll wheel rate.

use serde::Serialize;

use super::installation::{AxleInstallation, bump_rate, heave_rate, roll_rate};
use super::mass::MassBreakdown;
use super::oscillator::{critical_damping, natural_frequency, series};
use crate::setup::{Axle, Suspension};
use crate::units::STANDARD_GRAVITY;

/// Ride quantities of one axle; per wheel unless said otherwise.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AxleRide {
    /// Sprung mass on the axle, both wheels [kg].
    pub sprung_mass: f64,
    /// Unsprung mass of the axle, both wheels [kg].
    pub unsprung_mass: f64,
    /// Wheel travel per unit spring travel in heave [-].
    pub motion_ratio_heave: f64,
    /// Wheel travel per unit spring travel in roll [-].
    pub motion_ratio_roll: f64,
    /// Wheel rate in heave [N/m].
    pub wheel_rate_heave: f64,
    /// Wheel rate in roll (springs and bar) [N/m].
    pub wheel_rate_roll: f64,
    /// Wheel rate for one wheel moving, the other held [N/m].
    pub wheel_rate_bump: f64,
    /// Tyre vertical stiffness [N/m].
    pub tyre_rate: f64,
    /// Tyre damping [N s/m].
    pub tyre_damping: f64,
    /// Ride rate in heave: wheel rate in series with the tyre (eq. 3.4) [N/m].
    pub ride_rate: f64,
    /// Ride rate in roll [N/m].
    pub ride_rate_roll: f64,
    /// Sprung natural frequency of the quarter car in heave (eq. 3.5) [Hz].
    pub sprung_frequency: f64,
    /// Unsprung (wheel hop) frequency (eq. 3.6) [Hz].
    pub unsprung_frequency: f64,
    /// Critical damping in heave at the wheel, 2 sqrt(K_R m_s) (eq. 3.15) [N s/m].
    pub critical_damping: f64,
    /// Critical damping in heave at the damper (eq. 3.17 with the mode's sharing) [N s/m].
    pub critical_damping_at_damper: f64,
    /// Critical damping in roll at the wheel [N s/m].
    pub critical_damping_roll: f64,
    /// Critical damping in roll at the damper [N s/m].
    pub critical_damping_roll_at_damper: f64,
    /// Damping at the wheel in heave [N s/m].
    pub wheel_damping_heave: f64,
    /// Damping at the wheel in roll [N s/m].
    pub wheel_damping_roll: f64,
    /// Quarter-car damping ratio in heave, c_heave / (2 sqrt(K_R m_s)) (eq.
    /// 3.15; not a modal damping ratio of the full car, see `modes`) [-].
    #[serde(rename = "quarter_car_damping_ratio")]
    pub damping_ratio: f64,
    /// Quarter-car damping ratio in roll (on the roll ride rate) [-].
    #[serde(rename = "quarter_car_damping_ratio_roll")]
    pub damping_ratio_roll: f64,
    /// Roll stiffness of the axle, springs, bar and tyres in series [N m/rad].
    pub roll_stiffness: f64,
    /// Static load on one tyre [N].
    pub corner_load: f64,
    /// Static sprung load on one wheel [N].
    pub sprung_corner_load: f64,
    /// Static wheel travel of the springs from free length (no preload) [m].
    pub spring_sag: f64,
    /// Static tyre deflection [m].
    pub tyre_deflection: f64,
    /// Static compression of the heave (or corner) spring itself [m].
    pub spring_compression: f64,
}

/// Tyre damping of an axle's tyre [N s/m]: given, or from the ratio to
/// 2 sqrt(k_t m_u,corner), or zero.
pub fn tyre_damping(axle: &Axle, unsprung_corner: f64) -> f64 {
    match (axle.tyre_damping, axle.tyre_damping_ratio) {
        (Some(c), _) => c.si(),
        (None, Some(ratio)) => ratio.si() * critical_damping(axle.tyre_rate.si(), unsprung_corner),
        (None, None) => 0.0,
    }
}

/// (heave, roll) motion ratios of the springs [-].
fn motion_ratios(axle: &Axle) -> (f64, f64) {
    match &axle.suspension {
        Suspension::Decoupled(d) => (d.heave_motion_ratio.si(), d.roll_motion_ratio.si()),
        Suspension::Corner(c) => (c.motion_ratio.si(), c.motion_ratio.si()),
    }
}

/// Wheel damping per unit damper coefficient, (heave, roll) [-]: the factor
/// that refers a damper coefficient to the wheel.
fn damper_to_wheel(installation: &AxleInstallation) -> (f64, f64) {
    let unit: Vec<_> = installation.dampers.iter().map(|e| e.installation * e.installation.transpose()).collect();
    let heave: f64 = unit.iter().map(heave_rate).sum();
    let roll: f64 = unit.iter().map(roll_rate).sum();
    (heave, roll)
}

/// Ride quantities of `axle` (front when `front`) of a car with masses `m`.
pub fn axle_ride(axle: &Axle, front: bool, m: &MassBreakdown) -> AxleRide {
    let installation = AxleInstallation::of(axle);
    let k = installation.stiffness_matrix();
    let c = installation.damping_matrix();
    let (wr_heave, wr_roll, wr_bump) = (heave_rate(&k), roll_rate(&k), bump_rate(&k));
    let (c_heave, c_roll) = (heave_rate(&c), roll_rate(&c));
    let (to_wheel_heave, to_wheel_roll) = damper_to_wheel(&installation);
    let kt = axle.tyre_rate.si();
    let ms = m.sprung_corner(front);
    let mu = m.unsprung_corner(front);
    let ride_rate = series(wr_heave, kt);
    let ride_rate_roll = series(wr_roll, kt);
    let c_crit = critical_damping(ride_rate, ms);
    let c_crit_roll = critical_damping(ride_rate_roll, ms);
    let track = axle.track.si();
    let corner_load = m.axle_total(front) * STANDARD_GRAVITY / 2.0;
    let sprung_corner_load = ms * STANDARD_GRAVITY;
    let spring_sag = sprung_corner_load / wr_heave;
    let (mr_heave, mr_roll) = motion_ratios(axle);
    AxleRide {
        sprung_mass: 2.0 * ms,
        unsprung_mass: 2.0 * mu,
        motion_ratio_heave: mr_heave,
        motion_ratio_roll: mr_roll,
        wheel_rate_heave: wr_heave,
        wheel_rate_roll: wr_roll,
        wheel_rate_bump: wr_bump,
        tyre_rate: kt,
        tyre_damping: tyre_damping(axle, mu),
        ride_rate,
        ride_rate_roll,
        sprung_frequency: natural_frequency(ride_rate, ms),
        unsprung_frequency: natural_frequency(wr_heave + kt, mu),
        critical_damping: c_crit,
        critical_damping_at_damper: c_crit / to_wheel_heave,
        critical_damping_roll: c_crit_roll,
        critical_damping_roll_at_damper: c_crit_roll / to_wheel_roll,
        wheel_damping_heave: c_heave,
        wheel_damping_roll: c_roll,
        damping_ratio: c_heave / c_crit,
        damping_ratio_roll: c_roll / c_crit_roll,
        roll_stiffness: ride_rate_roll * track * track / 2.0,
        corner_load,
        sprung_corner_load,
        spring_sag,
        tyre_deflection: corner_load / kt,
        spring_compression: spring_sag / mr_heave,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ride::mass::mass_breakdown;
    use crate::setup::{EMBEDDED_DEFAULT, parse_setup};
    use std::f64::consts::PI;

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    /// Table 3.1 front axle by hand (mode motion ratios 0.5, sprung corner
    /// 70.8855 / 2 = 35.44275 kg, unsprung corner 11.35725 kg):
    /// WR_heave = 20 / (2 x 0.25) = 40 N/mm; K_R = 40 x 100 / 140 =
    /// 28.5714 N/mm; f_s = sqrt(28571.43 / 35.44275) / 2 pi = 4.5188 Hz;
    /// f_u = sqrt(140000 / 11.35725) / 2 pi = 17.6703 Hz;
    /// c_crit = 2 sqrt(28571.43 x 35.44275) = 2012.61 N s/m (eq. 3.15),
    /// equal to 4 pi f_s m_s (eq. 3.16);
    /// at the damper (eq. 3.17 with sharing 1/2): 2012.61 x 0.5^2 x 2 = 1006.31;
    /// zeta = c_w / c_crit with c_w = 503.2 / (2 x 0.25) = 1006.4 N s/m: 0.50005.
    /// WR_roll = 15 / 0.5 = 30 N/mm, K_phi = (30 x 100 / 130) N/mm x 1.22^2 / 2
    /// = 17174.15 N m/rad.
    #[test]
    fn table_3_1_front_axle_by_hand() {
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let m = mass_breakdown(&setup).unwrap();
        let a = axle_ride(&setup.front, true, &m);
        let tol = 1e-9; // arithmetic only: the hand values are exact to 1e-9 relative
        assert!(rel(a.wheel_rate_heave, 40_000.0) < tol);
        assert!(rel(a.wheel_rate_roll, 30_000.0) < tol);
        assert!(rel(a.wheel_rate_bump, 35_000.0) < tol);
        assert!(rel(a.ride_rate, 4.0e6 / 140.0) < tol);
        let fs = (4.0e6 / 140.0 / 35.44275_f64).sqrt() / (2.0 * PI);
        assert!(rel(a.sprung_frequency, fs) < tol);
        assert!(rel(a.sprung_frequency, 4.518_792_5) < 1e-7);
        assert!(rel(a.unsprung_frequency, (140_000.0 / 11.357_25_f64).sqrt() / (2.0 * PI)) < tol);
        assert!(rel(a.critical_damping, 4.0 * PI * fs * 35.44275) < tol);
        assert!(rel(a.critical_damping_at_damper, 4.0 * PI * fs * 35.44275 * 0.5) < tol);
        assert!(rel(a.damping_ratio, 1006.4 / (4.0 * PI * fs * 35.44275)) < tol);
        assert!(rel(a.roll_stiffness, 3.0e6 / 130.0 * 1.22 * 1.22 / 2.0) < tol);
        // Tyre damping: 0.027 x 2 sqrt(100000 x 11.35725) = 57.5525 N s/m.
        assert!(rel(a.tyre_damping, 0.027 * 2.0 * (100_000.0 * 11.357_25_f64).sqrt()) < tol);
        // Static: corner load 93.6 x 9.80665 / 2; sag 35.44275 x 9.80665 / 40000.
        assert!(rel(a.corner_load, 93.6 * 9.806_65 / 2.0) < tol);
        assert!(rel(a.spring_sag, 35.442_75 * 9.806_65 / 40_000.0) < tol);
        assert!(rel(a.spring_compression, 2.0 * a.spring_sag) < tol);
    }
}
