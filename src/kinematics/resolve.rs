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
/// Track difference that is reported [m]: 1 mm, well below what moves the
/// load transfer noticeably (the typed track is kept: it is what the
/// models read).
const TRACK_WARNING: f64 = 1e-3;
/// Caster difference that is reported [rad]: 0.5 deg, twice what a caster
/// gauge reads to.
const CASTER_WARNING: f64 = 0.5 * std::f64::consts::PI / 180.0;

/// The static kinematic values of one axle.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct KinematicAxle {
    /// Outputs at the static position, heave direction.
    pub heave: AxleOutputs,
    /// Outputs at the static position, roll direction.
    pub roll: AxleOutputs,
    /// Camber change per unit roll towards the wheel [rad/rad].
    pub camber_gain_roll: f64,
    /// Track between the two contact points at static [m].
    pub track: f64,
}

/// A setup as every analysis takes it: the resolution stage run once per
/// load or edit (`docs/architecture.md`, "Resolve once").
///
/// It holds the setup as written (`source`), the setup the models read
/// (the `Deref` target: kinematic motion ratios, roll centres and camber
/// gains written in), the static kinematics of each axle with hardpoints,
/// and the warnings for typed values that differ. The analyses
/// (`ride::ride_report`, `dynamics::build_model`, `ride::select_springs`,
/// the damper sites and readouts, `handling::HandlingCar`, the sheet, the
/// optimiser) take `&Resolved`, so none of them solves the linkage again.
#[derive(Debug, Clone, PartialEq)]
pub struct Resolved {
    /// The setup the models read: `source` with the kinematic values in.
    analysed: Setup,
    /// The setup as loaded or edited.
    source: Setup,
    /// Layout and static kinematic values of the front and rear axles with hardpoints.
    axles: [Option<(Layout, KinematicAxle)>; 2],
    /// Typed values that differ from the hardpoints' (each names its field).
    warnings: Vec<String>,
}

impl std::ops::Deref for Resolved {
    type Target = Setup;

    /// The setup the models read.
    fn deref(&self) -> &Setup {
        &self.analysed
    }
}

impl Resolved {
    /// The setup as loaded or edited (typed values as written).
    pub fn source(&self) -> &Setup {
        &self.source
    }

    /// The setup the models read (the same as `*self`).
    pub fn analysed(&self) -> &Setup {
        &self.analysed
    }

    /// Static kinematic values of the front (`0`) and rear (`1`) axle, for
    /// an axle with hardpoints.
    pub fn kinematics(&self, axle: usize) -> Option<&KinematicAxle> {
        self.axles[axle].as_ref().map(|(_, v)| v)
    }

    /// Typed values that differ from the hardpoints' (each names its field).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The resolved setup after `edit` is applied to the source setup.
    ///
    /// The linkage is solved again only when the edit changes what the
    /// kinematics depend on ([`KinematicInputs`]: hardpoints, layouts,
    /// wheelbase, CG height, weight split, anti-geometry shares); an edit of
    /// rates (springs, bars, dampers, tyres: the optimiser's and a study's
    /// usual variables) re-applies the stored static values, which gives the
    /// same setup as a full [`resolve`] of the edited source at a fraction
    /// of the cost.
    pub fn edited(&self, edit: impl FnOnce(&mut Setup)) -> Result<Resolved, KinematicsError> {
        let mut source = self.source.clone();
        edit(&mut source);
        if KinematicInputs::of(&source) != KinematicInputs::of(&self.source) {
            return resolve(&source);
        }
        let mut analysed = source.clone();
        let mut warnings = Vec::new();
        for (i, name) in ["front", "rear"].into_iter().enumerate() {
            if let Some((layout, values)) = &self.axles[i] {
                let axle = if i == 0 { &mut analysed.front } else { &mut analysed.rear };
                apply(axle, name, *layout, values, &mut warnings);
            }
        }
        Ok(Resolved { analysed, source, axles: self.axles.clone(), warnings })
    }
}

