//! Per axle: track and roll-centre height, springs (with part number, free
//! length and the pad's design ride height) and bars of the layout,
//! steering, caster, wing, the tyre file's own figures; and the whole-car
//! settings (brake bias, wheelbase, CG height, aero, car, driver and fuel
//! masses).

use crate::setup::{Axle, Setup, Suspension};
use crate::sheet::analyses::Analyses;
use crate::sheet::model::{Cell, Row, RowUnit, Section};
use crate::units::Dimension;

/// The axles section (front, rear).
pub fn axles(setup: &Setup, analyses: &Analyses) -> Section {
    let mut s = Section::new("axles", "Per axle", &["front", "rear"]);
    let axles = [&setup.front, &setup.rear];
    let row = |key: &str, label: &str, unit: RowUnit, f: &dyn Fn(&Axle) -> Cell| {
        Row::new(key, label, unit, axles.iter().map(|a| f(a)).collect())
    };
    let dim = RowUnit::Dimension;
    let decoupled = |a: &Axle, f: &dyn Fn(&crate::setup::DecoupledSuspension) -> f64| match &a.suspension {
        Suspension::Decoupled(d) => Cell::number(f(d)),
        Suspension::Corner(_) => Cell::Absent,
    };
    let corner = |a: &Axle, f: &dyn Fn(&crate::setup::CornerSuspension) -> Option<f64>| match &a.suspension {
        Suspension::Corner(c) => Cell::optional(f(c)),
        Suspension::Decoupled(_) => Cell::Absent,
    };
    s.push(row("track", "track", dim(Dimension::Length), &|a| Cell::number(a.track.si())));
    s.push(row("roll_centre_height", "roll-centre height", dim(Dimension::Length), &|a| {
        Cell::number(a.roll_centre_height.si())
    }));
    s.push(row("design_ride_height", "design ride height (pad)", dim(Dimension::Length), &|a| {
        Cell::optional(a.pad.as_ref().and_then(|p| p.design_ride_height).map(|h| h.si()))
    }));
    s.push(row("layout", "spring layout", RowUnit::Text, &|a| {
        Cell::Text(match a.suspension {
            Suspension::Decoupled(_) => "decoupled heave/roll".into(),
            Suspension::Corner(_) => "corner springs".into(),
        })
    }));
    s.push(row("heave_spring", "heave spring", dim(Dimension::Stiffness), &|a| decoupled(a, &|d| d.heave_spring.si())));
    s.push(row("roll_spring", "roll spring", dim(Dimension::Stiffness), &|a| decoupled(a, &|d| d.roll_spring.si())));
    s.push(row("heave_motion_ratio", "heave motion ratio", dim(Dimension::Ratio), &|a| {
        decoupled(a, &|d| d.heave_motion_ratio.si())
    }));
    s.push(row("roll_motion_ratio", "roll motion ratio", dim(Dimension::Ratio), &|a| {
        decoupled(a, &|d| d.roll_motion_ratio.si())
    }));
    let sheet = |a: &Axle| a.sheet.clone().unwrap_or_default();
    s.push(row("spring_part", "spring part number", RowUnit::Text, &|a| Cell::text(sheet(a).spring_part.as_deref())));
    s.push(row("spring_free_length", "spring free length", dim(Dimension::Length), &|a| {
        Cell::optional(a.pad.as_ref().and_then(|p| p.spring_free_length).map(|l| l.si()))
    }));
    s.push(row("bar_rate", "anti-roll bar rate", dim(Dimension::Stiffness), &|a| {
        corner(a, &|c| c.bar_rate.map(|b| b.si()))
    }));
    s.push(row("bar_motion_ratio", "bar motion ratio", dim(Dimension::Ratio), &|a| {
        corner(a, &|c| c.bar_motion_ratio.map(|b| b.si()))
    }));
    s.push(row("bar_setting", "bar setting", RowUnit::Text, &|a| Cell::text(sheet(a).bar_setting.as_deref())));
    s.push(row("caster", "caster (sheet.caster, as typed)", dim(Dimension::Angle), &|a| {
        Cell::optional(sheet(a).caster.map(|c| c.si()))
    }));
    s.push(row("camber_gain_roll", "camber gain with roll", RowUnit::Fixed("deg/deg"), &|a| {
        Cell::optional(a.alignment.map(|al| al.camber_gain_roll.si()))
    }));
    s.push(row("wing", "wing setting", RowUnit::Text, &|a| Cell::text(sheet(a).wing.as_deref())));
    let steering = setup.steering;
    s.push(Row::new(
        "steering_ratio",
        "steering ratio",
        dim(Dimension::Ratio),
        vec![Cell::optional(steering.map(|st| st.ratio.si())), Cell::Absent],
    ));
    s.push(Row::new(
        "ackermann",
        "Ackermann",
        dim(Dimension::Fraction),
        vec![Cell::optional(steering.map(|st| st.ackermann.si())), Cell::Absent],
    ));
    s.push(row("tyre_file", "tyre file", RowUnit::Text, &|a| Cell::text(a.tyre_file.as_deref())));
    s.push(row("tyre_scaling", "tyre scaling (times the file's)", RowUnit::Text, &|a| {
        Cell::text(a.tyre_scaling_text().as_deref())
    }));
    s.push(row("tyre_rate", "tyre rate (ride)", dim(Dimension::Stiffness), &|a| Cell::number(a.tyre_rate.si())));
    s.push(Row::new(
        "tyre_file_vertical_rate",
        "tyre file vertical stiffness",
        dim(Dimension::Stiffness),
        analyses.tyre_files.iter().map(|t| Cell::optional(t.as_ref().map(|t| t.vertical_stiffness))).collect(),
    ));
    s.push(Row::new(
        "tyre_file_nominal_load",
        "tyre file nominal load",
        dim(Dimension::Force),
        analyses.tyre_files.iter().map(|t| Cell::optional(t.as_ref().map(|t| t.nominal_load))).collect(),
    ));
    s
}

