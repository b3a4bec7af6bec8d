//! A tyre model built from a property file: Magic Formula version,
//! coefficients in SI, metadata and the warnings raised while reading.
//!
//! Version (MF-Tyre/ADAMS convention, as mfeval reads it): `FITTYP` 5, 6 or
//! 21 is MF 5.2 (PAC2002 family), 61 is MF 6.1, 62 is MF 6.2 (same steady-state
//! force equations as 6.1). A file without `FITTYP` but with
//! `PROPERTY_FILE_FORMAT = 'PAC2002'` (or `'MF_05'`) is MF 5.2.
//!
//! Required keys: `UNLOADED_RADIUS`, `FNOMIN`, `VERTICAL_STIFFNESS`, `LONGVL`
//! and, for MF 6.x, `NOMPRES`; each must be positive. A key the evaluator
//! uses that is given in two sections is an error. Keys that are neither
//! used nor part of the known ADAMS/TNO vocabulary are kept in the document
//! and listed as warnings.

use std::collections::HashMap;
use std::path::Path;

use super::TyreError;
use super::coefficients::{
    Coefficients, KNOWN_UNUSED_KEYS, MF6_ONLY_KEYS, MF52_NEUTRAL, MF52_ONLY_KEYS, NOT_DEFAULTED_KEYS,
};
use super::tir_file::{self, TirDocument, TirValue};
use super::tir_units::TirUnits;

/// Magic Formula version of a property file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum MfVersion {
    /// MF 5.2 / PAC2002 (`FITTYP` 5, 6 or 21).
    #[serde(rename = "MF5.2")]
    Mf52,
    /// MF 6.1 (`FITTYP` 61).
    #[serde(rename = "MF6.1")]
    Mf61,
    /// MF 6.2 (`FITTYP` 62); steady-state forces as MF 6.1.
    #[serde(rename = "MF6.2")]
    Mf62,
}

impl MfVersion {
    /// Display name, e.g. `MF6.1`.
    pub fn name(self) -> &'static str {
        match self {
            MfVersion::Mf52 => "MF5.2",
            MfVersion::Mf61 => "MF6.1",
            MfVersion::Mf62 => "MF6.2",
        }
    }

    /// MF 6.1 and 6.2 share the pressure-dependent 6.x equations.
    pub fn is_mf6(self) -> bool {
        !matches!(self, MfVersion::Mf52)
    }
}

/// Something in the file that is not an error but that the user should know.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TirWarning {
    /// 1-based line of the key (0 for a warning about the whole file).
    pub line: usize,
    /// Section of the key, upper case ("" for the whole file).
    pub section: String,
    /// The key the warning is about (`absent coefficients` for the defaults).
    pub key: String,
    /// What is wrong and what was done about it.
    pub message: String,
}

/// A coefficient the file does not give, with the value used instead.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct DefaultedCoefficient {
    /// Property-file key, upper case.
    pub key: String,
    /// Value used, SI (mfeval's default; `INFLPRES` takes `NOMPRES`).
    pub value: f64,
}

/// Key of the one warning that lists the defaulted coefficients.
pub const ABSENT_COEFFICIENTS: &str = "absent coefficients";

/// A property file ready to evaluate.
#[derive(Debug, Clone, PartialEq)]
pub struct TyreModel {
    /// Name of the file it was read from.
    pub file: String,
    /// The Magic Formula version, from `FITTYP`, else from `PROPERTY_FILE_FORMAT`.
    pub version: MfVersion,
    /// `FITTYP` as written, if present.
    pub fittyp: Option<i64>,
    /// `PROPERTY_FILE_FORMAT`, if present.
    pub property_file_format: Option<String>,
    /// `TYRESIDE`, if present (`LEFT`/`RIGHT`).
    pub tyre_side: Option<String>,
    /// Coefficients in SI with defaults for absent keys.
    pub coefficients: Coefficients,
    /// Unit factors of the file's `[UNITS]`.
    pub units: TirUnits,
    /// Unknown keys, ignored settings and (one warning) the absent coefficients.
    pub warnings: Vec<TirWarning>,
    /// Coefficients the file omits, with the value used, in key order.
    pub defaulted: Vec<DefaultedCoefficient>,
    /// Every entry of the file, unknown keys included.
    pub document: TirDocument,
}

/// Sections whose keys are not model parameters.
const NON_PARAMETER_SECTIONS: &[&str] = &["UNITS", "MDI_HEADER"];

