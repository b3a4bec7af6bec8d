//! Steady-state roll and load transfer (thesis section 3.5, eqs.
//! 3.31-3.38, 3.52-3.59), small angles, no CG lateral shift term.
//!
//! - roll axis height at the sprung CG: h_ra = h_rf + (h_rr - h_rf) a_s / L
//! - roll arm d = h_s - h_ra; roll moment M = m_s a_y d (eq. 3.32)
//! - roll angle phi = M / (K_phi,f + K_phi,r) (eqs. 3.33-3.34); the roll
//!   stiffnesses already hold springs, bar and tyres in series (eq. 3.37 as
//!   corrected), so phi is body roll relative to the ground
//! - lateral transfer on axle i (eqs. 3.54, 3.56, 3.57, split per axle):
//!   unsprung m_ui a_y h_ui / t_i, geometric m_si a_y h_rci / t_i, elastic
//!   (K_phi,i / K_phi) m_s a_y d / t_i. Their moments sum to m a_y h exactly
//!   since m_sf h_rf + m_sr h_rr = m_s h_ra.
//! - LLTD_front = dW_f / (dW_f + dW_r)
//! - longitudinal transfer m a_x h / L (eq. 3.59); pitch gradient from the
//!   sprung part through springs and tyres and the unsprung part through
//!   the tyres only, no anti-geometry.

use std::f64::consts::PI;

use serde::Serialize;

use super::axle::AxleRide;
use super::mass::MassBreakdown;
use crate::units::{DEG_PER_RAD, STANDARD_GRAVITY};

/// Lateral load transfer of one axle at 1 g, split by path [N per g].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AxleTransfer {
    /// Through the unsprung mass [N/g].
    pub unsprung: f64,
    /// Through the links, roll centre (geometric) [N/g].
    pub geometric: f64,
    /// Through springs, bar and tyres, by roll stiffness share (elastic) [N/g].
    pub elastic: f64,
    /// Sum of the three [N/g].
    pub total: f64,
}

/// Roll and load transfer of the whole car.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LoadTransfer {
    /// Roll axis height under the sprung CG [m].
    pub roll_axis_height: f64,
    /// Roll arm, sprung CG above the roll axis [m].
    pub roll_arm: f64,
    /// Total roll stiffness [N m/rad].
    pub roll_stiffness: f64,
    /// Roll angle per lateral acceleration [rad/(m/s^2)].
    pub roll_gradient: f64,
    /// Roll angle per g [deg/g].
    pub roll_gradient_deg_per_g: f64,
    /// Sprung-body roll frequency about the roll axis [Hz].
    pub roll_frequency: f64,
    /// Damping ratio of the body as a 1-DOF roll oscillator about the roll
    /// axis, c_roll / (2 sqrt(K_phi I_roll axis)) (dampers only) [-].
    #[serde(rename = "roll_axis_damping_ratio")]
    pub roll_damping_ratio: f64,
    /// Front share of the lateral load transfer [fraction].
    pub lltd_front: f64,
    /// Front axle's lateral transfer, by path.
    pub front: AxleTransfer,
    /// Rear axle's lateral transfer, by path.
    pub rear: AxleTransfer,
    /// Longitudinal load transfer per g, m g h / L [N/g].
    pub longitudinal_transfer: f64,
    /// Pitch angle per g of braking, nose down [deg/g].
    pub pitch_gradient_deg_per_g: f64,
}

/// Height of the roll axis under the sprung CG [m]: the line through the
/// front and rear roll centres at `rc_height` [m] (eq. 3.31),
/// h_ra = h_rf + (h_rr - h_rf) a_s / L.
pub fn roll_axis_height(m: &MassBreakdown, rc_height: [f64; 2]) -> f64 {
    rc_height[0] + (rc_height[1] - rc_height[0]) * m.sprung_cg_x / m.wheelbase
}

/// Roll and load transfer of a car with masses `m`, per-axle ride values,
/// tracks and roll centre heights [m].
pub fn load_transfer(
    m: &MassBreakdown,
    front: &AxleRide,
    rear: &AxleRide,
    track: [f64; 2],
    rc_height: [f64; 2],
) -> LoadTransfer {
    let l = m.wheelbase;
    let h_ra = roll_axis_height(m, rc_height);
    let d = m.sprung_cg_height - h_ra;
    let k_total = front.roll_stiffness + rear.roll_stiffness;
    let g = STANDARD_GRAVITY;
    let roll_gradient = m.sprung * d / k_total;
    let i_roll_axis = m.roll_inertia + m.sprung * d * d;
    let c_roll = (front.wheel_damping_roll * track[0].powi(2) + rear.wheel_damping_roll * track[1].powi(2)) / 2.0;

    let axle = |i: usize, ride: &AxleRide, h_u: f64| {
        let unsprung = ride.unsprung_mass * g * h_u / track[i];
        let geometric = ride.sprung_mass * g * rc_height[i] / track[i];
        let elastic = ride.roll_stiffness / k_total * m.sprung * g * d / track[i];
        AxleTransfer { unsprung, geometric, elastic, total: unsprung + geometric + elastic }
    };
    let front_t = axle(0, front, m.unsprung_cg_height_front);
    let rear_t = axle(1, rear, m.unsprung_cg_height_rear);

    let sprung_transfer = m.sprung * g * m.sprung_cg_height / l;
    let unsprung_transfer =
        (m.unsprung_front * m.unsprung_cg_height_front + m.unsprung_rear * m.unsprung_cg_height_rear) * g / l;
    let deflection = |ride: &AxleRide| {
        sprung_transfer / (2.0 * ride.wheel_rate_heave) + (sprung_transfer + unsprung_transfer) / (2.0 * ride.tyre_rate)
    };
    let pitch = (deflection(front) + deflection(rear)) / l;

    LoadTransfer {
        roll_axis_height: h_ra,
        roll_arm: d,
        roll_stiffness: k_total,
        roll_gradient,
        roll_gradient_deg_per_g: roll_gradient * g * DEG_PER_RAD,
        roll_frequency: (k_total / i_roll_axis).sqrt() / (2.0 * PI),
        roll_damping_ratio: c_roll / (2.0 * (k_total * i_roll_axis).sqrt()),
        lltd_front: front_t.total / (front_t.total + rear_t.total),
        front: front_t,
        rear: rear_t,
        longitudinal_transfer: m.total * g * m.cg_height / l,
        pitch_gradient_deg_per_g: pitch * DEG_PER_RAD,
    }
}
