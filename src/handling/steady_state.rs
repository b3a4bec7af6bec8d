//! One steady state of the yaw moment diagram: body slip beta and steer
//! delta given, lateral acceleration solved (Milliken & Milliken, RCVD
//! ch. 8; thesis Appendix A with `docs/thesis-corrections.md`'s corrections).
//!
//! For a guess of a_y:
//! - yaw rate and speed: constant speed V, r = a_y / V; constant radius R
//!   (a left turn), V = sqrt(a_y R), r = V / R (thesis corrections: r = V/R = a_y/V);
//! - velocity at wheel i at (x_i, y_i) from the CG: (V_x - r y_i, V_y +
//!   r x_i) with V_x = V cos(beta), V_y = V sin(beta); slip angle
//!   alpha_i = delta_i - atan((V_y + r x_i) / (V_x - r y_i)) (thesis corrections,
//!   eqs. 3.45-3.48), delta_i from steering, Ackermann and toe;
//! - wheel loads from a_y with the load transfer of `loads.rs` (a_x = 0:
//!   the drive force that holds the speed against the steer drag is not
//!   modelled, the tyres roll freely), aero at V, camber from roll and
//!   steer;
//! - tyre forces f_x, f_y and moment m_z per wheel (`tyres.rs`), in the
//!   vehicle frame F_x,i = f_x cos(delta_i) - f_y sin(delta_i), F_y,i =
//!   f_x sin(delta_i) + f_y cos(delta_i) (thesis corrections, eq. 3.50);
//! - yaw moment about the CG N = sum_i (x_i F_y,i - y_i F_x,i + m_z,i),
//!   which holds the rear arm b = l_r of the thesis-corrections and the F_x and M_z terms
//!   of eq. 3.51;
//! - residual g(a_y) = sum F_y,i / m - a_y.
//!
//! The root of g is found by a safeguarded secant iteration started with a
//! fixed-point step a_y <- sum F_y / m; a secant step larger than ten fixed
//! point steps, or not finite, is replaced by the fixed-point step; in
//! constant-radius mode a_y stays >= 0 (a negative a_y has no speed on a
//! left-hand circle, and a point whose forces point out of the turn has no
//! steady state). Converged when |g| <= tolerance and the load transfer at
//! that a_y does not roll the car over (`loads.rs`, wheel lift); otherwise
//! the point is reported as not converged (with `rollover` saying which).
//!
//! Stability and control derivatives: N_beta = dN/dbeta and N_delta =
//! dN/ddelta with the point's state (a_y, r, V, loads, roll) held, by
//! central differences: the derivatives of the linearised vehicle, which
//! for linear tyres at the origin are the bicycle model's b C_r - a C_f and
//! a C_f. The slopes of the diagram's lines (the state re-solved) are
//! reported beside them.

use serde::Serialize;

use super::HandlingError;
use super::car::HandlingCar;
use super::tyres::{AxleTyre, WheelForces};
use super::wheel_angles::{cambers, road_wheel_angles};

/// How the steady state is constrained.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "mode")]
pub enum YmdMode {
    /// Constant speed [m/s].
    ConstantSpeed {
        /// Forward speed [m/s].
        speed: f64,
    },
    /// Constant path radius of a left-hand turn [m].
    ConstantRadius {
        /// Path radius [m].
        radius: f64,
    },
}

/// The speeds a steady-state diagram is posed at [m/s]: 1 m/s (below it
/// the tyres' slip angles are undefined, the yaw rate a_y / V^2 of a
/// cornering car unbounded: `--speed 1e-300` gave a diagram of nothing but
/// blanks) to 150 m/s (540 km/h, past any car).
pub const SPEED_RANGE: (f64, f64) = (1.0, crate::road::MAX_SPEED);
/// The path radii of a constant-radius diagram [m]: 1 m (inside a car's
/// own turning circle) to 100 km (a straight).
pub const RADIUS_RANGE: (f64, f64) = (1.0, 1e5);

impl YmdMode {
    /// Check the speed is within [`SPEED_RANGE`] or the radius within [`RADIUS_RANGE`].
    pub fn validate(&self) -> Result<(), HandlingError> {
        let (name, value, (low, high), unit) = match *self {
            YmdMode::ConstantSpeed { speed } => ("speed", speed, SPEED_RANGE, "m/s"),
            YmdMode::ConstantRadius { radius } => ("radius", radius, RADIUS_RANGE, "m"),
        };
        if value >= low && value <= high {
            Ok(())
        } else {
            let allowed = format!("must be {low} {unit} to {high} {unit} for a steady-state diagram");
            Err(HandlingError::BadArgument { name: name.into(), value, allowed })
        }
    }

