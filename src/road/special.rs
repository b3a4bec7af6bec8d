//! Special functions the coherence model needs: the gamma function and the
//! modified Bessel function of the second kind K_nu of real order.
//!
//! - `gamma`: Lanczos approximation (g = 7, 9 coefficients; Press et al.,
//!   *Numerical Recipes*, 3rd ed., §6.1), relative error below 1e-14 for
//!   positive arguments, with the reflection formula below 1/2.
//! - `bessel_k_scaled(nu, z) = e^z K_nu(z)` from the integral representation
//!   (Abramowitz & Stegun 9.6.24, DLMF 10.32.9)
//!   `K_nu(z) = integral_0^inf exp(-z cosh t) cosh(nu t) dt`, z > 0,
//!   by the trapezoid rule, which converges geometrically for this analytic,
//!   doubly-exponentially decaying integrand (Trefethen & Weideman, SIAM
//!   Review 56, 2014).

use std::f64::consts::PI;

const LANCZOS_G: f64 = 7.0;
const LANCZOS: [f64; 9] = [
    0.999_999_999_999_809_9,
    676.520_368_121_885_1,
    -1_259.139_216_722_402_8,
    771.323_428_777_653_1,
    -176.615_029_162_140_6,
    12.507_343_278_686_905,
    -0.138_571_095_265_720_12,
    9.984_369_578_019_572e-6,
    1.505_632_735_149_311_6e-7,
];

/// The gamma function Gamma(x) for real x not a non-positive integer.
pub fn gamma(x: f64) -> f64 {
    if x < 0.5 {
        return PI / ((PI * x).sin() * gamma(1.0 - x));
    }
    let x = x - 1.0;
    let mut a = LANCZOS[0];
    let t = x + LANCZOS_G + 0.5;
    for (i, c) in LANCZOS.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    (2.0 * PI).sqrt() * t.powf(x + 0.5) * (-t).exp() * a
}

/// `e^z K_nu(z)` for order `nu` >= 0 and argument `z` > 0.
pub fn bessel_k_scaled(nu: f64, z: f64) -> f64 {
    // Integrand e^z exp(-z cosh t) cosh(nu t) = exp(-z (cosh t - 1)) cosh(nu t): it
    // rises at most like e^(nu t) then falls doubly exponentially. The trapezoid error
    // is about exp(-2 pi (pi/2) / h) times the integrand's size in the strip
    // |Im t| < pi/2, which is at most e^z larger than on the axis: h = 0.1 gives
    // e^(z - 98.7), below rounding for z < 40; h = 0.02 (e^(z - 493)) beyond.
    let h = if z < 40.0 { 0.1 } else { 0.02 };
    let term = |t: f64| (-z * (t.cosh() - 1.0) + nu * t).exp() * 0.5 * (1.0 + (-2.0 * nu * t).exp());
    let mut sum = 0.5 * term(0.0);
    let mut k = 1;
    loop {
        let t = k as f64 * h;
        let value = term(t);
        sum += value;
        // Past the peak (where z sinh t > nu) and negligible: stop.
        if z * t.sinh() > nu && value < 1e-18 * sum {
            break;
        }
        k += 1;
    }
    sum * h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gamma_matches_factorials_and_half_integers() {
        for (n, factorial) in [(1, 1.0), (2, 1.0), (3, 2.0), (5, 24.0), (11, 3_628_800.0)] {
            assert!((gamma(n as f64) / factorial - 1.0).abs() < 1e-13, "Gamma({n})");
        }
        // Gamma(1/2) = sqrt(pi), Gamma(3/2) = sqrt(pi)/2, Gamma(0.1) via reflection.
        assert!((gamma(0.5) / PI.sqrt() - 1.0).abs() < 1e-13);
        assert!((gamma(1.5) / (PI.sqrt() / 2.0) - 1.0).abs() < 1e-13);
        // Gamma(0.1) Gamma(0.9) = pi / sin(0.1 pi), and Gamma(1.1) = 0.1 Gamma(0.1).
        assert!((gamma(0.1) * gamma(0.9) * (0.1 * PI).sin() / PI - 1.0).abs() < 1e-13);
        assert!((gamma(1.1) / (0.1 * gamma(0.1)) - 1.0).abs() < 1e-13);
    }

    #[test]
    fn bessel_k_half_orders_match_closed_forms() {
        // K_1/2(z) = sqrt(pi/(2z)) e^-z, K_3/2(z) = sqrt(pi/(2z)) e^-z (1 + 1/z) (DLMF 10.39.2).
        for z in [1e-3, 0.01, 0.3, 1.0, 4.0, 25.0, 120.0] {
            let base = (PI / (2.0 * z)).sqrt();
            let k_half = bessel_k_scaled(0.5, z);
            let k_three_halves = bessel_k_scaled(1.5, z);
            assert!((k_half / base - 1.0).abs() < 1e-12, "K_1/2({z}) = {k_half}");
            assert!((k_three_halves / (base * (1.0 + 1.0 / z)) - 1.0).abs() < 1e-12, "K_3/2({z})");
        }
    }

    #[test]
    fn bessel_k_integer_orders_match_tables() {
        // Abramowitz & Stegun Table 9.8 (values of K_0, K_1 at x = 1, 2).
        let k = |nu: f64, z: f64| bessel_k_scaled(nu, z) * (-z).exp();
        assert!((k(0.0, 1.0) / 0.421_024_438_240_708_3 - 1.0).abs() < 1e-12);
        assert!((k(1.0, 1.0) / 0.601_907_230_197_234_6 - 1.0).abs() < 1e-12);
        assert!((k(1.0, 2.0) / 0.139_865_881_816_522_4 - 1.0).abs() < 1e-12);
        // Recurrence K_(nu+1) = K_(nu-1) + (2 nu / z) K_nu (DLMF 10.29.1), at a
        // non-integer order.
        let (nu, z) = (0.9, 0.7);
        let lhs = k(nu + 1.0, z);
        let rhs = k(nu - 1.0, z) + 2.0 * nu / z * k(nu, z);
        assert!((lhs / rhs - 1.0).abs() < 1e-12);
    }
}
