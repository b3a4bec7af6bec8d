//! The `[UNITS]` section of a property file and the conversion of
//! dimensional keys to SI.
//!
//! ADAMS property files state the units of their dimensional data in
//! `[UNITS]` (`LENGTH`, `FORCE`, `ANGLE`, `MASS`, `TIME`, optionally
//! `PRESSURE`; pressure defaults to FORCE/LENGTH^2 as in ADAMS). Only keys
//! that carry a dimension (radii, loads, pressures, stiffnesses, speeds, the
//! angle limits) are converted. The Magic Formula coefficients are defined
//! non-dimensionally (slip angle and camber in radians, loads normalised by
//! FNOMIN, lengths by UNLOADED_RADIUS; MF-Tyre 6.1 equation manual,
//! Pacejka 2012 section 4.3.2) and are used as written.

use super::TyreError;
use super::tir_file::{TirDocument, TirValue};

/// Physical dimension of a property-file key.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KeyDimension {
    /// Dimensionless (all Magic Formula coefficients and scale factors).
    Ratio,
    /// Length [m] (radii, widths, deflections).
    Length,
    /// Speed [m/s]: file length per file time.
    Velocity,
    /// Force [N] (loads).
    Force,
    /// Pressure [Pa] (`[UNITS]` `PRESSURE`, else file force per file length squared).
    Pressure,
    /// Force per length [N/m].
    Stiffness,
    /// Force time per length [N s/m].
    Damping,
    /// Angle [rad] (the slip-angle and camber limits).
    Angle,
}

/// Factors taking the file's units to SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TirUnits {
    /// Metres per file length unit.
    pub length: f64,
    /// Newtons per file force unit.
    pub force: f64,
    /// Radians per file angle unit.
    pub angle: f64,
    /// Kilograms per file mass unit.
    pub mass: f64,
    /// Seconds per file time unit.
    pub time: f64,
    /// Pascals per file pressure unit.
    pub pressure: f64,
}

impl Default for TirUnits {
    fn default() -> Self {
        TirUnits { length: 1.0, force: 1.0, angle: 1.0, mass: 1.0, time: 1.0, pressure: 1.0 }
    }
}

const LENGTHS: &[(&str, f64)] = &[
    ("meter", 1.0),
    ("metre", 1.0),
    ("m", 1.0),
    ("millimeter", 1e-3),
    ("millimetre", 1e-3),
    ("mm", 1e-3),
    ("centimeter", 1e-2),
    ("centimetre", 1e-2),
    ("cm", 1e-2),
    ("kilometer", 1e3),
    ("km", 1e3),
    ("inch", 0.0254),
    ("in", 0.0254),
    ("foot", 0.3048),
    ("ft", 0.3048),
];
const FORCES: &[(&str, f64)] = &[
    ("newton", 1.0),
    ("n", 1.0),
    ("kilonewton", 1e3),
    ("kn", 1e3),
    ("pound_force", 4.448_221_615_260_5),
    ("lbf", 4.448_221_615_260_5),
    ("kilogram_force", 9.80665),
    ("kgf", 9.80665),
];
const ANGLES: &[(&str, f64)] = &[
    ("radian", 1.0),
    ("radians", 1.0),
    ("rad", 1.0),
    ("degree", std::f64::consts::PI / 180.0),
    ("degrees", std::f64::consts::PI / 180.0),
    ("deg", std::f64::consts::PI / 180.0),
];
const MASSES: &[(&str, f64)] = &[
    ("kg", 1.0),
    ("kilogram", 1.0),
    ("gram", 1e-3),
    ("g", 1e-3),
    ("tonne", 1e3),
    ("pound_mass", 0.453_592_37),
    ("lbm", 0.453_592_37),
];
const TIMES: &[(&str, f64)] = &[
    ("second", 1.0),
    ("sec", 1.0),
    ("s", 1.0),
    ("millisecond", 1e-3),
    ("ms", 1e-3),
    ("minute", 60.0),
    ("hour", 3600.0),
];
const PRESSURES: &[(&str, f64)] = &[
    ("pascal", 1.0),
    ("pa", 1.0),
    ("kpa", 1e3),
    ("kilopascal", 1e3),
    ("mpa", 1e6),
    ("bar", 1e5),
    ("psi", 6_894.757_293_168),
];

