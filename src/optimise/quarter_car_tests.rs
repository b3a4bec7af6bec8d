//! Tests of the quarter-car conic path: closed-form optima, a grid search on
//! the independent numerical Lyapunov solution, and infeasible sets.

use super::quarter_car_conic::{QuarterCarProblem, SolveStatus, VariableRange, Weights};
use super::quarter_car_setup::{DesignVariable, SetupRun, quarter_car_rates, quarter_car_study};
use super::quarter_car_variance::QuarterCarMasses;
use crate::dynamics::lyapunov::{road_velocity_psd, white_noise_response};
use crate::dynamics::{ModelKind, build_model};
use crate::ride::ride_report;
use crate::road::{RoadClass, RoadPsd};
use crate::setup::{Setup, parse_setup};
use crate::units::STANDARD_GRAVITY;

/// An FSAE-like front corner.
fn masses() -> QuarterCarMasses {
    QuarterCarMasses { sprung_mass: 37.0, unsprung_mass: 11.4, tyre_rate: 1e5 }
}

fn class_c_60() -> f64 {
    let psd = RoadPsd::iso_class(RoadClass::C);
    road_velocity_psd(psd.gd_n0, crate::road::iso8608::N0, 60.0 / 3.6)
}

fn unconstrained(weights: Weights, rate: VariableRange) -> QuarterCarProblem {
    QuarterCarProblem {
        masses: masses(),
        road_intensity: class_c_60() / 2.0,
        weights,
        static_load: 48.4 * STANDARD_GRAVITY,
        available_travel: 1.0,
        // 0.001 sigma within 1 m: the travel bound is far from active.
        travel_sigmas: 1e-3,
        rate,
        damping: VariableRange::Free { min: 10.0, max: 1e5 },
        baseline: (1.5e4, 800.0),
        ride_frequency: None,
        damping_ratio_max: None,
        damping_ratio_min: None,
    }
}

/// Clarabel stops on a relative duality gap of ~1e-8; the objective is flat
/// at the optimum, so the argmin is good to about sqrt(1e-8) = 1e-4: 1e-3
/// leaves margin and is still five times tighter than the issue's 0.5 %.
const ARGMIN_TOLERANCE: f64 = 1e-3;

fn close(x: f64, y: f64, tol: f64) -> bool {
    (x - y).abs() <= tol * y.abs()
}

#[test]
fn comfort_only_with_the_spring_fixed_gives_the_closed_form_damping() {
    let k = 1.5e4;
    let p = unconstrained(Weights { comfort: 1.0, road_holding: 0.0, travel: 0.0 }, VariableRange::Fixed(k));
    let out = p.solve().unwrap();
    assert_eq!(out.status, SolveStatus::Solved);
    let opt = out.optimum.unwrap();
    let m = masses();
    assert!(close(opt.rate, k, 1e-9));
    // Independent arithmetic: c = k sqrt((M + m) / k_t).
    let expected = k * ((37.0_f64 + 11.4) / 1e5).sqrt();
    assert!(close(opt.damping, expected, ARGMIN_TOLERANCE), "{} vs {expected}", opt.damping);
    // The issue's c = k sqrt(M / k_t) is the m << M limit: 14 % low here.
    let issue = k * (m.sprung_mass / m.tyre_rate).sqrt();
    assert!((opt.damping / issue - 1.0) > 0.1);
}

#[test]
fn comfort_only_with_the_spring_free_puts_it_on_its_lower_bound() {
    let mut p = unconstrained(
        Weights { comfort: 1.0, road_holding: 0.0, travel: 0.0 },
        VariableRange::Free { min: 5e3, max: 6e4 },
    );
    p.ride_frequency = Some((2.5, 5.5));
    let out = p.solve().unwrap();
    let opt = out.optimum.unwrap();
    // Ride frequency 2.5 Hz: k_r = (2 pi 2.5)^2 M, k = k_r k_t / (k_t - k_r).
    let kr = (2.0 * std::f64::consts::PI * 2.5_f64).powi(2) * 37.0;
    let k = kr * 1e5 / (1e5 - kr);
    assert!(close(opt.rate, k, ARGMIN_TOLERANCE));
    assert!(close(opt.damping, k * (48.4_f64 / 1e5).sqrt(), ARGMIN_TOLERANCE));
    let active: Vec<_> = out.constraints.iter().filter(|c| c.active).map(|c| c.name.as_str()).collect();
    assert_eq!(active, ["ride_frequency_min"]);
}

