//! Reading a setup: TOML syntax, then the serde model (units and keys), then
//! the physical checks, each failure mapped to file, line, field and value.

use std::path::Path;

use super::error::{FieldError, SetupError};
use super::model::Setup;
use super::model::TyreRateSource;
use super::plausibility::implausible_values;
use super::source::SourceMap;
use super::tyre_file::{SetupOrigin, read_tyre_file};
use super::validate::{Violation, validate};
use crate::units::Stiffness;

/// The default setup compiled into the binary: the thesis's Table 3.1 car.
pub const EMBEDDED_DEFAULT: &str = include_str!("../../setups/fsae_2022.toml");
/// Name the embedded default is reported under.
pub const EMBEDDED_DEFAULT_NAME: &str = "<embedded setups/fsae_2022.toml>";

/// Read and validate the setup file at `path`.
pub fn load_setup(path: &Path) -> Result<Setup, SetupError> {
    let file = path.display().to_string();
    let text =
        std::fs::read_to_string(path).map_err(|e| SetupError::Read { file: file.clone(), reason: e.to_string() })?;
    parse_setup_at(&text, &file, &SetupOrigin::File(path.to_path_buf()))
}

/// Parse and validate setup `text` as if it were the file at path `file`
/// (which names it in errors and anchors its relative `tyre_file`s).
pub fn parse_setup(text: &str, file: &str) -> Result<Setup, SetupError> {
    parse_setup_at(text, file, &SetupOrigin::File(file.into()))
}

/// The embedded default setup, parsed.
pub fn parse_embedded_default() -> Result<Setup, SetupError> {
    parse_setup_at(EMBEDDED_DEFAULT, EMBEDDED_DEFAULT_NAME, &SetupOrigin::Embedded)
}

/// Parse and validate setup `text`; `file` names it in errors and `origin`
/// says where its relative `tyre_file`s are.
///
/// Steps: TOML syntax; the serde model (keys, units); resolution of what
/// the file leaves to other files (a missing `tyre_rate` from the tyre
/// file); the physical checks.
pub fn parse_setup_at(text: &str, file: &str, origin: &SetupOrigin) -> Result<Setup, SetupError> {
    if let Err(e) = toml_edit::Document::parse(text.to_string()) {
        let map = SourceMap::new(text);
        let line = e.span().map_or(1, |s| map.line_of(s.start));
        return Err(SetupError::Syntax { file: file.to_string(), line, reason: first_line(e.message()) });
    }
    let map = SourceMap::new(text);
    let mut setup: Setup = toml::from_str(text).map_err(|e| SetupError::Invalid(vec![serde_error(&e, &map, file)]))?;
    let unresolved = resolve_tyre_rates(&mut setup, &map, origin);
    if !unresolved.is_empty() {
        return Err(SetupError::Invalid(unresolved.into_iter().map(|v| locate(v, &map, file)).collect()));
    }
    let violations = validate(&setup);
    if violations.is_empty() {
        return Ok(setup);
    }
    // A refused setup often has one cause elsewhere (`cg_height = "0.28 mm"`
    // puts both roll centres above the CG): name each implausible value
    // first, as the probable cause of the violations after it.
    let causes = implausible_values(&setup)
        .into_iter()
        .filter(|w| !violations.iter().any(|v| v.field == w.field))
        .map(|w| Violation {
            reason: format!(
                "outside the plausible range for a car, {} to {}: check the value and its unit \
                 (the errors after this line may follow from it)",
                w.low, w.high
            ),
            field: w.field,
            value: w.value,
        })
        .collect::<Vec<_>>();
    Err(SetupError::Invalid(causes.into_iter().chain(violations).map(|v| locate(v, &map, file)).collect()))
}

