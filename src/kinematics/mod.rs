//! Suspension kinematics from hardpoints: position analysis of a double
//! wishbone corner with pushrod/pullrod, rocker, tie rod and a lever (roll
//! element or anti-roll bar) by Newton's method on the constraint
//! equations, derivatives by the implicit function theorem, sweeps, the
//! outputs engineers read (camber, toe, caster, KPI, scrub, trail, motion
//! ratios, roll centre, anti-geometry, bump steer, camber gain) and member
//! loads by statics through the same Jacobian.
//!
//! Layering: `units <- setup <- kinematics <- ride, handling`. `resolve`
//! turns a setup with hardpoints into the setup the ride and handling
//! models use (kinematic motion ratios, roll centres, camber gains) with a
//! warning for each typed value that differs. See `docs/kinematics.md`.

pub(crate) mod axle;
pub(crate) mod constraints;
pub(crate) mod derivatives;
pub(crate) mod geometry;
pub(crate) mod loads;
pub(crate) mod outputs;
pub(crate) mod resolve;
pub(crate) mod solver;
pub(crate) mod state;
pub(crate) mod sweep;

#[cfg(test)]
mod tests;

pub use axle::{AxleKinematics, AxlePosition, Layout};
pub use constraints::{Constraints, End, Inputs, Link};
pub use derivatives::Velocity as CornerVelocity;
pub use geometry::{CornerGeometry, Lever, Side};
pub use loads::{CornerLoads, MemberLoad, SingularStatics, corner_loads, loads_at};
pub use outputs::{AxleContext, AxleOutputs, camber, toe};
pub use resolve::{KinematicAxle, KinematicsError, Resolved, context, resolve, static_values};
pub use solver::{Unreachable, solve as solve_corner};
pub use state::CornerState;
pub use sweep::{Limit, Sweep, SweepKind, sweep};
