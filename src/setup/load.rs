//! Reading a setup: TOML syntax, then the serde model (units and keys), then
//! the physical checks, each failure mapped to file, line, field and value.

use std::path::Path;

use super::error::{FieldError, SetupError};
use super::model::Setup;
use super::source::SourceMap;
use super::validate::{Violation, validate};

/// The default setup compiled into the binary: the thesis's Table 3.1 car.
pub const EMBEDDED_DEFAULT: &str = include_str!("../../setups/fsae_2022.toml");
/// Name the embedded default is reported under.
pub const EMBEDDED_DEFAULT_NAME: &str = "<embedded setups/fsae_2022.toml>";

/// Read and validate the setup file at `path`.
pub fn load_setup(path: &Path) -> Result<Setup, SetupError> {
    let file = path.display().to_string();
    let text =
        std::fs::read_to_string(path).map_err(|e| SetupError::Read { file: file.clone(), reason: e.to_string() })?;
    parse_setup(&text, &file)
}

/// Parse and validate setup `text`; `file` names it in errors.
pub fn parse_setup(text: &str, file: &str) -> Result<Setup, SetupError> {
    if let Err(e) = toml_edit::Document::parse(text.to_string()) {
        let map = SourceMap::new(text);
        let line = e.span().map_or(1, |s| map.line_of(s.start));
        return Err(SetupError::Syntax { file: file.to_string(), line, reason: first_line(e.message()) });
    }
    let map = SourceMap::new(text);
    let setup: Setup = toml::from_str(text).map_err(|e| SetupError::Invalid(vec![serde_error(&e, &map, file)]))?;
    let violations = validate(&setup);
    if violations.is_empty() {
        Ok(setup)
    } else {
        Err(SetupError::Invalid(violations.into_iter().map(|v| locate(v, &map, file)).collect()))
    }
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
    let at = map.path_at(&span).unwrap_or_default();
    if let Some(name) = between(&message, "missing field `", "`") {
        let field = if at.is_empty() { name.to_string() } else { format!("{at}.{name}") };
        return FieldError { file: file.into(), line, field, value: "(missing)".into(), reason: "required".into() };
    }
    if let Some(name) = between(&message, "unknown field `", "`") {
        let field = if at.ends_with(name) || at.is_empty() { at.clone() } else { format!("{at}.{name}") };
        let allowed = message.split_once(", expected ").map_or(String::new(), |(_, rest)| rest.to_string());
        let reason =
            if allowed.is_empty() { "unknown key".to_string() } else { format!("unknown key; allowed: {allowed}") };
        return FieldError { file: file.into(), line, field, value: name.to_string(), reason };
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

fn between<'a>(text: &'a str, start: &str, end: &str) -> Option<&'a str> {
    let rest = &text[text.find(start)? + start.len()..];
    Some(&rest[..rest.find(end)?])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_default_parses() {
        let setup = parse_setup(EMBEDDED_DEFAULT, EMBEDDED_DEFAULT_NAME).unwrap();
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

    #[test]
    fn wrong_unit_names_field_line_and_value() {
        let e = error_for(("heave_spring = \"20 N/mm\"", "heave_spring = \"20 kg\""));
        assert_eq!(e.field, "front.suspension.decoupled.heave_spring");
        assert_eq!(e.value, "\"20 kg\"");
        assert!(e.reason.contains("stiffness") && e.reason.contains("N/mm"), "{}", e.reason);
        let line = EMBEDDED_DEFAULT.lines().position(|l| l.starts_with("heave_spring")).unwrap() + 1;
        assert_eq!(e.line, line);
    }

    #[test]
    fn unknown_and_missing_keys_are_named() {
        let e = error_for(("wheelbase =", "wheelbase_typo ="));
        assert!(e.field == "geometry.wheelbase_typo" || e.field == "geometry.wheelbase", "{e}");
    }
}
