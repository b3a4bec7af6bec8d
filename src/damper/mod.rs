//! Dampers: force–velocity curves at the damper, their design from a target
//! damping ratio (thesis eqs. 3.15-3.24), effective damping-ratio readouts,
//! dyno data import, a click map built from the data and the choice of
//! clicks closest to a target curve (bounded least squares on Clarabel).
//! See `docs/damper.md`.
//!
//! - [`curve`]: piecewise bump/rebound and measured table curves, `force(v)`
//!   and `linear_coefficient()`
//! - [`site`]: the dampers of a setup, their installation and critical damping
//! - [`design`]: thesis shaping of the baseline F0 = zeta c_crit v
//! - [`readout`]: effective damping ratios per mode, bump/rebound, LS/HS
//! - [`dyno`], [`click_map`], [`fit`]: dyno CSV, click map, click fit

pub(crate) mod click_map;
pub(crate) mod curve;
pub(crate) mod design;
pub(crate) mod dyno;
pub(crate) mod fit;
pub(crate) mod readout;
pub(crate) mod site;

pub use click_map::ClickMap;
pub use curve::{Branch, DamperCurve, PiecewiseCurve, Slopes, TableCurve};
pub use design::{DesignOptions, DesignedCurve, Shaping, design_curve, design_family};
pub use dyno::{DynoData, DynoRun, parse_dyno, read_dyno};
pub use fit::{AdjusterClick, ClickFit, FitOutcome, brute_force_clicks, fit_clicks};
pub use readout::{ModeRatios, damping_readouts};
pub use site::{DamperMode, DamperSite, damper_sites, find_site};

/// Why a damper computation could not be done.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DamperError {
    #[error("damper curve: {what} = {value}: must be {allowed}")]
    InvalidCurve { what: String, value: f64, allowed: &'static str },
    #[error("damper table, point {}: {reason}", .index + 1)]
    InvalidTable { index: usize, reason: String },
    #[error("mass.unsprung: the unsprung mass cannot be resolved (validate the setup first)")]
    UnresolvedMass,
    #[error("{0}")]
    Kinematics(#[from] crate::kinematics::resolve::KinematicsError),
    #[error("{file}:{line}: column `{column}` = {value:?}: {reason}")]
    DynoParse { file: String, line: usize, column: String, value: String, reason: String },
    #[error("{file}: {reason}")]
    DynoData { file: String, reason: String },
    #[error("click map: {reason}")]
    DegenerateMap { reason: String },
    #[error("no damper named `{name}`; this setup has: {available}")]
    NoSuchDamper { name: String, available: String },
    #[error("fit: {reason}")]
    InvalidFit { reason: String },
}
