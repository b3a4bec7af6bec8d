//! Speed of the static ride path the TUI runs on every edit: parse and
//! validate a setup, compute its ride report, select springs.

use criterion::{Criterion, criterion_group, criterion_main};
use setupbench::ride::{SpringTargets, ride_report, select_springs};
use setupbench::setup::{EMBEDDED_DEFAULT, parse_setup};
use std::hint::black_box;

fn ride(c: &mut Criterion) {
    let setup = parse_setup(EMBEDDED_DEFAULT, "bench").unwrap();
    // The resolution stage runs once per load or edit, outside the timed work.
    let resolved = setupbench::kinematics::resolve(&setup).unwrap();
    c.bench_function("parse_and_validate_setup", |b| {
        b.iter(|| parse_setup(black_box(EMBEDDED_DEFAULT), "bench").unwrap())
    });
    c.bench_function("ride_report", |b| b.iter(|| ride_report(black_box(&resolved)).unwrap()));
    let targets = SpringTargets {
        heave_frequency: [4.0, 4.4],
        roll_gradient: 0.6 / setupbench::units::DEG_PER_RAD / setupbench::units::STANDARD_GRAVITY,
        lltd_front: 0.48,
        step: Some(1000.0),
    };
    c.bench_function("select_springs", |b| b.iter(|| select_springs(black_box(&resolved), &targets).unwrap()));
}

criterion_group!(benches, ride);
criterion_main!(benches);
