//! Sweeps of an axle: single-wheel bump (left wheel), heave (both wheels),
//! roll (opposite) and steer (rack travel), solved by continuation from the
//! static position outwards so each Newton solve starts next to its answer.
//!
//! Roll: body roll angle phi (ISO 8855, positive lifts the left side), the
//! wheels moving z_L = -(t/2) tan(phi), z_R = +(t/2) tan(phi) relative to
//! the body with t the static track (contact patches on a ground line
//! through the centreline). Steer: rack travel s towards +y for both tie
//! rods.
//!
//! Reachability: a point that does not solve (lock-up, toggle), a Jacobian
//! determinant that changes sign between two points (a toggle passed
//! between them) or a link pair whose clearance falls below
//! `INTERFERENCE_CLEARANCE` ends the sweep in that direction; the report
//! names what happened and the sweep value where it happened (refined by
//! bisection to 1e-6 of the step).

use super::axle::{AxleKinematics, AxlePosition};
use super::constraints::Inputs;
use super::outputs::{AxleContext, AxleOutputs, Direction, axle_outputs};
use super::solver::{Unreachable, clearances, condition};
use super::state::CornerState;

/// Clearance between two links below which they interfere [m].
pub const INTERFERENCE_CLEARANCE: f64 = 1e-3;

/// What is swept.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SweepKind {
    /// Single-wheel bump of the left wheel [m].
    Bump,
    /// Both wheels together [m].
    Heave,
    /// Body roll angle, positive lifts the left side [rad].
    Roll,
    /// Steering-rack travel towards +y [m].
    Steer,
}

/// Where a sweep stopped and why.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Limit {
    /// What stopped the sweep (lock-up, toggle or interference).
    pub reason: Unreachable,
    /// The sweep value where it happens [m or rad].
    pub at: f64,
}

/// A finished sweep: the reachable points in increasing order and the
/// limits met on either side.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Sweep {
    /// What was swept.
    pub kind: SweepKind,
    /// The reachable points, in increasing sweep value.
    pub points: Vec<AxleOutputs>,
    /// Limit met below static (decreasing sweep value), if any.
    pub lower_limit: Option<Limit>,
    /// Limit met above static, if any.
    pub upper_limit: Option<Limit>,
}

/// The corner inputs at sweep value `x`, and their rates per unit `x`.
pub fn inputs_at(kind: SweepKind, x: f64, track: f64) -> ([Inputs; 2], Direction) {
    let none = Inputs::default();
    let t = |travel: f64| Inputs { travel, rack: 0.0 };
    let (inputs, rates, ground_frame) = match kind {
        SweepKind::Bump => ([t(x), none], [[1.0, 0.0], [0.0, 0.0]], false),
        SweepKind::Heave => ([t(x), t(x)], [[1.0, 0.0], [1.0, 0.0]], false),
        SweepKind::Roll => {
            let z = track / 2.0 * x.tan();
            let rate = track / 2.0 / x.cos().powi(2);
            ([t(-z), t(z)], [[-rate, 0.0], [rate, 0.0]], true)
        }
        SweepKind::Steer => {
            let r = Inputs { travel: 0.0, rack: x };
            ([r, r], [[0.0, 1.0], [0.0, 1.0]], false)
        }
    };
    (inputs, Direction { rates, ground_frame })
}

/// Solve the axle at sweep value `x` starting from `start`, checking link
/// clearances.
pub fn solve_at(
    k: &AxleKinematics,
    kind: SweepKind,
    x: f64,
    start: &[CornerState; 2],
    static_clearance: &[Vec<f64>; 2],
) -> Result<AxlePosition, Unreachable> {
    let (inputs, _) = inputs_at(kind, x, k.static_track());
    let p = k.solve(start, inputs)?;
    for (i, c) in k.corners().into_iter().enumerate() {
        let now = clearances(c, &p.corners[i], inputs[i]);
        let hit = now
            .iter()
            .zip(&static_clearance[i])
            .any(|(n, s)| *s > INTERFERENCE_CLEARANCE && *n < INTERFERENCE_CLEARANCE);
        if hit {
            return Err(Unreachable::Interference);
        }
    }
    Ok(p)
}

/// Whether the last reachable position is close to singular (relative
/// smallest singular value below 1e-3).
fn near_singular(k: &AxleKinematics, state: &[CornerState; 2], kind: SweepKind, x: f64) -> bool {
    let (inputs, _) = inputs_at(kind, x, k.static_track());
    k.corners().into_iter().enumerate().any(|(i, c)| condition(&c.jacobian(&state[i], inputs[i])) < 1e-3)
}