impl TyreModel {
    /// Read and build a model from a `.tir` file on disk.
    pub fn from_file(path: &Path) -> Result<Self, TyreError> {
        let bytes =
            std::fs::read(path).map_err(|e| TyreError::Io { path: path.to_path_buf(), reason: e.to_string() })?;
        Self::from_bytes(&bytes, &path.display().to_string())
    }

    /// Build a model from the bytes of a property file ([`tir_file::decode`]:
    /// a file that is not UTF-8 is read as Windows-1252, with a file-wide
    /// warning; a UTF-16 one is refused); `file` names it in messages.
    pub fn from_bytes(bytes: &[u8], file: &str) -> Result<Self, TyreError> {
        let (text, encoding) =
            tir_file::decode(bytes).map_err(|reason| TyreError::Io { path: file.into(), reason: reason.into() })?;
        let mut model = Self::from_text(&text, file)?;
        if encoding == tir_file::Encoding::Windows1252 {
            model.warnings.insert(
                0,
                TirWarning {
                    line: 0,
                    section: String::new(),
                    key: "encoding".into(),
                    message: "not UTF-8: read as Windows-1252 (Latin-1); keys and numbers are ASCII in both, \
                              only comments and texts could read differently"
                        .into(),
                },
            );
        }
        Ok(model)
    }

    /// Build a model from the text of a property file; `file` names it in messages.
    pub fn from_text(text: &str, file: &str) -> Result<Self, TyreError> {
        Self::from_document(tir_file::parse(text, file)?)
    }

    /// Build a model from a read document.
    pub fn from_document(document: TirDocument) -> Result<Self, TyreError> {
        let file = document.file.clone();
        let units = TirUnits::from_document(&document)?;
        let mut coefficients = Coefficients::default();
        let mut warnings = Vec::new();
        let mut seen: HashMap<&str, usize> = HashMap::new();
        let dims: HashMap<&str, _> = Coefficients::KEYS.iter().copied().collect();
        for entry in &document.entries {
            if NON_PARAMETER_SECTIONS.contains(&entry.section.as_str()) {
                continue;
            }
            let key = entry.key.as_str();
            if let Some(dimension) = dims.get(key) {
                if let Some(first_line) = seen.insert(key, entry.line) {
                    return Err(TyreError::DuplicateKey {
                        file: file.clone(),
                        line: entry.line,
                        key: key.to_string(),
                        first_line,
                    });
                }
                let value = number(&file, entry.line, key, &entry.value)?;
                coefficients.set(key, value * units.factor(*dimension));
            } else if matches!(key, "LGAX" | "LGAY" | "LGAZ") {
                if !matches!(entry.value, TirValue::Number(v) if v == 1.0) {
                    warnings.push(TirWarning {
                        line: entry.line,
                        section: entry.section.clone(),
                        key: key.to_string(),
                        message: "camber scale factor other than 1 is not applied (mfeval/MF 6.1 formulation)".into(),
                    });
                }
            } else if !KNOWN_UNUSED_KEYS.contains(&key) {
                warnings.push(TirWarning {
                    line: entry.line,
                    section: entry.section.clone(),
                    key: key.to_string(),
                    message: "unknown key: kept in the document, not used by the model".into(),
                });
            }
        }
        let fittyp = match find(&document, "FITTYP") {
            Some((line, value)) => {
                let v = number(&file, line, "FITTYP", value)?;
                if v.fract() != 0.0 {
                    return Err(bad_value(&file, line, "FITTYP", v, "FITTYP is an integer: 5, 6, 21, 61 or 62"));
                }
                Some(v as i64)
            }
            None => None,
        };
        let property_file_format = text_of(&document, "PROPERTY_FILE_FORMAT");
        let tyre_side = text_of(&document, "TYRESIDE");
        let version = detect_version(&document, &file, fittyp, property_file_format.as_deref())?;
        check_required(&document, &file, version, &coefficients)?;
        check_limits(&document, &file, &coefficients)?;
        let mut defaulted = Vec::new();
        if find(&document, "INFLPRES").is_none() {
            coefficients.inflpres = coefficients.nompres;
            if version.is_mf6() {
                defaulted.push(DefaultedCoefficient { key: "INFLPRES".into(), value: coefficients.nompres });
            }
        }
        for &(key, _) in Coefficients::KEYS {
            let foreign = match version {
                MfVersion::Mf52 => MF6_ONLY_KEYS.contains(&key),
                MfVersion::Mf61 | MfVersion::Mf62 => MF52_ONLY_KEYS.contains(&key),
            };
            if seen.contains_key(key) || NOT_DEFAULTED_KEYS.contains(&key) {
                continue;
            }
            if foreign {
                if let (MfVersion::Mf52, Some(&(_, neutral))) = (version, MF52_NEUTRAL.iter().find(|(k, _)| *k == key))
                {
                    coefficients.set(key, neutral);
                }
                continue;
            }
            let value = coefficients.get(key).unwrap_or(0.0);
            defaulted.push(DefaultedCoefficient { key: key.to_string(), value });
        }
        if !defaulted.is_empty() {
            let list: Vec<String> = defaulted.iter().map(|d| format!("{} = {}", d.key, d.value)).collect();
            warnings.push(TirWarning {
                line: 0,
                section: String::new(),
                key: ABSENT_COEFFICIENTS.into(),
                message: format!(
                    "{} coefficients absent, mfeval's defaults used (SI): {}",
                    defaulted.len(),
                    list.join(", ")
                ),
            });
        }
        Ok(TyreModel {
            file,
            version,
            fittyp,
            property_file_format,
            tyre_side,
            coefficients,
            units,
            warnings,
            defaulted,
            document,
        })
    }
}

