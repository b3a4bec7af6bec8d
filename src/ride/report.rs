//! Every static ride quantity of a setup in one report: the numbers an
//! engineer checks before touching a damper. `setupbench ride` prints it and
//! the TUI's Ride tab draws it.

use serde::Serialize;

use super::axle::{AxleRide, axle_ride};
use super::heave_pitch::{HeavePitch, heave_pitch};
use super::load_transfer::{LoadTransfer, load_transfer};
use super::mass::{MassBreakdown, mass_breakdown};

/// Why a report could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RideError {
    /// The setup's masses cannot be resolved (the setup was not validated).
    #[error("mass.unsprung: the unsprung mass cannot be resolved (validate the setup first)")]
    UnresolvedMass,
    /// The hardpoints do not assemble.
    #[error("{0}")]
    Kinematics(#[from] crate::kinematics::resolve::KinematicsError),
}

/// The ride report; SI units, per wheel unless said otherwise.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RideReport {
    /// Sprung mass including driver [kg].
    pub sprung_mass: f64,
    /// Body heave frequency from the coupled heave-pitch model [Hz].
    pub heave_frequency: f64,
    /// Body pitch frequency from the coupled heave-pitch model [Hz].
    pub pitch_frequency: f64,
    /// Heave-mode node ahead of the sprung CG [m].
    pub heave_node_ahead_of_cg: f64,
    /// Pitch-mode node (pitch centre) ahead of the sprung CG [m].
    pub pitch_node_ahead_of_cg: f64,
    /// Front over rear quarter-car sprung frequency [-].
    pub frequency_ratio: f64,
    /// Body roll frequency [Hz].
    pub roll_frequency: f64,
    /// Damping ratio of the body as a 1-DOF roll oscillator about the roll
    /// axis (dampers only, wheels held) [-].
    #[serde(rename = "roll_axis_damping_ratio")]
    pub roll_damping_ratio: f64,
    /// Roll angle per g [deg/g].
    pub roll_gradient_deg_per_g: f64,
    /// Front share of lateral load transfer [fraction].
    pub lltd_front: f64,
    /// Pitch angle per g of braking [deg/g].
    pub pitch_gradient_deg_per_g: f64,
    /// Front axle's rates, frequencies and damping, per wheel.
    pub front: AxleRide,
    /// Rear axle's rates, frequencies and damping, per wheel.
    pub rear: AxleRide,
    /// Lateral and longitudinal load transfer.
    pub load_transfer: LoadTransfer,
    /// Vehicle mass, sprung CG position and sprung inertias.
    pub mass: MassSummary,
}

/// Mass breakdown as reported.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MassSummary {
    /// Vehicle mass including driver [kg].
    pub total: f64,
    /// Sprung CG behind the front axle [m].
    pub sprung_cg_x: f64,
    /// Sprung CG height [m].
    pub sprung_cg_height: f64,
    /// Sprung pitch inertia about the sprung CG, driver included [kg m^2].
    pub pitch_inertia: f64,
    /// Sprung roll inertia about the sprung CG, driver included [kg m^2].
    pub roll_inertia: f64,
}

