//! Trust-region sequential quadratic programming (SQP) with every QP
//! subproblem solved by Clarabel (Nocedal & Wright, "Numerical
//! Optimisation", 2nd ed., ch. 18.5 (S-l1-QP) and 18.3 (damped BFGS)).
//!
//! Problem, in scaled variables x (O(1)):  min f(x)  s.t.  g(x) <= 0,  lo <= x <= hi.
//!
//! At x_k, with gradient d = grad f, Jacobian J of g and a damped-BFGS
//! approximation B of the Lagrangian Hessian, the elastic QP
//!
//!   min_{p, t}  d.p + 1/2 p^T B p + rho sum t
//!   s.t.  g + J p <= t,  t >= 0,  lo - x <= p <= hi - x,  |p_i| <= Delta
//!
//! is always feasible; t > 0 only where the linearised constraints cannot
//! be met inside the trust region. The step is judged on the l1 merit
//! phi(x) = f(x) + mu sum max(0, g(x)) (mu >= 2 max multiplier): ratio of
//! actual to predicted reduction, accept above 0.1, grow the radius above
//! 0.75 at the boundary, shrink below 0.25.
//!
//! Stop (KKT): with lambda, nu the QP's multipliers of the constraints and
//! bounds, the Lagrangian gradient d + J^T lambda + nu_hi - nu_lo, the
//! violation max(0, g) and the complementarity lambda_i |g_i| all below the
//! stated tolerances. If the QP keeps elastic slack at a stationary point the
//! linearised constraints are inconsistent everywhere near: `Infeasible`.
//! No optimum is reported unless Clarabel said Solved on the last QP.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus};

use super::OptimiseError;
use super::gradient::{Linearisation, VectorFunction, central_jacobian};

/// Objective and constraints (g <= 0) at x, in one vector: `[f, g_1, ..]`.
pub type Evaluate<'a> = VectorFunction<'a>;

/// Values `[f, g..]` and their Jacobian at x (analytic where the caller has
/// derivatives; the SQP differences `Evaluate` centrally otherwise).
pub type Linearise<'a> = dyn Fn(&[f64]) -> Result<Linearisation, OptimiseError> + 'a;

/// Tolerances and limits of the SQP.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SqpOptions {
    /// Largest Lagrangian-gradient and complementarity residual at a KKT point [scaled units].
    pub kkt_tolerance: f64,
    /// Largest constraint violation at a KKT point [scaled units].
    pub feasibility_tolerance: f64,
    /// Most SQP iterations before giving up.
    pub max_iterations: usize,
    /// First trust-region radius (infinity norm) [scaled units].
    pub initial_radius: f64,
    /// Finite-difference step [scaled units].
    pub fd_step: f64,
    /// Elastic penalty on linearised violation [-].
    pub elastic_penalty: f64,
}

impl Default for SqpOptions {
    fn default() -> Self {
        SqpOptions {
            kkt_tolerance: 1e-6,
            feasibility_tolerance: 1e-7,
            max_iterations: 200,
            initial_radius: 0.25,
            fd_step: 1e-5,
            elastic_penalty: 1e3,
        }
    }
}

/// How the SQP ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SqpStatus {
    /// A KKT point within the tolerances; Clarabel solved every QP.
    Solved,
    /// A stationary point of the constraint violation with the violation positive.
    Infeasible,
    /// Iteration limit before the KKT test passed.
    MaxIterations,
    /// The trust region shrank below resolution before the KKT test passed.
    Stalled,
    /// Clarabel did not say Solved on a QP.
    SolverFailed,
}

/// What the SQP found.
#[derive(Debug, Clone, PartialEq)]
pub struct SqpOutcome {
    pub status: SqpStatus,
    /// Last accepted point [scaled].
    pub x: Vec<f64>,
    /// `[f, g..]` at `x`.
    pub values: Vec<f64>,
    /// QP multipliers of the constraints at `x` [-].
    pub multipliers: Vec<f64>,
    /// QP multipliers of the lower and upper bounds at `x` [-].
    pub bound_multipliers: Vec<(f64, f64)>,
    /// SQP iterations (QP subproblems solved).
    pub iterations: usize,
    /// Clarabel's status of the last QP.
    pub clarabel_status: String,
    /// Lagrangian-gradient residual at `x` [scaled].
    pub kkt_residual: f64,
    /// Largest violation max(0, g) at `x` [scaled].
    pub violation: f64,
    /// Objective/constraint evaluations (values only; central differences count here).
    pub evaluations: usize,
    /// Linearisations by the caller's `Linearise` (values and analytic Jacobian).
    pub gradient_evaluations: usize,
}