/// What the static kinematics of a setup depend on: two setups with equal
/// inputs have equal [`KinematicAxle`] values. [`resolve`] reads the setup
/// only through this (`static_values` of the axles built from it), which is
/// what makes [`Resolved::edited`] exact.
#[derive(Debug, Clone, PartialEq)]
pub struct KinematicInputs {
    /// Hardpoints of the front and rear axles.
    hardpoints: [Option<crate::setup::Hardpoints>; 2],
    /// Layout of the front and rear axles (decoupled, corner with or without bar).
    layouts: [Option<Layout>; 2],
    /// Axle contexts: wheelbase, CG height, braking and drive shares.
    contexts: [AxleContext; 2],
}

impl KinematicInputs {
    /// The inputs of `setup`'s kinematics.
    pub fn of(setup: &Setup) -> Self {
        KinematicInputs {
            hardpoints: [setup.front.hardpoints.clone(), setup.rear.hardpoints.clone()],
            layouts: [layout(&setup.front), layout(&setup.rear)],
            contexts: [context(setup, true), context(setup, false)],
        }
    }
}

/// The layout of `axle` as its kinematics see it (none without hardpoints).
fn layout(axle: &Axle) -> Option<Layout> {
    axle.hardpoints.as_ref().map(|h| Layout::of(&axle.suspension, h))
}

/// Why the kinematics of a setup failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{axle}.hardpoints: the linkage does not assemble at the static position: {reason}")]
pub struct KinematicsError {
    /// `front` or `rear`.
    pub axle: &'static str,
    /// Why the linkage does not assemble.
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
    Ok(KinematicAxle { camber_gain_roll: -roll.camber_gain, heave, roll, track })
}

/// Resolve a validated setup through the kinematics of its hardpoints:
/// the resolution stage every command and the TUI run once per load or edit.
pub fn resolve(setup: &Setup) -> Result<Resolved, KinematicsError> {
    let inputs = KinematicInputs::of(setup);
    let mut analysed = setup.clone();
    let mut axles = [None, None];
    let mut warnings = Vec::new();
    for (i, name) in ["front", "rear"].into_iter().enumerate() {
        let axle = if i == 0 { &mut analysed.front } else { &mut analysed.rear };
        let Some(h) = &inputs.hardpoints[i] else { continue };
        let k = AxleKinematics::new(h, &axle.suspension);
        let values = static_values(&k, &inputs.contexts[i]).map_err(|reason| KinematicsError { axle: name, reason })?;
        apply(axle, name, k.layout, &values, &mut warnings);
        axles[i] = Some((k.layout, values));
    }
    Ok(Resolved { analysed, source: setup.clone(), axles, warnings })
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

fn apply(axle: &mut Axle, name: &str, layout: Layout, v: &KinematicAxle, warnings: &mut Vec<String>) {
    set_motion_ratios(axle, name, layout, &v.heave, warnings);
    apply_roll_geometry(axle, name, v, warnings);
}

/// Replace the typed motion ratios of `axle` (named `name`) by those of the
/// kinematic position `o`, noting in `warnings` each typed value that differs.
pub fn set_motion_ratios(axle: &mut Axle, name: &str, layout: Layout, o: &AxleOutputs, warnings: &mut Vec<String>) {
    match (&mut axle.suspension, layout) {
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
    if (axle.track.si() - v.track).abs() > TRACK_WARNING {
        warnings.push(format!(
            "{name}.track = {:.1} mm differs from the hardpoints' {:.1} mm (contact point to contact point): \
             the typed track is used",
            axle.track.si() * 1e3,
            v.track * 1e3
        ));
    }
    if let Some(typed) = axle.sheet.as_ref().and_then(|s| s.caster)
        && (typed.si() - v.heave.caster).abs() > CASTER_WARNING
    {
        warnings.push(format!(
            "{name}.sheet.caster = {:.2} deg differs from the hardpoints' {:.2} deg (the kingpin axis at the \
             design position): the sheet prints the kinematic value",
            typed.si().to_degrees(),
            v.heave.caster.to_degrees()
        ));
    }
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
