//! The dampers of a setup and how each is installed: the decoupled layout
//! has a heave and a roll damper per axle (`front_heave`, `front_roll`,
//! `rear_heave`, `rear_roll`), the corner layout a damper per wheel (`fl`,
//! `fr`, `rl`, `rr`).
//!
//! Critical damping at the damper comes from `ride::axle::axle_ride` (eq.
//! 3.15 on the quarter-car ride rate, referred to the damper through the
//! energy-balance installation of `ride::installation`); it is not re-derived
//! here. The damper-to-wheel factor (wheel damping per wheel per unit damper
//! coefficient) is c_crit,wheel / c_crit,damper from that report: for a
//! decoupled element of mode motion ratio MR it is 1 / (2 MR^2) (the element
//! is shared by the two wheels), for a corner damper 1 / MR^2 (eq. 3.17).
//!
//! Velocities convert through the mode motion ratio: damper velocity =
//! wheel velocity / MR in the damper's mode (both wheels together for heave,
//! opposite for roll, one wheel for a corner damper).

use serde::Serialize;

use super::DamperError;
use super::curve::{Branch, DamperCurve, PiecewiseCurve, TableCurve};
use crate::ride::axle::{AxleRide, axle_ride};
use crate::ride::mass_breakdown;
use crate::setup::{Axle, DamperSpec, Setup, Suspension};

/// Which motion a damper is designed for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DamperMode {
    /// Decoupled heave element (also carries pitch).
    Heave,
    /// Decoupled roll element.
    Roll,
    /// Corner damper (heave, roll and pitch).
    Corner,
}

/// One damper of a setup with its installation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DamperSite {
    /// `front_heave`, `rear_roll`, `fl`, ...
    pub name: String,
    /// Front axle (else rear).
    pub front: bool,
    /// The mode the damper is designed for: a decoupled heave or roll element, or a corner damper.
    pub mode: DamperMode,
    /// Wheel travel per unit damper travel in the damper's design mode [-].
    pub motion_ratio: f64,
    /// Wheel damping per wheel per unit damper coefficient in the design mode [-].
    pub damper_to_wheel: f64,
    /// Critical damping at the damper in the design mode (heave for heave and
    /// corner dampers, roll for roll dampers) [N s/m].
    pub critical_damping: f64,
    /// Critical damping at the damper in roll, for corner dampers [N s/m].
    pub critical_damping_roll: Option<f64>,
    /// The setup's linear damper coefficient [N s/m].
    pub linear_damper: f64,
    /// The damper's curve from the setup's `dampers` section, if it gives
    /// one (an entry with only a click map leaves the damper linear).
    pub setup_curve: Option<DamperCurve>,
}

impl DamperSite {
    /// The damper's curve: the setup's `dampers` entry, or else the linear
    /// coefficient as a curve with all four slopes equal.
    pub fn curve(&self, knee_velocity: f64) -> Result<DamperCurve, DamperError> {
        match &self.setup_curve {
            Some(c) => Ok(c.clone()),
            None => {
                let b =
                    Branch { low_speed_slope: self.linear_damper, high_speed_slope: self.linear_damper, knee_velocity };
                Ok(DamperCurve::Piecewise(PiecewiseCurve::new(b, b, 0.0)?))
            }
        }
    }

    /// The setup's `dampers` entry for this damper, if any (curve, clicks).
    pub fn spec<'a>(&self, setup: &'a Setup) -> Option<&'a DamperSpec> {
        let axle = if self.front { &setup.front } else { &setup.rear };
        let d = axle.dampers.as_ref()?;
        match self.mode {
            DamperMode::Heave => d.heave.as_ref(),
            DamperMode::Roll => d.roll.as_ref(),
            DamperMode::Corner => d.corner.as_ref(),
        }
    }

    /// Wheel velocity in the design mode per unit damper velocity [-] (= MR).
    pub fn wheel_velocity_per_damper_velocity(&self) -> f64 {
        self.motion_ratio
    }

    /// Force at each wheel per unit damper force in the design mode [-]:
    /// by power balance, damper_to_wheel / (damper velocity per wheel
    /// velocity) = damper_to_wheel MR.
    pub fn wheel_force_per_damper_force(&self) -> f64 {
        self.damper_to_wheel * self.motion_ratio
    }
}

