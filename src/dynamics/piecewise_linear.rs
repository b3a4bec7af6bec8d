//! Newmark stepping of a piecewise-linear system with one factorisation per
//! regime (the fast path of [`super::time_domain`]).
//!
//! The ride model's force elements are piecewise linear: a damper curve is
//! a straight line on each piece ([`crate::damper::DamperCurve::piece`]),
//! a tyre is a spring and damper while it touches the road and nothing once
//! it has left, a bump stop is a spring once engaged. A *regime* lists the
//! active piece of every element; within one, f(x, v) = K_r x + C_r v + b_r
//! exactly, so the Newmark residual (see [`super::newmark`])
//!
//!   R(x) = M a(x) + f(x, v(x)) - p,   T_r = M / (beta dt^2) + gamma / (beta dt) C_r + K_r
//!
//! is affine in x with the constant tangent T_r, and the Newton update from
//! the predictor, x_1 = x_0 - T_r^-1 R(x_0), solves R = 0 exactly when x_1
//! lies in the same regime as x_0 (the affine formula is the same at both
//! ends). The stepper therefore
//!
//! 1. factorises T_r (LU) the first time the run meets regime r and keeps it;
//! 2. takes the Newton update with the kept factors;
//! 3. accepts it if the new point is in the regime whose tangent was used
//!    (R(x_1) is then zero to rounding, below the Newton tolerance), and
//!    otherwise iterates Newton, each iterate with its own regime's
//!    factors, until the regime settles or the update is below the
//!    tolerance, as [`super::newmark::Newmark::step`] does.
//!
//! So a step between events costs one force evaluation, two regime checks
//! and one pair of triangular solves; no step allocates once its regimes
//! have been met (buffers are kept, the cache only grows on a new regime).
//! The factors last used are found by comparing regimes (consecutive steps
//! mostly share one), others through a hash map; v and a of the accepted
//! point are those its regime check computed, not recomputed.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use nalgebra::{DMatrix, DVector, Dyn, LU};

use super::newmark::{State, StepStatus};

/// Newmark average acceleration (see [`super::newmark`]).
const GAMMA: f64 = 0.5;
const BETA: f64 = 0.25;

/// Forces f(x, v) made of piecewise-linear elements.
pub(crate) trait PiecewiseLinearForces {
    /// f(x, v) [N] into `f`.
    fn forces_into(&self, x: &[f64], v: &[f64], f: &mut [f64]);

    /// The active piece of every element at (x, v) into `regime` (cleared
    /// first; the same length for every call).
    fn regime_into(&self, x: &[f64], v: &[f64], regime: &mut Vec<usize>);

    /// The tangents df/dx into `kx` and df/dv into `cv` at (x, v): constant
    /// within the regime of (x, v).
    fn tangents_into(&self, x: &[f64], v: &[f64], kx: &mut DMatrix<f64>, cv: &mut DMatrix<f64>);
}

/// Hashes a regime (a few small integers, not chosen by an adversary) by
/// multiply-rotate per word, as rustc's FxHasher: a regime change looks its
/// factors up, often every few steps, and SipHash was a visible share of a step.
#[derive(Default)]
pub(crate) struct RegimeHasher(u64);

impl Hasher for RegimeHasher {
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut word = [0u8; 8];
            word[..chunk.len()].copy_from_slice(chunk);
            self.write_u64(u64::from_le_bytes(word));
        }
    }

    fn write_u64(&mut self, word: u64) {
        self.0 = (self.0.rotate_left(5) ^ word).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }

    fn write_usize(&mut self, word: usize) {
        self.write_u64(word as u64);
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

/// A Newmark integrator reusing the factorised effective matrix of each
/// regime it meets.
pub(crate) struct CachedNewmark<'a> {
    mass: &'a DMatrix<f64>,
    dt: f64,
    tolerance: f64,
    max_iterations: usize,
    /// LU factors of the effective matrix T_r of each regime met (`None`:
    /// singular), and where each regime's are in it.
    factors: Vec<Option<LU<f64, Dyn, Dyn>>>,
    index: HashMap<Vec<usize>, usize, BuildHasherDefault<RegimeHasher>>,
    /// The regime of the last factors used and their index: consecutive
    /// steps mostly share a regime, found by comparing, not hashing.
    last: (Vec<usize>, usize),
    x: DVector<f64>,
    v: DVector<f64>,
    a: DVector<f64>,
    f: DVector<f64>,
    residual: DVector<f64>,
    regime: Vec<usize>,
    previous: Vec<usize>,
    kx: DMatrix<f64>,
    cv: DMatrix<f64>,
}

