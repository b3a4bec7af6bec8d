//! Yaw moment diagram speed: a 17 x 25 (beta x delta) grid at constant
//! speed with the MF 6.1 tyres of the shipped club single-seater, the
//! diagram the TUI redraws on every edit; and one steady-state point.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use setupbench::handling::{HandlingCar, Solver, SolverSettings, YmdMode, YmdRequest, yaw_moment_diagram};
use setupbench::setup::{SetupOrigin, load_setup};

fn car() -> HandlingCar {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("setups/club_single_seater.toml");
    let setup = load_setup(&path).unwrap();
    HandlingCar::from_setup(&setupbench::kinematics::resolve(&setup).unwrap(), &SetupOrigin::File(path)).unwrap()
}

fn degrees(n: usize, max: f64) -> Vec<f64> {
    (0..n).map(|i| (-max + 2.0 * max * i as f64 / (n - 1) as f64).to_radians()).collect()
}

fn grid(c: &mut Criterion) {
    let car = car();
    let request = YmdRequest::new(YmdMode::ConstantSpeed { speed: 20.0 }, degrees(17, 8.0), degrees(25, 12.0));
    let mut group = c.benchmark_group("handling");
    group.bench_function("ymd_17x25_mf", |b| b.iter(|| yaw_moment_diagram(black_box(&car), &request).unwrap()));
    let solver = Solver::new(&car, YmdMode::ConstantSpeed { speed: 20.0 }, SolverSettings::default()).unwrap();
    group.bench_function("steady_state_point_mf", |b| b.iter(|| solver.solve(black_box(0.02), black_box(0.05), 0.0)));
    group.finish();
}

criterion_group!(benches, grid);
criterion_main!(benches);