fn find<'a>(doc: &'a TirDocument, key: &str) -> Option<(usize, &'a TirValue)> {
    doc.entries
        .iter()
        .find(|e| e.key == key && !NON_PARAMETER_SECTIONS.contains(&e.section.as_str()))
        .map(|e| (e.line, &e.value))
}

fn text_of(doc: &TirDocument, key: &str) -> Option<String> {
    find(doc, key).map(|(_, v)| match v {
        TirValue::Text(t) => t.clone(),
        TirValue::Number(n) => n.to_string(),
    })
}

fn number(file: &str, line: usize, key: &str, value: &TirValue) -> Result<f64, TyreError> {
    match value {
        TirValue::Number(n) => Ok(*n),
        TirValue::Text(t) => {
            Err(TyreError::BadNumber { file: file.to_string(), line, key: key.to_string(), value: t.clone() })
        }
    }
}

fn bad_value(file: &str, line: usize, key: &str, value: impl std::fmt::Display, allowed: &str) -> TyreError {
    TyreError::BadValue {
        file: file.to_string(),
        line,
        key: key.to_string(),
        value: value.to_string(),
        allowed: allowed.to_string(),
    }
}

fn detect_version(
    doc: &TirDocument,
    file: &str,
    fittyp: Option<i64>,
    format: Option<&str>,
) -> Result<MfVersion, TyreError> {
    if let Some(f) = fittyp {
        let line = find(doc, "FITTYP").map_or(0, |(l, _)| l);
        return match f {
            5 | 6 | 21 => Ok(MfVersion::Mf52),
            61 => Ok(MfVersion::Mf61),
            62 => Ok(MfVersion::Mf62),
            _ => Err(bad_value(file, line, "FITTYP", f, "supported: 5, 6, 21 (MF5.2/PAC2002), 61 (MF6.1), 62 (MF6.2)")),
        };
    }
    match format.map(str::to_ascii_uppercase).as_deref() {
        Some("PAC2002" | "MF_05" | "MF_52") => Ok(MfVersion::Mf52),
        Some(other) => {
            let line = find(doc, "PROPERTY_FILE_FORMAT").map_or(0, |(l, _)| l);
            Err(bad_value(
                file,
                line,
                "PROPERTY_FILE_FORMAT",
                format!("'{other}'"),
                "without FITTYP the version must come from PROPERTY_FILE_FORMAT = 'PAC2002' or 'MF_05'; \
                 otherwise add FITTYP (6 = MF5.2, 61 = MF6.1, 62 = MF6.2) to [MODEL]",
            ))
        }
        None => Err(TyreError::MissingKey { file: file.to_string(), key: "FITTYP".into(), section: "MODEL".into() }),
    }
}

/// The input ranges the evaluator clips to (`limits::prepare`), as
/// (minimum key, maximum key, whether the bounds are magnitudes that cannot
/// be negative, unit of the SI values in messages).
const LIMIT_PAIRS: &[(&str, &str, bool, &str)] = &[
    ("FZMIN", "FZMAX", true, "N"),
    ("KPUMIN", "KPUMAX", false, ""),
    ("ALPMIN", "ALPMAX", false, "rad"),
    ("CAMMIN", "CAMMAX", false, "rad"),
    ("PRESMIN", "PRESMAX", true, "Pa"),
];

