//! Speed of the pad the TUI re-solves on every adjuster nudge: one static
//! equilibrium of the club car (hardpoints, corner springs, bars: four
//! linkages solved per Newton step), building the pad model from a resolved
//! setup, and the full sensitivity table (24 adjusters: two equilibria
//! each from the base state, one for a bar or clicks; target under 50 ms so
//! the table follows typing).

use criterion::{Criterion, criterion_group, criterion_main};
use setupbench::kinematics::resolve;
use setupbench::setup::load_setup;
use setupbench::statics::{Pad, sensitivity};
use std::hint::black_box;

fn statics(c: &mut Criterion) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("setups/club_single_seater.toml");
    let resolved = resolve(&load_setup(&path).unwrap()).unwrap();
    c.bench_function("statics_pad_model", |b| b.iter(|| Pad::new(black_box(&resolved)).unwrap()));
    let pad = Pad::new(&resolved).unwrap();
    c.bench_function("statics_equilibrium_club", |b| b.iter(|| black_box(&pad).solve().unwrap()));
    let base = pad.solve().unwrap();
    c.bench_function("statics_sensitivity_table_club", |b| {
        b.iter(|| sensitivity(black_box(&resolved), &base).unwrap())
    });
}

criterion_group!(benches, statics);
criterion_main!(benches);
