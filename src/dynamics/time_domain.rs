//! Time-domain ride simulation at constant speed: the model's suspension
//! (linear springs and dampers) plus nonlinear force elements, integrated by
//! Newmark average acceleration with Newton iterations
//! ([`super::newmark`]).
//!
//! Force elements, about static equilibrium:
//! - damper: its own force-velocity curve F(v) at damper velocity
//!   v = direction . x' (the setup's curve, or its linear coefficient), less
//!   F(0) (a gas force is a preload, part of the static equilibrium), with
//!   tangent F'(v) in the Newton iteration;
//! - tyre: total load F = F0 + k_t (r - z_u) + c_t (r' - z_u'), which cannot
//!   pull: F is clipped at zero (lift-off) and the wheel sees F - F0;
//! - bump stop: when the suspension compression s = travel . x exceeds the
//!   gap it adds k_b (s - gap) along `travel`.
//!
//! The step is the smaller of the requested one and 1/20 of the period of
//! the highest mode, so the average-acceleration period error stays below
//! 0.9 % on every mode ((omega dt)^2 / 12 with omega dt = 2 pi / 20).

use nalgebra::{DMatrix, DVector};

use super::metrics::{CornerMetrics, RideMetrics, peak, rms};
use super::modal::modes;
use super::model::{Corner, RideModel};
use super::newmark::{Forces, Newmark, StepStatus};
use super::wk::weighted_rms;

/// Road elevation and its rate under a tyre at a time.
pub trait RoadInputs {
    /// (elevation [m], rate [m/s]) under `corner` at time `t` [s].
    fn at(&self, corner: &Corner, t: f64) -> (f64, f64);
}

/// Options of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeOptions {
    /// Simulated time [s].
    pub duration: f64,
    /// Largest time step [s] (the mode limit may make it smaller).
    pub max_step: f64,
    /// Time at the start excluded from the metrics (start-up transient) [s].
    pub warmup: f64,
}

/// Histories of a run, sampled every `dt`.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeHistory {
    /// Time step used [s].
    pub dt: f64,
    /// Time [s].
    pub time: Vec<f64>,
    /// Body vertical acceleration at the sprung CG [m/s^2].
    pub body_accel: Vec<f64>,
    /// Pitch acceleration [rad/s^2] (zeros for the quarter car).
    pub pitch_accel: Vec<f64>,
    /// Roll acceleration [rad/s^2] (zeros unless full car).
    pub roll_accel: Vec<f64>,
    /// Suspension compression per corner [m].
    pub travel: Vec<Vec<f64>>,
    /// Dynamic tyre load per corner (load minus static) [N].
    pub tyre_load: Vec<Vec<f64>>,
    /// Steps where Newton did not converge.
    pub unconverged_steps: usize,
}

/// Why a run could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimulationError {
    #[error("duration {0} s must be positive and longer than the warm-up")]
    BadDuration(f64),
    #[error("the model's mass matrix is singular")]
    Singular,
}

struct RideForces<'a> {
    model: &'a RideModel,
    /// Springs and bars only (the tyres are force elements here) [N/m].
    suspension_k: DMatrix<f64>,
    road: Vec<(f64, f64)>,
}

impl RideForces<'_> {
    fn tyre_load(&self, i: usize, x: &DVector<f64>, v: &DVector<f64>) -> f64 {
        let c = &self.model.corners[i];
        let (r, rd) = self.road[i];
        (c.static_load + c.tyre_rate * (r - x[c.wheel_dof]) + c.tyre_damping * (rd - v[c.wheel_dof])).max(0.0)
    }
}

impl Forces for RideForces<'_> {
    fn evaluate(&self, x: &DVector<f64>, v: &DVector<f64>) -> (DVector<f64>, DMatrix<f64>, DMatrix<f64>) {
        let n = x.len();
        let mut f = &self.suspension_k * x;
        let mut kx = self.suspension_k.clone();
        let mut cv = DMatrix::zeros(n, n);
        for d in &self.model.dampers {
            let dir = DVector::from_column_slice(&d.direction);
            let velocity = dir.dot(v);
            f += &dir * (d.share * (d.curve.force(velocity) - d.curve.force(0.0)));
            cv += &dir * dir.transpose() * (d.share * d.curve.slope_at(velocity));
        }
        for (i, c) in self.model.corners.iter().enumerate() {
            let load = self.tyre_load(i, x, v);
            f[c.wheel_dof] -= load - c.static_load;
            if load > 0.0 {
                kx[(c.wheel_dof, c.wheel_dof)] += c.tyre_rate;
                cv[(c.wheel_dof, c.wheel_dof)] += c.tyre_damping;
            }
            if let Some((gap, rate)) = c.bump_stop {
                let t = DVector::from_column_slice(&c.travel);
                let s = t.dot(x);
                if s > gap {
                    f += &t * (rate * (s - gap));
                    kx += &t * t.transpose() * rate;
                }
            }
        }
        (f, kx, cv)
    }
}