struct QpSolution {
    step: Vec<f64>,
    slack: Vec<f64>,
    lambda: Vec<f64>,
    bound_multipliers: Vec<(f64, f64)>,
    status: SolverStatus,
}

/// Solve the elastic QP with Clarabel. Variables [p (n), t (m)].
fn solve_qp(
    lin: &Linearisation,
    hessian: &[Vec<f64>],
    x: &[f64],
    bounds: &[(f64, f64)],
    radius: f64,
    rho: f64,
) -> Result<QpSolution, OptimiseError> {
    let n = x.len();
    let m = lin.values.len() - 1;
    let dim = n + m;
    let (mut pr, mut pc, mut pv) = (Vec::new(), Vec::new(), Vec::new());
    for (j, col) in hessian.iter().enumerate().take(n) {
        for (i, v) in col.iter().enumerate().take(j + 1) {
            if *v != 0.0 {
                pr.push(i);
                pc.push(j);
                pv.push(*v);
            }
        }
    }
    let p = CscMatrix::new_from_triplets(dim, dim, pr, pc, pv);
    let mut q = lin.jacobian[0].clone();
    q.extend(std::iter::repeat_n(rho, m));
    let (mut ar, mut ac, mut av, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut row = 0;
    // g + J p - t <= 0
    for k in 0..m {
        for i in 0..n {
            if lin.jacobian[k + 1][i] != 0.0 {
                ar.push(row);
                ac.push(i);
                av.push(lin.jacobian[k + 1][i]);
            }
        }
        ar.push(row);
        ac.push(n + k);
        av.push(-1.0);
        b.push(-lin.values[k + 1]);
        row += 1;
    }
    // -t <= 0
    for k in 0..m {
        ar.push(row);
        ac.push(n + k);
        av.push(-1.0);
        b.push(0.0);
        row += 1;
    }
    // bounds: -p <= x - lo, p <= hi - x; trust region: -p <= Delta, p <= Delta
    for (sign, rhs) in [(-1.0, 0usize), (1.0, 1), (-1.0, 2), (1.0, 3)] {
        for i in 0..n {
            ar.push(row);
            ac.push(i);
            av.push(sign);
            b.push(match rhs {
                0 => x[i] - bounds[i].0,
                1 => bounds[i].1 - x[i],
                _ => radius,
            });
            row += 1;
        }
    }
    let a = CscMatrix::new_from_triplets(row, dim, ar, ac, av);
    let cones = [NonnegativeConeT(row)];
    // The QP's objective is O(|step|^2) near a solution, far below 1: the
    // default absolute gap (1e-8) would stop before the step is resolved.
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .tol_gap_abs(1e-12)
        .tol_gap_rel(1e-10)
        .max_iter(500)
        .build()
        .map_err(|e| OptimiseError::Solver { reason: format!("{e:?}") })?;
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings)
        .map_err(|e| OptimiseError::Solver { reason: format!("{e:?}") })?;
    solver.solve();
    let s = &solver.solution;
    let z = &s.z;
    Ok(QpSolution {
        step: s.x[..n].to_vec(),
        slack: s.x[n..].to_vec(),
        lambda: z[..m].to_vec(),
        bound_multipliers: (0..n).map(|i| (z[2 * m + i], z[2 * m + n + i])).collect(),
        status: s.status,
    })
}

/// Relative size of merit changes lost in round-off [-].
const ROUND_OFF: f64 = 1e-12;

/// Steps shorter than this leave B alone: their gradient change is
/// finite-difference noise rather than curvature [scaled].
const MIN_UPDATE_STEP: f64 = 1e-8;

/// Trust radius standing for "none" (the variables are O(1) and bounded) [scaled].
const UNBOUNDED_RADIUS: f64 = 1e6;

/// Lagrangian-gradient residual |grad f + J^T lambda - nu_lo + nu_hi|_inf and
/// complementarity max |lambda_i g_i| with a QP's multipliers.
fn kkt_residuals(lin: &Linearisation, qp: &QpSolution) -> (f64, f64) {
    let grad_l = lagrangian_gradient(lin, &qp.lambda);
    let kkt = grad_l.iter().zip(&qp.bound_multipliers).map(|(g, (lo, hi))| (g - lo + hi).abs()).fold(0.0, f64::max);
    let complementarity = qp.lambda.iter().zip(&lin.values[1..]).map(|(l, g)| (l * g).abs()).fold(0.0, f64::max);
    (kkt, complementarity)
}

fn violation(values: &[f64]) -> f64 {
    values[1..].iter().fold(0.0, |a, g| a.max(*g))
}