#[test]
fn road_holding_only_matches_its_closed_forms() {
    let w = Weights { comfort: 0.0, road_holding: 1.0, travel: 0.0 };
    let (big_m, m, kt) = (37.0_f64, 11.4_f64, 1e5_f64);
    // Spring fixed: c = sqrt(N(k) / (k_t (M + m)^2)), N from the expanded Lyapunov result.
    let k = 2.5e4;
    let n = (big_m + m).powi(3) * k * k - 2.0 * big_m * m * (big_m + m) * kt * k + big_m * big_m * m * kt * kt;
    let opt = unconstrained(w, VariableRange::Fixed(k)).solve().unwrap().optimum.unwrap();
    assert!(close(opt.damping, (n / (kt * (big_m + m).powi(2))).sqrt(), ARGMIN_TOLERANCE));
    // Both free: k = M m k_t / (M + m)^2, c = sqrt(M^3 m k_t / (M + m)^3).
    let opt = unconstrained(w, VariableRange::Free { min: 1e3, max: 1e5 }).solve().unwrap().optimum.unwrap();
    assert!(close(opt.rate, big_m * m * kt / (big_m + m).powi(2), ARGMIN_TOLERANCE), "{}", opt.rate);
    assert!(close(opt.damping, (big_m.powi(3) * m * kt / (big_m + m).powi(3)).sqrt(), ARGMIN_TOLERANCE));
}

fn fsae() -> Setup {
    parse_setup(include_str!("../../setups/fsae_2022.toml"), "fsae_2022.toml").unwrap()
}

fn fsae_run() -> SetupRun {
    SetupRun {
        velocity_psd: class_c_60(),
        weights: Weights { comfort: 1.0, road_holding: 1.0, travel: 0.2 },
        available_travel: Some(0.025),
        travel_sigmas: 3.0,
    }
}

/// The objective and feasibility of a setup evaluated without the conic
/// module: the dynamics crate's quarter car and Lyapunov solver, the ride
/// report's frequency and damping ratio.
fn independent(setup: &Setup, run: &SetupRun) -> Option<f64> {
    let mut s = setup.clone();
    s.front.tyre_damping_ratio = None;
    s.front.tyre_damping = None;
    let model = build_model(&crate::kinematics::resolve(&s).unwrap(), ModelKind::Quarter, true).unwrap();
    let r = white_noise_response(&model, run.velocity_psd).unwrap();
    let ride = ride_report(&crate::kinematics::resolve(&s).unwrap()).unwrap().front;
    let t = &s.targets;
    let within = |x: f64, band: Option<(f64, f64)>| band.is_none_or(|(lo, hi)| x >= lo && x <= hi);
    let travel = run.available_travel.unwrap();
    let feasible = within(ride.sprung_frequency, t.ride_frequency_front.map(|b| (b.min.si(), b.max.si())))
        && within(ride.damping_ratio, t.damping_ratio.map(|b| (b.min.si(), b.max.si())))
        && run.travel_sigmas * r.travel_rms[0] <= travel;
    let w = run.weights;
    let load = model.corners[0].static_load;
    let j = w.comfort * (r.body_accel_rms / STANDARD_GRAVITY).powi(2)
        + w.road_holding * (r.tyre_load_rms[0].unwrap() / load).powi(2)
        + w.travel * (r.travel_rms[0] / travel).powi(2);
    feasible.then_some(j)
}

/// Refined grid over (heave spring, heave damper): 41 x 41 over the
/// variables' bounds, then twice 41 x 41 over +-2 cells of the best point.
fn grid_search(setup: &Setup, run: &SetupRun, bounds: [(f64, f64); 2]) -> (f64, f64, f64) {
    let [(mut k_lo, mut k_hi), (mut c_lo, mut c_hi)] = bounds;
    let mut best = (f64::INFINITY, 0.0, 0.0);
    let n = 41;
    for _ in 0..3 {
        let (dk, dc) = ((k_hi - k_lo) / (n - 1) as f64, (c_hi - c_lo) / (n - 1) as f64);
        for i in 0..n {
            for j in 0..n {
                let (k, c) = (k_lo + dk * i as f64, c_lo + dc * j as f64);
                let mut s = setup.clone();
                if let crate::setup::Suspension::Decoupled(d) = &mut s.front.suspension {
                    d.heave_spring = crate::units::Stiffness::new(k);
                    d.heave_damper = crate::units::Damping::new(c);
                }
                if let Some(jv) = independent(&s, run).filter(|jv| *jv < best.0) {
                    best = (jv, k, c);
                }
            }
        }
        (k_lo, k_hi) = ((best.1 - 2.0 * dk).max(bounds[0].0), (best.1 + 2.0 * dk).min(bounds[0].1));
        (c_lo, c_hi) = ((best.2 - 2.0 * dc).max(bounds[1].0), (best.2 + 2.0 * dc).min(bounds[1].1));
    }
    best
}

