//! The notes box: the setup's `sheet.notes`, printed as a box to read (or,
//! when empty, to write in by hand).

use crate::setup::Setup;
use crate::sheet::model::{Cell, Row, RowUnit, Section};

/// The `notes` section (one text row, printed as a box).
pub fn notes(setup: &Setup) -> Section {
    let mut s = Section::new("notes", "Notes", &["value"]);
    let text = setup.sheet.as_ref().and_then(|s| s.notes.as_deref());
    s.push(Row::new("notes", "notes", RowUnit::Text, vec![Cell::text(text)]));
    s.boxed = true;
    s
}
