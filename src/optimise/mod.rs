//! Setup optimisation on Clarabel: the full car by trust-region SQP on the
//! spectral objective with analytic gradients ([`full_car`],
//! [`spectral_gradient`]), rounded to catalogue steps ([`catalogue`]), its
//! comfort/grip trade-off ([`pareto`]) and a time-domain check of the gain
//! ([`verify`]); the quarter car under white-noise road velocity (w = 2) as
//! one second-order cone program ([`quarter_car_conic`]), its closed-form
//! variances ([`quarter_car_variance`]) and the map between the quarter
//! car's wheel rate/damping and a setup's elements ([`quarter_car_setup`]).
//! See `docs/optimise.md`.

pub mod catalogue;
pub mod full_car;
pub mod gradient;
pub mod objective;
pub mod pareto;
pub mod posing;
pub mod problem;
pub mod quarter_car_conic;
pub mod quarter_car_setup;
pub mod quarter_car_variance;
pub mod spectral_gradient;
pub mod sqp;
pub mod verify;

pub use full_car::{FullCarOutcome, optimise, optimise_from};
pub use problem::{FullCarProblem, Limits, ObjectiveWeights, Scenario, Variable};
pub use quarter_car_conic::{ConicOutcome, QuarterCarProblem, SolveStatus, VariableRange, Weights};
pub use quarter_car_setup::{DesignVariable, QuarterCarStudy, SetupRun, quarter_car_study};

/// Why an optimisation could not be posed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OptimiseError {
    #[error("{variable}: range {range} is not allowed (bounds must be finite, positive, min <= max)")]
    BadRange { variable: String, range: String },
    #[error("weights {weights}: each must be finite and >= 0, and at least one > 0")]
    BadWeights { weights: String },
    #[error("{name} = {value}: must be finite and positive")]
    BadParameter { name: String, value: f64 },
    #[error("unknown design variable `{name}`; allowed: {allowed}")]
    UnknownVariable { name: String, allowed: String },
    #[error("design variable `{name}`: {reason}")]
    UnsupportedVariable { name: String, reason: String },
    #[error("the quarter-car conic problem takes one axle's spring and/or damper; got {names}")]
    MixedAxles { names: String },
    #[error("road: {reason}")]
    Road { reason: String },
    #[error(transparent)]
    Model(#[from] crate::dynamics::model::ModelError),
    #[error("Clarabel could not be set up: {reason}")]
    Solver { reason: String },
}

#[cfg(test)]
mod full_car_tests;
#[cfg(test)]
mod quarter_car_tests;
