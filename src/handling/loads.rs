//! Steady-state wheel loads and body attitude under lateral and
//! longitudinal acceleration, with aero downforce (thesis section 3.5,
//! eqs. 3.52-3.59, as implemented per axle in `ride::load_transfer`).
//!
//! - lateral: each axle's transfer dW_i = (a_y / g) (unsprung + geometric +
//!   elastic) per g from the ride report; the left wheels lose it in a left
//!   turn (a_y > 0): F_z,left = W_i/2 ... - dW_i, F_z,right = ... + dW_i.
//!   Summed as dW_f t_f + dW_r t_r it is m a_y h exactly for any roll
//!   stiffness split.
//! - longitudinal (eq. 3.59): dW_x = m a_x h / L, taken off the front axle
//!   and put on the rear (half per wheel) under positive a_x.
//! - aero: D = 1/2 rho CLA V^2, a share `front_balance` on the front axle.
//! - roll angle phi = (roll gradient) a_y (ISO 8855, positive leaning right).
//! - pitch angle (positive nose down): the front and rear body heights move
//!   by the sprung transfer through the springs, reduced by the anti share,
//!   plus the whole transfer through the tyres:
//!   z_f = (1 - anti_f) m_s h_s a_x / (2 L WR_f) + m h a_x / (2 L K_tf),
//!   z_r = -(same with r); theta = (z_f - z_r) / L with the sign of -a_x for
//!   nose down under braking. With no anti-geometry this is the ride
//!   report's pitch gradient.
//! - anti percentages (Milliken & Milliken, RCVD ch. 17, outboard brakes
//!   and hub drive: the line from the contact patch to the side-view
//!   instant centre): braking, anti-dive = tan(theta_f) (L/h) s_bf and
//!   anti-lift = tan(theta_r) (L/h) (1 - s_bf); driving, anti-squat =
//!   tan(theta_r) (L/h) (1 - s_df) and front anti-lift = tan(theta_f) (L/h)
//!   s_df. Each is the share of that axle's sprung transfer carried by the
//!   links instead of the springs.
//!
//! - wheel lift: an axle's transfer cannot exceed its inner wheel's load;
//!   the roll moment it cannot carry moves to the other axle (rigid
//!   chassis), so the transfers' moments still sum to m a_y h; when neither
//!   axle can carry it the car rolls over (no steady state).
//!
//! Not modelled: the CG's lateral shift with roll, aero ride-height and
//! pitch changes; a wheel unloaded by longitudinal transfer alone is taken
//! at zero load.

use serde::Serialize;

use super::car::{HandlingCar, WHEEL_NAMES};
use super::wheel_angles::cambers;
use crate::ride::AxleTransfer;
use crate::units::STANDARD_GRAVITY;

/// Anti-geometry shares in the present manoeuvre [fraction].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AntiShares {
    /// Front: anti-dive under braking, anti-lift under drive [fraction].
    pub front: f64,
    /// Rear: anti-lift under braking, anti-squat under drive [fraction].
    pub rear: f64,
}

/// Wheel loads and attitude at one steady state.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LoadState {
    /// Lateral acceleration, positive in a left turn [m/s^2].
    pub ay: f64,
    /// Longitudinal acceleration, positive when accelerating [m/s^2].
    pub ax: f64,
    /// Speed [m/s].
    pub speed: f64,
    /// Vertical load of each wheel, front-left, front-right, rear-left,
    /// rear-right [N]; zero when that wheel has lifted.
    pub wheel_loads: [f64; 4],
    /// Lateral transfer of the front axle at this a_y, by path, before
    /// any wheel lift (the linear split) [N].
    pub front_lateral: AxleTransfer,
    /// Lateral transfer of the rear axle at this a_y, by path [N].
    pub rear_lateral: AxleTransfer,
    /// Longitudinal transfer m a_x h / L, onto the rear axle [N].
    pub longitudinal_transfer: f64,
    /// Aero downforce on the front axle [N].
    pub downforce_front: f64,
    /// Aero downforce on the rear axle [N].
    pub downforce_rear: f64,
    /// Body roll, positive leaning right (left turn) [rad].
    pub roll: f64,
    /// Body pitch, positive nose down [rad].
    pub pitch: f64,
    /// Camber of each wheel at zero steer, negative top-in [rad].
    pub camber: [f64; 4],
    /// Anti shares in force, when the setup gives anti-geometry.
    pub anti: Option<AntiShares>,
    /// Lateral transfer each axle carries, with wheel lift, front and rear [N].
    pub lateral_transfer: [f64; 2],
    /// An inner wheel has lifted (its load is zero).
    pub wheel_lift: bool,
    /// Both axles' inner wheels lifted with roll moment left over: no
    /// steady state (the car rolls over).
    pub rollover: bool,
}

