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

pub(crate) mod analyses;
pub(crate) mod compare;
pub(crate) mod export;
pub(crate) mod html;
pub(crate) mod md;
pub(crate) mod model;
pub(crate) mod plots;
pub(crate) mod sections;

pub use analyses::{Analyses, Caster, Handling, RoadResult, Transmissibility, TyreFigures, analyse};
pub use compare::{ComparedRow, Comparison, FlatComparedRow, compare};
pub use export::{SheetFormat, render, write_output};
pub use html::render as render_html;
pub use md::render as render_markdown;
pub use model::{Cell, FlatRow, Plot, Row, RowUnit, Section, Sheet};
pub use plots::pareto_front as pareto_front_svg;

use crate::kinematics::Resolved;
use crate::setup::SetupOrigin;

/// Why a sheet could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SheetError {
    /// The ride report failed.
    #[error(transparent)]
    Ride(#[from] crate::ride::RideError),
    /// A damper site or readout failed.
    #[error(transparent)]
    Damper(#[from] crate::damper::DamperError),
    /// A spectral road run failed.
    #[error(transparent)]
    Run(#[from] crate::dynamics::scenario::RunError),
    /// The handling model failed.
    #[error(transparent)]
    Handling(#[from] crate::handling::HandlingError),
    /// The hardpoints do not assemble.
    #[error(transparent)]
    Kinematics(#[from] crate::kinematics::resolve::KinematicsError),
    /// A plot could not be drawn, or shipped data did not parse.
    #[error("{0}")]
    Internal(String),
    /// The output file exists and replacing it was not asked for.
    #[error("{path}: the file exists; give --force to replace it")]
    Exists {
        /// The output path as given.
        path: String,
    },
    /// The output file could not be written.
    #[error("{path}: cannot write the sheet: {reason}")]
    Write {
        /// The output path as given.
        path: String,
        /// The operating system's reason.
        reason: String,
    },
}

/// The sheet of a validated `setup` read from `origin`; `source` names the
/// file on the sheet.
///
/// The sheet prints the values the analyses use: with hardpoints, the
/// kinematic motion ratios, roll centres and camber gains of the resolved
/// setup.
pub fn build_sheet(setup: &Resolved, origin: &SetupOrigin, source: &str) -> Result<Sheet, SheetError> {
    let analyses = analyse(setup, origin)?;
    Ok(Sheet {
        car: setup.car.name.clone(),
        source: source.to_string(),
        sections: sections::sections(setup, source, &analyses),
        plots: plots::plots(&analyses)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::{EMBEDDED_DEFAULT, parse_setup};

    /// With hardpoints the sheet prints the motion ratio the analyses use
    /// (the linkage's 0.5), not a typed value that disagrees (0.6).
    #[test]
    fn sheet_prints_the_kinematic_motion_ratio() {
        let text = EMBEDDED_DEFAULT.replace("heave_motion_ratio = 0.5", "heave_motion_ratio = 0.6");
        assert_ne!(text, EMBEDDED_DEFAULT);
        let setup = parse_setup(&text, "t").unwrap();
        let sheet = build_sheet(&crate::kinematics::resolve(&setup).unwrap(), &SetupOrigin::Embedded, "t").unwrap();
        let row = sheet
            .flat_rows()
            .into_iter()
            .find(|r| r.section == "axles.front" && r.name == "heave_motion_ratio")
            .unwrap();
        let value = row.value.and_then(|v| v.as_f64()).unwrap();
        assert!((value - 0.5).abs() < 1e-9, "{value}");
    }
}
