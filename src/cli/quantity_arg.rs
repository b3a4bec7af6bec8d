//! One parser for the quantities and ranges of every subcommand's flags.
//!
//! A flag's quantity needs its unit (`--speed 60km/h`); a bare number is
//! refused with the value in the unit it was probably meant in (the flag's
//! [`Hint`]: its preferred units and plausible range) and the accepted
//! units. Ratios and fractions stay bare, and so does a flag whose name
//! states its unit (`--alpha-deg 4`: [`Hint::named`]). A range is `FROM:TO:STEP`; a unit
//! written on STEP alone applies to a bare FROM and TO (`20:200:10km/h`), so
//! `-30mm:30mm:1mm` and `-30:30:1mm` are the same range. A range may give
//! at most [`MAX_RANGE_POINTS`] points, checked before anything is
//! allocated; one value is a range of one point.
//!
//! [`quantity`] and [`range`] are clap value parsers returning typed
//! quantities, for flags whose dimension is fixed; [`parse_flag`] and
//! [`parse_range`] are the same parsers for a dimension known only at run
//! time (the kinematics sweep is a length or an angle).

use std::marker::PhantomData;

use super::CliError;
use crate::units::{self, Dim, Dimension, Quantity};

/// The most points a `FROM:TO:STEP` range may produce (one bound for all
/// work, `work_bounds`).
pub const MAX_RANGE_POINTS: usize = crate::work_bounds::RANGE_POINTS;

/// What a flag's bare number was probably meant as: the units tried first
/// and the plausible SI range (see [`Dimension::probable_unit`]).
#[derive(Debug, Clone, Copy)]
pub struct Hint {
    /// Units to try first for a bare number, in order (`["km/h", "m/s"]`).
    pub preferred: &'static [&'static str],
    /// The range [SI] a value of the flag plausibly lies in.
    pub plausible_si: (f64, f64),
    /// The unit the flag's name states (`--alpha-deg`): a bare number is in it.
    pub named_unit: Option<&'static str>,
}

impl Hint {
    /// No preference: a bare number is suggested in the display unit.
    pub const NONE: Hint = Hint { preferred: &[], plausible_si: (0.0, f64::INFINITY), named_unit: None };

    /// Prefer `preferred`, plausible between `low` and `high` [SI].
    pub const fn new(preferred: &'static [&'static str], low: f64, high: f64) -> Hint {
        Hint { preferred, plausible_si: (low, high), named_unit: None }
    }

    /// A flag whose name states its unit (`--alpha-deg`, `--beta-deg`).
    pub const fn named(unit: &'static str) -> Hint {
        Hint { preferred: &[], plausible_si: (0.0, f64::INFINITY), named_unit: Some(unit) }
    }
}

/// A vehicle's forward speed: km/h first, 1 to 100 m/s.
pub const SPEED: Hint = Hint::new(&["km/h"], 1.0, 100.0);
/// A road or bridge length: m first, 1 m to 100 km.
pub const ROAD_LENGTH: Hint = Hint::new(&["m"], 1.0, 1e5);
/// A road's sample spacing: m first, 1 mm to 1 m.
pub const ROAD_STEP: Hint = Hint::new(&["m"], 1e-3, 1.0);
/// A damper velocity: m/s first, 5 mm/s to 10 m/s.
pub const DAMPER_VELOCITY: Hint = Hint::new(&["m/s"], 5e-3, 10.0);
/// A wheel's vertical or horizontal force: N first, 1 N to 100 kN.
pub const WHEEL_FORCE: Hint = Hint::new(&["N"], 1.0, 1e5);
/// A tyre's forward speed: m/s first, 0.1 to 100 m/s.
pub const TYRE_SPEED: Hint = Hint::new(&["m/s"], 0.1, 100.0);
/// A tyre's inflation pressure: 0.3 to 5 bar.
pub const TYRE_PRESSURE: Hint = Hint::new(&[], 3e4, 5e5);
/// A wheel travel: mm first, 0.1 mm to 300 mm.
pub const WHEEL_TRAVEL: Hint = Hint::new(&["mm"], 1e-4, 0.3);
/// A body roll angle: deg first, up to about 30 deg.
pub const ROLL_ANGLE: Hint = Hint::new(&["deg"], 0.0, 0.5);

