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

pub mod car;
pub mod error;
pub mod loads;
pub mod steady_state;
pub mod tyres;
pub mod wheel_angles;
pub mod ymd;

pub use car::{HandlingCar, WHEEL_NAMES, tyre_rate_warnings};
pub use error::HandlingError;
pub use loads::{AntiShares, LoadState};
pub use steady_state::{Derivatives, Solver, SolverSettings, SteadyState, YmdMode};
pub use tyres::{AxleTyre, LoadedTyres, WheelForces};
pub use ymd::{
    DiagramLine, KeyPoint, Ymd, YmdComparison, YmdPoint, YmdRequest, YmdSummary, compare, yaw_moment_diagram,
};
