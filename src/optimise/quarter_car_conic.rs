//! The quarter car's spring and damper chosen as one second-order cone
//! program (SOCP), solved by Clarabel.
//!
//! Objective (mean squares, each made dimensionless; RMS values are not
//! convex, see [`super::quarter_car_variance`]):
//!
//!   J(k, c) = w_c sigma_a^2 / g^2 + w_g sigma_F^2 / F_0^2 + w_t sigma_s^2 / s_max^2
//!           = a c + (alpha_2 (k - k_bar)^2 + r) / c,
//!
//! with F_0 the static tyre load and s_max the available travel; a, alpha_2,
//! r >= 0 and k_bar collect the closed-form coefficients. In variables
//! scaled by the baseline (kappa = k / k_ref, gamma = c / c_ref) the two
//! quadratic-over-linear terms get epigraph variables t >= (kappa - kappa_bar)^2
//! / gamma and u >= 1 / gamma, each a rotated cone z^2 <= x y written as the
//! standard cone ||(2 z, x - y)|| <= x + y. Constraints:
//!
//! - bounds on k and c, or equalities (`ZeroConeT`) for a fixed variable;
//! - ride frequency band: f = sqrt(k_r / M) / (2 pi) with the ride rate
//!   k_r = k k_t / (k + k_t) (as `ride::axle`), monotone in k, so the band is
//!   a pair of linear bounds on k;
//! - travel budget n sigma_s <= s_max: c >= n^2 q (M + m) / (2 s_max^2), linear;
//! - upper damping ratio zeta = c / (2 sqrt(M k_r)) <= zeta_max: c^2 <=
//!   4 zeta_max^2 M rho with rho <= k_r, i.e. k_t^2 <= (k + k_t)(k_t - rho):
//!   two rotated cones (convex because k_r is concave in k);
//! - lower damping ratio: c >= 2 zeta_min sqrt(M k_r(k)) bounds c below by a
//!   concave function, which is not convex. It is replaced by its tangent at
//!   the last k (a conservative linearisation: the tangent lies above the
//!   concave curve) and the program re-solved until k stops moving (the
//!   convex-concave procedure; each pass is feasible for the true problem).
//!
//! A Clarabel status other than Solved is reported as such and no optimum is
//! given. For a primal infeasible program the conflicting constraints are
//! named by the deletion filter (Chinneck & Dravnieks, ORSA J. Computing
//! 3(2), 1991): re-solve with each constraint dropped in turn, keep it
//! dropped while the rest stays infeasible; the remainder is an irreducible
//! infeasible subset. (Clarabel's interior-point certificate is dense, so
//! its support does not single out the conflict.)

#![allow(non_snake_case)]

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SecondOrderConeT, SolverStatus, SupportedConeT,
    ZeroConeT,
};

use super::OptimiseError;
use super::quarter_car_variance::{QuarterCarMasses, QuarterCarVariances};
use crate::units::STANDARD_GRAVITY;

/// A design variable: held at a value or free between bounds.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum VariableRange {
    /// Held at this value [SI].
    Fixed(f64),
    /// Free between `min` and `max` [SI].
    Free {
        /// Lower bound [SI].
        min: f64,
        /// Upper bound [SI].
        max: f64,
    },
}

/// Weights of the objective's three mean squares [-].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Weights {
    /// On (sigma_a / g)^2 [-].
    pub comfort: f64,
    /// On (sigma_F / F_0)^2 [-].
    pub road_holding: f64,
    /// On (sigma_s / s_max)^2 [-].
    pub travel: f64,
}

