//! The sheet's sections, one builder per analysis or group of setup
//! fields, in print order. Each builder reads the setup and the computed
//! [`Analyses`] and returns its sections; none computes physics itself.
//!
//! Adding an analysis to the sheet: compute it in `analyses.rs` (calling
//! its module), write a builder here and list it in [`sections`]. The
//! optimiser (issue 9: targets met, objective) and kinematics from
//! hardpoints (issue 11: camber/toe curves, roll centre migration) go in
//! as `optimise.rs` and `kinematics.rs` beside these.

mod adjusters;
mod axles;
mod corners;
mod dampers;
mod handling;
mod header;
mod notes;
mod pad;
mod ride;
mod roads;

use super::analyses::Analyses;
use super::model::Section;
use crate::setup::Setup;

/// Every section of the sheet of `setup` (read from `source`), in print order.
pub fn sections(setup: &Setup, source: &str, analyses: &Analyses) -> Vec<Section> {
    let mut out = vec![header::header(setup, source)];
    out.push(corners::corners(setup));
    out.extend(pad::pad(setup, analyses));
    out.push(pad::alignment(analyses));
    out.push(adjusters::adjusters(setup));
    out.push(axles::axles(setup, analyses));
    out.push(axles::car_settings(setup, analyses));
    out.extend(ride::ride(setup, &analyses.ride));
    out.extend(dampers::dampers(setup, analyses));
    out.push(roads::roads(&analyses.roads, setup.scenario.is_some()));
    out.push(handling::handling(&analyses.handling));
    out.push(notes::notes(setup));
    out
}

/// snake_case key of a free-text name: `"Table 3.2 A"` -> `table_3_2_a`.
pub(crate) fn slug(name: &str) -> String {
    let mut out = String::new();
    for c in name.chars() {
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_lowercase());
        } else if !out.ends_with('_') && !out.is_empty() {
            out.push('_');
        }
    }
    out.trim_end_matches('_').to_string()
}

#[cfg(test)]
mod tests {
    #[test]
    fn slugs() {
        assert_eq!(super::slug("Table 3.2 A"), "table_3_2_a");
        assert_eq!(super::slug("  x--y "), "x_y");
    }
}
