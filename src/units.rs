//! Quantities with units: parse `"20 N/mm"`, convert to SI, display in
//! engineering units.
//!
//! Inside the library every quantity is SI (m, kg, s, N, N/m, N s/m, rad,
//! Hz). Units appear only at the edges: setup files, tables, the TUI and
//! sheets. Each [`Dimension`] has a table of accepted units with their factor
//! to SI and one engineering *display* unit.
//!
//! Unit symbols are case-sensitive, as SI writes them: `mm` is a millimetre
//! and `Mm` is refused, `MPa` is a megapascal and `mPa` is refused, `mN/m`
//! is a millinewton per metre and `MN/m` a meganewton per metre. The only
//! other spellings accepted are listed aliases whose case cannot mean
//! something else (`kph`, `KPH`, `MPH`, `PSI`).
//!
//! A dimensional quantity needs its unit: a bare number is refused
//! ([`UnitError::MissingUnit`], which shows the number with the unit it was
//! probably meant in). Ratios and fractions stay bare (`0.45`, or `"45 %"`).
//! Only the TUI reads a bare number, in the unit shown beside the field
//! ([`parse_with_default_unit`]).
//!
//! [`Quantity<D>`] is an SI value tagged with its dimension at the type level,
//! so a stiffness cannot be read where a mass is expected, and so that serde
//! can check the unit of every setup field against the field's dimension.

use std::fmt;
use std::marker::PhantomData;

use serde::de::{self, Deserializer, Visitor};
use serde::{Deserialize, Serialize, Serializer};

/// Standard gravity [m/s^2] (ISO 80000-3, CGPM 1901).
pub const STANDARD_GRAVITY: f64 = 9.80665;
/// Degrees per radian.
pub const DEG_PER_RAD: f64 = 180.0 / std::f64::consts::PI;