fn determinant_signs(k: &AxleKinematics, p: &AxlePosition) -> [f64; 2] {
    let [l, r] = k.corners();
    [
        l.jacobian(&p.corners[0], p.inputs[0]).determinant().signum(),
        r.jacobian(&p.corners[1], p.inputs[1]).determinant().signum(),
    ]
}

/// Sweep `kind` over the values `start, start + step, ..., <= end`
/// (`step` > 0), continuing from static (0) outwards.
pub fn sweep(k: &AxleKinematics, ctx: &AxleContext, kind: SweepKind, start: f64, end: f64, step: f64) -> Sweep {
    let n = ((end - start) / step + 1e-9).floor() as usize + 1;
    let values: Vec<f64> = (0..n).map(|i| start + step * i as f64).collect();
    let design = k.design();
    let static_clearance =
        [clearances(&k.left, &design[0], Inputs::default()), clearances(&k.right, &design[1], Inputs::default())];
    let track = k.static_track();
    let mut points: Vec<(f64, AxleOutputs)> = Vec::with_capacity(n);
    let mut limits = [None, None];
    for (d, direction) in [-1.0f64, 1.0].into_iter().enumerate() {
        let mut here = design;
        let mut x_here = 0.0;
        let Ok(p0) = k.solve(&design, inputs_at(kind, 0.0, track).0) else {
            limits[d] = Some(Limit { reason: Unreachable::Toggle, at: 0.0 });
            continue;
        };
        let mut signs = determinant_signs(k, &p0);
        let mut targets: Vec<f64> = values.iter().copied().filter(|x| direction * x >= 0.0).collect();
        if direction < 0.0 {
            targets.reverse();
        }
        for x in targets {
            if d == 1 && x == 0.0 && points.iter().any(|(v, _)| *v == 0.0) {
                continue;
            }
            match step_to(k, kind, x_here, x, &here, &static_clearance, signs) {
                Ok(p) => {
                    signs = determinant_signs(k, &p);
                    let (_, dir) = inputs_at(kind, x, track);
                    points.push((x, axle_outputs(k, &p, &dir, ctx, x)));
                    here = p.corners;
                    x_here = x;
                }
                Err(limit) => {
                    limits[d] = Some(limit);
                    break;
                }
            }
        }
    }
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    Sweep { kind, points: points.into_iter().map(|(_, o)| o).collect(), lower_limit: limits[0], upper_limit: limits[1] }
}

/// Move from `x0` (solved, `from`) to `x1`; on failure find where it fails.
fn step_to(
    k: &AxleKinematics,
    kind: SweepKind,
    x0: f64,
    x1: f64,
    from: &[CornerState; 2],
    clearance: &[Vec<f64>; 2],
    signs: [f64; 2],
) -> Result<AxlePosition, Limit> {
    let attempt = |x: f64, start: &[CornerState; 2]| -> Result<AxlePosition, Unreachable> {
        let p = solve_at(k, kind, x, start, clearance)?;
        if determinant_signs(k, &p) != signs {
            return Err(Unreachable::Toggle);
        }
        Ok(p)
    };
    match attempt(x1, from) {
        Ok(p) => Ok(p),
        Err(first) => {
            // Bisect between the last good value and the failing one.
            let (mut good, mut bad, mut state, mut reason) = (x0, x1, *from, first);
            let tolerance = 1e-6 * (x1 - x0).abs().max(1e-9);
            while (bad - good).abs() > tolerance {
                let mid = 0.5 * (good + bad);
                match attempt(mid, &state) {
                    Ok(p) => {
                        good = mid;
                        state = p.corners;
                    }
                    Err(r) => {
                        bad = mid;
                        reason = r;
                    }
                }
            }
            // The step was only too long for Newton: the end is reachable.
            if let Ok(p) = attempt(x1, &state) {
                return Ok(p);
            }
            // Where the solution ends, the Jacobian becomes singular: a fold
            // of the loop (toggle) rather than a link that cannot reach.
            if reason == Unreachable::LockUp && near_singular(k, &state, kind, good) {
                reason = Unreachable::Toggle;
            }
            Err(Limit { reason, at: 0.5 * (good + bad) })
        }
    }
}
