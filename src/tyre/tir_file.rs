//! Lexical reader of ADAMS/TNO tyre property files (`.tir`).
//!
//! The format (MSC ADAMS tyre property file, as written by TNO MF-Tyre,
//! OptimumTire, mfeval and Project Chrono) is line based:
//!
//! - `[SECTION]` opens a section (`[MDI_HEADER]`, `[UNITS]`, `[MODEL]`, ...);
//! - `KEY = value` gives a value: a number (`0.3135`, `-3.7604e-005`,
//!   Fortran `1.0D-3`) or a quoted string (`'PAC2002'`, `"meter"`);
//! - `$` and `!` start a comment, alone on a line or after a value
//!   (outside quotes);
//! - table sections such as `[SHAPE]` hold a `{column names}` line and rows of
//!   numbers.
//!
//! Keys are case-insensitive (stored upper case). A key given twice in one
//! section, a malformed number or a line of any other shape is an error
//! naming the file and line. This module only reads; [`super::model`] gives
//! the keys their meaning.

use super::TyreError;

/// A value on the right of `=`.
#[derive(Debug, Clone, PartialEq)]
pub enum TirValue {
    /// A number, exactly as written (no unit conversion yet).
    Number(f64),
    /// A quoted string (quotes removed) or a bare word such as `YES`.
    Text(String),
}

/// One `KEY = value` line.
#[derive(Debug, Clone, PartialEq)]
pub struct TirEntry {
    /// Section the key is in, upper case, without brackets ("" before the first section).
    pub section: String,
    /// Key, upper case.
    pub key: String,
    /// The value as written, in the file's units (see [`super::TirUnits`]).
    pub value: TirValue,
    /// 1-based line number in the file.
    pub line: usize,
}

/// One row of a table section (e.g. `[SHAPE]`).
#[derive(Debug, Clone, PartialEq)]
pub struct TirTableRow {
    /// Section the row is in, upper case, without brackets.
    pub section: String,
    /// The row's numbers, left to right, as written (no unit conversion).
    pub values: Vec<f64>,
    /// 1-based line number in the file.
    pub line: usize,
}

/// A property file read into entries, in file order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TirDocument {
    /// Name used in messages (path or label).
    pub file: String,
    /// Every `KEY = value` line, in file order.
    pub entries: Vec<TirEntry>,
    /// Every row of numbers of a table section, in file order.
    pub table_rows: Vec<TirTableRow>,
}

impl TirDocument {
    /// The entry for `key` (upper case) in `section`, if present.
    pub fn get(&self, section: &str, key: &str) -> Option<&TirEntry> {
        self.entries.iter().find(|e| e.section == section && e.key == key)
    }
}

/// How [`decode`] read a property file's bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Encoding {
    /// UTF-8 (ASCII included), with or without a byte-order mark.
    Utf8,
    /// Not UTF-8: read as Windows-1252.
    Windows1252,
}

/// Windows-1252's characters for the bytes 0x80-0x9F (where it differs
/// from Latin-1, whose C1 controls could act on a terminal); the five
/// unassigned bytes read as U+FFFD (Microsoft's code page 1252, as
/// Python's `cp1252` codec decodes it).
const WINDOWS_1252_HIGH: [char; 32] = [
    '\u{20ac}', '\u{fffd}', '\u{201a}', '\u{0192}', '\u{201e}', '\u{2026}', '\u{2020}', '\u{2021}', '\u{02c6}',
    '\u{2030}', '\u{0160}', '\u{2039}', '\u{0152}', '\u{fffd}', '\u{017d}', '\u{fffd}', '\u{fffd}', '\u{2018}',
    '\u{2019}', '\u{201c}', '\u{201d}', '\u{2022}', '\u{2013}', '\u{2014}', '\u{02dc}', '\u{2122}', '\u{0161}',
    '\u{203a}', '\u{0153}', '\u{fffd}', '\u{017e}', '\u{0178}',
];