/// Declares [`Dimension`] and, in [`dim`], one marker type per dimension,
/// from one list.
macro_rules! dimensions {
    ($($(#[doc = $doc:literal])* $name:ident,)*) => {
        /// Physical dimension of a quantity, with its accepted units.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum Dimension {
            $($(#[doc = $doc])* $name,)*
        }

        /// Marker types for [`Quantity`], one per [`Dimension`].
        pub mod dim {
            use super::{Dim, Dimension};
            $(
                #[derive(Debug, Clone, Copy, PartialEq)]
                #[doc = concat!("The [`Dimension::", stringify!($name), "`] tag.")]
                pub struct $name;
                impl Dim for $name {
                    const DIMENSION: Dimension = Dimension::$name;
                }
            )*
        }
    };
}

dimensions! {
    /// A pure number (motion ratio, damping ratio); no unit accepted.
    Ratio,
    /// A share of a whole, stored as a fraction (0.43); accepts `%`.
    Fraction,
    /// Mass [kg].
    Mass,
    /// Length [m].
    Length,
    /// Force [N].
    Force,
    /// Linear spring rate [N/m].
    Stiffness,
    /// Linear damping coefficient [N s/m].
    Damping,
    /// Frequency [Hz].
    Frequency,
    /// Angle [rad].
    Angle,
    /// Speed [m/s].
    Velocity,
    /// Acceleration [m/s^2].
    Acceleration,
    /// Mass moment of inertia [kg m^2].
    Inertia,
    /// Pressure [Pa].
    Pressure,
    /// Time [s].
    Time,
    /// Roll or pitch stiffness [N m/rad].
    AngularStiffness,
    /// Angle per lateral acceleration [rad/(m/s^2)].
    RollGradient,
    /// Temperature [K]; `degC` accepted (offset conversion).
    Temperature,
    /// Flexural rigidity EI of a beam [N m^2].
    FlexuralRigidity,
    /// Mass per unit length of a beam, rho A [kg/m].
    MassPerLength,
}

/// One accepted unit: its spelling and the factor that takes it to SI.
struct Unit {
    symbol: &'static str,
    to_si: f64,
}

macro_rules! u {
    ($symbol:expr, $to_si:expr) => {
        Unit { symbol: $symbol, to_si: $to_si }
    };
}

const INCH: f64 = 0.0254;
const LBF: f64 = 4.448_221_615_260_5;
const DEG: f64 = std::f64::consts::PI / 180.0;

impl Dimension {
    /// Human name used in error messages.
    pub fn name(self) -> &'static str {
        match self {
            Dimension::Ratio => "ratio",
            Dimension::Fraction => "fraction",
            Dimension::Mass => "mass",
            Dimension::Length => "length",
            Dimension::Force => "force",
            Dimension::Stiffness => "stiffness",
            Dimension::Damping => "damping coefficient",
            Dimension::Frequency => "frequency",
            Dimension::Angle => "angle",
            Dimension::Velocity => "velocity",
            Dimension::Acceleration => "acceleration",
            Dimension::Inertia => "moment of inertia",
            Dimension::Pressure => "pressure",
            Dimension::Time => "time",
            Dimension::AngularStiffness => "angular stiffness",
            Dimension::RollGradient => "roll gradient",
            Dimension::Temperature => "temperature",
            Dimension::FlexuralRigidity => "flexural rigidity",
            Dimension::MassPerLength => "mass per length",
        }
    }

    /// The SI unit a bare number is read in.
    pub fn si_unit(self) -> &'static str {
        self.units().first().map_or("", |u| u.symbol)
    }

    /// The engineering unit used for display (tables, TUI, sheets).
    pub fn display_unit(self) -> &'static str {
        match self {
            Dimension::Ratio => "",
            Dimension::Fraction => "%",
            Dimension::Mass => "kg",
            Dimension::Length => "mm",
            Dimension::Force => "N",
            Dimension::Stiffness => "N/mm",
            Dimension::Damping => "N s/m",
            Dimension::Frequency => "Hz",
            Dimension::Angle => "deg",
            Dimension::Velocity => "m/s",
            Dimension::Acceleration => "g",
            Dimension::Inertia => "kg m^2",
            Dimension::Pressure => "kPa",
            Dimension::Time => "s",
            Dimension::AngularStiffness => "N m/deg",
            Dimension::RollGradient => "deg/g",
            Dimension::Temperature => "degC",
            Dimension::FlexuralRigidity => "N m^2",
            Dimension::MassPerLength => "kg/m",
        }
    }

    /// Accepted units, SI first.
    fn units(self) -> &'static [Unit] {
        match self {
            Dimension::Ratio => &[],
            Dimension::Fraction => &[u!("", 1.0), u!("%", 0.01)],
            Dimension::Mass => &[u!("kg", 1.0), u!("g", 1e-3), u!("t", 1e3), u!("lb", 0.453_592_37)],
            Dimension::Length => {
                &[u!("m", 1.0), u!("mm", 1e-3), u!("cm", 1e-2), u!("km", 1e3), u!("in", INCH), u!("ft", 12.0 * INCH)]
            }
            Dimension::Force => &[u!("N", 1.0), u!("kN", 1e3), u!("lbf", LBF), u!("kgf", STANDARD_GRAVITY)],
            Dimension::Stiffness => &[
                u!("N/m", 1.0),
                u!("N/mm", 1e3),
                u!("mN/m", 1e-3),
                u!("kN/m", 1e3),
                u!("kN/mm", 1e6),
                u!("MN/m", 1e6),
                u!("lbf/in", LBF / INCH),
                u!("lb/in", LBF / INCH),
                u!("kgf/mm", STANDARD_GRAVITY * 1e3),
            ],
            Dimension::Damping => &[
                u!("Ns/m", 1.0),
                u!("Ns/mm", 1e3),
                u!("kNs/m", 1e3),
                u!("lbfs/in", LBF / INCH),
                u!("lbs/in", LBF / INCH),
            ],
            Dimension::Frequency => {
                &[u!("Hz", 1.0), u!("rad/s", 1.0 / (2.0 * std::f64::consts::PI)), u!("cpm", 1.0 / 60.0)]
            }
            Dimension::Angle => &[u!("rad", 1.0), u!("deg", DEG), u!("mrad", 1e-3), u!("arcmin", DEG / 60.0)],
            Dimension::Velocity => &[
                u!("m/s", 1.0),
                u!("km/h", 1.0 / 3.6),
                u!("kph", 1.0 / 3.6),
                u!("KPH", 1.0 / 3.6),
                u!("mm/s", 1e-3),
                u!("mph", 0.447_04),
                u!("MPH", 0.447_04),
                u!("in/s", INCH),
            ],
            Dimension::Acceleration => &[u!("m/s2", 1.0), u!("g", STANDARD_GRAVITY)],
            Dimension::Inertia => &[u!("kgm2", 1.0), u!("kgmm2", 1e-6), u!("lbft2", 0.453_592_37 * 0.3048 * 0.3048)],
            Dimension::Pressure => &[
                u!("Pa", 1.0),
                u!("kPa", 1e3),
                u!("MPa", 1e6),
                u!("GPa", 1e9),
                u!("bar", 1e5),
                u!("psi", LBF / (INCH * INCH)),
                u!("PSI", LBF / (INCH * INCH)),
            ],
            Dimension::Time => &[u!("s", 1.0), u!("ms", 1e-3), u!("min", 60.0), u!("h", 3600.0)],
            Dimension::AngularStiffness => &[
                u!("Nm/rad", 1.0),
                u!("Nm/deg", 1.0 / DEG),
                u!("kNm/rad", 1e3),
                u!("kNm/deg", 1e3 / DEG),
                u!("lbfft/deg", LBF * 0.3048 / DEG),
            ],
            Dimension::RollGradient => {
                &[u!("rad/(m/s2)", 1.0), u!("deg/g", DEG / STANDARD_GRAVITY), u!("rad/g", 1.0 / STANDARD_GRAVITY)]
            }
            Dimension::Temperature => &[u!("K", 1.0), u!("degC", 1.0)],
            Dimension::FlexuralRigidity => {
                &[u!("Nm2", 1.0), u!("kNm2", 1e3), u!("MNm2", 1e6), u!("GNm2", 1e9), u!("Nmm2", 1e-6)]
            }
            Dimension::MassPerLength => &[u!("kg/m", 1.0), u!("t/m", 1e3)],
        }
    }

    /// Comma-separated list of accepted unit spellings, for error messages.
    pub fn accepted_units(self) -> String {
        let list: Vec<&str> = self.unit_symbols().collect();
        if list.is_empty() { "no unit (a plain number)".to_string() } else { list.join(", ") }
    }

    /// The accepted unit symbols (not the empty "unit" of a bare fraction).
    pub fn unit_symbols(self) -> impl Iterator<Item = &'static str> {
        self.units().iter().map(|u| u.symbol).filter(|s| !s.is_empty())
    }

    /// True when a bare number is a value of this dimension: a ratio or a
    /// fraction. Every other dimension needs its unit (except in the TUI,
    /// where a bare number is in the unit shown beside the field).
    pub fn accepts_bare_number(self) -> bool {
        matches!(self, Dimension::Ratio | Dimension::Fraction)
    }

    /// The unit a bare `number` was probably meant in: the first of
    /// `preferred`, then the display unit, then every accepted unit, in
    /// which `number` lands inside `plausible_si` (an SI range); the first
    /// preferred unit (else the display unit) when none does.
    pub fn probable_unit(self, number: f64, preferred: &[&'static str], plausible_si: (f64, f64)) -> &'static str {
        let fallback = preferred.first().copied().unwrap_or(self.display_unit());
        let candidates =
            preferred.iter().copied().chain(std::iter::once(self.display_unit())).chain(self.unit_symbols());
        candidates
            .filter(|u| !u.is_empty())
            .find(|u| self.to_si(number, u).is_some_and(|si| si.abs() >= plausible_si.0 && si.abs() <= plausible_si.1))
            .unwrap_or(fallback)
    }

    /// Factor from `unit` (any accepted spelling) to SI, if `unit` is one of
    /// this dimension's units.
    fn factor(self, unit: &str) -> Option<f64> {
        let key = normalize_unit(unit);
        self.units().iter().find(|u| normalize_unit(u.symbol) == key).map(|u| u.to_si)
    }

    /// Convert an SI value to `unit` of this dimension.
    pub fn from_si(self, si: f64, unit: &str) -> Option<f64> {
        if self == Dimension::Temperature && normalize_unit(unit) == "degC" {
            return Some(si - 273.15);
        }
        self.factor(unit).map(|f| si / f)
    }

    /// Convert an SI value to this dimension's display unit.
    pub fn to_display(self, si: f64) -> f64 {
        self.from_si(si, self.display_unit()).unwrap_or(si)
    }

    /// Convert a value in `unit` of this dimension to SI.
    pub fn to_si(self, value: f64, unit: &str) -> Option<f64> {
        if self == Dimension::Temperature && normalize_unit(unit) == "degC" {
            return Some(value + 273.15);
        }
        self.factor(unit).map(|f| value * f)
    }

    /// Every dimension, for looking up which one a stray unit belongs to.
    pub const ALL: [Dimension; 19] = [
        Dimension::Ratio,
        Dimension::Fraction,
        Dimension::Mass,
        Dimension::Length,
        Dimension::Force,
        Dimension::Stiffness,
        Dimension::Damping,
        Dimension::Frequency,
        Dimension::Angle,
        Dimension::Velocity,
        Dimension::Acceleration,
        Dimension::Inertia,
        Dimension::Pressure,
        Dimension::Time,
        Dimension::AngularStiffness,
        Dimension::RollGradient,
        Dimension::Temperature,
        Dimension::FlexuralRigidity,
        Dimension::MassPerLength,
    ];
}

/// Canonical spelling for comparison: no spaces or multiplication dots,
/// `^2`/`²` as `2`, `°` as `deg`. Case is kept: `m` (milli) and `M` (mega)
/// are different prefixes.
fn normalize_unit(unit: &str) -> String {
    unit.chars()
        .filter(|c| !c.is_whitespace() && !matches!(c, '·' | '*' | '×' | '^' | '⋅'))
        .map(|c| if c == '²' { '2' } else { c })
        .collect::<String>()
        .replace('°', "deg")
        .replace("N.s", "Ns")
        .replace("N.m", "Nm")
}

/// Why a quantity could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UnitError {
    /// The number part does not parse.
    #[error("{text:?} is not a number with a unit")]
    NotANumber {
        /// The text as given.
        text: String,
    },
    /// The number, or its SI value, is infinite or NaN.
    #[error("{text:?} is not finite")]
    NotFinite {
        /// The text as given.
        text: String,
    },
    /// The unit is known but of another dimension (`mm` for a force).
    #[error("unit {unit:?} is a {found} unit, but a {expected} is needed (units: {accepted})")]
    WrongDimension {
        /// The unit as written.
        unit: String,
        /// The dimension that unit belongs to.
        found: &'static str,
        /// The dimension the field needs.
        expected: &'static str,
        /// The field's accepted units, comma separated.
        accepted: String,
    },
    /// The unit is not one the field accepts (symbols are case-sensitive).
    #[error("unknown unit {unit:?} for a {expected} (units: {accepted}; unit symbols are case-sensitive)")]
    UnknownUnit {
        /// The unit as written.
        unit: String,
        /// The dimension the field needs.
        expected: &'static str,
        /// The field's accepted units, comma separated.
        accepted: String,
    },
    /// A bare number where a dimensional quantity needs its unit.
    #[error(
        "{number} has no unit, but a {expected} needs one: write it with its unit, \
         e.g. \"{number} {probable}\" (units: {accepted})"
    )]
    MissingUnit {
        /// The number as written.
        number: String,
        /// The dimension the field needs.
        expected: &'static str,
        /// The unit in which the number is a plausible value of the field.
        probable: &'static str,
        /// The field's accepted units, comma separated.
        accepted: String,
    },
}

