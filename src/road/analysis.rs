//! Analysis of a profile: Welch PSD, fitted Gd(n0) and w, ISO class, RMS,
//! octave-band levels and the coherence of two tracks.
//!
//! **Fit.** The Welch estimate `G_k` of a bin with about 2K degrees of
//! freedom scatters like `Gd(n_k) chi^2 / dof`, so a least-squares line
//! through `log G_k` is biased low by about 1/K (14 % for a 256 m road with
//! K = 7). Instead the fit maximises the Whittle likelihood (Whittle 1953),
//! weighted equally per log-frequency (weight `1 / n_k`, as ISO 8608's
//! octave bands weight the band):
//!
//! ```text
//! minimise  sum_k omega_k [ ln Gd(n_k) + G_k / Gd(n_k) ],   Gd(n) = C (n / n0)^-w,  omega_k = 1 / n_k
//! => C(w) = sum omega_k G_k (n_k / n0)^w / sum omega_k     (closed form for given w)
//!    w    = argmin  ln C(w) - w sum omega_k ln(n_k / n0) / sum omega_k
//! ```
//!
//! The second objective is convex in w (a log-sum-exp minus a linear term);
//! its derivative, the mean of `ln(n_k/n0)` under weights
//! `omega_k G_k (n_k/n0)^w` minus the plain weighted mean, rises
//! monotonically and is solved by bisection to machine precision:
//!
//! ```text
//!    sum omega_k G_k (n_k/n0)^w ln(n_k/n0) / sum omega_k G_k (n_k/n0)^w = sum omega_k ln(n_k/n0) / sum omega_k
//! ```
//!
//! Its estimating equations have zero mean at the true parameters whatever
//! the scatter, so neither C nor w carries the log bias. Bins whose Hann
//! main lobe (+-2 bins) reaches outside the band are not used: at the edge
//! of a synthesised band they see the band's edge rather than the road.
//!
//! **Class.** ISO 8608 classifies by Gd(n0) of the fitted line; the fit
//! here leaves w free, and the class comes from its Gd(n0) (see
//! [`RoadClass::classify`]).
//!
//! **RMS.** Root mean square height after removing the least-squares line
//! (mean and grade) of the whole profile [m]: a measured road's grade is
//! alignment, not roughness.
//!
//! **Two tracks.** The summary fit is made on the mean of the two tracks'
//! PSDs (one surface, twice the data); each track is also fitted alone,
//! and the coherence is Welch's magnitude-squared coherence.

use super::RoadError;
use super::iso8608::{FrequencyBand, N0, RoadClass, RoadPsd};
use super::profile::Profile;
use super::welch::{Coherence, Spectrum, default_segment_len, least_squares_line, welch_cross, welch_psd};

/// Half-width of the Hann window's main lobe [bins]: bins this close to the
/// band edge are not used by the fit or the band levels.
pub const EDGE_GUARD_BINS: f64 = 2.0;

/// How to analyse a profile.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct AnalysisOptions {
    /// Band over which Gd(n0) and w are fitted [cycles/m] (ISO 8608 by default).
    pub band: FrequencyBand,
    /// Welch segment length [samples]; `None` for [`default_segment_len`].
    pub segment_len: Option<usize>,
}

/// A power law fitted to a spectrum.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct PsdFit {
    /// The fitted PSD (Gd(n0) [m^3] and w [-]).
    pub psd: RoadPsd,
    /// Lowest bin frequency used [cycles/m].
    pub n_fit_min: f64,
    /// Highest bin frequency used [cycles/m].
    pub n_fit_max: f64,
    /// Number of bins used.
    pub bins: usize,
}

/// The level of one octave band.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct OctaveBand {
    /// Centre frequency, a power of two [cycles/m].
    pub n_centre: f64,
    /// Lower edge, centre / sqrt 2 [cycles/m].
    pub n_lower: f64,
    /// Upper edge, centre * sqrt 2 [cycles/m].
    pub n_upper: f64,
    /// Arithmetic mean of G(n_k) (n_k / n0)^w over the band's bins [m^3]:
    /// equals Gd(n0) when the PSD follows the power law with exponent w.
    pub level: f64,
    /// Bins averaged.
    pub bins: usize,
}

