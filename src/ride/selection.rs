//! Spring selection, the thesis's inverse path (section 3.3.2.2, eqs.
//! 3.28-3.40 as corrected in `docs/thesis-corrections.md`): from target heave ride
//! frequencies, a roll gradient and an LLTD to spring and bar rates.
//!
//! 1. Heave, per axle: K_R = (2 pi f)^2 m_s,corner (eq. 3.28);
//!    WR = K_R K_T / (K_T - K_R) (eq. 3.29 corrected; impossible when
//!    K_R >= K_T); spring from the installation (decoupled
//!    k_h = 2 MR_h^2 WR, corner k = MR^2 WR, see [`super::installation`]).
//! 2. Roll: K_phi = m_s d / RG (eqs. 3.31-3.34, RG in rad per m/s^2).
//! 3. Split: the thesis's eq. 3.35 takes LLTD as the roll-stiffness share,
//!    but the real front share of load transfer also carries the geometric
//!    and unsprung parts. Here the share x = K_phi,f / K_phi is solved so the
//!    *load transfer* distribution equals the target: with
//!    dW_f = A_f + B_f x and dW_r = A_r + B_r x (see [`super::load_transfer`]),
//!    lambda (dW_f + dW_r) = dW_f is linear in x. A target outside what
//!    x in (0, 1) reaches is an error that gives the reachable range.
//! 4. Per axle K_eff = 2 K_phi,i / t^2 (eq. 3.37 corrected), WR_roll =
//!    series inverse with the tyre; decoupled roll spring k_r = 2 MR_r^2
//!    WR_roll; corner layout: the bar supplies what the corner springs do
//!    not, k_b = (WR_roll - k / MR^2) MR_b^2 / 2 (error if negative).
//! 5. Optional rounding to a catalogue step; the report gives what the
//!    rounded springs really achieve, recomputed by [`super::ride_report`].

use serde::Serialize;

use super::mass::{MassBreakdown, mass_breakdown};
use super::oscillator::{series_inverse, stiffness_for_frequency};
use super::report::{RideReport, ride_report};
use crate::setup::{Axle, Setup, Suspension};
use crate::units::{Dimension, Ratio, Stiffness, format_display};

/// What the springs must achieve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpringTargets {
    /// Heave ride frequency (quarter car), front and rear [Hz].
    pub heave_frequency: [f64; 2],
    /// Roll angle per lateral acceleration [rad/(m/s^2)].
    pub roll_gradient: f64,
    /// Front share of the lateral load transfer [fraction].
    pub lltd_front: f64,
    /// Catalogue step to round spring and bar rates to [N/m], if any.
    pub step: Option<f64>,
}

/// Why the targets cannot be met.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SelectionError {
    /// A target that needs a ride rate at or above the tyre rate (eq. 3.29).
    #[error("{axle} {mode}: the target needs a ride rate of {} but the tyre rate is only {}; a ride rate must stay below the tyre rate (eq. 3.29)", show(*.needed), show(*.tyre))]
    RideRateNotBelowTyre {
        /// `front` or `rear`.
        axle: &'static str,
        /// `heave` or `roll`.
        mode: &'static str,
        /// The ride rate the target needs [N/m].
        needed: f64,
        /// The tyre rate [N/m].
        tyre: f64,
    },
    /// An LLTD target outside what the roll centres and masses allow [fraction].
    #[error("lltd {target:.3} cannot be reached with these roll centres and masses: reachable {min:.3} to {max:.3}")]
    LltdOutOfReach {
        /// The target front share [fraction].
        target: f64,
        /// Smallest reachable front share [fraction].
        min: f64,
        /// Largest reachable front share [fraction].
        max: f64,
    },
    /// Corner springs that alone give more roll rate than the target: the bar would be negative.
    #[error("{axle}: the corner springs alone give a roll wheel rate of {} but the target needs {}; a bar cannot be negative (softer springs or a lower LLTD share)", show(*.springs), show(*.needed))]
    NegativeBar {
        /// `front` or `rear`.
        axle: &'static str,
        /// Roll wheel rate of the springs alone [N/m].
        springs: f64,
        /// Roll wheel rate the target needs [N/m].
        needed: f64,
    },
    /// A target value outside its allowed range.
    #[error("{field} = {value}: {reason}")]
    BadTarget {
        /// The target's field name.
        field: &'static str,
        /// The value given (SI).
        value: f64,
        /// What is allowed.
        reason: &'static str,
    },
    /// The setup's masses cannot be resolved (the setup was not validated).
    #[error("the setup's masses cannot be resolved")]
    UnresolvedMass,
    /// The hardpoints do not assemble.
    #[error(transparent)]
    Kinematics(#[from] crate::kinematics::resolve::KinematicsError),
}

