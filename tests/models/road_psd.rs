//! Statistics of generated roads against their targets (issue 5, "Shown by").
//!
//! Both synthesis methods evaluate the same sum of cosines (see
//! `road::synthesis`). The inverse FFT makes 100 km roads in well under a
//! second, long enough for the octave criterion to hold with a wide margin
//! (over 32 seeds the worst octave deviates by 1.3 % and w by 0.002). The direct cosine sum is
//! O(N M): a road long enough for the ±10 % criterion (20 km, where the
//! lowest octave scatters by about 3 %) costs several seconds in the test
//! profile, so it runs the full criterion on one class and is shown equal
//! to the FFT road (1e-9 of the RMS) for every class on 2 km roads.

use setupbench::road::{
    AnalysisOptions, FrequencyBand, IsotropicCoherence, Method, RoadClass, RoadPsd, RoadSpec, Tracks, analyze,
    fit_power_law, generate, octave_band_levels, welch_cross, welch_psd,
};

fn class_spec(class: RoadClass, length: f64, dx: f64, seed: u64) -> RoadSpec {
    RoadSpec { psd: RoadPsd::iso_class(class), band: FrequencyBand::ISO, length, dx, seed, tracks: Tracks::Single }
}

fn variance(z: &[f64]) -> f64 {
    let mean = z.iter().sum::<f64>() / z.len() as f64;
    z.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / z.len() as f64
}

/// The criterion: every ISO octave's mean of PSD (n/n0)^w within
/// ±10 % of Gd(n0), fitted w within ±0.05, RMS within 3 % of the band integral.
fn assert_on_target(spec: &RoadSpec, method: Method, segment_len: usize) {
    let profile = generate(spec, method).unwrap();
    let target = spec.psd;
    let psd = welch_psd(&profile.z_left, spec.dx, segment_len).unwrap();
    let bands = octave_band_levels(&psd, target.w, &FrequencyBand::ISO);
    assert_eq!(bands.len(), 8, "all eight ISO octaves must be resolved");
    for band in &bands {
        let ratio = band.level / target.gd_n0;
        assert!((ratio - 1.0).abs() < 0.10, "{spec:?} {method:?}: octave {} at {ratio:.4}", band.n_centre);
    }
    let fit = fit_power_law(&psd, &FrequencyBand::ISO).unwrap();
    assert!((fit.psd.w - target.w).abs() < 0.05, "{spec:?} {method:?}: w {}", fit.psd.w);
    let rms = variance(&profile.z_left[..profile.len() - 1]).sqrt();
    let band_rms = target.rms_in_band(&FrequencyBand::ISO);
    assert!((rms / band_rms - 1.0).abs() < 0.03, "{spec:?}: rms {rms} vs {band_rms}");
}

#[test]
fn ifft_roads_of_every_class_sit_on_the_target() {
    // 100 km at 10 cm, segments of 16384 samples (1.6 km): 121 segments, 14 bins in
    // the lowest octave after the edge guard.
    for (i, class) in RoadClass::ALL.into_iter().enumerate() {
        assert_on_target(&class_spec(class, 100_000.0, 0.1, 800 + i as u64), Method::Ifft, 16384);
    }
}

#[test]
fn cosine_roads_sit_on_the_target() {
    // 20 km at 0.17 m (just inside Nyquist for 2.83 cycles/m), segments of 4096
    // samples (700 m): 56 segments. Over 64 seeds the worst octave of such roads
    // deviates by 5.7 % (measured with the FFT, which gives the same roads).
    assert_on_target(&class_spec(RoadClass::C, 20_000.0, 0.17, 3), Method::Cosines, 4096);
}

