//! Inverse-FFT evaluation of a sum of cosines on its DFT grid, O(N log N):
//! place `c_i` in bin i and take the real part of the unnormalised inverse
//! DFT, `z_j = Re sum_k X_k exp(+2 pi i k j / N)` (rustfft's inverse).

use rustfft::FftPlanner;
use rustfft::num_complex::Complex64;

/// `z_j = Re sum_k c_k exp(2 pi i (first + k) j / N)`, j = 0..N, by inverse FFT.
pub fn evaluate_ifft(coefficients: &[Complex64], first: usize, samples: usize) -> Vec<f64> {
    let mut buffer = vec![Complex64::new(0.0, 0.0); samples];
    buffer[first..first + coefficients.len()].copy_from_slice(coefficients);
    FftPlanner::new().plan_fft_inverse(samples).process(&mut buffer);
    buffer.into_iter().map(|c| c.re).collect()
}