    /// Speed [m/s] and yaw rate per unit speed r / V [1/m] at `ay` [m/s^2].
    fn kinematics(&self, ay: f64) -> (f64, f64) {
        match *self {
            YmdMode::ConstantSpeed { speed } => (speed, ay / (speed * speed)),
            YmdMode::ConstantRadius { radius } => ((ay.max(0.0) * radius).sqrt(), 1.0 / radius),
        }
    }
}

/// Iteration settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SolverSettings {
    /// Largest accepted |sum F_y / m - a_y| [m/s^2].
    pub tolerance: f64,
    /// Iteration limit.
    pub max_iterations: usize,
    /// Evaluate the tyres with turn slip: each wheel turns at the car's yaw
    /// rate, phit = -r / V_wheel (`tyres::AxleTyre::forces_turning`).
    /// Meant for constant-radius diagrams, where the path curvature is
    /// fixed; off by default.
    pub turn_slip: bool,
}

impl Default for SolverSettings {
    /// 1e-9 m/s^2 (1e-10 g: far below any effect on N), 60 iterations, no turn slip.
    fn default() -> Self {
        SolverSettings { tolerance: 1e-9, max_iterations: 60, turn_slip: false }
    }
}

/// One wheel at a steady state.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct WheelState {
    /// Vertical load [N] (negative: lifted; the tyre sees zero).
    pub fz: f64,
    /// Road-wheel steer angle [rad].
    pub steer: f64,
    /// Slip angle, handling convention [rad].
    pub alpha: f64,
    /// Camber, negative top-in [rad].
    pub camber: f64,
    /// Tyre forces in the wheel frame.
    pub forces: WheelForces,
}

/// Sums of the forces at a state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StateForces {
    /// Lateral force on the car, body axes [N].
    pub fy: f64,
    /// Longitudinal force on the car, body axes [N] (steer drag; not balanced).
    pub fx: f64,
    /// Yaw moment about the CG [N m].
    pub n: f64,
    /// The load transfer would roll the car over.
    pub rollover: bool,
    /// Forces and slip of each wheel (fl, fr, rl, rr).
    pub wheels: [WheelState; 4],
}

/// A solved point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SteadyState {
    /// Body slip angle [rad].
    pub beta: f64,
    /// Reference road-wheel steer angle [rad].
    pub delta: f64,
    /// Lateral acceleration [m/s^2].
    pub ay: f64,
    /// Yaw moment about the CG [N m].
    pub n: f64,
    /// Yaw rate [rad/s].
    pub yaw_rate: f64,
    /// Speed [m/s].
    pub speed: f64,
    /// Net longitudinal force over mass (not fed back) [m/s^2].
    pub ax_free: f64,
    /// The iteration converged to a state the car can hold (no rollover).
    pub converged: bool,
    /// The converged a_y needs more roll moment than the wheels can carry.
    pub rollover: bool,
    /// Iterations the fixed point took.
    pub iterations: usize,
    /// Final |sum F_y / m - a_y| [m/s^2].
    pub residual: f64,
    /// State of each wheel at the solved point (fl, fr, rl, rr).
    pub wheels: [WheelState; 4],
}

/// Stability and control derivatives at a point [N m/rad].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Derivatives {
    /// dN/dbeta with the state held (stability) [N m/rad].
    pub stability: f64,
    /// dN/ddelta with the state held (control) [N m/rad].
    pub control: f64,
    /// Slope of the constant-delta line, dN/dbeta with a_y re-solved [N m/rad].
    pub stability_along_line: f64,
    /// Slope of the constant-beta line, dN/ddelta with a_y re-solved [N m/rad].
    pub control_along_line: f64,
}

/// A car with both tyres resolved, ready to solve steady states.
#[derive(Debug, Clone, Copy)]
pub struct Solver<'a> {
    /// The car being solved.
    pub car: &'a HandlingCar,
    tyres: [&'a AxleTyre; 2],
    /// Constant speed or constant radius.
    pub mode: YmdMode,
    /// Iteration limits and tolerances.
    pub settings: SolverSettings,
}

/// Finite-difference step of the derivatives [rad]: central differences
/// have truncation error (h^2/6) N''' (about 1e-10 relative) and rounding
/// error eps N / h (about 1e-11 relative).
const DERIVATIVE_STEP: f64 = 1e-5;

impl<'a> Solver<'a> {
    /// A solver for `car` (both tyres needed) in `mode`.
    pub fn new(car: &'a HandlingCar, mode: YmdMode, settings: SolverSettings) -> Result<Self, HandlingError> {
        mode.validate()?;
        Ok(Solver { car, tyres: [car.tyre(0)?, car.tyre(1)?], mode, settings })
    }

