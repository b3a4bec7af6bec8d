//! Optional setup sections used by the handling models (`src/handling/`):
//! wheel alignment per axle, steering, aero and side-view anti-geometry.
//! Each section is optional and additive; a setup without them is the ride
//! setup it always was.
//!
//! Sign conventions (ISO 8855 vehicle axes, x forward, y left, z up):
//! - camber: negative when the top of the wheel leans towards the car's
//!   centreline (the usual "negative camber"), the same convention on both
//!   sides;
//! - toe: positive toe-in (the front of the wheel towards the centreline);
//! - camber with roll: camber change of a wheel relative to the ground per
//!   unit body roll towards that wheel's side (positive: the outer wheel
//!   gains positive camber; 1 for a wheel fixed to the body, 0 for one that
//!   stays upright such as a beam axle);
//! - camber with steer: camber change per unit road-wheel steer, positive
//!   when the wheels lean into the turn (outer wheel more negative, as from
//!   positive caster).

use serde::{Deserialize, Serialize};

use crate::units::{Angle, Dim, Fraction, Length, Quantity, Ratio};

fn zero<D: Dim>() -> Quantity<D> {
    Quantity::new(0.0)
}

/// Static alignment and camber gains of one axle (`[front.alignment]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Alignment {
    /// Static camber of each wheel, negative top-in [rad].
    #[serde(default = "zero")]
    pub static_camber: Angle,
    /// Camber change relative to the ground per unit body roll towards the
    /// wheel [rad/rad] (deg/deg), see the module comment.
    #[serde(default = "zero")]
    pub camber_gain_roll: Ratio,
    /// Camber change per unit road-wheel steer, wheels leaning into the turn
    /// [rad/rad] (deg/deg).
    #[serde(default = "zero")]
    pub camber_gain_steer: Ratio,
    /// Static toe of each wheel, positive toe-in [rad].
    #[serde(default = "zero")]
    pub toe: Angle,
}

impl Default for Alignment {
    /// Zero camber, gains and toe.
    fn default() -> Self {
        Alignment { static_camber: zero(), camber_gain_roll: zero(), camber_gain_steer: zero(), toe: zero() }
    }
}

/// Steering of the front axle (`[steering]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Steering {
    /// Steering-wheel angle per unit road-wheel angle [-].
    pub ratio: Ratio,
    /// Ackermann percentage [fraction]: 0 parallel steer, 1 (100 %) the
    /// inner wheel at the geometric Ackermann angle, negative anti-Ackermann.
    #[serde(default = "zero")]
    pub ackermann: Fraction,
}

/// Aerodynamic downforce (`[aero]`): F = 1/2 rho CLA V^2.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Aero {
    /// Lift coefficient times reference area, positive for downforce [m^2].
    pub cla: Ratio,
    /// Share of the downforce on the front axle [fraction].
    pub front_balance: Fraction,
    /// Air density [kg/m^3]; 1.225 (ISA sea level) if absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub air_density: Option<Ratio>,
}

impl Aero {
    /// ISA sea-level air density [kg/m^3].
    pub const ISA_DENSITY: f64 = 1.225;

    /// Air density [kg/m^3].
    pub fn density(&self) -> f64 {
        self.air_density.map_or(Self::ISA_DENSITY, |d| d.si())
    }
}

/// Side-view suspension geometry for anti-dive, anti-lift and anti-squat
/// (`[anti_geometry]`). Each instant centre is given by its height above
/// the ground and its horizontal distance from the axle's contact patch
/// towards the other axle; the line from the contact patch to it carries
/// the axle's braking and drive forces (outboard brakes, hub drive).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AntiGeometry {
    /// Front side-view instant centre height [m].
    pub front_ic_height: Length,
    /// Front instant centre distance behind the front contact patch [m].
    pub front_ic_length: Length,
    /// Rear side-view instant centre height [m].
    pub rear_ic_height: Length,
    /// Rear instant centre distance ahead of the rear contact patch [m].
    pub rear_ic_length: Length,
    /// Share of the braking force on the front axle [fraction].
    pub brake_front_share: Fraction,
    /// Share of the drive force on the front axle [fraction]: 0 rear drive,
    /// 1 front drive.
    #[serde(default = "zero")]
    pub drive_front_share: Fraction,
}
