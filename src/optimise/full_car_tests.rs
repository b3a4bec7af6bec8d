//! Tests of the SQP and the full-car optimisation against independent
//! answers: the quarter-car conic optimum, a Nelder-Mead search, a Taylor
//! test of the gradient, and named infeasible sets.

use super::OptimiseError;
use super::full_car::optimise;
use super::objective::{OBJECTIVE_POINTS, evaluate};
use super::problem::{FullCarProblem, Limits, ObjectiveWeights, Scenario, Variable};
use super::quarter_car_conic::{BoundKind, QuarterCarProblem, SolveStatus, VariableRange, Weights};
use super::quarter_car_variance::QuarterCarMasses;
use super::sqp::{self, SqpOptions, SqpStatus};
use crate::dynamics::lyapunov::road_velocity_psd;
use crate::dynamics::scenario::{RoadRun, SPECTRAL_POINTS};
use crate::road::{FrequencyBand, RoadClass, RoadPsd};
use crate::setup::{Band, EMBEDDED_DEFAULT, parse_setup};
use crate::units::{Quantity, STANDARD_GRAVITY};

pub(super) fn class_run(class: RoadClass, speed: f64, seed: u64) -> RoadRun {
    RoadRun { psd: RoadPsd::iso_class(class), band: FrequencyBand::ISO, speed, length: 500.0, dx: 0.05, seed }
}

pub(super) fn fsae_problem(names: &[&str], weights: ObjectiveWeights) -> FullCarProblem {
    FullCarProblem {
        grids: Default::default(),
        baseline: crate::kinematics::resolve(&parse_setup(EMBEDDED_DEFAULT, "fsae").unwrap()).unwrap(),
        variables: names.iter().map(|n| Variable::new(n, None, None).unwrap()).collect(),
        scenarios: vec![Scenario {
            name: "C 60 km/h".into(),
            weight: 1.0,
            run: class_run(RoadClass::C, 60.0 / 3.6, 1),
        }],
        weights,
        limits: Limits { available_travel: (0.025, 0.025), travel_sigmas: 3.0, max_static_sag: None },
    }
}

pub(super) const SIX: [&str; 6] = [
    "front_heave_spring",
    "rear_heave_spring",
    "front_heave_damper",
    "rear_heave_damper",
    "front_roll_damper",
    "rear_roll_damper",
];

pub(super) const WEIGHTS: ObjectiveWeights = ObjectiveWeights { comfort: 1.0, grip: 1.0, travel: 0.2 };

#[test]
fn fsae_six_variables_solve_to_a_kkt_point() {
    let problem = fsae_problem(&SIX, WEIGHTS);
    let out = optimise(&problem, &SqpOptions::default(), &mut |_, _, _| {}).unwrap();
    assert_eq!(out.status, SolveStatus::Solved, "{:?}", out.sqp_status);
    assert_eq!(out.clarabel_status, "Solved");
    assert!(out.kkt_residual <= 1e-6);
    assert!(out.evaluation_after.unwrap().objective < out.evaluation_before.objective);
}

/// The quarter-car conic problem (closed-form variances, w = 2 road) with
/// ride-frequency, travel and both damping-ratio bounds, handed to the SQP
/// as a black box: both must reach the same optimum. Clarabel's argmin is
/// good to ~1e-4 on the flat objective (quarter_car_tests), so 1e-3 on the
/// variables and 1e-6 on the objective.
#[test]
fn sqp_reaches_the_conic_optimum_on_the_quarter_car() {
    let psd = RoadPsd::iso_class(RoadClass::C);
    let problem = QuarterCarProblem {
        masses: QuarterCarMasses { sprung_mass: 37.0, unsprung_mass: 11.4, tyre_rate: 1e5 },
        road_intensity: road_velocity_psd(psd.gd_n0, crate::road::iso8608::N0, 60.0 / 3.6) / 2.0,
        weights: Weights { comfort: 1.0, road_holding: 1.0, travel: 0.2 },
        static_load: 48.4 * STANDARD_GRAVITY,
        available_travel: 0.025,
        travel_sigmas: 3.0,
        rate: VariableRange::Free { min: 5e3, max: 6e4 },
        damping: VariableRange::Free { min: 100.0, max: 5000.0 },
        baseline: (1.5e4, 800.0),
        ride_frequency: Some((2.5, 5.5)),
        damping_ratio_max: Some(0.7),
        damping_ratio_min: Some(0.5),
    };
    let conic = problem.solve().unwrap();
    assert_eq!(conic.status, SolveStatus::Solved);
    let conic_opt = conic.optimum.unwrap();
    let (k0, c0) = problem.baseline;
    let j0 = problem.evaluate(k0, c0).objective;
    let f = |x: &[f64]| -> Result<Vec<f64>, OptimiseError> {
        let (k, c) = (x[0] * k0, x[1] * c0);
        let mut out = vec![problem.evaluate(k, c).objective / j0];
        for r in problem.constraint_reports(k, c).iter().filter(|r| !r.name.starts_with("wheel_")) {
            out.push(match r.kind {
                BoundKind::Max => (r.value - r.bound) / r.bound,
                BoundKind::Min => (r.bound - r.value) / r.bound,
            });
        }
        Ok(out)
    };
    let bounds = [(5e3 / k0, 6e4 / k0), (100.0 / c0, 5000.0 / c0)];
    let out = sqp::solve(&f, None, &[1.0, 1.0], &bounds, &SqpOptions::default(), &mut |_, _, _| {}).unwrap();
    assert_eq!(out.status, SqpStatus::Solved, "{out:?}");
    let (k, c) = (out.x[0] * k0, out.x[1] * c0);
    assert!((k - conic_opt.rate).abs() < 1e-3 * conic_opt.rate, "{k} vs {}", conic_opt.rate);
    assert!((c - conic_opt.damping).abs() < 1e-3 * conic_opt.damping, "{c} vs {}", conic_opt.damping);
    let j = problem.evaluate(k, c).objective;
    assert!((j - conic_opt.objective).abs() < 1e-6 * conic_opt.objective, "{j} vs {}", conic_opt.objective);
}