impl UnitError {
    /// A bare `number` given for a quantity of `dimension`, probably meant
    /// in `probable` (see [`Dimension::probable_unit`]).
    pub fn missing_unit(number: &str, dimension: Dimension, probable: &'static str) -> Self {
        UnitError::MissingUnit {
            number: number.to_string(),
            expected: dimension.name(),
            probable,
            accepted: dimension.accepted_units(),
        }
    }
}

/// Split `"20 N/mm"` into `(20.0, "N/mm")`; the unit may be empty.
pub fn split_number(text: &str) -> Result<(f64, &str), UnitError> {
    let t = text.trim();
    let bytes = t.as_bytes();
    let mut end = 0;
    let mut seen_e = false;
    while end < bytes.len() {
        let c = bytes[end] as char;
        let ok = c.is_ascii_digit()
            || c == '.'
            || ((c == '-' || c == '+') && (end == 0 || matches!(bytes[end - 1], b'e' | b'E')))
            || ((c == 'e' || c == 'E') && !seen_e && end > 0 && next_is_exponent(&bytes[end + 1..]));
        if !ok {
            break;
        }
        seen_e |= c == 'e' || c == 'E';
        end += 1;
    }
    let number: f64 = t[..end].parse().map_err(|_| UnitError::NotANumber { text: text.to_string() })?;
    if !number.is_finite() {
        return Err(UnitError::NotFinite { text: text.to_string() });
    }
    Ok((number, t[end..].trim()))
}

