//! Rates and frequencies: motion ratios, wheel and ride rates by energy
//! balance for both spring layouts, sprung/unsprung and body heave/pitch/roll
//! frequencies, critical damping and damping ratios, roll stiffness, load
//! transfer split and LLTD, static loads and sag, and spring selection (the
//! thesis's inverse path, eqs. 3.28-3.40 as corrected in `docs/thesis-corrections.md`).
//! See `docs/ride.md` for the definitions.

pub(crate) mod axle;
pub(crate) mod heave_pitch;
pub(crate) mod installation;
pub(crate) mod load_transfer;
pub(crate) mod mass;
pub(crate) mod oscillator;
pub(crate) mod quantities;
pub(crate) mod rate_curve;
pub(crate) mod report;
pub(crate) mod selection;

pub use axle::AxleRide;
pub use installation::{heave_element, roll_element};
pub use load_transfer::{AxleTransfer, LoadTransfer};
pub use mass::{MassBreakdown, mass_breakdown};
pub use oscillator::{critical_damping, natural_frequency, series};
pub use quantities::{
    AxleQuantity, BandStatus, CarQuantity, axle_quantities, car_quantities, display_value, label_with_unit,
};
pub use rate_curve::{WheelRatePoint, wheel_rates_along};
pub use report::{MassSummary, RideError, RideReport, ride_report};
pub use selection::{SelectedRate, SelectionError, SpringSelection, SpringTargets, select_springs};
