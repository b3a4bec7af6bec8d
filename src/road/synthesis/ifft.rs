//! Inverse-FFT evaluation of a sum of cosines on its DFT grid, O(N log N):
//! place `c_i` in bin i and take the real part of the unnormalised inverse
//! DFT, `z_j = Re sum_k X_k exp(+2 pi i k j / N)` (rustfft's inverse).

use rustfft::FftPlanner;
use rustfft::num_complex::Complex64;

/// `z_j = Re sum_k c_k exp(2 pi i (first + k) j / N)`, j = 0..N, by inverse FFT.
///
/// The result has room for one more sample (the periodic closure of a
/// profile) and the complex buffer is freed before it returns: the peak is
/// the transform's 16 bytes a sample plus the result's 8, not twice that
/// (collecting in place would have kept the 16-byte allocation).
pub fn evaluate_ifft(coefficients: &[Complex64], first: usize, samples: usize) -> Vec<f64> {
    let mut buffer = vec![Complex64::new(0.0, 0.0); samples];
    buffer[first..first + coefficients.len()].copy_from_slice(coefficients);
    FftPlanner::new().plan_fft_inverse(samples).process(&mut buffer);
    let mut z = Vec::with_capacity(samples + 1);
    z.extend(buffer.iter().map(|c| c.re));
    z
}