/// True when the bytes after an `e` form an exponent (`3`, `-3`, `+3`), so
/// that `5e-3` is a number but `5 eV` would not be split inside the unit.
fn next_is_exponent(rest: &[u8]) -> bool {
    match rest {
        [d, ..] if d.is_ascii_digit() => true,
        [b'-' | b'+', d, ..] if d.is_ascii_digit() => true,
        _ => false,
    }
}

/// Parse `"20 N/mm"` as a quantity of `dimension`, returning its SI value.
/// A bare number is accepted only for a ratio or a fraction; for any other
/// dimension it is [`UnitError::MissingUnit`], suggesting the display unit.
pub fn parse(text: &str, dimension: Dimension) -> Result<f64, UnitError> {
    parse_suggesting(text, dimension, &[], (0.0, f64::INFINITY))
}

/// [`parse`], with the suggestion for a bare number chosen by
/// [`Dimension::probable_unit`] from `preferred` units and a plausible SI
/// range (a CLI flag or a setup field knows both).
pub fn parse_suggesting(
    text: &str,
    dimension: Dimension,
    preferred: &[&'static str],
    plausible_si: (f64, f64),
) -> Result<f64, UnitError> {
    let (number, unit) = split_number(text)?;
    if unit.is_empty() && !dimension.accepts_bare_number() {
        let probable = dimension.probable_unit(number, preferred, plausible_si);
        return Err(UnitError::missing_unit(text.trim(), dimension, probable));
    }
    if unit.is_empty() {
        return Ok(number);
    }
    if let Some(si) = dimension.to_si(number, unit) {
        return Ok(si);
    }
    match Dimension::ALL.iter().find(|d| d.factor(unit).is_some() && !d.units().is_empty()) {
        Some(other) => Err(UnitError::WrongDimension {
            unit: unit.to_string(),
            found: other.name(),
            expected: dimension.name(),
            accepted: dimension.accepted_units(),
        }),
        None => Err(UnitError::UnknownUnit {
            unit: unit.to_string(),
            expected: dimension.name(),
            accepted: dimension.accepted_units(),
        }),
    }
}

/// A bare number as a quantity of `dimension`: itself for a ratio or a
/// fraction, else [`UnitError::MissingUnit`].
pub fn bare_number(
    number: f64,
    dimension: Dimension,
    preferred: &[&'static str],
    plausible_si: (f64, f64),
) -> Result<f64, UnitError> {
    if dimension.accepts_bare_number() {
        Ok(number)
    } else {
        let probable = dimension.probable_unit(number, preferred, plausible_si);
        Err(UnitError::missing_unit(&number.to_string(), dimension, probable))
    }
}

/// Parse with a default unit for bare numbers. Only the TUI reads bare
/// numbers this way: a typed number is in the unit shown beside the field.
pub fn parse_with_default_unit(text: &str, dimension: Dimension, default_unit: &str) -> Result<f64, UnitError> {
    let (number, unit) = split_number(text)?;
    if unit.is_empty() {
        return dimension.to_si(number, default_unit).ok_or_else(|| UnitError::UnknownUnit {
            unit: default_unit.to_string(),
            expected: dimension.name(),
            accepted: dimension.accepted_units(),
        });
    }
    parse(text, dimension)
}

/// Round to `digits` significant digits, to print values without binary
/// noise (43.00000000000001 % prints as 43 %). Rounds through the decimal
/// scientific form, so it holds over the whole range of f64 (a scale
/// factor 10^(digits - 1 - exponent) overflows for 1e-300 and gave NaN).
pub fn round_significant(value: f64, digits: i32) -> f64 {
    if value == 0.0 || !value.is_finite() {
        return value;
    }
    let decimals = digits.max(1) as usize - 1;
    format!("{value:.decimals$e}").parse().unwrap_or(value)
}

/// Format an SI value in the dimension's display unit: `"20 N/mm"`; a value
/// below 1e-6 or from 1e16 in magnitude in scientific form (`"1e-300 N/mm"`),
/// not as hundreds of digits.
pub fn format_display(si: f64, dimension: Dimension) -> String {
    let number = display_number(si, dimension);
    let unit = dimension.display_unit();
    if unit.is_empty() { number } else { format!("{number} {unit}") }
}

/// The number of [`format_display`] without its unit: 10 significant
/// digits in the display unit, scientific below 1e-6 or from 1e16.
pub fn display_number(si: f64, dimension: Dimension) -> String {
    short_number(dimension.to_display(si))
}

/// `value` to 10 significant digits, in scientific form below 1e-6 or from
/// 1e16 in magnitude (`1e300`, not three hundred digits): the number of
/// [`display_number`], for a value already in the unit it is shown in.
pub fn short_number(value: f64) -> String {
    let value = round_significant(value, 10);
    if value != 0.0 && !(1e-6..1e16).contains(&value.abs()) { format!("{value:e}") } else { format!("{value}") }
}

/// Read a value as [`format_display`] writes it (`"20 N/mm"`: a number, a
/// space and one dimension's display unit) back to its SI value and
/// dimension; `None` for any other text.
pub fn parse_display(text: &str) -> Option<(f64, Dimension)> {
    let (number, unit) = text.split_once(' ')?;
    let number: f64 = number.parse().ok()?;
    let dimension = *Dimension::ALL.iter().find(|d| !d.display_unit().is_empty() && d.display_unit() == unit)?;
    Some((dimension.to_si(number, unit)?, dimension))
}

/// Type-level tag of a [`Dimension`], so setup fields carry their dimension.
pub trait Dim {
    /// The dimension the tag stands for.
    const DIMENSION: Dimension;
}

/// An SI value of dimension `D`. Deserializes from a string with a unit of
/// that dimension (a bare number only for a ratio or a fraction); serializes as a string in the
/// display unit, so a written setup stays readable.
pub struct Quantity<D: Dim> {
    si: f64,
    dim: PhantomData<D>,
}

impl<D: Dim> Quantity<D> {
    /// A quantity from its SI value.
    pub const fn new(si: f64) -> Self {
        Quantity { si, dim: PhantomData }
    }
    /// The SI value.
    pub const fn si(self) -> f64 {
        self.si
    }
    /// The dimension of this quantity.
    pub const fn dimension(self) -> Dimension {
        D::DIMENSION
    }
}

impl<D: Dim> Clone for Quantity<D> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<D: Dim> Copy for Quantity<D> {}
impl<D: Dim> PartialEq for Quantity<D> {
    fn eq(&self, other: &Self) -> bool {
        self.si == other.si
    }
}
impl<D: Dim> fmt::Debug for Quantity<D> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", format_display(self.si, D::DIMENSION))
    }
}
impl<D: Dim> fmt::Display for Quantity<D> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", format_display(self.si, D::DIMENSION))
    }
}