fn show(stiffness: f64) -> String {
    format_display(stiffness, Dimension::Stiffness)
}

/// One selected element of an axle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SelectedRate {
    /// Dotted setup path of the element's rate, e.g. `front.suspension.decoupled.heave_spring`.
    pub field: String,
    /// Rate that meets the target exactly [N/m].
    pub exact: f64,
    /// Rate after rounding to the catalogue step (or the exact rate) [N/m].
    pub chosen: f64,
}

/// The selection and what it achieves.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpringSelection {
    /// Selected rates, front then rear, heave element (or corner spring)
    /// then roll element (or bar).
    pub rates: Vec<SelectedRate>,
    /// Front share of the roll stiffness that meets the LLTD target [fraction].
    pub roll_stiffness_share_front: f64,
    /// Setup fields set besides the rates (e.g. a bar motion ratio assumed
    /// equal to the spring's), with their values.
    pub assumed: Vec<(String, f64)>,
    /// The setup with the chosen rates.
    #[serde(skip)]
    pub setup: Setup,
    /// Ride report of the chosen rates: what they really give.
    pub achieved: RideReport,
}

fn round_to(value: f64, step: Option<f64>) -> f64 {
    match step {
        Some(s) if s > 0.0 => ((value / s).round() * s).max(s),
        _ => value,
    }
}

/// Select springs (and bars) for `targets` on the masses and geometry of
/// `setup`, keeping its layouts and motion ratios. A setup with hardpoints is
/// resolved through its kinematics first (`kinematics::resolve`), so the
/// motion ratios and roll centres are those `ride_report` will use.
pub fn select_springs(
    setup: &crate::kinematics::Resolved,
    targets: &SpringTargets,
) -> Result<SpringSelection, SelectionError> {
    check_targets(targets)?;
    let m = mass_breakdown(setup).ok_or(SelectionError::UnresolvedMass)?;
    let mut new = setup.analysed().clone();
    let mut rates = Vec::new();
    let mut assumed = Vec::new();

    let share = roll_share(setup, &m, targets)?;
    let d = roll_arm(setup, &m);
    let k_phi_total = m.sprung * d / targets.roll_gradient;

    for (i, name) in ["front", "rear"].into_iter().enumerate() {
        let front = i == 0;
        let axle: &Axle = if front { &setup.front } else { &setup.rear };
        let kt = axle.tyre_rate.si();
        let ride = stiffness_for_frequency(targets.heave_frequency[i], m.sprung_corner(front));
        let wr_heave = series_inverse(ride, kt).ok_or(SelectionError::RideRateNotBelowTyre {
            axle: name,
            mode: "heave",
            needed: ride,
            tyre: kt,
        })?;
        let k_phi = if front { share } else { 1.0 - share } * k_phi_total;
        let k_eff = 2.0 * k_phi / axle.track.si().powi(2);
        let wr_roll = series_inverse(k_eff, kt).ok_or(SelectionError::RideRateNotBelowTyre {
            axle: name,
            mode: "roll",
            needed: k_eff,
            tyre: kt,
        })?;
        let target_axle = if front { &mut new.front } else { &mut new.rear };
        match &mut target_axle.suspension {
            Suspension::Decoupled(dc) => {
                let heave = 2.0 * dc.heave_motion_ratio.si().powi(2) * wr_heave;
                let roll = 2.0 * dc.roll_motion_ratio.si().powi(2) * wr_roll;
                let (h, r) = (round_to(heave, targets.step), round_to(roll, targets.step));
                dc.heave_spring = Stiffness::new(h);
                dc.roll_spring = Stiffness::new(r);
                let path = format!("{name}.suspension.decoupled");
                rates.push(SelectedRate { field: format!("{path}.heave_spring"), exact: heave, chosen: h });
                rates.push(SelectedRate { field: format!("{path}.roll_spring"), exact: roll, chosen: r });
            }
            Suspension::Corner(c) => {
                let mr = c.motion_ratio.si();
                let spring = mr * mr * wr_heave;
                let chosen_spring = round_to(spring, targets.step);
                let bar_mr = match c.bar_motion_ratio {
                    Some(r) => r.si(),
                    None => {
                        assumed.push((format!("{name}.suspension.corner.bar_motion_ratio"), mr));
                        c.bar_motion_ratio = Some(Ratio::new(mr));
                        mr
                    }
                };
                let from_springs = chosen_spring / (mr * mr);
                if wr_roll < from_springs {
                    return Err(SelectionError::NegativeBar { axle: name, springs: from_springs, needed: wr_roll });
                }
                let exact_spring_bar = (wr_roll - spring / (mr * mr)) * bar_mr * bar_mr / 2.0;
                let bar = (wr_roll - from_springs) * bar_mr * bar_mr / 2.0;
                let chosen_bar = match targets.step {
                    Some(s) if s > 0.0 => (bar / s).round() * s,
                    _ => bar,
                };
                c.spring = Stiffness::new(chosen_spring);
                c.bar_rate = Some(Stiffness::new(chosen_bar));
                let path = format!("{name}.suspension.corner");
                rates.push(SelectedRate { field: format!("{path}.spring"), exact: spring, chosen: chosen_spring });
                rates.push(SelectedRate {
                    field: format!("{path}.bar_rate"),
                    exact: exact_spring_bar,
                    chosen: chosen_bar,
                });
            }
        }
    }
    let chosen = setup.edited(|s| {
        s.front.suspension = new.front.suspension.clone();
        s.rear.suspension = new.rear.suspension.clone();
    })?;
    let achieved = ride_report(&chosen).map_err(|_| SelectionError::UnresolvedMass)?;
    Ok(SpringSelection { rates, roll_stiffness_share_front: share, assumed, setup: new, achieved })
}

