//! Magic Formula evaluation speed: one combined-slip point (all outputs), a
//! 10,000-point (kappa x alpha) sweep and a 100,000-point batch of mixed
//! combined-slip points evaluated in memory on one core, on the MF 6.1
//! example file.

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

/// 100k combined-slip points spread over the file's operating range (load,
/// slip, camber, speed and pressure all varying), every output written to
/// a preallocated slice: no allocation per point.
fn batch(c: &mut Criterion) {
    let m = model();
    let options = EvalOptions::default();
    // A fixed LCG so the points are the same on every run.
    let mut state: u64 = 1;
    let mut uniform = |lo: f64, hi: f64| {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        lo + (hi - lo) * ((state >> 11) as f64 / (1u64 << 53) as f64)
    };
    let inputs: Vec<TyreInput> = (0..100_000)
        .map(|_| TyreInput {
            fz: uniform(500.0, 7000.0),
            kappa: uniform(-0.3, 0.3),
            alpha: uniform(-0.25, 0.25),
            gamma: uniform(-0.1, 0.1),
            vx: uniform(5.0, 40.0),
            pressure: Some(uniform(180e3, 260e3)),
            phit: 0.0,
        })
        .collect();
    let mut outputs = vec![m.evaluate(&inputs[0], &options); inputs.len()];
    let mut group = c.benchmark_group("tyre");
    group.throughput(Throughput::Elements(inputs.len() as u64));
    group.sample_size(20);
    group.bench_function("batch_100k_one_core", |b| {
        b.iter(|| {
            for (o, i) in outputs.iter_mut().zip(&inputs) {
                *o = m.evaluate(black_box(i), &options);
            }
            black_box(&outputs);
        })
    });
    group.finish();
}

criterion_group!(benches, single, sweep, batch);
criterion_main!(benches);