impl<D: Dim> Serialize for Quantity<D> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        if D::DIMENSION == Dimension::Ratio {
            serializer.serialize_f64(round_significant(self.si, 12))
        } else {
            serializer.serialize_str(&format_display(self.si, D::DIMENSION))
        }
    }
}

impl<'de, D: Dim> Deserialize<'de> for Quantity<D> {
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        struct QuantityVisitor<D>(PhantomData<D>);
        impl<D: Dim> Visitor<'_> for QuantityVisitor<D> {
            type Value = Quantity<D>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                let d = D::DIMENSION;
                match d {
                    Dimension::Ratio => write!(f, "a plain number ({})", d.name()),
                    Dimension::Fraction => write!(f, "a fraction (0.45) or a percentage string (\"45 %\")"),
                    _ => write!(f, "a {}: a string with a number and a unit ({})", d.name(), d.accepted_units()),
                }
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Self::Value, E> {
                if !v.is_finite() {
                    return Err(E::custom(format!("{v} is not finite")));
                }
                bare_number(v, D::DIMENSION, &[], (0.0, f64::INFINITY))
                    .map(Quantity::new)
                    .map_err(|e| E::custom(e.to_string()))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Self::Value, E> {
                self.visit_f64(v as f64)
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Self::Value, E> {
                self.visit_f64(v as f64)
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
                parse(v, D::DIMENSION).map(Quantity::new).map_err(|e| E::custom(format!("{v:?}: {e}")))
            }
        }
        deserializer.deserialize_any(QuantityVisitor(PhantomData))
    }
}

