//! Damper speed: building the click map from the example dyno file, the
//! Clarabel click fit, and the exhaustive click search it replaces.

use criterion::{Criterion, criterion_group, criterion_main};
use setupbench::damper::{
    ClickMap, DamperCurve, DesignOptions, brute_force_clicks, damper_sites, design_curve, fit_clicks, parse_dyno,
};
use setupbench::setup::{EMBEDDED_DEFAULT, parse_setup};

fn bench(c: &mut Criterion) {
    let text = std::fs::read_to_string("setups/dyno/example_damper.csv").unwrap();
    let data = parse_dyno(&text, "example").unwrap();
    let map = ClickMap::from_dyno(&data).unwrap();
    let setup = parse_setup(EMBEDDED_DEFAULT, "default").unwrap();
    let site = damper_sites(&setupbench::kinematics::resolve(&setup).unwrap()).unwrap().remove(0);
    let target = DamperCurve::Piecewise(design_curve(&site, 1.0, &DesignOptions::default()).unwrap());
    c.bench_function("dyno_parse_and_click_map", |b| {
        b.iter(|| ClickMap::from_dyno(&parse_dyno(&text, "example").unwrap()).unwrap())
    });
    c.bench_function("click_fit_clarabel", |b| b.iter(|| fit_clicks(&map, &target, 0.3).unwrap()));
    c.bench_function("click_fit_brute_force_11e4", |b| b.iter(|| brute_force_clicks(&map, &target, 0.3).unwrap()));
}

criterion_group!(benches, bench);
criterion_main!(benches);