#[test]
fn fsae_conic_optimum_equals_a_grid_search_on_the_lyapunov_objective() {
    let setup = fsae();
    let run = fsae_run();
    let bounds = [(5e3, 8e4), (100.0, 3000.0)];
    let vars = [
        DesignVariable::new("front_heave_spring", Some(bounds[0])).unwrap(),
        DesignVariable::new("front_heave_damper", Some(bounds[1])).unwrap(),
    ];
    let study = quarter_car_study(&crate::kinematics::resolve(&setup).unwrap(), &vars, &run).unwrap();
    let out = study.problem.solve().unwrap();
    assert_eq!(out.status, SolveStatus::Solved, "{out:?}");
    let opt = out.optimum.unwrap();
    let tuned = study.apply(&setup, &opt);
    let (k_el, c_el) = (study.element_at(&vars[0], &opt), study.element_at(&vars[1], &opt));
    // The mapped setup's own quarter car has the optimum's wheel rates (the map is exact, affine).
    let (k_w, c_w) = quarter_car_rates(
        &build_model(&crate::kinematics::resolve(&tuned).unwrap(), ModelKind::Quarter, true).unwrap(),
    );
    assert!(close(k_w, opt.rate, 1e-9) && close(c_w, opt.damping, 1e-9));
    // The conic objective is the independently evaluated one at the same point
    // (closed form vs numerical Lyapunov: 1e-9 for the LU round-off).
    let (j_grid, k_grid, c_grid) = grid_search(&setup, &run, bounds);
    // The optimum sits on active constraints, feasible only to solver
    // tolerance, so the check evaluates it without the targets.
    assert!(close(opt.objective, independent_objective(&tuned, &run), 1e-9));
    // The issue's test: the grid's best is within 0.5 % of the conic optimum,
    // and not better (beyond the solver tolerance).
    assert!(j_grid >= opt.objective * (1.0 - 1e-6), "grid {j_grid} beat conic {}", opt.objective);
    assert!(close(j_grid, opt.objective, 5e-3), "grid {j_grid} conic {}", opt.objective);
    assert!(close(k_grid, k_el, 5e-3), "spring grid {k_grid} conic {k_el}");
    assert!(close(c_grid, c_el, 5e-3), "damper grid {c_grid} conic {c_el}");
}

fn independent_objective(setup: &Setup, run: &SetupRun) -> f64 {
    let mut relaxed = setup.clone();
    relaxed.targets = Default::default();
    let mut s = relaxed.clone();
    s.front.tyre_damping_ratio = None;
    s.front.tyre_damping = None;
    let model = build_model(&crate::kinematics::resolve(&s).unwrap(), ModelKind::Quarter, true).unwrap();
    let r = white_noise_response(&model, run.velocity_psd).unwrap();
    let (w, travel, load) = (run.weights, run.available_travel.unwrap(), model.corners[0].static_load);
    w.comfort * (r.body_accel_rms / STANDARD_GRAVITY).powi(2)
        + w.road_holding * (r.tyre_load_rms[0].unwrap() / load).powi(2)
        + w.travel * (r.travel_rms[0] / travel).powi(2)
}

