//! Vehicle–bridge interaction against independent solutions: Frýba's
//! series for a moving force, a modal-superposition model of the moving
//! sprung mass integrated by RK4, and the ride-dynamics module's own
//! simulation for a rigid bridge.

use std::f64::consts::PI;

use setupbench::bridge::{Beam, Bridge, BridgeDamping, Crossing, RoadPath, TwoWheel, Vehicle, simulate};
use setupbench::dynamics::{Corner, RoadInputs, TimeOptions, simulate as ride_simulate};
use setupbench::road::RoadClass;
use setupbench::units::STANDARD_GRAVITY;

/// Yang & Yau's benchmark bridge (Yang, Yau & Wu, *Vehicle–Bridge
/// Interaction Dynamics*, 2004, §2.6 / Yang & Yau 1997): L = 25 m,
/// EI = 2.87e9 N m^2, m = 2303 kg/m; f_1 = 2.81 Hz, v_cr = 2 f_1 L = 140.7 m/s.
fn yang_yau_beam(elements: usize) -> Beam {
    Beam::new(25.0, 2.87e9, 2303.0, elements).unwrap()
}

fn undamped(beam: Beam) -> Bridge {
    Bridge::new(beam, BridgeDamping::uniform(0.0)).unwrap()
}

fn crossing(speed: f64, exit: f64, time_step: f64) -> Crossing {
    Crossing { speed, approach: 0.0, exit, gravity: true, self_weight: false, time_step: Some(time_step) }
}

/// Frýba's series for a constant force P moving at speed v over a simply
/// supported undamped beam at rest (Frýba, *Vibration of Solids and
/// Structures under Moving Loads*, 1972/1999, ch. 1, §1.3, the series
/// solution for a constant force, undamped). Derivation: with w = sum_j q_j(t) sin(j pi x / L) the
/// modal equations are q_j'' + omega_j^2 q_j = (2 P / (m L)) sin(j Omega t),
/// Omega = pi v / L, omega_j = j^2 omega_1, so with zero initial conditions
///
///   q_j = w0 / (j^2 (j^2 - alpha^2)) [sin(j Omega t) - (alpha / j) sin(omega_j t)],
///   w0 = 2 P L^3 / (pi^4 EI),  alpha = Omega / omega_1 = v / v_cr,
///
/// and for j = 1 at alpha = 1 the resonant limit q_1 = (w0/2)(sin wt - w t cos w t).
/// After the force leaves (t > L / v) each mode vibrates freely from its
/// state at t = L / v. Downward positive.
fn fryba_midspan(beam: &Beam, force: f64, speed: f64, t: f64, modes: usize) -> f64 {
    let (l, ei, m) = (beam.length, beam.flexural_rigidity, beam.mass_per_length);
    let omega_1 = (PI / l).powi(2) * (ei / m).sqrt();
    let big_omega = PI * speed / l;
    let alpha = big_omega / omega_1;
    let w0 = 2.0 * force * l.powi(3) / (PI.powi(4) * ei);
    let t1 = l / speed;
    let mut w = 0.0;
    for j in 1..=modes {
        let jf = j as f64;
        let omega_j = jf * jf * omega_1;
        // q and q' during the forced phase.
        let forced = |t: f64| -> (f64, f64) {
            if j == 1 && (alpha - 1.0).abs() < 1e-12 {
                let a = w0 / 2.0;
                (
                    a * ((omega_j * t).sin() - omega_j * t * (omega_j * t).cos()),
                    a * omega_j * omega_j * t * (omega_j * t).sin(),
                )
            } else {
                let a = w0 / (jf * jf * (jf * jf - alpha * alpha));
                let q = a * ((jf * big_omega * t).sin() - alpha / jf * (omega_j * t).sin());
                let qd = a * (jf * big_omega * (jf * big_omega * t).cos() - alpha / jf * omega_j * (omega_j * t).cos());
                (q, qd)
            }
        };
        let q = if t <= t1 {
            forced(t).0
        } else {
            let (q1, qd1) = forced(t1);
            q1 * (omega_j * (t - t1)).cos() + qd1 / omega_j * (omega_j * (t - t1)).sin()
        };
        w += q * (jf * PI / 2.0).sin();
    }
    w
}

