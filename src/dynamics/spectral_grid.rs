//! The frequency grid of a spectral run and everything on it that depends
//! on the road and the speed alone, computed once and shared by every car
//! evaluated on that road (a study's points, an optimiser's iterates, the
//! TUI's keystrokes): the frequencies and their trapezoid weights, the
//! temporal elevation PSD, the track coherence and the ISO 2631-1 Wk weight.
//!
//! At speed V a spatial PSD Gd(n) [m^3] becomes the temporal PSD
//! G(f) = Gd(f / V) / V [m^2/Hz] at n = f / V. The cross-spectral density of
//! the inputs a and b of a car (`docs/dynamics.md`, "Spectral RMS") is
//!
//!   S_ab(f) = G(f) c_ab(n) p_a conj(p_b),   p_a = e^{-i 2 pi f tau_a},
//!
//! with tau_a = x_a / V the delay of input a behind the front axle and
//! c_ab = 1 on the same track, sqrt(gamma^2(n)) between the left and right
//! tracks. The PSD of an output with FRF row h is then
//!
//!   h S h^H = G sum_ab c_ab u_a conj(u_b),   u_a = h_a p_a,
//!
//! a real number because c is real and symmetric: no n x n matrix of inputs
//! is formed.

use nalgebra::Complex;

use super::model::{RideModel, Track};
use super::spectral::{SpectralOptions, TwoTrackSpectrum, log_grid};
use super::wk::wk;

/// A logarithmic frequency grid with the road's spectrum sampled on it.
#[derive(Debug, Clone, PartialEq)]
pub struct SpectralGrid {
    /// Forward speed [m/s].
    pub speed: f64,
    /// Frequencies [Hz], increasing.
    pub frequencies: Vec<f64>,
    /// Trapezoid weights [Hz]: sum_k weights[k] p(f_k) is the trapezoid
    /// integral of p over the grid.
    pub weights: Vec<f64>,
    /// Temporal elevation PSD G(f_k) of each track [m^2/Hz].
    pub elevation_psd: Vec<f64>,
    /// Coherence between the tracks, sqrt(gamma^2) clamped to [0, 1] [-].
    pub coherence: Vec<f64>,
    /// |Wk(f_k)|^2, the ISO 2631-1 weight of the body acceleration PSD [-].
    pub wk_squared: Vec<f64>,
}

impl SpectralGrid {
    /// The grid of `options` (its band in cycles/m times the speed) with
    /// `road` sampled on it.
    pub fn new(road: &dyn TwoTrackSpectrum, options: &SpectralOptions) -> SpectralGrid {
        let speed = options.speed;
        let frequencies = log_grid(options.band.0 * speed, options.band.1 * speed, options.points);
        let weights = trapezoid_weights(&frequencies);
        let elevation_psd = frequencies.iter().map(|f| road.elevation_psd(f / speed) / speed).collect();
        let coherence = frequencies.iter().map(|f| road.coherence(f / speed).clamp(0.0, 1.0).sqrt()).collect();
        let wk_squared = frequencies.iter().map(|&f| wk(f).norm_sqr()).collect();
        SpectralGrid { speed, frequencies, weights, elevation_psd, coherence, wk_squared }
    }

    /// Number of frequencies.
    pub fn len(&self) -> usize {
        self.frequencies.len()
    }

    /// Whether the grid has no frequency.
    pub fn is_empty(&self) -> bool {
        self.frequencies.is_empty()
    }
}

/// Trapezoid weights of a grid: sum_k w_k p_k = sum_k (p_k + p_k+1) / 2 (f_k+1 - f_k) [Hz].
pub(crate) fn trapezoid_weights(f: &[f64]) -> Vec<f64> {
    let n = f.len();
    (0..n)
        .map(|k| {
            let left = if k > 0 { f[k] - f[k - 1] } else { 0.0 };
            let right = if k + 1 < n { f[k + 1] - f[k] } else { 0.0 };
            0.5 * (left + right)
        })
        .collect()
}