/// Nelder-Mead (Lagarias et al. 1998 coefficients 1, 2, 1/2, 1/2) on the
/// exact-penalty function f + P sum max(0, g), box by projection.
fn nelder_mead(
    f: &dyn Fn(&[f64]) -> f64,
    x0: &[f64],
    bounds: &[(f64, f64)],
    size: f64,
    evals: usize,
) -> (Vec<f64>, f64) {
    let n = x0.len();
    let clamp = |x: Vec<f64>| -> Vec<f64> { x.iter().zip(bounds).map(|(v, (lo, hi))| v.clamp(*lo, *hi)).collect() };
    let mut simplex: Vec<(Vec<f64>, f64)> = (0..=n)
        .map(|i| {
            let mut x = x0.to_vec();
            if i > 0 {
                x[i - 1] *= 1.0 + size;
            }
            let x = clamp(x);
            let v = f(&x);
            (x, v)
        })
        .collect();
    let mut used = n + 1;
    while used < evals {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let centroid: Vec<f64> = (0..n).map(|j| simplex[..n].iter().map(|p| p.0[j]).sum::<f64>() / n as f64).collect();
        let worst = simplex[n].clone();
        let along = |t: f64| clamp((0..n).map(|j| centroid[j] + t * (worst.0[j] - centroid[j])).collect());
        let r = along(-1.0);
        let fr = f(&r);
        used += 1;
        if fr < simplex[0].1 {
            let e = along(-2.0);
            let fe = f(&e);
            used += 1;
            simplex[n] = if fe < fr { (e, fe) } else { (r, fr) };
        } else if fr < simplex[n - 1].1 {
            simplex[n] = (r, fr);
        } else {
            let c = if fr < worst.1 { along(-0.5) } else { along(0.5) };
            let fc = f(&c);
            used += 1;
            if fc < worst.1.min(fr) {
                simplex[n] = (c, fc);
            } else {
                let best = simplex[0].0.clone();
                for p in simplex.iter_mut().skip(1) {
                    let x = clamp(p.0.iter().zip(&best).map(|(a, b)| b + 0.5 * (a - b)).collect());
                    p.1 = f(&x);
                    p.0 = x;
                    used += 1;
                }
            }
        }
    }
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    simplex.swap_remove(0)
}

