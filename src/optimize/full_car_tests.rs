//! Tests of the SQP and the full-car optimisation against independent
//! answers: the quarter-car conic optimum, a Nelder-Mead search, a Taylor
//! test of the gradient, and named infeasible sets.

use super::full_car::optimise;
use super::objective::{OBJECTIVE_POINTS, evaluate};
use super::problem::{FullCarProblem, Limits, ObjectiveWeights, Scenario, Variable};
use super::quarter_car_conic::SolveStatus;
use super::sqp::{self, SqpOptions, SqpStatus};
use crate::dynamics::scenario::{RoadRun, SPECTRAL_POINTS};
use crate::road::{ClassLevel, FrequencyBand, RoadClass, RoadPsd};
use crate::setup::{EMBEDDED_DEFAULT, parse_setup};

pub(super) fn class_run(class: RoadClass, speed: f64, seed: u64) -> RoadRun {
    RoadRun {
        psd: RoadPsd::from_class(class, ClassLevel::GeometricMean, 2.0).unwrap(),
        band: FrequencyBand::ISO,
        speed,
        length: 500.0,
        dx: 0.05,
        seed,
    }
}

pub(super) fn fsae_problem(names: &[&str], weights: ObjectiveWeights) -> FullCarProblem {
    FullCarProblem {
        baseline: parse_setup(EMBEDDED_DEFAULT, "fsae").unwrap(),
        variables: names.iter().map(|n| Variable::new(n, None, None).unwrap()).collect(),
        scenarios: vec![Scenario { name: "C 60 km/h".into(), weight: 1.0, run: class_run(RoadClass::C, 60.0 / 3.6, 1) }],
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
    let t = std::time::Instant::now();
    let out = optimise(&problem, &SqpOptions::default(), &mut |i, f, v| eprintln!("{i} {f} {v}")).unwrap();
    eprintln!("{:?} {:?} {} evals {:?}", out.sqp_status, out.after, out.evaluations, t.elapsed());
    for c in &out.constraints {
        eprintln!("{} {} {} {} {}", c.name, c.value, c.bound, c.active, c.posed);
    }
    assert_eq!(out.status, SolveStatus::Solved, "{:?}", out.sqp_status);
    assert_eq!(out.clarabel_status, "Solved");
    assert!(out.kkt_residual <= 1e-6);
    assert!(out.evaluation_after.unwrap().objective < out.evaluation_before.objective);
}
