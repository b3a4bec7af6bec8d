//! Magic Formula evaluation speed: one combined-slip point and a
//! 10,000-point (kappa x alpha) sweep on the MF 6.1 example file.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use setupbench::tyre::{EvalOptions, TyreInput, TyreModel};

fn model() -> TyreModel {
    TyreModel::from_file(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tire_files/MagicFormula61_Parameters.tir"))
        .unwrap()
}

fn single(c: &mut Criterion) {
    let m = model();
    let input =
        TyreInput { fz: 4000.0, kappa: 0.05, alpha: 0.08, gamma: 0.02, vx: 16.6, pressure: Some(240_000.0), phit: 0.0 };
    let options = EvalOptions::default();
    let mut group = c.benchmark_group("tyre");
    group.throughput(Throughput::Elements(1));
    group.bench_function("combined_slip_single", |b| b.iter(|| m.evaluate(black_box(&input), &options)));
    group.finish();
}

fn sweep(c: &mut Criterion) {
    let m = model();
    let options = EvalOptions::default();
    let inputs: Vec<TyreInput> = (0..100)
        .flat_map(|i| {
            (0..100).map(move |j| TyreInput {
                fz: 4000.0,
                kappa: -0.3 + 0.6 * i as f64 / 99.0,
                alpha: -0.25 + 0.5 * j as f64 / 99.0,
                gamma: 0.0,
                vx: 16.6,
                pressure: None,
                phit: 0.0,
            })
        })
        .collect();
    let mut group = c.benchmark_group("tyre");
    group.throughput(Throughput::Elements(inputs.len() as u64));
    group.bench_function("sweep_10000", |b| {
        b.iter(|| inputs.iter().map(|i| m.evaluate(black_box(i), &options).fy).sum::<f64>())
    });
    group.finish();
}

criterion_group!(benches, single, sweep);
criterion_main!(benches);
