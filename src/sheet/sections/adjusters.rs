//! Adjuster positions: every adjuster of `statics::adjusters_of`, its
//! position as a number (SI length, or the bar's position number) and as
//! the engineer reads it (`Adjuster::show`: turns where it has a pitch).

use crate::setup::Setup;
use crate::sheet::model::{Cell, Row, RowUnit, Section};
use crate::statics::{Kind, adjusters_of};
use crate::units::Dimension;

/// The `adjusters` section: columns `position` (SI or bar position) and
/// `setting` (text); a note when the setup has none.
pub fn adjusters(setup: &Setup) -> Section {
    let mut s = Section::new("adjusters", "Adjusters", &["position", "setting"]);
    let all = adjusters_of(setup);
    for adjuster in &all {
        let position = adjuster.position(setup);
        let unit = match adjuster.kind {
            Kind::Bar => RowUnit::Fixed("position"),
            k if k.is_clicks() => RowUnit::Fixed("click"),
            _ => RowUnit::Dimension(Dimension::Length),
        };
        let name = adjuster.to_string();
        let label = name.replacen('_', " ", 1).replace('_', " ");
        s.push(Row::new(name, label, unit, vec![Cell::number(position), Cell::Text(adjuster.show(setup, position))]));
    }
    s.note = Some(if all.is_empty() {
        "the setup has no [front.adjusters] or [rear.adjusters]".into()
    } else {
        format!(
            "perch: {} (+ compresses); pushrod, toe link: length from the hardpoints' (+ lengthens); \
             bar: position 1 softest; clicks: click 0 the click map's first",
            perch_reference(setup)
        )
    });
    s
}

/// What a perch position counts from (`docs/statics.md`, Perch): the
/// spring's preload at full droop on an axle that gives `pad.droop`, else
/// the change from the preload that holds the design position.
fn perch_reference(setup: &Setup) -> String {
    let droop = |a: &crate::setup::Axle| a.pad.as_ref().is_some_and(|p| p.droop.is_some());
    match (droop(&setup.front), droop(&setup.rear)) {
        (true, true) => "spring preload at full droop".into(),
        (false, false) => "change from the preload that holds the design ride height (no pad.droop)".into(),
        (f, _) => {
            let (with, without) = if f { ("front", "rear") } else { ("rear", "front") };
            format!(
                "{with}: spring preload at full droop, {without}: change from the preload that holds the design \
                 ride height (no pad.droop)"
            )
        }
    }
}
