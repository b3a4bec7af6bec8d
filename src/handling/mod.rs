//! Steady-state handling: wheel loads and attitude under lateral and
//! longitudinal acceleration (load transfer split by path, roll, pitch,
//! aero, camber, anti-geometry), and the yaw moment diagram over body slip
//! and steer with Magic Formula or linear tyres (thesis section 3.5 and
//! Appendix A, corrected by `docs/thesis-corrections.md`; Milliken & Milliken, "Race
//! Car Vehicle Dynamics", ch. 8). See `docs/handling.md`.
//!
//! - [`car`]: the setup resolved for handling ([`HandlingCar`]);
//! - [`tyres`]: the axles' tyres, side mirroring and sign conventions;
//! - [`wheel_angles`]: steering, Ackermann, toe and camber per wheel;
//! - [`loads`]: wheel loads, transfers by part, roll and pitch;
//! - [`steady_state`]: one steady state of the diagram and its derivatives;
//! - [`ymd`]: the grid, its lines and the values read off it.

pub(crate) mod car;
pub(crate) mod error;
pub(crate) mod loads;
pub(crate) mod steady_state;
pub(crate) mod tyres;
pub(crate) mod wheel_angles;
pub(crate) mod ymd;

pub use car::{AeroSi, AntiSi, AxleAlignment, HandlingCar, PitchCompliance, WHEEL_NAMES, Wheel, tyre_rate_warnings};
pub use error::HandlingError;
pub use loads::{AntiShares, LoadState};
pub use steady_state::{Derivatives, Solver, SolverSettings, StateForces, SteadyState, WheelState, YmdMode};
pub use tyres::{AxleTyre, LoadedTyres, WheelForces, apply_tyre_scaling};
pub use ymd::{
    AtOriginAndTrim, DiagramLine, KeyPoint, Ymd, YmdComparison, YmdPoint, YmdRequest, YmdSummary, compare,
    yaw_moment_diagram,
};
