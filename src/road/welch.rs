//! Welch spectral estimates of profiles: one-sided displacement PSD in
//! cycles/m, cross-spectrum and magnitude-squared coherence of two tracks.
//!
//! Method (Welch, IEEE Trans. Audio Electroacoust. 15(2), 1967; ISO 8608
//! Annex C): split the profile into segments of `L` samples overlapping by
//! 50 %, remove each segment's least-squares line (mean and grade), apply
//! the periodic Hann window `w_j = (1 - cos(2 pi j / L)) / 2`, FFT, and
//! average over the K segments:
//!
//! ```text
//! G(n_k)     = 2 dx / sum(w^2) * mean |X_k|^2          n_k = k / (L dx),  k = 1 .. L/2
//! Gab(n_k)   = 2 dx / sum(w^2) * mean X_k Y_k^*
//! gamma^2    = |Gab|^2 / (Gaa Gbb)
//! ```
//!
//! (the Nyquist bin has factor 1, not 2). The `sum(w^2)` normalisation makes
//! the sum of `G dn` equal the mean square, so a PSD read in m^3 (m^2 per
//! cycle/m) integrates to the variance. Each bin of G has about `2 K`
//! degrees of freedom (a little fewer, Hann segments at 50 % overlap are
//! about 17 % correlated), and the Hann main lobe spans +-2 bins, so the two
//! bins next to a band edge mix in frequencies outside it.

use rustfft::FftPlanner;
use rustfft::num_complex::Complex64;

use super::RoadError;
use super::iso8608::FrequencyBand;

/// A one-sided PSD estimate.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Spectrum {
    /// Spatial frequency of each bin [cycles/m].
    pub n: Vec<f64>,
    /// Displacement PSD of each bin [m^3] (m^2 per cycle/m).
    pub g: Vec<f64>,
    /// Bin spacing 1 / (segment_len dx) [cycles/m].
    pub dn: f64,
    /// Samples per segment.
    pub segment_len: usize,
    /// Segments averaged.
    pub segments: usize,
}

/// Auto- and cross-spectra of two tracks.
#[derive(Clone, Debug, PartialEq)]
pub struct CrossSpectrum {
    /// PSD of the first track.
    pub a: Spectrum,
    /// PSD of the second track.
    pub b: Spectrum,
    /// Cross-spectrum Gab of each bin [m^3].
    pub ab: Vec<Complex64>,
}

/// Magnitude-squared coherence of two tracks.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Coherence {
    /// Spatial frequency of each bin [cycles/m].
    pub n: Vec<f64>,
    /// gamma^2 of each bin, in [0, 1] [-].
    pub gamma2: Vec<f64>,
    /// Segments averaged (the estimator's scatter falls as 1 / sqrt(segments)).
    pub segments: usize,
}

impl CrossSpectrum {
    /// gamma^2 = |Gab|^2 / (Gaa Gbb) per bin.
    pub fn coherence(&self) -> Coherence {
        let gamma2 = self
            .ab
            .iter()
            .zip(self.a.g.iter().zip(&self.b.g))
            .map(|(ab, (a, b))| if *a > 0.0 && *b > 0.0 { (ab.norm_sqr() / (a * b)).min(1.0) } else { 0.0 })
            .collect();
        Coherence { n: self.a.n.clone(), gamma2, segments: self.a.segments }
    }
}

/// Fewest segments a default segment length leaves (7 at 50 % overlap).
const MIN_SEGMENTS_DEFAULT: usize = 4;
/// Bins per `n_min` the default segment length aims for: `dn <= n_min / 8`
/// resolves the lowest octave of the band into several bins.
const BINS_PER_N_MIN: f64 = 8.0;
/// Shortest segment accepted [samples].
pub const MIN_SEGMENT_LEN: usize = 16;

/// Default segment length for `samples` samples at `dx` [m]: the power of
/// two that resolves `band.n_min` into 8 bins (`dn <= n_min / 8`), but no
/// more than a quarter of the profile, so at least 7 segments are averaged.
pub fn default_segment_len(samples: usize, dx: f64, band: &FrequencyBand) -> usize {
    let resolving = (BINS_PER_N_MIN / (band.n_min * dx)).ceil().max(1.0) as usize;
    let resolving = resolving.next_power_of_two();
    let quarter = samples / MIN_SEGMENTS_DEFAULT;
    let at_most_quarter = if quarter == 0 { 0 } else { 1usize << quarter.ilog2() };
    resolving.min(at_most_quarter).max(MIN_SEGMENT_LEN)
}

/// Welch PSD of `z` sampled every `dx` [m] with segments of `segment_len` samples.
pub fn welch_psd(z: &[f64], dx: f64, segment_len: usize) -> Result<Spectrum, RoadError> {
    let mut state = Accumulator::new(z.len(), dx, segment_len)?;
    for start in state.starts() {
        let x = state.transform(&z[start..start + segment_len]);
        for (acc, xk) in state.power_a.iter_mut().zip(&x) {
            *acc += xk.norm_sqr();
        }
    }
    Ok(state.spectrum(&state.power_a))
}

