//! Vehicle–bridge interaction (thesis chapter 2): a vehicle crossing a
//! simply supported Euler–Bernoulli bridge over an ISO 8608 road.
//!
//! - [`beam`]: Hermite cubic elements, consistent mass, simple supports.
//! - [`rayleigh`]: Rayleigh damping from two modes' damping ratios.
//! - [`modal`]: the beam's modes and the exact frequencies.
//! - [`vehicles`]: moving force, sprung mass, the Table 2.3 one- and
//!   two-wheel vehicles, and the half car of any setup.
//! - [`coupled`]: contact points, Hermite interpolation of the deck under
//!   each wheel, and the monolithic coupled Newmark solution.
//! - [`outputs`]: DAF, maxima, RMS, comparisons and sweeps.
//! - [`config`]: the TOML run description (`setups/vbi_table_2_3.toml`).
//!
//! See `docs/bridge.md`. Depends on `dynamics` (ride models) and `road`;
//! nothing depends on it but the CLI and TUI.

pub(crate) mod beam;
pub(crate) mod config;
pub(crate) mod coupled;
pub(crate) mod modal;
pub(crate) mod outputs;
pub(crate) mod rayleigh;
pub(crate) mod road_path;
pub(crate) mod structure;
pub(crate) mod vehicles;

pub use beam::{Beam, BeamMatrices, PointShape};
pub use config::{
    BridgeConfig, ForceConfig, LoadedConfig, OneWheelConfig, RoadConfig, RunConfig, Scenario, SetupVehicleConfig,
    SprungMassConfig, TwoWheelConfig, VbiConfig, VehiclesConfig, load_config, parse_config,
};
pub use coupled::{Crossing, CrossingHistory, simulate};
pub use outputs::{RunComparison, SpeedPoint, VbiRun, VbiSummary, compare, run, speed_sweep};
pub use rayleigh::Rayleigh;
pub use road_path::RoadPath;
pub use structure::{Bridge, BridgeDamping};
pub use vehicles::{OneWheel, TwoWheel, Vehicle, VehicleKind};

/// What went wrong in `bridge`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BridgeError {
    /// A parameter outside its allowed range.
    #[error("{name} = {}: {allowed}", crate::units::short_number(*.value))]
    InvalidParameter {
        /// Parameter name as in the config file (dotted path).
        name: &'static str,
        /// The value given (SI).
        value: f64,
        /// What is allowed.
        allowed: String,
    },
    /// A matrix that must be invertible is not.
    #[error("{what} is singular")]
    Singular {
        /// Which matrix.
        what: &'static str,
    },
    /// The road could not be generated.
    #[error("road: {0}")]
    Road(#[from] crate::road::RoadError),
    /// The setup's ride model could not be built.
    #[error("vehicle from setup: {0}")]
    Model(#[from] crate::dynamics::model::ModelError),
    /// A config file that cannot be read.
    #[error("{file}: cannot read the file: {reason}")]
    ConfigRead {
        /// File name as given.
        file: String,
        /// The operating system's reason.
        reason: String,
    },
    /// A bad field of a config file (or the flag that set it).
    #[error("{file}:{line}: {field} = {value}: {reason}")]
    ConfigField {
        /// File name as given.
        file: String,
        /// 1-based line.
        line: usize,
        /// Dotted path of the field.
        field: String,
        /// The value as written.
        value: String,
        /// What is wrong and what is allowed.
        reason: String,
    },
    /// A bad value given by a command-line flag that overrides the config.
    #[error("{flag} {value}: {reason}")]
    Flag {
        /// The flag, e.g. `--bridge-length`.
        flag: String,
        /// The value (SI).
        value: String,
        /// What is allowed.
        reason: String,
    },
    /// The setup file of a `setup` vehicle could not be used.
    #[error("vehicle setup: {0}")]
    Setup(String),
}
