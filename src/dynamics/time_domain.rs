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

use crate::work_bounds::{self, TooMuchWork};
use nalgebra::{DMatrix, DVector};

use super::metrics::RideMetrics;
use super::modal::modes;
use super::model::{Corner, RideModel};
use super::newmark::{Forces, Newmark, StepStatus};
use super::piecewise_linear::{CachedNewmark, PiecewiseLinearForces};
use super::run_metrics::MetricsObserver;
use std::ops::ControlFlow;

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

/// Histories of a run, sampled every `dt` (empty by default, filled by
/// running with it as the observer).
#[derive(Debug, Clone, PartialEq, Default)]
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

/// One step of a run, as a [`StepObserver`] sees it (ISO axes of the model, SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step<'a> {
    /// Time [s].
    pub t: f64,
    /// Body vertical acceleration at the sprung CG [m/s^2].
    pub body_accel: f64,
    /// Pitch acceleration [rad/s^2] (0 for the quarter car).
    pub pitch_accel: f64,
    /// Roll acceleration [rad/s^2] (0 unless full car).
    pub roll_accel: f64,
    /// Suspension compression per corner, in the model's corner order [m].
    pub travel: &'a [f64],
    /// Dynamic tyre load per corner (load minus static) [N].
    pub tyre_load: &'a [f64],
}

/// What watches a run step by step, so that nothing has to hold the whole
/// run: the metrics ([`MetricsObserver`]), a CSV writer streaming the
/// time series, or a [`TimeHistory`] where the whole run is wanted.
pub trait StepObserver {
    /// Called once before the first step, with the time step [s] and the
    /// number of steps after the initial state.
    fn start(&mut self, _model: &RideModel, _dt: f64, _steps: usize) {}
    /// One step (the initial state is step 0); `Break` ends the run there.
    fn step(&mut self, step: &Step) -> ControlFlow<()>;
    /// Called once after the last step (the run's end or a `Break`).
    fn end(&mut self, _summary: &RunSummary) {}
}

/// `()` watches nothing: a run for its metrics alone.
impl StepObserver for () {
    fn step(&mut self, _step: &Step) -> ControlFlow<()> {
        ControlFlow::Continue(())
    }
}

/// A run's time step and convergence, what a run reports besides its steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSummary {
    /// Time step used [s].
    pub dt: f64,
    /// Steps where Newton did not converge.
    pub unconverged_steps: usize,
}

impl StepObserver for TimeHistory {
    fn start(&mut self, model: &RideModel, dt: f64, steps: usize) {
        let corners = model.corners.len();
        *self = TimeHistory {
            dt,
            time: Vec::with_capacity(steps + 1),
            body_accel: Vec::with_capacity(steps + 1),
            pitch_accel: Vec::with_capacity(steps + 1),
            roll_accel: Vec::with_capacity(steps + 1),
            travel: vec![Vec::with_capacity(steps + 1); corners],
            tyre_load: vec![Vec::with_capacity(steps + 1); corners],
            unconverged_steps: 0,
        };
    }

    fn step(&mut self, step: &Step) -> ControlFlow<()> {
        self.time.push(step.t);
        self.body_accel.push(step.body_accel);
        self.pitch_accel.push(step.pitch_accel);
        self.roll_accel.push(step.roll_accel);
        for (i, (travel, load)) in step.travel.iter().zip(step.tyre_load).enumerate() {
            self.travel[i].push(*travel);
            self.tyre_load[i].push(*load);
        }
        ControlFlow::Continue(())
    }

    fn end(&mut self, summary: &RunSummary) {
        self.unconverged_steps = summary.unconverged_steps;
    }
}

