//! What an engineer turns on the car: the adjusters of an axle
//! (`[front.adjusters]`) and the pad data of its springs and body
//! (`[front.pad]`). The static equilibrium (`src/statics/`) reads them;
//! `docs/statics.md` gives the conventions and the equations.
//!
//! ```toml
//! [front.pad]
//! design_ride_height = "30 mm"          # floor above ground at the axle, car at the hardpoints' position
//! spring_free_length = "152 mm"         # corner springs (or the heave spring), for the spring length shown
//! droop = "18 mm"                       # wheel travel from design to full droop, where preload is measured
//!
//! [front.adjusters.perch]               # spring preload at full droop, + compresses
//! position = ["3 mm", "3 mm"]           # left, right (one value: both sides; decoupled: the heave spring)
//! range = ["0 mm", "20 mm"]
//! pitch = "1.5 mm"                      # per turn of the perch (changes may then be given in turns)
//!
//! [front.adjusters.pushrod]             # length from the hardpoints' pushrod, + lengthens
//! position = ["0 mm", "0 mm"]
//! range = ["-6 mm", "6 mm"]
//! pitch = "1 mm"                        # one turn of the rod end
//! whole_turns = true                    # only whole turns (a turnbuckle with one handed thread)
//!
//! [front.adjusters.camber_shim]         # shims at an upright hardpoint, + moves it inboard on the upright
//! point = "upper_outer"
//! position = ["0 mm", "0 mm"]
//! range = ["-3 mm", "3 mm"]
//!
//! [front.adjusters.bar]                 # blade positions 1, 2, ...; the one at bar_rate is the position now
//! rates = ["10 N/mm", "15 N/mm", "20 N/mm", "25 N/mm"]
//! ```
//!
//! Which value is the truth: the length adjusters' positions (perch,
//! pushrod, toe link, camber shim) are read by the equilibrium directly;
//! the bar's position is read from `suspension.corner.bar_rate` (its table
//! maps positions to rates), and a packer change also moves `bump_stop.gap`
//! (the gap the other analyses read), both written by `statics::adjuster`.

use serde::{Deserialize, Serialize};

use super::sheet_info::PerSide;
use crate::units::{Length, Stiffness, dim};

/// The pad data of an axle (`[front.pad]`).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pad {
    /// Height of the floor above the ground at the axle line with the car at
    /// the hardpoints' (design) position [m]; the ride heights the
    /// equilibrium reports are this plus the body's rise at each corner.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub design_ride_height: Option<Length>,
    /// Free length of each corner spring (corner layout) or of the heave
    /// spring (decoupled) [m]; the spring length shown is this less the
    /// spring's compression.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spring_free_length: Option<Length>,
    /// Wheel travel from the design position down to full droop (dampers
    /// fully extended), where a spring's preload (the perch) is measured
    /// [m]. Absent: the perch counts from the preload that makes the design
    /// position the static one (perch 0: the car stands at its hardpoints).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub droop: Option<Length>,
}

/// The adjusters of an axle (`[front.adjusters]`); each optional.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Adjusters {
    /// Spring perch: the spring's preload at full droop (`pad.droop`),
    /// positive compresses the spring [m]. Corner layout: each corner
    /// spring; decoupled: the heave spring (one value).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub perch: Option<LengthAdjuster>,
    /// Pushrod (or spring link) length from the hardpoints' length,
    /// positive lengthens [m]; needs hardpoints.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pushrod: Option<LengthAdjuster>,
    /// Tie-rod (toe link) length from the hardpoints' length, positive
    /// lengthens [m]; needs hardpoints.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub toe_link: Option<LengthAdjuster>,
    /// Camber shims at an upright hardpoint; needs hardpoints.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub camber_shim: Option<CamberShim>,
    /// Packers on the bump stop: thickness [m]. `bump_stop.gap` is the gap
    /// with the packers fitted now; a change of packer thickness changes
    /// the gap by as much, the other way.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub packer: Option<LengthAdjuster>,
    /// Anti-roll-bar positions (corner layout with a bar).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bar: Option<BarAdjuster>,
}

/// An adjuster set as a length per side: where it is, how far it goes, and
/// optionally the length one turn makes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LengthAdjuster {
    /// Position now, left and right (one value for both) [m].
    pub position: PerSide<dim::Length>,
    /// Smallest and largest position [m].
    pub range: [Length; 2],
    /// Length of one turn (thread pitch) [m]; changes may then be given in
    /// turns.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pitch: Option<Length>,
    /// Only whole turns exist (needs `pitch`): positions and changes must
    /// be whole multiples of it.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub whole_turns: bool,
}

/// Camber shims: a length adjuster at a named upright hardpoint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CamberShim {
    /// The upright hardpoint the shims space: positive thickness moves it
    /// towards the car's centreline on the upright, the wishbone held.
    pub point: ShimPoint,
    /// Shim thickness now, left and right (one value for both) [m].
    pub position: PerSide<dim::Length>,
    /// Thinnest and thickest shim stack [m].
    pub range: [Length; 2],
}

/// The upright hardpoints camber shims may space.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ShimPoint {
    /// The upper ball joint.
    UpperOuter,
    /// The lower ball joint.
    LowerOuter,
}