/// Parse one quantity of `dimension` for `--flag` [SI].
pub fn parse_flag(flag: &str, text: &str, dimension: Dimension, hint: Hint) -> Result<f64, CliError> {
    one(text, dimension, hint).map_err(|e| CliError::bad(format!("--{flag} {text}: {e}")))
}

fn one(text: &str, dimension: Dimension, hint: Hint) -> Result<f64, String> {
    if let Some(unit) = hint.named_unit {
        return units::parse_with_default_unit(text, dimension, unit).map_err(|e| e.to_string());
    }
    units::parse_suggesting(text, dimension, hint.preferred, hint.plausible_si).map_err(|e| e.to_string())
}

/// Parse one value or `FROM:TO:STEP` of `dimension` for `--flag` into its
/// points [SI]: FROM, FROM + STEP, ... up to TO (TO included when it lies
/// within 1e-9 of a step of a point, which absorbs decimal steps such as
/// 0.1 not being exact in binary).
pub fn parse_range(flag: &str, text: &str, dimension: Dimension, hint: Hint) -> Result<Vec<f64>, CliError> {
    points(text, dimension, hint).map_err(|e| CliError::bad(format!("--{flag} {text}: {e}")))
}

/// [`parse_range`] as `(FROM, TO, STEP)` [SI], checked and bounded the
/// same way, for a library function that steps the range itself (one value
/// is `(v, v, 1)`).
pub fn parse_range_parts(
    flag: &str,
    text: &str,
    dimension: Dimension,
    hint: Hint,
) -> Result<(f64, f64, f64), CliError> {
    parts(text, dimension, hint).map_err(|e| CliError::bad(format!("--{flag} {text}: {e}")))
}

fn points(text: &str, dimension: Dimension, hint: Hint) -> Result<Vec<f64>, String> {
    let (from, _, step, count) = parts_and_count(text, dimension, hint)?;
    Ok((0..count).map(|i| from + step * i as f64).collect())
}

fn parts(text: &str, dimension: Dimension, hint: Hint) -> Result<(f64, f64, f64), String> {
    parts_and_count(text, dimension, hint).map(|(from, to, step, _)| (from, to, step))
}

/// FROM, TO, STEP [SI] and the number of points, at most [`MAX_RANGE_POINTS`].
fn parts_and_count(text: &str, dimension: Dimension, hint: Hint) -> Result<(f64, f64, f64, usize), String> {
    let parts: Vec<&str> = text.split(':').map(str::trim).collect();
    match parts[..] {
        [value] => {
            let v = one(value, dimension, hint)?;
            Ok((v, v, 1.0, 1))
        }
        [from, to, step] => {
            let step_unit = units::split_number(step).map_err(|e| e.to_string())?.1;
            let with_unit = |part: &str| -> Result<f64, String> {
                let bare = units::split_number(part).map_err(|e| e.to_string())?.1.is_empty();
                if bare && !step_unit.is_empty() {
                    one(&format!("{part} {step_unit}"), dimension, hint)
                } else {
                    one(part, dimension, hint)
                }
            };
            let (from, to, step) = (with_unit(from)?, with_unit(to)?, with_unit(step)?);
            if step.is_nan() || step <= 0.0 || to < from {
                return Err("a range is FROM:TO:STEP with TO >= FROM and STEP > 0".into());
            }
            Ok((from, to, step, range_count(from, to, step)?))
        }
        _ => Err("give one value or FROM:TO:STEP".into()),
    }
}

/// The number of points FROM, FROM + STEP, ... up to TO (TO at least FROM,
/// STEP above 0, [SI]), when it is at most [`MAX_RANGE_POINTS`]: the one count and
/// bound of every stepped range (`FROM:TO:STEP` flags, `optimise --vars
/// NAME=LOW..HIGH@STEP`). TO is reached when within 1e-9 of a step of a
/// point (decimal steps are not exact in binary).
pub fn range_count(from: f64, to: f64, step: f64) -> Result<usize, String> {
    let count = ((to - from) / step + 1e-9).floor() + 1.0;
    if count.is_nan() || count > MAX_RANGE_POINTS as f64 {
        return Err(format!("the range has {count:.0} points; at most {MAX_RANGE_POINTS} (use a larger STEP)"));
    }
    Ok(count as usize)
}

