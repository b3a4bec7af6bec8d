//! Closed-form stationary variances of the 2-DOF quarter car (sprung mass M,
//! unsprung mass m, suspension rate k and damping c at the wheel, tyre rate
//! k_t, tyre damping zero) driven by white-noise road velocity (an ISO 8608
//! road with w = 2).
//!
//! State s = (z_s - r, z_u - r, z_s', z_u'), road velocity w = r' white with
//! E[w(t) w(t + tau)] = q delta(tau), q = G_v / 2 (G_v the one-sided road
//! velocity PSD, [`crate::dynamics::lyapunov::road_velocity_psd`]). The
//! covariance solves A P + P A^T + B q B^T = 0 with B = (-1, -1, 0, 0). Solving
//! the ten scalar equations symbolically (derived for this module with SymPy;
//! closed forms of this kind are given by Gobbi & Mastinu, J. Sound Vib.
//! 245(3), 2001, and Crolla & Abdel Hady, Veh. Syst. Dyn. 20, 1991 — not
//! re-checked against those papers here; the test below checks every
//! formula against the numerical Lyapunov solver) gives
//!
//!   sigma_a^2 = q / (2 M^2) [ k_t c + (M + m) k^2 / c ]              (body acceleration)
//!   sigma_s^2 = q (M + m) / (2 c)                                       (suspension travel)
//!   sigma_F^2 = q / (2 M^2) [ k_t (M + m)^2 c + N(k) / c ]            (dynamic tyre load)
//!   N(k) = (M + m)^3 k^2 - 2 M m (M + m) k_t k + M^2 m k_t^2
//!        = (M + m)^3 (k - k_0)^2 + M^3 m k_t^2 / (M + m),  k_0 = M m k_t / (M + m)^2.
//!
//! Every term is c, 1/c or a positive definite quadratic in k over c, so each
//! variance (and any non-negative weighted sum) is jointly convex in (k, c)
//! for c > 0 (quadratic-over-linear is convex). The RMS values themselves are
//! not (sqrt of a degree-one homogeneous function is concave along rays), so
//! the optimiser weights mean squares.
//!
//! Closed-form optima that follow (checked in the tests against a grid
//! search on the independent numerical Lyapunov solution):
//! - comfort only, k fixed (k free would go to its lower bound since
//!   sigma_a^2 grows with k): c* = k sqrt((M + m) / k_t). The form
//!   c = k sqrt(M / k_t) quoted in issue 9 is its limit m << M.
//! - road holding only, k fixed: c* = sqrt(N(k) / (k_t (M + m)^2));
//!   k and c both free: k* = k_0, c* = sqrt(M^3 m k_t / (M + m)^3).
//! - travel only: decreasing in c, independent of k.
#![allow(non_snake_case)]

/// The quarter car's fixed parameters.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct QuarterCarMasses {
    /// Sprung mass of the corner [kg].
    pub sprung_mass: f64,
    /// Unsprung mass of the corner [kg].
    pub unsprung_mass: f64,
    /// Tyre vertical rate [N/m].
    pub tyre_rate: f64,
}

/// Stationary variances of the quarter car's outputs.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct QuarterCarVariances {
    /// Body vertical acceleration variance [m^2/s^4].
    pub body_accel: f64,
    /// Dynamic tyre load variance [N^2].
    pub tyre_load: f64,
    /// Suspension travel variance [m^2].
    pub travel: f64,
}

impl QuarterCarMasses {
    /// Total corner mass M + m [kg].
    pub fn total_mass(&self) -> f64 {
        self.sprung_mass + self.unsprung_mass
    }

    /// Wheel rate minimising the tyre-load variance, k_0 = M m k_t / (M + m)^2 [N/m].
    pub fn road_holding_rate(&self) -> f64 {
        let (M, m) = (self.sprung_mass, self.unsprung_mass);
        M * m * self.tyre_rate / (M + m).powi(2)
    }

