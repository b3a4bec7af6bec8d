//! Newmark's average-acceleration method (gamma = 1/2, beta = 1/4) with a
//! Newton iteration inside each step for nonlinear force elements (thesis
//! section 2.7, eqs. 2.115-2.122 as corrected in `docs/thesis-corrections.md`).
//!
//! Solve M a + f(x, v) = p(t) where f holds C v + K x and any nonlinear
//! elements. With the step's unknown x_{n+1}:
//!
//!   a_{n+1} = (x_{n+1} - x_n) / (beta dt^2) - v_n / (beta dt) - (1/(2 beta) - 1) a_n
//!   v_{n+1} = gamma / (beta dt) (x_{n+1} - x_n) + (1 - gamma/beta) v_n
//!             + dt (1 - gamma / (2 beta)) a_n          (eq. 2.119 corrected)
//!
//! and Newton on R(x_{n+1}) = M a_{n+1} + f(x_{n+1}, v_{n+1}) - p_{n+1} with
//! the tangent M / (beta dt^2) + (gamma / (beta dt)) df/dv + df/dx. For a
//! linear f one iteration is exact and reproduces the effective-load form of
//! eq. 2.122. Average acceleration conserves the energy of an undamped
//! linear system and lengthens its period: the discrete frequency is
//! Omega = (2 / dt) atan(omega dt / 2).

use nalgebra::{DMatrix, DVector};

/// Internal forces of a system: f(x, v) and its Jacobians.
pub trait Forces {
    /// Force vector f(x, v) [N] and the tangents df/dx, df/dv.
    fn evaluate(&self, x: &DVector<f64>, v: &DVector<f64>) -> (DVector<f64>, DMatrix<f64>, DMatrix<f64>);
}

/// State at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    pub x: DVector<f64>,
    pub v: DVector<f64>,
    pub a: DVector<f64>,
}

/// Outcome of one step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepStatus {
    Converged {
        iterations: usize,
    },
    /// Newton did not reach the tolerance; the last iterate is kept.
    NotConverged,
    /// The tangent matrix was singular.
    Singular,
}

/// The integrator for one system.
pub struct Newmark<'a, F: Forces> {
    pub mass: &'a DMatrix<f64>,
    pub forces: &'a F,
    /// Time step [s].
    pub dt: f64,
    /// Newton tolerance on the step's displacement update [m].
    pub tolerance: f64,
    pub max_iterations: usize,
}

const GAMMA: f64 = 0.5;
const BETA: f64 = 0.25;

impl<F: Forces> Newmark<'_, F> {
    /// Initial acceleration from equilibrium: M a0 = p0 - f(x0, v0).
    pub fn initial_state(&self, x: DVector<f64>, v: DVector<f64>, load: &DVector<f64>) -> Option<State> {
        let (f, _, _) = self.forces.evaluate(&x, &v);
        let a = self.mass.clone().lu().solve(&(load - f))?;
        Some(State { x, v, a })
    }

    /// Advance `state` by one step under the load `load` at the new time.
    pub fn step(&self, state: &State, load: &DVector<f64>) -> (State, StepStatus) {
        let dt = self.dt;
        let (c_v, c_a) = (1.0 - GAMMA / BETA, dt * (1.0 - GAMMA / (2.0 * BETA)));
        let mut x = &state.x + &state.v * dt + &state.a * (dt * dt / 2.0);
        let mut status = StepStatus::NotConverged;
        for iteration in 1..=self.max_iterations {
            let dx = &x - &state.x;
            let a = &dx / (BETA * dt * dt) - &state.v / (BETA * dt) - &state.a * (1.0 / (2.0 * BETA) - 1.0);
            let v = &dx * (GAMMA / (BETA * dt)) + &state.v * c_v + &state.a * c_a;
            let (f, dfdx, dfdv) = self.forces.evaluate(&x, &v);
            let residual = self.mass * &a + f - load;
            let tangent = self.mass / (BETA * dt * dt) + dfdv * (GAMMA / (BETA * dt)) + dfdx;
            let Some(delta) = tangent.lu().solve(&(-residual)) else {
                return (State { x, v, a }, StepStatus::Singular);
            };
            x += &delta;
            if delta.amax() <= self.tolerance {
                status = StepStatus::Converged { iterations: iteration };
                break;
            }
        }
        let dx = &x - &state.x;
        let a = &dx / (BETA * dt * dt) - &state.v / (BETA * dt) - &state.a * (1.0 / (2.0 * BETA) - 1.0);
        let v = &dx * (GAMMA / (BETA * dt)) + &state.v * c_v + &state.a * c_a;
        (State { x, v, a }, status)
    }
}

