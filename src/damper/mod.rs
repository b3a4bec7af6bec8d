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
pub use design::{
    DesignOptions, DesignedCurve, MAX_DESIGN_DAMPING_RATIO, Shaping, check_damping_ratio, design_curve, design_family,
};
pub use dyno::{DynoData, DynoRun, parse_dyno, read_dyno};
pub use fit::{AdjusterClick, ClickFit, FitOutcome, brute_force_clicks, fit_clicks};
pub use readout::{ModeRatios, damping_readouts};
pub use site::{DamperMode, DamperSite, damper_sites, find_site};

/// Why a damper computation could not be done.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DamperError {
    /// A curve parameter outside its allowed range.
    #[error("damper curve: {what} = {}: must be {allowed}", crate::units::short_number(*value))]
    InvalidCurve {
        /// The parameter, e.g. `damping ratio`.
        what: String,
        /// The value given (SI).
        value: f64,
        /// What is allowed.
        allowed: &'static str,
    },
    /// A table of force-velocity points that is not usable.
    #[error("damper table, point {}: {reason}", .index + 1)]
    InvalidTable {
        /// 0-based index of the offending point.
        index: usize,
        /// What is wrong with it.
        reason: String,
    },
    /// The unsprung mass cannot be resolved (the setup was not validated).
    #[error("mass.unsprung: the unsprung mass cannot be resolved (validate the setup first)")]
    UnresolvedMass,
    /// The hardpoints do not assemble.
    #[error("{0}")]
    Kinematics(#[from] crate::kinematics::resolve::KinematicsError),
    /// A dyno file cell that cannot be read.
    #[error("{file}:{line}: column `{column}` = {value:?}: {reason}")]
    DynoParse {
        /// File name as given.
        file: String,
        /// 1-based line.
        line: usize,
        /// The column's header.
        column: String,
        /// The cell as written.
        value: String,
        /// What is wrong and what is allowed.
        reason: String,
    },
    /// A dyno file that cannot be read or holds no usable runs.
    #[error("{file}: {reason}")]
    DynoData {
        /// File name as given.
        file: String,
        /// What is wrong.
        reason: String,
    },
    /// A click map whose runs cannot be interpolated.
    #[error("click map: {reason}")]
    DegenerateMap {
        /// What is wrong with the runs.
        reason: String,
    },
    /// A damper name that is not one of the setup's sites.
    #[error("no damper named `{name}`; this setup has: {available}")]
    NoSuchDamper {
        /// The name asked for.
        name: String,
        /// The names the setup has, comma-separated.
        available: String,
    },
    /// A fit that cannot be posed or that the solver refused.
    #[error("fit: {reason}")]
    InvalidFit {
        /// What is wrong.
        reason: String,
    },
}
