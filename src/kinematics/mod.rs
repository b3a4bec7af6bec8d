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

pub mod axle;
pub mod constraints;
pub mod derivatives;
pub mod geometry;
pub mod loads;
pub mod outputs;
pub mod resolve;
pub mod solver;
pub mod state;
pub mod sweep;

#[cfg(test)]
mod tests;

pub use axle::{AxleKinematics, AxlePosition, Layout};
pub use outputs::{AxleContext, AxleOutputs};
pub use resolve::{KinematicAxle, Resolved, resolve};
pub use solver::Unreachable;
pub use sweep::{Limit, Sweep, SweepKind, sweep};
