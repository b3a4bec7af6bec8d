//! Modal analysis of a linear ride model.
//!
//! Undamped modes from K phi = omega^2 M phi (M diagonal and positive, so
//! solved as the symmetric problem M^-1/2 K M^-1/2, nalgebra
//! `SymmetricEigen`); damping ratio of each mode from the modal projection
//! zeta_i = phi_i^T C phi_i / (2 omega_i) with mass-normalised phi_i, exact
//! for proportional (classical) damping and the usual first-order estimate
//! otherwise. Modes are named by the DOF holding most of their kinetic
//! energy: `heave`, `pitch`, `roll`, or for wheels `front_wheel_hop` /
//! `front_wheel_tramp` (the axle's wheels in and out of phase) and
//! `wheel_hop_fl` for a lone wheel.

use nalgebra::{DMatrix, SymmetricEigen};
use serde::Serialize;

use super::model::RideModel;

/// One mode of the model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// Name, e.g. `heave`, `pitch`, `front_wheel_hop`.
    pub name: String,
    /// Undamped natural frequency [Hz].
    pub frequency: f64,
    /// Modal damping ratio [-].
    pub damping_ratio: f64,
    /// Mode shape by DOF, scaled so the largest entry is 1 [m or rad].
    pub shape: Vec<(String, f64)>,
}

/// The modes of `model`, lowest frequency first.
pub fn modes(model: &RideModel) -> Vec<Mode> {
    let n = model.n();
    let inv_sqrt = DMatrix::from_fn(n, n, |i, j| if i == j { 1.0 / model.mass[(i, i)].sqrt() } else { 0.0 });
    let eigen = SymmetricEigen::new(&inv_sqrt * &model.stiffness * &inv_sqrt);
    let mut out: Vec<Mode> = (0..n)
        .map(|k| {
            let phi = &inv_sqrt * eigen.eigenvectors.column(k);
            let omega = eigen.eigenvalues[k].max(0.0).sqrt();
            let modal_damping = (phi.transpose() * &model.damping * &phi)[0];
            let damping_ratio = if omega > 0.0 { modal_damping / (2.0 * omega) } else { 0.0 };
            let energy: Vec<f64> = (0..n).map(|i| phi[i] * phi[i] * model.mass[(i, i)]).collect();
            let largest = phi.iter().fold(0.0_f64, |a, v| if v.abs() > a.abs() { *v } else { a });
            let shape = (0..n).map(|i| (model.dofs[i].to_string(), phi[i] / largest)).collect();
            Mode {
                name: name(model, &energy, &phi),
                frequency: omega / (2.0 * std::f64::consts::PI),
                damping_ratio,
                shape,
            }
        })
        .collect();
    out.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    out
}

fn name(model: &RideModel, energy: &[f64], phi: &nalgebra::DVector<f64>) -> String {
    let total: f64 = energy.iter().sum();
    let top = (0..energy.len()).max_by(|&a, &b| energy[a].total_cmp(&energy[b])).unwrap_or(0);
    let dof = model.dofs[top];
    if dof == "wheel" {
        return "wheel_hop".to_string();
    }
    let Some(corner) = dof.strip_prefix("wheel_") else { return dof.to_string() };
    let partner = match corner {
        "fl" => Some("wheel_fr"),
        "fr" => Some("wheel_fl"),
        "rl" => Some("wheel_rr"),
        "rr" => Some("wheel_rl"),
        _ => None,
    };
    let axle = if corner.starts_with('f') { "front" } else { "rear" };
    if let Some(p) = partner.and_then(|p| model.dofs.iter().position(|d| *d == p))
        && energy[p] > 0.3 * total
    {
        let in_phase = phi[p] * phi[top] > 0.0;
        return format!("{axle}_wheel_{}", if in_phase { "hop" } else { "tramp" });
    }
    match corner {
        "front" | "rear" => format!("{corner}_wheel_hop"),
        c => format!("wheel_hop_{c}"),
    }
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
        assert!((m[0].frequency - lo).abs() < 1e-9 * lo);
        assert!((m[1].frequency - hi).abs() < 1e-9 * hi);
        assert_eq!(m[0].name, "heave");
        assert_eq!(m[1].name, "wheel_hop");
    }

    /// Decoupled limit: wheels locked by very stiff tyres; the body then
    /// rolls on the roll wheel rates alone: omega^2 = sum WR_roll t^2 / 2 / I_x.
    #[test]
    fn full_car_roll_mode_on_rigid_tyres_matches_the_hand_formula() {
        let mut setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        setup.front.tyre_rate = crate::units::Stiffness::new(1e12);
        setup.rear.tyre_rate = crate::units::Stiffness::new(1e12);
        let report = crate::ride::ride_report(&crate::kinematics::resolve(&setup).unwrap()).unwrap();
        let model = build_model(&crate::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true).unwrap();
        let k_roll =
            report.front.wheel_rate_roll * 1.22f64.powi(2) / 2.0 + report.rear.wheel_rate_roll * 1.18f64.powi(2) / 2.0;
        let expected = (k_roll / report.mass.roll_inertia).sqrt() / (2.0 * PI);
        let roll = modes(&model).into_iter().find(|m| m.name == "roll").unwrap();
        // Rigid tyres of 1e12 N/m leave 1e-7 relative coupling to the wheels.
        assert!((roll.frequency - expected).abs() < 1e-6 * expected, "{} vs {expected}", roll.frequency);
    }

    #[test]
    fn full_car_has_all_named_modes() {
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let model = build_model(&crate::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true).unwrap();
        let names: Vec<String> = modes(&model).into_iter().map(|m| m.name).collect();
        for expected in ["heave", "pitch", "roll"] {
            assert!(names.iter().any(|n| n == expected), "{names:?}");
        }
        assert_eq!(names.iter().filter(|n| n.contains("wheel")).count(), 4, "{names:?}");
    }
}