/// Anti-roll-bar positions: the rate at each. The position now is the one
/// whose rate is `suspension.corner.bar_rate` (the one truth the ride reads;
/// a rate between positions, as an optimiser may propose, reads as between
/// them).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BarAdjuster {
    /// Bar rate at position 1, 2, ... (as `bar_rate`: force at one drop link
    /// per unit deflection of that end, the other held), strictly
    /// increasing or strictly decreasing [N/m].
    pub rates: Vec<Stiffness>,
}

impl LengthAdjuster {
    /// The adjuster without pitch or whole turns (for tests and defaults).
    pub fn new(left: f64, right: f64, min: f64, max: f64) -> Self {
        LengthAdjuster {
            position: PerSide { left: Length::new(left), right: Length::new(right) },
            range: [Length::new(min), Length::new(max)],
            pitch: None,
            whole_turns: false,
        }
    }
}

/// What the adjusters say that passes validation but another field
/// contradicts: a corner axle's `bar_rate` outside the rates of its bar's
/// positions is a rate no position gives, so the pad and the sheet read the
/// nearest end of the table while the ride uses the rate as typed; the same
/// for a damper coefficient outside the click map that makes its clicks an
/// adjuster (`docs/statics.md`, Damper clicks). (A value between two
/// positions or clicks, as an optimiser may propose, reads as between them
/// and is not warned about.)
pub fn warnings(setup: &super::model::Setup) -> Vec<String> {
    use crate::units::{Dimension, format_display};
    let mut found = Vec::new();
    for (name, axle) in [("front", &setup.front), ("rear", &setup.rear)] {
        for ClickDamper { coefficient_key: key, element, coefficient, clicks, .. } in click_dampers(axle) {
            let (low, high) = clicks.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &c| (l.min(c), h.max(c)));
            // Relative 1e-9 as for the bar below.
            if coefficient < low * (1.0 - 1e-9) || coefficient > high * (1.0 + 1e-9) {
                let shown = |si| format_display(si, Dimension::Damping);
                found.push(format!(
                    "{name}.suspension.{key} = {} is outside the click map of {name}.dampers.{element}, {} to {}: \
                     the pad and the sheet read the nearest click, the ride the coefficient as typed",
                    shown(coefficient),
                    shown(low),
                    shown(high)
                ));
            }
        }
        let (Some(bar), super::model::Suspension::Corner(c)) =
            (axle.adjusters.as_ref().and_then(|a| a.bar.as_ref()), &axle.suspension)
        else {
            continue;
        };
        let Some(rate) = c.bar_rate.map(|r| r.si()) else { continue };
        let rates = bar.rates.iter().map(|r| r.si());
        let (low, high) = rates.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), r| (l.min(r), h.max(r)));
        // Relative 1e-9: a rate written and read back in N/mm (10
        // significant digits) still matches its position.
        if low.is_finite() && (rate < low * (1.0 - 1e-9) || rate > high * (1.0 + 1e-9)) {
            let shown = |si| format_display(si, Dimension::Stiffness);
            found.push(format!(
                "{name}.suspension.corner.bar_rate = {} is outside the rates of {name}.adjusters.bar, {} to {}: \
                 the pad and the sheet read the nearest position, the ride the rate as typed",
                shown(rate),
                shown(low),
                shown(high)
            ));
        }
    }
    found
}

/// A damper whose clicks are an adjuster (`docs/statics.md`, Damper
/// clicks): a click map of two or more clicks and no force-velocity curve
/// (the map gives the linear coefficient at each click, not a curve's shape).
pub struct ClickDamper<'a> {
    /// The key of its linear coefficient under `suspension`
    /// (`corner.damper`, `decoupled.heave_damper`).
    pub coefficient_key: &'static str,
    /// Its key under `dampers` (`corner`, `heave`, `roll`).
    pub element: &'static str,
    /// The linear coefficient the analyses read [N s/m].
    pub coefficient: f64,
    /// Its spec (the click map, the `clicks` record).
    pub spec: &'a super::model::DamperSpec,
    /// The coefficient at each click, click 0 first [N s/m].
    pub clicks: Vec<f64>,
}

/// The dampers of `axle` whose clicks are adjusters, in `dampers` order.
pub fn click_dampers(axle: &super::model::Axle) -> Vec<ClickDamper<'_>> {
    use super::model::Suspension;
    let Some(dampers) = &axle.dampers else { return Vec::new() };
    let candidates = match &axle.suspension {
        Suspension::Corner(c) => vec![("corner.damper", "corner", c.damper.si(), dampers.corner.as_ref())],
        Suspension::Decoupled(d) => vec![
            ("decoupled.heave_damper", "heave", d.heave_damper.si(), dampers.heave.as_ref()),
            ("decoupled.roll_damper", "roll", d.roll_damper.si(), dampers.roll.as_ref()),
        ],
    };
    candidates
        .into_iter()
        .filter_map(|(coefficient_key, element, coefficient, spec)| {
            let spec = spec.filter(|s| !s.has_curve())?;
            let clicks = spec.click_map.as_ref()?.coefficients();
            (clicks.len() >= 2).then_some(ClickDamper { coefficient_key, element, coefficient, spec, clicks })
        })
        .collect()
}
