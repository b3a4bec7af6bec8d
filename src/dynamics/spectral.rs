//! RMS responses on a random road by integrating |H|^2 against the road's
//! spectrum (random-vibration theory, e.g. Wong, "Theory of Ground
//! Vehicles", ch. 7; Dodds & Robson 1973 for the two-track input).
//!
//! At speed V a spatial PSD Gd(n) [m^3] becomes the temporal PSD
//! G(f) = Gd(f / V) / V [m^2/Hz]. Tyre i sees its track delayed by
//! tau_i = x_i / V (x_i behind the front axle). The cross-spectral density
//! of the inputs is
//!
//!   S_ij(f) = G(f) c_ij(n) e^{-i 2 pi f (tau_i - tau_j)},
//!
//! with c_ij = 1 on the same track and c_ij = sqrt(gamma^2(n)) between the
//! left and right tracks (a real, zero-phase cross-spectrum as the isotropic
//! surface model gives). An output with FRF row h over the inputs has PSD
//! h S h^H and variance integral of it over the band (trapezoid on a
//! logarithmic frequency grid). The Wk-weighted body acceleration multiplies
//! its PSD by |Wk(f)|^2 (ISO 2631-1). The lift-off share is estimated for a
//! Gaussian tyre load: P(F_dyn < -0.9 F_static) = Phi(-0.9 / r) with r the
//! RMS dynamic load over static.

use nalgebra::Complex;

use super::frf::{Output, displacement_response, output_response};
use super::metrics::{CornerMetrics, RideMetrics};
use super::model::{RideModel, Track};
use super::wk::wk;

/// Two road tracks with a common spectrum and a coherence between them.
pub trait TwoTrackSpectrum {
    /// One-sided elevation PSD of each track [m^3] at `n` [cycles/m].
    fn elevation_psd(&self, n: f64) -> f64;
    /// Coherence gamma^2 between the left and right tracks at `n` [-].
    fn coherence(&self, n: f64) -> f64;
}

/// Frequency range and resolution of the integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectralOptions {
    /// Forward speed [m/s].
    pub speed: f64,
    /// Spatial frequency band [cycles/m].
    pub band: (f64, f64),
    /// Number of logarithmically spaced frequencies.
    pub points: usize,
}

/// Logarithmic grid of `points` frequencies from `lo` to `hi` [Hz].
pub fn log_grid(lo: f64, hi: f64, points: usize) -> Vec<f64> {
    let points = points.max(2);
    let (a, b) = (lo.ln(), hi.ln());
    (0..points).map(|i| (a + (b - a) * i as f64 / (points - 1) as f64).exp()).collect()
}

/// Cross-spectral matrix of the road inputs of `model` at `frequency` [Hz].
pub fn input_cross_spectrum(
    model: &RideModel,
    road: &dyn TwoTrackSpectrum,
    speed: f64,
    frequency: f64,
) -> Vec<Vec<Complex<f64>>> {
    let n = frequency / speed;
    let g = road.elevation_psd(n) / speed;
    let coherence = road.coherence(n).clamp(0.0, 1.0).sqrt();
    let w = 2.0 * std::f64::consts::PI * frequency;
    let corners = &model.corners;
    corners
        .iter()
        .map(|a| {
            corners
                .iter()
                .map(|b| {
                    let same = a.track == b.track || a.track == Track::Centre || b.track == Track::Centre;
                    let c = if same { 1.0 } else { coherence };
                    let delay = (a.behind_front_axle - b.behind_front_axle) / speed;
                    Complex::from_polar(g * c, -w * delay)
                })
                .collect()
        })
        .collect()
}

/// PSD of an output with FRF row `h` under input cross-spectrum `s`.
pub(crate) fn output_psd(h: &[Complex<f64>], s: &[Vec<Complex<f64>>]) -> f64 {
    let mut total = Complex::new(0.0, 0.0);
    for (i, hi) in h.iter().enumerate() {
        for (j, hj) in h.iter().enumerate() {
            total += hi * s[i][j] * hj.conj();
        }
    }
    total.re.max(0.0)
}

/// Standard normal CDF Phi(x) (Abramowitz & Stegun 7.1.26 erfc, |error| < 1.5e-7).
pub fn normal_cdf(x: f64) -> f64 {
    let z = x.abs() / 2f64.sqrt();
    let t = 1.0 / (1.0 + 0.327_591_1 * z);
    let poly =
        t * (0.254_829_592 + t * (-0.284_496_736 + t * (1.421_413_741 + t * (-1.453_152_027 + t * 1.061_405_429))));
    let erfc = poly * (-z * z).exp();
    if x >= 0.0 { 1.0 - erfc / 2.0 } else { erfc / 2.0 }
}