impl LoadState {
    /// Rows `(wheel, load)` for tables.
    pub fn wheel_rows(&self) -> impl Iterator<Item = (&'static str, f64)> + '_ {
        WHEEL_NAMES.iter().copied().zip(self.wheel_loads)
    }
}

fn scaled(t: &AxleTransfer, k: f64) -> AxleTransfer {
    AxleTransfer { unsprung: t.unsprung * k, geometric: t.geometric * k, elastic: t.elastic * k, total: t.total * k }
}

impl HandlingCar {
    /// Aero downforce (front, rear) at `speed` [m/s] [N].
    pub fn downforce(&self, speed: f64) -> (f64, f64) {
        self.aero.map_or((0.0, 0.0), |ae| {
            let d = 0.5 * ae.air_density * ae.cla * speed * speed;
            (d * ae.front_balance, d * (1.0 - ae.front_balance))
        })
    }

    /// Vertical loads of the four wheels [N] at lateral acceleration `ay`,
    /// longitudinal `ax` [m/s^2] and `speed` [m/s], and whether the car
    /// would roll over (the inner wheels of both axles lifted with roll
    /// moment left over); the inner-loop form of [`HandlingCar::load_state`].
    pub fn wheel_loads(&self, ay: f64, ax: f64, speed: f64) -> ([f64; 4], bool) {
        let (df, dr) = self.downforce(speed);
        let lon = self.pitch.total_transfer_per_ax * ax / 2.0;
        let base = [self.static_wheel_load[0] + df / 2.0 - lon, self.static_wheel_load[1] + dr / 2.0 + lon];
        let (lat, rollover) = self.lateral_transfer(ay, base);
        ([base[0] - lat[0], base[0] + lat[0], base[1] - lat[1], base[1] + lat[1]], rollover)
    }

    /// Lateral transfer of each axle [N] (positive onto the right wheels)
    /// with wheel lift: an axle cannot transfer more than its inner wheel's
    /// load `base` [N]; the roll moment it cannot carry goes to the other
    /// axle through the (rigid) chassis. `true` when neither axle can take
    /// it: the car rolls over.
    fn lateral_transfer(&self, ay: f64, base: [f64; 2]) -> ([f64; 2], bool) {
        let k = ay / STANDARD_GRAVITY;
        let sign = if ay < 0.0 { -1.0 } else { 1.0 };
        let mut dw =
            [(self.lateral_transfer_per_g[0].total * k).abs(), (self.lateral_transfer_per_g[1].total * k).abs()];
        let cap = [base[0].max(0.0), base[1].max(0.0)];
        let t = self.track;
        let mut rollover = false;
        for (i, j) in [(0, 1), (1, 0)] {
            let excess = dw[i] - cap[i];
            if excess > 0.0 {
                dw[i] = cap[i];
                dw[j] += excess * t[i] / t[j];
                if dw[j] > cap[j] {
                    dw[j] = cap[j];
                    rollover = true;
                }
            }
        }
        ([sign * dw[0], sign * dw[1]], rollover)
    }

    /// Body roll [rad] at lateral acceleration `ay` [m/s^2].
    pub fn roll_angle(&self, ay: f64) -> f64 {
        self.roll_gradient * ay
    }

    /// Anti shares at longitudinal acceleration `ax` [m/s^2], if geometry is given.
    pub fn anti_shares(&self, ax: f64) -> Option<AntiShares> {
        let g = self.anti?;
        let scale = self.wheelbase / self.cg_height;
        Some(if ax < 0.0 {
            AntiShares {
                front: g.front_slope * scale * g.brake_front_share,
                rear: g.rear_slope * scale * (1.0 - g.brake_front_share),
            }
        } else {
            AntiShares {
                front: g.front_slope * scale * g.drive_front_share,
                rear: g.rear_slope * scale * (1.0 - g.drive_front_share),
            }
        })
    }

    /// Body pitch, positive nose down [rad], at `ax` [m/s^2].
    pub fn pitch_angle(&self, ax: f64) -> f64 {
        let p = &self.pitch;
        let anti = self.anti_shares(ax).map_or([0.0, 0.0], |s| [s.front, s.rear]);
        let rise = |i: usize| {
            (1.0 - anti[i]) * p.sprung_transfer_per_ax * ax / (2.0 * p.wheel_rate[i])
                + p.total_transfer_per_ax * ax / (2.0 * p.tyre_rate[i])
        };
        // Under a_x > 0 the front rises by rise(0) and the rear sinks by rise(1): nose up.
        -(rise(0) + rise(1)) / self.wheelbase
    }