/// The quarter-car design problem, in wheel terms.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct QuarterCarProblem {
    /// Sprung and unsprung mass of the corner and the tyre rate.
    pub masses: QuarterCarMasses,
    /// Road velocity intensity q = G_v / 2 [m^2/s].
    pub road_intensity: f64,
    /// Weights of the objective's mean squares.
    pub weights: Weights,
    /// Static tyre load of the corner [N].
    pub static_load: f64,
    /// Available suspension travel (static to bump) [m].
    pub available_travel: f64,
    /// Travel budget: this many standard deviations must fit the travel [-].
    pub travel_sigmas: f64,
    /// Wheel rate [N/m].
    pub rate: VariableRange,
    /// Wheel damping [N s/m].
    pub damping: VariableRange,
    /// Baseline wheel rate [N/m] and damping [N s/m] (scaling, objective before).
    pub baseline: (f64, f64),
    /// Ride-frequency band [Hz].
    pub ride_frequency: Option<(f64, f64)>,
    /// Upper damping-ratio bound [-].
    pub damping_ratio_max: Option<f64>,
    /// Lower damping-ratio bound [-] (linearised, see the module notes).
    pub damping_ratio_min: Option<f64>,
}

/// The outcome class of a solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SolveStatus {
    /// Clarabel found the optimum to full accuracy.
    Solved,
    /// The constraints cannot all hold (see `ConicOutcome::conflicting`).
    Infeasible,
    /// The objective has no lower bound over the feasible set.
    Unbounded,
    /// Clarabel stopped without a solution of full accuracy.
    NotSolved,
}

/// One evaluated point.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct QuarterCarPoint {
    /// Wheel rate [N/m].
    pub rate: f64,
    /// Wheel damping [N s/m].
    pub damping: f64,
    /// Objective J [-].
    pub objective: f64,
    /// Mean squares of body acceleration, tyre-force variation and travel at the point.
    pub variances: QuarterCarVariances,
}

/// Whether a constraint bounds its value from below or above.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BoundKind {
    /// The value must be at least the bound.
    Min,
    /// The value must be at most the bound.
    Max,
}

/// A constraint evaluated at the optimum.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ConstraintReport {
    /// `wheel_rate_min`, `ride_frequency_max`, `travel`, `damping_ratio_max`, ...
    pub name: String,
    /// Value at the optimum [SI of the quantity: N/m, N s/m, Hz, m, -].
    pub value: f64,
    /// Bound [same unit as `value`].
    pub bound: f64,
    /// Lower or upper bound.
    pub kind: BoundKind,
    /// Value within 1e-4 (relative) of the bound.
    pub active: bool,
}

/// What the conic solve found.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ConicOutcome {
    /// Outcome class of the solve.
    pub status: SolveStatus,
    /// Clarabel's own status of the last solve (`Solved`, `PrimalInfeasible`, ...).
    pub solver_status: String,
    /// Clarabel interior-point iterations, summed over the passes.
    pub iterations: u32,
    /// Conic programs solved (more than one when the lower damping-ratio bound is linearised).
    pub passes: usize,
    /// The setup's own wheel rate and damping, evaluated.
    pub baseline: QuarterCarPoint,
    /// The optimum; `None` unless Clarabel said Solved.
    pub optimum: Option<QuarterCarPoint>,
    /// Constraints at the optimum (empty without one).
    pub constraints: Vec<ConstraintReport>,
    /// Constraints named by the infeasibility certificate.
    pub conflicting: Vec<String>,
}

/// Relative tolerance for calling a constraint active: Clarabel's interior
/// point stops ~1e-8 from the boundary; 1e-4 separates active from slack.
const ACTIVE_TOLERANCE: f64 = 1e-4;
/// Passes of the lower damping-ratio linearisation and its stop on k [-].
const MAX_PASSES: usize = 50;
const PASS_TOLERANCE: f64 = 1e-9;

impl QuarterCarProblem {
    /// Objective J [-] and variances at wheel rate `k` [N/m] and damping `c` [N s/m].
    pub fn evaluate(&self, k: f64, c: f64) -> QuarterCarPoint {
        let v = self.masses.variances(k, c, self.road_intensity);
        let w = self.weights;
        let objective = w.comfort * v.body_accel / STANDARD_GRAVITY.powi(2)
            + w.road_holding * v.tyre_load / self.static_load.powi(2)
            + w.travel * v.travel / self.available_travel.powi(2);
        QuarterCarPoint { rate: k, damping: c, objective, variances: v }
    }