/// Fill each axle's absent `tyre_rate` with its tyre file's
/// `VERTICAL_STIFFNESS` (the MF-Tyre vertical stiffness at FNOMIN and
/// NOMPRES). A rate given in the file is kept as it is; an axle with neither
/// is a violation, as is a tyre file that cannot be read or has no positive
/// stiffness.
fn resolve_tyre_rates(setup: &mut Setup, map: &SourceMap, origin: &SetupOrigin) -> Vec<Violation> {
    let mut violations = Vec::new();
    for (name, axle) in [("front", &mut setup.front), ("rear", &mut setup.rear)] {
        if map.raw_value(&format!("{name}.tyre_rate")).is_some() {
            axle.tyre_rate_source = TyreRateSource::Setup;
            continue;
        }
        let Some(relative) = axle.tyre_file.clone() else {
            violations.push(Violation {
                field: format!("{name}.tyre_rate"),
                value: "(missing)".into(),
                reason: "required unless the axle names a tyre_file (whose VERTICAL_STIFFNESS is then used)".into(),
            });
            continue;
        };
        let field = format!("{name}.tyre_file");
        match read_tyre_file(origin, &relative) {
            Err(e) => violations.push(Violation {
                field,
                value: relative,
                reason: format!("tyre_rate is not given, so it is read from {}, which failed: {}", e.path, e.reason),
            }),
            Ok(model) => {
                let rate = model.vertical_stiffness().nominal_rate;
                if rate.is_finite() && rate > 0.0 {
                    axle.tyre_rate = Stiffness::new(rate);
                    axle.tyre_rate_source = TyreRateSource::TyreFile;
                } else {
                    violations.push(Violation {
                        field,
                        value: relative,
                        reason: format!(
                            "tyre_rate is not given and the file's VERTICAL_STIFFNESS is {rate} N/m; \
                             give tyre_rate or a file with a positive VERTICAL_STIFFNESS"
                        ),
                    });
                }
            }
        }
    }
    violations
}

fn first_line(message: &str) -> String {
    message.lines().next().unwrap_or("").trim().to_string()
}

/// Turn a physical-check violation into a located field error.
fn locate(v: Violation, map: &SourceMap, file: &str) -> FieldError {
    FieldError {
        file: file.to_string(),
        line: map.line_of_path(&v.field).unwrap_or(1),
        value: map.raw_value(&v.field).map_or_else(|| v.value.clone(), str::to_string),
        field: v.field,
        reason: v.reason,
    }
}

/// Turn a serde error (unknown key, missing key, wrong unit) into a located
/// field error.
fn serde_error(e: &toml::de::Error, map: &SourceMap, file: &str) -> FieldError {
    let message = first_line(e.message());
    let span = e.span().unwrap_or(0..0);
    let line = map.line_of(span.start);
    let text = map.line_text(line);
    let at = map.path_at(&span).unwrap_or_default();
    if at.is_empty()
        && let Some(header) = text.strip_prefix("[[").and_then(|t| t.split("]]").next())
    {
        // An array-of-tables header: toml gives no key path for it. Where
        // the setup has that table, the brackets are wrong; where it has
        // none, the name is.
        let reason = match between(&message, "unknown field `", "`") {
            Some(name) => unknown_key_reason(name, &message),
            None => {
                format!("a [[...]] header makes a list of tables, but `{0}` is one table: write [{0}]", header.trim())
            }
        };
        return FieldError {
            file: file.into(),
            line,
            field: header.trim().to_string(),
            value: text.to_string(),
            reason,
        };
    }
    if let Some(name) = between(&message, "missing field `", "`") {
        let field = missing_field_path(&at, name);
        return FieldError { file: file.into(), line, field, value: "(missing)".into(), reason: "required".into() };
    }
    if let Some(name) = between(&message, "unknown field `", "`") {
        let field = if at.ends_with(name) || at.is_empty() { at.clone() } else { format!("{at}.{name}") };
        let reason = unknown_key_reason(name, &message);
        let value = map.raw_value(&field).map_or_else(|| name.to_string(), str::to_string);
        return FieldError { file: file.into(), line, field, value, reason };
    }
    if let Some(name) = between(&message, "unknown variant `", "`") {
        let allowed = message.split_once(", expected ").map_or(String::new(), |(_, rest)| rest.to_string());
        return FieldError {
            file: file.into(),
            line,
            field: at,
            value: name.to_string(),
            reason: format!("unknown layout; allowed: {allowed}"),
        };
    }
    let value = map.raw_value(&at).unwrap_or("").to_string();
    let reason = message.strip_prefix(&format!("{value}: ")).unwrap_or(&message).to_string();
    FieldError { file: file.into(), line, field: at, value, reason }
}

/// Why the unknown key `name` is refused, from serde's `message`: the
/// nearest allowed key when one is close, and the allowed keys.
fn unknown_key_reason(name: &str, message: &str) -> String {
    let allowed = message.split_once(", expected ").map_or(String::new(), |(_, rest)| rest.to_string());
    let suggestion = closest_key(name, &allowed).map_or(String::new(), |k| format!("did you mean `{k}`? "));
    if allowed.is_empty() { "unknown key".to_string() } else { format!("unknown key; {suggestion}allowed: {allowed}") }
}

