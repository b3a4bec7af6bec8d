//! Road synthesis speed: inverse FFT against the direct cosine sum, and the
//! Welch analysis.

use criterion::{Criterion, criterion_group, criterion_main};
use setupbench::road::{
    AnalysisOptions, FrequencyBand, Method, RoadClass, RoadPsd, RoadSpec, Tracks, analyze, generate,
};

fn spec(length: f64, dx: f64, tracks: Tracks) -> RoadSpec {
    RoadSpec { psd: RoadPsd::iso_class(RoadClass::C), band: FrequencyBand::ISO, length, dx, seed: 7, tracks }
}

fn synthesis(c: &mut Criterion) {
    let mut group = c.benchmark_group("road");
    group.sample_size(10);
    // The size: 10 km at 1 cm (1e6 samples, 28 190 lines).
    let ten_km = spec(10_000.0, 0.01, Tracks::Single);
    group.bench_function("ifft 10 km at 1 cm, one track", |b| b.iter(|| generate(&ten_km, Method::Ifft).unwrap()));
    let ten_km_two = spec(10_000.0, 0.01, Tracks::Two { track_width: 1.2 });
    group.bench_function("ifft 10 km at 1 cm, two tracks", |b| b.iter(|| generate(&ten_km_two, Method::Ifft).unwrap()));
    // The CLI default: 256 m at 5 cm (5120 samples, 722 lines).
    let default = spec(256.0, 0.05, Tracks::Single);
    group.bench_function("ifft 256 m at 5 cm", |b| b.iter(|| generate(&default, Method::Ifft).unwrap()));
    group.bench_function("cosines 256 m at 5 cm", |b| b.iter(|| generate(&default, Method::Cosines).unwrap()));
    // 1 km at 5 cm: 20 000 samples x 2820 lines = 5.6e7 line-samples.
    let one_km = spec(1_000.0, 0.05, Tracks::Single);
    group.bench_function("ifft 1 km at 5 cm", |b| b.iter(|| generate(&one_km, Method::Ifft).unwrap()));
    group.bench_function("cosines 1 km at 5 cm", |b| b.iter(|| generate(&one_km, Method::Cosines).unwrap()));
    let profile = generate(&ten_km_two, Method::Ifft).unwrap();
    group.bench_function("analyze 10 km at 1 cm, two tracks", |b| {
        b.iter(|| analyze(&profile, &AnalysisOptions::default()).unwrap())
    });
    group.finish();
}

criterion_group!(benches, synthesis);
criterion_main!(benches);
