//! Setup sheets: the sheet an engineer prints for every run and keeps with
//! the car, generated from the setup and its analyses so that no derived
//! number is copied by hand.
//!
//! - [`model`]: the content, sections of rows `section,name,value,unit`
//! - [`analyses`]: each analysis computed once by its own module
//! - [`sections`]: one builder per analysis or group of setup fields
//! - [`plots`]: damper curves, transmissibility and the YMD as SVG (plotters)
//! - [`md`], [`html`]: the printed forms
//! - [`export`]: the four formats as bytes (CSV and JSON from
//!   [`model::Sheet::flat_rows`] through `text_output`) and the atomic write,
//!   shared by `setupbench sheet` and the TUI's `e`
//! - [`compare`]: two sheets side by side with their deltas
//!
//! See `docs/sheet.md`.

pub mod analyses;
pub mod compare;
pub mod export;
pub mod html;
pub mod md;
pub mod model;
pub mod plots;
pub mod sections;

pub use analyses::{Analyses, analyse};
pub use compare::{Comparison, compare};
pub use model::{Cell, FlatRow, Plot, Row, RowUnit, Section, Sheet};

use crate::setup::Setup;
use crate::setup::SetupOrigin;

/// Why a sheet could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SheetError {
    #[error(transparent)]
    Ride(#[from] crate::ride::RideError),
    #[error(transparent)]
    Damper(#[from] crate::damper::DamperError),
    #[error(transparent)]
    Run(#[from] crate::dynamics::scenario::RunError),
    #[error(transparent)]
    Handling(#[from] crate::handling::HandlingError),
    /// A plot could not be drawn, or shipped data did not parse.
    #[error("{0}")]
    Internal(String),
    /// The output file exists and replacing it was not asked for.
    #[error("{path}: the file exists; give --force to replace it")]
    Exists { path: String },
    /// The output file could not be written.
    #[error("{path}: cannot write the sheet: {reason}")]
    Write { path: String, reason: String },
}

/// The sheet of a validated `setup` read from `origin`; `source` names the
/// file on the sheet.
pub fn build_sheet(setup: &Setup, origin: &SetupOrigin, source: &str) -> Result<Sheet, SheetError> {
    let analyses = analyse(setup, origin)?;
    Ok(Sheet {
        car: setup.car.name.clone(),
        source: source.to_string(),
        sections: sections::sections(setup, source, &analyses),
        plots: plots::plots(&analyses)?,
    })
}
