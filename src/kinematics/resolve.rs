//! A setup with hardpoints as the ride and handling models use it: the
//! motion ratios, roll centre heights and camber gains with roll replaced
//! by their kinematic values at the static position, and a warning for
//! each value the file also types that differs.
//!
//! At the static position (`outputs.rs`, `axle.rs`):
//! - decoupled: heave_motion_ratio = 1 / (g_h . (1, 1)), roll_motion_ratio
//!   = 1 / (g_r . (1, -1)) (wheel travel per element travel in the mode,
//!   `ride::installation`);
//! - corner: motion_ratio = 1 / g_s,L; bar_motion_ratio = 1 / g_b,L;
//! - roll_centre_height: the kinematic roll centre height;
//! - camber_gain_roll: -d(camber to ground)/d(roll) of the left wheel: the
//!   change per unit roll towards the wheel (roll towards the left is
//!   negative ISO roll), 1 for a wheel fixed to the body.

use super::axle::{AxleKinematics, Layout};
use super::constraints::Inputs;
use super::outputs::{AxleContext, AxleOutputs, axle_outputs};
use super::solver::Unreachable;
use super::sweep::{SweepKind, inputs_at};
use crate::setup::{Axle, Setup, Suspension};
use crate::units::{Length, Ratio};

/// Relative difference of a motion ratio that is reported [-].
const RATIO_WARNING: f64 = 1e-3;
/// Roll-centre height difference that is reported [m].
const RC_WARNING: f64 = 0.5e-3;
/// Camber-gain difference that is reported [deg/deg].
const GAIN_WARNING: f64 = 0.01;

/// The static kinematic values of one axle.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct KinematicAxle {
    /// Outputs at the static position, heave direction.
    pub heave: AxleOutputs,
    /// Outputs at the static position, roll direction.
    pub roll: AxleOutputs,
    /// Camber change per unit roll towards the wheel [rad/rad].
    pub camber_gain_roll: f64,
}

/// A setup resolved through its kinematics.
#[derive(Debug, Clone, PartialEq)]
pub struct Resolved {
    pub setup: Setup,
    /// Kinematic values of the front and rear axles with hardpoints.
    pub axles: [Option<KinematicAxle>; 2],
    pub warnings: Vec<String>,
}

/// Why the kinematics of a setup failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{axle}.hardpoints: the linkage does not assemble at the static position: {reason}")]
pub struct KinematicsError {
    pub axle: &'static str,
    pub reason: Unreachable,
}

/// The context of an axle: wheelbase, CG height, braking and drive shares
/// (the setup's `anti_geometry` shares, else braking by the static weight
/// split and rear-wheel drive).
pub fn context(setup: &Setup, front: bool) -> AxleContext {
    let (brake_front, drive_front) = setup
        .anti_geometry
        .map_or((setup.mass.front_distribution.si(), 0.0), |g| (g.brake_front_share.si(), g.drive_front_share.si()));
    let share = |f: f64| if front { f } else { 1.0 - f };
    AxleContext {
        front,
        wheelbase: setup.geometry.wheelbase.si(),
        cg_height: setup.mass.cg_height.si(),
        brake_share: share(brake_front),
        drive_share: share(drive_front),
    }
}

/// The static kinematic values of an axle with hardpoints.
pub fn static_values(k: &AxleKinematics, ctx: &AxleContext) -> Result<KinematicAxle, Unreachable> {
    let track = k.static_track();
    let p = k.solve(&k.design(), [Inputs::default(); 2])?;
    let (_, heave_dir) = inputs_at(SweepKind::Heave, 0.0, track);
    let (_, roll_dir) = inputs_at(SweepKind::Roll, 0.0, track);
    let heave = axle_outputs(k, &p, &heave_dir, ctx, 0.0);
    let roll = axle_outputs(k, &p, &roll_dir, ctx, 0.0);
    Ok(KinematicAxle { camber_gain_roll: -roll.camber_gain, heave, roll })
}