    /// Forces and moment at (beta, delta) [rad] for a given `ay` [m/s^2].
    pub fn forces(&self, beta: f64, delta: f64, ay: f64) -> StateForces {
        let car = self.car;
        let (speed, r_per_v) = self.mode.kinematics(ay);
        let steer = road_wheel_angles(car, delta);
        let camber = cambers(car, car.roll_angle(ay), &steer);
        let (loads, rollover) = car.wheel_loads(ay, 0.0, speed);
        let (sb, cb) = beta.sin_cos();
        let mut out = StateForces { fy: 0.0, fx: 0.0, n: 0.0, rollover, wheels: [WheelState::default(); 4] };
        for (i, w) in car.wheels.iter().enumerate() {
            // Wheel-centre velocity per unit speed, body axes.
            let (ux, uy) = (cb - r_per_v * w.y, sb + r_per_v * w.x);
            let (sd, cd) = steer[i].sin_cos();
            let alpha = steer[i] - uy.atan2(ux);
            let v_heading = speed * (ux * cd + uy * sd);
            let yaw_rate = self.settings.turn_slip.then_some(r_per_v * speed);
            let f = self.tyres[w.axle].forces_turning(w.left, loads[i], alpha, camber[i], v_heading, yaw_rate);
            let fx = f.fx * cd - f.fy * sd;
            let fy = f.fx * sd + f.fy * cd;
            out.fx += fx;
            out.fy += fy;
            out.n += w.x * fy - w.y * fx + f.mz;
            out.wheels[i] = WheelState { fz: loads[i], steer: steer[i], alpha, camber: camber[i], forces: f };
        }
        out
    }

    /// Solve the steady state at (beta, delta) [rad] starting from `guess` [m/s^2].
    pub fn solve(&self, beta: f64, delta: f64, guess: f64) -> SteadyState {
        let m = self.car.mass;
        let constant_radius = matches!(self.mode, YmdMode::ConstantRadius { .. });
        let floor = |a: f64| if constant_radius { a.max(0.0) } else { a };
        let residual = |a: f64| self.forces(beta, delta, a).fy / m - a;
        let tol = self.settings.tolerance;

        let (mut a0, mut iterations) = (floor(guess), 1);
        let mut g0 = residual(a0);
        let (mut a, mut g) = (a0, g0);
        while g.abs() > tol && g.is_finite() && iterations < self.settings.max_iterations {
            let fixed_point = g;
            let step = if iterations == 1 || g == g0 {
                fixed_point
            } else {
                let secant = -g * (a - a0) / (g - g0);
                if secant.is_finite() && secant.abs() <= 10.0 * fixed_point.abs() { secant } else { fixed_point }
            };
            let mut next = a + step;
            if constant_radius && next < 0.0 {
                next = a / 2.0;
            }
            (a0, g0) = (a, g);
            a = next;
            g = residual(a);
            iterations += 1;
        }
        let converged = g.is_finite() && g.abs() <= tol;
        self.state(beta, delta, a, converged, iterations, g.abs())
    }

    fn state(&self, beta: f64, delta: f64, ay: f64, converged: bool, iterations: usize, residual: f64) -> SteadyState {
        let f = self.forces(beta, delta, ay);
        let (speed, r_per_v) = self.mode.kinematics(ay);
        SteadyState {
            beta,
            delta,
            ay,
            n: f.n,
            yaw_rate: r_per_v * speed,
            speed,
            ax_free: f.fx / self.car.mass,
            converged: converged && !f.rollover,
            rollover: f.rollover,
            iterations,
            residual,
            wheels: f.wheels,
        }
    }

    /// Stability and control derivatives at a solved point.
    pub fn derivatives(&self, p: &SteadyState) -> Derivatives {
        let h = DERIVATIVE_STEP;
        let held = |beta: f64, delta: f64| self.forces(beta, delta, p.ay).n;
        let solved = |beta: f64, delta: f64| self.solve(beta, delta, p.ay).n;
        let central = |f: &dyn Fn(f64, f64) -> f64, db: f64, dd: f64| {
            (f(p.beta + db, p.delta + dd) - f(p.beta - db, p.delta - dd)) / (2.0 * h)
        };
        Derivatives {
            stability: central(&held, h, 0.0),
            control: central(&held, 0.0, h),
            stability_along_line: central(&solved, h, 0.0),
            control_along_line: central(&solved, 0.0, h),
        }
    }
}
