//! Exact stationary RMS response to white-noise road *velocity* (an ISO
//! 8608 road with w = 2) from the Lyapunov equation.
//!
//! With all tyres on the same track and no wheelbase delay (quarter car,
//! or a half/full car treated as on one rigid input), write the state as
//! s = (y, v) with y = x - 1 r the displacement relative to the road and v
//! the absolute velocity. Because a rigid translation strains nothing,
//! K 1 = K_r 1 and C 1 = C_r 1, so
//!
//!   s' = A s + B w,  A = [[0, I], [-M^-1 K, -M^-1 C]],  B = [-1; M^-1 C_r 1],
//!
//! w = r' white with one-sided PSD G_v [m^2/s^2 per Hz], i.e. intensity
//! E[w(t) w(t + tau)] = (G_v / 2) delta(tau). The covariance P solves
//! A P + P A^T + B (G_v / 2) B^T = 0 (solved here by Kronecker
//! vectorisation), and an output y = H s has variance H P H^T.
//!
//! For Gd(n) = Gd(n0) (n / n0)^-2 at speed V the road velocity PSD is
//! G_v = 4 pi^2 Gd(n0) n0^2 V (from G(f) = Gd(f / V) / V and x (2 pi f)^2).
//! A tyre with damping passes white noise straight into the tyre load, whose
//! variance is then unbounded: that output is reported only for c_t = 0.

use nalgebra::{DMatrix, DVector};

use super::model::RideModel;

/// Variances of a model's outputs under white road velocity.
#[derive(Debug, Clone, PartialEq)]
pub struct WhiteNoiseResponse {
    /// State covariance P (2n x 2n) [SI^2].
    pub covariance: DMatrix<f64>,
    /// RMS body vertical acceleration [m/s^2].
    pub body_accel_rms: f64,
    /// RMS suspension compression per corner [m].
    pub travel_rms: Vec<f64>,
    /// RMS dynamic tyre load per corner [N]; `None` where c_t > 0 (unbounded).
    pub tyre_load_rms: Vec<Option<f64>>,
}

/// One-sided PSD of road velocity [m^2/s^2 per Hz] for a w = 2 road of
/// Gd(n0) [m^3] at n0 [cycles/m] driven at `speed` [m/s].
pub fn road_velocity_psd(gd_n0: f64, n0: f64, speed: f64) -> f64 {
    4.0 * std::f64::consts::PI.powi(2) * gd_n0 * n0 * n0 * speed
}

/// Solve A P + P A^T + Q = 0 by vectorisation; `None` if A has eigenvalues
/// summing to zero (not asymptotically stable).
pub fn solve_lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = a.nrows();
    let identity = DMatrix::<f64>::identity(n, n);
    let system = identity.kronecker(a) + a.kronecker(&identity);
    let rhs = DVector::from_iterator(n * n, q.iter().map(|v| -v));
    let p = system.lu().solve(&rhs)?;
    let p = DMatrix::from_column_slice(n, n, p.as_slice());
    Some((&p + p.transpose()) * 0.5)
}

/// RMS response of `model` (all inputs taken as one road, no delay) to white
/// road velocity of one-sided PSD `velocity_psd` [m^2/s^2 per Hz].
pub fn white_noise_response(model: &RideModel, velocity_psd: f64) -> Option<WhiteNoiseResponse> {
    let n = model.n();
    let m_inv = model.mass.clone().try_inverse()?;
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).copy_from(&DMatrix::identity(n, n));
    a.view_mut((n, 0), (n, n)).copy_from(&(-&m_inv * &model.stiffness));
    a.view_mut((n, n), (n, n)).copy_from(&(-&m_inv * &model.damping));
    let ones = DVector::from_element(model.corners.len(), 1.0);
    let mut b = DVector::zeros(2 * n);
    b.rows_mut(0, n).fill(-1.0);
    b.rows_mut(n, n).copy_from(&(&m_inv * model.input_damping() * &ones));
    let q = &b * b.transpose() * (velocity_psd / 2.0);
    let p = solve_lyapunov(&a, &q)?;
    let variance = |h: &DVector<f64>| (h.transpose() * &p * h)[0].max(0.0);

    // Body acceleration = heave row of A s (no feedthrough: C_r acts on wheels only).
    let heave = model.dofs.iter().position(|d| *d == "heave")?;
    let accel = a.row(n + heave).transpose();
    let travel_rms = model
        .corners
        .iter()
        .map(|c| {
            let mut h = DVector::zeros(2 * n);
            h.rows_mut(0, n).copy_from(&DVector::from_column_slice(&c.travel));
            variance(&h).sqrt()
        })
        .collect();
    let tyre_load_rms = model
        .corners
        .iter()
        .map(|c| {
            (c.tyre_damping == 0.0).then(|| {
                let mut h = DVector::zeros(2 * n);
                h[c.wheel_dof] = -c.tyre_rate;
                variance(&h).sqrt()
            })
        })
        .collect();
    Some(WhiteNoiseResponse { body_accel_rms: variance(&accel).sqrt(), travel_rms, tyre_load_rms, covariance: p })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The general solver against the 2x2 Lyapunov equation of a base-excited
    /// mass (A = [[0, 1], [-k/m, -c/m]], B = [-1, c/m]) solved by hand from
    /// its three scalar equations.
    #[test]
    fn lyapunov_solver_matches_a_hand_solved_2x2() {
        let (m, k, c, s) = (2.0, 50.0, 3.0, 0.7);
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -k / m, -c / m]);
        let b = DVector::from_column_slice(&[-1.0, c / m]);
        let q = &b * b.transpose() * s;
        let p = solve_lyapunov(&a, &q).unwrap();
        // Hand solution of the three scalar equations of A P + P A^T + Q = 0:
        // 2 P12 + Q11 = 0; P22 - (k/m) P11 - (c/m) P12 + Q12 = 0;
        // -2 (k/m) P12 - 2 (c/m) P22 + Q22 = 0.
        let (q11, q12, q22) = (s, -s * c / m, s * c * c / (m * m));
        let p12 = -q11 / 2.0;
        let p22 = (q22 - 2.0 * k / m * p12) / (2.0 * c / m);
        let p11 = (p22 - c / m * p12 + q12) / (k / m);
        assert!((p[(0, 0)] - p11).abs() < 1e-12 * p11.abs());
        assert!((p[(0, 1)] - p12).abs() < 1e-12 * p12.abs());
        assert!((p[(1, 1)] - p22).abs() < 1e-12 * p22.abs());
    }
}
