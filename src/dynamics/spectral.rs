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
//!
//! The road's side of this (grid, weights, G, coherence, Wk) is sampled once
//! per road and speed (`spectral_grid`); the car's side is one complex LU
//! per frequency (`frequency_solver`), into buffers reused across frequencies.

use super::frequency_solver::FrequencySolver;
use super::frf::Output;
use super::metrics::{CornerMetrics, RideMetrics};
use super::model::RideModel;
use super::spectral_grid::{InputSpectrum, SpectralGrid};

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
#[cfg(test)]
pub fn spectral_response(model: &RideModel, road: &dyn TwoTrackSpectrum, options: &SpectralOptions) -> RideMetrics {
    spectral_response_on(model, &SpectralGrid::new(road, options))
}

/// The outputs the spectral RMS integrates, in [`mean_squares`]' order:
/// body vertical, pitch and roll acceleration, each corner's travel, each
/// corner's dynamic tyre load.
pub(crate) fn spectral_outputs(corners: usize) -> Vec<Output> {
    let mut outputs = vec![Output::BodyAcceleration, Output::PitchAcceleration, Output::RollAcceleration];
    outputs.extend((0..corners).map(Output::Travel));
    outputs.extend((0..corners).map(Output::TyreLoad));
    outputs
}

/// Mean squares (variances) of `model`'s [`spectral_outputs`] on each of
/// `grids`, and last the Wk-weighted body acceleration's: the trapezoid sum
/// of each output's PSD (zero for an output the model lacks). Grids on the
/// same frequencies (roads of several classes at one speed and band) share
/// one solve of the car per frequency: the FRF depends on the frequency,
/// not on the road, so each grid's sums are exactly what a pass of its own
/// would give.
pub(crate) fn mean_squares(model: &RideModel, grids: &[&SpectralGrid]) -> Vec<Vec<f64>> {
    let outputs = spectral_outputs(model.corners.len());
    let mut sums = vec![vec![0.0; outputs.len() + 1]; grids.len()];
    let mut done = vec![false; grids.len()];
    for first in 0..grids.len() {
        if done[first] {
            continue;
        }
        let group: Vec<usize> =
            (first..grids.len()).filter(|&g| grids[g].frequencies == grids[first].frequencies).collect();
        let mut spectra: Vec<InputSpectrum> =
            group.iter().map(|&g| InputSpectrum::new(model, grids[g].speed)).collect();
        let mut solver = FrequencySolver::new(model, &outputs);
        for (k, &f) in grids[first].frequencies.iter().enumerate() {
            if !solver.solve(f) {
                continue;
            }
            for (&g, spectrum) in group.iter().zip(spectra.iter_mut()) {
                let (grid, sums) = (grids[g], &mut sums[g]);
                spectrum.set_frequency(grid, k);
                let weight = grid.weights[k];
                let body = spectrum.psd(solver.row(0));
                sums[0] += weight * body;
                sums[outputs.len()] += weight * grid.wk_squared[k] * body;
                for (o, sum) in sums[..outputs.len()].iter_mut().enumerate().skip(1) {
                    if solver.has_output(o) {
                        *sum += weight * spectrum.psd(solver.row(o));
                    }
                }
            }
        }
        for g in group {
            done[g] = true;
        }
    }
    sums
}

/// Spectral RMS of `model` on each road sampled on `grids` (one solve of
/// the car per frequency for grids on the same frequencies).
pub fn spectral_responses_on(model: &RideModel, grids: &[&SpectralGrid]) -> Vec<RideMetrics> {
    mean_squares(model, grids).iter().map(|sums| metrics_of(model, sums)).collect()
}

/// Spectral RMS of `model` on a road sampled on `grid` (the grid's road
/// and speed).
pub fn spectral_response_on(model: &RideModel, grid: &SpectralGrid) -> RideMetrics {
    metrics_of(model, &mean_squares(model, &[grid])[0])
}

/// The RMS metrics from [`mean_squares`]' sums of one grid.
fn metrics_of(model: &RideModel, sums: &[f64]) -> RideMetrics {
    let nc = model.corners.len();
    let rms = |o: usize| sums[o].sqrt();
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
        body_accel_weighted_rms: rms(sums.len() - 1),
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
