//! Per corner (FL FR RL RR): tyre compound and set, cold and hot pressures, alignment, ride height,
//! corner weight, spring, preload and bump stop. Left and right of an axle
//! share the axle's fields unless the setup gives `[left, right]`.

use crate::setup::{Axle, PerSide, Setup, Suspension};
use crate::sheet::model::{Cell, Row, RowUnit, Section};
use crate::units::{Dim, Dimension};

/// The four corners in column order: (axle, left side).
fn four(setup: &Setup) -> [(&Axle, bool); 4] {
    [(&setup.front, true), (&setup.front, false), (&setup.rear, true), (&setup.rear, false)]
}

fn side<D: Dim>(sides: Option<PerSide<D>>, left: bool) -> Cell {
    Cell::optional(sides.map(|s| if left { s.left.si() } else { s.right.si() }))
}

/// The corners section.
pub fn corners(setup: &Setup) -> Section {
    let mut s = Section::new("corners", "Per corner", &["fl", "fr", "rl", "rr"]);
    let c = four(setup);
    let row = |key: &str, label: &str, unit: RowUnit, f: &dyn Fn(&Axle, bool) -> Cell| {
        Row::new(key, label, unit, c.iter().map(|(a, left)| f(a, *left)).collect())
    };
    let dim = RowUnit::Dimension;
    let sheet = |a: &Axle| a.sheet.clone().unwrap_or_default();
    s.push(row("tyre_compound", "tyre compound", RowUnit::Text, &|a, _| Cell::text(sheet(a).tyre_compound.as_deref())));
    s.push(row("tyre_set", "tyre set", RowUnit::Text, &|a, _| Cell::text(sheet(a).tyre_set.as_deref())));
    s.push(row("cold_pressure", "cold pressure", dim(Dimension::Pressure), &|a, l| side(sheet(a).cold_pressure, l)));
    s.push(row("hot_pressure", "hot pressure", dim(Dimension::Pressure), &|a, l| side(sheet(a).hot_pressure, l)));
    s.push(row("static_camber", "static camber", dim(Dimension::Angle), &|a, _| {
        Cell::optional(a.alignment.map(|al| al.static_camber.si()))
    }));
    s.push(row("toe", "toe (+ in)", dim(Dimension::Angle), &|a, _| Cell::optional(a.alignment.map(|al| al.toe.si()))));
    s.push(row("ride_height", "ride height", dim(Dimension::Length), &|a, l| side(sheet(a).ride_height, l)));
    s.push(row("corner_weight", "corner weight", dim(Dimension::Mass), &|a, l| side(sheet(a).corner_weight, l)));
    s.push(row("spring", "spring rate", dim(Dimension::Stiffness), &|a, _| match &a.suspension {
        Suspension::Corner(c) => Cell::number(c.spring.si()),
        Suspension::Decoupled(_) => Cell::Absent,
    }));
    s.push(row("spring_motion_ratio", "spring motion ratio", dim(Dimension::Ratio), &|a, _| match &a.suspension {
        Suspension::Corner(c) => Cell::number(c.motion_ratio.si()),
        Suspension::Decoupled(_) => Cell::Absent,
    }));
    // A corner spring's perch is its preload when the axle gives the droop
    // the preload is measured at (the sheet's spring_preload must then
    // agree: setup validation). Without a droop the perch counts from the
    // preload that holds the design position, and a decoupled perch is the
    // heave spring's: neither is a corner spring's preload, so the row
    // keeps what the sheet typed and the adjusters section has the perch.
    s.push(row("spring_preload", "spring preload (perch)", dim(Dimension::Length), &|a, l| {
        let has_droop = a.pad.as_ref().is_some_and(|p| p.droop.is_some());
        let perch = a.adjusters.as_ref().and_then(|x| x.perch.as_ref()).map(|p| p.position);
        let preload = match &a.suspension {
            Suspension::Corner(_) if has_droop => perch,
            _ => None,
        };
        side(preload.or(sheet(a).spring_preload), l)
    }));
    s.push(row("bump_stop_gap", "bump stop gap", dim(Dimension::Length), &|a, _| {
        Cell::optional(a.bump_stop.as_ref().map(|b| b.gap.si()))
    }));
    s.push(row("bump_stop_rate", "bump stop rate (wheel)", dim(Dimension::Stiffness), &|a, _| {
        Cell::optional(a.bump_stop.as_ref().map(|b| b.rate.si()))
    }));
    s
}