/// Refuse input ranges the evaluator cannot clip to: each bound finite, a
/// load or pressure bound not negative, the minimum not above the maximum
/// (`f64::clamp` panics on min > max or NaN). An error names the line of
/// the bound the file gives (the other may be the default).
fn check_limits(doc: &TirDocument, file: &str, c: &Coefficients) -> Result<(), TyreError> {
    let line_of = |key: &str| find(doc, key).map(|(line, _)| line);
    for &(lo_key, hi_key, magnitude, unit) in LIMIT_PAIRS {
        let (lo, hi) = (c.get(lo_key).unwrap_or(f64::NAN), c.get(hi_key).unwrap_or(f64::NAN));
        for (key, value) in [(lo_key, lo), (hi_key, hi)] {
            let line = line_of(key).unwrap_or(0);
            if !value.is_finite() {
                return Err(bad_value(file, line, key, value, "an input range bound must be a finite number"));
            }
            if magnitude && value < 0.0 {
                return Err(bad_value(file, line, key, value, "a load or pressure bound must not be negative"));
            }
        }
        if lo > hi {
            let (key, value) = if line_of(lo_key).is_some() { (lo_key, lo) } else { (hi_key, hi) };
            let (lo, hi) = (crate::units::short_number(lo), crate::units::short_number(hi));
            let allowed = format!(
                "{lo_key} ({lo} {unit}, SI) must not exceed {hi_key} ({hi} {unit}, SI); \
                 the range [{lo_key}, {hi_key}] is where the fit holds"
            );
            return Err(bad_value(file, line_of(key).unwrap_or(0), key, crate::units::short_number(value), &allowed));
        }
    }
    Ok(())
}

fn check_required(doc: &TirDocument, file: &str, version: MfVersion, c: &Coefficients) -> Result<(), TyreError> {
    let mut required = vec![
        ("UNLOADED_RADIUS", "DIMENSION", c.unloaded_radius),
        ("FNOMIN", "VERTICAL", c.fnomin),
        ("VERTICAL_STIFFNESS", "VERTICAL", c.vertical_stiffness),
        ("LONGVL", "MODEL", c.longvl),
    ];
    if version.is_mf6() {
        required.push(("NOMPRES", "OPERATING_CONDITIONS", c.nompres));
    }
    for (key, section, value) in required {
        match find(doc, key) {
            None => {
                return Err(TyreError::MissingKey { file: file.to_string(), key: key.into(), section: section.into() });
            }
            Some((line, _)) if value <= 0.0 => return Err(bad_value(file, line, key, value, "must be positive")),
            Some(_) => {}
        }
    }
    // Scale factors that divide: Fz0' = LFZO FNOMIN is the denominator of
    // the normalised load change dfz = (Fz - Fz0') / Fz0' (Pacejka eq. 4.E2a),
    // so LFZO = 0 made every force NaN.
    for key in DIVIDING_SCALES {
        if let (Some(value), Some((line, _))) = (c.get(key), find(doc, key))
            && !(value.is_finite() && value > 0.0)
        {
            let allowed =
                "must be a positive factor: it scales FNOMIN to the nominal load that divides every load term";
            return Err(bad_value(file, line, key, value, allowed));
        }
    }
    Ok(())
}

/// Scale factors the Magic Formula divides by, which must be positive:
/// LFZO (the nominal load) and the friction scales LMUX, LMUY (B = K / (C D)
/// with D = mu Fz: LMUY = 0 made the cornering forces NaN, and `ymd` with them).
const DIVIDING_SCALES: &[&str] = &["LFZO", "LMUX", "LMUY"];

#[cfg(test)]
mod tests {
    use super::*;

    fn minimal(extra: &str) -> String {
        format!(
            "[MODEL]\nFITTYP = 61\nLONGVL = 16.7\n[DIMENSION]\nUNLOADED_RADIUS = 0.3\n[OPERATING_CONDITIONS]\n\
             NOMPRES = 2e5\n[VERTICAL]\nFNOMIN = 4000\nVERTICAL_STIFFNESS = 2e5\n{extra}"
        )
    }

