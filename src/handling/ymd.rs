//! The yaw moment diagram (Milliken & Milliken, RCVD ch. 8; thesis
//! Appendix A): steady states over a grid of body slip beta and road-wheel
//! steer delta, drawn in the (a_y, N) plane as lines of constant delta and
//! of constant beta, and the values read off it:
//!
//! - maximum lateral acceleration: the largest a_y of a converged point,
//!   and the yaw moment there (balance: negative is understeer, the car
//!   cannot yaw further into the turn);
//! - trim: the largest a_y at which N = 0 on a constant-delta line, found
//!   by bracketing a sign change of N between neighbouring converged
//!   points and a regula falsi (Illinois) iteration on beta;
//! - stability dN/dbeta and control dN/ddelta at the origin (beta = delta
//!   = 0) and at trim (see `steady_state.rs` for their definition).
//!
//! Points are solved line by line (constant delta), each started from its
//! converged neighbour's a_y, so a grid costs a few tyre evaluations per
//! point and allocates only the output.

use serde::Serialize;

use super::HandlingError;
use super::car::HandlingCar;
use super::steady_state::{Derivatives, Solver, SolverSettings, SteadyState, YmdMode};

/// One grid point as reported.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct YmdPoint {
    /// Body slip angle [rad].
    pub beta: f64,
    /// Reference road-wheel steer angle [rad].
    pub delta: f64,
    /// Lateral acceleration [m/s^2].
    pub ay: f64,
    /// Yaw moment about the CG [N m].
    pub n: f64,
    /// Whether the steady state converged (and the car can hold it).
    pub converged: bool,
    /// The point needs more roll moment than the wheels can carry (not
    /// converged; not in the JSON, whose points carry the CSV's fields).
    #[serde(skip)]
    pub rollover: bool,
}

/// A point of the diagram read off it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct KeyPoint {
    /// Body slip angle [rad].
    pub beta: f64,
    /// Road-wheel steer angle [rad].
    pub delta: f64,
    /// Lateral acceleration [m/s^2].
    pub ay: f64,
    /// Yaw moment [N m].
    pub n: f64,
}

/// Derivatives at the origin and at trim [N m/rad].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AtOriginAndTrim {
    /// At beta = delta = 0 [N m/rad]; `None` if that point did not converge.
    pub origin: Option<f64>,
    /// At the trim point [N m/rad]; `None` without a trim point.
    pub trim: Option<f64>,
}

/// The values read off a diagram (the JSON keys of `setupbench ymd`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct YmdSummary {
    /// Largest lateral acceleration of a converged point [m/s^2].
    pub max_ay: Option<f64>,
    /// Yaw moment at that point [N m] (negative: understeer).
    pub balance_at_max_ay: Option<f64>,
    /// Largest lateral acceleration with N = 0 [m/s^2].
    pub trim_ay: Option<f64>,
    /// dN/dbeta, state held [N m/rad].
    pub stability: AtOriginAndTrim,
    /// dN/ddelta, state held [N m/rad].
    pub control: AtOriginAndTrim,
    /// Share of grid points that converged [fraction].
    pub converged_fraction: f64,
    /// The point of maximum a_y.
    pub max_ay_point: Option<KeyPoint>,
    /// The trim point.
    pub trim_point: Option<KeyPoint>,
    /// Full derivatives at the origin (slopes of the lines too).
    pub origin_derivatives: Option<Derivatives>,
    /// Full derivatives at trim.
    pub trim_derivatives: Option<Derivatives>,
}

/// One line of the diagram: constant delta (points along beta) or constant
/// beta (points along delta).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DiagramLine {
    /// The angle held constant [rad].
    pub value: f64,
    /// Points in grid order; non-converged points are kept and flagged.
    pub points: Vec<YmdPoint>,
}

impl DiagramLine {
    /// Runs of consecutive converged points as (a_y, N) polylines [m/s^2, N m]:
    /// a line is broken where a point did not converge, never bridged.
    pub fn segments(&self) -> Vec<Vec<(f64, f64)>> {
        let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
        let mut run = Vec::new();
        for p in &self.points {
            if p.converged {
                run.push((p.ay, p.n));
            } else if !run.is_empty() {
                out.push(std::mem::take(&mut run));
            }
        }
        if !run.is_empty() {
            out.push(run);
        }
        out
    }
}