/// The curve of a setup-file damper entry (validated by the setup loader).
pub fn curve_of_spec(spec: &DamperSpec) -> Result<DamperCurve, DamperError> {
    if let Some(t) = &spec.table {
        return Ok(DamperCurve::Table(TableCurve::new(
            t.velocity.iter().map(|v| v.si()).collect(),
            t.force.iter().map(|f| f.si()).collect(),
        )?));
    }
    let missing = |what: &str| DamperError::InvalidCurve {
        what: format!("{what} (missing)"),
        value: f64::NAN,
        allowed: "given with the other slopes",
    };
    let knee = spec.knee_velocity.ok_or_else(|| missing("knee_velocity"))?.si();
    let rebound_knee = spec.rebound_knee_velocity.map_or(knee, |k| k.si());
    let slope = |s: Option<crate::units::Damping>, what: &str| s.map(|s| s.si()).ok_or_else(|| missing(what));
    let bump = Branch {
        low_speed_slope: slope(spec.ls_bump, "ls_bump")?,
        high_speed_slope: slope(spec.hs_bump, "hs_bump")?,
        knee_velocity: knee,
    };
    let rebound = Branch {
        low_speed_slope: slope(spec.ls_rebound, "ls_rebound")?,
        high_speed_slope: slope(spec.hs_rebound, "hs_rebound")?,
        knee_velocity: rebound_knee,
    };
    Ok(DamperCurve::Piecewise(PiecewiseCurve::new(bump, rebound, spec.gas_force.map_or(0.0, |g| g.si()))?))
}

/// The curve of an entry that gives one; `None` for none, or for an entry
/// with only clicks and a click map (the damper is then linear).
fn spec_curve(spec: Option<&DamperSpec>) -> Result<Option<DamperCurve>, DamperError> {
    spec.filter(|s| s.has_curve()).map(curve_of_spec).transpose()
}

fn axle_sites(axle: &Axle, front: bool, ride: &AxleRide) -> Result<Vec<DamperSite>, DamperError> {
    let prefix = if front { "front" } else { "rear" };
    let dampers = axle.dampers.clone().unwrap_or_default();
    match &axle.suspension {
        Suspension::Decoupled(d) => Ok(vec![
            DamperSite {
                name: format!("{prefix}_heave"),
                front,
                mode: DamperMode::Heave,
                motion_ratio: d.heave_motion_ratio.si(),
                damper_to_wheel: ride.critical_damping / ride.critical_damping_at_damper,
                critical_damping: ride.critical_damping_at_damper,
                critical_damping_roll: None,
                linear_damper: d.heave_damper.si(),
                setup_curve: spec_curve(dampers.heave.as_ref())?,
            },
            DamperSite {
                name: format!("{prefix}_roll"),
                front,
                mode: DamperMode::Roll,
                motion_ratio: d.roll_motion_ratio.si(),
                damper_to_wheel: ride.critical_damping_roll / ride.critical_damping_roll_at_damper,
                critical_damping: ride.critical_damping_roll_at_damper,
                critical_damping_roll: None,
                linear_damper: d.roll_damper.si(),
                setup_curve: spec_curve(dampers.roll.as_ref())?,
            },
        ]),
        Suspension::Corner(c) => {
            let curve = spec_curve(dampers.corner.as_ref())?;
            let side = |s: &str| DamperSite {
                name: format!("{}{s}", &prefix[..1]),
                front,
                mode: DamperMode::Corner,
                motion_ratio: c.damper_motion_ratio(),
                damper_to_wheel: ride.critical_damping / ride.critical_damping_at_damper,
                critical_damping: ride.critical_damping_at_damper,
                critical_damping_roll: Some(ride.critical_damping_roll_at_damper),
                linear_damper: c.damper.si(),
                setup_curve: curve.clone(),
            };
            Ok(vec![side("l"), side("r")])
        }
    }
}