    /// Inverted, absurd or NaN input ranges are refused on reading, naming
    /// the file, the line and the key (they panicked in `f64::clamp` when a
    /// curve was evaluated).
    #[test]
    fn input_ranges_are_validated_on_reading() {
        let cases = [
            ("[VERTICAL_FORCE_RANGE]\nFZMIN = 5000\nFZMAX = 1000\n", 12, "FZMIN", "must not exceed FZMAX"),
            ("[SLIP_ANGLE_RANGE]\nALPMIN = 1e30\nALPMAX = 1.57\n", 12, "ALPMIN", "must not exceed ALPMAX"),
            ("[SLIP_ANGLE_RANGE]\nALPMAX = -2\n", 12, "ALPMAX", "must not exceed ALPMAX"),
            // The reader refuses NaN and infinities as numbers; a bound
            // that overflows in the unit conversion is refused here.
            ("[VERTICAL_FORCE_RANGE]\nFZMIN = NaN\n", 12, "FZMIN", "is not a number"),
            ("[LONGSLIP_RANGE]\nKPUMIN = -1\nKPUMAX = nan\n", 13, "KPUMAX", "is not a number"),
            ("[UNITS]\nPRESSURE = 'bar'\n[INFLATION_PRESSURE_RANGE]\nPRESMAX = 1e305\n", 14, "PRESMAX", "finite"),
            ("[INFLATION_PRESSURE_RANGE]\nPRESMIN = -1e5\n", 12, "PRESMIN", "negative"),
        ];
        for (extra, line, key, reason) in cases {
            let e = TyreModel::from_text(&minimal(extra), "m.tir").unwrap_err();
            let text = e.to_string();
            assert!(text.starts_with(&format!("m.tir:{line}: {key} = ")) && text.contains(reason), "{extra:?}: {text}");
        }
        // Equal bounds, and the shipped files, are fine.
        assert!(TyreModel::from_text(&minimal("[VERTICAL_FORCE_RANGE]\nFZMIN = 500\nFZMAX = 500\n"), "m").is_ok());
        for (name, text) in crate::setup::EMBEDDED_TIR_FILES {
            assert!(TyreModel::from_text(text, name).is_ok(), "{name}");
        }
    }

    #[test]
    fn absent_coefficients_take_documented_defaults() {
        let m = TyreModel::from_text(&minimal("RBX1 = 12\n"), "m.tir").unwrap();
        assert_eq!(m.version, MfVersion::Mf61);
        // mfeval's defaults, as the issue quotes them.
        assert_eq!(m.coefficients.lmuy, 1.0);
        assert_eq!(m.coefficients.lmuv, 0.0);
        assert_eq!(m.coefficients.pky4, 2.0);
        assert_eq!(m.coefficients.pcy1, 1.3);
        assert_eq!((m.coefficients.rbx2, m.coefficients.rcx1), (15.0, 1.0));
        assert_eq!((m.coefficients.rby1, m.coefficients.rby2, m.coefficients.rcy1), (10.0, 10.0, 1.0));
        assert_eq!(m.coefficients.qsy1, 0.01);
        assert_eq!(m.coefficients.fzmax, 10_000.0);
        assert_eq!(m.coefficients.inflpres, 2e5);
        // Given keys are not defaulted; absent ones are listed once, required ones never.
        assert_eq!(m.coefficients.rbx1, 12.0);
        let keys: Vec<&str> = m.defaulted.iter().map(|d| d.key.as_str()).collect();
        assert!(!keys.contains(&"RBX1") && !keys.contains(&"FNOMIN") && !keys.contains(&"PHY3"));
        assert!(keys.contains(&"RBX2") && keys.contains(&"QSY1") && keys.contains(&"INFLPRES"));
        assert_eq!(m.warnings.len(), 1);
        assert_eq!(m.warnings[0].key, ABSENT_COEFFICIENTS);
        assert!(m.warnings[0].message.contains("RBX2 = 15"), "{}", m.warnings[0].message);
        assert!(m.warnings[0].message.starts_with(&format!("{} coefficients absent", keys.len())));
    }

    #[test]
    fn missing_required_key_is_named() {
        let text = minimal("").replace("FNOMIN = 4000\n", "");
        let err = TyreModel::from_text(&text, "m.tir").unwrap_err();
        assert_eq!(
            err,
            TyreError::MissingKey { file: "m.tir".into(), key: "FNOMIN".into(), section: "VERTICAL".into() }
        );
    }

    #[test]
    fn non_positive_required_value_is_rejected() {
        let text = minimal("").replace("UNLOADED_RADIUS = 0.3", "UNLOADED_RADIUS = 0");
        let err = TyreModel::from_text(&text, "m.tir").unwrap_err();
        assert!(matches!(err, TyreError::BadValue { line: 5, ref key, .. } if key == "UNLOADED_RADIUS"), "{err:?}");
    }