/// A computed diagram.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Ymd {
    /// Constant speed or constant radius.
    pub mode: YmdMode,
    /// Body slip angles of the grid [rad].
    pub betas: Vec<f64>,
    /// Road-wheel steer angles of the grid [rad].
    pub deltas: Vec<f64>,
    /// Points, delta-major: index = i_delta * betas.len() + i_beta.
    pub points: Vec<YmdPoint>,
    /// Limits, balance and derivatives read off the diagram.
    pub summary: YmdSummary,
}

/// Grid and mode of a diagram.
#[derive(Debug, Clone, PartialEq)]
pub struct YmdRequest {
    /// Constant speed or constant radius.
    pub mode: YmdMode,
    /// Body slip angles [rad].
    pub betas: Vec<f64>,
    /// Road-wheel steer angles [rad].
    pub deltas: Vec<f64>,
    /// Iteration limits and tolerances of each point's solve.
    pub settings: SolverSettings,
}

impl YmdRequest {
    /// A request with the default solver settings.
    pub fn new(mode: YmdMode, betas: Vec<f64>, deltas: Vec<f64>) -> Self {
        YmdRequest { mode, betas, deltas, settings: SolverSettings::default() }
    }
}

impl Ymd {
    /// Lines of constant delta (one per grid delta).
    pub fn lines_constant_delta(&self) -> Vec<DiagramLine> {
        let nb = self.betas.len();
        self.deltas
            .iter()
            .enumerate()
            .map(|(j, &d)| DiagramLine { value: d, points: self.points[j * nb..(j + 1) * nb].to_vec() })
            .collect()
    }

    /// Lines of constant beta (one per grid beta).
    pub fn lines_constant_beta(&self) -> Vec<DiagramLine> {
        let nb = self.betas.len();
        self.betas
            .iter()
            .enumerate()
            .map(|(i, &b)| DiagramLine {
                value: b,
                points: (0..self.deltas.len()).map(|j| self.points[j * nb + i]).collect(),
            })
            .collect()
    }

    /// The point at grid indices (beta, delta).
    pub fn point(&self, i_beta: usize, i_delta: usize) -> &YmdPoint {
        &self.points[i_delta * self.betas.len() + i_beta]
    }
}

fn check_grid(name: &str, values: &[f64]) -> Result<(), HandlingError> {
    let limit = std::f64::consts::FRAC_PI_4;
    if values.is_empty() {
        return Err(HandlingError::BadArgument {
            name: name.into(),
            value: f64::NAN,
            allowed: "needs at least one angle".into(),
        });
    }
    for &v in values {
        if !(v.is_finite() && v.abs() <= limit) {
            return Err(HandlingError::BadArgument {
                name: name.into(),
                value: v,
                allowed: "angles within +/-45 deg".into(),
            });
        }
    }
    if values.windows(2).any(|w| w[1] <= w[0]) {
        return Err(HandlingError::BadArgument {
            name: name.into(),
            value: f64::NAN,
            allowed: "angles must increase".into(),
        });
    }
    Ok(())
}

/// Compute the diagram of `car` for `request`.
pub fn yaw_moment_diagram(car: &HandlingCar, request: &YmdRequest) -> Result<Ymd, HandlingError> {
    check_grid("beta", &request.betas)?;
    check_grid("delta", &request.deltas)?;
    let solver = Solver::new(car, request.mode, request.settings)?;
    let (nb, nd) = (request.betas.len(), request.deltas.len());
    let mut points = Vec::with_capacity(nb * nd);
    // Start each line from the previous line's solution at its first beta.
    let mut line_start_guess = 0.0;
    for &delta in &request.deltas {
        let mut guess = line_start_guess;
        for (i, &beta) in request.betas.iter().enumerate() {
            let s = solver.solve(beta, delta, guess);
            if s.converged {
                guess = s.ay;
                if i == 0 {
                    line_start_guess = s.ay;
                }
            }
            points.push(YmdPoint { beta, delta, ay: s.ay, n: s.n, converged: s.converged, rollover: s.rollover });
        }
    }
    let summary = summarise(&solver, &request.betas, &request.deltas, &points);
    Ok(Ymd { mode: request.mode, betas: request.betas.clone(), deltas: request.deltas.clone(), points, summary })
}

fn key(s: &SteadyState) -> KeyPoint {
    KeyPoint { beta: s.beta, delta: s.delta, ay: s.ay, n: s.n }
}