/// Linear forces C v + K x.
#[cfg(test)]
pub struct LinearForces {
    pub damping: DMatrix<f64>,
    pub stiffness: DMatrix<f64>,
}

#[cfg(test)]
impl Forces for LinearForces {
    fn evaluate(&self, x: &DVector<f64>, v: &DVector<f64>) -> (DVector<f64>, DMatrix<f64>, DMatrix<f64>) {
        (&self.stiffness * x + &self.damping * v, self.stiffness.clone(), self.damping.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn sdof(k: f64, c: f64) -> LinearForces {
        LinearForces { damping: DMatrix::from_element(1, 1, c), stiffness: DMatrix::from_element(1, 1, k) }
    }

    /// Undamped oscillator over 1000 periods: energy kept to round-off, and
    /// the period lengthened exactly as Omega = (2/dt) atan(omega dt / 2).
    #[test]
    fn undamped_energy_and_period_error() {
        let (m, k) = (1.0, (2.0 * PI).powi(2)); // 1 Hz
        let mass = DMatrix::from_element(1, 1, m);
        let forces = sdof(k, 0.0);
        let dt = 1.0 / 20.0;
        let integrator = Newmark { mass: &mass, forces: &forces, dt, tolerance: 1e-14, max_iterations: 5 };
        let zero = DVector::zeros(1);
        let mut s = integrator.initial_state(DVector::from_element(1, 1.0), DVector::zeros(1), &zero).unwrap();
        let energy = |s: &State| 0.5 * m * s.v[0] * s.v[0] + 0.5 * k * s.x[0] * s.x[0];
        let e0 = energy(&s);
        let steps = 20 * 1000;
        let mut crossings = Vec::new();
        for i in 1..=steps {
            let (next, status) = integrator.step(&s, &zero);
            assert!(matches!(status, StepStatus::Converged { .. }));
            if s.x[0] > 0.0 && next.x[0] <= 0.0 {
                // Linear interpolation of the downward zero crossing.
                crossings.push((i as f64 - 1.0 + s.x[0] / (s.x[0] - next.x[0])) * dt);
            }
            s = next;
        }
        assert!((energy(&s) - e0).abs() < 1e-9 * e0, "energy drift {}", energy(&s) - e0);
        let measured = (crossings.last().unwrap() - crossings[0]) / (crossings.len() - 1) as f64;
        let omega = 2.0 * PI;
        let theory = 2.0 * PI / ((2.0 / dt) * (omega * dt / 2.0).atan());
        // The crossing interpolation is exact to O(dt^2) per crossing; averaged
        // over 1000 periods its error is below 1e-6 of the period.
        assert!((measured - theory).abs() < 1e-6 * theory, "{measured} vs {theory}");
        assert!(theory > 1.0, "average acceleration lengthens the period");
    }

    /// Damped SDOF under a step load F: x(t) = F/k [1 - e^{-zeta w t}
    /// (cos w_d t + zeta / sqrt(1 - zeta^2) sin w_d t)]. Second-order
    /// accuracy: halving dt cuts the error about four times.
    #[test]
    fn damped_step_response_matches_the_analytic_solution() {
        let (m, k, zeta, force): (f64, f64, f64, f64) = (2.0, 800.0, 0.1, 10.0);
        let w = (k / m).sqrt();
        let c = 2.0 * zeta * (k * m).sqrt();
        let wd = w * (1.0 - zeta * zeta).sqrt();
        let exact = |t: f64| {
            force / k
                * (1.0 - (-zeta * w * t).exp() * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin()))
        };
        let error_at = |dt: f64| {
            let mass = DMatrix::from_element(1, 1, m);
            let forces = sdof(k, c);
            let integrator = Newmark { mass: &mass, forces: &forces, dt, tolerance: 1e-14, max_iterations: 5 };
            let load = DVector::from_element(1, force);
            let mut s = integrator.initial_state(DVector::zeros(1), DVector::zeros(1), &load).unwrap();
            let steps = (1.0 / dt).round() as usize;
            let mut worst: f64 = 0.0;
            for i in 1..=steps {
                s = integrator.step(&s, &load).0;
                worst = worst.max((s.x[0] - exact(i as f64 * dt)).abs());
            }
            worst
        };
        let (coarse, fine) = (error_at(1e-3), error_at(5e-4));
        assert!(fine < 1e-3 * force / k, "error {fine}");
        let order = (coarse / fine).log2();
        assert!((order - 2.0).abs() < 0.2, "order {order}");
    }
}
