use super::*;
use crate::road::iso8608::RoadClass;

fn spec(length: f64, dx: f64, seed: u64, tracks: Tracks) -> RoadSpec {
    RoadSpec { psd: RoadPsd::iso_class(RoadClass::C), band: FrequencyBand::ISO, length, dx, seed, tracks }
}

fn variance(z: &[f64]) -> f64 {
    let mean = z.iter().sum::<f64>() / z.len() as f64;
    z.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / z.len() as f64
}

#[test]
fn cosine_sum_and_ifft_give_the_same_road() {
    // Independent evaluations of the same sum: direct cosines against the FFT.
    for tracks in [Tracks::Single, Tracks::Two { track_width: 1.5 }] {
        let s = spec(300.0, 0.05, 11, tracks);
        let a = generate(&s, Method::Cosines).unwrap();
        let b = generate(&s, Method::Ifft).unwrap();
        let rms = variance(&b.z_left).sqrt();
        let worst = |p: &[f64], q: &[f64]| p.iter().zip(q).map(|(u, v)| (u - v).abs()).fold(0.0, f64::max);
        // Both are exact up to rounding: the FFT's error is ~eps log N of the sum of
        // amplitudes, the recurrence's ~BLOCK eps / sin(theta_min); 1e-9 of the RMS is
        // far above either and far below any modelling difference.
        assert!(worst(&a.z_left, &b.z_left) < 1e-9 * rms);
        if let (Some(ra), Some(rb)) = (&a.z_right, &b.z_right) {
            assert!(worst(ra, rb) < 1e-9 * rms);
        }
        assert_eq!(a.x, b.x);
    }
}

#[test]
fn variance_equals_the_band_integral_for_any_length() {
    // Exact cell integrals and exact discrete orthogonality: variance = integral of Gd
    // over the band, to rounding, even on the 256 m default road.
    for (length, dx) in [(256.0, 0.05), (91.0, 0.1), (1000.0, 0.17)] {
        let s = spec(length, dx, 5, Tracks::Two { track_width: 1.2 });
        let p = generate(&s, Method::Ifft).unwrap();
        let target = s.psd.variance_between(0.011, 2.83);
        let n = p.len() - 1; // one period, without the repeated last sample
        for z in [&p.z_left, p.z_right.as_ref().unwrap()] {
            let v = variance(&z[..n]);
            assert!((v / target - 1.0).abs() < 1e-9, "L={length}: {v} vs {target}");
        }
    }
}

#[test]
fn samples_run_from_zero_to_length_and_repeat() {
    let p = generate(&spec(256.0, 0.05, 7, Tracks::Single), Method::Ifft).unwrap();
    assert_eq!(p.len(), 5121);
    assert_eq!(p.x[0], 0.0);
    assert!((p.x[5120] - 256.0).abs() < 1e-9);
    assert_eq!(p.z_left[0], p.z_left[5120]);
    assert!(p.z_right.is_none());
}

#[test]
fn same_seed_same_road_bit_for_bit() {
    for method in [Method::Cosines, Method::Ifft] {
        let s = spec(200.0, 0.1, 42, Tracks::Two { track_width: 1.2 });
        let a = generate(&s, method).unwrap();
        let b = generate(&s, method).unwrap();
        let bits = |z: &[f64]| z.iter().map(|v| v.to_bits()).collect::<Vec<u64>>();
        assert_eq!(bits(&a.z_left), bits(&b.z_left));
        assert_eq!(bits(a.z_right.as_ref().unwrap()), bits(b.z_right.as_ref().unwrap()));
        // A one-track road is the left path of the two-track road of the same seed.
        let single = generate(&RoadSpec { tracks: Tracks::Single, ..s }, method).unwrap();
        assert_eq!(bits(&single.z_left), bits(&a.z_left));
    }
}