/// Simulate `model` over `road` for `options`.
pub fn simulate(
    model: &RideModel,
    road: &dyn RoadInputs,
    options: &TimeOptions,
) -> Result<TimeHistory, SimulationError> {
    if !(options.duration > 0.0 && options.duration > options.warmup) {
        return Err(SimulationError::BadDuration(options.duration));
    }
    let f_max = modes(model).iter().map(|m| m.frequency).fold(0.0, f64::max);
    let dt = options.max_step.min(1.0 / (20.0 * f_max.max(1e-9)));
    let n = model.n();
    let mut suspension_k = model.stiffness.clone();
    for c in &model.corners {
        suspension_k[(c.wheel_dof, c.wheel_dof)] -= c.tyre_rate;
    }
    let road_at = |t: f64| model.corners.iter().map(|c| road.at(c, t)).collect::<Vec<_>>();
    let mut forces = RideForces { model, suspension_k, road: road_at(0.0) };
    let zero = DVector::zeros(n);
    let steps = (options.duration / dt).ceil() as usize;
    let dof = |name: &str| model.dofs.iter().position(|d| *d == name);
    let (heave, pitch, roll) = (dof("heave").unwrap_or(0), dof("pitch"), dof("roll"));
    let mut history = TimeHistory {
        dt,
        time: Vec::with_capacity(steps + 1),
        body_accel: Vec::with_capacity(steps + 1),
        pitch_accel: Vec::with_capacity(steps + 1),
        roll_accel: Vec::with_capacity(steps + 1),
        travel: vec![Vec::with_capacity(steps + 1); model.corners.len()],
        tyre_load: vec![Vec::with_capacity(steps + 1); model.corners.len()],
        unconverged_steps: 0,
    };
    let mut state = {
        let integrator = Newmark { mass: &model.mass, forces: &forces, dt, tolerance: 1e-12, max_iterations: 20 };
        integrator.initial_state(DVector::zeros(n), DVector::zeros(n), &zero).ok_or(SimulationError::Singular)?
    };
    for k in 0..=steps {
        let t = k as f64 * dt;
        if k > 0 {
            forces.road = road_at(t);
            let integrator = Newmark { mass: &model.mass, forces: &forces, dt, tolerance: 1e-12, max_iterations: 20 };
            let (next, status) = integrator.step(&state, &zero);
            if !matches!(status, StepStatus::Converged { .. }) {
                history.unconverged_steps += 1;
            }
            state = next;
        }
        history.time.push(t);
        history.body_accel.push(state.a[heave]);
        history.pitch_accel.push(pitch.map_or(0.0, |p| state.a[p]));
        history.roll_accel.push(roll.map_or(0.0, |r| state.a[r]));
        for (i, c) in model.corners.iter().enumerate() {
            history.travel[i].push(c.travel.iter().zip(state.x.iter()).map(|(a, b)| a * b).sum());
            history.tyre_load[i].push(forces.tyre_load(i, &state.x, &state.v) - c.static_load);
        }
    }
    Ok(history)
}