impl TimeHistory {
    /// Step `k` as the run produced it (`travel` and `tyre_load` are
    /// scratch of the corner count).
    fn replay<'a>(&self, k: usize, travel: &'a mut [f64], tyre_load: &'a mut [f64]) -> Step<'a> {
        for i in 0..travel.len() {
            travel[i] = self.travel[i][k];
            tyre_load[i] = self.tyre_load[i][k];
        }
        Step {
            t: self.time[k],
            body_accel: self.body_accel[k],
            pitch_accel: self.pitch_accel[k],
            roll_accel: self.roll_accel[k],
            travel,
            tyre_load,
        }
    }
}

/// Why a run could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimulationError {
    /// A duration that is not positive or not longer than the warm-up [s].
    #[error("duration {0} s must be positive and longer than the warm-up")]
    BadDuration(f64),
    /// The mass matrix cannot be factorised.
    #[error("the model's mass matrix is singular")]
    Singular,
    /// More time steps than [`work_bounds::TIME_STEPS`].
    #[error(transparent)]
    TooMuchWork(#[from] TooMuchWork),
}

pub(crate) struct RideForces<'a> {
    model: &'a RideModel,
    /// Springs and bars only (the tyres are force elements here) [N/m].
    suspension_k: DMatrix<f64>,
    /// The same, row after row (the force product reads rows).
    suspension_k_rows: Vec<f64>,
    /// Each damper's force at zero velocity (its gas preload) [N].
    preload: Vec<f64>,
    /// (elevation [m], rate [m/s]) under each corner at the current time.
    road: Vec<(f64, f64)>,
}

impl<'a> RideForces<'a> {
    fn new(model: &'a RideModel) -> Self {
        let mut suspension_k = model.stiffness.clone();
        for c in &model.corners {
            suspension_k[(c.wheel_dof, c.wheel_dof)] -= c.tyre_rate;
        }
        let preload = model.dampers.iter().map(|d| d.curve.force(0.0)).collect();
        let suspension_k_rows = suspension_k.transpose().as_slice().to_vec();
        RideForces { model, suspension_k, suspension_k_rows, preload, road: vec![(0.0, 0.0); model.corners.len()] }
    }

    /// Set the road under every corner at time `t` [s].
    fn set_road(&mut self, road: &dyn RoadInputs, t: f64) {
        for (slot, c) in self.road.iter_mut().zip(&self.model.corners) {
            *slot = road.at(c, t);
        }
    }

    fn tyre_load(&self, i: usize, x: &[f64], v: &[f64]) -> f64 {
        let c = &self.model.corners[i];
        let (r, rd) = self.road[i];
        (c.static_load + c.tyre_rate * (r - x[c.wheel_dof]) + c.tyre_damping * (rd - v[c.wheel_dof])).max(0.0)
    }

    fn compression(c: &Corner, x: &[f64]) -> f64 {
        dot(&c.travel, x)
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| a * b).sum()
}

