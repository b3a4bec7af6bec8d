//! Setup optimisation on Clarabel: the full car by trust-region SQP on the
//! spectral objective with analytic gradients ([`full_car`],
//! [`spectral_gradient`]), rounded to catalogue steps ([`catalogue`]), its
//! comfort/grip trade-off ([`pareto`]) and a time-domain check of the gain
//! ([`verify`]); the quarter car under white-noise road velocity (w = 2) as
//! one second-order cone program ([`quarter_car_conic`]), its closed-form
//! variances ([`quarter_car_variance`]) and the map between the quarter
//! car's wheel rate/damping and a setup's elements ([`quarter_car_setup`]).
//! See `docs/optimise.md`.

pub(crate) mod catalogue;
pub(crate) mod full_car;
pub(crate) mod gradient;
pub(crate) mod objective;
pub(crate) mod pareto;
pub(crate) mod posing;
pub(crate) mod problem;
pub(crate) mod quarter_car_conic;
pub(crate) mod quarter_car_setup;
pub(crate) mod quarter_car_variance;
pub(crate) mod spectral_gradient;
pub(crate) mod sqp;
pub(crate) mod verify;

pub use catalogue::{CatalogueOutcome, Step};
pub use full_car::{ConstraintReport as FullCarConstraintReport, FullCarOutcome, optimise, optimise_from};
pub use objective::{
    ConstraintValue, Evaluation, ObjectiveTerms, ScenarioMetrics, scenario_metrics, weighted_objective,
};
pub use pareto::{ParetoPoint, pareto_front};
pub use posing::{bump_stop_travel, default_variables, file_scenarios, layout_variables, own_road, road_scenario};
pub use problem::{Element, FullCarProblem, Limits, ObjectiveWeights, Scenario, Variable};
pub use quarter_car_conic::{
    BoundKind, ConicOutcome, ConstraintReport as QuarterCarConstraintReport, QuarterCarPoint, QuarterCarProblem,
    SolveStatus, VariableRange, Weights,
};
pub use quarter_car_setup::{DesignVariable, ElementKind, QuarterCarStudy, SetupRun, quarter_car_study};
pub use quarter_car_variance::{QuarterCarMasses, QuarterCarVariances};
pub use sqp::{SqpOptions, SqpStatus};
pub use verify::{MetricCheck, ScenarioCheck, verify};

/// Why an optimisation could not be posed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OptimiseError {
    /// A design-variable range that is not finite, positive and ordered.
    #[error("{variable}: range {range} is not allowed (bounds must be finite, positive, min <= max)")]
    BadRange {
        /// The variable's name.
        variable: String,
        /// The range as given.
        range: String,
    },
    /// Objective weights that are negative, not finite or all zero.
    #[error("weights {weights}: each must be finite and >= 0, and at least one > 0")]
    BadWeights {
        /// The weights as given.
        weights: String,
    },
    /// A problem parameter that is not finite and positive.
    #[error("{name} = {value}: must be finite and positive")]
    BadParameter {
        /// The parameter, e.g. `speed`.
        name: String,
        /// The value given (SI).
        value: f64,
    },
    /// A design-variable name the optimiser does not know.
    #[error("unknown design variable `{name}`; allowed: {allowed}")]
    UnknownVariable {
        /// The name given.
        name: String,
        /// The names allowed, comma-separated.
        allowed: String,
    },
    /// A known variable that this setup or problem cannot vary.
    #[error("design variable `{name}`: {reason}")]
    UnsupportedVariable {
        /// The variable's name.
        name: String,
        /// Why it cannot be varied here.
        reason: String,
    },
    /// Quarter-car variables that are none, not all on one axle, or more than one spring and one damper.
    #[error("the quarter-car conic problem takes one axle's spring and/or damper; got {names}")]
    MixedAxles {
        /// The variables given.
        names: String,
    },
    /// The road of a scenario cannot be used.
    #[error("road: {reason}")]
    Road {
        /// Why.
        reason: String,
    },
    /// The ride model cannot be built from the setup.
    #[error(transparent)]
    Model(#[from] crate::dynamics::model::ModelError),
    /// Clarabel refused the problem.
    #[error("Clarabel could not be set up: {reason}")]
    Solver {
        /// Clarabel's message.
        reason: String,
    },
}

#[cfg(test)]
mod full_car_tests;
#[cfg(test)]
mod quarter_car_tests;