/// Spectral RMS of `model` on `road` with `options`.
pub fn spectral_response(model: &RideModel, road: &dyn TwoTrackSpectrum, options: &SpectralOptions) -> RideMetrics {
    let freqs = log_grid(options.band.0 * options.speed, options.band.1 * options.speed, options.points);
    let nc = model.corners.len();
    let mut outputs = vec![Output::BodyAcceleration, Output::PitchAcceleration, Output::RollAcceleration];
    outputs.extend((0..nc).map(Output::Travel));
    outputs.extend((0..nc).map(Output::TyreLoad));
    // psd[k][o]: PSD of output o at frequency k; one extra column for Wk.
    let psd: Vec<Vec<f64>> = freqs
        .iter()
        .map(|&f| {
            let Some(x) = displacement_response(model, f) else { return vec![0.0; outputs.len() + 1] };
            let s = input_cross_spectrum(model, road, options.speed, f);
            let mut row: Vec<f64> = outputs
                .iter()
                .map(|&o| if o.exists_in(model) { output_psd(&output_response(model, o, f, &x), &s) } else { 0.0 })
                .collect();
            row.push(row[0] * wk(f).norm_sqr());
            row
        })
        .collect();
    let rms = |o: usize| {
        let area: f64 =
            freqs.windows(2).enumerate().map(|(k, w)| 0.5 * (psd[k][o] + psd[k + 1][o]) * (w[1] - w[0])).sum();
        area.sqrt()
    };
    let corners = model
        .corners
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let tyre = rms(3 + nc + i);
            let ratio = tyre / c.static_load;
            CornerMetrics {
                name: c.name.to_string(),
                travel_rms: rms(3 + i),
                travel_max: None,
                tyre_load_rms: tyre,
                tyre_load_rms_ratio: ratio,
                lift_off_fraction: if ratio > 0.0 { normal_cdf(-0.9 / ratio) } else { 0.0 },
            }
        })
        .collect();
    RideMetrics {
        body_accel_rms: rms(0),
        body_accel_peak: None,
        body_accel_weighted_rms: rms(outputs.len()),
        pitch_accel_rms: rms(1),
        roll_accel_rms: rms(2),
        corners,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::lyapunov::{road_velocity_psd, white_noise_response};
    use crate::dynamics::model::{ModelKind, build_model};
    use crate::setup::{EMBEDDED_DEFAULT, parse_setup};

    /// A w = 2 road, fully coherent tracks.
    struct WhiteVelocityRoad {
        gd_n0: f64,
    }
    impl TwoTrackSpectrum for WhiteVelocityRoad {
        fn elevation_psd(&self, n: f64) -> f64 {
            self.gd_n0 * (n / 0.1).powi(-2)
        }
        fn coherence(&self, _n: f64) -> f64 {
            1.0
        }
    }

    /// The spectral integration over a wide band agrees with the exact
    /// Lyapunov solution within 1 % (quarter car, tyre without damping so
    /// the tyre load variance is bounded). The band 1e-4..1e3 cycles/m at
    /// 16.7 m/s spans 1.7 mHz..17 kHz: the tails outside hold far less than
    /// 0.1 % of each variance for these outputs.
    #[test]
    fn quarter_car_spectral_equals_lyapunov() {
        let mut setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        setup.front.tyre_damping_ratio = None;
        let model = build_model(&crate::kinematics::resolve(&setup).unwrap(), ModelKind::Quarter, true).unwrap();
        let (gd_n0, speed) = (64e-6, 60.0 / 3.6);
        let exact = white_noise_response(&model, road_velocity_psd(gd_n0, 0.1, speed)).unwrap();
        let spectral = spectral_response(
            &model,
            &WhiteVelocityRoad { gd_n0 },
            &SpectralOptions { speed, band: (1e-4, 1e3), points: 6000 },
        );
        let rel = |a: f64, b: f64| ((a - b) / b).abs();
        assert!(
            rel(spectral.body_accel_rms, exact.body_accel_rms) < 0.01,
            "{} vs {}",
            spectral.body_accel_rms,
            exact.body_accel_rms
        );
        assert!(rel(spectral.corners[0].travel_rms, exact.travel_rms[0]) < 0.01);
        assert!(rel(spectral.corners[0].tyre_load_rms, exact.tyre_load_rms[0].unwrap()) < 0.01);
    }

    /// Identical left and right tracks (coherence 1) excite no roll of a
    /// left-right symmetric car.
    #[test]
    fn coherent_tracks_give_no_roll() {
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let model = build_model(&crate::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true).unwrap();
        let r = spectral_response(
            &model,
            &WhiteVelocityRoad { gd_n0: 64e-6 },
            &SpectralOptions { speed: 16.7, band: (0.011, 2.83), points: 800 },
        );
        // The roll PSD is a cancellation of equal and opposite wheel terms, so
        // its round-off floor is ~1e-16 of the pitch PSD, ~1e-8 of the RMS.
        assert!(r.roll_accel_rms < 1e-6 * r.pitch_accel_rms, "{} vs {}", r.roll_accel_rms, r.pitch_accel_rms);
        assert!(r.body_accel_rms > 0.0);
    }

    #[test]
    fn normal_cdf_known_values() {
        assert!((normal_cdf(0.0) - 0.5).abs() < 1e-7);
        assert!((normal_cdf(-1.0) - 0.158_655_25).abs() < 2e-7);
        assert!((normal_cdf(1.96) - 0.975_002_1).abs() < 2e-7);
    }
}