    /// LFZO = 0 (or negative) is refused naming its line: it made every
    /// force NaN through dfz = (Fz - LFZO FNOMIN) / (LFZO FNOMIN).
    #[test]
    fn a_zero_nominal_load_scale_is_rejected() {
        for value in ["0", "-1"] {
            let text = minimal(&format!("[SCALING_COEFFICIENTS]\nLFZO = {value}\n"));
            let err = TyreModel::from_text(&text, "m.tir").unwrap_err();
            assert!(matches!(err, TyreError::BadValue { line: 12, ref key, .. } if key == "LFZO"), "{err:?}");
        }
        assert!(TyreModel::from_text(&minimal("[SCALING_COEFFICIENTS]\nLFZO = 0.9\n"), "m.tir").is_ok());
        let err = TyreModel::from_text(&minimal("[SCALING_COEFFICIENTS]\nLMUY = 0\n"), "m.tir").unwrap_err();
        assert!(matches!(err, TyreError::BadValue { line: 12, ref key, .. } if key == "LMUY"), "{err:?}");
    }

    #[test]
    fn text_where_a_number_is_needed_is_an_error() {
        let err = TyreModel::from_text(&minimal("PCY1 = 'abc'\n"), "m.tir").unwrap_err();
        assert!(matches!(err, TyreError::BadNumber { line: 11, ref key, .. } if key == "PCY1"), "{err:?}");
    }

    #[test]
    fn parameter_in_two_sections_is_a_duplicate() {
        let err = TyreModel::from_text(&minimal("[EXTRA]\nFNOMIN = 3000\n"), "m.tir").unwrap_err();
        assert!(matches!(err, TyreError::DuplicateKey { line: 12, first_line: 9, .. }), "{err:?}");
    }

    #[test]
    fn unknown_key_is_kept_and_warned() {
        let m = TyreModel::from_text(&minimal("MY_SPECIAL = 3\n"), "m.tir").unwrap();
        assert_eq!(m.warnings.len(), 2, "the unknown key and the absent coefficients");
        assert_eq!(m.warnings[0].key, "MY_SPECIAL");
        assert_eq!(m.warnings[0].line, 11);
        assert!(m.document.get("VERTICAL", "MY_SPECIAL").is_some());
    }

    #[test]
    fn version_from_fittyp_and_property_file_format() {
        let text = minimal("").replace("FITTYP = 61", "FITTYP = 21");
        assert_eq!(TyreModel::from_text(&text, "m").unwrap().version, MfVersion::Mf52);
        let text = minimal("").replace("FITTYP = 61", "PROPERTY_FILE_FORMAT = 'PAC2002'");
        assert_eq!(TyreModel::from_text(&text, "m").unwrap().version, MfVersion::Mf52);
        let text = minimal("").replace("FITTYP = 61", "FITTYP = 7");
        assert!(matches!(TyreModel::from_text(&text, "m"), Err(TyreError::BadValue { line: 2, .. })));
        let text = minimal("").replace("FITTYP = 61", "PROPERTY_FILE_FORMAT = 'USER'");
        assert!(matches!(TyreModel::from_text(&text, "m"), Err(TyreError::BadValue { line: 2, .. })));
    }

    #[test]
    fn units_convert_dimensional_keys_only() {
        let text = format!("[UNITS]\nLENGTH = 'mm'\nFORCE = 'kN'\n{}", minimal(""))
            .replace("UNLOADED_RADIUS = 0.3", "UNLOADED_RADIUS = 300")
            .replace("FNOMIN = 4000", "FNOMIN = 4")
            .replace("VERTICAL_STIFFNESS = 2e5", "VERTICAL_STIFFNESS = 0.2\nPDY1 = 1.1")
            .replace("LONGVL = 16.7", "LONGVL = 16700");
        let m = TyreModel::from_text(&text, "m").unwrap();
        // Exact decimal scalings: 300 mm, 4 kN, 0.2 kN/mm, 16700 mm/s; relative 1e-12 covers rounding.
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
        assert!(close(m.coefficients.unloaded_radius, 0.3));
        assert!(close(m.coefficients.fnomin, 4000.0));
        assert!(close(m.coefficients.vertical_stiffness, 2e5));
        assert!(close(m.coefficients.longvl, 16.7));
        assert_eq!(m.coefficients.pdy1, 1.1);
    }
}
