//! An editable setup: the parsed [`Setup`] together with its TOML text as a
//! `toml_edit` document, so edits (TUI, `springs --write`, `optimise --out`)
//! keep the file's comments and layout. Every edit is validated by parsing
//! the edited text again; a refused edit leaves the document unchanged.

use std::path::Path;

use toml_edit::{DocumentMut, Item, Value};

use super::error::SetupError;
use super::load::{EMBEDDED_DEFAULT, EMBEDDED_DEFAULT_NAME, parse_setup_at};
use super::model::Setup;
use super::tyre_file::{SetupOrigin, rebase_tyre_file};
use crate::units::{Dimension, format_display};

/// The table an edit lands in: a `[section]` or an inline `{ ... }`.
enum ParentTable<'d> {
    Table(&'d mut toml_edit::Table),
    Inline(&'d mut toml_edit::InlineTable),
}

impl ParentTable<'_> {
    fn is_inline(&self) -> bool {
        matches!(self, ParentTable::Inline(_))
    }

    fn get(&self, key: &str) -> Option<&Item> {
        match self {
            ParentTable::Table(t) => t.get(key),
            ParentTable::Inline(t) => toml_edit::TableLike::get(*t, key),
        }
    }

    /// Insert `item`; into an inline table only a value goes (callers
    /// convert a section first), anything else is dropped.
    fn insert(&mut self, key: &str, item: Item) {
        match (self, item) {
            (ParentTable::Table(t), item) => {
                t.insert(key, item);
            }
            (ParentTable::Inline(t), Item::Value(v)) => {
                t.insert(key, v);
            }
            (ParentTable::Inline(_), _) => {}
        }
    }

    fn remove(&mut self, key: &str) -> Option<Item> {
        match self {
            ParentTable::Table(t) => t.remove(key),
            ParentTable::Inline(t) => t.remove(key).map(Item::Value),
        }
    }
}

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

    /// Where the setup's relative tyre files are (the file it was read from
    /// or last saved to, or the embedded default).
    pub fn origin(&self) -> &SetupOrigin {
        &self.origin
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
        self.edit(path, false, |table, key| {
            let mut value = value;
            if let Some(Item::Value(old)) = table.get(key) {
                *value.decor_mut() = old.decor().clone();
            }
            table.insert(key, Item::Value(value));
            Ok(())
        })
    }

    /// Set each `(path, value)` (existing keys, or new keys in existing
    /// tables), then re-validate once: for values that must change together
    /// (a bar position and its `bar_rate`). On error nothing changes.
    pub fn set_all(&mut self, values: &[(String, Value)]) -> Result<(), SetupError> {
        let mut edited = self.clone();
        for (path, value) in values {
            edited.edit_unchecked(path, value.clone())?;
        }
        let setup = parse_setup_at(&edited.doc.to_string(), &self.file, &self.origin)?;
        self.doc = edited.doc;
        self.setup = setup;
        Ok(())
    }

    /// Set one value without re-validating (see [`Self::set_all`]).
    fn edit_unchecked(&mut self, path: &str, value: Value) -> Result<(), SetupError> {
        let no_such = || SetupError::NoSuchField { path: path.to_string() };
        let (parents, key) = path.rsplit_once('.').ok_or_else(no_such)?;
        let mut item = self.doc.as_item_mut();
        for part in parents.split('.') {
            item = item.as_table_like_mut().and_then(|t| t.get_mut(part)).ok_or_else(no_such)?;
        }
        let table = item.as_table_like_mut().ok_or_else(no_such)?;
        let mut value = value;
        if let Some(Item::Value(old)) = table.get(key) {
            *value.decor_mut() = old.decor().clone();
        }
        table.insert(key, Item::Value(value));
        Ok(())
    }

    /// Add (or replace) `item` at dotted `path` — a value, or a whole
    /// section as a table — creating the missing tables on the way as
    /// `[a.b]` sections, and re-validate: an optional field or section is
    /// added exactly as if it had been typed into the file. On error
    /// nothing changes.
    pub fn set_item(&mut self, path: &str, item: Item) -> Result<(), SetupError> {
        self.edit(path, true, |table, key| {
            // An inline table holds values only: a section goes in inline.
            let item = match (table.is_inline(), item) {
                (true, Item::Table(t)) => Item::Value(Value::InlineTable(t.into_inline_table())),
                (_, item) => item,
            };
            table.insert(key, item);
            Ok(())
        })
    }

    /// Remove the field or section at dotted `path` and re-validate: a
    /// required field is refused with the loader's reason. On error
    /// nothing changes.
    pub fn remove(&mut self, path: &str) -> Result<(), SetupError> {
        self.edit(path, false, |table, key| {
            table.remove(key).map(|_| ()).ok_or_else(|| SetupError::NoSuchField { path: path.to_string() })
        })
    }

    /// Apply `change` to the table holding the last key of `path` (created
    /// on the way when `create`), then re-parse and validate the text; keep
    /// the edit only if it is valid.
    fn edit(
        &mut self,
        path: &str,
        create: bool,
        change: impl FnOnce(&mut ParentTable<'_>, &str) -> Result<(), SetupError>,
    ) -> Result<(), SetupError> {
        let mut doc = self.doc.clone();
        let (parents, key) = match path.rsplit_once('.') {
            Some((p, k)) => (p.split('.').collect::<Vec<_>>(), k),
            None => (Vec::new(), path),
        };
        let no_such = || SetupError::NoSuchField { path: path.to_string() };
        let mut table = ParentTable::Table(doc.as_table_mut());
        for part in parents {
            table = match table {
                ParentTable::Table(t) => {
                    if create && !t.contains_key(part) {
                        let mut section = toml_edit::Table::new();
                        section.set_implicit(true);
                        t.insert(part, Item::Table(section));
                    }
                    match t.get_mut(part) {
                        Some(Item::Table(sub)) => ParentTable::Table(sub),
                        Some(Item::Value(Value::InlineTable(sub))) => ParentTable::Inline(sub),
                        _ => return Err(no_such()),
                    }
                }
                ParentTable::Inline(t) => {
                    if create && !t.contains_key(part) {
                        t.insert(part, Value::InlineTable(toml_edit::InlineTable::new()));
                    }
                    match t.get_mut(part) {
                        Some(Value::InlineTable(sub)) => ParentTable::Inline(sub),
                        _ => return Err(no_such()),
                    }
                }
            };
        }
        change(&mut table, key)?;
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

    /// Write the document to `path` atomically, each relative `tyre_file`
    /// (the only paths a setup holds) rewritten to name the same file from
    /// `path`'s folder, and the embedded default's shipped files as
    /// `builtin:` names ([`rebase_tyre_file`]); comments and layout are kept.
    /// From then on the document is the file at `path` (its name in errors,
    /// its origin and its text), so a second save rebases from there. On a
    /// failed write nothing changes. `overwrite` false refuses an existing
    /// file ([`SetupError::Exists`]).
    pub fn save(&mut self, path: &Path, overwrite: bool) -> Result<(), SetupError> {
        let mut doc = self.doc.clone();
        let mut setup = self.setup.clone();
        for (name, axle) in [("front", &mut setup.front), ("rear", &mut setup.rear)] {
            let Some(old) = axle.tyre_file.clone() else { continue };
            let new = rebase_tyre_file(&old, &self.origin, path);
            if new != old {
                set_string(&mut doc, name, "tyre_file", &new);
                axle.tyre_file = Some(new);
            }
        }
        let file = path.display().to_string();
        crate::atomic_write::write_atomic(path, doc.to_string().as_bytes(), overwrite).map_err(|e| {
            if e.kind() == std::io::ErrorKind::AlreadyExists {
                SetupError::Exists { file: file.clone() }
            } else {
                SetupError::Write { file: file.clone(), reason: e.to_string() }
            }
        })?;
        self.doc = doc;
        self.setup = setup;
        self.origin = SetupOrigin::File(path.to_path_buf());
        self.file = file;
        Ok(())
    }
}

/// Replace the string at `table.key` (a `[table]`, an inline table or
/// dotted keys), keeping its comments and spacing; absent: nothing.
fn set_string(doc: &mut DocumentMut, table: &str, key: &str, text: &str) {
    let Some(item) = doc.get_mut(table).and_then(Item::as_table_like_mut).and_then(|t| t.get_mut(key)) else {
        return;
    };
    if let Item::Value(old) = item {
        let mut value = Value::from(text);
        *value.decor_mut() = old.decor().clone();
        *old = value;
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

    /// Saving rewrites a relative `tyre_file` to name the same file from the
    /// new folder, the embedded default's shipped file as a `builtin:` name;
    /// the document then rebases from where it was saved.
    #[test]
    fn save_rebases_tyre_files_on_the_new_folder() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b) = (dir.path().join("a"), dir.path().join("b").join("c"));
        std::fs::create_dir_all(a.join("tyres")).unwrap();
        std::fs::create_dir_all(&b).unwrap();
        std::fs::write(a.join("tyres/t.tir"), crate::setup::EMBEDDED_TIR_FILES[0].1).unwrap();
        let text: String = EMBEDDED_DEFAULT
            .lines()
            .filter(|l| !l.starts_with("tyre_rate"))
            .map(|l| format!("{}\n", l.replace("../tire_files/FSAE_Defaults.tir", "tyres/t.tir")))
            .collect();
        std::fs::write(a.join("car.toml"), &text).unwrap();
        let mut doc = SetupDocument::load(&a.join("car.toml")).unwrap();
        doc.save(&b.join("car.toml"), false).unwrap();
        let saved = std::fs::read_to_string(b.join("car.toml")).unwrap();
        assert_eq!(saved.matches("tyre_file = \"../../a/tyres/t.tir\"").count(), 2, "{saved}");
        let again = SetupDocument::load(&b.join("car.toml")).unwrap();
        assert_eq!(again.setup().front.tyre_rate.si(), 200_000.0, "read from the .tir through the new path");
        // The document is now the file at b: a save back to a rebases from b.
        doc.save(&a.join("back.toml"), false).unwrap();
        let back = std::fs::read_to_string(a.join("back.toml")).unwrap();
        assert_eq!(back.matches("tyre_file = \"tyres/t.tir\"").count(), 2, "{back}");
        // Only the values changed: every other line is as it was.
        let changed = text.lines().zip(saved.lines()).filter(|(x, y)| x != y).count();
        assert_eq!(changed, 2);

        let mut default = SetupDocument::embedded_default().unwrap();
        default.save(&b.join("default.toml"), false).unwrap();
        let saved = std::fs::read_to_string(b.join("default.toml")).unwrap();
        assert_eq!(saved.matches("tyre_file = \"builtin:FSAE_Defaults.tir\"").count(), 2, "{saved}");
        assert!(SetupDocument::load(&b.join("default.toml")).is_ok());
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

    /// A bump stop added as a whole section (the file had none) reads back
    /// with its values; removing it restores the setup; a required field
    /// cannot be removed and a half section cannot be added.
    #[test]
    fn sections_are_added_and_removed_with_validation() {
        let mut doc = SetupDocument::embedded_default().unwrap();
        assert!(doc.setup().front.bump_stop.is_none());
        let before = doc.text();
        let mut stop = toml_edit::Table::new();
        stop.insert("gap", Item::Value(Value::from("20 mm")));
        let half = stop.clone();
        let e = doc.set_item("front.bump_stop", Item::Table(half)).unwrap_err().to_string();
        assert!(e.contains("rate"), "names the missing field: {e}");
        assert_eq!(doc.text(), before, "a refused addition changes nothing");
        stop.insert("rate", Item::Value(Value::from("150 N/mm")));
        doc.set_item("front.bump_stop", Item::Table(stop)).unwrap();
        let b = doc.setup().front.bump_stop.clone().unwrap();
        assert_eq!((b.gap.si(), b.rate.si()), (0.020, 150_000.0));
        // The reloaded text gives the same setup (what `check` reads).
        let again = SetupDocument::parse_at(&doc.text(), "t", SetupOrigin::Embedded).unwrap();
        assert_eq!(again.setup(), doc.setup());
        doc.remove("front.bump_stop").unwrap();
        assert!(doc.setup().front.bump_stop.is_none());
        // A new key in new tables: the sheet's event, [sheet] created.
        doc.set_item("sheet.event", Item::Value(Value::from("test day"))).unwrap();
        assert_eq!(doc.setup().sheet.as_ref().and_then(|s| s.event.as_deref()), Some("test day"));
        let required = doc.remove(HEAVE).unwrap_err().to_string();
        assert!(required.contains("heave_spring"), "{required}");
        assert!(matches!(doc.remove("front.no_such_key"), Err(SetupError::NoSuchField { .. })));
    }

    use crate::setup::model::Suspension;
}
