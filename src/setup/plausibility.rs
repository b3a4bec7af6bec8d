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

/// Every implausible value of `setup`, in file order.
pub fn implausible_values(setup: &Setup) -> Vec<Implausible> {
    let mut found = Vec::new();
    if let Ok(tree) = toml::Value::try_from(setup) {
        walk(&tree, "", &mut found);
    }
    found
}

fn walk(node: &toml::Value, path: &str, found: &mut Vec<Implausible>) {
    match node {
        toml::Value::Table(t) => {
            for (key, value) in t {
                let child = if path.is_empty() { key.clone() } else { format!("{path}.{key}") };
                walk(value, &child, found);
            }
        }
        toml::Value::Array(items) if path.split('.').any(|k| k == "hardpoints") => {
            for (i, item) in items.iter().enumerate() {
                if let toml::Value::String(s) = item
                    && let Some((si, Dimension::Length)) = parse_display(s)
                    && si.abs() > HARDPOINT_REACH
                {
                    found.push(Implausible {
                        field: format!("{path}[{i}]"),
                        value: s.clone(),
                        low: format_display(-HARDPOINT_REACH, Dimension::Length),
                        high: format_display(HARDPOINT_REACH, Dimension::Length),
                    });
                }
            }
        }
        toml::Value::String(s) => {
            let Some((si, dimension)) = parse_display(s) else { return };
            let applies =
                |r: &&Rule| r.dimension == dimension && (path == r.suffix || path.ends_with(&format!(".{}", r.suffix)));
            if let Some(r) = RULES.iter().find(applies)
                && !(si >= r.low && si <= r.high)
            {
                found.push(Implausible {
                    field: path.to_string(),
                    value: s.clone(),
                    low: format_display(r.low, dimension),
                    high: format_display(r.high, dimension),
                });
            }
        }
        _ => {}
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

    #[test]
    fn a_far_hardpoint_is_implausible() {
        let w = implausible_after(("loaded_radius = \"228.0 mm\"", "loaded_radius = \"228.0 m\""));
        assert_eq!(w.len(), 1, "{w:?}");
        assert_eq!(w[0].field, "front.hardpoints.loaded_radius");
    }
}