fn summarise(solver: &Solver, betas: &[f64], deltas: &[f64], points: &[YmdPoint]) -> YmdSummary {
    let converged = points.iter().filter(|p| p.converged).count();
    let max = points.iter().filter(|p| p.converged).max_by(|a, b| a.ay.total_cmp(&b.ay));
    let origin = solver.solve(0.0, 0.0, 0.0);
    let origin_derivatives = origin.converged.then(|| solver.derivatives(&origin));
    let trim = find_trim(solver, betas, deltas, points);
    let trim_derivatives = trim.as_ref().map(|t| solver.derivatives(t));
    YmdSummary {
        max_ay: max.map(|p| p.ay),
        balance_at_max_ay: max.map(|p| p.n),
        trim_ay: trim.as_ref().map(|t| t.ay),
        stability: AtOriginAndTrim {
            origin: origin_derivatives.map(|d| d.stability),
            trim: trim_derivatives.map(|d| d.stability),
        },
        control: AtOriginAndTrim {
            origin: origin_derivatives.map(|d| d.control),
            trim: trim_derivatives.map(|d| d.control),
        },
        converged_fraction: converged as f64 / points.len() as f64,
        max_ay_point: max.map(|p| KeyPoint { beta: p.beta, delta: p.delta, ay: p.ay, n: p.n }),
        trim_point: trim.as_ref().map(key),
        origin_derivatives,
        trim_derivatives,
    }
}

/// Largest-a_y zero of N on the constant-delta lines.
fn find_trim(solver: &Solver, betas: &[f64], deltas: &[f64], points: &[YmdPoint]) -> Option<SteadyState> {
    let nb = betas.len();
    let mut best: Option<SteadyState> = None;
    for j in 0..deltas.len() {
        let line = &points[j * nb..(j + 1) * nb];
        for w in line.windows(2) {
            let (p, q) = (w[0], w[1]);
            if !(p.converged && q.converged) || p.n.signum() == q.n.signum() && p.n != 0.0 {
                continue;
            }
            // Only a crossing that could beat the best so far is refined.
            if best.as_ref().is_some_and(|b| p.ay.max(q.ay) < b.ay) {
                continue;
            }
            if let Some(s) = zero_of_n(solver, deltas[j], p, q)
                && best.as_ref().is_none_or(|b| s.ay > b.ay)
            {
                best = Some(s);
            }
        }
    }
    best
}

/// N = 0 between two converged points of one line (Illinois regula falsi on beta).
fn zero_of_n(solver: &Solver, delta: f64, p: YmdPoint, q: YmdPoint) -> Option<SteadyState> {
    let scale = p.n.abs().max(q.n.abs()).max(1.0);
    let (mut b0, mut n0, mut b1, mut n1) = (p.beta, p.n, q.beta, q.n);
    let mut guess = p.ay;
    let mut side = 0i8;
    for _ in 0..60 {
        let b = if n1 == n0 { 0.5 * (b0 + b1) } else { b1 - n1 * (b1 - b0) / (n1 - n0) };
        let s = solver.solve(b, delta, guess);
        if !s.converged {
            return None;
        }
        // N to 1e-9 of the bracket's scale: far below the diagram's resolution.
        if s.n.abs() <= 1e-9 * scale || (b1 - b0).abs() <= 1e-13 {
            return Some(s);
        }
        guess = s.ay;
        if s.n.signum() == n1.signum() {
            (b1, n1) = (b, s.n);
            if side == 1 {
                n0 /= 2.0;
            }
            side = 1;
        } else {
            (b0, n0) = (b, s.n);
            if side == -1 {
                n1 /= 2.0;
            }
            side = -1;
        }
    }
    None
}

/// Two diagrams' summaries side by side, with other - base differences.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct YmdComparison {
    /// Difference of max_ay, other - base [m/s^2].
    pub max_ay_change: Option<f64>,
    /// Difference of balance_at_max_ay, other - base [N m].
    pub balance_change: Option<f64>,
    /// Difference of trim_ay, other - base [m/s^2].
    pub trim_ay_change: Option<f64>,
    /// Difference of the stability at the origin [N m/rad].
    pub stability_origin_change: Option<f64>,
    /// Difference of the control at the origin [N m/rad].
    pub control_origin_change: Option<f64>,
}

/// Compare two diagrams (usually the same grid on two setups).
pub fn compare(base: &YmdSummary, other: &YmdSummary) -> YmdComparison {
    let diff = |a: Option<f64>, b: Option<f64>| Some(b? - a?);
    YmdComparison {
        max_ay_change: diff(base.max_ay, other.max_ay),
        balance_change: diff(base.balance_at_max_ay, other.balance_at_max_ay),
        trim_ay_change: diff(base.trim_ay, other.trim_ay),
        stability_origin_change: diff(base.stability.origin, other.stability.origin),
        control_origin_change: diff(base.control.origin, other.control.origin),
    }
}