    /// Ride frequency [Hz] at wheel rate `k` [N/m].
    pub fn ride_frequency_at(&self, k: f64) -> f64 {
        (self.ride_rate(k) / self.masses.sprung_mass).sqrt() / (2.0 * std::f64::consts::PI)
    }

    /// Damping ratio [-] at wheel rate `k` [N/m] and damping `c` [N s/m].
    pub fn damping_ratio_at(&self, k: f64, c: f64) -> f64 {
        c / (2.0 * (self.masses.sprung_mass * self.ride_rate(k)).sqrt())
    }

    fn ride_rate(&self, k: f64) -> f64 {
        let kt = self.masses.tyre_rate;
        k * kt / (k + kt)
    }

    /// Wheel rate [N/m] giving ride frequency `f` [Hz]; infinite when the tyre alone is softer.
    fn rate_for_frequency(&self, f: f64) -> f64 {
        let kr = (2.0 * std::f64::consts::PI * f).powi(2) * self.masses.sprung_mass;
        let kt = self.masses.tyre_rate;
        if kr < kt { kr * kt / (kt - kr) } else { f64::INFINITY }
    }

    /// Least wheel damping of the travel budget [N s/m].
    fn travel_damping(&self) -> f64 {
        self.travel_sigmas.powi(2) * self.road_intensity * self.masses.total_mass()
            / (2.0 * self.available_travel.powi(2))
    }

    /// The objective as a c + (alpha_2 (k - k_bar)^2 + r) / c: (a, alpha_2, k_bar, r).
    fn objective_coefficients(&self) -> (f64, f64, f64, f64) {
        let p = &self.masses;
        let (M, m, kt, total) = (p.sprung_mass, p.unsprung_mass, p.tyre_rate, p.total_mass());
        let s = self.road_intensity / (2.0 * M * M);
        let (wc, wg) =
            (self.weights.comfort / STANDARD_GRAVITY.powi(2), self.weights.road_holding / self.static_load.powi(2));
        let wt = self.weights.travel / self.available_travel.powi(2);
        let a = s * kt * (wc + wg * total * total);
        let alpha2 = s * (wc * total + wg * total.powi(3));
        let alpha1 = -s * wg * 2.0 * M * m * total * kt;
        let alpha0 = s * wg * M * M * m * kt * kt + wt * self.road_intensity * total / 2.0;
        if alpha2 > 0.0 {
            let k_bar = -alpha1 / (2.0 * alpha2);
            (a, alpha2, k_bar, (alpha0 - alpha2 * k_bar * k_bar).max(0.0))
        } else {
            (a, 0.0, 0.0, alpha0)
        }
    }

    fn check(&self) -> Result<(), OptimiseError> {
        let w = self.weights;
        let positive = |x: f64| x.is_finite() && x > 0.0;
        let ranges = [("wheel rate", self.rate), ("wheel damping", self.damping)];
        for (name, range) in ranges {
            let ok = match range {
                VariableRange::Fixed(v) => positive(v),
                VariableRange::Free { min, max } => positive(min) && positive(max) && max >= min,
            };
            if !ok {
                return Err(OptimiseError::BadRange { variable: name.to_string(), range: format!("{range:?}") });
            }
        }
        if [w.comfort, w.road_holding, w.travel].iter().any(|x| !(x.is_finite() && *x >= 0.0))
            || w.comfort + w.road_holding + w.travel <= 0.0
        {
            return Err(OptimiseError::BadWeights { weights: format!("{w:?}") });
        }
        let params = [
            ("sprung mass", self.masses.sprung_mass),
            ("unsprung mass", self.masses.unsprung_mass),
            ("tyre rate", self.masses.tyre_rate),
            ("road intensity", self.road_intensity),
            ("static load", self.static_load),
            ("available travel", self.available_travel),
            ("travel sigmas", self.travel_sigmas),
            ("baseline rate", self.baseline.0),
            ("baseline damping", self.baseline.1),
        ];
        match params.iter().find(|(_, v)| !positive(*v)) {
            Some((name, v)) => Err(OptimiseError::BadParameter { name: name.to_string(), value: *v }),
            None => Ok(()),
        }
    }

