//! An editable setup: the parsed [`Setup`] together with its TOML text as a
//! `toml_edit` document, so edits (TUI, `springs --write`, `optimise --out`)
//! keep the file's comments and layout. Every edit is validated by parsing
//! the edited text again; a refused edit leaves the document unchanged.

use std::path::Path;

use toml_edit::{DocumentMut, Item, Value};

use super::error::SetupError;
use super::load::{EMBEDDED_DEFAULT, EMBEDDED_DEFAULT_NAME, parse_setup_at};
use super::model::Setup;
use super::tyre_file::SetupOrigin;
use crate::units::{Dimension, format_display};

/// A setup file being edited.
#[derive(Debug, Clone)]
pub struct SetupDocument {
    file: String,
    origin: SetupOrigin,
    doc: DocumentMut,
    setup: Setup,
}

impl SetupDocument {
    /// Parse and validate `text` as if it were the file at path `file`
    /// (which names it in errors and anchors its relative tyre files).
    pub fn parse(text: &str, file: &str) -> Result<Self, SetupError> {
        Self::parse_at(text, file, SetupOrigin::File(file.into()))
    }

    /// Parse and validate `text`; `file` names it in errors, `origin` says
    /// where its relative tyre files are.
    pub fn parse_at(text: &str, file: &str, origin: SetupOrigin) -> Result<Self, SetupError> {
        let setup = parse_setup_at(text, file, &origin)?;
        let doc = text.parse::<DocumentMut>().map_err(|e| SetupError::Syntax {
            file: file.to_string(),
            line: 1,
            reason: e.message().to_string(),
        })?;
        Ok(SetupDocument { file: file.to_string(), origin, doc, setup })
    }

    /// The embedded default setup.
    pub fn embedded_default() -> Result<Self, SetupError> {
        Self::parse_at(EMBEDDED_DEFAULT, EMBEDDED_DEFAULT_NAME, SetupOrigin::Embedded)
    }

    /// Read and validate the file at `path`.
    pub fn load(path: &Path) -> Result<Self, SetupError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path)
            .map_err(|e| SetupError::Read { file: file.clone(), reason: e.to_string() })?;
        Self::parse_at(&text, &file, SetupOrigin::File(path.to_path_buf()))
    }

    /// The validated setup.
    pub fn setup(&self) -> &Setup {
        &self.setup
    }

    /// The file name used in errors.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// The TOML text with all edits, comments and layout kept.
    pub fn text(&self) -> String {
        self.doc.to_string()
    }

    /// Set the value at dotted `path` (an existing key, or a new key in an
    /// existing table) and re-validate. On error nothing changes.
    pub fn set(&mut self, path: &str, value: Value) -> Result<(), SetupError> {
        let mut doc = self.doc.clone();
        let (parents, key) = match path.rsplit_once('.') {
            Some((p, k)) => (p.split('.').collect::<Vec<_>>(), k),
            None => (Vec::new(), path),
        };
        let mut table = doc.as_table_mut() as &mut dyn toml_edit::TableLike;
        for part in parents {
            table = table
                .get_mut(part)
                .and_then(Item::as_table_like_mut)
                .ok_or_else(|| SetupError::NoSuchField { path: path.to_string() })?;
        }
        let mut value = value;
        if let Some(Item::Value(old)) = table.get(key) {
            *value.decor_mut() = old.decor().clone();
        }
        table.insert(key, Item::Value(value));
        let setup = parse_setup_at(&doc.to_string(), &self.file, &self.origin)?;
        self.doc = doc;
        self.setup = setup;
        Ok(())
    }

    /// Set a quantity at `path`, written in its display unit (`"25 N/mm"`).
    pub fn set_quantity(&mut self, path: &str, si: f64, dimension: Dimension) -> Result<(), SetupError> {
        let value = if dimension == Dimension::Ratio {
            Value::from(crate::units::round_significant(si, 10))
        } else {
            Value::from(format_display(si, dimension))
        };
        self.set(path, value)
    }

    /// Write the document to `path` atomically.
    pub fn save(&self, path: &Path, overwrite: bool) -> Result<(), SetupError> {
        crate::atomic_write::write_atomic(path, self.text().as_bytes(), overwrite)
            .map_err(|e| SetupError::Write { file: path.display().to_string(), reason: e.to_string() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::load::EMBEDDED_DEFAULT;

    const HEAVE: &str = "front.suspension.decoupled.heave_spring";

    /// A tyre rate taken from the tyre file can be overridden: the edit adds
    /// the key to the axle's table and the given value then wins.
    #[test]
    fn editing_a_file_derived_tyre_rate_writes_the_key() {
        let text: String =
            EMBEDDED_DEFAULT.lines().filter(|l| !l.starts_with("tyre_rate")).map(|l| format!("{l}\n")).collect();
        let mut doc = SetupDocument::parse_at(&text, "t", SetupOrigin::Embedded).unwrap();
        assert_eq!(doc.setup().front.tyre_rate.si(), 200_000.0, "FSAE_Defaults.tir VERTICAL_STIFFNESS");
        doc.set_quantity("front.tyre_rate", 150_000.0, Dimension::Stiffness).unwrap();
        assert_eq!(doc.setup().front.tyre_rate.si(), 150_000.0);
        assert_eq!(doc.setup().front.tyre_rate_source, crate::setup::TyreRateSource::Setup);
        assert_eq!(doc.setup().rear.tyre_rate_source, crate::setup::TyreRateSource::TyreFile);
        assert!(doc.text().contains("tyre_rate = \"150 N/mm\""), "{}", doc.text());
    }

    #[test]
    fn edits_keep_comments_and_revalidate() {
        let mut doc = SetupDocument::embedded_default().unwrap();
        doc.set_quantity(HEAVE, 25_000.0, Dimension::Stiffness).unwrap();
        let text = doc.text();
        assert!(text.contains("heave_spring = \"25 N/mm\""), "{text}");
        // Every comment line of the original survives the edit.
        for line in EMBEDDED_DEFAULT.lines().filter(|l| l.trim_start().starts_with('#')) {
            assert!(text.contains(line), "lost comment {line:?}");
        }
        let Suspension::Decoupled(d) = &doc.setup().front.suspension else { panic!("layout") };
        assert_eq!(d.heave_spring.si(), 25_000.0);
    }

    #[test]
    fn refused_edit_changes_nothing() {
        let mut doc = SetupDocument::embedded_default().unwrap();
        let before = doc.text();
        let err = doc.set(HEAVE, Value::from("-5 N/mm")).unwrap_err();
        assert!(err.to_string().contains("greater than zero"), "{err}");
        assert_eq!(doc.text(), before);
        assert!(matches!(doc.set("front.nonexistent.x", Value::from(1.0)), Err(SetupError::NoSuchField { .. })));
    }

    use crate::setup::model::Suspension;
}
