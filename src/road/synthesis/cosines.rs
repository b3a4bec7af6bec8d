//! Direct evaluation of the sum of cosines, O(N M) for N samples and M lines.
//!
//! Each line `|c| cos(theta j + arg c)`, `theta = 2 pi i / N`, is advanced
//! sample to sample by the Chebyshev recurrence
//! `y_{j+1} = 2 cos(theta) y_j - y_{j-1}` (one multiply and one subtract),
//! four lines at a time so the compiler can keep them in SIMD lanes. The
//! recurrence is restarted from exact cosines every [`BLOCK`] samples, with
//! the phase `theta j` reduced exactly in integers (`i j mod N`), so rounding
//! cannot accumulate beyond one block: the error stays near
//! `BLOCK * eps / sin(theta)` of the amplitude. Blocks also keep the output
//! slice in cache while all lines are added to it.

use rustfft::num_complex::Complex64;

/// Samples between exact restarts of the recurrence.
const BLOCK: usize = 512;
/// Lines advanced together.
const LANES: usize = 4;

/// `z_j = Re sum_k c_k exp(2 pi i (first + k) j / N)`, j = 0..N, by direct summation.
pub fn evaluate_cosines(coefficients: &[Complex64], first: usize, samples: usize) -> Vec<f64> {
    let mut z = vec![0.0; samples];
    let two_pi_over_n = 2.0 * std::f64::consts::PI / samples as f64;
    // Exact phase of line index i at sample j: 2 pi ((i j) mod N) / N + arg c.
    let cosine_at = |i: usize, c: Complex64, j: usize| {
        let reduced = ((i as u128 * j as u128) % samples as u128) as f64;
        c.norm() * (two_pi_over_n * reduced + c.arg()).cos()
    };
    for start in (0..samples).step_by(BLOCK) {
        let block = &mut z[start..(start + BLOCK).min(samples)];
        for (group_index, group) in coefficients.chunks(LANES).enumerate() {
            let mut current = [0.0; LANES];
            let mut previous = [0.0; LANES];
            let mut twice_cos = [0.0; LANES];
            for (lane, &c) in group.iter().enumerate() {
                let i = first + group_index * LANES + lane;
                current[lane] = cosine_at(i, c, start);
                // Sample start - 1 (mod N, the sum is periodic).
                previous[lane] = cosine_at(i, c, start + samples - 1);
                twice_cos[lane] = 2.0 * (two_pi_over_n * i as f64).cos();
            }
            for out in block.iter_mut() {
                let mut sum = 0.0;
                for lane in 0..LANES {
                    sum += current[lane];
                    let next = twice_cos[lane] * current[lane] - previous[lane];
                    previous[lane] = current[lane];
                    current[lane] = next;
                }
                *out += sum;
            }
        }
    }
    z
}
