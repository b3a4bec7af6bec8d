//! Rates and frequencies: motion ratios, wheel and ride rates by energy
//! balance for both spring layouts, sprung/unsprung and body heave/pitch/roll
//! frequencies, critical damping and damping ratios, roll stiffness, load
//! transfer split and LLTD, static loads and sag, and spring selection (the
//! thesis's inverse path, eqs. 3.28-3.40 as corrected in `docs/thesis-corrections.md`).
//! See `docs/ride.md` for the definitions.

pub mod axle;
pub mod heave_pitch;
pub mod installation;
pub mod load_transfer;
pub mod mass;
pub mod oscillator;
pub mod quantities;
pub mod rate_curve;
pub mod report;
pub mod selection;

pub use axle::AxleRide;
pub use load_transfer::{AxleTransfer, LoadTransfer};
pub use mass::{MassBreakdown, mass_breakdown};
pub use report::{RideError, RideReport, ride_report};
pub use selection::{SelectionError, SpringSelection, SpringTargets, select_springs};