/// The FE midspan history of a moving force matches Frýba's series within
/// 1 % of the static deflection P L^3 / (48 EI), during the crossing and for
/// one period of free vibration after it, at speed parameters 0.1, 0.5 and
/// 1.0 (critical). Tolerance budget: 20 elements put mode 1 within 2e-6 of
/// the exact frequency; dt = T1 / 200 gives the average-acceleration period
/// error (omega dt)^2 / 12 = 8e-5 on mode 1, a phase drift below 3e-3 rad over
/// the slowest crossing; the series is summed over 200 modes (the tail is
/// below 1e-7 w0); the remaining error is the FE beam's unresolved high
/// modes (kHz) that the point load excites as it crosses the nodes.
/// Observed worst errors: 1.2e-3, 3.1e-3 and 2.2e-3 of the static deflection.
#[test]
fn moving_force_matches_frybas_series() {
    let beam = yang_yau_beam(20);
    let bridge = undamped(beam);
    let force = 100e3;
    let vehicle = Vehicle::force(force).unwrap();
    let f1 = bridge.frequencies[0];
    let w_static = force * beam.length.powi(3) / (48.0 * beam.flexural_rigidity);
    for alpha in [0.1, 0.5, 1.0] {
        let speed = alpha * 2.0 * f1 * beam.length;
        let period = 1.0 / f1;
        let c = crossing(speed, speed * period, period / 200.0);
        let h = simulate(&bridge, &vehicle, &RoadPath::smooth(), &c).unwrap();
        let worst = h
            .time
            .iter()
            .zip(&h.displacement[1])
            .map(|(t, w)| (-w - fryba_midspan(&beam, force, speed, *t, 200)).abs())
            .fold(0.0, f64::max);
        assert!(worst < 0.01 * w_static, "alpha {alpha}: worst error {:.2e} of static", worst / w_static);
    }
}

/// An independent model of the moving sprung mass: the beam by its exact
/// modes sin(j pi x / L) (modal mass m L / 2), the vehicle mass m_v on a
/// spring k_v and damper c_v whose foot rides on the deck, integrated with
/// classical RK4. State (z, z', q_j, q_j'), z from static equilibrium,
/// upward positive; the spring's compression is Delta = w(x_v, t) - z with
/// dDelta/dt = sum_j (q_j' sin + q_j (j pi v / L) cos) - z'; the contact
/// load F = m_v g + k_v Delta + c_v Delta' pushes the deck down by F.
struct ModalSprungMass {
    beam: Beam,
    mass: f64,
    stiffness: f64,
    damping: f64,
    speed: f64,
    modes: usize,
}

impl ModalSprungMass {
    fn derivative(&self, t: f64, y: &[f64]) -> Vec<f64> {
        let (l, m) = (self.beam.length, self.beam.mass_per_length);
        let x = self.speed * t;
        let on = (0.0..=l).contains(&x);
        let omega_1 = (PI / l).powi(2) * (self.beam.flexural_rigidity / m).sqrt();
        let (mut w, mut wd) = (0.0, 0.0);
        if on {
            for j in 0..self.modes {
                let k = (j + 1) as f64 * PI / l;
                w += y[2 + 2 * j] * (k * x).sin();
                wd += y[3 + 2 * j] * (k * x).sin() + y[2 + 2 * j] * k * self.speed * (k * x).cos();
            }
        }
        let delta = w - y[0];
        let delta_rate = wd - y[1];
        let force = self.mass * STANDARD_GRAVITY + self.stiffness * delta + self.damping * delta_rate;
        let mut d = vec![0.0; y.len()];
        d[0] = y[1];
        d[1] = (self.stiffness * delta + self.damping * delta_rate) / self.mass;
        for j in 0..self.modes {
            let jf = (j + 1) as f64;
            let omega = jf * jf * omega_1;
            let modal_force = if on { -force * (jf * PI * x / l).sin() } else { 0.0 };
            d[2 + 2 * j] = y[3 + 2 * j];
            d[3 + 2 * j] = -omega * omega * y[2 + 2 * j] + modal_force / (m * l / 2.0);
        }
        d
    }

