//! Coherence between the left and right wheel paths of an isotropic road.
//!
//! Model: the road surface is a homogeneous, isotropic two-dimensional
//! random field (Dodds & Robson, "The description of road surface
//! roughness", J. Sound Vib. 31(2), 1973; Kamash & Robson, "The application
//! of isotropy in road surface modelling", J. Sound Vib. 57(1), 1978). Its
//! 2-D spectrum S(kappa) depends only on the wavenumber magnitude, and any
//! straight track has the same 1-D PSD
//!
//! ```text
//! Gd(n1)     = integral S(sqrt(n1^2 + n2^2)) dn2
//! Glr(n1; b) = integral S(sqrt(n1^2 + n2^2)) cos(2 pi n2 b) dn2     (parallel tracks b apart)
//! ```
//!
//! For the ISO 8608 power law `Gd(n) ~ n^-w` the 2-D spectrum is
//! `S ~ kappa^-(w+1)`, and with `n2 = n1 t` and DLMF 10.32.11 the ratio
//! `rho = Glr / Gd` (real: an isotropic surface has no phase between the
//! tracks) is
//!
//! ```text
//! rho(n) = 2^(1-nu) / Gamma(nu) * z^nu K_nu(z),   z = 2 pi n b,  nu = w / 2
//! ```
//!
//! with `rho -> 1` as `n -> 0` (long waves lift both wheels together) and
//! `rho ~ z^(nu-1/2) e^-z` at high frequency (short waves are independent
//! across the car). Special cases: w = 1 gives `e^-z`, w = 2 gives
//! `z K_1(z)` (Kamash & Robson's result for the ISO exponent), w = 3 gives
//! `(1 + z) e^-z`. The magnitude-squared coherence is `gamma^2 = rho^2`.
//!
//! Measured roads are often less coherent than isotropic at mid
//! frequencies (Bogsjö 2007; Ammon & Bormann); the isotropic model is the
//! physically derived default and needs no parameter beyond the track width.

use super::RoadError;
use super::special::{bessel_k_scaled, gamma};

/// Isotropic-surface coherence of two wheel paths `track_width` apart.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct IsotropicCoherence {
    /// Distance between the wheel paths [m].
    pub track_width: f64,
    /// Waviness w of the road's PSD [-].
    pub w: f64,
}

impl IsotropicCoherence {
    /// A checked model: track width [m] > 0, waviness w [-] > 0.
    pub fn new(track_width: f64, w: f64) -> Result<IsotropicCoherence, RoadError> {
        if !(track_width.is_finite() && track_width > 0.0) {
            return Err(RoadError::InvalidParameter {
                name: "track_width",
                value: track_width,
                allowed: "track width must be a positive distance in m (e.g. 1.2 m)".into(),
            });
        }
        if !(w.is_finite() && w > 0.0) {
            return Err(RoadError::InvalidParameter {
                name: "w",
                value: w,
                allowed: "waviness w must be a positive number (ISO 8608 uses 2)".into(),
            });
        }
        Ok(IsotropicCoherence { track_width, w })
    }

    /// Cross-spectrum over auto-spectrum, rho = Glr / Gd, at spatial
    /// frequency `n` [cycles/m]; in [0, 1].
    pub fn correlation(&self, n: f64) -> f64 {
        let z = 2.0 * std::f64::consts::PI * n.abs() * self.track_width;
        if z == 0.0 {
            return 1.0;
        }
        if z > 700.0 {
            return 0.0;
        }
        let nu = self.w / 2.0;
        // z^nu K_nu(z) = exp(nu ln z - z) * (e^z K_nu(z)): no overflow for small or large z.
        let value = (1.0 - nu) * std::f64::consts::LN_2 - gamma(nu).ln() + nu * z.ln() - z;
        (value.exp() * bessel_k_scaled(nu, z)).clamp(0.0, 1.0)
    }

