//! Single-degree-of-freedom relations used throughout the ride
//! calculations (thesis eqs. 3.4-3.6, 3.15).

use std::f64::consts::PI;

/// Two springs in series, 1/k = 1/k_a + 1/k_b (eq. 3.4) [N/m].
pub fn series(k_a: f64, k_b: f64) -> f64 {
    k_a * k_b / (k_a + k_b)
}

/// The spring that in series with `k_b` gives `k_total` (inverse of eq.
/// 3.4, corrected eq. 3.29): k_a = k_total k_b / (k_b - k_total) [N/m];
/// `None` when k_total >= k_b (no positive spring does it).
pub fn series_inverse(k_total: f64, k_b: f64) -> Option<f64> {
    (k_total < k_b && k_total > 0.0).then(|| k_total * k_b / (k_b - k_total))
}

/// Undamped natural frequency f = sqrt(k / m) / (2 pi) (eq. 3.5) [Hz].
pub fn natural_frequency(stiffness: f64, mass: f64) -> f64 {
    (stiffness / mass).sqrt() / (2.0 * PI)
}

/// Stiffness that gives frequency `f` [Hz] on mass `m` [kg] (eq. 3.28) [N/m].
pub fn stiffness_for_frequency(frequency: f64, mass: f64) -> f64 {
    (2.0 * PI * frequency).powi(2) * mass
}

/// Critical damping c_crit = 2 sqrt(k m) (eq. 3.15) [N s/m].
pub fn critical_damping(stiffness: f64, mass: f64) -> f64 {
    2.0 * (stiffness * mass).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn textbook_values() {
        // 40 N/mm in series with 100 N/mm: 4000/140 N/mm = 28.5714 N/mm.
        assert!((series(40e3, 100e3) - 28_571.428_571_428_57).abs() < 1e-6);
        assert!((series_inverse(28_571.428_571_428_57, 100e3).unwrap() - 40e3).abs() < 1e-6);
        assert!(series_inverse(100e3, 100e3).is_none());
        // 1 kg on 4 pi^2 N/m rings at 1 Hz; c_crit = 2 sqrt(4 pi^2) = 4 pi (eq. 3.16: 4 pi f m).
        let k = 4.0 * PI * PI;
        assert!((natural_frequency(k, 1.0) - 1.0).abs() < 1e-12);
        assert!((critical_damping(k, 1.0) - 4.0 * PI).abs() < 1e-12);
        assert!((stiffness_for_frequency(1.0, 1.0) - k).abs() < 1e-12);
    }
}
