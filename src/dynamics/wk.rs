//! ISO 2631-1:1997 frequency weighting Wk (vertical whole-body vibration,
//! seated), Annex A: band limiting (second-order Butterworth high pass at
//! f1 = 0.4 Hz and low pass at f2 = 100 Hz), acceleration-velocity
//! transition (f3 = f4 = 12.5 Hz, Q4 = 0.63) and upward step (f5 = 2.37 Hz,
//! Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91), gain 1. Parameters as tabulated in
//! ISO 8041 for Wk. With p = i 2 pi f:
//!
//!   H_h = 1 / (1 + sqrt(2) w1 / p + (w1 / p)^2)
//!   H_l = 1 / (1 + sqrt(2) p / w2 + (p / w2)^2)
//!   H_t = (1 + p / w3) / (1 + p / (Q4 w4) + (p / w4)^2)
//!   H_s = (1 + p / (Q5 w5) + (p / w5)^2) / (1 + p / (Q6 w6) + (p / w6)^2) (w5 / w6)^2

use std::f64::consts::PI;

use nalgebra::Complex;
use rustfft::FftPlanner;

const F1: f64 = 0.4;
const F2: f64 = 100.0;
const F3: f64 = 12.5;
const F4: f64 = 12.5;
const Q4: f64 = 0.63;
const F5: f64 = 2.37;
const Q5: f64 = 0.91;
const F6: f64 = 3.35;
const Q6: f64 = 0.91;

/// Complex Wk weighting at `frequency` [Hz] (zero at 0 Hz).
pub fn wk(frequency: f64) -> Complex<f64> {
    if frequency <= 0.0 {
        return Complex::new(0.0, 0.0);
    }
    let p = Complex::new(0.0, 2.0 * PI * frequency);
    let one = Complex::new(1.0, 0.0);
    let w = |f: f64| 2.0 * PI * f;
    let hh = one / (one + 2f64.sqrt() * w(F1) / p + (w(F1) / p).powi(2));
    let hl = one / (one + 2f64.sqrt() * p / w(F2) + (p / w(F2)).powi(2));
    let ht = (one + p / w(F3)) / (one + p / (Q4 * w(F4)) + (p / w(F4)).powi(2));
    let hs = (one + p / (Q5 * w(F5)) + (p / w(F5)).powi(2)) / (one + p / (Q6 * w(F6)) + (p / w(F6)).powi(2))
        * (w(F5) / w(F6)).powi(2);
    hh * hl * ht * hs
}

/// Wk-weighted RMS of an acceleration time series sampled every `dt` [s]
/// [m/s^2], by weighting its discrete spectrum (Parseval).
pub fn weighted_rms(signal: &[f64], dt: f64) -> f64 {
    let n = signal.len();
    if n == 0 {
        return 0.0;
    }
    let mean = signal.iter().sum::<f64>() / n as f64;
    let mut buffer: Vec<Complex<f64>> = signal.iter().map(|v| Complex::new(v - mean, 0.0)).collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buffer);
    let df = 1.0 / (n as f64 * dt);
    let power: f64 = buffer
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let f = if k <= n / 2 { k as f64 * df } else { (n - k) as f64 * df };
            c.norm_sqr() * wk(f).norm_sqr()
        })
        .sum();
    (power / (n as f64 * n as f64)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ISO 2631-1:1997 Table 3 gives Wk at the one-third-octave centres
    /// (factor x 1000, rounded to 3 figures): 0.5 Hz 418, 1 Hz 482, 2 Hz 531,
    /// 4 Hz 967, 5 Hz 1039, 8 Hz 1036, 16 Hz 768, 31.5 Hz 405, 63 Hz 186.
    /// Evaluated at the nominal band centres, as tabulated. Error budget:
    /// the table is rounded to 0.001 (half a unit, 0.0005) and computed from
    /// the filter parameters before their rounding to 2-3 figures in Annex
    /// A (f5 = 2.37, Q4 = 0.63, ...), worth up to a few 1e-4 more; one unit
    /// of the last place, 0.001 absolute, covers both (the largest
    /// difference is 0.0007 at 16 Hz) and catches any typo in a digit of
    /// the table.
    #[test]
    fn matches_the_standards_table() {
        for (f, table) in [
            (0.5, 0.418),
            (1.0, 0.482),
            (2.0, 0.531),
            (4.0, 0.967),
            (5.0, 1.039),
            (8.0, 1.036),
            (16.0, 0.768),
            (31.5, 0.405),
            (63.0, 0.186),
        ] {
            let got = wk(f).norm();
            assert!((got - table).abs() < 1e-3, "{f} Hz: {got} vs {table}");
        }
    }

    /// A pure sine of amplitude A at f has RMS A / sqrt(2); weighted, times |Wk(f)|.
    #[test]
    fn weighted_rms_of_a_sine() {
        let (dt, f, amplitude) = (1e-3, 4.0, 2.0);
        let n = 8000; // 32 whole periods: no leakage
        let signal: Vec<f64> = (0..n).map(|i| amplitude * (2.0 * PI * f * i as f64 * dt).sin()).collect();
        let expected = amplitude / 2f64.sqrt() * wk(f).norm();
        assert!((weighted_rms(&signal, dt) - expected).abs() < 1e-9 * expected);
    }
}