fn check_targets(t: &SpringTargets) -> Result<(), SelectionError> {
    for (field, f) in [("heave_frequency front", t.heave_frequency[0]), ("heave_frequency rear", t.heave_frequency[1])]
    {
        if !(f > 0.0 && f.is_finite()) {
            return Err(SelectionError::BadTarget { field, value: f, reason: "must be a positive frequency" });
        }
    }
    if !(t.roll_gradient > 0.0 && t.roll_gradient.is_finite()) {
        return Err(SelectionError::BadTarget {
            field: "roll_gradient",
            value: t.roll_gradient,
            reason: "must be positive",
        });
    }
    if !(t.lltd_front > 0.0 && t.lltd_front < 1.0) {
        return Err(SelectionError::BadTarget {
            field: "lltd",
            value: t.lltd_front,
            reason: "must lie between 0 and 1",
        });
    }
    if let Some(s) = t.step
        && !(s > 0.0 && s.is_finite())
    {
        return Err(SelectionError::BadTarget { field: "step", value: s, reason: "must be a positive rate" });
    }
    Ok(())
}

/// Roll arm d = h_s - h_ra [m].
fn roll_arm(setup: &Setup, m: &MassBreakdown) -> f64 {
    let (hf, hr) = (setup.front.roll_centre_height.si(), setup.rear.roll_centre_height.si());
    m.sprung_cg_height - (hf + (hr - hf) * m.sprung_cg_x / m.wheelbase)
}

