//! One axle: the left corner from the hardpoints, the right one mirrored,
//! both solved for their inputs, and the spring elements between them.
//!
//! Elements (lengths in metres, travels positive in compression):
//! - decoupled heave element: between the two rockers' `spring_rocker`
//!   points, length h = |H_L - H_R|;
//! - corner spring: |S_rocker - S_chassis| per corner;
//! - roll element (decoupled) or anti-roll bar (corner): the coaxial levers'
//!   relative rotation times the arm radius, delta = sigma r (psi_L - psi_R),
//!   with sigma = +-1 so that bump of the left wheel is positive.
//!
//! Installation vectors (element compression per unit wheel travel, the
//! representation `ride::installation` uses): g = -(dl/dz_L, dl/dz_R), by
//! the chain rule through the rocker and lever rates of `derivatives.rs`:
//! dl/dz = e . (a x (X - p)) dphi/dz for a rocker point X.

use nalgebra::Vector2;

use super::constraints::{Constraints, Inputs};
use super::derivatives::{Velocity, velocities};
use super::geometry::{CornerGeometry, V3};
use super::solver::{Unreachable, solve};
use super::state::CornerState;
use crate::setup::{Hardpoints, Suspension};

/// The spring layout as the kinematics sees it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Layout {
    /// Heave element between the rockers, roll element on the levers.
    Decoupled,
    /// Spring per corner; anti-roll bar on the levers when `bar`.
    Corner {
        /// An anti-roll bar acts on the levers.
        bar: bool,
    },
}

impl Layout {
    /// The layout of an axle with `suspension` and hardpoints `h`: a corner
    /// layout has a bar on the levers when it types a bar rate and its
    /// hardpoints place the lever.
    pub fn of(suspension: &Suspension, h: &Hardpoints) -> Self {
        match suspension {
            Suspension::Decoupled(_) => Layout::Decoupled,
            Suspension::Corner(c) => Layout::Corner { bar: c.bar_rate.is_some() && h.lever_arm.is_some() },
        }
    }
}

/// An axle's kinematic model.
#[derive(Debug, Clone, PartialEq)]
pub struct AxleKinematics {
    /// Left corner's links (the setup's hardpoints).
    pub left: Constraints,
    /// Right corner's links (the left mirrored in y).
    pub right: Constraints,
    /// Where the spring elements sit (corner or decoupled).
    pub layout: Layout,
    /// Sign making the roll element's travel positive in left bump.
    pub lever_sign: f64,
}

/// Both corners of an axle at one position, with their velocities per unit
/// wheel travel and per unit rack travel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxlePosition {
    /// Wheel and rack travel of each corner, [left, right].
    pub inputs: [Inputs; 2],
    /// Pose of each corner, [left, right].
    pub corners: [CornerState; 2],
    /// [corner][0 travel, 1 rack].
    pub velocities: [[Velocity; 2]; 2],
}

impl AxleKinematics {
    /// The axle of a setup's hardpoints and layout.
    pub fn new(h: &Hardpoints, suspension: &Suspension) -> Self {
        Self::of_geometry(CornerGeometry::left(h), Layout::of(suspension, h))
    }

    /// The axle of a left corner's geometry (mirrored for the right).
    pub fn of_geometry(left: CornerGeometry, layout: Layout) -> Self {
        let right = left.mirrored();
        let mut axle =
            AxleKinematics { left: Constraints::of(&left), right: Constraints::of(&right), layout, lever_sign: 1.0 };
        if let Ok(p) = axle.solve(&axle.design(), [Inputs::default(); 2]) {
            let d = axle.lever_travel_rates(&p);
            if d[0] < 0.0 {
                axle.lever_sign = -1.0;
            }
        }
        axle
    }

    /// The static positions of both corners.
    pub fn design(&self) -> [CornerState; 2] {
        [CornerState::design(&self.left.geometry), CornerState::design(&self.right.geometry)]
    }

    /// The corner constraints, left then right.
    pub fn corners(&self) -> [&Constraints; 2] {
        [&self.left, &self.right]
    }

