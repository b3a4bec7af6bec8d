//! The tyres of a handling model: each axle's `.tir` Magic Formula (read
//! from the setup's `tyre_file`) or a linear tyre for checks, evaluated per
//! wheel in the vehicle's handling convention.
//!
//! Conventions. The handling slip angle of a wheel is
//! alpha = delta_i - atan((V_y + r x_i) / (V_x - r y_i)) (`docs/thesis-corrections.md`,
//! eqs. 3.45-3.48): positive alpha gives a force towards +y (left) in the
//! wheel's frame. The evaluator works in ISO-W (`src/tyre/axes.rs`), where
//! the slip angle is the angle of the wheel's velocity from its heading,
//! alpha_ISO = -alpha, and Fy, Mz are along the wheel's y (left) and z (up)
//! axes, the vehicle's own directions. Camber (negative top-in, both sides)
//! becomes the ISO-W inclination gamma = -camber on a left wheel and
//! +camber on a right wheel (a rotation about the forward x axis tilts the
//! top of the wheel towards -y).
//!
//! A property file describes a tyre of one side (`TYRESIDE`, LEFT when
//! absent). The other side's tyre is its mirror image, as MF-Tyre/ADAMS
//! mirror it: F_y(alpha, gamma) = -F_y,file(-alpha, -gamma), and likewise
//! M_z and M_x, while F_x is unchanged. A car with one file on both sides is
//! thus exactly left-right symmetric, conicity and ply-steer included.
//!
//! Longitudinal slip is zero (free rolling); the wheel's forward speed, the
//! evaluator's V_x, is floored at 2 VXLOW: the low-speed reduction of the
//! evaluator models a tyre at standstill, not a steady-state one, and a
//! constant-radius point near zero lateral acceleration has a vanishing
//! speed.
//!
//! The linear tyre: F_y = C alpha, F_x = 0, M_z = 0, whatever the load: the
//! bicycle model's tyre, for checks.

use std::sync::Arc;

use super::HandlingError;
use crate::setup::{Axle, Setup, SetupOrigin, read_tyre_file};
use crate::tyre::{EvalOptions, TyreInput, TyreModel};

/// Forces and moment of one wheel in its own frame (x along its heading,
/// y left, z up) [N, N, N m].
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct WheelForces {
    /// Longitudinal force along the wheel's heading [N].
    pub fx: f64,
    /// Lateral force, positive to the left [N].
    pub fy: f64,
    /// Aligning moment about the upward axis [N m].
    pub mz: f64,
}

/// The tyre of one axle.
#[derive(Debug, Clone)]
pub enum AxleTyre {
    /// A Magic Formula property file; `right_handed` when its TYRESIDE is RIGHT.
    MagicFormula {
        /// The parsed property file, shared between axles that use the same file.
        model: Arc<TyreModel>,
        /// The file's TYRESIDE is RIGHT: slip and camber are mirrored for a wheel on the side the file was not measured for.
        right_handed: bool,
    },
    /// A linear tyre of cornering stiffness [N/rad], load independent.
    Linear {
        /// Cornering stiffness per tyre [N/rad].
        cornering_stiffness: f64,
    },
}

impl AxleTyre {
    /// A Magic Formula tyre from a model, its side from TYRESIDE.
    pub fn magic_formula(model: TyreModel) -> Self {
        let right_handed = model.tyre_side.as_deref().is_some_and(|s| s.trim().eq_ignore_ascii_case("right"));
        AxleTyre::MagicFormula { model: Arc::new(model), right_handed }
    }

    /// The linear tyre with this tyre's cornering stiffness at load `fz`
    /// [N], zero camber, its pressure (a linear tyre stays linear).
    pub fn linearised(&self, fz: f64) -> AxleTyre {
        match self {
            AxleTyre::Linear { .. } => self.clone(),
            AxleTyre::MagicFormula { model, .. } => {
                let input = TyreInput {
                    fz,
                    kappa: 0.0,
                    alpha: 0.0,
                    gamma: 0.0,
                    vx: model.coefficients.longvl,
                    pressure: None,
                    phit: 0.0,
                };
                // ISO-W Kya is dFy/dalpha_ISO < 0; in the handling convention the slope is -Kya.
                AxleTyre::Linear { cornering_stiffness: -model.evaluate(&input, &EvalOptions::default()).kya }
            }
        }
    }