/// Front roll-stiffness share x that gives the target LLTD (step 3).
fn roll_share(setup: &Setup, m: &MassBreakdown, t: &SpringTargets) -> Result<f64, SelectionError> {
    let d = roll_arm(setup, m);
    let (tf, tr) = (setup.front.track.si(), setup.rear.track.si());
    let a_f =
        (m.unsprung_front * m.unsprung_cg_height_front + m.sprung_front * setup.front.roll_centre_height.si()) / tf;
    let b_f = m.sprung * d / tf;
    let a_r = (m.unsprung_rear * m.unsprung_cg_height_rear + m.sprung_rear * setup.rear.roll_centre_height.si()) / tr
        + m.sprung * d / tr;
    let b_r = -m.sprung * d / tr;
    let lltd = |x: f64| (a_f + b_f * x) / (a_f + a_r + (b_f + b_r) * x);
    let lambda = t.lltd_front;
    let x = (a_f - lambda * (a_f + a_r)) / (lambda * (b_f + b_r) - b_f);
    if !(x > 0.0 && x < 1.0) {
        return Err(SelectionError::LltdOutOfReach { target: lambda, min: lltd(0.0), max: lltd(1.0) });
    }
    Ok(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::{EMBEDDED_DEFAULT, parse_setup};
    use crate::units::{DEG_PER_RAD, STANDARD_GRAVITY};

    fn targets(step: Option<f64>) -> SpringTargets {
        SpringTargets {
            heave_frequency: [4.0, 4.4],
            roll_gradient: 0.6 / DEG_PER_RAD / STANDARD_GRAVITY,
            lltd_front: 0.48,
            step,
        }
    }

    /// Round trip: select, recompute with the ride calculation, and find the
    /// targets met (exactly without rounding).
    #[test]
    fn round_trip_meets_targets_exactly() {
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let s = select_springs(&crate::kinematics::resolve(&setup).unwrap(), &targets(None)).unwrap();
        let r = &s.achieved;
        assert!((r.front.sprung_frequency - 4.0).abs() < 1e-9);
        assert!((r.rear.sprung_frequency - 4.4).abs() < 1e-9);
        assert!((r.roll_gradient_deg_per_g - 0.6).abs() < 1e-9);
        assert!((r.lltd_front - 0.48).abs() < 1e-9);
    }

    /// With a 5 N/mm catalogue step every rate is a multiple of the step and
    /// the achieved values stay near the targets (within what one half step
    /// can move them: a few percent here).
    #[test]
    fn rounded_selection_reports_what_it_really_gives() {
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let s = select_springs(&crate::kinematics::resolve(&setup).unwrap(), &targets(Some(5_000.0))).unwrap();
        for rate in &s.rates {
            let steps = rate.chosen / 5_000.0;
            assert!((steps - steps.round()).abs() < 1e-9, "{rate:?}");
            assert!((rate.chosen - rate.exact).abs() <= 2_500.0 + 1e-9);
        }
        let r = &s.achieved;
        assert!((r.front.sprung_frequency - 4.0).abs() < 0.2);
        assert!((r.roll_gradient_deg_per_g - 0.6).abs() < 0.06);
        // The achieved values are recomputed from the rounded setup, not the targets.
        assert_eq!(ride_report(&crate::kinematics::resolve(&s.setup).unwrap()).unwrap(), s.achieved);
    }

    /// With hardpoints, the selection works on the kinematic motion ratios:
    /// a typed heave motion ratio that disagrees with the linkage (0.6 against
    /// the hardpoints' 0.5) does not stop the targets being met exactly as
    /// the ride calculation (which uses the kinematics) sees them.
    #[test]
    fn selection_uses_the_kinematic_motion_ratios() {
        let text = EMBEDDED_DEFAULT.replace("heave_motion_ratio = 0.5", "heave_motion_ratio = 0.6");
        assert_ne!(text, EMBEDDED_DEFAULT);
        let setup = parse_setup(&text, "t").unwrap();
        assert!(setup.front.hardpoints.is_some());
        let s = select_springs(&crate::kinematics::resolve(&setup).unwrap(), &targets(None)).unwrap();
        let r = &s.achieved;
        assert!((r.front.motion_ratio_heave - 0.5).abs() < 1e-9, "{}", r.front.motion_ratio_heave);
        assert!((r.front.sprung_frequency - 4.0).abs() < 1e-9, "{}", r.front.sprung_frequency);
        assert!((r.rear.sprung_frequency - 4.4).abs() < 1e-9);
        assert!((r.roll_gradient_deg_per_g - 0.6).abs() < 1e-9);
    }

    #[test]
    fn impossible_targets_are_named() {
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let mut t = targets(None);
        t.heave_frequency[0] = 9.0; // K_R = (2 pi 9)^2 x 35.44 = 113 N/mm > 100 N/mm tyre
        let err = select_springs(&crate::kinematics::resolve(&setup).unwrap(), &t).unwrap_err();
        assert!(matches!(err, SelectionError::RideRateNotBelowTyre { axle: "front", .. }), "{err}");
        let mut t = targets(None);
        t.lltd_front = 0.95;
        assert!(matches!(
            select_springs(&crate::kinematics::resolve(&setup).unwrap(), &t),
            Err(SelectionError::LltdOutOfReach { .. })
        ));
    }
}