impl PiecewiseLinearForces for RideForces<'_> {
    fn forces_into(&self, x: &[f64], v: &[f64], f: &mut [f64]) {
        for (out, row) in f.iter_mut().zip(self.suspension_k_rows.chunks_exact(x.len())) {
            *out = row.iter().zip(x).map(|(k, x)| k * x).sum();
        }
        for (d, preload) in self.model.dampers.iter().zip(&self.preload) {
            let velocity = dot(&d.direction, v);
            let force = d.share * (d.curve.force(velocity) - preload);
            for (out, g) in f.iter_mut().zip(&d.direction) {
                *out += g * force;
            }
        }
        for (i, c) in self.model.corners.iter().enumerate() {
            let load = self.tyre_load(i, x, v);
            f[c.wheel_dof] -= load - c.static_load;
            if let Some((gap, rate)) = c.bump_stop {
                let s = Self::compression(c, x);
                if s > gap {
                    for (out, t) in f.iter_mut().zip(&c.travel) {
                        *out += t * rate * (s - gap);
                    }
                }
            }
        }
    }

    /// Each damper's curve piece, then per corner tyre contact (1 touching)
    /// and, with a bump stop, its engagement (1 engaged).
    fn regime_into(&self, x: &[f64], v: &[f64], regime: &mut Vec<usize>) {
        regime.clear();
        for d in &self.model.dampers {
            regime.push(d.curve.piece(dot(&d.direction, v)));
        }
        for (i, c) in self.model.corners.iter().enumerate() {
            regime.push(usize::from(self.tyre_load(i, x, v) > 0.0));
            if let Some((gap, _)) = c.bump_stop {
                regime.push(usize::from(Self::compression(c, x) > gap));
            }
        }
    }

    fn tangents_into(&self, x: &[f64], v: &[f64], kx: &mut DMatrix<f64>, cv: &mut DMatrix<f64>) {
        kx.copy_from(&self.suspension_k);
        cv.fill(0.0);
        for d in &self.model.dampers {
            let slope = d.share * d.curve.slope_at(dot(&d.direction, v));
            for (i, gi) in d.direction.iter().enumerate() {
                for (j, gj) in d.direction.iter().enumerate() {
                    cv[(i, j)] += slope * gi * gj;
                }
            }
        }
        for (i, c) in self.model.corners.iter().enumerate() {
            if self.tyre_load(i, x, v) > 0.0 {
                kx[(c.wheel_dof, c.wheel_dof)] += c.tyre_rate;
                cv[(c.wheel_dof, c.wheel_dof)] += c.tyre_damping;
            }
            if let Some((gap, rate)) = c.bump_stop
                && Self::compression(c, x) > gap
            {
                for (i, ti) in c.travel.iter().enumerate() {
                    for (j, tj) in c.travel.iter().enumerate() {
                        kx[(i, j)] += rate * ti * tj;
                    }
                }
            }
        }
    }
}

/// The allocating form [`Newmark::step`] takes, from the same two routines.
impl Forces for RideForces<'_> {
    fn evaluate(&self, x: &DVector<f64>, v: &DVector<f64>) -> (DVector<f64>, DMatrix<f64>, DMatrix<f64>) {
        let n = x.len();
        let (mut f, mut kx, mut cv) = (DVector::zeros(n), DMatrix::zeros(n, n), DMatrix::zeros(n, n));
        self.forces_into(x.as_slice(), v.as_slice(), f.as_mut_slice());
        self.tangents_into(x.as_slice(), v.as_slice(), &mut kx, &mut cv);
        (f, kx, cv)
    }
}

/// How each step is solved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Solver {
    /// One factorisation per regime, reused; Newton only across a change of regime.
    Cached,
    /// Newton with a fresh tangent at every iterate ([`Newmark::step`]).
    Newton,
}

/// Newton tolerance on a step's displacement update [m].
const TOLERANCE: f64 = 1e-12;
/// Newton iterations allowed per step.
const MAX_ITERATIONS: usize = 20;

/// Simulate `model` over `road` for `options`, the whole run kept.
///
/// Between events (a tyre leaving or touching the road, a bump stop
/// engaging, a damper crossing a knee or zero velocity) the model is
/// linear, so each step is one solve with a factorisation kept from the
/// last time the car was in that regime ([`super::piecewise_linear`]);
/// Newton iterates only in a step where the regime changes. The result is
/// that of [`simulate_newton`] to within the Newton tolerance (1e-12 m).
pub fn simulate(
    model: &RideModel,
    road: &dyn RoadInputs,
    options: &TimeOptions,
) -> Result<TimeHistory, SimulationError> {
    let mut history = TimeHistory::default();
    run(model, road, options, Solver::Cached, &mut [&mut history])?;
    Ok(history)
}

/// [`simulate`] handing each step to `observers` as it is made, in their
/// order, instead of keeping it: memory does not grow with the run.
pub fn simulate_observed(
    model: &RideModel,
    road: &dyn RoadInputs,
    options: &TimeOptions,
    observers: &mut [&mut dyn StepObserver],
) -> Result<RunSummary, SimulationError> {
    run(model, road, options, Solver::Cached, observers)
}