/// Analysis of one track (or of the two tracks' mean PSD).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct TrackAnalysis {
    /// Welch PSD.
    pub spectrum: Spectrum,
    /// Power law fitted over the band.
    pub fit: PsdFit,
    /// ISO 8608 class of the fitted Gd(n0).
    pub class: RoadClass,
    /// RMS height after removing the profile's least-squares line [m].
    pub rms: f64,
}

/// Analysis of a profile.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct RoadAnalysis {
    /// The road as a whole: for two tracks, the fit of their mean PSD and
    /// the RMS of both (root of the mean variance).
    pub summary: TrackAnalysis,
    /// Left (or only) track.
    pub left: TrackAnalysis,
    /// Right track, for a two-track profile.
    pub right: Option<TrackAnalysis>,
    /// Coherence of the two tracks.
    pub coherence: Option<Coherence>,
}

/// Bins of `spectrum` usable inside `band`: at least [`EDGE_GUARD_BINS`] from its edges.
fn usable_bins<'a>(spectrum: &'a Spectrum, band: &FrequencyBand) -> impl Iterator<Item = (f64, f64)> + 'a {
    let lower = band.n_min + EDGE_GUARD_BINS * spectrum.dn;
    let upper = band.n_max - EDGE_GUARD_BINS * spectrum.dn;
    spectrum.n.iter().copied().zip(spectrum.g.iter().copied()).filter(move |(n, _)| *n >= lower && *n <= upper)
}

/// Fewest bins a fit accepts.
const MIN_FIT_BINS: usize = 4;

/// Fit `Gd(n) = Gd(n0) (n / n0)^-w` to `spectrum` over `band` (weighted Whittle likelihood).
pub fn fit_power_law(spectrum: &Spectrum, band: &FrequencyBand) -> Result<PsdFit, RoadError> {
    let bins: Vec<(f64, f64)> = usable_bins(spectrum, band).collect();
    if bins.len() < MIN_FIT_BINS || bins.iter().any(|(_, g)| !(*g > 0.0 && g.is_finite())) {
        return Err(RoadError::ProfileTooShort {
            samples: spectrum.segment_len,
            needed: format!(
                "{} usable PSD bins in {}–{} cycles/m (bin width {:.4} cycles/m); a fit needs at least \
                 {MIN_FIT_BINS} positive bins: give a longer profile, a longer Welch segment or a wider band",
                bins.len(),
                band.n_min,
                band.n_max,
                spectrum.dn
            ),
        });
    }
    let log_n: Vec<f64> = bins.iter().map(|(n, _)| (n / N0).ln()).collect();
    let weights: Vec<f64> = bins.iter().map(|(n, _)| 1.0 / n).collect();
    let total: f64 = weights.iter().sum();
    let mean_log_n: f64 = weights.iter().zip(&log_n).map(|(w, u)| w * u).sum::<f64>() / total;
    let level = |w: f64| -> f64 {
        bins.iter().zip(&weights).zip(&log_n).map(|(((_, g), om), u)| om * g * (w * u).exp()).sum::<f64>() / total
    };
    // Derivative of the profiled objective: increasing in w.
    let slope = |w: f64| {
        let (mut num, mut den) = (0.0, 0.0);
        for (((_, g), om), u) in bins.iter().zip(&weights).zip(&log_n) {
            let weight = om * g * (w * u).exp();
            num += weight * u;
            den += weight;
        }
        num / den - mean_log_n
    };
    let w = bisect_increasing(slope, W_SEARCH.0, W_SEARCH.1);
    let psd = RoadPsd::new(level(w), w)?;
    Ok(PsdFit { psd, n_fit_min: bins[0].0, n_fit_max: bins[bins.len() - 1].0, bins: bins.len() })
}

/// Range of w searched by the fit [-]: wider than any road (ISO 8608 reports 1.5–3.5).
const W_SEARCH: (f64, f64) = (0.01, 10.0);