    /// Solve the program (see the module notes).
    pub fn solve(&self) -> Result<ConicOutcome, OptimiseError> {
        self.check()?;
        let baseline = self.evaluate(self.baseline.0, self.baseline.1);
        let mut k_lin = match self.rate {
            VariableRange::Fixed(k) => k,
            VariableRange::Free { min, max } => self.baseline.0.clamp(min, max),
        };
        let (mut iterations, mut passes) = (0, 0);
        loop {
            passes += 1;
            let pass = self.solve_pass(k_lin, baseline.objective, &[])?;
            iterations += pass.iterations;
            let solved = pass.status == SolverStatus::Solved;
            let solver_status = format!("{:?}", pass.status);
            let status = match pass.status {
                SolverStatus::Solved => SolveStatus::Solved,
                SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => SolveStatus::Infeasible,
                SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => SolveStatus::Unbounded,
                _ => SolveStatus::NotSolved,
            };
            let done = |optimum: Option<QuarterCarPoint>, conflicting| {
                let constraints = optimum.map(|p| self.constraint_reports(p.rate, p.damping)).unwrap_or_default();
                ConicOutcome {
                    status,
                    solver_status: solver_status.clone(),
                    iterations,
                    passes,
                    baseline,
                    optimum,
                    constraints,
                    conflicting,
                }
            };
            if !solved {
                let conflicting = if status == SolveStatus::Infeasible {
                    self.conflicting_set(k_lin, baseline.objective, pass.names)?
                } else {
                    Vec::new()
                };
                return Ok(done(None, conflicting));
            }
            let point = self.evaluate(pass.rate, pass.damping);
            let settled = (pass.rate - k_lin).abs() <= PASS_TOLERANCE * k_lin;
            if self.damping_ratio_min.is_none() || settled || passes == MAX_PASSES {
                let status_ok = self.damping_ratio_min.is_none() || settled;
                if !status_ok {
                    let mut outcome = done(None, Vec::new());
                    outcome.status = SolveStatus::NotSolved;
                    outcome.solver_status = "LinearisationNotConverged".to_string();
                    return Ok(outcome);
                }
                return Ok(done(Some(point), Vec::new()));
            }
            k_lin = pass.rate;
        }
    }

    /// A minimal conflicting set by the deletion filter (Chinneck): drop
    /// each constraint in turn and keep it dropped while the rest stays
    /// infeasible; what remains is irreducible.
    fn conflicting_set(&self, k_lin: f64, scale: f64, names: Vec<String>) -> Result<Vec<String>, OptimiseError> {
        let mut dropped: Vec<String> = Vec::new();
        let mut kept = Vec::new();
        for name in names {
            dropped.push(name.clone());
            let pass = self.solve_pass(k_lin, scale, &dropped)?;
            let infeasible =
                matches!(pass.status, SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible);
            if !infeasible {
                dropped.pop();
                kept.push(name);
            }
        }
        Ok(kept)
    }