/// The points of a range flag, each a quantity of `D` [SI].
#[derive(Debug, Clone, PartialEq)]
pub struct Range<D: Dim> {
    si: Vec<f64>,
    dim: PhantomData<D>,
}

impl<D: Dim> Range<D> {
    /// The points [SI].
    pub fn si(&self) -> &[f64] {
        &self.si
    }
}

/// A clap value parser for one quantity of `D`.
pub fn quantity<D: Dim + Send + Sync + 'static>(
    hint: Hint,
) -> impl Fn(&str) -> Result<Quantity<D>, String> + Clone + Send + Sync + 'static {
    move |text| one(text, D::DIMENSION, hint).map(Quantity::new)
}

/// A clap value parser for one value or `FROM:TO:STEP` of `D`.
pub fn range<D: Dim + Send + Sync + 'static>(
    hint: Hint,
) -> impl Fn(&str) -> Result<Range<D>, String> + Clone + Send + Sync + 'static {
    move |text| points(text, D::DIMENSION, hint).map(|si| Range { si, dim: PhantomData })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::dim;

    #[test]
    fn a_bare_speed_is_refused_suggesting_km_per_h() {
        let speed = quantity::<dim::Velocity>(Hint::new(&["km/h"], 1.0, 100.0));
        let e = speed("60").unwrap_err();
        assert!(e.contains("\"60 km/h\"") && e.contains("m/s, km/h"), "{e}");
        assert!((speed("60 km/h").unwrap().si() - 60.0 / 3.6).abs() < 1e-12);
    }

    #[test]
    fn a_flag_named_with_its_unit_reads_bare_numbers_in_it() {
        let alpha = range::<dim::Angle>(Hint::named("deg"));
        let v = alpha("-12:12:0.5").unwrap();
        assert_eq!(v.si().len(), 49);
        assert!((v.si()[48] - 12f64.to_radians()).abs() < 1e-15);
        assert!((alpha("0.1rad").unwrap().si()[0] - 0.1).abs() < 1e-15);
    }

    #[test]
    fn a_unit_on_step_applies_to_bare_ends() {
        let a = points("-30:30:1mm", Dimension::Length, Hint::NONE).unwrap();
        let b = points("-30mm:30mm:1mm", Dimension::Length, Hint::NONE).unwrap();
        assert_eq!(a, b);
        assert_eq!(a.len(), 61);
        assert!((a[60] - 0.03).abs() < 1e-15);
        // Decimal steps reach TO despite 0.1 not being exact in binary.
        assert_eq!(points("0.5:1.0:0.1", Dimension::Ratio, Hint::NONE).unwrap().len(), 6);
        assert_eq!(points("0.7", Dimension::Ratio, Hint::NONE).unwrap(), vec![0.7]);
    }

    #[test]
    fn bare_range_of_a_dimension_is_refused() {
        let e = points("-30:30:1", Dimension::Length, Hint::new(&["mm"], 1e-3, 1.0)).unwrap_err();
        assert!(e.contains("has no unit") && e.contains("\"-30 mm\""), "{e}");
    }

    #[test]
    fn a_range_is_bounded_before_allocating() {
        let e = points("0:1e300:1", Dimension::Ratio, Hint::NONE).unwrap_err();
        assert!(e.contains("1e300") || e.contains("points; at most 10000"), "{e}");
        let e = points("0:10000:1", Dimension::Ratio, Hint::NONE).unwrap_err();
        assert!(e.contains("10001 points; at most 10000"), "{e}");
        assert_eq!(points("0:9999:1", Dimension::Ratio, Hint::NONE).unwrap().len(), MAX_RANGE_POINTS);
        for bad in ["1:0:1", "0:1:0", "0:1:-1", "0:1", "abc", "0:1:1:1", "0:nan:1"] {
            assert!(points(bad, Dimension::Ratio, Hint::NONE).is_err(), "{bad}");
        }
    }
}
