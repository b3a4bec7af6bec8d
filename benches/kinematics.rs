//! Speed of the kinematics the TUI re-runs on every hardpoint edit: a
//! 61-point single-wheel sweep of one corner (-30 to 30 mm, 1 mm steps,
//! with every output), the same for heave (both corners), and the static
//! resolution the ride report now performs.

use criterion::{Criterion, criterion_group, criterion_main};
use setupbench::kinematics::{AxleKinematics, SweepKind, context, resolve, sweep};
use setupbench::setup::{EMBEDDED_DEFAULT, parse_setup};
use std::hint::black_box;

fn kinematics(c: &mut Criterion) {
    let setup = parse_setup(EMBEDDED_DEFAULT, "bench").unwrap();
    let h = setup.front.hardpoints.as_ref().unwrap();
    let k = AxleKinematics::new(h, &setup.front.suspension);
    let ctx = context(&setup, true);
    c.bench_function("kinematics_bump_sweep_61_points", |b| {
        b.iter(|| sweep(black_box(&k), &ctx, SweepKind::Bump, -0.03, 0.03, 0.001))
    });
    c.bench_function("kinematics_heave_sweep_61_points", |b| {
        b.iter(|| sweep(black_box(&k), &ctx, SweepKind::Heave, -0.03, 0.03, 0.001))
    });
    c.bench_function("kinematics_resolve_setup", |b| b.iter(|| resolve(black_box(&setup)).unwrap()));
}

criterion_group!(benches, kinematics);
criterion_main!(benches);
