//! The car on the setup pad: its static equilibrium (ride heights, corner
//! weights, cross weight, rake, spring forces, camber and toe at each
//! corner), the adjusters an engineer turns (perch, pushrod, toe link,
//! camber shims, bar positions, packers), what one unit of each changes,
//! and the adjuster changes that reach targets.
//!
//! Layering: `setup <- kinematics <- ride <- statics <- sheet, cli, tui`.
//! See `docs/statics.md`.

pub(crate) mod adjuster;
pub(crate) mod axle_springs;
pub(crate) mod equilibrium;
pub(crate) mod inverse;
pub(crate) mod sensitivity;

pub use adjuster::{AdjustError, Adjuster, Change, Kind, Place, adjusters_of};
pub use axle_springs::Unposable;
pub use equilibrium::{AxleStatic, Axles, CornerStatic, Corners, Equilibrium, Pad, StaticsError, corner_names};
pub use inverse::{AdjusterChange, Target, TargetMiss, TargetSolution, adjusters_for, parse_targets, solve_targets};
pub use sensitivity::{PadQuantity, SensitivityRow, pad_quantities, sensitivity, solve_with};

#[cfg(test)]
mod tests;