#[test]
fn a_soft_band_with_a_damping_ceiling_and_a_tight_travel_is_infeasible_and_named() {
    // Travel 9.5 mm at 3 sigma needs c >= 9 q (M + m) / (2 s^2) (about
    // 2000 N s/m); the damping-ratio ceiling 0.7 with the frequency capped at
    // 3 Hz allows about 980. Without the cap the ceiling alone would allow
    // 2 zeta sqrt(M k_t) (the ride rate tends to k_t), about 2690: so the
    // conflict is exactly {ride_frequency_max, travel, damping_ratio_max}.
    let mut p = unconstrained(
        Weights { comfort: 1.0, road_holding: 1.0, travel: 0.0 },
        VariableRange::Free { min: 5e3, max: 1e9 },
    );
    let s = 0.0095_f64;
    p.available_travel = s;
    p.travel_sigmas = 3.0;
    p.ride_frequency = Some((2.5, 3.0));
    p.damping_ratio_max = Some(0.7);
    let m = masses();
    let c_travel = 9.0 * p.road_intensity * m.total_mass() / (2.0 * s * s);
    let kr_max = (2.0 * std::f64::consts::PI * 3.0_f64).powi(2) * m.sprung_mass;
    assert!(c_travel > 2.0 * 0.7 * (m.sprung_mass * kr_max).sqrt(), "the capped band must conflict");
    assert!(c_travel < 2.0 * 0.7 * (m.sprung_mass * m.tyre_rate).sqrt(), "the ceiling alone must not");
    let out = p.solve().unwrap();
    assert_eq!(out.status, SolveStatus::Infeasible, "{out:?}");
    assert_eq!(out.solver_status, "PrimalInfeasible");
    assert!(out.optimum.is_none() && out.constraints.is_empty());
    let mut named = out.conflicting.clone();
    named.sort();
    assert_eq!(named, ["damping_ratio_max", "ride_frequency_max", "travel"]);
    // Dropping the ceiling alone restores feasibility, as the analysis says.
    p.damping_ratio_max = None;
    assert_eq!(p.solve().unwrap().status, SolveStatus::Solved);
}

/// The element maps against the installation formulas written out by hand:
/// decoupled k_el = 2 MR^2 k_w (FSAE heave MR 0.5: gain 2), corner
/// k_el = MR^2 k_w (club single seater, spring MR 1.20: gain 1 / 1.44).
#[test]
fn element_maps_are_the_installation_ratios() {
    let run = fsae_run();
    let vars = [DesignVariable::new("front_heave_spring", None).unwrap()];
    let study = quarter_car_study(&crate::kinematics::resolve(&fsae()).unwrap(), &vars, &run).unwrap();
    // Affine map read off two model builds: exact but for round-off.
    assert!(close(study.spring_map.1, 1.0 / (2.0 * 0.5 * 0.5), 1e-12));
    assert!(study.spring_map.0.abs() < 1e-6);
    let club = parse_setup(include_str!("../../setups/club_single_seater.toml"), "club.toml").unwrap();
    let vars = [DesignVariable::new("front_spring", None).unwrap()];
    let study = quarter_car_study(
        &crate::kinematics::resolve(&club).unwrap(),
        &vars,
        &SetupRun { available_travel: None, ..run },
    )
    .unwrap();
    assert!(close(study.spring_map.1, 1.0 / (1.2 * 1.2), 1e-12), "{:?}", study.spring_map);
}

/// An interior optimum: grip only, no targets, a loose travel budget. The
/// conic optimum, the grid search and the closed form (k_0, c) all agree.
#[test]
fn fsae_grip_only_interior_optimum_equals_grid_search_and_closed_form() {
    let mut setup = fsae();
    setup.targets = Default::default();
    let run = SetupRun { weights: Weights { comfort: 0.0, road_holding: 1.0, travel: 0.0 }, ..fsae_run() };
    let bounds = [(5e3, 8e4), (100.0, 3000.0)];
    let vars = [
        DesignVariable::new("front_heave_spring", Some(bounds[0])).unwrap(),
        DesignVariable::new("front_heave_damper", Some(bounds[1])).unwrap(),
    ];
    let study = quarter_car_study(&crate::kinematics::resolve(&setup).unwrap(), &vars, &run).unwrap();
    let out = study.problem.solve().unwrap();
    let opt = out.optimum.unwrap();
    assert!(out.constraints.iter().all(|c| !c.active), "{:?}", out.constraints);
    let m = study.problem.masses;
    let (big_m, mu, kt) = (m.sprung_mass, m.unsprung_mass, m.tyre_rate);
    assert!(close(opt.rate, big_m * mu * kt / (big_m + mu).powi(2), ARGMIN_TOLERANCE));
    assert!(close(opt.damping, (big_m.powi(3) * mu * kt / (big_m + mu).powi(3)).sqrt(), ARGMIN_TOLERANCE));
    let (j_grid, k_grid, c_grid) = grid_search(&setup, &run, bounds);
    let (k_el, c_el) = (study.element_at(&vars[0], &opt), study.element_at(&vars[1], &opt));
    assert!(j_grid >= opt.objective * (1.0 - 1e-6), "grid {j_grid} beat conic {}", opt.objective);
    assert!(close(j_grid, opt.objective, 5e-3));
    assert!(close(k_grid, k_el, 5e-3), "spring grid {k_grid} conic {k_el}");
    assert!(close(c_grid, c_el, 5e-3), "damper grid {c_grid} conic {c_el}");
}
