//! One corner's hardpoints in SI as nalgebra vectors, built from a setup's
//! `[axle.hardpoints]` (the left corner) and mirrored for the right.
//!
//! Axes ISO 8855 (x forward, y left, z up), origin on the ground on the
//! centreline under the axle. All points are the static (design) position;
//! link lengths are the static distances.

use nalgebra::Vector3;

use crate::setup::{Hardpoints, Point};

/// A point or direction [m].
pub type V3 = Vector3<f64>;

/// Which side of the car a corner is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// Left of the car (y > 0).
    Left,
    /// Right of the car (y < 0).
    Right,
}

impl Side {
    /// +1 left, -1 right: the sign of y outboard.
    pub fn sign(self) -> f64 {
        match self {
            Side::Left => 1.0,
            Side::Right => -1.0,
        }
    }
}

/// The lever (roll element or anti-roll bar arm) of a corner: it turns about
/// the lateral line through `axis_point`, direction +y, driven from the
/// rocker by a drop link.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lever {
    /// Drop link end on the rocker [m].
    pub drop_link_rocker: V3,
    /// Drop link end on the lever [m].
    pub arm: V3,
    /// A point on the lateral axis, same y as `arm` [m].
    pub axis_point: V3,
}

impl Lever {
    /// Arm radius: distance of `arm` from the axis [m].
    pub fn radius(&self) -> f64 {
        let d = self.arm - self.axis_point;
        (d.x * d.x + d.z * d.z).sqrt()
    }
}

/// The static geometry of one corner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerGeometry {
    /// Which side the corner is on.
    pub side: Side,
    /// Upper wishbone front chassis pivot [m].
    pub upper_front: V3,
    /// Upper wishbone rear chassis pivot [m].
    pub upper_rear: V3,
    /// Upper ball joint on the upright [m].
    pub upper_outer: V3,
    /// Lower wishbone front chassis pivot [m].
    pub lower_front: V3,
    /// Lower wishbone rear chassis pivot [m].
    pub lower_rear: V3,
    /// Lower ball joint on the upright [m].
    pub lower_outer: V3,
    /// Tie rod inner end: steering rack or chassis [m].
    pub tie_rod_inner: V3,
    /// Tie rod outer end on the upright [m].
    pub tie_rod_outer: V3,
    /// Wheel centre [m].
    pub wheel_centre: V3,
    /// Unit spin axis, pointing outboard [-].
    pub spin_axis: V3,
    /// Loaded radius [m].
    pub loaded_radius: f64,
    /// Pushrod (pullrod) end on the upright [m].
    pub pushrod_outer: V3,
    /// Pushrod (pullrod) end on the rocker [m].
    pub pushrod_inner: V3,
    /// A point on the rocker's pivot axis [m].
    pub rocker_pivot: V3,
    /// Unit rocker pivot axis [-].
    pub rocker_axis: V3,
    /// Spring (corner) or heave element (decoupled) end on the rocker [m].
    pub spring_rocker: V3,
    /// Corner spring chassis end [m].
    pub spring_chassis: Option<V3>,
    /// The lever, when the hardpoints place one.
    pub lever: Option<Lever>,
}

fn v(p: &Point) -> V3 {
    V3::new(p[0].si(), p[1].si(), p[2].si())
}

/// Mirror a point to the other side (y -> -y).
pub fn mirror(p: V3) -> V3 {
    V3::new(p.x, -p.y, p.z)
}

impl CornerGeometry {
    /// The left corner of a setup's hardpoints.
    pub fn left(h: &Hardpoints) -> Self {
        let wheel_centre = v(&h.wheel_centre);
        let lever = match (&h.drop_link_rocker, &h.lever_arm, &h.lever_axis) {
            (Some(d), Some(a), Some(x)) => {
                let arm = v(a);
                Some(Lever { drop_link_rocker: v(d), arm, axis_point: V3::new(x[0].si(), arm.y, x[2].si()) })
            }
            _ => None,
        };
        CornerGeometry {
            side: Side::Left,
            upper_front: v(&h.upper_front),
            upper_rear: v(&h.upper_rear),
            upper_outer: v(&h.upper_outer),
            lower_front: v(&h.lower_front),
            lower_rear: v(&h.lower_rear),
            lower_outer: v(&h.lower_outer),
            tie_rod_inner: v(&h.tie_rod_inner),
            tie_rod_outer: v(&h.tie_rod_outer),
            wheel_centre,
            spin_axis: (v(&h.spindle_point) - wheel_centre).normalize(),
            loaded_radius: h.loaded_radius.si(),
            pushrod_outer: v(&h.pushrod_outer),
            pushrod_inner: v(&h.pushrod_inner),
            rocker_pivot: v(&h.rocker_pivot),
            rocker_axis: (v(&h.rocker_axis) - v(&h.rocker_pivot)).normalize(),
            spring_rocker: v(&h.spring_rocker),
            spring_chassis: h.spring_chassis.as_ref().map(v),
            lever,
        }
    }

    /// The mirror image of this corner (the other side).
    pub fn mirrored(&self) -> Self {
        // Directions mirror like points. A rotation phi about axis a mirrors
        // to a rotation -phi about mirror(a); the levers' axis is +y on both
        // sides (`state.rs`), which a mirror leaves with the same angle.
        let side = match self.side {
            Side::Left => Side::Right,
            Side::Right => Side::Left,
        };
        CornerGeometry {
            side,
            upper_front: mirror(self.upper_front),
            upper_rear: mirror(self.upper_rear),
            upper_outer: mirror(self.upper_outer),
            lower_front: mirror(self.lower_front),
            lower_rear: mirror(self.lower_rear),
            lower_outer: mirror(self.lower_outer),
            tie_rod_inner: mirror(self.tie_rod_inner),
            tie_rod_outer: mirror(self.tie_rod_outer),
            wheel_centre: mirror(self.wheel_centre),
            spin_axis: mirror(self.spin_axis),
            loaded_radius: self.loaded_radius,
            pushrod_outer: mirror(self.pushrod_outer),
            pushrod_inner: mirror(self.pushrod_inner),
            rocker_pivot: mirror(self.rocker_pivot),
            rocker_axis: mirror(self.rocker_axis),
            spring_rocker: mirror(self.spring_rocker),
            spring_chassis: self.spring_chassis.map(mirror),
            lever: self.lever.map(|l| Lever {
                drop_link_rocker: mirror(l.drop_link_rocker),
                arm: mirror(l.arm),
                axis_point: mirror(l.axis_point),
            }),
        }
    }

    /// Static contact patch: the wheel's lowest point, loaded radius below
    /// the wheel centre in the wheel plane [m].
    pub fn contact_patch(&self) -> V3 {
        contact_patch(self.wheel_centre, self.spin_axis, self.loaded_radius)
    }
}

/// Contact patch of a wheel with centre `c`, unit spin axis `s` and loaded
/// radius `r`: c - r u with u the unit vector of the wheel plane nearest to
/// +z (the body's vertical) [m].
pub fn contact_patch(c: V3, s: V3, r: f64) -> V3 {
    let z = V3::z();
    let up = (z - s * s.dot(&z)).normalize();
    c - up * r
}