    fn solve_pass(&self, k_lin: f64, objective_scale: f64, skip: &[String]) -> Result<Pass, OptimiseError> {
        let (k_ref, c_ref) = self.baseline;
        let kt = self.masses.tyre_rate;
        let (a, alpha2, k_bar, r) = self.objective_coefficients();
        // Variables: kappa, gamma, then t, u, rho (each only if used).
        let mut vars = 2;
        let t = (alpha2 > 0.0).then(|| post_inc(&mut vars));
        let u = (r > 0.0).then(|| post_inc(&mut vars));
        let rho = self.damping_ratio_max.map(|_| post_inc(&mut vars));
        let mut rows = Rows::new(vars, skip);
        let (kappa, gamma) = (0, 1);
        let mut cost = vec![0.0; vars];
        cost[gamma] = a * c_ref / objective_scale;
        if let Some(t) = t {
            cost[t] = alpha2 * k_ref * k_ref / c_ref / objective_scale;
            rows.soc(
                "objective",
                [&[(t, 1.0), (gamma, 1.0)], &[(kappa, 2.0)], &[(t, 1.0), (gamma, -1.0)]],
                [0.0, -2.0 * k_bar / k_ref, 0.0],
            );
        }
        if let Some(u) = u {
            cost[u] = r / c_ref / objective_scale;
            rows.soc("objective", [&[(u, 1.0), (gamma, 1.0)], &[], &[(u, 1.0), (gamma, -1.0)]], [0.0, 2.0, 0.0]);
        }
        for (name, index, range, scale) in
            [("wheel_rate", kappa, self.rate, k_ref), ("wheel_damping", gamma, self.damping, c_ref)]
        {
            match range {
                VariableRange::Fixed(v) => rows.zero(&format!("{name}_fixed"), &[(index, 1.0)], -v / scale),
                VariableRange::Free { min, max } => {
                    rows.nonneg(&format!("{name}_min"), &[(index, 1.0)], -min / scale);
                    rows.nonneg(&format!("{name}_max"), &[(index, -1.0)], max / scale);
                }
            }
        }
        if let Some((f_min, f_max)) = self.ride_frequency {
            let k_min = self.rate_for_frequency(f_min).min(1e9 * k_ref);
            rows.nonneg("ride_frequency_min", &[(kappa, 1.0)], -k_min / k_ref);
            let k_max = self.rate_for_frequency(f_max);
            if k_max.is_finite() {
                rows.nonneg("ride_frequency_max", &[(kappa, -1.0)], k_max / k_ref);
            }
        }
        rows.nonneg("travel", &[(gamma, 1.0)], -self.travel_damping() / c_ref);
        if let (Some(zeta), Some(rho)) = (self.damping_ratio_max, rho) {
            // gamma^2 <= beta rho_hat, rho_hat = rho / k_t: ||(2 gamma, beta rho_hat - 1)|| <= beta rho_hat + 1.
            let beta = 4.0 * zeta * zeta * self.masses.sprung_mass * kt / (c_ref * c_ref);
            rows.soc("damping_ratio_max", [&[(rho, beta)], &[(gamma, 2.0)], &[(rho, beta)]], [1.0, 0.0, -1.0]);
            // 1 <= (k / k_t + 1)(1 - rho_hat): ||(2, x - y)|| <= x + y.
            let s = k_ref / kt;
            rows.soc(
                "damping_ratio_max",
                [&[(kappa, s), (rho, -1.0)], &[], &[(kappa, s), (rho, 1.0)]],
                [2.0, 2.0, 0.0],
            );
        }
        if let Some(zeta) = self.damping_ratio_min {
            // Tangent of h(k) = 2 zeta sqrt(M k_r(k)) at k_lin; c >= h(k_lin) + h'(k_lin)(k - k_lin).
            let m_s = self.masses.sprung_mass;
            let kr = self.ride_rate(k_lin);
            let h = 2.0 * zeta * (m_s * kr).sqrt();
            let slope = zeta * (m_s / kr).sqrt() * kt * kt / (k_lin + kt).powi(2);
            rows.nonneg(
                "damping_ratio_min",
                &[(gamma, 1.0), (kappa, -slope * k_ref / c_ref)],
                -(h - slope * k_lin) / c_ref,
            );
        }
        let p = CscMatrix::zeros((vars, vars));
        let a_matrix = CscMatrix::from(rows.a.iter());
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .build()
            .map_err(|e| OptimiseError::Solver { reason: format!("{e:?}") })?;
        let mut solver = DefaultSolver::new(&p, &cost, &a_matrix, &rows.b, &rows.cones, settings)
            .map_err(|e| OptimiseError::Solver { reason: format!("{e:?}") })?;
        solver.solve();
        let sol = &solver.solution;
        Ok(Pass {
            status: sol.status,
            iterations: sol.iterations,
            rate: sol.x[kappa] * k_ref,
            damping: sol.x[gamma] * c_ref,
            names: rows.constraint_names(),
        })
    }

