//! Undamped modes of a linear ride model: K phi = omega^2 M phi.
//!
//! Solved per block of [`super::mode_blocks`] (the full car's symmetric and
//! antisymmetric halves) as the symmetric problem L^-1 K L^-T y = omega^2 y
//! with M = L L^T (Cholesky), phi = L^-T y (nalgebra `SymmetricEigen`).
//! These are the modes of the conservative system; the damped modes of the
//! same model, with their damping ratios, are [`super::damped_modes`].
//! Names follow [`super::mode_names`].

use nalgebra::{Complex, DMatrix, DVector, SymmetricEigen};
use serde::Serialize;

use super::mode_blocks::{Block, blocks};
use super::mode_names::{mode_name, number_repeats};
use super::model::RideModel;

/// One undamped mode of the model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// Name, e.g. `heave`, `pitch`, `front_wheel_hop`.
    pub name: String,
    /// Undamped natural frequency [Hz].
    pub frequency: f64,
    /// Mode shape by DOF, scaled so the largest entry is 1 [m or rad].
    pub shape: Vec<(String, f64)>,
}

/// Undamped eigenpairs (omega [rad/s], shape in model DOFs) of one block.
fn block_modes(model: &RideModel, block: &Block) -> Vec<(f64, DVector<f64>)> {
    let (m, k) = (block.project(&model.mass), block.project(&model.stiffness));
    let Some(chol) = m.clone().cholesky() else { return Vec::new() };
    let l_inv = chol.l().try_inverse().unwrap_or_else(|| DMatrix::zeros(m.nrows(), m.ncols()));
    let eigen = SymmetricEigen::new(&l_inv * k * l_inv.transpose());
    (0..m.nrows())
        .map(|j| {
            let phi = &block.basis * (l_inv.transpose() * eigen.eigenvectors.column(j));
            (eigen.eigenvalues[j].max(0.0).sqrt(), phi)
        })
        .collect()
}

/// The undamped modes of `model`, lowest frequency first.
pub fn modes(model: &RideModel) -> Vec<Mode> {
    let mut out: Vec<Mode> = blocks(model)
        .iter()
        .flat_map(|block| {
            block_modes(model, block).into_iter().map(|(omega, phi)| {
                let complex: Vec<Complex<f64>> = phi.iter().map(|v| Complex::new(*v, 0.0)).collect();
                let largest = phi.iter().fold(0.0_f64, |a, v| if v.abs() > a.abs() { *v } else { a });
                Mode {
                    name: mode_name(model, &complex, block.parity),
                    frequency: omega / (2.0 * std::f64::consts::PI),
                    shape: (0..model.n()).map(|i| (model.dofs[i].to_string(), phi[i] / largest)).collect(),
                }
            })
        })
        .collect();
    out.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    number_repeats(out.iter_mut().map(|m| &mut m.name));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::model::{ModelKind, build_model};
    use crate::setup::{EMBEDDED_DEFAULT, parse_setup};
    use std::f64::consts::PI;

    /// Quarter car by the closed form of the 2-DOF undamped eigenproblem:
    /// m_s m_u w^4 - (k m_u + (k + k_t) m_s) w^2 + k k_t = 0.
    #[test]
    fn quarter_car_modes_match_the_closed_form() {
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let model = build_model(&crate::kinematics::resolve(&setup).unwrap(), ModelKind::Quarter, true).unwrap();
        let (ms, mu) = (model.mass[(0, 0)], model.mass[(1, 1)]);
        let k = model.stiffness[(0, 0)];
        let kt = model.stiffness[(1, 1)] - k;
        let b = k * mu + (k + kt) * ms;
        let disc = (b * b - 4.0 * ms * mu * k * kt).sqrt();
        let lo = ((b - disc) / (2.0 * ms * mu)).sqrt() / (2.0 * PI);
        let hi = ((b + disc) / (2.0 * ms * mu)).sqrt() / (2.0 * PI);
        let m = modes(&model);
        // Symmetric eigensolver on a 2x2 of condition ~10: 1e-9 covers it.
        assert!((m[0].frequency - lo).abs() < 1e-9 * lo);
        assert!((m[1].frequency - hi).abs() < 1e-9 * hi);
        assert_eq!(m[0].name, "heave");
        assert_eq!(m[1].name, "wheel_hop");
    }

    /// Decoupled limit: wheels locked by very stiff tyres; the body then
    /// rolls about the roll axis on the roll wheel rates alone:
    /// omega^2 = sum WR_roll t^2 / 2 / (I_x + m_s d^2), d the roll arm.
    #[test]
    fn full_car_roll_mode_on_rigid_tyres_matches_the_hand_formula() {
        let mut setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        setup.front.tyre_rate = crate::units::Stiffness::new(1e12);
        setup.rear.tyre_rate = crate::units::Stiffness::new(1e12);
        let report = crate::ride::ride_report(&crate::kinematics::resolve(&setup).unwrap()).unwrap();
        let model = build_model(&crate::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true).unwrap();
        let k_roll =
            report.front.wheel_rate_roll * 1.22f64.powi(2) / 2.0 + report.rear.wheel_rate_roll * 1.18f64.powi(2) / 2.0;
        let d = report.load_transfer.roll_arm;
        let inertia = report.mass.roll_inertia + report.sprung_mass * d * d;
        let expected = (k_roll / inertia).sqrt() / (2.0 * PI);
        let roll = modes(&model).into_iter().find(|m| m.name == "roll").unwrap();
        // Rigid tyres of 1e12 N/m leave 1e-7 relative coupling to the wheels.
        assert!((roll.frequency - expected).abs() < 1e-6 * expected, "{} vs {expected}", roll.frequency);
    }
}