/// Welch auto- and cross-spectra of two tracks `a`, `b` sampled every `dx` [m].
pub fn welch_cross(a: &[f64], b: &[f64], dx: f64, segment_len: usize) -> Result<CrossSpectrum, RoadError> {
    if a.len() != b.len() {
        return Err(RoadError::LengthMismatch { what: "the two tracks", a: a.len(), b: b.len() });
    }
    let mut state = Accumulator::new(a.len(), dx, segment_len)?;
    let bins = state.power_a.len();
    let mut power_b = vec![0.0; bins];
    let mut cross = vec![Complex64::new(0.0, 0.0); bins];
    for start in state.starts() {
        let xa = state.transform(&a[start..start + segment_len]);
        let xb = state.transform(&b[start..start + segment_len]);
        for k in 0..bins {
            state.power_a[k] += xa[k].norm_sqr();
            power_b[k] += xb[k].norm_sqr();
            cross[k] += xa[k] * xb[k].conj();
        }
    }
    let scale = state.scales();
    let ab = cross.iter().zip(&scale).map(|(c, s)| c * *s).collect();
    Ok(CrossSpectrum { a: state.spectrum(&state.power_a), b: state.spectrum(&power_b), ab })
}

/// Shared Welch machinery: segment positions, window, FFT and scaling.
struct Accumulator {
    samples: usize,
    dx: f64,
    segment_len: usize,
    window: Vec<f64>,
    fft: std::sync::Arc<dyn rustfft::Fft<f64>>,
    segments: usize,
    /// Accumulated |X_k|^2 of the first signal, bins k = 1 ..= L/2.
    power_a: Vec<f64>,
}

impl Accumulator {
    fn new(samples: usize, dx: f64, segment_len: usize) -> Result<Accumulator, RoadError> {
        if !(dx.is_finite() && dx > 0.0) {
            return Err(RoadError::InvalidParameter {
                name: "dx",
                value: dx,
                allowed: "sample spacing must be a positive distance in m".into(),
            });
        }
        if segment_len < MIN_SEGMENT_LEN || !segment_len.is_multiple_of(2) {
            return Err(RoadError::InvalidParameter {
                name: "segment_len",
                value: segment_len as f64,
                allowed: format!("Welch segments must be an even number of samples, at least {MIN_SEGMENT_LEN}"),
            });
        }
        if samples < segment_len {
            return Err(RoadError::ProfileTooShort {
                samples,
                needed: format!("a Welch estimate with {segment_len}-sample segments needs at least that many"),
            });
        }
        let window = (0..segment_len)
            .map(|j| 0.5 * (1.0 - (2.0 * std::f64::consts::PI * j as f64 / segment_len as f64).cos()))
            .collect();
        let fft = FftPlanner::new().plan_fft_forward(segment_len);
        let segments = (samples - segment_len) / (segment_len / 2) + 1;
        Ok(Accumulator { samples, dx, segment_len, window, fft, segments, power_a: vec![0.0; segment_len / 2] })
    }

    fn starts(&self) -> impl Iterator<Item = usize> + use<> {
        let hop = self.segment_len / 2;
        debug_assert!((self.segments - 1) * hop + self.segment_len <= self.samples);
        (0..self.segments).map(move |s| s * hop)
    }

    /// Detrended, windowed FFT of one segment, bins 1 ..= L/2.
    fn transform(&self, segment: &[f64]) -> Vec<Complex64> {
        let (intercept, slope) = least_squares_line(segment);
        let mut buffer: Vec<Complex64> = segment
            .iter()
            .zip(&self.window)
            .enumerate()
            .map(|(j, (z, w))| Complex64::new((z - intercept - slope * j as f64) * w, 0.0))
            .collect();
        self.fft.process(&mut buffer);
        buffer[1..=self.segment_len / 2].to_vec()
    }

    /// Per-bin factor from accumulated |X|^2 to PSD [m^3].
    fn scales(&self) -> Vec<f64> {
        let sum_w2: f64 = self.window.iter().map(|w| w * w).sum();
        let base = self.dx / (sum_w2 * self.segments as f64);
        let half = self.segment_len / 2;
        (1..=half).map(|k| if k == half { base } else { 2.0 * base }).collect()
    }

    fn spectrum(&self, accumulated: &[f64]) -> Spectrum {
        let dn = 1.0 / (self.segment_len as f64 * self.dx);
        let g = accumulated.iter().zip(self.scales()).map(|(p, s)| p * s).collect();
        let n = (1..=self.segment_len / 2).map(|k| k as f64 * dn).collect();
        Spectrum { n, g, dn, segment_len: self.segment_len, segments: self.segments }
    }
}