fn merit(values: &[f64], mu: f64) -> f64 {
    values[0] + mu * values[1..].iter().map(|g| g.max(0.0)).sum::<f64>()
}

/// Gradient of the Lagrangian f + lambda.g at a linearisation.
fn lagrangian_gradient(lin: &Linearisation, lambda: &[f64]) -> Vec<f64> {
    let n = lin.jacobian[0].len();
    (0..n)
        .map(|i| lin.jacobian[0][i] + lambda.iter().enumerate().map(|(k, l)| l * lin.jacobian[k + 1][i]).sum::<f64>())
        .collect()
}

/// Damped BFGS update of `b` with step `s` and gradient change `y` (Powell).
fn bfgs_update(b: &mut [Vec<f64>], s: &[f64], y: &[f64]) {
    let n = s.len();
    let bs: Vec<f64> = (0..n).map(|i| (0..n).map(|j| b[i][j] * s[j]).sum()).collect();
    let sbs: f64 = s.iter().zip(&bs).map(|(a, c)| a * c).sum();
    let sy: f64 = s.iter().zip(y).map(|(a, c)| a * c).sum();
    if sbs <= 1e-300 {
        return;
    }
    let theta = if sy >= 0.2 * sbs { 1.0 } else { 0.8 * sbs / (sbs - sy) };
    let r: Vec<f64> = (0..n).map(|i| theta * y[i] + (1.0 - theta) * bs[i]).collect();
    let sr: f64 = s.iter().zip(&r).map(|(a, c)| a * c).sum();
    if sr <= 1e-300 {
        return;
    }
    for i in 0..n {
        for j in 0..n {
            b[i][j] += -bs[i] * bs[j] / sbs + r[i] * r[j] / sr;
        }
    }
}