#[test]
fn cosine_and_ifft_roads_are_the_same_for_every_class() {
    for (i, class) in RoadClass::ALL.into_iter().enumerate() {
        let spec = RoadSpec { tracks: Tracks::Two { track_width: 1.2 }, ..class_spec(class, 2_000.0, 0.17, i as u64) };
        let a = generate(&spec, Method::Cosines).unwrap();
        let b = generate(&spec, Method::Ifft).unwrap();
        let rms = variance(&b.z_left).sqrt();
        for (p, q) in [(&a.z_left, &b.z_left), (a.z_right.as_ref().unwrap(), b.z_right.as_ref().unwrap())] {
            let worst = p.iter().zip(q).map(|(u, v)| (u - v).abs()).fold(0.0, f64::max);
            // Both exact to rounding; see the unit test of the same name.
            assert!(worst < 1e-9 * rms, "{class}: {worst} vs rms {rms}");
        }
    }
}

#[test]
fn measured_coherence_follows_the_isotropic_model() {
    let track_width = 1.5;
    for (w, seed) in [(2.0, 21), (2.5, 22)] {
        let spec = RoadSpec {
            psd: RoadPsd::new(256e-6, w).unwrap(),
            band: FrequencyBand::ISO,
            length: 100_000.0,
            dx: 0.1,
            seed,
            tracks: Tracks::Two { track_width },
        };
        let p = generate(&spec, Method::Ifft).unwrap();
        let cross = welch_cross(&p.z_left, p.z_right.as_ref().unwrap(), 0.1, 4096).unwrap();
        let coherence = cross.coherence();
        let model = IsotropicCoherence::new(track_width, w).unwrap();
        // Carter, Knapp & Nuttall (IEEE Trans. Audio Electroacoust. 21(4), 1973): with K
        // independent averages, gamma^2-hat has bias ~(1 - g)^2 / K and standard
        // deviation ~sqrt(2 g) (1 - g) / sqrt(K). Hann segments at 50 % overlap give
        // about 0.9 K independent averages; neighbouring bins are correlated through the
        // window's main lobe, so m bins count as m / 2 independent ones. Third-octave
        // bands inside the ISO band (two bins of edge guard); 4 standard deviations.
        let k_eff = 0.9 * coherence.segments as f64;
        let dn = cross.a.dn;
        let mut checked = 0;
        let mut centre = 2f64.powf(-6.0);
        while centre < 2.0 {
            let (lo, hi) = (centre * 2f64.powf(-1.0 / 6.0), centre * 2f64.powf(1.0 / 6.0));
            let bins: Vec<usize> = (0..coherence.n.len())
                .filter(|&k| coherence.n[k] >= lo.max(0.011 + 2.0 * dn) && coherence.n[k] < hi.min(2.83 - 2.0 * dn))
                .collect();
            if bins.len() >= 2 {
                let m = bins.len() as f64;
                let measured = bins.iter().map(|&k| coherence.gamma2[k]).sum::<f64>() / m;
                let expected = bins.iter().map(|&k| model.gamma2(coherence.n[k])).sum::<f64>() / m;
                let bias = (1.0 - expected).powi(2) / k_eff;
                let sigma = (2.0 * expected).sqrt() * (1.0 - expected) / k_eff.sqrt() / (m / 2.0).sqrt();
                let tolerance = bias + 4.0 * sigma.max(1.0 / k_eff);
                assert!(
                    (measured - expected).abs() < tolerance,
                    "w={w} band {centre:.4}: measured {measured:.4}, model {expected:.4}, tol {tolerance:.4}"
                );
                checked += 1;
            }
            centre *= 2f64.powf(1.0 / 3.0);
        }
        assert!(checked >= 20, "{checked} bands");
    }
}