/// Resolve a validated setup through the kinematics of its hardpoints.
pub fn resolve(setup: &Setup) -> Result<Resolved, KinematicsError> {
    let mut out = setup.clone();
    let mut axles = [None, None];
    let mut warnings = Vec::new();
    for (i, name) in ["front", "rear"].into_iter().enumerate() {
        let axle = if i == 0 { &mut out.front } else { &mut out.rear };
        let Some(h) = &axle.hardpoints else { continue };
        let k = AxleKinematics::new(h, &axle.suspension);
        let values =
            static_values(&k, &context(setup, i == 0)).map_err(|reason| KinematicsError { axle: name, reason })?;
        apply(axle, name, &k, &values, &mut warnings);
        axles[i] = Some(values);
    }
    Ok(Resolved { setup: out, axles, warnings })
}

/// `setup` with its kinematics written in: the static kinematic motion
/// ratios, roll centres and camber gains of [`resolve`], and no hardpoints
/// left to resolve again. For repeated evaluations that change only rates
/// (springs, bars, dampers: the optimiser's variables), which do not move the
/// linkage, it gives the numbers of `setup` without re-solving the linkage.
pub fn frozen(setup: &Setup) -> Result<Setup, KinematicsError> {
    let mut s = resolve(setup)?.setup;
    s.front.hardpoints = None;
    s.rear.hardpoints = None;
    Ok(s)
}

fn ratio(warnings: &mut Vec<String>, field: String, typed: &mut Ratio, kinematic: f64) {
    if ((typed.si() - kinematic) / kinematic).abs() > RATIO_WARNING {
        warnings.push(format!(
            "{field} = {:.4} differs from the hardpoints' {:.4}: the kinematic value is used",
            typed.si(),
            kinematic
        ));
    }
    *typed = Ratio::new(kinematic);
}

fn apply(axle: &mut Axle, name: &str, k: &AxleKinematics, v: &KinematicAxle, warnings: &mut Vec<String>) {
    set_motion_ratios(axle, name, k, &v.heave, warnings);
    apply_roll_geometry(axle, name, v, warnings);
}

/// Replace the typed motion ratios of `axle` (named `name`) by those of the
/// kinematic position `o`, noting in `warnings` each typed value that differs.
pub fn set_motion_ratios(axle: &mut Axle, name: &str, k: &AxleKinematics, o: &AxleOutputs, warnings: &mut Vec<String>) {
    match (&mut axle.suspension, k.layout) {
        (Suspension::Decoupled(d), _) => {
            let f = |key: &str| format!("{name}.suspension.decoupled.{key}");
            ratio(warnings, f("heave_motion_ratio"), &mut d.heave_motion_ratio, o.heave_motion_ratio);
            ratio(warnings, f("roll_motion_ratio"), &mut d.roll_motion_ratio, o.roll_motion_ratio);
        }
        (Suspension::Corner(c), layout) => {
            let f = |key: &str| format!("{name}.suspension.corner.{key}");
            ratio(warnings, f("motion_ratio"), &mut c.motion_ratio, o.heave_motion_ratio);
            if let (Layout::Corner { bar: true }, Some(bar), Some(typed)) =
                (layout, o.bar_motion_ratio, c.bar_motion_ratio.as_mut())
            {
                ratio(warnings, f("bar_motion_ratio"), typed, bar);
            }
        }
    }
}

/// Replace the typed roll-centre height and camber gain with roll of `axle`
/// by the kinematic static values `v`, noting differences in `warnings`.
fn apply_roll_geometry(axle: &mut Axle, name: &str, v: &KinematicAxle, warnings: &mut Vec<String>) {
    let rc = v.heave.rc_height;
    if (axle.roll_centre_height.si() - rc).abs() > RC_WARNING {
        warnings.push(format!(
            "{name}.roll_centre_height = {:.1} mm differs from the hardpoints' {:.1} mm: the kinematic value is used",
            axle.roll_centre_height.si() * 1e3,
            rc * 1e3
        ));
    }
    axle.roll_centre_height = Length::new(rc);
    let mut alignment = axle.alignment.unwrap_or_default();
    if axle.alignment.is_some() && (alignment.camber_gain_roll.si() - v.camber_gain_roll).abs() > GAIN_WARNING {
        warnings.push(format!(
            "{name}.alignment.camber_gain_roll = {:.3} deg/deg differs from the hardpoints' {:.3} deg/deg: \
             the kinematic value is used",
            alignment.camber_gain_roll.si(),
            v.camber_gain_roll
        ));
    }
    alignment.camber_gain_roll = Ratio::new(v.camber_gain_roll);
    axle.alignment = Some(alignment);
}