/// Root of an increasing function on [a, b] by bisection (the nearer end if none).
fn bisect_increasing(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    if f(a) >= 0.0 {
        return a;
    }
    if f(b) <= 0.0 {
        return b;
    }
    for _ in 0..200 {
        let mid = 0.5 * (a + b);
        if mid <= a || mid >= b {
            break;
        }
        if f(mid) < 0.0 {
            a = mid;
        } else {
            b = mid;
        }
    }
    0.5 * (a + b)
}

/// Octave-band levels `mean G (n / n0)^w` for the octaves (centres 2^m
/// cycles/m) that lie inside `band`; octaves with no usable bin are left out.
pub fn octave_band_levels(spectrum: &Spectrum, w: f64, band: &FrequencyBand) -> Vec<OctaveBand> {
    let sqrt2 = std::f64::consts::SQRT_2;
    // Centres whose edges lie in the band, allowing for ISO's rounding of
    // 2^-6.5 = 0.01105 to 0.011 and 2^1.5 = 2.828 to 2.83.
    let first = (band.n_min * sqrt2 * (1.0 - 1e-2)).log2().ceil() as i32;
    let last = (band.n_max / sqrt2 * (1.0 + 1e-2)).log2().floor() as i32;
    (first..=last)
        .filter_map(|m| {
            let n_centre = 2f64.powi(m);
            let octave =
                FrequencyBand { n_min: (n_centre / sqrt2).max(band.n_min), n_max: (n_centre * sqrt2).min(band.n_max) };
            let (sum, bins) =
                usable_bins(spectrum, &octave).fold((0.0, 0usize), |(s, k), (n, g)| (s + g * (n / N0).powf(w), k + 1));
            (bins > 0).then(|| OctaveBand {
                n_centre,
                n_lower: octave.n_min,
                n_upper: octave.n_max,
                level: sum / bins as f64,
                bins,
            })
        })
        .collect()
}

/// RMS of `z` after removing its least-squares line [m].
pub fn detrended_rms(z: &[f64]) -> f64 {
    let (intercept, slope) = least_squares_line(z);
    let sum: f64 = z.iter().enumerate().map(|(j, zj)| (zj - intercept - slope * j as f64).powi(2)).sum();
    (sum / z.len() as f64).sqrt()
}

fn track_analysis(spectrum: Spectrum, band: &FrequencyBand, rms: f64) -> Result<TrackAnalysis, RoadError> {
    let fit = fit_power_law(&spectrum, band)?;
    Ok(TrackAnalysis { class: RoadClass::classify(fit.psd.gd_n0), spectrum, fit, rms })
}

/// Analyse `profile`: Welch PSD, fit, class and RMS per track, the summary
/// of the road, and the coherence of two tracks.
pub fn analyze(profile: &Profile, options: &AnalysisOptions) -> Result<RoadAnalysis, RoadError> {
    let band = FrequencyBand::new(options.band.n_min, options.band.n_max)?;
    let dx = profile.dx();
    let segment_len = options.segment_len.unwrap_or_else(|| default_segment_len(profile.len(), dx, &band));
    let left_rms = detrended_rms(&profile.z_left);
    match &profile.z_right {
        None => {
            let left = track_analysis(welch_psd(&profile.z_left, dx, segment_len)?, &band, left_rms)?;
            Ok(RoadAnalysis { summary: left.clone(), left, right: None, coherence: None })
        }
        Some(z_right) => {
            let cross = welch_cross(&profile.z_left, z_right, dx, segment_len)?;
            let coherence = cross.coherence();
            let right_rms = detrended_rms(z_right);
            let mut mean = cross.a.clone();
            for (g, g_right) in mean.g.iter_mut().zip(&cross.b.g) {
                *g = 0.5 * (*g + g_right);
            }
            let summary_rms = (0.5 * (left_rms * left_rms + right_rms * right_rms)).sqrt();
            let summary = track_analysis(mean, &band, summary_rms)?;
            let left = track_analysis(cross.a, &band, left_rms)?;
            let right = track_analysis(cross.b, &band, right_rms)?;
            Ok(RoadAnalysis { summary, left, right: Some(right), coherence: Some(coherence) })
        }
    }
}