/// The text of a property file's bytes: UTF-8 as it is (a leading
/// byte-order mark dropped); otherwise read as Windows-1252 (Latin-1 with
/// its 0x80-0x9F punctuation). Files written on Windows carry a degree
/// sign or a `µ` in a comment or the header as one such byte; keys and
/// numbers are ASCII, which every one of these encodings reads alike, so
/// such a file is read, not refused. A UTF-16 file (a `FF FE` or `FE FF`
/// mark) or one holding NUL bytes is none of these: the reason is given.
pub fn decode(bytes: &[u8]) -> Result<(std::borrow::Cow<'_, str>, Encoding), &'static str> {
    if bytes.starts_with(b"\xff\xfe") || bytes.starts_with(b"\xfe\xff") {
        return Err("the file is UTF-16; save it as UTF-8 (or ASCII)");
    }
    if bytes.contains(&0) {
        return Err("the file holds NUL bytes: not a text file (or UTF-16 without its mark); save it as UTF-8");
    }
    // A UTF-8 byte-order mark goes first, so a Windows-1252 body after one does not read it as `ï»¿`.
    let bytes = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    Ok(match std::str::from_utf8(bytes) {
        Ok(text) => (std::borrow::Cow::Borrowed(text), Encoding::Utf8),
        Err(_) => {
            let text =
                bytes
                    .iter()
                    .map(|&b| {
                        if (0x80..0xa0).contains(&b) { WINDOWS_1252_HIGH[usize::from(b - 0x80)] } else { char::from(b) }
                    })
                    .collect();
            (std::borrow::Cow::Owned(text), Encoding::Windows1252)
        }
    })
}

/// Read the text of a property file. `file` names it in error messages.
/// A leading byte-order mark (as Windows editors write) is skipped.
pub fn parse(text: &str, file: &str) -> Result<TirDocument, TyreError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut doc = TirDocument { file: file.to_string(), ..TirDocument::default() };
    let mut section = String::new();
    for (index, raw) in text.lines().enumerate() {
        let line = index + 1;
        let content = strip_comment(raw).trim();
        if content.is_empty() {
            continue;
        }
        let syntax = |reason: &str| TyreError::Syntax {
            file: file.to_string(),
            line,
            text: raw.trim().to_string(),
            reason: reason.to_string(),
        };
        if let Some(rest) = content.strip_prefix('[') {
            let name = rest.strip_suffix(']').ok_or_else(|| syntax("section header without closing `]`"))?;
            if !is_identifier(name.trim()) {
                return Err(syntax("section name must be letters, digits and `_`"));
            }
            section = name.trim().to_ascii_uppercase();
            continue;
        }
        if content.starts_with('{') {
            // Column names of a table section, e.g. `{radial width}`.
            if !content.ends_with('}') {
                return Err(syntax("table header without closing `}`"));
            }
            continue;
        }
        if let Some((key, value)) = content.split_once('=') {
            let key = key.trim();
            if !is_identifier(key) {
                return Err(syntax("expected KEY = value with a key of letters, digits and `_`"));
            }
            let key = key.to_ascii_uppercase();
            let value = parse_value(value.trim()).map_err(|reason| match reason {
                ValueError::Number(text) => {
                    TyreError::BadNumber { file: file.to_string(), line, key: key.clone(), value: text }
                }
                ValueError::Syntax(reason) => syntax(reason),
            })?;
            if let Some(first) = doc.get(&section, &key) {
                return Err(TyreError::DuplicateKey { file: file.to_string(), line, key, first_line: first.line });
            }
            doc.entries.push(TirEntry { section: section.clone(), key, value, line });
            continue;
        }
        let numbers: Result<Vec<f64>, _> = content.split_whitespace().map(parse_number).collect();
        match numbers {
            Ok(values) => doc.table_rows.push(TirTableRow { section: section.clone(), values, line }),
            Err(_) => return Err(syntax("expected `[SECTION]`, `KEY = value`, a comment or a row of numbers")),
        }
    }
    Ok(doc)
}

enum ValueError {
    Number(String),
    Syntax(&'static str),
}

fn parse_value(text: &str) -> Result<TirValue, ValueError> {
    if text.is_empty() {
        return Err(ValueError::Syntax("missing value after `=`"));
    }
    let first = text.chars().next().unwrap_or(' ');
    if first == '\'' || first == '"' {
        let inner = &text[1..];
        return match inner.find(first) {
            Some(end) if inner[end + 1..].trim().is_empty() => Ok(TirValue::Text(inner[..end].trim().to_string())),
            Some(_) => Err(ValueError::Syntax("text after the closing quote")),
            None => Err(ValueError::Syntax("unterminated quoted string")),
        };
    }
    if first.is_ascii_digit() || first == '-' || first == '+' || first == '.' {
        return parse_number(text).map(TirValue::Number).map_err(|_| ValueError::Number(text.to_string()));
    }
    if text.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return Ok(TirValue::Text(text.to_string()));
    }
    Err(ValueError::Number(text.to_string()))
}

/// A number as written in property files, accepting a Fortran `D` exponent.
fn parse_number(text: &str) -> Result<f64, std::num::ParseFloatError> {
    let normalised = text.replace(['D', 'd'], "E");
    let value: f64 = normalised.parse()?;
    if value.is_finite() { Ok(value) } else { "not finite".parse::<f64>() }
}

/// The line without its `$` or `!` comment (outside quotes).
fn strip_comment(line: &str) -> &str {
    let mut quote: Option<char> = None;
    for (i, c) in line.char_indices() {
        match (quote, c) {
            (None, '$' | '!') => return &line[..i],
            (None, '\'' | '"') => quote = Some(c),
            (Some(q), _) if c == q => quote = None,
            _ => {}
        }
    }
    line
}