/// The dotted path of a missing key `name` reported at key path `at`.
///
/// toml reports a table's missing key at the span that opened the table;
/// a table opened only implicitly (its `[front]` header deleted, its
/// `[front.tyre_scaling]` kept) is reported at the sub-table's header, so
/// `at` may name a sub-table. The key belongs to the deepest prefix of
/// `at` under which the embedded default setup has it (`front.track`, not
/// `front.tyre_scaling.track`); `at` itself when the default has no such
/// key (a corner-layout key, say).
fn missing_field_path(at: &str, name: &str) -> String {
    if at.is_empty() {
        return name.to_string();
    }
    let default = SourceMap::new(EMBEDDED_DEFAULT);
    let mut prefix = at;
    loop {
        let candidate = format!("{prefix}.{name}");
        if default.raw_value(&candidate).is_some() {
            return candidate;
        }
        match prefix.rfind('.') {
            Some(i) => prefix = &prefix[..i],
            None => break,
        }
    }
    if default.raw_value(name).is_some() {
        return name.to_string();
    }
    format!("{at}.{name}")
}

/// The allowed key nearest to a misspelt `name` (at most two edits), from
/// serde's list "`a`, `b`, ...".
fn closest_key<'a>(name: &str, allowed: &'a str) -> Option<&'a str> {
    allowed
        .split('`')
        .skip(1)
        .step_by(2)
        .map(|k| (edit_distance(name, k), k))
        .filter(|(d, _)| *d <= 2)
        .min_by_key(|(d, _)| *d)
        .map(|(_, k)| k)
}

/// Levenshtein distance between `a` and `b` (single-character inserts,
/// deletes and substitutions).
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let next = (row[j + 1] + 1).min(row[j] + 1).min(diagonal + usize::from(ca != *cb));
            diagonal = row[j + 1];
            row[j + 1] = next;
        }
    }
    row[b.len()]
}