#[test]
fn roll_input_of_two_tracks_has_the_isotropic_psd() {
    // The left-minus-right profile has PSD 2 Gd (1 - rho) under the isotropic model:
    // check its octave levels like the one-track criterion, over the octaves where
    // roll input is significant and the PSD is not dominated by its sharp low-frequency
    // fall (centres 0.125–2 cycles/m).
    let track_width = 1.2;
    let spec = RoadSpec { tracks: Tracks::Two { track_width }, ..class_spec(RoadClass::D, 100_000.0, 0.1, 31) };
    let p = generate(&spec, Method::Ifft).unwrap();
    let roll: Vec<f64> = p.z_left.iter().zip(p.z_right.as_ref().unwrap()).map(|(l, r)| l - r).collect();
    let psd = welch_psd(&roll, 0.1, 16384).unwrap();
    let model = IsotropicCoherence::new(track_width, 2.0).unwrap();
    for octave in octave_band_levels(&psd, 2.0, &FrequencyBand::ISO).iter().filter(|b| b.n_centre >= 0.125) {
        let expected: f64 = psd
            .n
            .iter()
            .filter(|n| **n >= octave.n_lower + 2.0 * psd.dn && **n <= octave.n_upper - 2.0 * psd.dn)
            .map(|n| 2.0 * (1.0 - model.correlation(*n)) * spec.psd.gd(*n) * (n / 0.1).powi(2))
            .sum::<f64>()
            / octave.bins as f64;
        let ratio = octave.level / expected;
        // Same ±10 % as the one-track criterion.
        assert!((ratio - 1.0).abs() < 0.10, "octave {}: {ratio}", octave.n_centre);
    }
}

#[test]
fn analysis_recovers_parameters_it_was_not_told() {
    // 20 km at 10 cm, default analysis options.
    for (psd, seed) in [
        (RoadPsd::new(150e-6, 2.3).unwrap(), 61),
        (RoadPsd::new(3000e-6, 1.8).unwrap(), 62),
        (RoadPsd::from_omega_form(5.3e-6, 2.4).unwrap(), 63),
    ] {
        let spec = RoadSpec { psd, band: FrequencyBand::ISO, length: 20_000.0, dx: 0.1, seed, tracks: Tracks::Single };
        let profile = generate(&spec, Method::Ifft).unwrap();
        let result = analyze(&profile, &AnalysisOptions::default()).unwrap();
        let fit = result.summary.fit.psd;
        // The Whittle fit pools the whole band; on 20 km its scatter is 0.6 % in Gd(n0)
        // and 0.003 in w (RMS over 32 seeds, worst 1.2 % and 0.007), so 10 % and 0.05
        // are far outside it: a failure means a bias, not bad luck.
        assert!((fit.gd_n0 / psd.gd_n0 - 1.0).abs() < 0.10, "{fit:?} vs {psd:?}");
        assert!((fit.w - psd.w).abs() < 0.05, "{fit:?} vs {psd:?}");
        assert_eq!(result.summary.class, psd.class());
        let band_rms = psd.rms_in_band(&FrequencyBand::ISO);
        // Detrending the whole 20 km profile removes almost nothing of a periodic road.
        assert!((result.summary.rms / band_rms - 1.0).abs() < 0.03);
    }
}

#[test]
fn analysis_classifies_roads_near_class_boundaries() {
    // Roads 5 % inside each boundary of each class: the fitted Gd(n0) must land in
    // the right class (its scatter is 0.6 % RMS, see above, so 5 % is 8 sigma).
    for (i, class) in RoadClass::ALL.into_iter().enumerate() {
        let band = class.band();
        let near = [band.lower.map(|l| l * 1.05), band.upper.map(|u| u / 1.05)];
        for (j, gd_n0) in near.into_iter().flatten().enumerate() {
            let spec = RoadSpec {
                psd: RoadPsd::new(gd_n0, 2.0).unwrap(),
                band: FrequencyBand::ISO,
                length: 20_000.0,
                dx: 0.1,
                seed: 100 + 2 * i as u64 + j as u64,
                tracks: Tracks::Single,
            };
            let profile = generate(&spec, Method::Ifft).unwrap();
            let result = analyze(&profile, &AnalysisOptions::default()).unwrap();
            assert_eq!(result.summary.class, class, "Gd(n0) {gd_n0}: fitted {:?}", result.summary.fit);
        }
    }
}