    /// The constraints' values at (`k` [N/m], `c` [N s/m]).
    pub fn constraint_reports(&self, k: f64, c: f64) -> Vec<ConstraintReport> {
        let mut out = Vec::new();
        let mut push = |name: &str, value: f64, bound: f64, kind| {
            let active = (value - bound).abs() <= ACTIVE_TOLERANCE * bound.abs().max(f64::MIN_POSITIVE);
            out.push(ConstraintReport { name: name.to_string(), value, bound, kind, active });
        };
        for (name, value, range) in [("wheel_rate", k, self.rate), ("wheel_damping", c, self.damping)] {
            if let VariableRange::Free { min, max } = range {
                push(&format!("{name}_min"), value, min, BoundKind::Min);
                push(&format!("{name}_max"), value, max, BoundKind::Max);
            }
        }
        if let Some((f_min, f_max)) = self.ride_frequency {
            let f = self.ride_frequency_at(k);
            push("ride_frequency_min", f, f_min, BoundKind::Min);
            push("ride_frequency_max", f, f_max, BoundKind::Max);
        }
        let travel = self.travel_sigmas * self.masses.variances(k, c, self.road_intensity).travel.sqrt();
        push("travel", travel, self.available_travel, BoundKind::Max);
        let zeta = self.damping_ratio_at(k, c);
        if let Some(z) = self.damping_ratio_max {
            push("damping_ratio_max", zeta, z, BoundKind::Max);
        }
        if let Some(z) = self.damping_ratio_min {
            push("damping_ratio_min", zeta, z, BoundKind::Min);
        }
        out
    }
}

fn post_inc(n: &mut usize) -> usize {
    *n += 1;
    *n - 1
}

struct Pass {
    status: SolverStatus,
    iterations: u32,
    rate: f64,
    damping: f64,
    names: Vec<String>,
}

/// Clarabel's constraint rows A x + s = b, s in K, built from affine
/// expressions s = coeffs . x + constant, with a name per row.
struct Rows<'a> {
    vars: usize,
    skip: &'a [String],
    a: Vec<Vec<f64>>,
    b: Vec<f64>,
    cones: Vec<SupportedConeT<f64>>,
    names: Vec<String>,
}

impl<'a> Rows<'a> {
    fn new(vars: usize, skip: &'a [String]) -> Self {
        Rows { vars, skip, a: Vec::new(), b: Vec::new(), cones: Vec::new(), names: Vec::new() }
    }

    fn skipped(&self, name: &str) -> bool {
        self.skip.iter().any(|s| s == name)
    }

    fn row(&mut self, name: &str, coeffs: &[(usize, f64)], constant: f64) {
        let mut row = vec![0.0; self.vars];
        for (i, v) in coeffs {
            row[*i] -= v;
        }
        self.a.push(row);
        self.b.push(constant);
        self.names.push(name.to_string());
    }

    fn zero(&mut self, name: &str, coeffs: &[(usize, f64)], constant: f64) {
        if self.skipped(name) {
            return;
        }
        self.row(name, coeffs, constant);
        self.cones.push(ZeroConeT(1));
    }

    fn nonneg(&mut self, name: &str, coeffs: &[(usize, f64)], constant: f64) {
        if self.skipped(name) {
            return;
        }
        self.row(name, coeffs, constant);
        self.cones.push(NonnegativeConeT(1));
    }

    /// s_0 >= ||(s_1, s_2)||.
    fn soc(&mut self, name: &str, coeffs: [&[(usize, f64)]; 3], constants: [f64; 3]) {
        if self.skipped(name) {
            return;
        }
        for (c, k) in coeffs.iter().zip(constants) {
            self.row(name, c, k);
        }
        self.cones.push(SecondOrderConeT(3));
    }

    /// The distinct constraint names, the objective's epigraph rows excluded.
    fn constraint_names(&self) -> Vec<String> {
        let mut names: Vec<String> = Vec::new();
        for name in &self.names {
            if name != "objective" && !names.contains(name) {
                names.push(name.clone());
            }
        }
        names
    }
}