/// The input cross-spectrum of one car at one grid frequency, held as its
/// factors (G, c_ab, p_a) so that output PSDs are contracted without forming
/// S; the buffers are reused from frequency to frequency.
#[derive(Debug, Clone)]
pub(crate) struct InputSpectrum {
    /// Delay of each input behind the front axle [s].
    delays: Vec<f64>,
    /// Track of each input.
    tracks: Vec<Track>,
    /// p_a = e^{-i omega tau_a} at the current frequency.
    phases: Vec<Complex<f64>>,
    /// G at the current frequency [m^2/Hz].
    psd: f64,
    /// c between different tracks at the current frequency [-].
    coherence: f64,
    /// Scratch: u_a = h_a p_a and du_a = dh_a p_a.
    u: Vec<Complex<f64>>,
    du: Vec<Complex<f64>>,
}

impl InputSpectrum {
    /// The inputs of `model` driven at `speed` [m/s].
    pub(crate) fn new(model: &RideModel, speed: f64) -> InputSpectrum {
        let corners = &model.corners;
        let m = corners.len();
        InputSpectrum {
            delays: corners.iter().map(|c| c.behind_front_axle / speed).collect(),
            tracks: corners.iter().map(|c| c.track).collect(),
            phases: vec![Complex::new(1.0, 0.0); m],
            psd: 0.0,
            coherence: 1.0,
            u: vec![Complex::new(0.0, 0.0); m],
            du: vec![Complex::new(0.0, 0.0); m],
        }
    }

    /// Move to grid point `k` of `grid`.
    pub(crate) fn set_frequency(&mut self, grid: &SpectralGrid, k: usize) {
        let w = 2.0 * std::f64::consts::PI * grid.frequencies[k];
        for (p, tau) in self.phases.iter_mut().zip(&self.delays) {
            *p = if *tau == 0.0 { Complex::new(1.0, 0.0) } else { Complex::from_polar(1.0, -w * tau) };
        }
        self.psd = grid.elevation_psd[k];
        self.coherence = grid.coherence[k];
    }

    /// sum_ab c_ab Re(x_a conj(y_b)), the real contraction both the PSD and
    /// its derivative are made of, by track sums: with X_L, X_R, X_C the
    /// sums of x over the left, right and centre (both-track) inputs, and
    /// c_ab = 1 unless a and b are on opposite tracks,
    ///
    ///   Re[(X_L + X_C) conj(Y_L + Y_C)] + Re[(X_R + X_C) conj(Y_R + Y_C)]
    ///   - Re[X_C conj(Y_C)] + c Re[X_L conj(Y_R) + X_R conj(Y_L)],
    ///
    /// O(inputs) instead of O(inputs^2).
    fn contract(&self, x: &[Complex<f64>], y: &[Complex<f64>]) -> f64 {
        let zero = Complex::new(0.0, 0.0);
        let (mut x_sums, mut y_sums) = ([zero; 3], [zero; 3]);
        for ((xa, ya), track) in x.iter().zip(y).zip(&self.tracks) {
            let t = match track {
                Track::Left => 0,
                Track::Right => 1,
                Track::Centre => 2,
            };
            x_sums[t] += xa;
            y_sums[t] += ya;
        }
        let [xl, xr, xc] = x_sums;
        let [yl, yr, yc] = y_sums;
        let re = |a: Complex<f64>, b: Complex<f64>| a.re * b.re + a.im * b.im;
        re(xl + xc, yl + yc) + re(xr + xc, yr + yc) - re(xc, yc) + self.coherence * (re(xl, yr) + re(xr, yl))
    }

    /// The PSD h S h^H of an output with FRF row `h` (one entry per input),
    /// in the output's unit squared per Hz (round-off below zero clipped).
    pub(crate) fn psd(&mut self, h: &[Complex<f64>]) -> f64 {
        for ((u, h), p) in self.u.iter_mut().zip(h).zip(&self.phases) {
            *u = h * p;
        }
        (self.psd * self.contract(&self.u, &self.u)).max(0.0)
    }