/// Least-squares line through `z` against its index: (intercept, slope per sample).
pub(crate) fn least_squares_line(z: &[f64]) -> (f64, f64) {
    let m = z.len() as f64;
    let mean_j = (m - 1.0) / 2.0;
    let mean_z = z.iter().sum::<f64>() / m;
    let (mut sjz, mut sjj) = (0.0, 0.0);
    for (j, zj) in z.iter().enumerate() {
        let dj = j as f64 - mean_j;
        sjz += dj * (zj - mean_z);
        sjj += dj * dj;
    }
    let slope = if sjj > 0.0 { sjz / sjj } else { 0.0 };
    (mean_z - slope * mean_j, slope)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parseval_white_noise_level() {
        // Deterministic pseudo-white noise of variance s^2 has a flat PSD 2 s^2 dx
        // (one-sided, per cycle/m): check the mean level over all bins.
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let dx = 0.05;
        // Uniform on [-1, 1): variance 1/3.
        let z: Vec<f64> = (0..1 << 16).map(|_| (rng.next_u64() >> 11) as f64 / (1u64 << 52) as f64 - 1.0).collect();
        let psd = welch_psd(&z, dx, 256).unwrap();
        let mean: f64 = psd.g.iter().sum::<f64>() / psd.g.len() as f64;
        let expected = 2.0 / 3.0 * dx;
        // 511 segments x 128 bins: the mean's scatter is ~0.4 %; 2 % is > 4 sigma.
        assert!((mean / expected - 1.0).abs() < 0.02, "{mean} vs {expected}");
    }

    #[test]
    fn sinusoid_power_lands_on_its_frequency() {
        // A cos(2 pi n x) on a bin centre: the main lobe holds A^2/2 of variance.
        let (dx, len) = (0.1, 1024);
        let n = 40.0 / (len as f64 * dx);
        let a = 0.003;
        let z: Vec<f64> = (0..len * 8).map(|j| a * (2.0 * std::f64::consts::PI * n * j as f64 * dx).cos()).collect();
        let psd = welch_psd(&z, dx, len).unwrap();
        let variance: f64 = psd.g.iter().map(|g| g * psd.dn).sum();
        // Detrending removes the cosine's small projection on a ramp, about 6 / L^2 of
        // its energy (6e-6 here): 1e-4 leaves room for that and nothing else.
        assert!((variance / (a * a / 2.0) - 1.0).abs() < 1e-4, "{variance}");
        let peak = psd.g.iter().enumerate().max_by(|x, y| x.1.total_cmp(y.1)).unwrap().0;
        assert!((psd.n[peak] - n).abs() < 1e-12);
        assert_eq!(psd.segments, 15);
    }

    #[test]
    fn detrending_removes_a_grade() {
        let z: Vec<f64> = (0..4096).map(|j| 0.02 * j as f64 * 0.1 + 5.0).collect();
        let psd = welch_psd(&z, 0.1, 512).unwrap();
        assert!(psd.g.iter().all(|g| *g < 1e-24), "a pure grade has no roughness");
    }

    #[test]
    fn coherence_of_identical_and_unrelated_tracks() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let mut noise =
            || (0..1 << 15).map(|_| (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64 - 0.5).collect::<Vec<f64>>();
        let (a, b) = (noise(), noise());
        let same = welch_cross(&a, &a, 0.1, 256).unwrap().coherence();
        assert!(same.gamma2.iter().all(|g| (g - 1.0).abs() < 1e-12));
        let unrelated = welch_cross(&a, &b, 0.1, 256).unwrap().coherence();
        let mean: f64 = unrelated.gamma2.iter().sum::<f64>() / unrelated.gamma2.len() as f64;
        // Unrelated tracks: E[gamma^2] ~ 1/K with K = 255 segments (a bit more for
        // overlap correlation); the mean over 128 bins must sit near it.
        assert!(mean < 3.0 / unrelated.segments as f64, "{mean}");
    }

    #[test]
    fn default_segment_lengths() {
        let iso = FrequencyBand::ISO;
        // 8 / (0.011 * 0.1) = 7273 -> 8192 samples when the profile is long.
        assert_eq!(default_segment_len(1_000_000, 0.1, &iso), 8192);
        // A 256 m road at 5 cm: 5121 samples -> at most a quarter, 1024.
        assert_eq!(default_segment_len(5121, 0.05, &iso), 1024);
        assert_eq!(default_segment_len(10, 0.05, &iso), MIN_SEGMENT_LEN);
    }

    #[test]
    fn rejects_bad_segments() {
        let z = vec![0.0; 100];
        assert!(matches!(welch_psd(&z, 0.1, 128), Err(RoadError::ProfileTooShort { .. })));
        assert!(matches!(welch_psd(&z, 0.1, 15), Err(RoadError::InvalidParameter { .. })));
        assert!(matches!(welch_psd(&z, 0.0, 16), Err(RoadError::InvalidParameter { .. })));
    }
}
