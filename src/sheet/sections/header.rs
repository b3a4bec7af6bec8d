//! Header: which car, where, when, who (the `[car]` and `[sheet]` fields).

use crate::setup::Setup;
use crate::sheet::model::{Cell, Row, RowUnit, Section};
use crate::units::Dimension;

/// The header section (one column).
pub fn header(setup: &Setup, source: &str) -> Section {
    let mut s = Section::new("header", "Car and session", &["value"]);
    let info = setup.sheet.clone().unwrap_or_default();
    let text =
        |key: &str, label: &str, value: Option<&str>| Row::new(key, label, RowUnit::Text, vec![Cell::text(value)]);
    s.push(text("car", "car", Some(&setup.car.name)));
    s.push(text("description", "description", setup.car.description.as_deref()));
    s.push(text("setup_file", "setup file", Some(source)));
    s.push(text("event", "event", info.event.as_deref()));
    s.push(text("session", "session", info.session.as_deref()));
    s.push(text("run", "run", info.run.as_deref()));
    s.push(text("date", "date", info.date.as_deref()));
    s.push(text("driver", "driver", info.driver.as_deref()));
    s.push(text("engineer", "engineer", info.engineer.as_deref()));
    s.push(text("track", "track", info.track.as_deref()));
    s.push(text("weather", "weather", info.weather.as_deref()));
    s.push(Row::new(
        "track_temperature",
        "track temperature",
        RowUnit::Dimension(Dimension::Temperature),
        vec![Cell::optional(info.track_temperature.map(|t| t.si()))],
    ));
    s
}