    /// Wheel loads, transfers by part, roll, pitch and camber at `ay`, `ax`
    /// [m/s^2] and `speed` [m/s].
    pub fn load_state(&self, ay: f64, ax: f64, speed: f64) -> LoadState {
        let (wheel_loads, rollover) = self.wheel_loads(ay, ax, speed);
        let (downforce_front, downforce_rear) = self.downforce(speed);
        let roll = self.roll_angle(ay);
        let steer = super::wheel_angles::road_wheel_angles(self, 0.0);
        let k = ay / STANDARD_GRAVITY;
        LoadState {
            ay,
            ax,
            speed,
            wheel_loads,
            front_lateral: scaled(&self.lateral_transfer_per_g[0], k),
            rear_lateral: scaled(&self.lateral_transfer_per_g[1], k),
            longitudinal_transfer: self.pitch.total_transfer_per_ax * ax,
            downforce_front,
            downforce_rear,
            roll,
            pitch: self.pitch_angle(ax),
            camber: cambers(self, roll, &steer),
            anti: self.anti_shares(ax),
            lateral_transfer: [(wheel_loads[1] - wheel_loads[0]) / 2.0, (wheel_loads[3] - wheel_loads[2]) / 2.0],
            wheel_lift: wheel_loads.iter().any(|&f| f <= 0.0),
            rollover,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::handling::car::AntiSi;
    use crate::ride::ride_report;
    use crate::setup::{DecoupledSuspension, EMBEDDED_DEFAULT, Setup, Suspension, parse_setup};
    use crate::units::{DEG_PER_RAD, Stiffness};

    fn fsae() -> Setup {
        parse_setup(EMBEDDED_DEFAULT, "t").unwrap()
    }

    fn car(setup: &Setup) -> HandlingCar {
        HandlingCar::with_tyres(&crate::kinematics::resolve(setup).unwrap(), [None, None]).unwrap()
    }

    /// Table 3.1 car (tracks 1.22 / 1.18 m): the transfers' moments sum to
    /// m a_y h for any front roll spring; with both tracks set equal the
    /// transfers themselves sum to m a_y h / t. Relative 1e-12: a handful
    /// of roundings.
    #[test]
    fn lateral_transfer_totals_are_m_ay_h_over_t_for_any_roll_split() {
        let ay = 1.5 * STANDARD_GRAVITY;
        for roll_spring in [2_000.0, 15_000.0, 80_000.0, 400_000.0] {
            let mut setup = fsae();
            if let Suspension::Decoupled(DecoupledSuspension { roll_spring: k, .. }) = &mut setup.front.suspension {
                *k = Stiffness::new(roll_spring);
            }
            let c = car(&setup);
            let s = c.load_state(ay, 0.0, 0.0);
            let moment = s.front_lateral.total * c.track[0] + s.rear_lateral.total * c.track[1];
            let expected = 208.0 * ay * 0.28;
            assert!((moment - expected).abs() < 1e-12 * expected, "{moment} vs {expected}");

            setup.rear.track = setup.front.track;
            let c = car(&setup);
            let s = c.load_state(ay, 0.0, 0.0);
            let expected = 208.0 * ay * 0.28 / 1.22;
            let total = s.front_lateral.total + s.rear_lateral.total;
            assert!((total - expected).abs() < 1e-12 * expected, "{total} vs {expected}");
            // The wheels see it: right minus left over two.
            let seen = (s.wheel_loads[1] - s.wheel_loads[0] + s.wheel_loads[3] - s.wheel_loads[2]) / 2.0;
            assert!((seen - expected).abs() < 1e-12 * expected);
        }
    }

    /// Loads sum to the weight plus the downforce, under any accelerations;
    /// the downforce is 1/2 rho CLA V^2 by hand: 0.5 x 1.225 x 3 x 20^2 = 735 N.
    #[test]
    fn wheel_loads_sum_to_weight_plus_downforce() {
        let mut setup = fsae();
        setup.aero = Some(crate::setup::Aero {
            cla: crate::units::Ratio::new(3.0),
            front_balance: crate::units::Fraction::new(0.4),
            air_density: None,
        });
        let c = car(&setup);
        let weight = 208.0 * STANDARD_GRAVITY;
        for (ay, ax, v) in [(0.0, 0.0, 0.0), (14.0, -9.0, 20.0), (-7.0, 5.0, 35.0)] {
            let sum: f64 = c.wheel_loads(ay, ax, v).0.iter().sum();
            let expected = weight + 0.5 * 1.225 * 3.0 * v * v;
            assert!((sum - expected).abs() < 1e-9 * expected, "{sum} vs {expected}");
        }
        let (f, r) = c.downforce(20.0);
        assert!((f - 0.4 * 735.0).abs() < 1e-9 && (r - 0.6 * 735.0).abs() < 1e-9);
        // Braking moves m a_x h / L from the rear axle to the front.
        let l = c.wheel_loads(0.0, -9.0, 0.0).0;
        let transfer = (l[0] + l[1]) - weight * c.b / c.wheelbase;
        assert!((transfer - 208.0 * 9.0 * 0.28 / 1.53).abs() < 1e-9);
    }

    /// Without anti-geometry the pitch angle is the ride report's pitch
    /// gradient; roll is the ride report's roll gradient.
    #[test]
    fn attitude_matches_ride_gradients() {
        let setup = fsae();
        let ride = ride_report(&crate::kinematics::resolve(&setup).unwrap()).unwrap();
        let c = car(&setup);
        let s = c.load_state(STANDARD_GRAVITY, -STANDARD_GRAVITY, 0.0);
        assert!((s.pitch * DEG_PER_RAD - ride.pitch_gradient_deg_per_g).abs() < 1e-12);
        assert!((s.roll * DEG_PER_RAD - ride.roll_gradient_deg_per_g).abs() < 1e-12);
        assert!(s.roll > 0.0 && s.pitch > 0.0, "left turn leans right; braking dives");
    }

    /// Anti-dive by hand: instant centre 0.1 m up, 1.0 m back, L/h =
    /// 1.53/0.28, 60 % front braking: 0.1 x 5.4643 x 0.6 = 32.79 %. 100 %
    /// anti at both axles leaves only the tyres to pitch the car.
    #[test]
    fn anti_dive_percentage_and_full_anti() {
        let mut c = car(&fsae());
        c.anti = Some(AntiSi { front_slope: 0.1, rear_slope: 0.05, brake_front_share: 0.6, drive_front_share: 0.0 });
        let s = c.anti_shares(-5.0).unwrap();
        assert!((s.front - 0.1 * 1.53 / 0.28 * 0.6).abs() < 1e-12);
        assert!((s.rear - 0.05 * 1.53 / 0.28 * 0.4).abs() < 1e-12);
        let plain = car(&fsae()).pitch_angle(-5.0);
        assert!(c.pitch_angle(-5.0) < plain && c.pitch_angle(-5.0) > 0.0);
        let h = 0.28 / 1.53;
        c.anti =
            Some(AntiSi { front_slope: h / 0.5, rear_slope: h / 0.5, brake_front_share: 0.5, drive_front_share: 0.0 });
        let tyres_only = 208.0 * 0.28 * 5.0 / (2.0 * 1.53) * (1.0 / c.pitch.tyre_rate[0] + 1.0 / c.pitch.tyre_rate[1]);
        assert!((c.pitch_angle(-5.0) - tyres_only / 1.53).abs() < 1e-15);
    }

    /// Past the front inner wheel's lift the front transfer stays at the
    /// inner wheel's static load and the rest of m a_y h goes to the rear;
    /// past t / (2 h) (about 2.1 g here, rigid body, no lift on either axle
    /// before that except by the split) the car rolls over.
    #[test]
    fn wheel_lift_moves_the_roll_moment_to_the_other_axle() {
        let mut setup = fsae();
        if let Suspension::Decoupled(d) = &mut setup.front.suspension {
            d.roll_spring = Stiffness::new(200_000.0);
        }
        let c = car(&setup);
        let ay = 1.8 * STANDARD_GRAVITY;
        let s = c.load_state(ay, 0.0, 0.0);
        assert!(s.front_lateral.total > c.static_wheel_load[0], "the linear split would lift the front");
        assert_eq!(s.wheel_loads[0], 0.0);
        assert!(s.wheel_lift && !s.rollover);
        let moment = s.lateral_transfer[0] * c.track[0] + s.lateral_transfer[1] * c.track[1];
        let expected = 208.0 * ay * 0.28;
        assert!((moment - expected).abs() < 1e-12 * expected, "{moment} vs {expected}");
        let sum: f64 = s.wheel_loads.iter().sum();
        assert!((sum - 208.0 * STANDARD_GRAVITY).abs() < 1e-9);
        assert!(c.load_state(2.3 * STANDARD_GRAVITY, 0.0, 0.0).rollover);
    }
}
