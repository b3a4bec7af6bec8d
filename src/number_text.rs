//! Numbers as text into reused buffers, byte for byte what the standard library
//! prints, for the streaming CSV writers (`tyre --inputs`, `road`,
//! `simulate --time-series`); and [`has_non_finite_word`], the text that
//! reads as a number that is not finite (the output guard refuses it, the
//! setup loader refuses it in free text).
//!
//! - [`push_shortest`] is `format!("{}", v)`: the shortest digits that read
//!   back to the same `f64`, laid out without an exponent. The digits come
//!   from Żmij (Zverovich 2025, a Schubfach variant; the `zmij` crate,
//!   about 27 ns a full-precision number here against Ryu's 48), laid out
//!   as the standard library lays them out. Żmij, like Ryu, and the
//!   standard library all return the shortest digit string in the
//!   rounding interval that is closest to the exact value; they differ only
//!   when two such strings are equally close (a tie: Żmij takes the even
//!   one, the standard library the upper one, e.g. -708048913722066.25
//!   prints ...066.3 with `{}`, ...066.2 with Żmij). A tie needs the exact
//!   binary value to end in a 5 one decimal past the shortest digits, so
//!   its exact decimal expansion has at most 18 significant digits; values
//!   that short (see `tie_possible`) go through the standard library, as
//!   do zeros and non-finite values.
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
/// no exponent, `NaN`, `inf`, `-inf`, and `-0` for negative zero.
pub fn push_shortest(out: &mut Vec<u8>, v: f64) {
    if v == 0.0 || !v.is_finite() || tie_possible(v) {
        let _ = write!(out, "{v}");
        return;
    }
    let mut buffer = zmij::Buffer::new();
    let text = buffer.format_finite(v).as_bytes();
    // Żmij writes 1e-5 <= |v| < 1e16 without an exponent, as the standard
    // library does, but an integer with a trailing `.0` (no other shortest
    // form ends in a zero). Both are decided from the value, not by reading
    // back the text just written: that read waited on Żmij's stores and was
    // a quarter of the time of a number. The test below pins the bounds
    // (powers of ten and their neighbours) and the debug checks the layout.
    if (1e-5..1e16).contains(&v.abs()) {
        // |v| < 1e16 < 2^63: the cast truncates exactly (`trunc` is a libm
        // call on baseline x86-64, a conversion pair is two instructions).
        let integer = (v as i64) as f64 == v;
        debug_assert!(!text.contains(&b'e') && text.ends_with(b".0") == integer, "{v:e}");
        out.extend_from_slice(if integer { &text[..text.len() - 2] } else { text });
        return;
    }
    lay_out_shortest(out, text);
}

/// Lay out Żmij's text of a finite, non-zero number (`-1.25e-7`, `1234.5`,
/// `1e+16`) as the standard library's `{}` does: the digits d1..dn of
/// 0.d1..dn 10^p as `0.00d1..dn` when p <= 0, with the point inside when
/// 0 < p < n, and followed by p - n zeros otherwise.
fn lay_out_shortest(out: &mut Vec<u8>, text: &[u8]) {
    let (negative, text) = match text.split_first() {
        Some((b'-', rest)) => (true, rest),
        _ => (false, text),
    };
    let (mantissa, exponent) = match text.iter().position(|&b| b == b'e') {
        Some(e) => (&text[..e], parse_exponent(&text[e + 1..])),
        None => (text, 0),
    };
    // Digits without the point and leading/trailing zeros; p counts the
    // digits before the point (less the leading zeros) plus the exponent.
    let mut digits = [0u8; 24];
    let mut count = 0;
    let mut point = exponent;
    let mut before_point = true;
    for &b in mantissa {
        match b {
            b'.' => before_point = false,
            b'0' if count == 0 => {
                if !before_point {
                    point -= 1;
                }
            }
            _ => {
                digits[count] = b;
                count += 1;
                if before_point {
                    point += 1;
                }
            }
        }
    }
    while count > 0 && digits[count - 1] == b'0' {
        count -= 1;
    }
    let digits = &digits[..count];
    if negative {
        out.push(b'-');
    }
    let n = digits.len() as i32;
    if point <= 0 {
        out.extend_from_slice(b"0.");
        out.extend(std::iter::repeat_n(b'0', (-point) as usize));
        out.extend_from_slice(digits);
    } else if point < n {
        out.extend_from_slice(&digits[..point as usize]);
        out.push(b'.');
        out.extend_from_slice(&digits[point as usize..]);
    } else {
        out.extend_from_slice(digits);
        out.extend(std::iter::repeat_n(b'0', (point - n) as usize));
    }
}

fn parse_exponent(text: &[u8]) -> i32 {
    let (sign, digits) = match text.split_first() {
        Some((b'-', rest)) => (-1, rest),
        Some((b'+', rest)) => (1, rest),
        _ => (1, text),
    };
    sign * digits.iter().fold(0i32, |e, &d| e * 10 + i32::from(d - b'0'))
}