    /// (time, midspan displacement, vehicle displacement) every `every` RK4 steps of `dt`.
    fn run(&self, duration: f64, dt: f64, every: usize) -> Vec<(f64, f64, f64)> {
        let mut y = vec![0.0; 2 + 2 * self.modes];
        let midspan =
            |y: &[f64]| (0..self.modes).map(|j| y[2 + 2 * j] * ((j + 1) as f64 * PI / 2.0).sin()).sum::<f64>();
        let mut out = vec![(0.0, 0.0, 0.0)];
        let steps = (duration / dt).round() as usize;
        for i in 0..steps {
            let t = i as f64 * dt;
            let add = |a: &[f64], b: &[f64], s: f64| a.iter().zip(b).map(|(a, b)| a + s * b).collect::<Vec<_>>();
            let k1 = self.derivative(t, &y);
            let k2 = self.derivative(t + dt / 2.0, &add(&y, &k1, dt / 2.0));
            let k3 = self.derivative(t + dt / 2.0, &add(&y, &k2, dt / 2.0));
            let k4 = self.derivative(t + dt, &add(&y, &k3, dt));
            for n in 0..y.len() {
                y[n] += dt / 6.0 * (k1[n] + 2.0 * k2[n] + 2.0 * k3[n] + k4[n]);
            }
            if (i + 1) % every == 0 {
                out.push(((i + 1) as f64 * dt, midspan(&y), y[0]));
            }
        }
        out
    }
}

/// Yang & Yau's moving sprung mass: m_v = 5750 kg, k_v = 1595 kN/m at
/// 100 km/h (their c_v = 0, and a damped variant to exercise the
/// contact-rate terms), compared with the modal model: midspan and vehicle
/// displacement within 1 % of their largest magnitudes over the crossing.
/// Budget: the modal model keeps 12 modes (the 13th's static share is
/// 13^-4 = 3.5e-5 of the first) and RK4 at 1e-4 s (error ~ (omega_12 dt)^4 /
/// 120 = 1e-5 on mode 12); the FE run uses 20 elements and dt = 1e-3 s
/// (period error 3e-5 on both the 2.8 Hz bridge and the 2.65 Hz vehicle).
#[test]
fn moving_sprung_mass_matches_an_independent_modal_model() {
    let beam = yang_yau_beam(20);
    let bridge = undamped(beam);
    let speed = 100.0 / 3.6;
    let (m, k): (f64, f64) = (5750.0, 1595e3);
    for c_v in [0.0, 2.0 * 0.1 * (k * m).sqrt()] {
        let vehicle = Vehicle::sprung_mass(m, k, c_v).unwrap();
        let dt = 1e-3;
        let h = simulate(&bridge, &vehicle, &RoadPath::smooth(), &crossing(speed, 0.0, dt)).unwrap();
        let reference = ModalSprungMass { beam, mass: m, stiffness: k, damping: c_v, speed, modes: 12 };
        let rk = reference.run(beam.length / speed, dt / 10.0, 10);
        let n = rk.len().min(h.time.len());
        assert!(n > 850, "compared {n} samples");
        let bridge_scale = rk[..n].iter().map(|r| r.1.abs()).fold(0.0, f64::max);
        let vehicle_scale = rk[..n].iter().map(|r| r.2.abs()).fold(0.0, f64::max);
        let vehicle_fe = &h.body_displacement;
        for i in 0..n {
            assert!((h.time[i] - rk[i].0).abs() < 1e-9);
            let eb = (h.displacement[1][i] - rk[i].1).abs() / bridge_scale;
            let ev = (vehicle_fe[i] - rk[i].2).abs() / vehicle_scale;
            assert!(eb < 0.01 && ev < 0.01, "c {c_v}, t {}: bridge {eb:.2e}, vehicle {ev:.2e}", h.time[i]);
        }
    }
}

fn sprung_mass_run(bridge: &Bridge, vehicle: &Vehicle, dt: f64) -> (Vec<f64>, Vec<f64>) {
    let c = crossing(100.0 / 3.6, 0.0, dt);
    let h = simulate(bridge, vehicle, &RoadPath::smooth(), &c).unwrap();
    (h.displacement[1].clone(), h.body_displacement.clone())
}

/// Largest difference between a history and a finer one sampled `stride` times as often.
fn difference(coarse: &[f64], fine: &[f64], stride: usize) -> f64 {
    (0..coarse.len())
        .filter(|i| i * stride < fine.len())
        .map(|i| (coarse[i] - fine[i * stride]).abs())
        .fold(0.0, f64::max)
}