impl<'a> CachedNewmark<'a> {
    /// An integrator for mass matrix `mass`, step `dt` [s], Newton tolerance
    /// on the update `tolerance` [m] and at most `max_iterations` per step.
    pub(crate) fn new(mass: &'a DMatrix<f64>, dt: f64, tolerance: f64, max_iterations: usize) -> Self {
        let n = mass.nrows();
        CachedNewmark {
            mass,
            dt,
            tolerance,
            max_iterations,
            factors: Vec::new(),
            index: HashMap::default(),
            last: (Vec::new(), usize::MAX),
            x: DVector::zeros(n),
            v: DVector::zeros(n),
            a: DVector::zeros(n),
            f: DVector::zeros(n),
            residual: DVector::zeros(n),
            regime: Vec::new(),
            previous: Vec::new(),
            kx: DMatrix::zeros(n, n),
            cv: DMatrix::zeros(n, n),
        }
    }

    /// Velocity and acceleration of the iterate `self.x` (Newmark relations).
    fn kinematics(&mut self, state: &State) {
        let dt = self.dt;
        let (c_v, c_a) = (1.0 - GAMMA / BETA, dt * (1.0 - GAMMA / (2.0 * BETA)));
        let c_aa = 1.0 / (2.0 * BETA) - 1.0;
        let previous = self.x.iter().zip(state.x.iter()).zip(state.v.iter().zip(state.a.iter()));
        for ((a, v), ((x, x0), (v0, a0))) in self.a.iter_mut().zip(self.v.iter_mut()).zip(previous) {
            let dx = x - x0;
            *a = dx / (BETA * dt * dt) - v0 / (BETA * dt) - a0 * c_aa;
            *v = dx * (GAMMA / (BETA * dt)) + v0 * c_v + a0 * c_a;
        }
    }

    /// Advance `state` in place by one step of the system `forces` (no
    /// external load: the road acts through the force elements).
    pub(crate) fn step(&mut self, forces: &impl PiecewiseLinearForces, state: &mut State) -> StepStatus {
        let dt = self.dt;
        for (x, (x0, (v0, a0))) in self.x.iter_mut().zip(state.x.iter().zip(state.v.iter().zip(state.a.iter()))) {
            *x = x0 + v0 * dt + a0 * (dt * dt / 2.0);
        }
        let mut status = StepStatus::NotConverged;
        // Whether v and a are those of the final x (the loop left right after `kinematics`).
        let mut settled = false;
        for iteration in 1..=self.max_iterations {
            self.kinematics(state);
            forces.regime_into(self.x.as_slice(), self.v.as_slice(), &mut self.regime);
            if iteration > 1 && self.regime == self.previous {
                // Same affine piece as the tangent just used: R(x) = 0 to rounding.
                status = StepStatus::Converged { iterations: iteration - 1 };
                settled = true;
                break;
            }
            forces.forces_into(self.x.as_slice(), self.v.as_slice(), self.f.as_mut_slice());
            self.mass.mul_to(&self.a, &mut self.residual);
            self.residual += &self.f;
            self.residual.neg_mut();
            let slot = self.factors_of_regime(forces);
            let Some(lu) = &self.factors[slot] else {
                status = StepStatus::Singular;
                break;
            };
            if !lu.solve_mut(&mut self.residual) {
                status = StepStatus::Singular;
                break;
            }
            self.x += &self.residual;
            std::mem::swap(&mut self.regime, &mut self.previous);
            if self.residual.amax() <= self.tolerance {
                status = StepStatus::Converged { iterations: iteration };
                break;
            }
        }
        if !settled {
            self.kinematics(state);
        }
        std::mem::swap(&mut state.x, &mut self.x);
        std::mem::swap(&mut state.v, &mut self.v);
        std::mem::swap(&mut state.a, &mut self.a);
        status
    }

    /// Index in `factors` of the current regime's factors, factorising the
    /// first time the regime is met.
    fn factors_of_regime(&mut self, forces: &impl PiecewiseLinearForces) -> usize {
        if self.last.0 == self.regime {
            return self.last.1;
        }
        let slot = match self.index.get(self.regime.as_slice()) {
            Some(&slot) => slot,
            None => {
                let lu = self.factorise(forces);
                self.factors.push(lu);
                self.index.insert(self.regime.clone(), self.factors.len() - 1);
                self.factors.len() - 1
            }
        };
        self.last.0.clone_from(&self.regime);
        self.last.1 = slot;
        slot
    }

    /// LU of T = M / (beta dt^2) + gamma / (beta dt) C + K at the current iterate.
    fn factorise(&mut self, forces: &impl PiecewiseLinearForces) -> Option<LU<f64, Dyn, Dyn>> {
        forces.tangents_into(self.x.as_slice(), self.v.as_slice(), &mut self.kx, &mut self.cv);
        let dt = self.dt;
        let tangent = self.mass / (BETA * dt * dt) + &self.cv * (GAMMA / (BETA * dt)) + &self.kx;
        let lu = tangent.lu();
        lu.is_invertible().then_some(lu)
    }
}
