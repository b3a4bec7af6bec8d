//! ISO-W and SAE tyre axis systems, and conversion between them.
//!
//! ISO-W (TYDEX W, used by TNO MF-Tyre, ADAMS and mfeval; the evaluator's
//! own system): origin at the contact point, x forward along the wheel
//! plane, z up normal to the road, y = z x x to the left. A wheel moving
//! towards +y has a positive slip angle and a negative Fy.
//!
//! SAE (J670): x forward, y to the right, z down. Flipping y and z is a
//! rotation of pi about the common x axis, so components along x keep their
//! sign and components along y or z change it:
//!
//! | quantity | SAE from ISO-W |
//! | --- | --- |
//! | kappa, Fx, Mx, gamma (a rotation about x) | unchanged |
//! | alpha (a rotation about z) | -alpha |
//! | Fy, My, Mz, Mzr | negated |
//! | Kya = dFy/dalpha, Kxk, t = -Mz'/Fy', Re, omega, mu | unchanged |
//!
//! The vertical load Fz is taken and reported as a positive load in both
//! systems (as mfeval and most test-rig exports do), not as a signed
//! z component.

use super::{TyreInput, TyreOutput};

/// An input given in SAE axes, expressed in ISO-W for the evaluator.
pub fn input_from_sae(sae: &TyreInput) -> TyreInput {
    TyreInput { alpha: -sae.alpha, ..*sae }
}

/// An input in ISO-W expressed in SAE axes (the inverse of [`input_from_sae`]).
pub fn input_to_sae(iso: &TyreInput) -> TyreInput {
    input_from_sae(iso)
}

/// Evaluator output (ISO-W) expressed in SAE axes.
pub fn output_to_sae(iso: &TyreOutput) -> TyreOutput {
    TyreOutput { fy: -iso.fy, my: -iso.my, mz: -iso.mz, mzr: -iso.mzr, fy0: -iso.fy0, mz0: -iso.mz0, ..*iso }
}

/// An output given in SAE axes expressed in ISO-W (the inverse of [`output_to_sae`]).
pub fn output_from_sae(sae: &TyreOutput) -> TyreOutput {
    output_to_sae(sae)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tyre::{EvalOptions, TyreModel};

    fn model() -> TyreModel {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tire_files/MagicFormula61_Parameters.tir");
        TyreModel::from_file(std::path::Path::new(path)).unwrap()
    }

    #[test]
    fn conversions_are_involutions() {
        let i = TyreInput { fz: 4000.0, kappa: 0.05, alpha: 0.1, gamma: 0.02, vx: 20.0, pressure: None, phit: 0.0 };
        assert_eq!(input_from_sae(&input_to_sae(&i)), i);
        let o = model().evaluate(&i, &EvalOptions::default());
        assert_eq!(output_from_sae(&output_to_sae(&o)), o);
    }

    #[test]
    fn lateral_force_opposes_lateral_sliding_in_both_systems() {
        // Wheel sliding to the left: ISO-W alpha > 0 (velocity towards +y_iso).
        // The road pushes it right: Fy_iso < 0, Fy_sae > 0 (y_sae points right),
        // and in SAE the same motion is a negative slip angle.
        let m = model();
        let iso_in = TyreInput { fz: 4000.0, kappa: 0.0, alpha: 0.05, gamma: 0.0, vx: 20.0, pressure: None, phit: 0.0 };
        let iso = m.evaluate(&iso_in, &EvalOptions::default());
        assert!(iso.fy < 0.0);
        let sae_in = input_to_sae(&iso_in);
        assert!(sae_in.alpha < 0.0);
        let sae = output_to_sae(&m.evaluate(&input_from_sae(&sae_in), &EvalOptions::default()));
        assert!(sae.fy > 0.0);
        // Cornering stiffness keeps its sign: dFy_sae/dalpha_sae = dFy_iso/dalpha_iso.
        assert_eq!(sae.kya, iso.kya);
    }
}
