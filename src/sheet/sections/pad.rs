//! The car on the setup pad (`statics::Pad`): per corner ride height and
//! corner weight as the statics computes them and as the sheet measured
//! them, with the difference, spring force and length and wheel travel;
//! for the car, weight, cross weight (computed and measured), front
//! weight and rake. When the statics finds no equilibrium the computed
//! cells are dashes and the note says why; the measured values still print.

use crate::setup::sheet_info::cross_weight;
use crate::setup::{Axle, Setup};
use crate::sheet::analyses::Analyses;
use crate::sheet::model::{Cell, Row, RowUnit, Section};
use crate::statics::{CornerStatic, Equilibrium};
use crate::units::{Dimension, STANDARD_GRAVITY as G};

/// Corners in column order: (axle, left side).
fn four(setup: &Setup) -> [(&Axle, bool); 4] {
    [(&setup.front, true), (&setup.front, false), (&setup.rear, true), (&setup.rear, false)]
}

/// The measured ride height [m] and corner weight [kg] of a corner, from
/// the setup's `[front.sheet]` as written.
fn measured(axle: &Axle, left: bool) -> (Option<f64>, Option<f64>) {
    let pick = |l: f64, r: f64| if left { l } else { r };
    let sheet = axle.sheet.as_ref();
    (
        sheet.and_then(|s| s.ride_height).map(|h| pick(h.left.si(), h.right.si())),
        sheet.and_then(|s| s.corner_weight).map(|w| pick(w.left.si(), w.right.si())),
    )
}

fn difference(a: Option<f64>, b: Option<f64>) -> Cell {
    Cell::optional(a.zip(b).map(|(a, b)| a - b))
}

/// The `pad` (fl fr rl rr) and `pad_car` (one value) sections.
pub fn pad(setup: &Setup, a: &Analyses) -> Vec<Section> {
    let eq: Option<&Equilibrium> = a.pad.as_ref().ok();
    let corners: [Option<&CornerStatic>; 4] = match eq {
        Some(e) => e.corners.all().map(Some),
        None => [None; 4],
    };
    let measured: Vec<(Option<f64>, Option<f64>)> =
        four(setup).iter().map(|&(axle, left)| measured(axle, left)).collect();
    let dim = RowUnit::Dimension;
    let mut s = Section::new("pad", "On the setup pad, per corner", &["fl", "fr", "rl", "rr"]);
    let computed = |key: &str, label: &str, unit: RowUnit, f: &dyn Fn(&CornerStatic) -> Option<f64>| {
        Row::new(key, label, unit, corners.iter().map(|c| Cell::optional(c.and_then(f))).collect())
    };
    let height = |c: &CornerStatic| c.ride_height;
    let weight = |c: &CornerStatic| Some(c.load / G);
    s.push(computed("ride_height", "ride height (statics)", dim(Dimension::Length), &height));
    s.push(Row::new(
        "ride_height_measured",
        "ride height (measured)",
        dim(Dimension::Length),
        measured.iter().map(|m| Cell::optional(m.0)).collect(),
    ));
    s.push(Row::new(
        "ride_height_difference",
        "ride height, statics - measured",
        dim(Dimension::Length),
        corners.iter().zip(&measured).map(|(c, m)| difference(c.and_then(height), m.0)).collect(),
    ));
    s.push(computed("corner_weight", "corner weight (statics)", dim(Dimension::Mass), &weight));
    s.push(Row::new(
        "corner_weight_measured",
        "corner weight (measured)",
        dim(Dimension::Mass),
        measured.iter().map(|m| Cell::optional(m.1)).collect(),
    ));
    s.push(Row::new(
        "corner_weight_difference",
        "corner weight, statics - measured",
        dim(Dimension::Mass),
        corners.iter().zip(&measured).map(|(c, m)| difference(c.and_then(weight), m.1)).collect(),
    ));
    s.push(computed("spring_force", "spring force", dim(Dimension::Force), &|c| Some(c.spring_force)));
    s.push(computed("spring_length", "spring length", dim(Dimension::Length), &|c| c.spring_length));
    s.push(computed("travel", "wheel travel from design (+ bump)", dim(Dimension::Length), &|c| Some(c.travel)));
    s.note = Some(match &a.pad {
        Ok(_) => "statics: the car's equilibrium on a flat pad (springs, bars, bump stops, tyres, warp); \
                  measured: the sheet's ride_height and corner_weight; decoupled axles: the heave spring"
            .into(),
        Err(why) => format!("no static equilibrium: {why}"),
    });

    let mut car = Section::new("pad_car", "On the setup pad, whole car", &["value"]);
    let one =
        |key: &str, label: &str, unit: RowUnit, v: Option<f64>| Row::new(key, label, unit, vec![Cell::optional(v)]);
    let weights = (
        setup.front.sheet.as_ref().and_then(|s| s.corner_weight),
        setup.rear.sheet.as_ref().and_then(|s| s.corner_weight),
    );
    let cross_measured = match weights {
        (Some(f), Some(r)) => Some(cross_weight(&f, &r)),
        _ => None,
    };
    let fraction = dim(Dimension::Fraction);
    car.push(one("weight", "car weight on the pad", dim(Dimension::Mass), eq.map(|e| e.total_load / G)));
    car.push(one("cross_weight", "cross weight (FR + RL), statics", fraction, eq.map(|e| e.cross_weight)));
    car.push(one("cross_weight_measured", "cross weight (FR + RL), measured", fraction, cross_measured));
    car.push(Row::new(
        "cross_weight_difference",
        "cross weight, statics - measured",
        fraction,
        vec![difference(eq.map(|e| e.cross_weight), cross_measured)],
    ));
    car.push(one("front_weight", "front weight (FL + FR), statics", fraction, eq.map(|e| e.front_weight)));
    car.push(one("rake", "rake (nose down +), statics", dim(Dimension::Angle), eq.and_then(|e| e.rake)));
    car.note = Some(match &a.pad {
        Ok(_) => "cross weight = (FR + RL) / total; rake = atan((rear - front ride height) / wheelbase)".into(),
        Err(why) => format!("no static equilibrium: {why}"),
    });
    vec![s, car]
}

