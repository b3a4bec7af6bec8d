//! Plausibility: values that pass [`super::validate`] (they are physically
//! possible) but lie outside what any car has, such as a spring rate of
//! 20 N/m, a CG height of 0.28 mm or a damper of 5 N s/m. Most are a unit
//! slip (`"0.28 mm"` for `"0.28 m"`). Each is a warning naming the field,
//! the value and the plausible range; `check --strict` turns them into
//! exit 2.
//!
//! The ranges are deliberately wide: from a light Formula Student car
//! (about 200 kg, springs of 15-35 N/mm, dampers of a few hundred N s/m) to
//! a heavy road car or a truck-like vehicle (a few tonnes, tyres of up to
//! about 1000 N/mm, dampers of tens of kN s/m). A value outside them is
//! possible only for something that is not a car.

use super::model::Setup;
use crate::units::{Dimension, format_display, parse_display};

/// A plausible range of the fields whose dotted path ends with `suffix`
/// (a whole key or keys: `track` matches `front.track`).
struct Rule {
    suffix: &'static str,
    dimension: Dimension,
    /// Lowest plausible value [SI].
    low: f64,
    /// Highest plausible value [SI].
    high: f64,
}

const fn rule(suffix: &'static str, dimension: Dimension, low: f64, high: f64) -> Rule {
    Rule { suffix, dimension, low, high }
}

const DEG: f64 = std::f64::consts::PI / 180.0;
/// Spring rates at the element or the wheel: 1 to 1000 N/mm [N/m].
const SPRING: (f64, f64) = (1e3, 1e6);
/// Damping coefficients: 20 N s/m to 100 kN s/m.
const DAMPER: (f64, f64) = (20.0, 1e5);