/// Compute the ride report of a validated setup. An axle with hardpoints
/// uses its kinematic motion ratios and roll centre at the static position
/// (`kinematics::resolve`).
pub fn ride_report(setup: &crate::kinematics::Resolved) -> Result<RideReport, RideError> {
    let m: MassBreakdown = mass_breakdown(setup).ok_or(RideError::UnresolvedMass)?;
    let front = axle_ride(&setup.front, true, &m);
    let rear = axle_ride(&setup.rear, false, &m);
    let hp: HeavePitch = heave_pitch(
        m.sprung,
        m.pitch_inertia,
        2.0 * front.ride_rate,
        2.0 * rear.ride_rate,
        m.sprung_cg_x,
        m.wheelbase - m.sprung_cg_x,
    );
    let lt = load_transfer(
        &m,
        &front,
        &rear,
        [setup.front.track.si(), setup.rear.track.si()],
        [setup.front.roll_centre_height.si(), setup.rear.roll_centre_height.si()],
    );
    Ok(RideReport {
        sprung_mass: m.sprung,
        heave_frequency: hp.heave.frequency,
        pitch_frequency: hp.pitch.frequency,
        heave_node_ahead_of_cg: hp.heave.node_ahead_of_cg,
        pitch_node_ahead_of_cg: hp.pitch.node_ahead_of_cg,
        frequency_ratio: front.sprung_frequency / rear.sprung_frequency,
        roll_frequency: lt.roll_frequency,
        roll_damping_ratio: lt.roll_damping_ratio,
        roll_gradient_deg_per_g: lt.roll_gradient_deg_per_g,
        lltd_front: lt.lltd_front,
        pitch_gradient_deg_per_g: lt.pitch_gradient_deg_per_g,
        front,
        rear,
        load_transfer: lt,
        mass: MassSummary {
            total: m.total,
            sprung_cg_x: m.sprung_cg_x,
            sprung_cg_height: m.sprung_cg_height,
            pitch_inertia: m.pitch_inertia,
            roll_inertia: m.roll_inertia,
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::Setup;
    use crate::setup::{DecoupledSuspension, EMBEDDED_DEFAULT, Suspension, parse_setup};
    use crate::units::{STANDARD_GRAVITY, Stiffness};

    fn fsae() -> Setup {
        parse_setup(EMBEDDED_DEFAULT, "t").unwrap()
    }

    /// Roll gradient by hand for Table 3.1 with the file's assumptions:
    /// K_phi,f = 17174.15, K_phi,r = (50 x 100 / 150) N/mm x 1.18^2 / 2 =
    /// 23206.67 N m/rad; h_s = 0.293616 m, h_ra = 0.03 + 0.02 x 0.57 = 0.0414 m;
    /// RG = 164.85 x 9.80665 x (0.293616 - 0.0414) / 40380.82 rad/g.
    #[test]
    fn roll_gradient_by_hand() {
        let r = ride_report(&crate::kinematics::resolve(&fsae()).unwrap()).unwrap();
        let kf = 3.0e6 / 130.0 * 1.22 * 1.22 / 2.0;
        let kr = 5.0e6 / 150.0 * 1.18 * 1.18 / 2.0;
        let hs = (208.0 * 0.28 - 43.15 * 0.228) / 164.85;
        let d = hs - (0.03 + 0.02 * 0.57);
        let rg = 164.85 * STANDARD_GRAVITY * d / (kf + kr) * 180.0 / std::f64::consts::PI;
        assert!((r.roll_gradient_deg_per_g - rg).abs() < 1e-9 * rg);
        assert!((r.roll_gradient_deg_per_g - 0.578).abs() < 1e-3, "{}", r.roll_gradient_deg_per_g);
    }

    /// Moment balance: sum of axle transfers x track = m g h for any split
    /// of roll stiffness (geometric + elastic + unsprung is the whole moment).
    #[test]
    fn load_transfer_moments_sum_to_m_g_h_for_any_roll_split() {
        for roll_spring in [5_000.0, 15_000.0, 60_000.0] {
            let mut setup = fsae();
            if let Suspension::Decoupled(DecoupledSuspension { roll_spring: k, .. }) = &mut setup.front.suspension {
                *k = Stiffness::new(roll_spring);
            }
            let r = ride_report(&crate::kinematics::resolve(&setup).unwrap()).unwrap();
            let moment = r.load_transfer.front.total * 1.22 + r.load_transfer.rear.total * 1.18;
            let expected = 208.0 * STANDARD_GRAVITY * 0.28;
            assert!((moment - expected).abs() < 1e-9 * expected, "{moment} vs {expected}");
        }
    }

    /// Stiffer front roll springs move LLTD forward.
    #[test]
    fn lltd_follows_roll_stiffness() {
        let base = ride_report(&crate::kinematics::resolve(&fsae()).unwrap()).unwrap().lltd_front;
        let mut setup = fsae();
        if let Suspension::Decoupled(d) = &mut setup.front.suspension {
            d.roll_spring = Stiffness::new(30_000.0);
        }
        assert!(ride_report(&crate::kinematics::resolve(&setup).unwrap()).unwrap().lltd_front > base);
    }

    /// Longitudinal transfer m g h / L = 208 x 9.80665 x 0.28 / 1.53 (eq. 3.59).
    #[test]
    fn longitudinal_transfer_by_hand() {
        let r = ride_report(&crate::kinematics::resolve(&fsae()).unwrap()).unwrap();
        let expected = 208.0 * STANDARD_GRAVITY * 0.28 / 1.53;
        assert!((r.load_transfer.longitudinal_transfer - expected).abs() < 1e-9 * expected);
        // Wheel loads sum to the weight.
        let weight = 2.0 * (r.front.corner_load + r.rear.corner_load);
        assert!((weight - 208.0 * STANDARD_GRAVITY).abs() < 1e-9);
    }
}