/// Convergence of the sprung-mass run (no reference needed: successive
/// refinements). Time: halving dt 2e-3 -> 1e-3 -> 5e-4 -> 2.5e-4 cuts the
/// change of the vehicle's displacement by 4 (second order; 3.5..4.5 allows
/// the pre-asymptotic share). The midspan displacement also carries the FE
/// beam's highest modes (kHz with 20 elements), which no dt here resolves
/// and which average acceleration neither damps nor resolves; its changes
/// still fall by more than 2 per halving (observed 2.5-2.6; with 2 elements,
/// whose modes dt does resolve, it reaches the ratio 4). Mesh: 10 -> 20 -> 40
/// elements changes the midspan history less each time, the 20/40 change
/// below 0.1 % of the response.
#[test]
fn moving_sprung_mass_converges_with_time_step_and_mesh() {
    let vehicle = Vehicle::sprung_mass(5750.0, 1595e3, 0.0).unwrap();
    let bridge = undamped(yang_yau_beam(20));
    let runs: Vec<(Vec<f64>, Vec<f64>)> =
        [2e-3, 1e-3, 5e-4, 2.5e-4].iter().map(|dt| sprung_mass_run(&bridge, &vehicle, *dt)).collect();
    for i in 0..2 {
        let body = difference(&runs[i].1, &runs[i + 1].1, 2) / difference(&runs[i + 1].1, &runs[i + 2].1, 2);
        let midspan = difference(&runs[i].0, &runs[i + 1].0, 2) / difference(&runs[i + 1].0, &runs[i + 2].0, 2);
        assert!((3.5..4.5).contains(&body), "vehicle time-step ratio {body}");
        assert!(midspan > 2.0, "midspan time-step ratio {midspan}");
    }
    let m20 = &runs[1].0;
    let scale = m20.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let m10 = sprung_mass_run(&undamped(yang_yau_beam(10)), &vehicle, 1e-3).0;
    let m40 = sprung_mass_run(&undamped(yang_yau_beam(40)), &vehicle, 1e-3).0;
    let (e1, e2) = (difference(&m10, m20, 1), difference(m20, &m40, 1));
    assert!(e2 < e1 && e2 < 1e-3 * scale, "mesh changes {e1:.2e} then {e2:.2e} of {scale:.2e}");
}

struct PathInputs<'a> {
    road: &'a RoadPath,
    speed: f64,
}

impl RoadInputs for PathInputs<'_> {
    fn at(&self, corner: &Corner, t: f64) -> (f64, f64) {
        let (h, slope) = self.road.at(self.speed * t - corner.behind_front_axle);
        (h, self.speed * slope)
    }
}

/// With a rigid bridge (EI = 1e20 N m^2: the static deflection under the
/// 203 kN vehicle is 1e-12 m against a millimetre road) the two-wheel
/// vehicle's body and pitch accelerations and tyre loads equal those of
/// `dynamics::simulate` of the same ride model on the same road
/// (class A, seed 1), sample by sample, to 1e-6 of their peaks: the only
/// differences are the 1e-12 m deck and round-off of the two solvers.
#[test]
fn rigid_bridge_reproduces_the_ride_module() {
    let beam = Beam::new(30.0, 1e20, 5000.0, 10).unwrap();
    let bridge = Bridge::new(beam, BridgeDamping::uniform(0.02)).unwrap();
    let vehicle = Vehicle::two_wheel(&TwoWheel::TABLE_2_3).unwrap();
    let speed = 100.0 / 3.6;
    let road = RoadPath::iso(RoadClass::A, 1, 80.0, 5.0).unwrap();
    let c = Crossing { speed, approach: 20.0, exit: 10.0, gravity: true, self_weight: true, time_step: Some(1e-3) };
    let h = simulate(&bridge, &vehicle, &road, &c).unwrap();
    // The ride module lets a tyre lift off, the coupled model keeps contact:
    // compare where both hold (on class C at 100 km/h this heavy vehicle's
    // wheels do leave the road, which the coupled run reports as contact_lost).
    assert!(h.contact_force.iter().flatten().all(|f| *f > 0.0));
    let model = vehicle.model().unwrap();
    let duration = h.time[h.time.len() - 1];
    let ride = ride_simulate(
        model,
        &PathInputs { road: &road, speed },
        &TimeOptions { duration, max_step: 1e-3, warmup: 0.0 },
    )
    .unwrap();
    assert_eq!(ride.dt, 1e-3);
    let n = ride.time.len().min(h.time.len());
    assert!(n + 1 >= h.time.len());
    let close = |a: &[f64], b: &[f64], what: &str| {
        let scale = a[..n].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let worst = (0..n).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max);
        assert!(scale > 0.0 && worst < 1e-6 * scale, "{what}: {worst:.3e} of {scale:.3e}");
    };
    close(&ride.body_accel, &h.body_accel, "body acceleration");
    close(&ride.pitch_accel, &h.pitch_accel, "pitch acceleration");
    for (i, corner) in model.corners.iter().enumerate() {
        let dynamic: Vec<f64> = h.contact_force[i].iter().map(|f| f - corner.static_load).collect();
        close(&ride.tyre_load[i], &dynamic, corner.name);
    }
}
