//! The quarter-car conic optimisation (FSAE front axle, heave spring and
//! damper, class C at 60 km/h, with the setup's targets: three passes of the
//! lower damping-ratio linearisation).

use criterion::{Criterion, criterion_group, criterion_main};
use setupbench::dynamics::lyapunov::road_velocity_psd;
use setupbench::optimize::{DesignVariable, SetupRun, Weights, quarter_car_study};
use setupbench::road::{ClassLevel, RoadClass, RoadPsd, iso8608::N0};
use setupbench::setup::parse_setup;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let setup = parse_setup(include_str!("../setups/fsae_2022.toml"), "fsae_2022.toml").unwrap();
    let psd = RoadPsd::from_class(RoadClass::C, ClassLevel::GeometricMean, 2.0).unwrap();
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
        b.iter(|| quarter_car_study(black_box(&setup), &vars, &run).unwrap().problem.solve().unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