/// The full-car SQP optimum of four variables (both heave springs, both
/// heave dampers) against Nelder-Mead restarted from its own best point:
/// the objectives agree within 1 % and Nelder-Mead finds nothing better by
/// more than that.
#[test]
fn full_car_sqp_agrees_with_nelder_mead() {
    let names = ["front_heave_spring", "rear_heave_spring", "front_heave_damper", "rear_heave_damper"];
    let problem = fsae_problem(&names, WEIGHTS);
    let out = optimise(&problem, &SqpOptions::default(), &mut |_, _, _| {}).unwrap();
    assert_eq!(out.status, SolveStatus::Solved);
    let j_sqp = out.evaluation_after.as_ref().unwrap().objective;
    let base = problem.baseline_values().unwrap();
    let bounds: Vec<(f64, f64)> =
        problem.bounds().unwrap().iter().zip(&base).map(|((lo, hi), b)| (lo / b, hi / b)).collect();
    let penalised = |x: &[f64]| -> f64 {
        let v: Vec<f64> = x.iter().zip(&base).map(|(a, b)| a * b).collect();
        let e = evaluate(&problem, &v, OBJECTIVE_POINTS).unwrap();
        e.objective + 1e3 * e.constraints.iter().map(|c| c.scaled().max(0.0)).sum::<f64>()
    };
    let mut best = (vec![1.0; 4], penalised(&[1.0; 4]));
    for size in [0.3, 0.1, 0.03] {
        best = nelder_mead(&penalised, &best.0.clone(), &bounds, size, 500);
    }
    let j_nm = best.1;
    assert!((j_sqp - j_nm).abs() <= 0.01 * j_nm, "SQP {j_sqp} vs Nelder-Mead {j_nm}");
    assert!(j_sqp <= j_nm * (1.0 + 1e-3), "Nelder-Mead found a better point: {j_nm} < {j_sqp}");
}

/// Taylor test of the central-difference gradient on the full-car spectral
/// objective: the remainder f(x + t d) - f(x) - t grad.d must fall as t^2
/// (ratio 4 on halving t) for a gradient that is right, and as t for one
/// that is wrong.
#[test]
fn full_car_gradient_passes_the_taylor_test() {
    let problem = fsae_problem(&SIX, WEIGHTS);
    let base = problem.baseline_values().unwrap();
    let f = |x: &[f64]| -> Result<Vec<f64>, OptimiseError> {
        let v: Vec<f64> = x.iter().zip(&base).map(|(a, b)| a * b).collect();
        Ok(vec![evaluate(&problem, &v, OBJECTIVE_POINTS)?.objective])
    };
    let x = vec![1.0; 6];
    let lin = super::gradient::central_jacobian(&f, &x, f(&x).unwrap(), 1e-5).unwrap();
    let d = [0.3, -0.2, 0.5, 0.1, -0.4, 0.25];
    let slope: f64 = lin.jacobian[0].iter().zip(&d).map(|(g, di)| g * di).sum();
    let remainder = |t: f64| {
        let xt: Vec<f64> = x.iter().zip(&d).map(|(a, b)| a + t * b).collect();
        (f(&xt).unwrap()[0] - lin.values[0] - t * slope).abs()
    };
    for t in [0.04, 0.02, 0.01] {
        let ratio = remainder(t) / remainder(t / 2.0);
        assert!((3.5..4.5).contains(&ratio), "t {t}: ratio {ratio}");
    }
}

/// The optimiser's 400-point spectral grid against `spectral_run`'s 1200
/// points, at the baseline and a stiff, lightly damped corner of the box.
#[test]
fn the_objective_grid_is_converged() {
    let problem = fsae_problem(&SIX, WEIGHTS);
    let base = problem.baseline_values().unwrap();
    let stiff: Vec<f64> = base.iter().enumerate().map(|(i, b)| if i < 2 { 3.0 * b } else { 0.5 * b }).collect();
    for v in [base, stiff] {
        let coarse = evaluate(&problem, &v, OBJECTIVE_POINTS).unwrap().objective;
        let fine = evaluate(&problem, &v, SPECTRAL_POINTS).unwrap().objective;
        assert!((coarse - fine).abs() < 1e-4 * fine, "{coarse} vs {fine}");
    }
}

/// A front ride-frequency ceiling of 2 Hz cannot be met with the front heave
/// spring held at 20 N/mm or more: infeasible, naming the ceiling and the
/// spring's lower bound.
#[test]
fn an_infeasible_set_is_reported_with_its_constraints_named() {
    let mut problem = fsae_problem(&["front_heave_spring"], WEIGHTS);
    problem.variables[0].bounds = Some((20e3, 80e3));
    problem.baseline = problem
        .baseline
        .edited(|s| s.targets.ride_frequency_front = Some(Band { min: Quantity::new(1.0), max: Quantity::new(2.0) }))
        .unwrap();
    let out = optimise(&problem, &SqpOptions::default(), &mut |_, _, _| {}).unwrap();
    assert_eq!(out.status, SolveStatus::Infeasible, "{:?}", out.sqp_status);
    assert!(out.after.is_none() && out.evaluation_after.is_none());
    assert!(out.conflicting.contains(&"ride_frequency_front_max".to_string()), "{:?}", out.conflicting);
    assert!(out.conflicting.contains(&"front_heave_spring_min".to_string()), "{:?}", out.conflicting);
}