/// [`simulate`] with a full Newton iteration (fresh tangent and
/// factorisation at every iterate) in every step: the reference the cached
/// path is checked against, and slower.
pub fn simulate_newton(
    model: &RideModel,
    road: &dyn RoadInputs,
    options: &TimeOptions,
) -> Result<TimeHistory, SimulationError> {
    let mut history = TimeHistory::default();
    run(model, road, options, Solver::Newton, &mut [&mut history])?;
    Ok(history)
}

fn run(
    model: &RideModel,
    road: &dyn RoadInputs,
    options: &TimeOptions,
    solver: Solver,
    observers: &mut [&mut dyn StepObserver],
) -> Result<RunSummary, SimulationError> {
    if !(options.duration.is_finite() && options.duration > 0.0 && options.duration > options.warmup) {
        return Err(SimulationError::BadDuration(options.duration));
    }
    let f_max = modes(model).iter().map(|m| m.frequency).fold(0.0, f64::max);
    let dt = options.max_step.min(1.0 / (20.0 * f_max.max(1e-9)));
    let steps = work_bounds::check(
        "the run's time steps (duration / step)",
        (options.duration / dt).ceil(),
        work_bounds::TIME_STEPS,
        &format!(
            "the run lasts {} s and the step is {dt:.3e} s, a twentieth of the period of the highest mode \
             ({f_max:.4e} Hz): shorten the road, raise the speed, or check the stiffest spring (tyre rate, \
             spring and bar rates, track)",
            crate::units::short_number(options.duration)
        ),
    )?;
    let n = model.n();
    let mut forces = RideForces::new(model);
    forces.set_road(road, 0.0);
    let zero = DVector::zeros(n);
    let dof = |name: &str| model.dofs.iter().position(|d| *d == name);
    let (heave, pitch, roll) = (dof("heave").unwrap_or(0), dof("pitch"), dof("roll"));
    for observer in observers.iter_mut() {
        observer.start(model, dt, steps);
    }
    let mut summary = RunSummary { dt, unconverged_steps: 0 };
    let corners = model.corners.len();
    let (mut travel, mut tyre_load) = (vec![0.0; corners], vec![0.0; corners]);
    fn newmark<'a, 'f>(mass: &'a DMatrix<f64>, forces: &'a RideForces<'f>, dt: f64) -> Newmark<'a, RideForces<'f>> {
        Newmark { mass, forces, dt, tolerance: TOLERANCE, max_iterations: MAX_ITERATIONS }
    }
    let mut state = newmark(&model.mass, &forces, dt)
        .initial_state(DVector::zeros(n), DVector::zeros(n), &zero)
        .ok_or(SimulationError::Singular)?;
    let mut cached = CachedNewmark::new(&model.mass, dt, TOLERANCE, MAX_ITERATIONS);
    for k in 0..=steps {
        let t = k as f64 * dt;
        if k > 0 {
            forces.set_road(road, t);
            let status = match solver {
                Solver::Cached => cached.step(&forces, &mut state),
                Solver::Newton => {
                    let (next, status) = newmark(&model.mass, &forces, dt).step(&state, &zero);
                    state = next;
                    status
                }
            };
            if !matches!(status, StepStatus::Converged { .. }) {
                summary.unconverged_steps += 1;
            }
        }
        let (x, v) = (state.x.as_slice(), state.v.as_slice());
        for (i, c) in model.corners.iter().enumerate() {
            travel[i] = RideForces::compression(c, x);
            tyre_load[i] = forces.tyre_load(i, x, v) - c.static_load;
        }
        let step = Step {
            t,
            body_accel: state.a[heave],
            pitch_accel: pitch.map_or(0.0, |p| state.a[p]),
            roll_accel: roll.map_or(0.0, |r| state.a[r]),
            travel: &travel,
            tyre_load: &tyre_load,
        };
        if observers.iter_mut().any(|observer| observer.step(&step).is_break()) {
            break;
        }
    }
    for observer in observers.iter_mut() {
        observer.end(&summary);
    }
    Ok(summary)
}