const RULES: &[Rule] = &[
    rule("mass.total", Dimension::Mass, 50.0, 5000.0),
    rule("unsprung.total", Dimension::Mass, 4.0, 1000.0),
    rule("unsprung.front", Dimension::Mass, 2.0, 500.0),
    rule("unsprung.rear", Dimension::Mass, 2.0, 500.0),
    rule("driver.mass", Dimension::Mass, 20.0, 200.0),
    // A race car's tank to a truck's; 0 kg is a dry car.
    rule("fuel.mass", Dimension::Mass, 0.0, 500.0),
    rule("cg_height", Dimension::Length, 0.1, 1.5),
    rule("pitch_inertia", Dimension::Inertia, 1.0, 3e4),
    rule("roll_inertia", Dimension::Inertia, 1.0, 3e4),
    rule("yaw_inertia", Dimension::Inertia, 1.0, 3e4),
    rule("geometry.wheelbase", Dimension::Length, 1.0, 5.0),
    rule("track", Dimension::Length, 0.8, 2.5),
    rule("roll_centre_height", Dimension::Length, -0.3, 0.6),
    rule("unsprung_cg_height", Dimension::Length, 0.1, 0.6),
    rule("tyre_rate", Dimension::Stiffness, 3e4, 2e6),
    rule("heave_spring", Dimension::Stiffness, SPRING.0, SPRING.1),
    rule("roll_spring", Dimension::Stiffness, SPRING.0, SPRING.1),
    rule("corner.spring", Dimension::Stiffness, SPRING.0, SPRING.1),
    rule("bar_rate", Dimension::Stiffness, SPRING.0, SPRING.1),
    rule("bump_stop.rate", Dimension::Stiffness, SPRING.0, 1e7),
    rule("bump_stop.gap", Dimension::Length, 0.0, 0.2),
    rule("heave_damper", Dimension::Damping, DAMPER.0, DAMPER.1),
    rule("roll_damper", Dimension::Damping, DAMPER.0, DAMPER.1),
    rule("corner.damper", Dimension::Damping, DAMPER.0, DAMPER.1),
    rule("ls_bump", Dimension::Damping, DAMPER.0, DAMPER.1),
    rule("hs_bump", Dimension::Damping, DAMPER.0, DAMPER.1),
    rule("ls_rebound", Dimension::Damping, DAMPER.0, DAMPER.1),
    rule("hs_rebound", Dimension::Damping, DAMPER.0, DAMPER.1),
    rule("click_0", Dimension::Damping, DAMPER.0, DAMPER.1),
    rule("tyre_damping", Dimension::Damping, 0.0, DAMPER.1),
    rule("available_travel", Dimension::Length, 5e-3, 0.3),
    rule("hardpoints.loaded_radius", Dimension::Length, 0.15, 0.6),
    rule("static_camber", Dimension::Angle, -10.0 * DEG, 10.0 * DEG),
    rule("toe", Dimension::Angle, -5.0 * DEG, 5.0 * DEG),
    // The front share of the brake force: a rear-engined car's 50 % to a
    // front-heavy saloon's 80 %, with room either way.
    rule("sheet.brake_bias", Dimension::Fraction, 0.3, 0.9),
    // What a team can fit: the same ranges as the parts the ride reads.
    rule("spring_catalogue.rates", Dimension::Stiffness, SPRING.0, SPRING.1),
    rule("spring_catalogue.step", Dimension::Stiffness, 0.01 * SPRING.0, 0.1 * SPRING.1),
    rule("click_map.coefficients", Dimension::Damping, DAMPER.0, DAMPER.1),
    rule("adjusters.bar.rates", Dimension::Stiffness, SPRING.0, SPRING.1),
    // The pad: a floor from a Formula Student car's 20-30 mm to an
    // off-roader's; springs from a short bump spring to a long road-car
    // coil; threads from M3 (0.5 mm) to a coarse collar.
    rule("pad.design_ride_height", Dimension::Length, 5e-3, 0.4),
    rule("pad.spring_free_length", Dimension::Length, 0.02, 0.8),
    rule("pad.droop", Dimension::Length, 0.0, 0.3),
    rule("pitch", Dimension::Length, 0.2e-3, 6e-3),
    // The sheet: what an engineer measures on the car.
    rule("sheet.ride_height", Dimension::Length, 5e-3, 0.4),
    rule("sheet.corner_weight", Dimension::Mass, 10.0, 2000.0),
    rule("sheet.spring_preload", Dimension::Length, -0.1, 0.1),
    // Gauge pressures, a racing slick's 0.5 bar to a truck tyre's 9 bar.
    rule("cold_pressure", Dimension::Pressure, 20e3, 1e6),
    rule("hot_pressure", Dimension::Pressure, 20e3, 1e6),
    rule("sheet.caster", Dimension::Angle, -5.0 * DEG, 20.0 * DEG),
    // Track surface, -40 degC to 80 degC [K].
    rule("track_temperature", Dimension::Temperature, 233.15, 353.15),
];

/// A hardpoint coordinate further than this from the origin [m] is not on a car.
const HARDPOINT_REACH: f64 = 3.0;

/// A valid but implausible value.
#[derive(Debug, Clone, PartialEq)]
pub struct Implausible {
    /// Dotted path of the field (`[i]` for an element of a point).
    pub field: String,
    /// The value in engineering units.
    pub value: String,
    /// The plausible range's lower end, in engineering units.
    pub low: String,
    /// The plausible range's upper end, in engineering units.
    pub high: String,
}

impl std::fmt::Display for Implausible {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} = {} is outside the plausible range for a car, {} to {}: check the value and its unit",
            self.field, self.value, self.low, self.high
        )
    }
}

/// How far past its plausible range a value may lie before it is refused
/// rather than warned about: a thousand times (below low / 1000 or above
/// high x 1000; for a range that includes zero, beyond 1000 times its
/// larger end). No vehicle's value is that far out; past it the
/// computations leave the range where f64 keeps their answers meaningful
/// (a 1e300 N/mm spring printed a 300-digit wheel rate, a rocker pivot at
/// 1e23 mm made every motion ratio NaN).
pub const POSSIBLE_FACTOR: f64 = 1000.0;

