//! Position analysis: Newton's method on the constraint equations of
//! `constraints.rs` with their analytic Jacobian, and what to report when a
//! position cannot be reached.
//!
//! Newton: G_q dq = -g(q, u), q <- q (+) dq (see `state.rs` for the update),
//! until max |g| < 1e-12 m. Steps are limited to 0.2 (m or rad) so a poor
//! start does not jump to the other assembly branch.
//!
//! Unreachable positions: Newton that does not converge means no assembly
//! exists (a link cannot reach: lock-up); a Jacobian whose smallest singular
//! value falls below 1e-9 of its largest is a toggle (a dead point of a
//! four-bar loop). Interference of two links is checked by the sweep
//! (`interference`).

use nalgebra::DMatrix;

use super::constraints::{Constraints, Inputs, position};
use super::geometry::V3;
use super::state::CornerState;

/// Residual tolerance [m].
pub const TOLERANCE: f64 = 1e-12;
const MAX_ITERATIONS: usize = 40;
const MAX_STEP: f64 = 0.2;
/// Relative smallest singular value below which the linkage is at a toggle.
pub const TOGGLE_CONDITION: f64 = 1e-9;

/// Why a position could not be reached.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Unreachable {
    /// The Jacobian is singular: a loop is at a dead point.
    Toggle,
    /// No assembly exists: a link cannot reach (Newton does not converge).
    LockUp,
    /// Two links cross each other.
    Interference,
}

impl std::fmt::Display for Unreachable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Unreachable::Toggle => "toggle (a linkage loop at its dead point)",
            Unreachable::LockUp => "lock-up (no assembly: a link cannot reach)",
            Unreachable::Interference => "link interference (two links cross)",
        })
    }
}

/// Relative smallest singular value of a square matrix [-].
pub fn condition(j: &DMatrix<f64>) -> f64 {
    let s = j.clone().singular_values();
    let max = s.max();
    if max > 0.0 { s.min() / max } else { 0.0 }
}

/// Solve the corner's position for inputs `u`, starting from `start`.
pub fn solve(c: &Constraints, start: &CornerState, u: Inputs) -> Result<CornerState, Unreachable> {
    let mut q = *start;
    for _ in 0..MAX_ITERATIONS {
        let r = c.residual(&q, u);
        if !r.iter().all(|v| v.is_finite()) {
            return Err(Unreachable::LockUp);
        }
        let j = c.jacobian(&q, u);
        if r.amax() < TOLERANCE {
            if condition(&j) < TOGGLE_CONDITION {
                return Err(Unreachable::Toggle);
            }
            return Ok(q);
        }
        let Some(mut d) = j.clone().lu().solve(&(-r)) else {
            return Err(Unreachable::Toggle);
        };
        let size = d.amax();
        if size > MAX_STEP {
            d *= MAX_STEP / size;
        }
        q.step(d.as_slice());
    }
    Err(Unreachable::LockUp)
}

/// Smallest distance between two segments [m] (closest points clamped to
/// the segments).
pub fn segment_distance(p1: V3, q1: V3, p2: V3, q2: V3) -> f64 {
    let (d1, d2, r) = (q1 - p1, q2 - p2, p1 - p2);
    let (a, e, f) = (d1.dot(&d1), d2.dot(&d2), d2.dot(&r));
    let c = d1.dot(&r);
    let b = d1.dot(&d2);
    let denom = a * e - b * b;
    let mut s = if denom > 1e-18 { ((b * f - c * e) / denom).clamp(0.0, 1.0) } else { 0.0 };
    let mut t = (b * s + f) / e;
    if t < 0.0 {
        t = 0.0;
        s = (-c / a).clamp(0.0, 1.0);
    } else if t > 1.0 {
        t = 1.0;
        s = ((b - c) / a).clamp(0.0, 1.0);
    }
    ((p1 + d1 * s) - (p2 + d2 * t)).norm()
}

/// Pairs of links that must not cross: the tie rod and the pushrod against
/// the wishbone legs they do not share a joint with.
const CLEARANCE_PAIRS: [(&str, &str); 6] = [
    ("tie_rod", "upper_front_leg"),
    ("tie_rod", "upper_rear_leg"),
    ("tie_rod", "lower_front_leg"),
    ("tie_rod", "lower_rear_leg"),
    ("pushrod", "upper_front_leg"),
    ("pushrod", "upper_rear_leg"),
];

/// Clearances of the link pairs that must not cross, at position `q` [m].
pub fn clearances(c: &Constraints, q: &CornerState, u: Inputs) -> Vec<f64> {
    let g = &c.geometry;
    let seg =
        |name: &str| c.links.iter().find(|l| l.name == name).map(|l| (position(g, q, u, l.a), position(g, q, u, l.b)));
    CLEARANCE_PAIRS
        .iter()
        .filter_map(|(a, b)| Some((seg(a)?, seg(b)?)))
        .map(|((p1, q1), (p2, q2))| segment_distance(p1, q1, p2, q2))
        .collect()
}
