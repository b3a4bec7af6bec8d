//! Studies: the spectral full car on a 20 x 20 grid of the front and rear
//! heave springs on two scenarios (class B and C at 60 km/h; 800
//! evaluations, the default metrics) on 1 and 2 threads, reported as
//! evaluations per second; and a 10-parameter sensitivity table (the eight
//! decoupled elements and both tyre rates: 21 evaluations on one scenario).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use setupbench::setup::parse_setup;
use setupbench::study::{Design, Domain, RunOptions, Study, parse_inline, run, sensitivities, sensitivity_study};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let setup = parse_setup(include_str!("../setups/fsae_2022.toml"), "setups/fsae_2022.toml").unwrap();
    let scenarios = [parse_inline("B@60km/h").unwrap(), parse_inline("C@60km/h").unwrap()].concat();
    let vary: Vec<String> =
        ["front_heave_spring=10N/mm..40N/mm:20", "rear_heave_spring=20N/mm..60N/mm:20"].map(String::from).to_vec();
    let study = Study::new(setup.clone(), &vary, Design::Grid, scenarios.clone(), &[], Domain::Spectral).unwrap();
    let evaluations = (study.points() * study.scenarios.len()) as u64;
    let mut group = c.benchmark_group("study_grid_20x20_two_scenarios");
    group.sample_size(10);
    group.throughput(Throughput::Elements(evaluations));
    for threads in [1, 2] {
        group.bench_function(format!("threads_{threads}"), |b| {
            b.iter(|| {
                let mut rows = 0usize;
                let options = RunOptions { threads, ..RunOptions::default() };
                run(black_box(&study), &options, |_| {
                    rows += 1;
                    Ok::<(), ()>(())
                })
                .unwrap()
                .unwrap();
                assert_eq!(rows as u64, evaluations);
            })
        });
    }
    group.finish();
    let mut names: Vec<String> = setupbench::optimise::layout_variables(&setup);
    names.extend(["front.tyre_rate", "rear.tyre_rate"].map(String::from));
    let sens = sensitivity_study(setup, &names, scenarios[..1].to_vec(), &[], Domain::Spectral).unwrap();
    assert_eq!(sens.parameters.len(), 10);
    let mut group = c.benchmark_group("study_sensitivity");
    group.sample_size(10);
    group.bench_function("ten_parameters", |b| b.iter(|| sensitivities(black_box(&sens), 1e-3, 0).unwrap()));
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
