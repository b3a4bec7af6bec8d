//! Random road profiles with a given ISO 8608 PSD, one or two wheel paths.
//!
//! Model: the harmonic superposition of the thesis (eqs. 2.108–2.111, as
//! corrected in `docs/thesis-corrections.md`: sum from i = 1, uniform phases,
//! `A_i = sqrt(2 Gd(n_i) dn)`):
//!
//! ```text
//! z(x) = sum_{i} A_i cos(2 pi n_i x + phi_i),   n_i = i dn,  dn = 1 / L,  phi_i ~ U[0, 2 pi)
//! ```
//!
//! over the lines whose cell `[n_i - dn/2, n_i + dn/2]` overlaps the band.
//! One refinement: `A_i^2 / 2` is the exact integral of Gd over the line's
//! cell clipped to the band, rather than the midpoint value `Gd(n_i) dn`.
//! The two agree as dn -> 0, but the exact cell integral makes the profile's
//! variance equal the band integral of Gd for any length (the midpoint rule
//! errs by up to dn / (2 n_min), 18 % on a 256 m road).
//!
//! The frequencies are exactly the DFT frequencies of the N = L / dx grid,
//! so [`Method::Ifft`] evaluates the *same* sum by one inverse FFT in
//! O(N log N), and [`Method::Cosines`] evaluates it directly in O(N M)
//! (M lines). Both give the same profile for the same seed (to rounding):
//! the method changes speed, never the road. The profile is periodic with
//! period L; samples run from x = 0 to x = L inclusive (the last equals the
//! first).
//!
//! Two tracks: the right path's line has the left's amplitude and the phase
//! `phi_i + s_i acos(rho_i)`, with `rho_i` from
//! [`super::two_track::IsotropicCoherence`] and an independent random sign
//! `s_i = +-1`. Each path then has the PSD Gd exactly (as the one-track
//! road), the cross-spectrum's expectation `A^2 E[e^{-i s delta}] / 2 = rho Gd dn`
//! is real as for an isotropic surface, the expected coherence is rho^2,
//! and the roll input `z_L - z_R` has the isotropic model's PSD
//! `2 Gd (1 - rho)` exactly, line by line (heave `(z_L + z_R)/2`:
//! `Gd (1 + rho) / 2`). This is the two-track form of the thesis's
//! deterministic-amplitude, random-phase superposition.
//!
//! Randomness: ChaCha8 (`rand_chacha`) seeded with `seed` through
//! `SeedableRng::seed_from_u64`, stream 0 for the left phases and stream 1
//! for the right, so a one-track road equals the left path of the
//! two-track road of the same seed. A phase is `2 pi (u >> 11) 2^-53` from
//! the raw 64-bit output, so the phases are bit-identical on every
//! platform. The profile is bit-identical for the same seed and build on
//! the same machine; across machines it agrees to rounding (~1e-15
//! relative), because the FFT picks SIMD kernels by CPU and cos/sin come
//! from the platform's maths library.

mod cosines;
mod ifft;
mod lines;

pub use cosines::evaluate_cosines;
pub use ifft::evaluate_ifft;
pub use lines::spectral_lines;

use crate::work_bounds::ROAD_SAMPLES;

use super::RoadError;
use super::iso8608::{FrequencyBand, RoadPsd};
use super::profile::Profile;

/// One wheel path or two.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Tracks {
    /// One wheel path.
    Single,
    /// Left and right wheel paths `track_width` apart.
    Two {
        /// Distance between the wheel paths [m].
        track_width: f64,
    },
}

/// How to evaluate the sum of cosines.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Direct sum of cosines, O(N M): for roads up to about 1e8 line-samples
    /// (e.g. 1 km at 5 cm), or as a reference.
    Cosines,
    /// Inverse FFT, O(N log N): any length (10 km at 1 cm in tens of ms).
    #[default]
    Ifft,
}

