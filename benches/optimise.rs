//! The quarter-car conic optimisation (FSAE front axle, heave spring and
//! damper, class C at 60 km/h, with the setup's targets: three passes of the
//! lower damping-ratio linearisation), and the full-car SQP with six
//! variables (both heave springs, heave and roll dampers; class C at
//! 60 km/h, the setup's targets, 3-sigma travel in 25 mm), with analytic
//! gradients; and a 9-point comfort/grip Pareto front of the same problem
//! (each point warm-started from its neighbour).

use criterion::{Criterion, criterion_group, criterion_main};
use setupbench::dynamics::{RoadRun, road_velocity_psd};
use setupbench::optimise::{
    DesignVariable, FullCarProblem, Limits, ObjectiveWeights, Scenario, SetupRun, Variable, Weights, optimise,
    quarter_car_study,
};
use setupbench::optimise::{SqpOptions, pareto_front};
use setupbench::road::{FrequencyBand, N0, RoadClass, RoadPsd};
use setupbench::setup::parse_setup;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let setup = parse_setup(include_str!("../setups/fsae_2022.toml"), "fsae_2022.toml").unwrap();
    // The resolution stage runs once per load or edit, outside the timed work.
    let resolved = setupbench::kinematics::resolve(&setup).unwrap();
    let psd = RoadPsd::iso_class(RoadClass::C);
    let run = SetupRun {
        velocity_psd: road_velocity_psd(psd.gd_n0, N0, 60.0 / 3.6),
        weights: Weights { comfort: 1.0, road_holding: 1.0, travel: 0.2 },
        available_travel: Some(0.025),
        travel_sigmas: 3.0,
    };
    let vars = [
        DesignVariable::new("front_heave_spring", None).unwrap(),
        DesignVariable::new("front_heave_damper", None).unwrap(),
    ];
    c.bench_function("quarter_car_conic_fsae_front", |b| {
        b.iter(|| quarter_car_study(black_box(&resolved), &vars, &run).unwrap().problem.solve().unwrap())
    });
    let names = [
        "front_heave_spring",
        "rear_heave_spring",
        "front_heave_damper",
        "rear_heave_damper",
        "front_roll_damper",
        "rear_roll_damper",
    ];
    let problem = FullCarProblem {
        grids: Default::default(),
        baseline: resolved.clone(),
        variables: names.iter().map(|n| Variable::new(n, None, None).unwrap()).collect(),
        scenarios: vec![Scenario {
            name: "C 60 km/h".into(),
            weight: 1.0,
            run: RoadRun { psd, band: FrequencyBand::ISO, speed: 60.0 / 3.6, length: 500.0, dx: 0.05, seed: 1 },
        }],
        weights: ObjectiveWeights { comfort: 1.0, grip: 1.0, travel: 0.2 },
        limits: Limits { available_travel: (0.025, 0.025), travel_sigmas: 3.0, max_static_sag: None },
    };
    let mut group = c.benchmark_group("full_car");
    group.sample_size(10);
    group.bench_function("sqp_fsae_six_variables", |b| {
        b.iter(|| optimise(black_box(&problem), &SqpOptions::default(), &mut |_, _, _| {}).unwrap())
    });
    group.bench_function("pareto_fsae_six_variables_nine_points", |b| {
        b.iter(|| pareto_front(black_box(&problem), 9, &SqpOptions::default(), &mut |_, _, _, _| {}).unwrap())
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