/// Plain number (motion ratio, damping ratio).
pub type Ratio = Quantity<dim::Ratio>;
/// Share of a whole as a fraction 0..1 (accepts `"43 %"`).
pub type Fraction = Quantity<dim::Fraction>;
/// Mass [kg].
pub type Mass = Quantity<dim::Mass>;
/// Length [m].
pub type Length = Quantity<dim::Length>;
/// Force [N].
pub type Force = Quantity<dim::Force>;
/// Linear stiffness [N/m].
pub type Stiffness = Quantity<dim::Stiffness>;
/// Linear damping [N s/m].
pub type Damping = Quantity<dim::Damping>;
/// Frequency [Hz].
pub type Frequency = Quantity<dim::Frequency>;
/// Angle [rad].
pub type Angle = Quantity<dim::Angle>;
/// Velocity [m/s].
pub type Velocity = Quantity<dim::Velocity>;
/// Acceleration [m/s^2].
pub type Acceleration = Quantity<dim::Acceleration>;
/// Moment of inertia [kg m^2].
pub type Inertia = Quantity<dim::Inertia>;
/// Pressure [Pa].
pub type Pressure = Quantity<dim::Pressure>;
/// Time [s].
pub type Time = Quantity<dim::Time>;
/// Angular stiffness [N m/rad].
pub type AngularStiffness = Quantity<dim::AngularStiffness>;
/// Roll gradient [rad/(m/s^2)].
pub type RollGradient = Quantity<dim::RollGradient>;
/// Temperature [K].
pub type Temperature = Quantity<dim::Temperature>;
/// Flexural rigidity EI [N m^2].
pub type FlexuralRigidity = Quantity<dim::FlexuralRigidity>;
/// Mass per unit length rho A [kg/m].
pub type MassPerLength = Quantity<dim::MassPerLength>;

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * b.abs().max(1.0)
    }

    #[test]
    fn parses_engineering_units_to_si() {
        assert!(close(parse("20 N/mm", Dimension::Stiffness).unwrap(), 20_000.0));
        // 1 lbf/in = 4.4482216152605 N / 0.0254 m = 175.126835... N/m
        assert!(close(parse("114 lbf/in", Dimension::Stiffness).unwrap(), 114.0 * 175.126_835_246_476_4));
        assert!(close(parse("43 %", Dimension::Fraction).unwrap(), 0.43));
        assert!(close(parse("1.5 deg", Dimension::Angle).unwrap(), 1.5 * std::f64::consts::PI / 180.0));
        assert!(close(parse("60 km/h", Dimension::Velocity).unwrap(), 60.0 / 3.6));
        assert!(close(parse("1500 N s/m", Dimension::Damping).unwrap(), 1500.0));
        assert!(close(parse("1500 N·s/m", Dimension::Damping).unwrap(), 1500.0));
        assert!(close(parse("85kPa", Dimension::Pressure).unwrap(), 85_000.0));
        assert!(close(parse("1.2e3 kg", Dimension::Mass).unwrap(), 1200.0));
        assert!(close(parse("5e-3 m", Dimension::Length).unwrap(), 0.005));
        assert!(close(parse("50 kg m^2", Dimension::Inertia).unwrap(), 50.0));
        assert!(close(parse("0.6 deg/g", Dimension::RollGradient).unwrap(), 0.6 * DEG / STANDARD_GRAVITY));
        assert!(close(parse("25 degC", Dimension::Temperature).unwrap(), 298.15));
        assert!(close(parse("2.5e12 N m^2", Dimension::FlexuralRigidity).unwrap(), 2.5e12));
        assert!(close(parse("2.5e3 GN m^2", Dimension::FlexuralRigidity).unwrap(), 2.5e12));
        assert!(close(parse("5 t/m", Dimension::MassPerLength).unwrap(), 5000.0));
    }

    #[test]
    fn the_same_symbol_means_what_the_dimension_needs() {
        assert!(close(parse("500 g", Dimension::Mass).unwrap(), 0.5));
        assert!(close(parse("1.5 g", Dimension::Acceleration).unwrap(), 1.5 * STANDARD_GRAVITY));
    }

    #[test]
    fn wrong_dimension_names_both() {
        let err = parse("20 kg", Dimension::Stiffness).unwrap_err();
        let msg = err.to_string();
        assert!(msg.contains("mass unit") && msg.contains("stiffness") && msg.contains("N/mm"), "{msg}");
        assert!(matches!(parse("20 furlongs", Dimension::Length), Err(UnitError::UnknownUnit { .. })));
        assert!(matches!(parse("abc", Dimension::Length), Err(UnitError::NotANumber { .. })));
        assert!(matches!(parse("inf", Dimension::Length), Err(UnitError::NotANumber { .. })));
    }

    /// 1e-300 N/mm used to display as "NaN N/mm": the rounding's scale
    /// factor 1e309 overflowed.
    #[test]
    fn tiny_and_huge_values_round_and_display() {
        assert_eq!(round_significant(1e-300, 10), 1e-300);
        assert_eq!(round_significant(1.234_567_891_234e300, 10), 1.234_567_891e300);
        assert_eq!(round_significant(43.000_000_000_000_01, 10), 43.0);
        assert_eq!(round_significant(-0.1 - 0.2, 10), -0.3);
        assert_eq!(format_display(1e-297, Dimension::Stiffness), "1e-300 N/mm");
        assert_eq!(format_display(2e19, Dimension::Stiffness), "2e16 N/mm");
        assert_eq!(format_display(20_000.0, Dimension::Stiffness), "20 N/mm");
        assert_eq!(parse_display("1e-300 N/mm"), Some((1e-297, Dimension::Stiffness)));
    }

    #[test]
    fn display_round_trips_through_parse() {
        for (text, dim) in [
            ("20 N/mm", Dimension::Stiffness),
            ("43 %", Dimension::Fraction),
            ("1530 mm", Dimension::Length),
            ("0.6 deg/g", Dimension::RollGradient),
        ] {
            let si = parse(text, dim).unwrap();
            assert_eq!(format_display(si, dim), text);
            assert!(close(parse(&format_display(si, dim), dim).unwrap(), si));
        }
    }

    /// Every accepted symbol of every dimension with the SI value of one of
    /// it, written out here independently of the table (so adding a unit
    /// means adding it here), plus the symbols that differ from an accepted
    /// one only in case and must be refused.
    #[test]
    fn every_prefix_is_case_sensitive() {
        let lbf_in = 4.448_221_615_260_5 / 0.0254;
        /// A dimension, its accepted symbols with the SI value of one, and refused spellings.
        type Case<'a> = (Dimension, &'a [(&'a str, f64)], &'a [&'a str]);
        let cases: &[Case] = &[
            (
                Dimension::Mass,
                &[("kg", 1.0), ("g", 1e-3), ("t", 1e3), ("lb", 0.453_592_37)],
                &["KG", "Kg", "G", "T", "LB"],
            ),
            (
                Dimension::Length,
                &[("m", 1.0), ("mm", 1e-3), ("cm", 1e-2), ("km", 1e3), ("in", 0.0254), ("ft", 0.3048)],
                &["Mm", "MM", "M", "CM", "KM", "Km", "IN", "FT"],
            ),
            (
                Dimension::Force,
                &[("N", 1.0), ("kN", 1e3), ("lbf", 4.448_221_615_260_5), ("kgf", 9.80665)],
                &["n", "KN", "kn", "Kn", "LBF", "KGF"],
            ),
            (
                Dimension::Stiffness,
                &[
                    ("N/m", 1.0),
                    ("N/mm", 1e3),
                    ("mN/m", 1e-3),
                    ("kN/m", 1e3),
                    ("kN/mm", 1e6),
                    ("MN/m", 1e6),
                    ("lbf/in", lbf_in),
                    ("lb/in", lbf_in),
                    ("kgf/mm", 9.80665e3),
                ],
                &["n/mm", "N/MM", "N/Mm", "KN/m", "kn/m", "mn/m", "Mn/m", "MN/M", "LBF/IN"],
            ),
            (
                Dimension::Damping,
                &[("Ns/m", 1.0), ("Ns/mm", 1e3), ("kNs/m", 1e3), ("lbfs/in", lbf_in), ("lbs/in", lbf_in)],
                &["ns/m", "N s/Mm", "KN s/m", "N S/m"],
            ),
            (
                Dimension::Frequency,
                &[("Hz", 1.0), ("rad/s", 1.0 / (2.0 * std::f64::consts::PI)), ("cpm", 1.0 / 60.0)],
                &["hz", "HZ", "RAD/S", "CPM"],
            ),
            (
                Dimension::Angle,
                &[("rad", 1.0), ("deg", DEG), ("mrad", 1e-3), ("arcmin", DEG / 60.0)],
                &["DEG", "Deg", "RAD", "Mrad", "MRAD"],
            ),
            (
                Dimension::Velocity,
                &[
                    ("m/s", 1.0),
                    ("km/h", 1.0 / 3.6),
                    ("kph", 1.0 / 3.6),
                    ("KPH", 1.0 / 3.6),
                    ("mm/s", 1e-3),
                    ("mph", 0.447_04),
                    ("MPH", 0.447_04),
                    ("in/s", 0.0254),
                ],
                &["M/S", "Km/h", "KM/H", "km/H", "Mm/s", "Kph"],
            ),
            (Dimension::Acceleration, &[("m/s2", 1.0), ("g", 9.80665)], &["G", "M/s2"]),
            (
                Dimension::Inertia,
                &[("kgm2", 1.0), ("kgmm2", 1e-6), ("lbft2", 0.453_592_37 * 0.3048 * 0.3048)],
                &["KG m^2", "kg Mm^2", "kg M^2"],
            ),
            (
                Dimension::Pressure,
                &[
                    ("Pa", 1.0),
                    ("kPa", 1e3),
                    ("MPa", 1e6),
                    ("GPa", 1e9),
                    ("bar", 1e5),
                    ("psi", 4.448_221_615_260_5 / (0.0254 * 0.0254)),
                    ("PSI", 4.448_221_615_260_5 / (0.0254 * 0.0254)),
                ],
                &["pa", "PA", "mPa", "kpa", "KPa", "mpa", "gpa", "BAR", "Psi"],
            ),
            (Dimension::Time, &[("s", 1.0), ("ms", 1e-3), ("min", 60.0), ("h", 3600.0)], &["S", "Ms", "MS", "H"]),
            (
                Dimension::AngularStiffness,
                &[
                    ("Nm/rad", 1.0),
                    ("Nm/deg", 1.0 / DEG),
                    ("kNm/rad", 1e3),
                    ("kNm/deg", 1e3 / DEG),
                    ("lbfft/deg", 4.448_221_615_260_5 * 0.3048 / DEG),
                ],
                &["nm/deg", "NM/deg", "KNm/deg", "N m/DEG"],
            ),
            (
                Dimension::RollGradient,
                &[("rad/(m/s2)", 1.0), ("deg/g", DEG / 9.80665), ("rad/g", 1.0 / 9.80665)],
                &["deg/G", "DEG/g"],
            ),
            (Dimension::Temperature, &[("K", 1.0)], &["k", "degc", "DEGC"]),
            (
                Dimension::FlexuralRigidity,
                &[("Nm2", 1.0), ("kNm2", 1e3), ("MNm2", 1e6), ("GNm2", 1e9), ("Nmm2", 1e-6)],
                &["mNm2", "gNm2", "KNm2", "NMm2", "nm2"],
            ),
            (Dimension::MassPerLength, &[("kg/m", 1.0), ("t/m", 1e3)], &["KG/m", "kg/M", "T/m"]),
        ];
        for (dimension, accepted, refused) in cases {
            let listed: Vec<&str> = dimension.unit_symbols().filter(|s| *s != "degC").collect();
            let tested: Vec<&str> = accepted.iter().map(|(s, _)| *s).collect();
            assert_eq!(listed, tested, "{dimension:?}: the test lists every accepted symbol");
            for (symbol, one) in *accepted {
                let si = parse(&format!("2.5 {symbol}"), *dimension).unwrap();
                assert!(close(si, 2.5 * one), "2.5 {symbol} = {si} SI, expected {}", 2.5 * one);
            }
            for symbol in *refused {
                let err = parse(&format!("2.5 {symbol}"), *dimension);
                assert!(err.is_err(), "{dimension:?}: \"2.5 {symbol}\" must be refused, got {err:?}");
            }
        }
        assert!(close(parse("25 degC", Dimension::Temperature).unwrap(), 298.15));
        assert!(close(parse("25 °C", Dimension::Temperature).unwrap(), 298.15));
    }

    /// The case: `mN/m` was folded onto `MN/m`, reading 20 N/mm as
    /// 2e13 N/m.
    #[test]
    fn millinewton_per_metre_is_not_meganewton() {
        assert!(close(parse("20000000 mN/m", Dimension::Stiffness).unwrap(), 20_000.0));
        assert!(close(
            parse("20000000 mN/m", Dimension::Stiffness).unwrap(),
            parse("20 N/mm", Dimension::Stiffness).unwrap()
        ));
        assert!(close(parse("2 MN/m", Dimension::Stiffness).unwrap(), 2e6));
        assert!(matches!(parse("1.2 mPa", Dimension::Pressure), Err(UnitError::UnknownUnit { .. })));
        assert!(matches!(parse("280 Mm", Dimension::Length), Err(UnitError::UnknownUnit { .. })));
    }

    #[test]
    fn a_bare_number_needs_a_unit_unless_it_is_a_ratio_or_a_fraction() {
        let err = parse("20", Dimension::Stiffness).unwrap_err();
        assert!(matches!(err, UnitError::MissingUnit { probable: "N/mm", .. }), "{err:?}");
        let msg = err.to_string();
        assert!(msg.contains("\"20 N/mm\"") && msg.contains("N/m, N/mm, mN/m"), "{msg}");
        assert!(close(parse("0.45", Dimension::Fraction).unwrap(), 0.45));
        assert!(close(parse("45 %", Dimension::Fraction).unwrap(), 0.45));
        assert!(close(parse("0.5", Dimension::Ratio).unwrap(), 0.5));
        let toml_bare: Result<Stiffness, _> =
            toml::from_str::<toml::Value>("v = 20").unwrap().get("v").cloned().unwrap().try_into();
        let msg = toml_bare.unwrap_err().to_string();
        assert!(msg.contains("has no unit") && msg.contains("\"20 N/mm\""), "{msg}");
    }

    #[test]
    fn the_probable_unit_is_the_one_that_makes_the_number_plausible() {
        // A vehicle speed between 1 and 100 m/s, preferring km/h.
        let speed = |n| Dimension::Velocity.probable_unit(n, &["km/h"], (1.0, 100.0));
        assert_eq!(speed(60.0), "km/h");
        assert_eq!(speed(1e7), "km/h", "nothing plausible: the preferred unit");
        // A tyre pressure between 0.3 and 5 bar.
        let pressure = |n| Dimension::Pressure.probable_unit(n, &[], (3e4, 5e5));
        assert_eq!(pressure(1.2), "bar");
        assert_eq!(pressure(85.0), "kPa");
        assert_eq!(pressure(12.0), "psi");
        // A CG height between 100 mm and 1 m.
        let height = |n| Dimension::Length.probable_unit(n, &[], (0.1, 1.0));
        assert_eq!(height(280.0), "mm");
        assert_eq!(height(0.28), "m");
    }

    #[test]
    fn bare_numbers_take_the_default_unit_in_the_tui() {
        let si = parse_with_default_unit("25", Dimension::Stiffness, "N/mm").unwrap();
        assert!(close(si, 25_000.0));
        let si = parse_with_default_unit("25 N/m", Dimension::Stiffness, "N/mm").unwrap();
        assert!(close(si, 25.0));
    }
}
