//! The position of one corner's moving parts, and where their points are.
//!
//! Unknowns (generalised coordinates): the upright's wheel centre `c` [m]
//! and rotation `R` from its static orientation, the rocker angle `phi`
//! [rad] about the rocker axis and, with a lever, the lever angle `psi`
//! [rad] about +y. An upright point moves as P = c + R (P0 - c0), a rocker
//! point as X = p + Rot(a, phi) (X0 - p), a lever point as
//! Y = p_l + Rot(y, psi) (Y0 - p_l).
//!
//! Newton increments are (dc, dw, dphi, dpsi) with dw a small rotation
//! vector applied on the left: R <- exp([dw]x) R, so that
//! dP = dc + dw x (P - c) (this is what the analytic Jacobian differentiates).

use nalgebra::{Rotation3, Unit};

use super::geometry::{CornerGeometry, V3};

/// One corner's position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerState {
    /// Wheel centre [m].
    pub wheel_centre: V3,
    /// Upright rotation from its static orientation.
    pub rotation: Rotation3<f64>,
    /// Rocker angle from static about the rocker axis [rad].
    pub rocker_angle: f64,
    /// Lever angle from static about +y [rad] (0 without a lever).
    pub lever_angle: f64,
}

impl CornerState {
    /// The static (design) position.
    pub fn design(g: &CornerGeometry) -> Self {
        CornerState {
            wheel_centre: g.wheel_centre,
            rotation: Rotation3::identity(),
            rocker_angle: 0.0,
            lever_angle: 0.0,
        }
    }

    /// Where the upright's static point `p0` is now [m].
    pub fn upright(&self, g: &CornerGeometry, p0: V3) -> V3 {
        self.wheel_centre + self.rotation * (p0 - g.wheel_centre)
    }

    /// Unit spin axis, outboard [-].
    pub fn spin_axis(&self, g: &CornerGeometry) -> V3 {
        self.rotation * g.spin_axis
    }

    /// Where the rocker's static point `x0` is now [m].
    pub fn rocker(&self, g: &CornerGeometry, x0: V3) -> V3 {
        let rot = Rotation3::from_axis_angle(&Unit::new_unchecked(g.rocker_axis), self.rocker_angle);
        g.rocker_pivot + rot * (x0 - g.rocker_pivot)
    }

    /// Where the lever's static point `y0` is now (needs a lever) [m].
    pub fn lever(&self, axis_point: V3, y0: V3) -> V3 {
        let rot = Rotation3::from_axis_angle(&V3::y_axis(), self.lever_angle);
        axis_point + rot * (y0 - axis_point)
    }

    /// Apply a Newton increment (dc, dw, dphi, dpsi).
    pub fn step(&mut self, d: &[f64]) {
        self.wheel_centre += V3::new(d[0], d[1], d[2]);
        self.rotation = Rotation3::new(V3::new(d[3], d[4], d[5])) * self.rotation;
        self.rocker_angle += d[6];
        if d.len() > 7 {
            self.lever_angle += d[7];
        }
    }

    /// Contact patch [m].
    pub fn contact_patch(&self, g: &CornerGeometry) -> V3 {
        super::geometry::contact_patch(self.wheel_centre, self.spin_axis(g), g.loaded_radius)
    }
}
