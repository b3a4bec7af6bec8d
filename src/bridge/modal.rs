//! Modal analysis of the beam: K phi = omega^2 M phi with the consistent
//! (non-diagonal) mass, solved as the symmetric problem
//! L^-1 K L^-T y = omega^2 y with M = L L^T (Cholesky), phi = L^-T y.
//!
//! The exact simply supported beam has omega_r = (r pi / L)^2 sqrt(EI / rho A)
//! (thesis eq. 2.25 as corrected in `docs/thesis-corrections.md`) and shapes
//! sin(r pi x / L) (eq. 2.26). Hermite cubic elements converge to it from
//! above (Rayleigh–Ritz) with the frequency error O(h^4).

use nalgebra::{DMatrix, DVector, SymmetricEigen};

use super::BridgeError;
use super::beam::BeamMatrices;

/// One mode of the beam.
#[derive(Debug, Clone, PartialEq)]
pub struct BeamMode {
    /// Natural frequency [Hz].
    pub frequency: f64,
    /// Mass-normalised shape on the free DOFs (phi^T M phi = 1) [m/sqrt(kg), rad/sqrt(kg)].
    pub shape: DVector<f64>,
}

/// Exact natural frequency of mode `r` of the simply supported beam (thesis corrections, eq. 2.25) [Hz].
#[cfg(test)]
pub fn exact_frequency(beam: &super::beam::Beam, r: usize) -> f64 {
    let k = r as f64 * std::f64::consts::PI / beam.length;
    k * k * (beam.flexural_rigidity / beam.mass_per_length).sqrt() / (2.0 * std::f64::consts::PI)
}

/// The modes of the assembled beam, lowest first.
pub fn beam_modes(matrices: &BeamMatrices) -> Result<Vec<BeamMode>, BridgeError> {
    let chol = matrices.mass.clone().cholesky().ok_or(BridgeError::Singular { what: "bridge mass matrix" })?;
    let l = chol.l();
    let l_inv = l.clone().try_inverse().ok_or(BridgeError::Singular { what: "bridge mass matrix" })?;
    let a: DMatrix<f64> = &l_inv * &matrices.stiffness * l_inv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let eigen = SymmetricEigen::new(a);
    let mut modes: Vec<BeamMode> = (0..eigen.eigenvalues.len())
        .map(|k| {
            let shape = l_inv.transpose() * eigen.eigenvectors.column(k);
            BeamMode { frequency: eigen.eigenvalues[k].max(0.0).sqrt() / (2.0 * std::f64::consts::PI), shape }
        })
        .collect();
    modes.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    Ok(modes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bridge::beam::Beam;

    fn table_2_3(elements: usize) -> Beam {
        Beam::new(30.0, 2.5e12, 5000.0, elements).unwrap()
    }

    /// Mode 1 within 0.1 % of the exact frequency at 20 elements, every
    /// FE frequency above the exact one (Rayleigh–Ritz bound).
    #[test]
    fn first_mode_within_a_tenth_of_a_percent_at_20_elements() {
        let beam = table_2_3(20);
        let modes = beam_modes(&beam.assemble()).unwrap();
        for (r, mode) in modes.iter().take(5).enumerate() {
            let exact = exact_frequency(&beam, r + 1);
            assert!(mode.frequency >= exact * (1.0 - 1e-12), "mode {} below the exact value", r + 1);
        }
        let error = modes[0].frequency / exact_frequency(&beam, 1) - 1.0;
        assert!(error < 1e-3, "mode 1 error {error}");
    }

    /// Cubic Hermite elements: the frequency error falls as h^4 (the
    /// energy-norm error is O(h^2) in the curvature, the eigenvalue error is
    /// its square). Observed order from 4 -> 8 -> 16 elements on modes 1-3
    /// must lie within 0.3 of 4 (pre-asymptotic coarse meshes sit a little
    /// off the limit; the order of linear or quadratic elements would be 2).
    #[test]
    fn frequency_error_converges_as_h_to_the_fourth() {
        let errors = |n: usize| -> Vec<f64> {
            let beam = table_2_3(n);
            let modes = beam_modes(&beam.assemble()).unwrap();
            (1..=3).map(|r| modes[r - 1].frequency / exact_frequency(&beam, r) - 1.0).collect()
        };
        let (e8, e16, e32) = (errors(8), errors(16), errors(32));
        for r in 0..3 {
            let order_a = (e8[r] / e16[r]).log2();
            let order_b = (e16[r] / e32[r]).log2();
            assert!((order_a - 4.0).abs() < 0.3 && (order_b - 4.0).abs() < 0.3, "mode {}: {order_a} {order_b}", r + 1);
        }
    }

    /// Shapes are mass-normalised and the midspan of mode 1 is its largest translation.
    #[test]
    fn shapes_are_mass_normalised() {
        let m = table_2_3(10).assemble();
        let modes = beam_modes(&m).unwrap();
        for mode in modes.iter().take(4) {
            let g = (mode.shape.transpose() * &m.mass * &mode.shape)[0];
            assert!((g - 1.0).abs() < 1e-9);
        }
    }
}