/// The analytic gradient (dH/dp = -A^-1 dA/dp H on the grid, chain rule to
/// the objective and the travel constraints; `spectral_gradient`) against
/// central differences of the values: agreement within 1e-6 of the largest
/// component (central differences with h = 1e-5 relative carry ~1e-9
/// truncation and round-off: far inside), and a Taylor test of the
/// analytic gradient itself: the remainder f(x + t d) - f(x) - t grad.d
/// falls as t^2 (ratio 4 +- 0.5 on halving t) only if the gradient is right.
#[test]
fn the_analytic_gradient_matches_central_differences_and_passes_the_taylor_test() {
    use super::objective::evaluate_with_gradient;
    let mut problem = fsae_problem(&SIX, WEIGHTS);
    problem.variables.push(Variable::new("front_roll_spring", None, None).unwrap());
    let base = problem.baseline_values().unwrap();
    let x: Vec<f64> = base.iter().enumerate().map(|(i, b)| b * (1.0 + 0.1 * i as f64)).collect();
    let (e, g) = evaluate_with_gradient(&problem, &x, OBJECTIVE_POINTS).unwrap();
    let plain = evaluate(&problem, &x, OBJECTIVE_POINTS).unwrap();
    assert!((e.objective - plain.objective).abs() <= 1e-12 * plain.objective);
    let values = |v: &[f64]| -> Vec<f64> {
        let e = evaluate(&problem, v, OBJECTIVE_POINTS).unwrap();
        std::iter::once(e.objective).chain(e.constraints.iter().map(|c| c.value)).collect()
    };
    let analytic: Vec<Vec<f64>> = std::iter::once(g.objective.clone()).chain(g.constraints.iter().cloned()).collect();
    for i in 0..x.len() {
        let h = 1e-5 * x[i];
        let (mut p, mut m) = (x.clone(), x.clone());
        p[i] += h;
        m[i] -= h;
        let (vp, vm) = (values(&p), values(&m));
        for (k, row) in analytic.iter().enumerate() {
            let fd = (vp[k] - vm[k]) / (2.0 * h);
            let scale = row.iter().zip(&x).fold(0.0_f64, |a, (d, xi)| a.max((d * xi).abs()));
            assert!(((row[i] - fd) * x[i]).abs() <= 1e-6 * scale.max(1e-300), "row {k} var {i}: {} vs {fd}", row[i]);
        }
    }
    let d: Vec<f64> = [0.3, -0.2, 0.5, 0.1, -0.4, 0.25, 0.35].iter().zip(&x).map(|(a, b)| a * b).collect();
    let slope: f64 = g.objective.iter().zip(&d).map(|(a, b)| a * b).sum();
    let remainder = |t: f64| {
        let xt: Vec<f64> = x.iter().zip(&d).map(|(a, b)| a + t * b).collect();
        (evaluate(&problem, &xt, OBJECTIVE_POINTS).unwrap().objective - e.objective - t * slope).abs()
    };
    for t in [0.04, 0.02, 0.01] {
        let ratio = remainder(t) / remainder(t / 2.0);
        assert!((3.5..4.5).contains(&ratio), "t {t}: ratio {ratio}");
    }
}

/// The comfort/grip front of the FSAE car with every element free (eight
/// variables): every point solved, none dominated, and along the weights
/// (grip share rising) comfort never improves and grip never worsens
/// (weighted-sum minima; a slack of 1e-6 relative covers the KKT tolerance).
#[test]
fn the_pareto_front_is_solved_and_monotone() {
    let setup = parse_setup(EMBEDDED_DEFAULT, "fsae").unwrap();
    let mut problem = fsae_problem(&[], WEIGHTS);
    problem.variables =
        super::posing::default_variables(&setup).into_iter().map(|v| Variable { step: None, ..v }).collect();
    let front = super::pareto::pareto_front(&problem, 5, &SqpOptions::default(), &mut |_, _, _, _| {}).unwrap();
    assert_eq!(front.len(), 5);
    for p in &front {
        assert_eq!(p.outcome.status, SolveStatus::Solved, "{:?}", p.outcome.sqp_status);
        assert!(!p.dominated);
    }
    for w in front.windows(2) {
        let (a, b) = (w[0].terms.unwrap(), w[1].terms.unwrap());
        assert!(b.comfort >= a.comfort * (1.0 - 1e-6), "{a:?} -> {b:?}");
        assert!(b.grip <= a.grip * (1.0 + 1e-6), "{a:?} -> {b:?}");
    }
    let (first, last) = (front[0].terms.unwrap(), front[4].terms.unwrap());
    assert!(last.comfort > first.comfort && last.grip < first.grip, "{first:?} {last:?}");
}
