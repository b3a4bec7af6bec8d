//! Road-wheel steer angles (steering ratio, Ackermann, toe) and camber per
//! wheel (static, with roll, with steer): the angles the tyres see.
//!
//! Ackermann: for a reference road-wheel angle delta (the angle of a
//! virtual wheel on the centreline), the geometric (100 %) Ackermann angle
//! of the wheel at lateral offset y is delta_A = atan(L tan(delta) /
//! (L - y tan(delta))), which points every front wheel at the turn centre
//! on the rear axle line (Milliken & Milliken, RCVD, ch. 19). A share p
//! gives delta_i = delta + p (delta_A - delta): 0 parallel steer, negative
//! anti-Ackermann. Toe-in turns the left wheel right: delta_i -= toe on
//! the left, += toe on the right. The rear does not steer.
//!
//! Camber (negative top-in) per wheel, with body roll phi (ISO 8855,
//! positive leaning right, i.e. in a left turn) and road-wheel steer
//! delta_i (`docs/thesis-corrections.md`, Appendix A camber):
//! - left:  camber = c0 - g_roll phi + g_steer delta_i
//! - right: camber = c0 + g_roll phi - g_steer delta_i
//!
//! so that the outer wheel gains g_roll of positive camber per unit roll and
//! the wheels lean into the turn with g_steer > 0.

use super::car::{HandlingCar, Wheel};

/// Road-wheel steer angle of each wheel [rad] for reference road-wheel
/// angle `delta` [rad], order front-left, front-right, rear-left, rear-right.
pub fn road_wheel_angles(car: &HandlingCar, delta: f64) -> [f64; 4] {
    car.wheels.map(|w| wheel_steer(car, &w, delta))
}

fn wheel_steer(car: &HandlingCar, w: &Wheel, delta: f64) -> f64 {
    let toe = car.alignment[w.axle].toe;
    let toe_steer = if w.left { -toe } else { toe };
    if w.axle == 1 {
        return toe_steer;
    }
    let tan = delta.tan();
    let l = car.wheelbase;
    let ackermann = (l * tan).atan2(l - w.y * tan);
    // atan2 keeps the angle continuous through delta = 0; a negative
    // denominator (delta past the wheel's pole) is outside any steering range.
    delta + car.ackermann * (ackermann - delta) + toe_steer
}

/// Camber of each wheel [rad] (negative top-in) at body roll `roll` [rad]
/// and road-wheel steer angles `steer` [rad].
pub fn cambers(car: &HandlingCar, roll: f64, steer: &[f64; 4]) -> [f64; 4] {
    let mut out = [0.0; 4];
    for (i, w) in car.wheels.iter().enumerate() {
        let al = &car.alignment[w.axle];
        let side = if w.left { -1.0 } else { 1.0 };
        // The static toe is part of `steer`; camber with steer follows the
        // steering input only.
        let steer_input = steer[i] - if w.left { -al.toe } else { al.toe };
        out[i] = al.static_camber + side * (al.camber_gain_roll * roll - al.camber_gain_steer * steer_input);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::{EMBEDDED_DEFAULT, parse_setup};

    fn car(ackermann: f64) -> HandlingCar {
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let mut car = HandlingCar::with_tyres(&crate::kinematics::resolve(&setup).unwrap(), [None, None]).unwrap();
        car.ackermann = ackermann;
        car.alignment = [Default::default(); 2];
        car
    }

    /// Full Ackermann: both front wheels' normals meet on the rear axle
    /// line at the same point (independent check by intersection: each
    /// wheel at (x_f, y) pointing at delta_i has its turn centre at
    /// y_c = y + L / tan(delta_i) on the rear axle).
    #[test]
    fn full_ackermann_wheels_share_a_turn_centre() {
        let c = car(1.0);
        let s = road_wheel_angles(&c, 0.2);
        let centre = |i: usize| c.wheels[i].y + c.wheelbase / s[i].tan();
        // Relative 1e-12: a few roundings of tan/atan.
        assert!((centre(0) - centre(1)).abs() < 1e-12 * centre(0).abs(), "{} {}", centre(0), centre(1));
        assert!(s[0] > 0.2 && s[1] < 0.2, "inner (left) wheel steers more in a left turn");
        assert_eq!(s[2], 0.0);
    }

    #[test]
    fn parallel_steer_and_toe() {
        let mut c = car(0.0);
        c.alignment[0].toe = 0.01;
        c.alignment[1].toe = 0.002;
        let s = road_wheel_angles(&c, 0.1);
        assert_eq!(s, [0.1 - 0.01, 0.1 + 0.01, -0.002, 0.002]);
    }

    /// Wheels rigid on the body (g_roll = 1): with body roll phi both wheel
    /// tops tilt by phi to the right, so the left wheel's camber falls by
    /// phi and the right one's rises by phi.
    #[test]
    fn camber_with_roll_follows_a_rigid_body() {
        let mut c = car(0.0);
        c.alignment[0].static_camber = -0.02;
        c.alignment[0].camber_gain_roll = 1.0;
        let k = cambers(&c, 0.03, &[0.0; 4]);
        assert!((k[0] - (-0.05)).abs() < 1e-15 && (k[1] - 0.01).abs() < 1e-15, "{k:?}");
        assert_eq!(k[2], 0.0);
    }
}