/// Every damper of a validated setup, front first.
pub fn damper_sites(setup: &crate::kinematics::Resolved) -> Result<Vec<DamperSite>, DamperError> {
    let m = mass_breakdown(setup).ok_or(DamperError::UnresolvedMass)?;
    let mut sites = axle_sites(&setup.front, true, &axle_ride(&setup.front, true, &m))?;
    sites.extend(axle_sites(&setup.rear, false, &axle_ride(&setup.rear, false, &m))?);
    Ok(sites)
}

/// The site named `name`, or an error listing the names there are.
pub fn find_site<'a>(sites: &'a [DamperSite], name: &str) -> Result<&'a DamperSite, DamperError> {
    sites.iter().find(|s| s.name == name).ok_or_else(|| DamperError::NoSuchDamper {
        name: name.to_string(),
        available: sites.iter().map(|s| s.name.as_str()).collect::<Vec<_>>().join(", "),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::{EMBEDDED_DEFAULT, parse_setup};

    /// The sharing factor 1 / (2 MR^2) of a decoupled element, by hand for
    /// MR 0.5: 1 / (2 x 0.25) = 2; the corner damper's 1 / MR^2. And power
    /// balance: wheel force x wheel velocity = damper force x damper velocity
    /// per wheel share (two wheels in heave for a decoupled element).
    #[test]
    fn installation_factors_by_hand() {
        // The typed motion ratios (exactly 0.5): without the hardpoints,
        // whose kinematic ratios equal them only to the printed digits.
        let mut setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        (setup.front.hardpoints, setup.rear.hardpoints) = (None, None);
        let sites = damper_sites(&crate::kinematics::resolve(&setup).unwrap()).unwrap();
        let names: Vec<&str> = sites.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(names, ["front_heave", "front_roll", "rear_heave", "rear_roll"]);
        // The file's damper entries hold click maps only: the dampers stay linear.
        assert!(sites.iter().all(|s| s.setup_curve.is_none() && s.spec(&setup).is_some_and(|d| d.click_map.is_some())));
        for s in &sites {
            assert!((s.damper_to_wheel - 2.0).abs() < 1e-12, "{}", s.name); // exact: 1/(2 x 0.5^2)
            // one wheel at 1 m/s: damper at 1/MR = 2 m/s; two wheels share the damper's power
            let (v_wheel, f_damper) = (1.0, 100.0);
            let v_damper = v_wheel / s.wheel_velocity_per_damper_velocity();
            let f_wheel = f_damper * s.wheel_force_per_damper_force();
            assert!((2.0 * f_wheel * v_wheel - f_damper * v_damper).abs() < 1e-9);
        }
        let text = std::fs::read_to_string("setups/club_single_seater.toml").unwrap();
        let corner = parse_setup(&text, "club").unwrap();
        let sites = damper_sites(&crate::kinematics::resolve(&corner).unwrap()).unwrap();
        assert_eq!(sites.iter().map(|s| s.name.as_str()).collect::<Vec<_>>(), ["fl", "fr", "rl", "rr"]);
        for s in &sites {
            let mr = s.motion_ratio;
            assert!((s.damper_to_wheel - 1.0 / (mr * mr)).abs() < 1e-9 * s.damper_to_wheel);
            let f_wheel = 100.0 * s.wheel_force_per_damper_force();
            assert!((f_wheel * 1.0 - 100.0 / mr).abs() < 1e-9); // single wheel: F_w v_w = F_d v_d
        }
    }
}