    /// Magnitude-squared coherence gamma^2 = rho^2 at `n` [cycles/m].
    pub fn gamma2(&self, n: f64) -> f64 {
        self.correlation(n).powi(2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_integer_exponents_match_closed_forms() {
        // Integral of cos(zt)/(1+t^2) = (pi/2) e^-z and of cos(zt)/(1+t^2)^2 = (pi/4)(1+z) e^-z
        // (Gradshteyn & Ryzhik 3.723.2 and 3.729): w = 1 and w = 3.
        let b = 1.2;
        let one = IsotropicCoherence::new(b, 1.0).unwrap();
        let three = IsotropicCoherence::new(b, 3.0).unwrap();
        for n in [0.001, 0.011, 0.1, 0.5, 1.0, 2.83] {
            let z = 2.0 * std::f64::consts::PI * n * b;
            assert!((one.correlation(n) - (-z).exp()).abs() < 1e-13, "w=1 n={n}");
            assert!((three.correlation(n) - (1.0 + z) * (-z).exp()).abs() < 1e-13, "w=3 n={n}");
        }
    }

    #[test]
    fn w_2_is_z_k1() {
        // z K_1(z) at z = 1 and z = 2 (A&S Table 9.8).
        let b = 1.0;
        let model = IsotropicCoherence::new(b, 2.0).unwrap();
        let n_of = |z: f64| z / (2.0 * std::f64::consts::PI * b);
        assert!((model.correlation(n_of(1.0)) - 0.601_907_230_197_234_6).abs() < 1e-12);
        assert!((model.correlation(n_of(2.0)) - 2.0 * 0.139_865_881_816_522_4).abs() < 1e-12);
    }

    /// Direct numerical evaluation of the isotropic definition for a
    /// non-special exponent: rho = int cos(z t) (1+t^2)^-(w+1)/2 dt / int (1+t^2)^-(w+1)/2 dt.
    #[test]
    fn general_w_matches_the_defining_integral() {
        for w in [1.8, 2.4] {
            let model = IsotropicCoherence::new(1.0, w).unwrap();
            for z in [0.2, 1.0, 3.0] {
                let integrand = |t: f64| (1.0 + t * t).powf(-(w + 1.0) / 2.0);
                // Simpson to T = 3000 with step 0.002; the truncated tail is below
                // T^-w / w ~ 1e-7 of the denominator's size, and oscillates for the numerator.
                let (t_end, steps) = (3000.0, 1_500_000usize);
                let h = t_end / steps as f64;
                let (mut num, mut den) = (0.0, 0.0);
                for i in 0..=steps {
                    let t = i as f64 * h;
                    let weight = if i == 0 || i == steps {
                        1.0
                    } else if i % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    num += weight * integrand(t) * (z * t).cos();
                    den += weight * integrand(t);
                }
                let tail = t_end.powf(-w) / w; // analytic tail of the denominator
                let rho = num / (den * h / 3.0 + tail) * h / 3.0;
                let n = z / (2.0 * std::f64::consts::PI);
                // The numerator's truncated tail is bounded by T^-(w+1)/z ~ 1e-7.
                assert!((model.correlation(n) - rho).abs() < 1e-6, "w={w} z={z}: {} vs {rho}", model.correlation(n));
            }
        }
    }

    #[test]
    fn coherence_fades_with_frequency_and_track_width() {
        let narrow = IsotropicCoherence::new(1.0, 2.0).unwrap();
        let wide = IsotropicCoherence::new(1.6, 2.0).unwrap();
        assert_eq!(narrow.gamma2(0.0), 1.0);
        let mut previous = 1.0;
        for i in 1..200 {
            let n = i as f64 * 0.015;
            let g = narrow.gamma2(n);
            assert!(g < previous, "not decreasing at n={n}");
            assert!(wide.gamma2(n) < g);
            previous = g;
        }
        assert!(narrow.gamma2(0.011) > 0.98);
        assert!(narrow.gamma2(2.83) < 1e-10);
    }

    #[test]
    fn rejects_bad_track_width() {
        assert!(matches!(
            IsotropicCoherence::new(0.0, 2.0),
            Err(RoadError::InvalidParameter { name: "track_width", .. })
        ));
        assert!(IsotropicCoherence::new(1.2, -1.0).is_err());
    }
}