/// `points` log-spaced frequencies across `band` and Gd of `psd` at each:
/// the target line for a log-log PSD plot ([cycles/m], [m^3]).
pub fn target_line(psd: &RoadPsd, band: &FrequencyBand, points: usize) -> Vec<(f64, f64)> {
    let points = points.max(2);
    let ratio = (band.n_max / band.n_min).ln();
    (0..points)
        .map(|i| {
            let n = band.n_min * (ratio * i as f64 / (points - 1) as f64).exp();
            (n, psd.gd(n))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn exact_spectrum(psd: &RoadPsd, dn: f64, bins: usize) -> Spectrum {
        let n: Vec<f64> = (1..=bins).map(|k| k as f64 * dn).collect();
        let g = n.iter().map(|n| psd.gd(*n)).collect();
        Spectrum { n, g, dn, segment_len: 2 * bins, segments: 1 }
    }

    #[test]
    fn fit_recovers_an_exact_power_law() {
        for (gd, w) in [(16e-6, 2.0), (300e-6, 2.5), (5e-6, 1.5)] {
            let psd = RoadPsd::new(gd, w).unwrap();
            let fit = fit_power_law(&exact_spectrum(&psd, 0.001, 3000), &FrequencyBand::ISO).unwrap();
            // Bisection to machine precision on exact data: rounding only (sums of ~3000 terms).
            assert!((fit.psd.w - w).abs() < 1e-10, "{fit:?}");
            assert!((fit.psd.gd_n0 / gd - 1.0).abs() < 1e-10, "{fit:?}");
            // Two bins of guard at each edge: first bin at or just above 0.013, last at or below 2.828.
            assert!(fit.n_fit_min > 0.013 - 1e-9 && fit.n_fit_min < 0.0141, "{fit:?}");
            assert!(fit.n_fit_max < 2.828 + 1e-9 && fit.n_fit_max > 2.8269, "{fit:?}");
        }
    }

    #[test]
    fn octave_levels_of_an_exact_power_law_equal_gd_n0() {
        let psd = RoadPsd::new(64e-6, 2.0).unwrap();
        let bands = octave_band_levels(&exact_spectrum(&psd, 0.001, 3000), 2.0, &FrequencyBand::ISO);
        let centres: Vec<f64> = bands.iter().map(|b| b.n_centre).collect();
        assert_eq!(centres, vec![0.015625, 0.03125, 0.0625, 0.125, 0.25, 0.5, 1.0, 2.0]);
        for b in bands {
            assert!((b.level / 64e-6 - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn fit_rejects_too_few_bins() {
        let psd = RoadPsd::new(64e-6, 2.0).unwrap();
        let coarse = exact_spectrum(&psd, 1.0, 8);
        assert!(matches!(fit_power_law(&coarse, &FrequencyBand::ISO), Err(RoadError::ProfileTooShort { .. })));
    }

    #[test]
    fn detrended_rms_of_a_ramp_plus_square_wave() {
        // +-a alternating on a grade: the grade is removed, the RMS is a (to the ramp's
        // tiny projection on the alternation, 3/N^2 relative).
        let z: Vec<f64> = (0..10_000).map(|j| 0.01 * j as f64 + if j % 2 == 0 { 0.002 } else { -0.002 }).collect();
        assert!((detrended_rms(&z) / 0.002 - 1.0).abs() < 1e-6);
    }

    #[test]
    fn target_line_spans_the_band() {
        let psd = RoadPsd::new(64e-6, 2.0).unwrap();
        let line = target_line(&psd, &FrequencyBand::ISO, 50);
        assert_eq!(line.len(), 50);
        assert!((line[0].0 - 0.011).abs() < 1e-15 && (line[49].0 - 2.83).abs() < 1e-12);
        assert!((line[0].1 - 64e-6 * (0.011f64 / 0.1).powi(-2)).abs() < 1e-12);
    }
}