/// Whether two shortest digit strings of the finite, non-zero `v` could be
/// equally close to it: only if the exact value of `v` has at most 18
/// significant decimal digits, or is an integer of 2^53 or more (a shorter
/// integer can then sit half an ulp away). With `v = m 2^e`, `m` odd: for
/// `e < 0`, `v = m 5^-e / 10^-e` has exactly the digits of `m 5^-e`; for
/// `e >= 0`, `v` is an integer, and below 2^53 an integer is its own
/// shortest form (the rounding interval is at most 1 wide around it).
fn tie_possible(v: f64) -> bool {
    let bits = v.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    let fraction = bits & ((1u64 << 52) - 1);
    let (m, e) = if biased == 0 { (fraction, -1074) } else { (fraction | (1u64 << 52), biased - 1075) };
    let zeros = m.trailing_zeros();
    let (m, e) = (m >> zeros, e + zeros as i32);
    if e >= 0 {
        return e + (64 - m.leading_zeros() as i32) > 53;
    }
    // 5^27 > 10^18: with more halvings the digits are already too many.
    -e <= 27 && u128::from(m) * 5u128.pow((-e) as u32) < 1_000_000_000_000_000_000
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
            // Digits in 64 bits where they fit (division by 10 is then a
            // multiplication; 128-bit division is a library call).
            let (mut high, mut low) = match u64::try_from(scaled) {
                Ok(low) => (0, low),
                Err(_) => (scaled / 10u128.pow(19), (scaled % 10u128.pow(19)) as u64),
            };
            while high > 0 {
                // The low 19 digits, zeros included, then the high part.
                for _ in 0..19 {
                    digits[count] = b'0' + (low % 10) as u8;
                    low /= 10;
                    count += 1;
                }
                low = (high % 10u128.pow(19)) as u64;
                high /= 10u128.pow(19);
            }
            while low > 0 || count <= decimals {
                digits[count] = b'0' + (low % 10) as u8;
                low /= 10;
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

/// True when `line` holds `nan`, `inf` or `infinity` (any case) as a word:
/// delimited by anything but letters, digits and `_` (so `info` and
/// `infinite` are words of their own, not matches), outside double quotes
/// and backticks (quoted text is text: a refusal quoting what the user
/// typed, `"nan" is not a number`, or a name in a JSON string).
///
/// One pass, no allocation; every one of the three words holds an `n`, so
/// a line without one (most numeric lines) is passed on a vectorised scan.
pub fn has_non_finite_word(line: &[u8]) -> bool {
    if memchr::memchr2(b'n', b'N', line).is_none() {
        return false;
    }
    let is_word_byte = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
    let non_finite = |w: &[u8]| {
        w.eq_ignore_ascii_case(b"nan") || w.eq_ignore_ascii_case(b"inf") || w.eq_ignore_ascii_case(b"infinity")
    };
    let mut quote: Option<u8> = None;
    let mut word_start: Option<usize> = None;
    for (i, &b) in line.iter().enumerate() {
        if let Some(q) = quote {
            if b == q {
                quote = None;
            }
            continue;
        }
        if is_word_byte(b) {
            word_start.get_or_insert(i);
            continue;
        }
        if let Some(s) = word_start.take()
            && non_finite(&line[s..i])
        {
            return true;
        }
        if b == b'"' || b == b'`' {
            quote = Some(b);
        }
    }
    word_start.is_some_and(|s| non_finite(&line[s..]))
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

    fn shortest(v: f64) -> String {
        let mut out = Vec::new();
        push_shortest(&mut out, v);
        String::from_utf8(out).unwrap()
    }

    /// Shortest digits against the standard library's `{}`: special values,
    /// exact ties (k/2^j and large integers, where Żmij alone would differ),
    /// powers of ten and their neighbours, random bit patterns and random
    /// values of the sizes the CSV writers print.
    #[test]
    fn shortest_is_the_standard_display_format() {
        let check = |v: f64| assert_eq!(shortest(v), format!("{v}"), "{v:e} ({:#x})", v.to_bits());
        specials().into_iter().for_each(check);
        check(-708048913722066.2);
        for k in -2000..2000 {
            for j in 0..60 {
                check(k as f64 / 2f64.powi(j));
                check(k as f64 * 2f64.powi(j + 40));
            }
        }
        for p in -320..=308 {
            let v: f64 = format!("1e{p}").parse().unwrap();
            for w in [v, f64::from_bits(v.to_bits() + 1), f64::from_bits(v.to_bits() - 1), -v] {
                check(w);
            }
        }
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(12);
        for _ in 0..300_000 {
            check(f64::from_bits(rng.random::<u64>()));
            check(rng.random_range(-1e4..1e4) * 10f64.powi(rng.random_range(-12..8)));
        }
    }

    /// The tie filter lets through only values whose shortest form is unique:
    /// a typical measured number has a long exact expansion.
    #[test]
    fn ties_are_rare_and_found() {
        assert!(tie_possible(0.5) && tie_possible(-708048913722066.2) && tie_possible(2f64.powi(60)));
        assert!(!tie_possible(0.1) && !tie_possible(1234.5678) && !tie_possible(9007199254740991.0));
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
