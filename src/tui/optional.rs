//! Fields and sections a setup does not have but may: what the Setup tab
//! offers as `+` rows. No list of fields is kept here: the catalogue is
//! every key of the shipped setups (`setups/*.toml`, compiled in), each
//! front key also offered for the rear and back, with the shipped value as
//! the starting value. A candidate is offered only when adding it to the
//! current setup passes validation (so the other spring layout, which
//! would give an axle two, is never offered); every addition goes through
//! [`SetupDocument::set_item`], so it is validated like the file.
//! A field no shipped setup has (a damper table, slopes) is added by
//! typing `PATH = VALUE` (`A` on the Setup tab).

use toml_edit::{DocumentMut, Item, Table, Value};

use crate::setup::SetupDocument;

/// The shipped setups the catalogue is read from: (name, TOML text).
const SHIPPED: [(&str, &str); 3] = [
    ("fsae_2022", include_str!("../../setups/fsae_2022.toml")),
    ("road_car_hatchback", include_str!("../../setups/road_car_hatchback.toml")),
    ("club_single_seater", include_str!("../../setups/club_single_seater.toml")),
];

/// A field or section the current setup could have.
#[derive(Debug, Clone)]
pub struct Addable {
    /// Dotted path of the field or section (`front.bump_stop`).
    pub path: String,
    /// The value or section added, as written in the shipped setup
    /// (comments dropped).
    pub item: Item,
    /// The shipped setup the starting value comes from.
    pub source: &'static str,
}

impl Addable {
    /// The parent's dotted path (empty at the top level).
    pub fn parent(&self) -> &str {
        self.path.rsplit_once('.').map_or("", |(p, _)| p)
    }

    /// The last key of the path.
    pub fn key(&self) -> &str {
        self.path.rsplit_once('.').map_or(&self.path, |(_, k)| k)
    }
}

/// Every key of the shipped setups, front keys mirrored to the rear and
/// back, first occurrence kept, in file order.
fn catalogue() -> Vec<Addable> {
    let mut out: Vec<Addable> = Vec::new();
    for (source, text) in SHIPPED {
        // The shipped setups are part of the program; the test below
        // proves they parse, so an unparsable one only empties its share.
        let Ok(doc) = text.parse::<DocumentMut>() else { continue };
        let mut found = Vec::new();
        walk(doc.as_table(), "", &mut found);
        for (path, item) in found {
            let mirrored = mirror(&path);
            for p in std::iter::once(path).chain(mirrored) {
                if !out.iter().any(|a| a.path == p) {
                    out.push(Addable { path: p, item: item.clone(), source });
                }
            }
        }
    }
    out
}

/// `front.x` <-> `rear.x`.
fn mirror(path: &str) -> Option<String> {
    if let Some(rest) = path.strip_prefix("front.") {
        Some(format!("rear.{rest}"))
    } else {
        path.strip_prefix("rear.").map(|rest| format!("front.{rest}"))
    }
}

fn walk(table: &Table, prefix: &str, out: &mut Vec<(String, Item)>) {
    for (key, item) in table.iter() {
        let path = if prefix.is_empty() { key.to_string() } else { format!("{prefix}.{key}") };
        out.push((path.clone(), clean(item.clone())));
        if let Item::Table(sub) = item {
            walk(sub, &path, out);
        }
    }
}

/// `item` without its comments and layout.
fn clean(item: Item) -> Item {
    match item {
        Item::Value(mut v) => {
            v.decor_mut().clear();
            Item::Value(v)
        }
        Item::Table(mut t) => {
            t.decor_mut().clear();
            t.fmt();
            for (_, value) in t.iter_mut() {
                let cleaned = clean(std::mem::take(value));
                *value = cleaned;
            }
            Item::Table(t)
        }
        other => other,
    }
}

/// What `doc` could add: the catalogue's entries whose parent the setup
/// has (a section itself, not its fields, when the section is missing)
/// and whose addition validates. `present` are the dotted paths the setup
/// has (its Setup rows, sections included).
pub fn addable(doc: &SetupDocument, present: &[String]) -> Vec<Addable> {
    let has = |p: &str| p.is_empty() || present.iter().any(|q| q == p);
    catalogue()
        .into_iter()
        .filter(|a| !has(&a.path) && has(a.parent()))
        .filter(|a| doc.clone().set_item(&a.path, a.item.clone()).is_ok())
        .collect()
}

/// Read `PATH = VALUE` as typed: VALUE as a TOML value (`"20 mm"`, `1.2`,
/// `["1 kg", "2 kg"]`, `{ ls_bump = 3 }`), or else as text (`20 mm`).
pub fn parse_assignment(text: &str) -> Result<(String, Item), String> {
    let (path, value) =
        text.split_once('=').ok_or_else(|| format!("{text:?}: type PATH = VALUE, e.g. front.sheet.caster = 7 deg"))?;
    let (path, value) = (path.trim(), value.trim());
    let path_ok = !path.is_empty()
        && path.split('.').all(|k| !k.is_empty() && k.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'));
    if !path_ok {
        return Err(format!("{path:?} is not a dotted field path like front.bump_stop.gap"));
    }
    if value.is_empty() {
        return Err(format!("{path}: no value typed after ="));
    }
    let value = value.parse::<Value>().unwrap_or_else(|_| Value::from(value));
    Ok((path.to_string(), Item::Value(value)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_setups_parse_and_give_the_optional_sections() {
        for (name, text) in SHIPPED {
            assert!(text.parse::<DocumentMut>().is_ok(), "{name}");
        }
        let doc = SetupDocument::embedded_default().unwrap();
        let present: Vec<String> =
            crate::tui::setup_rows::setup_rows(doc.setup()).iter().map(|r| r.path.clone()).collect();
        let offered = addable(&doc, &present);
        let paths: Vec<&str> = offered.iter().map(|a| a.path.as_str()).collect();
        // The FSAE car has no bump stops and no sheet fields; the club car has both.
        for p in ["front.bump_stop", "rear.bump_stop", "sheet"] {
            assert!(paths.contains(&p), "{p} offered: {paths:?}");
        }
        // Never the other spring layout (validation refuses two), never a
        // field of a missing section (the section is offered instead).
        assert!(!paths.iter().any(|p| p.contains("suspension.corner")), "{paths:?}");
        assert!(!paths.contains(&"front.bump_stop.gap"), "{paths:?}");
        // Every offered entry is absent from the setup.
        assert!(offered.iter().all(|a| !present.contains(&a.path)));
    }

    #[test]
    fn typed_assignments_read_toml_or_text() {
        let (p, item) = parse_assignment("front.sheet.caster = 7 deg").unwrap();
        assert_eq!(p, "front.sheet.caster");
        assert_eq!(item.as_str(), Some("7 deg"));
        let (_, item) = parse_assignment("aero.cla = 1.2").unwrap();
        assert_eq!(item.as_float(), Some(1.2));
        let (_, item) = parse_assignment("x.clicks = { ls_bump = 3 }").unwrap();
        assert!(item.as_inline_table().is_some());
        assert!(parse_assignment("front.sheet.caster").unwrap_err().contains("PATH = VALUE"));
        assert!(parse_assignment("front..x = 1").unwrap_err().contains("dotted"));
        assert!(parse_assignment("a.b =").unwrap_err().contains("no value"));
    }
}
