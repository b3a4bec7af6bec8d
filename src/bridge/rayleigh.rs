//! Rayleigh damping C = alpha M + beta K (thesis eqs. 2.84–2.89).
//!
//! A mode of circular frequency omega then has the damping ratio
//! zeta(omega) = (alpha / omega + beta omega) / 2 (eq. 2.87). Matching the
//! ratios zeta_1, zeta_2 at two frequencies f_1 < f_2 (eq. 2.88) gives
//! (eq. 2.89, with omega = 2 pi f):
//!
//! ```text
//! alpha = 4 pi f1 f2 (zeta1 f2 - zeta2 f1) / (f2^2 - f1^2)
//! beta  = (zeta2 f2 - zeta1 f1) / (pi (f2^2 - f1^2))
//! ```

use nalgebra::DMatrix;

use super::BridgeError;

/// Rayleigh coefficients.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Rayleigh {
    /// Mass-proportional coefficient alpha [1/s].
    pub alpha: f64,
    /// Stiffness-proportional coefficient beta [s].
    pub beta: f64,
}

impl Rayleigh {
    /// Coefficients giving damping ratio `zeta1` [-] at `f1` [Hz] and `zeta2` [-] at `f2` [Hz] (eq. 2.89).
    pub fn from_two_modes(f1: f64, zeta1: f64, f2: f64, zeta2: f64) -> Result<Rayleigh, BridgeError> {
        if !(f1.is_finite() && f2.is_finite() && f1 > 0.0 && f2 > f1) {
            return Err(BridgeError::InvalidParameter {
                name: "bridge.damping_modes",
                value: f2,
                allowed: format!("two distinct positive frequencies, the second above the first ({f1} Hz)"),
            });
        }
        for zeta in [zeta1, zeta2] {
            if !(zeta.is_finite() && (0.0..1.0).contains(&zeta)) {
                return Err(BridgeError::InvalidParameter {
                    name: "bridge.damping_ratio",
                    value: zeta,
                    allowed: "a damping ratio from 0 to below 1".into(),
                });
            }
        }
        let d = f2 * f2 - f1 * f1;
        Ok(Rayleigh {
            alpha: 4.0 * std::f64::consts::PI * f1 * f2 * (zeta1 * f2 - zeta2 * f1) / d,
            beta: (zeta2 * f2 - zeta1 * f1) / (std::f64::consts::PI * d),
        })
    }

    /// Damping ratio at frequency `f` [Hz] (eq. 2.87) [-].
    pub fn damping_ratio(&self, f: f64) -> f64 {
        let omega = 2.0 * std::f64::consts::PI * f;
        0.5 * (self.alpha / omega + self.beta * omega)
    }

    /// C = alpha M + beta K (eq. 2.84).
    pub fn matrix(&self, mass: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> DMatrix<f64> {
        mass * self.alpha + stiffness * self.beta
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Eq. 2.89 solves eq. 2.88: the ratios come back at both frequencies,
    /// and between them Rayleigh damping is below the matched value (its
    /// zeta(omega) is convex with a minimum between the two).
    #[test]
    fn matches_the_ratios_at_both_modes() {
        let r = Rayleigh::from_two_modes(3.9, 0.02, 35.1, 0.03).unwrap();
        assert!((r.damping_ratio(3.9) - 0.02).abs() < 1e-14);
        assert!((r.damping_ratio(35.1) - 0.03).abs() < 1e-14);
        let equal = Rayleigh::from_two_modes(4.0, 0.02, 16.0, 0.02).unwrap();
        assert!(equal.damping_ratio(8.0) < 0.02 && equal.damping_ratio(40.0) > 0.02);
        assert!(Rayleigh::from_two_modes(4.0, 0.02, 4.0, 0.02).is_err());
        assert!(Rayleigh::from_two_modes(4.0, -0.1, 8.0, 0.02).is_err());
    }
}