fn between<'a>(text: &'a str, start: &str, end: &str) -> Option<&'a str> {
    let rest = &text[text.find(start)? + start.len()..];
    Some(&rest[..rest.find(end)?])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_default_parses() {
        let setup = parse_embedded_default().unwrap();
        assert!((setup.mass.total.si() - 208.0).abs() < 1e-12);
    }

    fn error_for(edit: (&str, &str)) -> FieldError {
        let text = EMBEDDED_DEFAULT.replacen(edit.0, edit.1, 1);
        assert_ne!(text, EMBEDDED_DEFAULT, "edit {edit:?} did not apply");
        match parse_setup(&text, "t.toml") {
            Err(SetupError::Invalid(errors)) => errors[0].clone(),
            other => panic!("expected a field error, got {other:?}"),
        }
    }

    /// `cg_height = "0.28 mm"` was reported only as errors on the two
    /// roll-centre lines; the implausible CG height comes first.
    #[test]
    fn an_implausible_value_is_named_before_the_errors_it_causes() {
        let text = EMBEDDED_DEFAULT.replacen("cg_height = \"0.28 m\"", "cg_height = \"0.28 mm\"", 1);
        let Err(SetupError::Invalid(errors)) = parse_setup(&text, "t.toml") else { panic!("refused") };
        assert_eq!(errors[0].field, "mass.cg_height", "{errors:?}");
        assert_eq!(errors[0].value, "\"0.28 mm\"");
        assert!(
            errors[0].reason.contains("plausible range") && errors[0].reason.contains("100 mm to 1500 mm"),
            "{}",
            errors[0].reason
        );
        assert!(errors[1..].iter().any(|e| e.field.contains("roll_centre_height")), "{errors:?}");
    }

    #[test]
    fn wrong_unit_names_field_line_and_value() {
        let e = error_for(("heave_spring = \"20 N/mm\"", "heave_spring = \"20 kg\""));
        assert_eq!(e.field, "front.suspension.decoupled.heave_spring");
        assert_eq!(e.value, "\"20 kg\"");
        assert!(e.reason.contains("stiffness") && e.reason.contains("N/mm"), "{}", e.reason);
        let line = EMBEDDED_DEFAULT.lines().position(|l| l.starts_with("heave_spring")).unwrap() + 1;
        assert_eq!(e.line, line);
    }

    /// Deleting the `[front]` header reported `front.tyre_scaling.track`
    /// (or `front.alignment.track`) missing; the key is `front.track`.
    #[test]
    fn a_deleted_table_header_names_the_real_missing_key() {
        let text = EMBEDDED_DEFAULT.replacen("\n[front]\n", "\n", 1);
        let Err(SetupError::Invalid(errors)) = parse_setup(&text, "t.toml") else { panic!("refused") };
        assert_eq!(errors[0].field, "front.track", "{errors:?}");
        assert_eq!(errors[0].value, "(missing)");
    }

    /// A `[[mass]]` header reported an empty key path (`t.toml:24:  = : ...`).
    #[test]
    fn an_array_of_tables_header_is_named() {
        let e = error_for(("\n[mass]\n", "\n[[mass]]\n"));
        assert_eq!(e.field, "mass");
        assert_eq!(e.value, "[[mass]]");
        assert!(e.reason.contains("write [mass]"), "{}", e.reason);
    }

    /// A `[[table]]` header naming no table of a setup is an unknown key
    /// (it was told "`table` is one table: write [table]", and `[table]`
    /// is then refused as unknown); a misspelt one gets the nearest name.
    #[test]
    fn an_unknown_array_of_tables_header_is_an_unknown_key() {
        let e = error_for(("\n[geometry]\n", "\n[[table]]\nx = 1\n\n[geometry]\n"));
        assert_eq!((e.field.as_str(), e.value.as_str()), ("table", "[[table]]"));
        assert!(e.reason.starts_with("unknown key") && !e.reason.contains("one table"), "{}", e.reason);
        assert!(e.reason.contains("`geometry`"), "lists the allowed keys: {}", e.reason);
        let e = error_for(("\n[geometry]\n", "\n[[geometri]]\nx = 1\n\n[geometry]\n"));
        assert!(e.reason.contains("did you mean `geometry`?"), "{}", e.reason);
    }

    /// A misspelt key printed `heave_sprng = heave_sprng`: the value is the
    /// value written, and the nearest allowed key is suggested.
    #[test]
    fn a_misspelt_key_shows_its_value_and_the_nearest_key() {
        let e = error_for(("heave_spring = \"20 N/mm\"", "heave_sprng = \"20 N/mm\""));
        assert_eq!(e.field, "front.suspension.decoupled.heave_sprng");
        assert_eq!(e.value, "\"20 N/mm\"");
        assert!(e.reason.contains("did you mean `heave_spring`?"), "{}", e.reason);
        assert_eq!(edit_distance("heave_sprng", "heave_spring"), 1);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(closest_key("zzzzzz", "`heave_spring`, `roll_spring`"), None);
    }

    /// Free text that reads as a number that is not finite is refused at
    /// the field (the fuzz harness's `tyre_set = "set NaN"` stopped the
    /// sheet at the output guard with an internal error); a word that only
    /// contains the letters (`Nankang`, `info`) stands.
    #[test]
    fn free_text_that_reads_as_a_non_finite_number_is_refused() {
        for (text, value) in [("NaN racer", "\"NaN racer\""), ("set inf", "\"set inf\""), ("Infinity", "\"Infinity\"")]
        {
            let e = error_for(("name = \"FSAE 2022 (thesis Table 3.1)\"", &format!("name = \"{text}\"")));
            assert_eq!((e.field.as_str(), e.value.as_str()), ("car.name", value));
            assert!(e.reason.contains("may not hold NaN, inf or infinity as a word"), "{}", e.reason);
        }
        let text = EMBEDDED_DEFAULT.replacen("name = \"FSAE 2022 (thesis Table 3.1)\"", "name = \"Nankang info\"", 1);
        assert!(parse_setup(&text, "x.toml").is_ok());
    }

    /// VERTICAL_STIFFNESS of a shipped file read straight from its text
    /// (SI units in these files), independent of the `.tir` reader.
    fn file_vertical_stiffness(name: &str) -> f64 {
        let (_, text) = super::super::tyre_file::EMBEDDED_TIR_FILES.iter().find(|(n, _)| n.ends_with(name)).unwrap();
        let line = text.lines().find(|l| l.trim_start().starts_with("VERTICAL_STIFFNESS")).unwrap();
        line.split('=').nth(1).unwrap().split('$').next().unwrap().trim().parse().unwrap()
    }

    fn without_tyre_rates(text: &str) -> String {
        text.lines().filter(|l| !l.starts_with("tyre_rate")).collect::<Vec<_>>().join("\n")
    }

    #[test]
    fn absent_tyre_rate_is_the_tyre_files_vertical_stiffness() {
        let text = without_tyre_rates(EMBEDDED_DEFAULT);
        let setup = parse_setup_at(&text, "t", &SetupOrigin::Embedded).unwrap();
        let expected = file_vertical_stiffness("FSAE_Defaults.tir");
        assert_eq!(expected, 200_000.0);
        for axle in [&setup.front, &setup.rear] {
            assert_eq!(axle.tyre_rate.si(), expected);
            assert_eq!(axle.tyre_rate_source, TyreRateSource::TyreFile);
        }
    }

    #[test]
    fn a_given_tyre_rate_wins_over_the_file() {
        let setup = parse_embedded_default().unwrap();
        assert_eq!(setup.front.tyre_rate.si(), 100_000.0, "Table 3.1");
        assert_eq!(setup.front.tyre_rate_source, TyreRateSource::Setup);
    }

    #[test]
    fn neither_rate_nor_file_is_a_located_error() {
        let text = without_tyre_rates(EMBEDDED_DEFAULT).replace("tyre_file = ", "# tyre_file = ");
        let Err(SetupError::Invalid(errors)) = parse_setup(&text, "t") else { panic!("expected an error") };
        assert_eq!(errors.len(), 2, "{errors:?}");
        assert_eq!(errors[0].field, "front.tyre_rate");
        assert_eq!(errors[0].value, "(missing)");
        assert_eq!(text.lines().nth(errors[0].line - 1), Some("[front]"));
    }

    /// Catalogue, click-map and scenario checks, located on the line of the
    /// key (an array element on its array's line) with the value as read.
    #[test]
    fn catalogue_click_map_and_scenario_errors_name_field_line_and_value() {
        let line_of = |text: &str, start: &str| text.lines().position(|l| l.starts_with(start)).unwrap() + 1;
        let edit = ("step = \"2.5 N/mm\"", "rates = [\"20 N/mm\", \"20 N/mm\"]");
        let e = error_for(edit);
        assert_eq!((e.field.as_str(), e.value.as_str()), ("front.spring_catalogue.rates[1]", "20 N/mm"));
        assert_eq!(e.line, line_of(&EMBEDDED_DEFAULT.replacen(edit.0, edit.1, 1), "rates ="));
        let e = error_for(("click_0 = \"300 N s/m\"", "click_0 = \"-300 N s/m\""));
        assert_eq!((e.field.as_str(), e.value.as_str()), ("front.dampers.heave.click_map.click_0", "\"-300 N s/m\""));
        assert_eq!(e.line, line_of(EMBEDDED_DEFAULT, "click_0 ="));
        let e = error_for(("last_click = 25", "last_click = 0"));
        assert_eq!((e.field.as_str(), e.value.as_str()), ("front.dampers.heave.click_map.last_click", "0"));
        let e = error_for(("ratio = 0.05", "ratio = 0.05\ncoefficients = [\"300 N s/m\", \"320 N s/m\"]"));
        assert!(e.field.starts_with("front.dampers.heave.click_map") && e.reason.contains("not both"), "{e}");
        let e = error_for(("[steering]", "[scenario]\nname = \"r\"\ngd_n0 = -1e-6\nspeed = \"60 km/h\"\n\n[steering]"));
        assert_eq!((e.field.as_str(), e.value.as_str()), ("scenario.gd_n0", "-1e-6"));
        let e = error_for(("[steering]", "[scenario]\nname = \"r\"\nclass = \"B\"\n\n[steering]"));
        assert_eq!((e.field.as_str(), e.value.as_str()), ("scenario.speed", "(missing)"));
    }

    /// A damper entry with only a click map is accepted and leaves the
    /// damper linear; one with nothing is still refused.
    #[test]
    fn a_click_map_may_stand_alone_but_an_empty_damper_entry_may_not() {
        let setup = parse_embedded_default().unwrap();
        let heave = setup.front.dampers.as_ref().and_then(|d| d.heave.as_ref()).unwrap();
        assert!(heave.click_map.is_some() && !heave.has_curve());
        let start = EMBEDDED_DEFAULT.find("[front.dampers.heave.click_map]").unwrap();
        let end = EMBEDDED_DEFAULT.find("[front.dampers.roll.click_map]").unwrap();
        let e = error_for((&EMBEDDED_DEFAULT[start..end], "[front.dampers.heave]\nclicks = { ls = 3 }\n\n"));
        assert_eq!(e.field, "front.dampers.heave");
        assert!(e.reason.contains("click_map"), "{e}");
    }

    #[test]
    fn unknown_and_missing_keys_are_named() {
        let e = error_for(("wheelbase =", "wheelbase_typo ="));
        assert!(e.field == "geometry.wheelbase_typo" || e.field == "geometry.wheelbase", "{e}");
    }
}