/// The possible range of a value whose plausible range is `low..high`
/// [SI] (see [`POSSIBLE_FACTOR`]).
fn possible(low: f64, high: f64) -> (f64, f64) {
    if low > 0.0 {
        (low / POSSIBLE_FACTOR, high * POSSIBLE_FACTOR)
    } else {
        let reach = low.abs().max(high.abs()) * POSSIBLE_FACTOR;
        (-reach, reach)
    }
}

/// Every implausible value of `setup`, in file order.
pub fn implausible_values(setup: &Setup) -> Vec<Implausible> {
    ranged_values(setup, |si, low, high| !(si >= low && si <= high), |low, high| (low, high))
}

/// Every value of `setup` outside its possible range (the plausible range
/// widened by [`POSSIBLE_FACTOR`]), in file order, as violations the
/// loader refuses (`validate`). Zero is left to `validate`, which knows
/// where it means "none" (no bar, no heave spring).
pub fn impossible_values(setup: &Setup) -> Vec<super::validate::Violation> {
    ranged_values::<Found>(setup, |si, low, high| si != 0.0 && !(si >= low && si <= high), possible)
        .into_iter()
        .map(|w| super::validate::Violation {
            reason: format!(
                "outside what any vehicle has, {} to {} (a thousand times the plausible range for a car, {} to {}): \
             check the value and its unit",
                w.low_possible, w.high_possible, w.low, w.high
            ),
            field: w.field,
            value: w.value,
        })
        .collect()
}

/// A value found by [`ranged_values`], with both of its ranges.
struct Found {
    field: String,
    value: String,
    low: String,
    high: String,
    low_possible: String,
    high_possible: String,
}

impl From<Found> for Implausible {
    fn from(f: Found) -> Implausible {
        Implausible { field: f.field, value: f.value, low: f.low, high: f.high }
    }
}

fn ranged_values<T: From<Found>>(
    setup: &Setup,
    outside: impl Fn(f64, f64, f64) -> bool,
    range: impl Fn(f64, f64) -> (f64, f64),
) -> Vec<T> {
    let mut found = Vec::new();
    if let Ok(tree) = toml::Value::try_from(setup) {
        walk(&tree, "", &mut |field, value, si, dimension, (low, high)| {
            let (a, b) = range(low, high);
            if outside(si, a, b) {
                let (pa, pb) = possible(low, high);
                found.push(T::from(Found {
                    field,
                    value: value.to_string(),
                    low: format_display(low, dimension),
                    high: format_display(high, dimension),
                    low_possible: format_display(pa, dimension),
                    high_possible: format_display(pb, dimension),
                }));
            }
        });
    }
    found
}

/// A visitor of [`walk`]: `(field, text, si, dimension, plausible range [SI])`.
type Visit<'a> = dyn FnMut(String, &str, f64, Dimension, (f64, f64)) + 'a;

/// Call `f(field, text, si, dimension, plausible range [SI])` for every
/// value of the tree that has a plausible range.
fn walk(node: &toml::Value, path: &str, f: &mut Visit<'_>) {
    match node {
        toml::Value::Table(t) => {
            for (key, value) in t {
                let child = if path.is_empty() { key.clone() } else { format!("{path}.{key}") };
                walk(value, &child, f);
            }
        }
        toml::Value::Array(items) if path.split('.').any(|k| k == "hardpoints") => {
            for (i, item) in items.iter().enumerate() {
                if let toml::Value::String(s) = item
                    && let Some((si, Dimension::Length)) = parse_display(s)
                {
                    f(format!("{path}[{i}]"), s, si, Dimension::Length, (-HARDPOINT_REACH, HARDPOINT_REACH));
                }
            }
        }
        toml::Value::String(s) => visit_ranged(path.to_string(), path, s, f),
        // A list of values of one field (`[left, right]`, a catalogue's
        // rates): each element by the field's rule, named `field[i]`.
        toml::Value::Array(items) => {
            for (i, item) in items.iter().enumerate() {
                if let toml::Value::String(s) = item {
                    visit_ranged(format!("{path}[{i}]"), path, s, f);
                }
            }
        }
        _ => {}
    }
}