/// Run the SQP from `x0` within `bounds` (scaled), with the Jacobians of
/// `linearise` (or central differences of `evaluate` when `None`).
/// `progress(iteration, objective, violation)` is called once per iteration.
pub fn solve(
    evaluate: &Evaluate,
    linearise: Option<&Linearise>,
    x0: &[f64],
    bounds: &[(f64, f64)],
    options: &SqpOptions,
    progress: &mut dyn FnMut(usize, f64, f64),
) -> Result<SqpOutcome, OptimiseError> {
    let n = x0.len();
    let counter = std::cell::Cell::new(0usize);
    let counted = |x: &[f64]| {
        counter.set(counter.get() + 1);
        evaluate(x)
    };
    let gradients = std::cell::Cell::new(0usize);
    let linearised = |x: &[f64], values: Option<Vec<f64>>| -> Result<Linearisation, OptimiseError> {
        match linearise {
            Some(l) => {
                gradients.set(gradients.get() + 1);
                let mut lin = l(x)?;
                if let Some(v) = values {
                    lin.values = v;
                }
                Ok(lin)
            }
            None => {
                let values = match values {
                    Some(v) => v,
                    None => counted(x)?,
                };
                central_jacobian(&counted, x, values, options.fd_step)
            }
        }
    };
    let mut x: Vec<f64> = x0.iter().zip(bounds).map(|(v, (lo, hi))| v.clamp(*lo, *hi)).collect();
    let mut lin = linearised(&x, None)?;
    let m = lin.values.len() - 1;
    let mut hessian: Vec<Vec<f64>> = (0..n).map(|i| (0..n).map(|j| if i == j { 1.0 } else { 0.0 }).collect()).collect();
    let mut radius = options.initial_radius;
    let mut mu: f64 = 10.0;
    let mut last = None;
    let finish = |status, x: &[f64], lin: &Linearisation, qp: Option<&QpSolution>, iterations, kkt| SqpOutcome {
        status,
        x: x.to_vec(),
        values: lin.values.clone(),
        multipliers: qp.map(|q| q.lambda.clone()).unwrap_or_else(|| vec![0.0; m]),
        bound_multipliers: qp.map(|q| q.bound_multipliers.clone()).unwrap_or_else(|| vec![(0.0, 0.0); n]),
        iterations,
        clarabel_status: qp.map(|q| format!("{:?}", q.status)).unwrap_or_else(|| "NotRun".to_string()),
        kkt_residual: kkt,
        violation: violation(&lin.values),
        evaluations: counter.get(),
        gradient_evaluations: gradients.get(),
    };
    for iteration in 1..=options.max_iterations {
        let qp = solve_qp(&lin, &hessian, &x, bounds, radius, options.elastic_penalty)?;
        if qp.status != SolverStatus::Solved {
            return Ok(finish(SqpStatus::SolverFailed, &x, &lin, Some(&qp), iteration, f64::NAN));
        }
        progress(iteration, lin.values[0], violation(&lin.values));
        let step_norm = qp.step.iter().fold(0.0_f64, |a, p| a.max(p.abs()));
        // KKT residuals at x with the multipliers of the QP without the trust
        // region (its multipliers would otherwise absorb the residual).
        let free = solve_qp(&lin, &hessian, &x, bounds, UNBOUNDED_RADIUS, options.elastic_penalty)?;
        if free.status != SolverStatus::Solved {
            return Ok(finish(SqpStatus::SolverFailed, &x, &lin, Some(&free), iteration, f64::NAN));
        }
        let measured = &free;
        let (kkt, complementarity) = kkt_residuals(&lin, measured);
        let slack = measured.slack.iter().fold(0.0_f64, |a, t| a.max(*t));
        let viol = violation(&lin.values);
        if kkt <= options.kkt_tolerance
            && complementarity <= options.kkt_tolerance
            && viol <= options.feasibility_tolerance
        {
            return Ok(finish(SqpStatus::Solved, &x, &lin, Some(measured), iteration, kkt));
        }
        let largest_multiplier = measured.lambda.iter().fold(0.0, |a: f64, l| a.max(*l));
        if viol > options.feasibility_tolerance
            && slack > options.feasibility_tolerance
            && kkt <= options.kkt_tolerance * (1.0 + largest_multiplier)
        {
            return Ok(finish(SqpStatus::Infeasible, &x, &lin, Some(measured), iteration, kkt));
        }
        mu = mu.max(2.0 * largest_multiplier);
        let p = &qp.step;
        let bp: Vec<f64> = (0..n).map(|i| (0..n).map(|j| hessian[i][j] * p[j]).sum()).collect();
        let quad: f64 = lin.jacobian[0].iter().zip(p).map(|(g, s)| g * s).sum::<f64>()
            + 0.5 * p.iter().zip(&bp).map(|(a, c)| a * c).sum::<f64>();
        let linear_violation: f64 = (0..m)
            .map(|k| (lin.values[k + 1] + (0..n).map(|i| lin.jacobian[k + 1][i] * p[i]).sum::<f64>()).max(0.0))
            .sum();
        let now_violation: f64 = lin.values[1..].iter().map(|g| g.max(0.0)).sum();
        let predicted = -quad + mu * (now_violation - linear_violation);
        let trial: Vec<f64> =
            x.iter().zip(p).zip(bounds).map(|((xi, pi), (lo, hi))| (xi + pi).clamp(*lo, *hi)).collect();
        let trial_values = counted(&trial)?;
        let actual = merit(&lin.values, mu) - merit(&trial_values, mu);
        // Below ~1e-12 of the merit the reductions are round-off: their ratio
        // says nothing, and the step (as small) is taken.
        let resolution = ROUND_OFF * merit(&lin.values, mu).abs().max(1.0);
        let ratio = if predicted > 0.0 && predicted <= resolution && actual >= -resolution {
            1.0
        } else if predicted > 0.0 {
            actual / predicted
        } else {
            -1.0
        };
        if ratio >= 0.1 {
            let old_grad = lagrangian_gradient(&lin, &qp.lambda);
            let new_lin = linearised(&trial, Some(trial_values))?;
            let new_grad = lagrangian_gradient(&new_lin, &qp.lambda);
            let s: Vec<f64> = trial.iter().zip(&x).map(|(a, b)| a - b).collect();
            let y: Vec<f64> = new_grad.iter().zip(&old_grad).map(|(a, b)| a - b).collect();
            if s.iter().fold(0.0_f64, |a, v| a.max(v.abs())) > MIN_UPDATE_STEP {
                bfgs_update(&mut hessian, &s, &y);
            }
            x = trial;
            lin = new_lin;
            if ratio > 0.75 && step_norm >= 0.99 * radius {
                radius = (2.0 * radius).min(4.0);
            }
        } else {
            radius = 0.25 * step_norm.max(1e-12);
        }
        if (0.1..0.25).contains(&ratio) {
            radius *= 0.5;
        }
        if radius < 1e-12 {
            return Ok(finish(SqpStatus::Stalled, &x, &lin, Some(&qp), iteration, kkt));
        }
        last = Some(iteration);
    }
    let qp = solve_qp(&lin, &hessian, &x, bounds, radius, options.elastic_penalty)?;
    Ok(finish(SqpStatus::MaxIterations, &x, &lin, Some(&qp), last.unwrap_or(0), f64::NAN))
}