impl TirUnits {
    /// Read `[UNITS]`; absent entries are SI. An unknown unit name is an error.
    pub fn from_document(doc: &TirDocument) -> Result<Self, TyreError> {
        let mut units = TirUnits::default();
        let mut pressure_given = false;
        for entry in doc.entries.iter().filter(|e| e.section == "UNITS") {
            let table = match entry.key.as_str() {
                "LENGTH" => LENGTHS,
                "FORCE" => FORCES,
                "ANGLE" => ANGLES,
                "MASS" => MASSES,
                "TIME" => TIMES,
                "PRESSURE" => PRESSURES,
                _ => continue,
            };
            let name = match &entry.value {
                TirValue::Text(t) => t.clone(),
                TirValue::Number(n) => n.to_string(),
            };
            let factor =
                table.iter().find(|(n, _)| n.eq_ignore_ascii_case(name.trim())).map(|(_, f)| *f).ok_or_else(|| {
                    TyreError::BadValue {
                        file: doc.file.clone(),
                        line: entry.line,
                        key: entry.key.clone(),
                        value: format!("'{name}'"),
                        allowed: format!(
                            "unknown unit; allowed: {}",
                            table.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
                        ),
                    }
                })?;
            match entry.key.as_str() {
                "LENGTH" => units.length = factor,
                "FORCE" => units.force = factor,
                "ANGLE" => units.angle = factor,
                "MASS" => units.mass = factor,
                "TIME" => units.time = factor,
                _ => {
                    units.pressure = factor;
                    pressure_given = true;
                }
            }
        }
        if !pressure_given {
            units.pressure = units.force / (units.length * units.length);
        }
        Ok(units)
    }

    /// Factor taking a value of `dimension` in file units to SI.
    pub fn factor(&self, dimension: KeyDimension) -> f64 {
        match dimension {
            KeyDimension::Ratio => 1.0,
            KeyDimension::Length => self.length,
            KeyDimension::Velocity => self.length / self.time,
            KeyDimension::Force => self.force,
            KeyDimension::Pressure => self.pressure,
            KeyDimension::Stiffness => self.force / self.length,
            KeyDimension::Damping => self.force * self.time / self.length,
            KeyDimension::Angle => self.angle,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tyre::tir_file::parse;

    #[test]
    fn si_file_has_unit_factors() {
        let doc = parse("[UNITS]\nLENGTH = 'meter'\nFORCE = 'newton'\nANGLE = 'radians'\n", "t").unwrap();
        assert_eq!(TirUnits::from_document(&doc).unwrap(), TirUnits::default());
    }

    #[test]
    fn millimetre_and_kilonewton_file_converts() {
        let doc = parse("[UNITS]\nLENGTH = 'mm'\nFORCE = 'kN'\nANGLE = 'deg'\nTIME = 'second'\n", "t").unwrap();
        let u = TirUnits::from_document(&doc).unwrap();
        // 1 kN/mm = 1e6 N/m; 1 kN/mm^2 = 1e9 Pa; 1 mm/s = 1e-3 m/s; exact decimal factors.
        assert!((u.factor(KeyDimension::Stiffness) - 1e6).abs() < 1e-6);
        assert!((u.factor(KeyDimension::Pressure) - 1e9).abs() < 1e-3);
        assert!((u.factor(KeyDimension::Velocity) - 1e-3).abs() < 1e-18);
        assert!((u.factor(KeyDimension::Angle) - std::f64::consts::PI / 180.0).abs() < 1e-18);
    }

    #[test]
    fn unknown_unit_is_an_error_with_line() {
        let doc = parse("[UNITS]\nLENGTH = 'furlong'\n", "u.tir").unwrap();
        let err = TirUnits::from_document(&doc).unwrap_err();
        assert!(matches!(err, TyreError::BadValue { line: 2, ref key, .. } if key == "LENGTH"), "{err:?}");
    }
}
