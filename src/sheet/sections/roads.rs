//! Ride on roads: spectral RMS estimates of the half car on the car's own
//! road (`dynamics::scenario_file::own_scenario`: the setup's `[scenario]`,
//! else ISO 8608 class C at 60 km/h; `dynamics::scenario::spectral_run`).

use super::slug;
use crate::sheet::analyses::RoadResult;
use crate::sheet::model::{Cell, Row, RowUnit, Section};
use crate::units::Dimension;

/// The `ride_roads` section, one column per road (the car's own: one), and
/// whether the road is the setup's `[scenario]` (else the default).
pub fn roads(roads: &[RoadResult], own: bool) -> Section {
    let keys: Vec<String> = roads.iter().map(|r| slug(&r.run.name)).collect();
    let columns: Vec<&str> = keys.iter().map(String::as_str).collect();
    let mut s = Section::new("ride_roads", "Ride on roads (half car, spectral)", &columns);
    let row = |key: &str, label: &str, unit: RowUnit, f: &dyn Fn(&RoadResult) -> Option<f64>| {
        Row::new(key, label, unit, roads.iter().map(|r| Cell::optional(f(r))).collect())
    };
    let dim = RowUnit::Dimension;
    s.push(Row::new("road", "road", RowUnit::Text, roads.iter().map(|r| Cell::Text(r.run.name.clone())).collect()));
    s.push(row("speed", "speed", RowUnit::Dimension(Dimension::Velocity), &|r| Some(r.run.run.speed)));
    s.push(row("body_accel_rms", "body acceleration RMS", RowUnit::Fixed("m/s^2"), &|r| {
        Some(r.metrics.body_accel_rms)
    }));
    s.push(row("body_accel_weighted_rms", "body acceleration RMS, Wk", RowUnit::Fixed("m/s^2"), &|r| {
        Some(r.metrics.body_accel_weighted_rms)
    }));
    s.push(row("pitch_accel_rms", "pitch acceleration RMS", RowUnit::Fixed("rad/s^2"), &|r| {
        Some(r.metrics.pitch_accel_rms)
    }));
    for corner in ["front", "rear"] {
        let find = move |r: &RoadResult| r.metrics.corners.iter().find(|c| c.name == corner).cloned();
        s.push(row(&format!("travel_rms_{corner}"), &format!("{corner} travel RMS"), dim(Dimension::Length), &|r| {
            find(r).map(|c| c.travel_rms)
        }));
        s.push(row(
            &format!("tyre_load_rms_ratio_{corner}"),
            &format!("{corner} dynamic tyre load RMS / static"),
            dim(Dimension::Ratio),
            &|r| find(r).map(|c| c.tyre_load_rms_ratio),
        ));
    }
    let whose = if own { "the setup's [scenario]" } else { "no [scenario] in the setup: ISO 8608 class C at 60 km/h" };
    s.note = Some(format!("the car's own road ({whose}); Wk: ISO 2631-1 weighting"));
    s
}