fn is_identifier(text: &str) -> bool {
    let mut chars = text.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_values_comments_and_case() {
        let text = "$ header\n[Model]\nfittyp = 61 $Magic Formula\nTYRESIDE = 'Left' ! side\n\
                    PEX4 = -3.7604e-005\nPHX1 = 8.731E-5\nQ = 1.5D-3\nMESSAGES = YES\n";
        let doc = parse(text, "t.tir").unwrap();
        assert_eq!(doc.get("MODEL", "FITTYP").unwrap().value, TirValue::Number(61.0));
        assert_eq!(doc.get("MODEL", "TYRESIDE").unwrap().value, TirValue::Text("Left".into()));
        assert_eq!(doc.get("MODEL", "PEX4").unwrap().value, TirValue::Number(-3.7604e-5));
        assert_eq!(doc.get("MODEL", "PHX1").unwrap().value, TirValue::Number(8.731e-5));
        assert_eq!(doc.get("MODEL", "Q").unwrap().value, TirValue::Number(1.5e-3));
        assert_eq!(doc.get("MODEL", "MESSAGES").unwrap().value, TirValue::Text("YES".into()));
        assert_eq!(doc.get("MODEL", "PEX4").unwrap().line, 5);
    }

    #[test]
    fn comment_characters_inside_quotes_are_kept() {
        let doc = parse("[A]\nNAME = 'a$b!c' $ comment\n", "t").unwrap();
        assert_eq!(doc.get("A", "NAME").unwrap().value, TirValue::Text("a$b!c".into()));
    }

    #[test]
    fn a_byte_order_mark_is_skipped_and_other_bytes_are_read_as_windows_1252() {
        let doc = parse("\u{feff}[A]\nB = 1\n", "t").unwrap();
        assert_eq!(doc.get("A", "B").unwrap().value, TirValue::Number(1.0));
        let (text, encoding) = decode(b"[A]\nB = 1 $ 2\xb0 camber \x96 \x80\x81\nNAME = 'M\xfcller'\n").unwrap();
        assert_eq!(encoding, Encoding::Windows1252);
        assert_eq!(text, "[A]\nB = 1 $ 2\u{b0} camber \u{2013} \u{20ac}\u{fffd}\nNAME = 'M\u{fc}ller'\n");
        let doc = parse(&text, "t").unwrap();
        assert_eq!(doc.get("A", "NAME").unwrap().value, TirValue::Text("M\u{fc}ller".into()));
        assert_eq!(decode("B = 1 $ 2\u{b0}".as_bytes()).unwrap(), ("B = 1 $ 2\u{b0}".into(), Encoding::Utf8));
        assert_eq!(decode(b"\xef\xbb\xbfB = 1 $ 2\xb0").unwrap(), ("B = 1 $ 2\u{b0}".into(), Encoding::Windows1252));
        // Every byte maps to one character, none of them a C1 control.
        let all: Vec<u8> = (1..=255).collect();
        let (text, _) = decode(&all).unwrap();
        assert_eq!(text.chars().count(), 255);
        assert!(text.chars().all(|c| !('\u{80}'..'\u{a0}').contains(&c)));
    }

    #[test]
    fn utf16_and_nul_bytes_are_refused_with_the_reason() {
        assert!(decode(b"\xff\xfe[\0A\0]\0").unwrap_err().contains("UTF-16"));
        assert!(decode(b"\xfe\xff\0[\0A\0]").unwrap_err().contains("UTF-16"));
        assert!(decode(b"[A]\nB = 1\0\n").unwrap_err().contains("NUL"));
    }

    #[test]
    fn table_rows_are_kept() {
        let doc = parse("[SHAPE]\n{radial width}\n 1.0 0.0\n 0.9 1.0\n", "t").unwrap();
        assert_eq!(doc.table_rows.len(), 2);
        assert_eq!(doc.table_rows[1].values, vec![0.9, 1.0]);
    }

    #[test]
    fn malformed_number_names_line_and_key() {
        let err = parse("[A]\nB = 1\nFNOMIN = 4.5.6\n", "x.tir").unwrap_err();
        assert_eq!(
            err,
            TyreError::BadNumber { file: "x.tir".into(), line: 3, key: "FNOMIN".into(), value: "4.5.6".into() }
        );
    }

    #[test]
    fn duplicate_key_names_both_lines() {
        let err = parse("[A]\nB = 1\nb = 2\n", "x.tir").unwrap_err();
        assert_eq!(err, TyreError::DuplicateKey { file: "x.tir".into(), line: 3, key: "B".into(), first_line: 2 });
    }

    #[test]
    fn same_key_in_two_sections_is_allowed_here() {
        let doc = parse("[UNITS]\nMASS = 'kg'\n[INERTIA]\nMASS = 9.3\n", "t").unwrap();
        assert_eq!(doc.entries.len(), 2);
    }

    #[test]
    fn garbage_line_is_a_syntax_error() {
        let err = parse("[A]\nthis is not a line\n", "x.tir").unwrap_err();
        assert!(matches!(err, TyreError::Syntax { line: 2, .. }), "{err:?}");
        let err = parse("[A]\nB = 'open\n", "x.tir").unwrap_err();
        assert!(matches!(err, TyreError::Syntax { line: 2, .. }), "{err:?}");
    }
}