#[test]
fn phases_are_pinned_across_platforms_and_versions() {
    // The first line's coefficient of seed 7 on the 256 m default road. Its
    // amplitude is closed form; the phase comes from ChaCha8 (a fixed stream
    // cipher) through integer bit manipulation, so it must never change. If
    // this fails, every seeded road users saved has changed.
    let s = spec(256.0, 0.05, 7, Tracks::Single);
    let grid = s.grid().unwrap();
    let lines = spectral_lines(&s, &grid);
    assert_eq!(lines.first_index, 3); // cells of dn = 1/256: [2.5, 3.5] dn holds 0.011
    let a = 0.011;
    let b = 3.5 / 256.0;
    let amplitude = (2.0 * s.psd.variance_between(a, b)).sqrt();
    assert!((lines.left[0].norm() / amplitude - 1.0).abs() < 1e-14);
    let expected_phase = lines.left[0].arg();
    assert_eq!(format!("{expected_phase:.12}"), PINNED_PHASE);
}

/// The phase of seed 7's first line, recorded once.
const PINNED_PHASE: &str = "0.991462118330";

#[test]
fn different_seeds_are_uncorrelated() {
    // Two seeds: the correlation coefficient r = sum A_i^2 cos(dphi_i) / sum A_i^2 has
    // zero mean and variance sum A_i^4 / (2 (sum A_i^2)^2) for independent uniform
    // phases (exact on a full period); accept 4 standard deviations.
    let s = spec(20_000.0, 0.1, 1, Tracks::Single);
    let a = generate(&s, Method::Ifft).unwrap();
    let b = generate(&RoadSpec { seed: 2, ..s }, Method::Ifft).unwrap();
    let n = a.len() - 1;
    let dot: f64 = a.z_left[..n].iter().zip(&b.z_left[..n]).map(|(u, v)| u * v).sum::<f64>() / n as f64;
    let r = dot / (variance(&a.z_left[..n]) * variance(&b.z_left[..n])).sqrt();
    let lines = spectral_lines(&s, &s.grid().unwrap());
    let a2: Vec<f64> = lines.left.iter().map(|c| c.norm_sqr()).collect();
    let sigma = (a2.iter().map(|v| v * v).sum::<f64>() / 2.0).sqrt() / a2.iter().sum::<f64>();
    assert!(r.abs() < 4.0 * sigma, "r = {r}, sigma = {sigma}");
    assert!(sigma < 0.05, "the test road must be long enough to mean something: {sigma}");
}

#[test]
fn bad_specs_are_clear_errors() {
    let ok = spec(256.0, 0.05, 1, Tracks::Single);
    let name = |s: RoadSpec| match s.grid() {
        Err(RoadError::InvalidParameter { name, .. }) => name,
        other => panic!("expected an error, got {other:?}"),
    };
    assert_eq!(name(RoadSpec { length: -5.0, ..ok }), "length");
    assert_eq!(name(RoadSpec { length: 0.0, ..ok }), "length");
    assert_eq!(name(RoadSpec { length: 50.0, ..ok }), "length");
    // Half the shortest wavelength is 1 / (2 * 2.83) = 0.1767 m.
    assert_eq!(name(RoadSpec { dx: 0.18, ..ok }), "dx");
    assert!(RoadSpec { dx: 0.176, ..ok }.grid().is_ok());
    assert_eq!(name(RoadSpec { dx: 0.0, ..ok }), "dx");
    assert_eq!(name(RoadSpec { psd: RoadPsd { gd_n0: 1e-6, w: 0.0 }, ..ok }), "w");
    assert_eq!(name(RoadSpec { psd: RoadPsd { gd_n0: 1e-6, w: -1.0 }, ..ok }), "w");
    assert_eq!(name(RoadSpec { tracks: Tracks::Two { track_width: -1.0 }, ..ok }), "track_width");
    assert_eq!(name(RoadSpec { length: 1e7, dx: 0.01, ..ok }), "length");
    let message = RoadSpec { dx: 0.5, ..ok }.grid().unwrap_err().to_string();
    assert!(message.contains("dx = 0.5") && message.contains("0.1767 m"), "{message}");
}
