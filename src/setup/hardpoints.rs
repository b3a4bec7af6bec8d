//! Optional suspension hardpoints of an axle (`[front.hardpoints]`), from
//! which `src/kinematics/` computes motion ratios, roll centres, camber
//! gains and the rest.
//!
//! Axes ISO 8855: x forward, y left, z up. The origin is on the ground, on
//! the car's centreline, under the axle's static wheel centre line (so x is
//! measured from the axle, y from the centreline, z from the ground). Points
//! are the **left** corner's in the static (design) position; the right
//! corner is their mirror image (y -> -y). A point is an array of three
//! lengths, `[x, y, z]`, each a number in metres or a string with a unit
//! (`"610 mm"`; mm is customary).
//!
//! Linkage: double wishbone (upper and lower: front and rear chassis
//! pivots and the outer ball joint), tie rod (steering rack end, or toe link
//! chassis end on a non-steered axle), wheel centre and a second point on
//! the spindle (spin) axis, pushrod or pullrod from the upright to a rocker
//! that pivots on the chassis about the line through `rocker_pivot` and
//! `rocker_axis`. The rocker's `spring_rocker` point carries:
//! - decoupled layout: one end of the heave element, whose other end is the
//!   mirrored point of the right rocker;
//! - corner layout: the corner spring/damper, whose chassis end is
//!   `spring_chassis`.
//!
//! A drop link from `drop_link_rocker` drives a lever (`lever_arm`) that
//! turns about the lateral line through `lever_axis` (parallel to y). The
//! left and right levers are coaxial; their relative rotation times the arm
//! radius is the travel of the roll element (decoupled layout) or of the
//! anti-roll bar (corner layout). See `docs/kinematics.md`.

use serde::{Deserialize, Serialize};

use crate::units::Length;

/// A point `[x, y, z]` [m].
pub type Point = [Length; 3];

/// Hardpoints of one axle's left corner (the right one mirrors it).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Hardpoints {
    /// Upper wishbone front chassis pivot [m].
    pub upper_front: Point,
    /// Upper wishbone rear chassis pivot [m].
    pub upper_rear: Point,
    /// Upper ball joint on the upright [m].
    pub upper_outer: Point,
    /// Lower wishbone front chassis pivot [m].
    pub lower_front: Point,
    /// Lower wishbone rear chassis pivot [m].
    pub lower_rear: Point,
    /// Lower ball joint on the upright [m].
    pub lower_outer: Point,
    /// Tie rod (toe link) inner end: steering rack or chassis [m].
    pub tie_rod_inner: Point,
    /// Tie rod outer end on the upright [m].
    pub tie_rod_outer: Point,
    /// Wheel centre [m].
    pub wheel_centre: Point,
    /// A second point on the spin axis, outboard of the wheel centre [m].
    pub spindle_point: Point,
    /// Loaded radius of the tyre: wheel centre to ground [m].
    pub loaded_radius: Length,
    /// Pushrod (pullrod) end on the upright [m].
    pub pushrod_outer: Point,
    /// Pushrod (pullrod) end on the rocker [m].
    pub pushrod_inner: Point,
    /// A point on the rocker's pivot axis [m].
    pub rocker_pivot: Point,
    /// A second point on the rocker's pivot axis [m].
    pub rocker_axis: Point,
    /// Spring (corner layout) or heave element (decoupled) end on the rocker [m].
    pub spring_rocker: Point,
    /// Corner spring/damper chassis end [m]; corner layout only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spring_chassis: Option<Point>,
    /// Drop link end on the rocker [m]; with a roll element or bar.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drop_link_rocker: Option<Point>,
    /// Drop link end on the lever (bar arm) [m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lever_arm: Option<Point>,
    /// A point on the levers' common lateral axis (its y is not used) [m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lever_axis: Option<Point>,
}

/// The names of the point fields, in file order, with their values.
pub fn named_points(h: &Hardpoints) -> Vec<(&'static str, Point)> {
    let mut points = vec![
        ("upper_front", h.upper_front),
        ("upper_rear", h.upper_rear),
        ("upper_outer", h.upper_outer),
        ("lower_front", h.lower_front),
        ("lower_rear", h.lower_rear),
        ("lower_outer", h.lower_outer),
        ("tie_rod_inner", h.tie_rod_inner),
        ("tie_rod_outer", h.tie_rod_outer),
        ("wheel_centre", h.wheel_centre),
        ("spindle_point", h.spindle_point),
        ("pushrod_outer", h.pushrod_outer),
        ("pushrod_inner", h.pushrod_inner),
        ("rocker_pivot", h.rocker_pivot),
        ("rocker_axis", h.rocker_axis),
        ("spring_rocker", h.spring_rocker),
    ];
    for (name, p) in
        [("spring_chassis", h.spring_chassis), ("drop_link_rocker", h.drop_link_rocker), ("lever_arm", h.lever_arm)]
    {
        if let Some(p) = p {
            points.push((name, p));
        }
    }
    if let Some(p) = h.lever_axis {
        points.push(("lever_axis", p));
    }
    points
}
