//! Numbers as text into reused buffers, byte for byte what the standard library
//! prints, for the streaming CSV writers (`tyre --inputs`, `road`,
//! `simulate --time-series`).
//!
//! - [`push_shortest`] is `format!("{}", v)`: the shortest digits that read
//!   back to the same `f64`, laid out without an exponent, written by the
//!   standard library into the caller's buffer.
//! - [`push_fixed`] is `format!("{:.d$}", v)`: the exact binary value
//!   rounded to `d` decimals, ties to even (as the standard library's exact
//!   mode does). A finite `v = m 2^e` with `m < 2^53` is scaled exactly in
//!   128-bit integers, `m 10^d 2^e`, and rounded once; values outside that
//!   range (`|v| >= 2^64` or a shift beyond 127 bits) go through `format!`.
//!
//! Both append to a caller's buffer, so a writer reuses one buffer for a
//! whole file and allocates nothing per number.

use std::io::Write;

/// Append `v` as `format!("{}", v)` prints it: shortest round-trip digits,
/// no exponent, `NaN`, `inf`, `-inf`, and `-0` for negative zero. This is
/// the standard library's own formatter writing into the reused buffer (no
/// `String` per number): the `ryu` crate was tried and picks a different
/// one of two equally short digit strings in rare cases
/// (-708048913722066.2 against std's ...066.3), which would change the
/// printed bytes.
pub fn push_shortest(out: &mut Vec<u8>, v: f64) {
    let _ = write!(out, "{v}");
}

/// Append `v` as `format!("{:.decimals$}", v)` prints it (`decimals` <= 18).
pub fn push_fixed(out: &mut Vec<u8>, v: f64, decimals: usize) {
    match fixed_integer(v, decimals) {
        Some((negative, scaled)) => {
            if negative {
                out.push(b'-');
            }
            let mut digits = [0u8; 40];
            let mut count = 0;
            let mut rest = scaled;
            while rest > 0 || count <= decimals {
                digits[count] = b'0' + (rest % 10) as u8;
                rest /= 10;
                count += 1;
            }
            // digits holds the number backwards, with at least decimals + 1 digits.
            for &d in digits[decimals..count].iter().rev() {
                out.push(d);
            }
            if decimals > 0 {
                out.push(b'.');
                for &d in digits[..decimals].iter().rev() {
                    out.push(d);
                }
            }
        }
        None => {
            // Outside the exact integer range (or not finite): the standard library.
            let _ = write!(out, "{v:.decimals$}");
        }
    }
}

/// `round_half_even(|v| 10^decimals)` as an integer, with the sign of `v`;
/// `None` where the 128-bit scaling cannot be exact.
fn fixed_integer(v: f64, decimals: usize) -> Option<(bool, u128)> {
    if !v.is_finite() || decimals > 18 {
        return None;
    }
    let bits = v.to_bits();
    let negative = bits >> 63 == 1;
    let biased = ((bits >> 52) & 0x7ff) as i32;
    let fraction = bits & ((1u64 << 52) - 1);
    // v = m 2^e exactly.
    let (m, e) = if biased == 0 { (fraction, -1074) } else { (fraction | (1u64 << 52), biased - 1075) };
    let scale = 10u128.pow(decimals as u32);
    let product = u128::from(m) * scale; // < 2^53 10^18 < 2^113
    if e >= 0 {
        if e > 10 {
            return None;
        }
        return product.checked_mul(1u128 << e).map(|p| (negative, p));
    }
    let shift = (-e) as u32;
    if shift > 127 {
        // |v| 10^d < 2^113 2^-128 < 1/2: rounds to zero, as the standard library prints it.
        return Some((negative, 0));
    }
    let quotient = product >> shift;
    let remainder = product - (quotient << shift);
    let half = 1u128 << (shift - 1);
    let rounded = if remainder > half || (remainder == half && quotient & 1 == 1) { quotient + 1 } else { quotient };
    Some((negative, rounded))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    fn fixed(v: f64, d: usize) -> String {
        let mut out = Vec::new();
        push_fixed(&mut out, v, d);
        String::from_utf8(out).unwrap()
    }

    fn specials() -> Vec<f64> {
        vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.1,
            0.5,
            1.5,
            2.5,
            0.125,
            0.375,
            1e-7,
            1e-300,
            5e-324,
            f64::MIN_POSITIVE,
            f64::MAX,
            f64::MIN,
            1e15,
            1e16,
            1e17,
            1e21,
            1e22,
            123456789012345680.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            2f64.powi(53),
            2f64.powi(64),
            2f64.powi(70),
            0.000123,
            9.999999999999999e-5,
        ]
    }

    /// Fixed decimals against the standard library, ties included (k/2^j are
    /// exact binary ties at their last decimal).
    #[test]
    fn fixed_is_the_standard_precision_format() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        for d in [0, 1, 2, 3, 6, 9, 12, 18] {
            for v in specials() {
                assert_eq!(fixed(v, d), format!("{v:.d$}"), "{v:e} .{d}");
            }
            for k in -200..200 {
                for j in 0..12 {
                    let v = k as f64 / 2f64.powi(j);
                    assert_eq!(fixed(v, d), format!("{v:.d$}"), "{v:e} .{d}");
                }
            }
        }
        for _ in 0..200_000 {
            let d = rng.random_range(0..=12usize);
            let v = f64::from_bits(rng.random::<u64>());
            assert_eq!(fixed(v, d), format!("{v:.d$}"), "{v:e} .{d}");
            let w: f64 = rng.random_range(-1e4..1e4) * 10f64.powi(rng.random_range(-10..4));
            assert_eq!(fixed(w, d), format!("{w:.d$}"), "{w:e} .{d}");
        }
    }
}