    /// The derivative 2 Re(dh S h^H) of the PSD of `h` along `dh`, after
    /// [`InputSpectrum::psd`] of the same `h` (whose u it reuses).
    pub(crate) fn psd_derivative(&mut self, dh: &[Complex<f64>]) -> f64 {
        for ((du, dh), p) in self.du.iter_mut().zip(dh).zip(&self.phases) {
            *du = dh * p;
        }
        2.0 * self.psd * self.contract(&self.du, &self.u)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::model::{ModelKind, build_model};
    use crate::setup::{EMBEDDED_DEFAULT, parse_setup};

    struct Road;
    impl TwoTrackSpectrum for Road {
        fn elevation_psd(&self, n: f64) -> f64 {
            16e-6 * (n / 0.1).powi(-2)
        }
        fn coherence(&self, n: f64) -> f64 {
            1.0 / (1.0 + 4.0 * n)
        }
    }

    /// The factored contraction equals h S h^H with S formed entry by entry
    /// from its definition, S_ab = G c_ab e^{-i omega (tau_a - tau_b)}, on
    /// the full car's four inputs (two tracks, two axles). Both are a few
    /// dozen products of O(1) terms: 1e-12 relative bounds the round-off.
    #[test]
    fn contraction_equals_the_formed_cross_spectrum() {
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let model = build_model(&crate::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true).unwrap();
        let options = SpectralOptions { speed: 16.7, band: (0.011, 2.83), points: 50 };
        let grid = SpectralGrid::new(&Road, &options);
        let mut spectrum = InputSpectrum::new(&model, grid.speed);
        let h: Vec<Complex<f64>> = (0..4).map(|a| Complex::new(0.3 + a as f64, 1.0 - 0.7 * a as f64)).collect();
        let dh: Vec<Complex<f64>> = (0..4).map(|a| Complex::new(-0.2 * a as f64, 0.5 + a as f64)).collect();
        for k in [0, 17, 49] {
            spectrum.set_frequency(&grid, k);
            let f = grid.frequencies[k];
            let w = 2.0 * std::f64::consts::PI * f;
            let (g, coherence) = (Road.elevation_psd(f / 16.7) / 16.7, Road.coherence(f / 16.7).sqrt());
            let (mut psd, mut derivative) = (Complex::new(0.0, 0.0), Complex::new(0.0, 0.0));
            for (a, ca) in model.corners.iter().enumerate() {
                for (b, cb) in model.corners.iter().enumerate() {
                    let c = if ca.track == cb.track { 1.0 } else { coherence };
                    let s = Complex::from_polar(g * c, -w * (ca.behind_front_axle - cb.behind_front_axle) / 16.7);
                    psd += h[a] * s * h[b].conj();
                    derivative += dh[a] * s * h[b].conj();
                }
            }
            let got = spectrum.psd(&h);
            assert!((got - psd.re).abs() < 1e-12 * psd.re, "f {f}: {got} vs {}", psd.re);
            assert!(psd.im.abs() < 1e-12 * psd.re, "h S h^H is real");
            let got = spectrum.psd_derivative(&dh);
            assert!((got - 2.0 * derivative.re).abs() < 1e-12 * psd.re, "f {f}: {got} vs {}", 2.0 * derivative.re);
        }
    }

    /// Trapezoid weights integrate a straight line exactly on any grid.
    #[test]
    fn trapezoid_weights_integrate_a_line_exactly() {
        let f = log_grid(0.5, 40.0, 37);
        let integral: f64 = trapezoid_weights(&f).iter().zip(&f).map(|(w, x)| w * (2.0 * x + 1.0)).sum();
        let exact = (40.0f64.powi(2) + 40.0) - (0.25 + 0.5);
        assert!((integral - exact).abs() < 1e-11 * exact, "{integral} vs {exact}");
    }
}