/// Ride metrics of a history, skipping the first `warmup` seconds.
pub fn metrics(model: &RideModel, history: &TimeHistory, warmup: f64) -> RideMetrics {
    let start = history.time.iter().position(|t| *t >= warmup).unwrap_or(0);
    let tail = |v: &[f64]| v[start..].to_vec();
    let body = tail(&history.body_accel);
    let corners = model
        .corners
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let travel = tail(&history.travel[i]);
            let load = tail(&history.tyre_load[i]);
            let low = load.iter().filter(|l| **l + c.static_load < 0.1 * c.static_load).count();
            CornerMetrics {
                name: c.name.to_string(),
                travel_rms: rms(&travel),
                travel_max: Some(peak(&travel)),
                tyre_load_rms: rms(&load),
                tyre_load_rms_ratio: rms(&load) / c.static_load,
                lift_off_fraction: low as f64 / load.len().max(1) as f64,
            }
        })
        .collect();
    RideMetrics {
        body_accel_rms: rms(&body),
        body_accel_peak: Some(peak(&body)),
        body_accel_weighted_rms: weighted_rms(&body, history.dt),
        pitch_accel_rms: rms(&tail(&history.pitch_accel)),
        roll_accel_rms: rms(&tail(&history.roll_accel)),
        corners,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::model::{ModelKind, Track, build_model};
    use crate::setup::{EMBEDDED_DEFAULT, parse_setup};
    use std::f64::consts::PI;

    /// A sine road on both tracks, delayed to the rear by wheelbase / speed.
    struct SineRoad {
        amplitude: f64,
        wavelength: f64,
        speed: f64,
        right_phase: f64,
    }
    impl RoadInputs for SineRoad {
        fn at(&self, corner: &Corner, t: f64) -> (f64, f64) {
            let k = 2.0 * PI / self.wavelength;
            let phase = if corner.track == Track::Right { self.right_phase } else { 0.0 };
            let x = self.speed * t - corner.behind_front_axle;
            (self.amplitude * (k * x + phase).sin(), self.amplitude * k * self.speed * (k * x + phase).cos())
        }
    }

    /// Identical tracks: no roll at all; the response to a small sine road
    /// settles to the FRF amplitude (linear regime, tyres in contact).
    #[test]
    fn sine_road_steady_state_matches_the_frf_and_excites_no_roll() {
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let model = build_model(&crate::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true).unwrap();
        let road = SineRoad { amplitude: 0.002, wavelength: 5.0, speed: 15.0, right_phase: 0.0 };
        let options = TimeOptions { duration: 6.0, max_step: 1e-3, warmup: 3.0 };
        let h = simulate(&model, &road, &options).unwrap();
        assert_eq!(h.unconverged_steps, 0);
        assert!(rms(&h.roll_accel) < 1e-9, "roll {}", rms(&h.roll_accel));
        // FRF prediction of the body acceleration amplitude at f = V / wavelength.
        let f = road.speed / road.wavelength;
        let x = crate::dynamics::frf::displacement_response(&model, f).unwrap();
        let row = crate::dynamics::frf::output_response(&model, crate::dynamics::frf::Output::BodyAcceleration, f, &x);
        let delays: Vec<f64> = model.corners.iter().map(|c| c.behind_front_axle / road.speed).collect();
        let gain: nalgebra::Complex<f64> =
            row.iter().zip(&delays).map(|(h, tau)| h * nalgebra::Complex::from_polar(1.0, -2.0 * PI * f * tau)).sum();
        let expected_rms = road.amplitude * gain.norm() / 2f64.sqrt();
        let m = metrics(&model, &h, options.warmup);
        // After 3 s (over 7 periods of the slowest decay, zeta 0.5 at 4.6 Hz)
        // the transient is below 1e-6; the Newmark phase error at 3 Hz with
        // dt = 1 ms is (2 pi 3e-3)^2 / 12 ~ 3e-5; 0.5 % bounds both.
        assert!(
            (m.body_accel_rms - expected_rms).abs() < 5e-3 * expected_rms,
            "{} vs {}",
            m.body_accel_rms,
            expected_rms
        );
    }

    /// A road far too rough for the tyres makes wheels leave the ground;
    /// the tyre never pulls (the load never goes below zero).
    #[test]
    fn tyres_lift_off_but_never_pull() {
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let model = build_model(&crate::kinematics::resolve(&setup).unwrap(), ModelKind::Quarter, true).unwrap();
        let road = SineRoad { amplitude: 0.03, wavelength: 1.0, speed: 18.0, right_phase: 0.0 };
        let h = simulate(&model, &road, &TimeOptions { duration: 3.0, max_step: 2e-4, warmup: 1.0 }).unwrap();
        let m = metrics(&model, &h, 1.0);
        assert!(m.corners[0].lift_off_fraction > 0.05, "{}", m.corners[0].lift_off_fraction);
        let static_load = model.corners[0].static_load;
        assert!(h.tyre_load[0].iter().all(|l| l + static_load >= -1e-9));
    }
}
