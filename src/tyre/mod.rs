//! Tyres: ADAMS/TNO `.tir` property files and the steady-state Magic
//! Formula (MF 5.2, MF 6.1, MF 6.2) in ISO-W axes.
//!
//! - `tir_file` reads the text format into a [`TirDocument`]; `tir_units`
//!   converts `[UNITS]` ([`TirUnits`]); `model` turns a file into a
//!   [`TyreModel`] (version, coefficients, warnings); [`coefficients`] lists every coefficient with its default.
//! - [`magic_formula`] evaluates forces and moments ([`TyreModel::evaluate`]),
//!   [`limits`] applies the file's input ranges and the low-speed reduction.
//! - [`axes`] converts between ISO-W and SAE; [`curves`] builds the
//!   characteristic curves and friction ellipse a view draws; [`vertical`]
//!   gives the file's vertical stiffness for ride models.
//!
//! The reference is mfeval (use mode 111), see `tests/tyre_reference.rs`
//! and `docs/tyre.md`.

pub mod axes;
pub(crate) mod coefficients;
pub mod curves;
pub(crate) mod error;
pub(crate) mod limits;
pub(crate) mod magic_formula;
pub(crate) mod model;
pub(crate) mod tir_file;
pub(crate) mod tir_units;
pub(crate) mod vertical;

pub use coefficients::Coefficients;
pub use error::TyreError;
pub use limits::{InputLimits, LimitedInputs};
pub use magic_formula::{EvalOptions, TyreInput, TyreOutput};
pub use model::{ABSENT_COEFFICIENTS, DefaultedCoefficient, MfVersion, TirWarning, TyreModel};
pub use tir_file::{TirDocument, TirEntry, TirTableRow, TirValue};
pub use tir_units::{KeyDimension, TirUnits};
pub use vertical::VerticalStiffness;
