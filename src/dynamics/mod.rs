//! Ride dynamics: linear quarter, half and full car models assembled from a
//! setup, modal analysis, frequency response and transmissibility, spectral
//! and Lyapunov RMS on random roads, and Newmark time integration with
//! nonlinear tyres and bump stops. See `docs/dynamics.md`.

pub(crate) mod damped_modes;
pub(crate) mod frequency_solver;
pub(crate) mod frf;
pub(crate) mod lyapunov;
pub(crate) mod metrics;
pub(crate) mod modal;
pub(crate) mod mode_blocks;
pub(crate) mod mode_names;
pub(crate) mod model;
pub(crate) mod newmark;
pub(crate) mod piecewise_linear;
pub(crate) mod road_input;
pub(crate) mod run_metrics;
pub(crate) mod scenario;
pub(crate) mod scenario_file;
pub(crate) mod spectral;
pub(crate) mod spectral_grid;
pub(crate) mod time_domain;
pub(crate) mod wk;

pub use damped_modes::{DampedMode, ShapeEntry, damped_modes};
pub use frf::{Output, displacement_response, output_response};
pub use lyapunov::{WhiteNoiseResponse, road_velocity_psd, white_noise_response};
pub use metrics::{CornerMetrics, RideMetrics};
pub use modal::{Mode, modes};
pub use model::{Corner, ModelDamper, ModelError, ModelKind, RideModel, Track, build_model};
pub use road_input::ProfileRoad;
pub use run_metrics::MetricsObserver;
pub use scenario::{GridMemo, RoadRun, RunError, RunGrid, SPECTRAL_POINTS, road_profile, spectral_run, time_run};
pub use scenario_file::{NamedRun, ScenarioError, default_run, own_scenario, parse_scenario};
pub use spectral::{SpectralOptions, TwoTrackSpectrum};
pub use spectral_grid::SpectralGrid;
pub use time_domain::{
    RoadInputs, RunSummary, SimulationError, Step, StepObserver, TimeHistory, TimeOptions, metrics, simulate,
    simulate_newton, simulate_observed,
};
