//! Speed of the ride-dynamics paths the optimiser and the TUI call: a full
//! spectral evaluation, a full-car time simulation of 1 km at 60 km/h
//! (class B and, the case, class C: whole run, and the integration
//! alone with the cached factorisations and with full Newton, the path it
//! replaced), and the full car's damped (state-space) and undamped modes.

use criterion::{Criterion, criterion_group, criterion_main};
use setupbench::dynamics::{
    ModelKind, ProfileRoad, RoadRun, RunGrid, SPECTRAL_POINTS, TimeOptions, build_model, road_profile, simulate,
    simulate_newton, spectral_run, time_run,
};
use setupbench::road::{FrequencyBand, RoadClass, RoadPsd};
use setupbench::setup::{EMBEDDED_DEFAULT, parse_setup};
use std::hint::black_box;

fn dynamics(c: &mut Criterion) {
    let setup = parse_setup(EMBEDDED_DEFAULT, "bench").unwrap();
    // The resolution stage runs once per load or edit, outside the timed work.
    let resolved = setupbench::kinematics::resolve(&setup).unwrap();
    let run = RoadRun {
        psd: RoadPsd::iso_class(RoadClass::B),
        band: FrequencyBand::ISO,
        speed: 60.0 / 3.6,
        length: 1000.0,
        dx: 0.05,
        seed: 1,
    };
    c.bench_function("full_car_spectral_1200_frequencies", |b| {
        b.iter(|| spectral_run(black_box(&resolved), ModelKind::Full, true, &run).unwrap())
    });
    // The same run with the road already sampled on the grid (a study's
    // points, the optimiser's iterates, the TUI's edits): the car's side only.
    let grid = RunGrid::new(&resolved, ModelKind::Full, &run, SPECTRAL_POINTS).unwrap();
    c.bench_function("full_car_spectral_1200_frequencies_road_sampled", |b| {
        b.iter(|| grid.spectral_run(black_box(&resolved), true).unwrap())
    });
    let model =
        setupbench::dynamics::build_model(&setupbench::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true)
            .unwrap();
    c.bench_function("full_car_damped_modes", |b| b.iter(|| setupbench::dynamics::damped_modes(black_box(&model))));
    c.bench_function("full_car_undamped_modes", |b| b.iter(|| setupbench::dynamics::modes(black_box(&model))));
    let mut group = c.benchmark_group("time_domain");
    group.sample_size(10);
    group.bench_function("full_car_1km_60kmh", |b| {
        b.iter(|| time_run(black_box(&resolved), ModelKind::Full, true, &run).unwrap())
    });
    group.bench_function("quarter_car_1km_60kmh", |b| {
        b.iter(|| time_run(black_box(&resolved), ModelKind::Quarter, true, &run).unwrap())
    });
    let class_c = RoadRun { psd: RoadPsd::iso_class(RoadClass::C), ..run };
    group.bench_function("full_car_1km_60kmh_class_c", |b| {
        b.iter(|| time_run(black_box(&resolved), ModelKind::Full, true, &class_c).unwrap())
    });
    let model = build_model(&setupbench::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true).unwrap();
    let profile = road_profile(&setup, ModelKind::Full, &class_c).unwrap();
    let road = ProfileRoad::new(&profile, class_c.speed, model.wheelbase);
    let options = TimeOptions { duration: road.duration(), max_step: profile.dx() / class_c.speed, warmup: 1.0 };
    group.bench_function("full_car_1km_60kmh_class_c_integration_cached", |b| {
        b.iter(|| simulate(black_box(&model), &road, &options).unwrap())
    });
    group.bench_function("full_car_1km_60kmh_class_c_integration_newton", |b| {
        b.iter(|| simulate_newton(black_box(&model), &road, &options).unwrap())
    });
    group.finish();
}

criterion_group!(benches, dynamics);
criterion_main!(benches);
