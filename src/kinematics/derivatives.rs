//! Derivatives of a solved position by the implicit function theorem.
//!
//! On the solution manifold g(q(u), u) = 0, so G_q dq/du + G_u = 0 and
//! dq/du = -G_q^{-1} G_u, with the analytic G_q, G_u of `constraints.rs`.
//! Columns: per unit wheel travel [1/m or -] and per unit rack travel. Rows
//! follow the Newton increments (dc, dw, dphi, dpsi): the wheel-centre
//! velocity, the upright's angular velocity, rocker and lever rates. No
//! finite differences: they appear only in the tests that check this.

use nalgebra::DMatrix;

use super::constraints::{Constraints, Inputs};
use super::geometry::V3;
use super::state::CornerState;

/// The first-order motion of a corner per unit input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Velocity {
    /// Wheel-centre velocity [m per unit input].
    pub wheel_centre: V3,
    /// Upright angular velocity [rad per unit input].
    pub omega: V3,
    /// Rocker angle rate [rad per unit input].
    pub rocker: f64,
    /// Lever angle rate [rad per unit input].
    pub lever: f64,
}

impl Velocity {
    /// Velocity of an upright point now at `p`, with the wheel centre at `c`.
    pub fn of_upright_point(&self, c: V3, p: V3) -> V3 {
        self.wheel_centre + self.omega.cross(&(p - c))
    }

    /// Combine two input velocities with weights.
    pub fn combine(a: &Velocity, wa: f64, b: &Velocity, wb: f64) -> Velocity {
        Velocity {
            wheel_centre: a.wheel_centre * wa + b.wheel_centre * wb,
            omega: a.omega * wa + b.omega * wb,
            rocker: a.rocker * wa + b.rocker * wb,
            lever: a.lever * wa + b.lever * wb,
        }
    }

    /// Zero motion.
    pub fn zero() -> Velocity {
        Velocity { wheel_centre: V3::zeros(), omega: V3::zeros(), rocker: 0.0, lever: 0.0 }
    }
}

/// dq/du = -G_q^{-1} G_u [n x 2], or `None` at a singular position.
pub fn sensitivities(c: &Constraints, q: &CornerState, u: Inputs) -> Option<DMatrix<f64>> {
    let gq = c.jacobian(q, u);
    let gu = c.input_jacobian(q, u);
    gq.lu().solve(&(-gu))
}

/// The corner's velocity per unit wheel travel and per unit rack travel.
pub fn velocities(c: &Constraints, q: &CornerState, u: Inputs) -> Option<[Velocity; 2]> {
    let s = sensitivities(c, q, u)?;
    let col = |k: usize| Velocity {
        wheel_centre: V3::new(s[(0, k)], s[(1, k)], s[(2, k)]),
        omega: V3::new(s[(3, k)], s[(4, k)], s[(5, k)]),
        rocker: s[(6, k)],
        lever: if c.unknowns > 7 { s[(7, k)] } else { 0.0 },
    };
    Some([col(0), col(1)])
}