/// Everything that defines a generated road.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct RoadSpec {
    /// The target displacement PSD.
    pub psd: RoadPsd,
    /// Spatial frequency band synthesised [cycles/m].
    pub band: FrequencyBand,
    /// Road length L [m]; rounded to a whole number of `dx`.
    pub length: f64,
    /// Sample spacing [m].
    pub dx: f64,
    /// Seed of the random phases.
    pub seed: u64,
    /// One or two wheel paths.
    pub tracks: Tracks,
}

/// The sampling grid a valid spec implies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// Samples per period N (the profile has N + 1, the last repeating the first).
    pub samples: usize,
    /// Sample spacing [m].
    pub dx: f64,
    /// Frequency step dn = 1 / (N dx) [cycles/m].
    pub dn: f64,
}

impl RoadSpec {
    /// Check the spec and give its grid: length and dx positive, dx at most
    /// half the band's shortest wavelength (Nyquist), the length at least
    /// the band's longest wavelength, and at most [`ROAD_SAMPLES`] samples.
    pub fn grid(&self) -> Result<Grid, RoadError> {
        let band = FrequencyBand::new(self.band.n_min, self.band.n_max)?;
        RoadPsd::new(self.psd.gd_n0, self.psd.w)?;
        if let Tracks::Two { track_width } = self.tracks {
            super::two_track::IsotropicCoherence::new(track_width, self.psd.w)?;
        }
        if !(self.length.is_finite() && self.length > 0.0) {
            return Err(RoadError::InvalidParameter {
                name: "length",
                value: self.length,
                allowed: "road length must be a positive distance in m".into(),
            });
        }
        let nyquist_dx = 0.5 * band.shortest_wavelength();
        if !(self.dx.is_finite() && self.dx > 0.0 && self.dx <= nyquist_dx) {
            return Err(RoadError::InvalidParameter {
                name: "dx",
                value: self.dx,
                allowed: format!(
                    "spacing must be positive and at most half the shortest wavelength, \
                     1 / (2 n_max) = {nyquist_dx:.4} m for n_max = {} cycles/m",
                    band.n_max
                ),
            });
        }
        if self.length < band.longest_wavelength() {
            return Err(RoadError::InvalidParameter {
                name: "length",
                value: self.length,
                allowed: format!(
                    "road must be at least as long as the band's longest wavelength, \
                     1 / n_min = {:.1} m for n_min = {} cycles/m (lengthen the road or raise n_min)",
                    band.longest_wavelength(),
                    band.n_min
                ),
            });
        }
        let samples = (self.length / self.dx).round();
        if samples > ROAD_SAMPLES as f64 {
            return Err(RoadError::InvalidParameter {
                name: "length",
                value: self.length,
                allowed: format!("length / dx = {samples} samples; at most {ROAD_SAMPLES} per track"),
            });
        }
        let samples = samples as usize;
        Ok(Grid { samples, dx: self.dx, dn: 1.0 / (samples as f64 * self.dx) })
    }
}

/// Generate the road `spec` describes, by `method`.
pub fn generate(spec: &RoadSpec, method: Method) -> Result<Profile, RoadError> {
    let grid = spec.grid()?;
    let lines = spectral_lines(spec, &grid);
    let evaluate = |coefficients: &[rustfft::num_complex::Complex64]| match method {
        Method::Cosines => evaluate_cosines(coefficients, lines.first_index, grid.samples),
        Method::Ifft => evaluate_ifft(coefficients, lines.first_index, grid.samples),
    };
    let periodic = |mut z: Vec<f64>| {
        z.push(z[0]);
        z
    };
    let z_left = periodic(evaluate(&lines.left));
    let z_right = lines.right.as_deref().map(|right| periodic(evaluate(right)));
    let x = (0..=grid.samples).map(|j| j as f64 * grid.dx).collect();
    Ok(Profile { x, z_left, z_right })
}

#[cfg(test)]
mod tests;