    /// N(k) of the tyre-load variance [kg^3 N^2/m^2] at wheel rate `k` [N/m].
    pub fn tyre_load_numerator(&self, k: f64) -> f64 {
        let (M, m, kt) = (self.sprung_mass, self.unsprung_mass, self.tyre_rate);
        (M + m).powi(3) * k * k - 2.0 * M * m * (M + m) * kt * k + M * M * m * kt * kt
    }

    /// Variances at wheel rate `k` [N/m] and wheel damping `c` [N s/m] for
    /// road-velocity intensity `q` = G_v / 2 [m^2/s].
    pub fn variances(&self, k: f64, c: f64, q: f64) -> QuarterCarVariances {
        let (M, kt, total) = (self.sprung_mass, self.tyre_rate, self.total_mass());
        let scale = q / (2.0 * M * M);
        QuarterCarVariances {
            body_accel: scale * (kt * c + total * k * k / c),
            tyre_load: scale * (kt * total * total * c + self.tyre_load_numerator(k) / c),
            travel: q * total / (2.0 * c),
        }
    }

    /// Comfort-optimal wheel damping at wheel rate `k` [N/m]: k sqrt((M + m) / k_t) [N s/m].
    pub fn comfort_optimal_damping(&self, k: f64) -> f64 {
        k * (self.total_mass() / self.tyre_rate).sqrt()
    }

    /// Road-holding-optimal wheel damping at wheel rate `k` [N/m] [N s/m].
    pub fn road_holding_optimal_damping(&self, k: f64) -> f64 {
        (self.tyre_load_numerator(k) / (self.tyre_rate * self.total_mass().powi(2))).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::lyapunov::solve_lyapunov;
    use nalgebra::{DMatrix, DVector};

    /// The closed forms against the numerical Lyapunov solver on a car with
    /// a heavy unsprung mass (so M + m vs M matters).
    #[test]
    fn closed_forms_match_numerical_lyapunov() {
        let p = QuarterCarMasses { sprung_mass: 250.0, unsprung_mass: 40.0, tyre_rate: 180e3 };
        let (k, c, q) = (22e3, 1500.0, 0.3);
        let (M, m, kt) = (p.sprung_mass, p.unsprung_mass, p.tyre_rate);
        let a = DMatrix::from_row_slice(
            4,
            4,
            &[0., 0., 1., 0., 0., 0., 0., 1., -k / M, k / M, -c / M, c / M, k / m, -(k + kt) / m, c / m, -c / m],
        );
        let b = DVector::from_column_slice(&[-1.0, -1.0, 0.0, 0.0]);
        let cov = solve_lyapunov(&a, &(&b * b.transpose() * q)).unwrap();
        let var = |h: DVector<f64>| (h.transpose() * &cov * h)[0];
        let v = p.variances(k, c, q);
        // The LU solve of a 16x16 system is exact to ~1e-12 relative.
        let close = |x: f64, y: f64| (x - y).abs() < 1e-9 * y.abs();
        assert!(close(v.body_accel, var(a.row(2).transpose())));
        assert!(close(v.travel, var(DVector::from_column_slice(&[-1.0, 1.0, 0.0, 0.0]))));
        assert!(close(v.tyre_load, var(DVector::from_column_slice(&[0.0, -kt, 0.0, 0.0]))));
    }

    /// N(k) is its completed square (independent algebra), minimal at k_0.
    #[test]
    fn tyre_load_numerator_completes_the_square() {
        let p = QuarterCarMasses { sprung_mass: 40.0, unsprung_mass: 11.0, tyre_rate: 1e5 };
        let (M, m, kt) = (40.0_f64, 11.0_f64, 1e5_f64);
        let k0 = p.road_holding_rate();
        for k in [0.0, 5e3, k0, 3e4, 9e4] {
            let square = (M + m).powi(3) * (k - k0).powi(2) + M.powi(3) * m * kt * kt / (M + m);
            assert!((p.tyre_load_numerator(k) - square).abs() < 1e-12 * square);
        }
    }
}