    /// Solve both corners for their inputs from `start`.
    pub fn solve(&self, start: &[CornerState; 2], inputs: [Inputs; 2]) -> Result<AxlePosition, Unreachable> {
        let mut corners = *start;
        let mut vel = [[Velocity::zero(); 2]; 2];
        for (i, c) in self.corners().into_iter().enumerate() {
            corners[i] = solve(c, &start[i], inputs[i])?;
            vel[i] = velocities(c, &corners[i], inputs[i]).ok_or(Unreachable::Toggle)?;
        }
        Ok(AxlePosition { inputs, corners, velocities: vel })
    }

    /// Static track: distance between the contact patches [m].
    pub fn static_track(&self) -> f64 {
        self.left.geometry.contact_patch().y - self.right.geometry.contact_patch().y
    }

    fn spring_point(&self, p: &AxlePosition, i: usize) -> V3 {
        let c = self.corners()[i];
        p.corners[i].rocker(&c.geometry, c.geometry.spring_rocker)
    }

    /// d(rocker point)/d(wheel travel) of corner `i` for the rocker point now at `x` [-].
    fn rocker_point_rate(&self, p: &AxlePosition, i: usize, x: V3) -> V3 {
        let g = &self.corners()[i].geometry;
        g.rocker_axis.cross(&(x - g.rocker_pivot)) * p.velocities[i][0].rocker
    }

    /// Length of the primary spring element: heave element (decoupled) or
    /// the left corner spring [m].
    pub fn spring_length(&self, p: &AxlePosition) -> f64 {
        match self.layout {
            Layout::Decoupled => (self.spring_point(p, 0) - self.spring_point(p, 1)).norm(),
            Layout::Corner { .. } => self.corner_spring_length(p, 0),
        }
    }

    /// Length of corner `i`'s spring (corner layout) [m].
    pub fn corner_spring_length(&self, p: &AxlePosition, i: usize) -> f64 {
        let chassis = self.corners()[i].geometry.spring_chassis.unwrap_or(V3::zeros());
        (self.spring_point(p, i) - chassis).norm()
    }

    /// Installation vector of the primary spring element: compression per
    /// unit (left, right) wheel travel [-]. For the corner layout, the left
    /// spring's (its right entry is zero).
    pub fn spring_installation(&self, p: &AxlePosition) -> Vector2<f64> {
        match self.layout {
            Layout::Decoupled => {
                let (hl, hr) = (self.spring_point(p, 0), self.spring_point(p, 1));
                let e = (hl - hr).normalize();
                Vector2::new(-e.dot(&self.rocker_point_rate(p, 0, hl)), e.dot(&self.rocker_point_rate(p, 1, hr)))
            }
            Layout::Corner { .. } => Vector2::new(self.corner_spring_installation(p, 0), 0.0),
        }
    }

    /// Compression of corner `i`'s spring per unit travel of its own wheel
    /// (corner layout): -dL_i/dz_i = -e . dS/dz_i [-].
    pub fn corner_spring_installation(&self, p: &AxlePosition, i: usize) -> f64 {
        let s = self.spring_point(p, i);
        let chassis = self.corners()[i].geometry.spring_chassis.unwrap_or(V3::zeros());
        -(s - chassis).normalize().dot(&self.rocker_point_rate(p, i, s))
    }

    /// d(r psi_i)/dz_i for both corners, without the sign [m/m].
    fn lever_travel_rates(&self, p: &AxlePosition) -> [f64; 2] {
        let r = self.left.geometry.lever.map_or(0.0, |l| l.radius());
        [r * p.velocities[0][0].lever, r * p.velocities[1][0].lever]
    }

    /// Travel of the roll element or bar: sigma r (psi_L - psi_R) [m]; zero
    /// without levers.
    pub fn lever_travel(&self, p: &AxlePosition) -> f64 {
        let r = self.left.geometry.lever.map_or(0.0, |l| l.radius());
        self.lever_sign * r * (p.corners[0].lever_angle - p.corners[1].lever_angle)
    }

    /// Installation vector of the roll element or bar [-].
    pub fn lever_installation(&self, p: &AxlePosition) -> Vector2<f64> {
        let d = self.lever_travel_rates(p);
        Vector2::new(self.lever_sign * d[0], -self.lever_sign * d[1])
    }

    /// Whether the axle has levers (roll element or bar).
    pub fn has_levers(&self) -> bool {
        self.left.geometry.lever.is_some()
    }
}