/// Ride metrics of a history, skipping the first `warmup` seconds (all of
/// it if no step is that late): the history replayed through a
/// [`MetricsObserver`], the one place the metrics are computed.
pub fn metrics(model: &RideModel, history: &TimeHistory, warmup: f64) -> RideMetrics {
    let warmup = if history.time.iter().any(|t| *t >= warmup) { warmup } else { f64::NEG_INFINITY };
    let mut observer = MetricsObserver::new(warmup);
    observer.start(model, history.dt, history.time.len().saturating_sub(1));
    let corners = model.corners.len();
    let (mut travel, mut tyre_load) = (vec![0.0; corners], vec![0.0; corners]);
    for k in 0..history.time.len() {
        let _ = observer.step(&history.replay(k, &mut travel, &mut tyre_load));
    }
    observer.finish()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::metrics::rms;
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

    /// Through lift-off and bump-stop contact (class H at 100 km/h) a run is
    /// sensitive to rounding (each landing is a grazing event), so the check
    /// is step by step: from the full-Newton state of every step, the cached
    /// step lands on Newton's next state within the Newton tolerance.
    #[test]
    fn cached_step_equals_the_newton_step_through_events() {
        use crate::dynamics::newmark::State;
        use crate::dynamics::road_input::ProfileRoad;
        use crate::road::{FrequencyBand, Method, RoadClass, RoadPsd, RoadSpec, Tracks, generate};
        let path = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/setups/club_single_seater.toml"));
        let setup = crate::setup::load_setup(path).unwrap();
        let model = build_model(&crate::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true).unwrap();
        let spec = RoadSpec {
            psd: RoadPsd::iso_class(RoadClass::H),
            band: FrequencyBand::ISO,
            length: 200.0,
            dx: 0.05,
            seed: 5,
            tracks: Tracks::Two { track_width: 1.5 },
        };
        let profile = generate(&spec, Method::Ifft).unwrap();
        let speed = 100.0 / 3.6;
        let road = ProfileRoad::new(&profile, speed, model.wheelbase);
        let dt = 1e-3;
        let n = model.n();
        let zero = DVector::zeros(n);
        let mut forces = RideForces::new(&model);
        forces.set_road(&road, 0.0);
        let newton = |forces| Newmark { mass: &model.mass, forces, dt, tolerance: TOLERANCE, max_iterations: 50 };
        let mut state: State = newton(&forces).initial_state(DVector::zeros(n), DVector::zeros(n), &zero).unwrap();
        let mut cached = CachedNewmark::new(&model.mass, dt, TOLERANCE, 50);
        let (mut lifted, mut bumped, mut iterated) = (0, 0, 0);
        for k in 1..=(4.0 / dt) as usize {
            forces.set_road(&road, k as f64 * dt);
            let (next, status) =
                Newmark { mass: &model.mass, forces: &forces, dt, tolerance: TOLERANCE, max_iterations: 50 }
                    .step(&state, &zero);
            assert!(matches!(status, StepStatus::Converged { .. }), "Newton, step {k}: {status:?}");
            let mut fast = state.clone();
            let fast_status = cached.step(&forces, &mut fast);
            match fast_status {
                StepStatus::Converged { iterations } if iterations > 1 => iterated += 1,
                StepStatus::Converged { .. } => {}
                other => panic!("cached, step {k}: {other:?}"),
            }
            // Newton stops once its update is below the tolerance, the cached step once
            // the residual is zero to rounding (x ~ 0.1 m: 1e-16 relative is 1e-17 m).
            let d = (&fast.x - &next.x).amax();
            assert!(d <= TOLERANCE + 1e-15, "step {k}: states differ by {d} m");
            let (x, v) = (next.x.as_slice(), next.v.as_slice());
            lifted += (0..model.corners.len()).filter(|&i| forces.tyre_load(i, x, v) == 0.0).count();
            bumped += model
                .corners
                .iter()
                .filter(|c| c.bump_stop.is_some_and(|(gap, _)| RideForces::compression(c, x) > gap))
                .count();
            state = next;
        }
        assert!(lifted > 0 && bumped > 0 && iterated > 0, "lift-off {lifted}, bump stop {bumped}, Newton {iterated}");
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

    /// The metrics accumulated step by step are the statistics of the
    /// stored series after the warm-up, by their definitions over slices
    /// (RMS sqrt(sum v^2 / n), peak max |v|, the share of steps below 10 %
    /// of static load). Summed in the same order, they agree to the last
    /// bit; the Wk RMS is the same function of the same series.
    #[test]
    fn step_by_step_metrics_are_the_statistics_of_the_stored_series() {
        use crate::dynamics::metrics::peak;
        use crate::dynamics::wk::weighted_rms;
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let model = build_model(&crate::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true).unwrap();
        let road = SineRoad { amplitude: 0.03, wavelength: 1.3, speed: 18.0, right_phase: 1.0 };
        let warmup = 0.7;
        let h = simulate(&model, &road, &TimeOptions { duration: 2.0, max_step: 5e-4, warmup }).unwrap();
        let m = metrics(&model, &h, warmup);
        let start = h.time.iter().position(|t| *t >= warmup).unwrap();
        assert!(start > 0);
        assert_eq!(m.body_accel_rms, rms(&h.body_accel[start..]));
        assert_eq!(m.body_accel_peak, Some(peak(&h.body_accel[start..])));
        assert_eq!(m.body_accel_weighted_rms, weighted_rms(&h.body_accel[start..], h.dt));
        assert_eq!(m.pitch_accel_rms, rms(&h.pitch_accel[start..]));
        assert_eq!(m.roll_accel_rms, rms(&h.roll_accel[start..]));
        let mut lifted = 0;
        for (i, (c, got)) in model.corners.iter().zip(&m.corners).enumerate() {
            let load = &h.tyre_load[i][start..];
            let low = load.iter().filter(|l| **l + c.static_load < 0.1 * c.static_load).count();
            lifted += low;
            assert_eq!(got.travel_rms, rms(&h.travel[i][start..]), "{}", c.name);
            assert_eq!(got.travel_max, Some(peak(&h.travel[i][start..])), "{}", c.name);
            assert_eq!(got.tyre_load_rms, rms(load), "{}", c.name);
            assert_eq!(got.tyre_load_rms_ratio, rms(load) / c.static_load, "{}", c.name);
            assert_eq!(got.lift_off_fraction, low as f64 / load.len() as f64, "{}", c.name);
        }
        assert!(lifted > 0, "the road should lift a wheel");
    }

    /// An observer that breaks ends the run at that step; the steps before
    /// it are those of the whole run.
    #[test]
    fn an_observer_can_stop_a_run() {
        struct FirstSteps(Vec<f64>, usize);
        impl StepObserver for FirstSteps {
            fn step(&mut self, step: &Step) -> ControlFlow<()> {
                self.0.push(step.body_accel);
                if self.0.len() == self.1 { ControlFlow::Break(()) } else { ControlFlow::Continue(()) }
            }
        }
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let model = build_model(&crate::kinematics::resolve(&setup).unwrap(), ModelKind::Half, true).unwrap();
        let road = SineRoad { amplitude: 0.01, wavelength: 2.0, speed: 15.0, right_phase: 0.0 };
        let options = TimeOptions { duration: 1.0, max_step: 1e-3, warmup: 0.1 };
        let whole = simulate(&model, &road, &options).unwrap();
        let mut first = FirstSteps(Vec::new(), 50);
        simulate_observed(&model, &road, &options, &mut [&mut first]).unwrap();
        assert_eq!(first.0, whole.body_accel[..50]);
    }
}