    /// Forces of a wheel on the `left` (else right) side at load `fz` [N],
    /// handling slip angle `alpha` [rad], camber `camber` [rad] (negative
    /// top-in) and forward speed `vx` [m/s], without turn slip.
    pub fn forces(&self, left: bool, fz: f64, alpha: f64, camber: f64, vx: f64) -> WheelForces {
        self.forces_turning(left, fz, alpha, camber, vx, None)
    }

    /// As [`AxleTyre::forces`], with turn slip when `yaw_rate` [rad/s]
    /// (positive turning left) is given: the wheel's path curvature is
    /// phit = -yaw_rate / vx in ISO-W (mfeval's sign: a left turn is
    /// negative), mirrored with the other inputs for the mirrored side.
    pub fn forces_turning(
        &self,
        left: bool,
        fz: f64,
        alpha: f64,
        camber: f64,
        vx: f64,
        yaw_rate: Option<f64>,
    ) -> WheelForces {
        match self {
            AxleTyre::Linear { cornering_stiffness } => {
                WheelForces { fx: 0.0, fy: cornering_stiffness * alpha, mz: 0.0 }
            }
            AxleTyre::MagicFormula { model, right_handed } => {
                let (alpha_iso, gamma_iso) = (-alpha, if left { -camber } else { camber });
                let mirrored = left == *right_handed;
                let sign = if mirrored { -1.0 } else { 1.0 };
                let vx = vx.max(2.0 * model.coefficients.vxlow);
                let input = TyreInput {
                    fz: fz.max(0.0),
                    kappa: 0.0,
                    alpha: sign * alpha_iso,
                    gamma: sign * gamma_iso,
                    vx,
                    pressure: None,
                    phit: yaw_rate.map_or(0.0, |r| -sign * r / vx),
                };
                let options = EvalOptions { turn_slip: yaw_rate.is_some(), ..EvalOptions::default() };
                let out = model.evaluate(&input, &options);
                WheelForces { fx: out.fx, fy: sign * out.fy, mz: sign * out.mz }
            }
        }
    }

    /// VERTICAL_STIFFNESS of the file [N/m], if a Magic Formula tyre.
    pub fn vertical_rate(&self) -> Option<f64> {
        match self {
            AxleTyre::MagicFormula { model, .. } => Some(model.coefficients.vertical_stiffness),
            AxleTyre::Linear { .. } => None,
        }
    }
}

/// The tyre of `axle` (named `field_prefix`, `front` or `rear`) of a setup
/// from `origin`, or `None` when the axle names no tyre file.
pub fn load_axle_tyre(
    axle: &Axle,
    field_prefix: &str,
    origin: &SetupOrigin,
) -> Result<Option<AxleTyre>, HandlingError> {
    let Some(relative) = &axle.tyre_file else { return Ok(None) };
    let mut model = read_tyre_file(origin, relative).map_err(|e| HandlingError::TyreFile {
        field: format!("{field_prefix}.tyre_file"),
        path: e.path,
        reason: e.reason,
    })?;
    apply_tyre_scaling(&mut model, axle);
    Ok(Some(AxleTyre::magic_formula(model)))
}

/// What an axle pair's loaded tyres depend on: where the setup lives (its
/// relative paths), each axle's `tyre_file` and `[tyre_scaling]`.
#[derive(Debug, Clone, PartialEq)]
struct TyreInputs {
    origin: SetupOrigin,
    files: [Option<String>; 2],
    scaling: [Option<std::collections::BTreeMap<String, crate::units::Ratio>>; 2],
}

impl TyreInputs {
    fn of(setup: &Setup, origin: &SetupOrigin) -> TyreInputs {
        let axles = [&setup.front, &setup.rear];
        TyreInputs {
            origin: origin.clone(),
            files: axles.map(|a| a.tyre_file.clone()),
            scaling: axles.map(|a| a.tyre_scaling.clone()),
        }
    }
}

/// The front and rear tyres of a setup read from their files, kept until
/// the setup's tyre inputs (origin, `tyre_file`, `[tyre_scaling]`) change:
/// an editor reads each `.tir` once per change of file, not once per edit.
#[derive(Debug, Clone)]
pub struct LoadedTyres {
    inputs: TyreInputs,
    tyres: Result<[Option<AxleTyre>; 2], HandlingError>,
}