/// The `alignment` section (fl fr rl rr): camber and toe at the pad
/// equilibrium, caster of the axle.
pub fn alignment(a: &Analyses) -> Section {
    let mut s = Section::new("alignment", "Alignment on the pad", &["fl", "fr", "rl", "rr"]);
    let corners: [Option<&CornerStatic>; 4] = match &a.pad {
        Ok(e) => e.corners.all().map(Some),
        Err(_) => [None; 4],
    };
    let angle = RowUnit::Dimension(Dimension::Angle);
    let computed = |key: &str, label: &str, f: &dyn Fn(&CornerStatic) -> f64| {
        Row::new(key, label, angle, corners.iter().map(|c| Cell::optional(c.map(f))).collect())
    };
    s.push(computed("camber", "camber (- top in)", &|c| c.camber));
    s.push(computed("toe", "toe (+ in)", &|c| c.toe));
    let caster = [0, 0, 1, 1].map(|axle| Cell::optional(a.caster[axle].angle()));
    s.push(Row::new("caster", "caster", angle, caster.to_vec()));
    let source = |axle: usize| match a.caster[axle] {
        crate::sheet::analyses::Caster::Kinematics(_) => "hardpoints",
        crate::sheet::analyses::Caster::Sheet(_) => "sheet.caster",
        crate::sheet::analyses::Caster::Absent => "not given",
    };
    let statics = match &a.pad {
        Ok(_) => "camber and toe at the pad equilibrium".to_string(),
        Err(why) => format!("camber and toe: no static equilibrium: {why}"),
    };
    s.note = Some(format!("{statics}; caster at the design position (front: {}, rear: {})", source(0), source(1)));
    s
}