/// Call `f` for the value `text` of the field at `path` (named `field`)
/// when a rule gives its dimension a plausible range.
fn visit_ranged(field: String, path: &str, text: &str, f: &mut Visit<'_>) {
    let Some((si, dimension)) = parse_display(text) else { return };
    let applies =
        |r: &&Rule| r.dimension == dimension && (path == r.suffix || path.ends_with(&format!(".{}", r.suffix)));
    if let Some(r) = RULES.iter().find(applies) {
        f(field, text, si, dimension, (r.low, r.high));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::load::{EMBEDDED_DEFAULT, parse_setup};

    fn implausible_after(edit: (&str, &str)) -> Vec<Implausible> {
        let text = EMBEDDED_DEFAULT.replacen(edit.0, edit.1, 1);
        assert_ne!(text, EMBEDDED_DEFAULT, "edit {edit:?} did not apply");
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("setups/t.toml");
        implausible_values(&parse_setup(&text, dir.to_str().unwrap()).unwrap())
    }

    #[test]
    fn the_shipped_default_is_plausible() {
        assert_eq!(implausible_values(&crate::setup::parse_embedded_default().unwrap()), vec![]);
    }

    /// The three examples, each named with its value and range.
    #[test]
    fn a_unit_slip_is_named_with_value_and_range() {
        let w = implausible_after(("heave_spring = \"20 N/mm\"", "heave_spring = \"20 N/m\""));
        assert_eq!(w.len(), 1, "{w:?}");
        assert_eq!(w[0].field, "front.suspension.decoupled.heave_spring");
        assert_eq!((w[0].value.as_str(), w[0].low.as_str(), w[0].high.as_str()), ("0.02 N/mm", "1 N/mm", "1000 N/mm"));
        let w = implausible_after(("heave_damper = \"503.2 N s/m\"", "heave_damper = \"5 N s/m\""));
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(w[0].to_string().contains("front.suspension.decoupled.heave_damper = 5 N s/m"), "{}", w[0]);
    }

    /// A brake bias of 5 % (a slip for 55 %) is named with its range; the
    /// club car's 58 % stands.
    #[test]
    fn an_implausible_brake_bias_is_named() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/setups/club_single_seater.toml");
        let text = std::fs::read_to_string(path).unwrap();
        let club = parse_setup(&text, "club.toml").unwrap();
        assert_eq!(implausible_values(&club), vec![]);
        let edited = text.replacen("brake_bias = \"58 %\"", "brake_bias = \"5 %\"", 1);
        assert_ne!(edited, text);
        let w = implausible_values(&parse_setup(&edited, "club.toml").unwrap());
        assert_eq!(w.len(), 1, "{w:?}");
        assert_eq!((w[0].field.as_str(), w[0].value.as_str()), ("sheet.brake_bias", "5 %"));
        assert_eq!((w[0].low.as_str(), w[0].high.as_str()), ("30 %", "90 %"));
    }

    /// The pad, adjuster and sheet fields follow the same rule as the
    /// ride's (before, none of them had a range, and values in a list were
    /// never looked at): a unit slip in each is a warning naming the field
    /// (with the element of a list), the value and the range.
    #[test]
    fn a_unit_slip_in_the_pad_adjusters_or_sheet_is_named() {
        for (edit, field, value) in [
            (
                ("design_ride_height = \"30 mm\"", "design_ride_height = \"0.03 mm\""),
                "front.pad.design_ride_height",
                "0.03 mm",
            ),
            (
                ("spring_free_length = \"63.5 mm\"      # the heave spring", "spring_free_length = \"6.35 mm\""),
                "front.pad.spring_free_length",
                "6.35 mm",
            ),
            (("pitch = \"1.5 mm\"", "pitch = \"0.0015 mm\""), "front.adjusters.perch.pitch", "0.0015 mm"),
            (
                ("corner_weight = [\"46.5 kg\", \"47.1 kg\"]", "corner_weight = [\"46.5 kg\", \"47.1 g\"]"),
                "front.sheet.corner_weight[1]",
                "0.0471 kg",
            ),
            (
                ("ride_height = [\"30.5 mm\", \"30.0 mm\"]", "ride_height = [\"0.5 mm\", \"30.0 mm\"]"),
                "front.sheet.ride_height[0]",
                "0.5 mm",
            ),
            (
                ("[front.sheet]\n", "[front.sheet]\ncold_pressure = \"0.8 kPa\"\ncaster = \"-8 deg\"\n"),
                "front.sheet.cold_pressure[0]",
                "0.8 kPa",
            ),
            (("step = \"2.5 N/mm\"", "step = \"2.5 N/m\""), "front.spring_catalogue.step", "0.0025 N/mm"),
            (
                ("step = \"2.5 N/mm\"", "rates = [\"20 N/m\", \"25 N/mm\"]"),
                "front.spring_catalogue.rates[0]",
                "0.02 N/mm",
            ),
        ] {
            let w = implausible_after(edit);
            assert!(w.iter().any(|w| w.field == field && w.value == value), "{edit:?}: {w:?}");
        }
        let w = implausible_after(("[front.sheet]\n", "[front.sheet]\ncaster = \"-8 deg\"\n"));
        assert_eq!(w.iter().map(|w| w.field.as_str()).collect::<Vec<_>>(), ["front.sheet.caster"], "{w:?}");
    }

    #[test]
    fn a_far_hardpoint_is_implausible() {
        let w = implausible_after(("loaded_radius = \"228.0 mm\"", "loaded_radius = \"228.0 m\""));
        assert_eq!(w.len(), 1, "{w:?}");
        assert_eq!(w[0].field, "front.hardpoints.loaded_radius");
    }

    /// Past a thousand times the plausible range a value is refused, on
    /// both sides, for rates and for hardpoints; inside it only warned.
    #[test]
    fn far_past_the_plausible_range_is_impossible() {
        let impossible_after = |edit: (&str, &str)| {
            let text = EMBEDDED_DEFAULT.replacen(edit.0, edit.1, 1);
            assert_ne!(text, EMBEDDED_DEFAULT, "edit {edit:?} did not apply");
            let setup: Setup = toml::from_str(&text).unwrap();
            impossible_values(&setup)
        };
        let spring = ("heave_spring = \"20 N/mm\"", "heave_spring = \"1e300 N/mm\"");
        let v = impossible_after(spring);
        assert_eq!(v.len(), 1, "{v:?}");
        assert_eq!(v[0].field, "front.suspension.decoupled.heave_spring");
        assert!(v[0].reason.contains("0.001 N/mm to 1000000 N/mm"), "{}", v[0].reason);
        for edit in [
            ("heave_spring = \"20 N/mm\"", "heave_spring = \"1e-300 N/mm\""),
            ("heave_spring = \"20 N/mm\"", "heave_spring = \"1000001 N/mm\""),
            ("loaded_radius = \"228.0 mm\"", "loaded_radius = \"1e23 mm\""),
        ] {
            assert_eq!(impossible_after(edit).len(), 1, "{edit:?}");
        }
        // At the possible bound, or a thousandth past the plausible one: a warning only.
        for edit in [
            ("heave_spring = \"20 N/mm\"", "heave_spring = \"1000000 N/mm\""),
            ("heave_spring = \"20 N/mm\"", "heave_spring = \"0.001 N/mm\""),
            ("loaded_radius = \"228.0 mm\"", "loaded_radius = \"600000 mm\""),
        ] {
            assert_eq!(impossible_after(edit), vec![], "{edit:?}");
            assert_eq!(implausible_after(edit).len(), 1, "{edit:?}");
        }
    }
}