impl LoadedTyres {
    /// Read the tyres of `setup` (from `origin`'s folder).
    pub fn load(setup: &Setup, origin: &SetupOrigin) -> LoadedTyres {
        let tyres = load_axle_tyre(&setup.front, "front", origin)
            .and_then(|front| Ok([front, load_axle_tyre(&setup.rear, "rear", origin)?]));
        LoadedTyres { inputs: TyreInputs::of(setup, origin), tyres }
    }

    /// The tyres for `setup`: these when its tyre inputs are unchanged,
    /// else read again.
    pub fn refresh(&mut self, setup: &Setup, origin: &SetupOrigin) {
        if self.inputs != TyreInputs::of(setup, origin) {
            *self = LoadedTyres::load(setup, origin);
        }
    }

    /// The front and rear tyres (`None` for an axle without `tyre_file`),
    /// or why a file could not be read.
    pub fn tyres(&self) -> Result<&[Option<AxleTyre>; 2], &HandlingError> {
        self.tyres.as_ref()
    }
}

/// Multiply `model`'s scaling factors by the axle's `[tyre_scaling]`
/// (validated by the setup loader: known keys, positive finite values).
pub fn apply_tyre_scaling(model: &mut TyreModel, axle: &Axle) {
    for (key, factor) in axle.tyre_scaling.iter().flatten() {
        model.coefficients.scale(&key.to_ascii_uppercase(), factor.si());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fsae_tyre() -> AxleTyre {
        let text = crate::setup::EMBEDDED_TIR_FILES[0].1;
        AxleTyre::magic_formula(TyreModel::from_text(text, "fsae").unwrap())
    }

    /// Positive handling slip angle pushes the wheel left; the aligning
    /// moment turns it back towards its velocity (negative, clockwise
    /// seen from above, for a wheel sliding right relative to its heading).
    #[test]
    fn handling_convention_signs() {
        let t = fsae_tyre();
        for left in [true, false] {
            let f = t.forces(left, 800.0, 0.05, 0.0, 15.0);
            assert!(f.fy > 0.0, "{f:?}");
            assert!(f.mz < 0.0, "{f:?}");
        }
    }

    /// Left and right wheels are mirror images: exact equality, as the
    /// mirror is one sign change of each input and output.
    #[test]
    fn right_wheel_mirrors_the_left() {
        let t = fsae_tyre();
        for (alpha, camber) in [(0.03, -0.02), (-0.08, 0.01), (0.0, -0.03)] {
            let l = t.forces(true, 900.0, alpha, camber, 15.0);
            let r = t.forces(false, 900.0, -alpha, camber, 15.0);
            assert_eq!(l.fy, -r.fy);
            assert_eq!(l.mz, -r.mz);
            assert_eq!(l.fx, r.fx);
        }
    }

    /// Negative camber on the left wheel is top towards -y: the camber
    /// thrust pushes towards -y (right), i.e. towards the car's centre on
    /// both sides.
    #[test]
    fn negative_camber_thrust_points_inboard() {
        let t = fsae_tyre();
        let left = t.forces(true, 900.0, 0.0, -0.04, 15.0).fy - t.forces(true, 900.0, 0.0, 0.0, 15.0).fy;
        let right = t.forces(false, 900.0, 0.0, -0.04, 15.0).fy - t.forces(false, 900.0, 0.0, 0.0, 15.0).fy;
        assert!(left < 0.0 && right > 0.0, "{left} {right}");
    }

    /// The linearised tyre's stiffness equals the slope of the MF curve at
    /// zero slip (central difference, step 1e-5 rad: truncation error
    /// (h^2/6) F''' / F' of order 1e-8).
    #[test]
    fn linearised_stiffness_is_the_slope() {
        let t = fsae_tyre();
        let AxleTyre::Linear { cornering_stiffness } = t.linearised(700.0) else { unreachable!() };
        let h = 1e-5;
        let vx = 11.1;
        let slope = (t.forces(true, 700.0, h, 0.0, vx).fy - t.forces(true, 700.0, -h, 0.0, vx).fy) / (2.0 * h);
        assert!((slope - cornering_stiffness).abs() < 1e-6 * cornering_stiffness, "{slope} {cornering_stiffness}");
    }
}
