//! The random spectral lines of a road: one complex coefficient per DFT
//! frequency `n_i = i dn` in the band, `c_i = A_i e^{i phi_i}`, so that
//! `z_j = Re sum_i c_i exp(2 pi i i j / N)`.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rustfft::num_complex::Complex64;

use super::{Grid, RoadSpec, Tracks};
use crate::road::two_track::IsotropicCoherence;

/// Complex line coefficients of one road.
#[derive(Clone, Debug, PartialEq)]
pub struct SpectralLines {
    /// DFT index i of the first line (frequency `first_index * dn`).
    pub first_index: usize,
    /// Frequency step dn [cycles/m].
    pub dn: f64,
    /// Left (or only) path coefficients [m].
    pub left: Vec<Complex64>,
    /// Right path coefficients [m], for two tracks.
    pub right: Option<Vec<Complex64>>,
}

/// A uniform phase in [0, 2 pi) from the raw 64-bit output (53 bits), so the
/// draw does not depend on a `rand` version's float conversion.
fn phase(rng: &mut ChaCha8Rng) -> f64 {
    let u = (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
    2.0 * std::f64::consts::PI * u
}

/// The lines of `spec` on `grid` (a grid from `spec.grid()`).
pub fn spectral_lines(spec: &RoadSpec, grid: &Grid) -> SpectralLines {
    let dn = grid.dn;
    let n = grid.samples;
    let (n_min, n_max) = (spec.band.n_min, spec.band.n_max);
    // Lines whose cell [(i - 1/2) dn, (i + 1/2) dn] overlaps the band, below Nyquist
    // (a line at N/2 would alias with its own phase). i >= 1 since L >= 1 / n_min.
    let first = ((n_min / dn - 0.5).floor() as usize + 1).max(1);
    let last = ((n_max / dn + 0.5).ceil() as usize - 1).min((n - 1) / 2);
    let mut left_rng = ChaCha8Rng::seed_from_u64(spec.seed);
    left_rng.set_stream(0);
    let mut right_rng = ChaCha8Rng::seed_from_u64(spec.seed);
    right_rng.set_stream(1);
    let coherence = match spec.tracks {
        Tracks::Single => None,
        Tracks::Two { track_width } => Some(IsotropicCoherence { track_width, w: spec.psd.w }),
    };
    let mut left = Vec::with_capacity(last.saturating_sub(first) + 1);
    let mut right = coherence.map(|_| Vec::with_capacity(left.capacity()));
    for i in first..=last {
        let a = ((i as f64 - 0.5) * dn).max(n_min);
        let b = ((i as f64 + 0.5) * dn).min(n_max);
        // A_i^2 / 2 = integral of Gd over the cell clipped to the band.
        let amplitude = (2.0 * spec.psd.variance_between(a, b)).sqrt();
        let phi = Complex64::from_polar(1.0, phase(&mut left_rng));
        left.push(amplitude * phi);
        if let (Some(model), Some(right)) = (&coherence, &mut right) {
            // Same amplitude, phase shifted by +-acos(rho) with a random sign: each
            // path has Gd exactly, the cross-spectrum's mean is rho Gd (real), and the
            // roll input |c_L - c_R|^2 = 2 A^2 (1 - rho) is the isotropic model's exactly.
            let delta = model.correlation(i as f64 * dn).acos();
            let sign = if right_rng.next_u64() & 1 == 0 { 1.0 } else { -1.0 };
            right.push(left[left.len() - 1] * Complex64::from_polar(1.0, sign * delta));
        }
    }
    SpectralLines { first_index: first, dn, left, right }
}
