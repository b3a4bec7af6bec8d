//! Direct evaluation of the sum of cosines, O(N M) for N samples and M lines.
//!
//! Each line `|c| cos(theta j + arg c)`, `theta = 2 pi i / N`, is advanced
//! sample to sample by the Chebyshev recurrence
//! `y_{j+1} = 2 cos(theta) y_j - y_{j-1}` (one multiply and one subtract),
//! eight lines at a time as independent dependency chains. The
//! recurrence is restarted from exact cosines every [`BLOCK`] samples, with
//! the phase `theta j` reduced exactly in integers (`i j mod N`), so rounding
//! cannot accumulate beyond one block: the error stays near
//! `BLOCK * eps / sin(theta)` of the amplitude. Blocks also keep the output
//! slice in cache while all lines are added to it.

use rustfft::num_complex::Complex64;

/// Samples between exact restarts of the recurrence.
const BLOCK: usize = 512;
/// Lines advanced together.
const LANES: usize = 8;

/// `z_j = Re sum_k c_k exp(2 pi i (first + k) j / N)`, j = 0..N, by direct summation.
pub fn evaluate_cosines(coefficients: &[Complex64], first: usize, samples: usize) -> Vec<f64> {
    // Room for the periodic closure's extra sample (as `evaluate_ifft`).
    let mut z = Vec::with_capacity(samples + 1);
    z.resize(samples, 0.0);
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
            advance_lanes(block, &mut current, &mut previous, &twice_cos);
        }
    }
    z
}

/// Add [`LANES`] recurrences to `block`, sample by sample. Written out lane by
/// lane (not as a loop over an array) so that even the test profile's
/// opt-level 1 keeps the state in registers and overlaps the independent
/// dependency chains; eight chains hide the multiply-subtract latency.
#[inline(always)]
fn advance_lanes(block: &mut [f64], current: &mut [f64; LANES], previous: &mut [f64; LANES], twice_cos: &[f64; LANES]) {
    let [mut c0, mut c1, mut c2, mut c3, mut c4, mut c5, mut c6, mut c7] = *current;
    let [mut p0, mut p1, mut p2, mut p3, mut p4, mut p5, mut p6, mut p7] = *previous;
    let [k0, k1, k2, k3, k4, k5, k6, k7] = *twice_cos;
    for out in block.iter_mut() {
        *out += ((c0 + c1) + (c2 + c3)) + ((c4 + c5) + (c6 + c7));
        let n = [
            k0 * c0 - p0,
            k1 * c1 - p1,
            k2 * c2 - p2,
            k3 * c3 - p3,
            k4 * c4 - p4,
            k5 * c5 - p5,
            k6 * c6 - p6,
            k7 * c7 - p7,
        ];
        (p0, p1, p2, p3, p4, p5, p6, p7) = (c0, c1, c2, c3, c4, c5, c6, c7);
        [c0, c1, c2, c3, c4, c5, c6, c7] = n;
    }
    *current = [c0, c1, c2, c3, c4, c5, c6, c7];
    *previous = [p0, p1, p2, p3, p4, p5, p6, p7];
}
