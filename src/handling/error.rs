//! Errors of building a handling model: bad tyre files and setups whose
//! masses cannot be resolved. A steady state that does not converge is not
//! an error: it is a status of its point.

/// Why a handling model could not be built or a request made of it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HandlingError {
    /// The axle's tyre file could not be read or is not a valid `.tir` file.
    #[error("{field} = {path:?}: {reason}")]
    TyreFile {
        /// The setup field naming the file, e.g. `front.tyre_file`.
        field: String,
        /// The path as written.
        path: String,
        /// Why it cannot be used.
        reason: String,
    },
    /// A model that needs a tyre was asked for on an axle without one.
    #[error("{field}: (missing): {reason}")]
    MissingTyre {
        /// The setup field that is missing, e.g. `front.tyre_file`.
        field: String,
        /// What needs it.
        reason: String,
    },
    /// The unsprung mass cannot be resolved (the setup was not validated).
    #[error("mass.unsprung: the unsprung mass cannot be resolved (validate the setup first)")]
    UnresolvedMass,
    /// The hardpoints do not assemble (see `kinematics::resolve`).
    #[error("{0}")]
    Kinematics(String),
    /// An argument outside what the model accepts.
    #[error("{name} = {}: {allowed}", crate::units::short_number(*.value))]
    BadArgument {
        /// The argument, e.g. `speed`.
        name: String,
        /// The value given (SI).
        value: f64,
        /// What is allowed.
        allowed: String,
    },
}

impl From<crate::ride::RideError> for HandlingError {
    fn from(e: crate::ride::RideError) -> Self {
        match e {
            crate::ride::RideError::UnresolvedMass => HandlingError::UnresolvedMass,
            crate::ride::RideError::Kinematics(k) => HandlingError::Kinematics(k.to_string()),
        }
    }
}
