//! Ride dynamics: linear quarter, half and full car models assembled from a
//! setup, modal analysis, frequency response and transmissibility, spectral
//! and Lyapunov RMS on random roads, and Newmark time integration with
//! nonlinear tyres and bump stops. See `docs/dynamics.md`.

pub mod damped_modes;
pub(crate) mod frequency_solver;
pub mod frf;
pub mod lyapunov;
pub mod metrics;
pub mod modal;
pub(crate) mod mode_blocks;
pub(crate) mod mode_names;
pub mod model;
pub mod newmark;
pub(crate) mod piecewise_linear;
pub mod road_input;
pub mod scenario;
pub mod scenario_file;
pub mod spectral;
pub mod spectral_grid;
pub mod time_domain;
pub mod wk;

pub use model::{ModelKind, RideModel, build_model};