/// Whole-car settings: brake bias, wheelbase, CG heights (the car's, and
/// with driver and fuel from the mass breakdown), aero, masses.
pub fn car_settings(setup: &Setup, analyses: &Analyses) -> Section {
    let mut s = Section::new("car_settings", "Car settings", &["value"]);
    let info = setup.sheet.clone().unwrap_or_default();
    let one =
        |key: &str, label: &str, unit: RowUnit, v: Option<f64>| Row::new(key, label, unit, vec![Cell::optional(v)]);
    let dim = RowUnit::Dimension;
    s.push(one("brake_bias", "brake bias (front)", dim(Dimension::Fraction), info.brake_bias.map(|b| b.si())));
    s.push(one("wheelbase", "wheelbase", dim(Dimension::Length), Some(setup.geometry.wheelbase.si())));
    s.push(one(
        "cg_height",
        "CG height (car, no driver or fuel)",
        dim(Dimension::Length),
        Some(setup.mass.cg_height.si()),
    ));
    let mass = analyses.mass.as_ref();
    s.push(one(
        "cg_height_loaded",
        "CG height with driver and fuel",
        dim(Dimension::Length),
        mass.map(|m| m.cg_height),
    ));
    let aero = setup.aero;
    s.push(one("aero_cla", "aero CLA", RowUnit::Fixed("m^2"), aero.map(|a| a.cla.si())));
    s.push(one(
        "aero_front_balance",
        "aero front balance",
        dim(Dimension::Fraction),
        aero.map(|a| a.front_balance.si()),
    ));
    s.push(one("car_mass", "car mass (no driver)", dim(Dimension::Mass), Some(setup.mass.total.si())));
    s.push(one("driver_mass", "driver mass", dim(Dimension::Mass), setup.driver.as_ref().map(|d| d.mass.si())));
    s.push(one("fuel_mass", "fuel load", dim(Dimension::Mass), setup.fuel.as_ref().map(|f| f.mass.si())));
    s.push(one(
        "fuel_x_from_front_axle",
        "fuel CG behind the front axle",
        dim(Dimension::Length),
        setup.fuel.as_ref().map(|f| f.x_from_front_axle.si()),
    ));
    s.push(one("total_mass", "total mass with driver and fuel", dim(Dimension::Mass), mass.map(|m| m.total)));
    s
}
