//! The thesis's Table 2.3 two-wheel vehicle crossing the 30 m bridge at
//! 100 km/h on a class A road (40 elements, default time step), from the
//! shipped config.

use criterion::{Criterion, criterion_group, criterion_main};
use setupbench::bridge::{load_config, run};

fn table_2_3_two_wheel(c: &mut Criterion) {
    let loaded = load_config(std::path::Path::new("setups/vbi_table_2_3.toml")).unwrap();
    let s = loaded.scenario().unwrap();
    c.bench_function("vbi two_wheel 100 km/h class A (40 el)", |b| {
        b.iter(|| run(&s.bridge, &s.vehicle, &s.road, &s.crossing).unwrap())
    });
    c.bench_function("vbi scenario build (assembly, modes, road)", |b| b.iter(|| loaded.scenario().unwrap()));
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = table_2_3_two_wheel
}
criterion_main!(benches);
