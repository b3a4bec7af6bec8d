//! Key bindings as data: a TOML table per mode mapping a key to an action
//! with a description. The defaults (`keymap.toml`) are compiled in; a user
//! file in the platform config dir is merged over them key by key, and a bad
//! user file is an error naming the file, the mode, the key and the reason.
//! The help overlay is generated from the merged map.

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use serde::Deserialize;

use super::action::Action;
use super::error::TuiError;

/// The default bindings.
pub const DEFAULT_KEYMAP: &str = include_str!("keymap.toml");

/// The input mode a binding applies in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Mode {
    /// Browsing: no editor or question open.
    Normal,
    /// Typing a value or a file name.
    Edit,
    /// A yes/no question is open.
    Confirm,
}

impl Mode {
    const ALL: [Mode; 3] = [Mode::Normal, Mode::Edit, Mode::Confirm];

    /// Name of the mode's table in the keymap file.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Normal => "normal",
            Mode::Edit => "edit",
            Mode::Confirm => "confirm",
        }
    }
}

/// A key with its modifiers, normalized (a shifted character is the
/// character itself; `shift-tab` is `backtab`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Key {
    /// The key itself (a character or a named key).
    pub code: KeyCodeName,
    /// Control is held.
    pub ctrl: bool,
    /// Alt is held.
    pub alt: bool,
}

/// The key codes a binding can name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum KeyCodeName {
    Char(char),
    Enter,
    Esc,
    Tab,
    BackTab,
    Backspace,
    Delete,
    Up,
    Down,
    Left,
    Right,
    PageUp,
    PageDown,
    Home,
    End,
    F(u8),
}

const NAMED: [(&str, KeyCodeName); 15] = [
    ("enter", KeyCodeName::Enter),
    ("esc", KeyCodeName::Esc),
    ("tab", KeyCodeName::Tab),
    ("backtab", KeyCodeName::BackTab),
    ("backspace", KeyCodeName::Backspace),
    ("delete", KeyCodeName::Delete),
    ("up", KeyCodeName::Up),
    ("down", KeyCodeName::Down),
    ("left", KeyCodeName::Left),
    ("right", KeyCodeName::Right),
    ("pageup", KeyCodeName::PageUp),
    ("pagedown", KeyCodeName::PageDown),
    ("home", KeyCodeName::Home),
    ("end", KeyCodeName::End),
    ("space", KeyCodeName::Char(' ')),
];

impl Key {
    /// Parse a key spelling: `q`, `+`, `ctrl-s`, `alt-x`, `enter`, `f1`.
    pub fn parse(text: &str) -> Result<Key, String> {
        let mut rest = text;
        let (mut ctrl, mut alt) = (false, false);
        loop {
            if rest.len() > 1 && rest.starts_with("ctrl-") {
                ctrl = true;
                rest = &rest[5..];
            } else if rest.len() > 1 && rest.starts_with("alt-") {
                alt = true;
                rest = &rest[4..];
            } else {
                break;
            }
        }
        if rest == "shift-tab" {
            return Ok(Key { code: KeyCodeName::BackTab, ctrl, alt });
        }
        let mut chars = rest.chars();
        let code = match (chars.next(), chars.next()) {
            (Some(c), None) => KeyCodeName::Char(c),
            _ => {
                let lower = rest.to_lowercase();
                if let Some((_, code)) = NAMED.iter().find(|(name, _)| *name == lower) {
                    *code
                } else if let Some(n) =
                    lower.strip_prefix('f').and_then(|n| n.parse::<u8>().ok()).filter(|n| (1..=12).contains(n))
                {
                    KeyCodeName::F(n)
                } else {
                    let names: Vec<&str> = NAMED.iter().map(|(n, _)| *n).collect();
                    return Err(format!(
                        "unknown key {text:?}; a key is one character or one of {}, f1..f12, with optional ctrl-/alt- prefixes",
                        names.join(", ")
                    ));
                }
            }
        };
        Ok(Key { code, ctrl, alt })
    }

    /// The key of a terminal key event, if it is one a binding can name.
    pub fn from_event(event: &KeyEvent) -> Option<Key> {
        let ctrl = event.modifiers.contains(KeyModifiers::CONTROL);
        let alt = event.modifiers.contains(KeyModifiers::ALT);
        let code = match event.code {
            KeyCode::Char(c) => KeyCodeName::Char(if ctrl { c.to_ascii_lowercase() } else { c }),
            KeyCode::Enter => KeyCodeName::Enter,
            KeyCode::Esc => KeyCodeName::Esc,
            KeyCode::Tab if event.modifiers.contains(KeyModifiers::SHIFT) => KeyCodeName::BackTab,
            KeyCode::Tab => KeyCodeName::Tab,
            KeyCode::BackTab => KeyCodeName::BackTab,
            KeyCode::Backspace => KeyCodeName::Backspace,
            KeyCode::Delete => KeyCodeName::Delete,
            KeyCode::Up => KeyCodeName::Up,
            KeyCode::Down => KeyCodeName::Down,
            KeyCode::Left => KeyCodeName::Left,
            KeyCode::Right => KeyCodeName::Right,
            KeyCode::PageUp => KeyCodeName::PageUp,
            KeyCode::PageDown => KeyCodeName::PageDown,
            KeyCode::Home => KeyCodeName::Home,
            KeyCode::End => KeyCodeName::End,
            KeyCode::F(n) => KeyCodeName::F(n),
            _ => return None,
        };
        Some(Key { code, ctrl, alt })
    }

    /// The character this key types into an editor, if any.
    pub fn typed_char(&self) -> Option<char> {
        match self.code {
            KeyCodeName::Char(c) if !self.ctrl && !self.alt => Some(c),
            _ => None,
        }
    }
}

impl fmt::Display for Key {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.ctrl {
            f.write_str("ctrl-")?;
        }
        if self.alt {
            f.write_str("alt-")?;
        }
        match self.code {
            KeyCodeName::Char(' ') => f.write_str("space"),
            KeyCodeName::Char(c) => write!(f, "{c}"),
            KeyCodeName::F(n) => write!(f, "f{n}"),
            code => {
                let name = NAMED.iter().find(|(_, c)| *c == code).map_or("?", |(n, _)| n);
                f.write_str(name)
            }
        }
    }
}

/// One binding: what a key does and what the help says about it.
#[derive(Debug, Clone, PartialEq)]
pub struct Binding {
    pub action: Action,
    pub description: String,
}

/// The merged key bindings of every mode.
#[derive(Debug, Clone, PartialEq)]
pub struct Keymap {
    modes: BTreeMap<Mode, BTreeMap<Key, Binding>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileKeymap {
    #[serde(default)]
    normal: BTreeMap<String, FileBinding>,
    #[serde(default)]
    edit: BTreeMap<String, FileBinding>,
    #[serde(default)]
    confirm: BTreeMap<String, FileBinding>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileBinding {
    action: String,
    #[serde(default)]
    description: Option<String>,
}

impl Keymap {
    /// The compiled-in defaults.
    pub fn defaults() -> Keymap {
        let mut map = Keymap { modes: BTreeMap::new() };
        // The embedded file is part of the program; a test proves it parses.
        map.merge_text(DEFAULT_KEYMAP, "<embedded keymap.toml>").unwrap_or_else(|e| panic!("{e}"));
        map
    }

    /// The defaults with the user file at `path` merged over them.
    pub fn with_user_file(path: &Path) -> Result<Keymap, TuiError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| TuiError::Keymap { file: path.display().to_string(), reason: e.to_string() })?;
        let mut map = Keymap::defaults();
        map.merge_text(&text, &path.display().to_string())?;
        Ok(map)
    }

    /// The defaults merged with the user file in the config dir, if there is one.
    pub fn load_user() -> Result<Keymap, TuiError> {
        match user_keymap_path() {
            Some(path) if path.exists() => Keymap::with_user_file(&path),
            _ => Ok(Keymap::defaults()),
        }
    }

    /// Merge bindings from keymap TOML `text` (named `file` in errors).
    pub fn merge_text(&mut self, text: &str, file: &str) -> Result<(), TuiError> {
        let parsed: FileKeymap = toml::from_str(text)
            .map_err(|e| TuiError::Keymap { file: file.to_string(), reason: e.message().trim().to_string() })?;
        for (mode, entries) in
            [(Mode::Normal, parsed.normal), (Mode::Edit, parsed.edit), (Mode::Confirm, parsed.confirm)]
        {
            for (spelling, entry) in entries {
                let bad = |reason: String| TuiError::Keymap {
                    file: file.to_string(),
                    reason: format!("[{}] {spelling:?}: {reason}", mode.name()),
                };
                let key = Key::parse(&spelling).map_err(bad)?;
                if entry.action == "none" {
                    self.modes.entry(mode).or_default().remove(&key);
                    continue;
                }
                let action = Action::from_name(&entry.action).ok_or_else(|| {
                    bad(format!("unknown action {:?}; actions: {}", entry.action, Action::unit_names().join(", ")))
                })?;
                let description = entry
                    .description
                    .or_else(|| self.description_of(&action))
                    .unwrap_or_else(|| action.name().replace('_', " "));
                self.modes.entry(mode).or_default().insert(key, Binding { action, description });
            }
        }
        Ok(())
    }

    fn description_of(&self, action: &Action) -> Option<String> {
        self.modes.values().flat_map(|m| m.values()).find(|b| &b.action == action).map(|b| b.description.clone())
    }

    /// The action bound to `key` in `mode`.
    pub fn lookup(&self, mode: Mode, key: &Key) -> Option<&Action> {
        self.modes.get(&mode)?.get(key).map(|b| &b.action)
    }

    /// Help lines per mode: each action with all its keys and description,
    /// in the order of the first key bound to it.
    pub fn help(&self) -> Vec<(Mode, Vec<(String, String)>)> {
        Mode::ALL
            .iter()
            .filter_map(|mode| {
                let table = self.modes.get(mode)?;
                let mut lines: Vec<(Action, Vec<String>, String)> = Vec::new();
                for (key, b) in table {
                    match lines.iter_mut().find(|(a, _, _)| *a == b.action) {
                        Some((_, keys, _)) => keys.push(key.to_string()),
                        None => lines.push((b.action.clone(), vec![key.to_string()], b.description.clone())),
                    }
                }
                Some((*mode, lines.into_iter().map(|(_, keys, d)| (keys.join(" "), d)).collect()))
            })
            .collect()
    }
}

/// Where the user's keymap lives: `$XDG_CONFIG_HOME/setupbench/keymap.toml`,
/// else `~/.config/setupbench/keymap.toml` (`%APPDATA%` on Windows).
pub fn user_keymap_path() -> Option<PathBuf> {
    let non_empty = |name: &str| std::env::var_os(name).filter(|v| !v.is_empty()).map(PathBuf::from);
    let base = non_empty("XDG_CONFIG_HOME")
        .or_else(|| non_empty("HOME").map(|h| h.join(".config")))
        .or_else(|| non_empty("APPDATA"))?;
    Some(base.join("setupbench").join("keymap.toml"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_parse_and_bind_the_documented_keys() {
        let map = Keymap::defaults();
        let key = |s| Key::parse(s).unwrap();
        assert_eq!(map.lookup(Mode::Normal, &key("ctrl-s")), Some(&Action::Save));
        assert_eq!(map.lookup(Mode::Normal, &key("?")), Some(&Action::ToggleHelp));
        assert_eq!(map.lookup(Mode::Normal, &key("b")), Some(&Action::MarkBaseline));
        assert_eq!(map.lookup(Mode::Edit, &key("enter")), Some(&Action::SubmitEdit));
        assert_eq!(map.lookup(Mode::Confirm, &key("y")), Some(&Action::Confirm));
    }

    #[test]
    fn user_entries_replace_add_and_remove() {
        let mut map = Keymap::defaults();
        map.merge_text("[normal]\n\"x\" = { action = \"quit\" }\n\"q\" = { action = \"none\" }\n\"u\" = { action = \"redo\", description = \"again\" }\n", "user.toml").unwrap();
        assert_eq!(map.lookup(Mode::Normal, &Key::parse("x").unwrap()), Some(&Action::Quit));
        assert_eq!(map.lookup(Mode::Normal, &Key::parse("q").unwrap()), None);
        assert_eq!(map.lookup(Mode::Normal, &Key::parse("u").unwrap()), Some(&Action::Redo));
        // Untouched defaults survive the merge.
        assert_eq!(map.lookup(Mode::Normal, &Key::parse("ctrl-s").unwrap()), Some(&Action::Save));
    }

    #[test]
    fn bad_user_keymap_names_file_mode_key_and_reason() {
        let mut map = Keymap::defaults();
        let e = map.merge_text("[normal]\n\"x\" = { action = \"fly\" }\n", "user.toml").unwrap_err().to_string();
        assert!(e.contains("user.toml") && e.contains("[normal]") && e.contains("\"x\"") && e.contains("fly"), "{e}");
        assert!(e.contains("next_tab"), "lists the allowed actions: {e}");
        let e = map.merge_text("[normal]\n\"hyper-x\" = { action = \"quit\" }\n", "user.toml").unwrap_err().to_string();
        assert!(e.contains("unknown key"), "{e}");
        let e = map.merge_text("[nromal]\n", "user.toml").unwrap_err().to_string();
        assert!(e.contains("user.toml") && e.contains("nromal"), "{e}");
    }

    #[test]
    fn key_spellings_round_trip() {
        for s in ["q", "+", "ctrl-s", "enter", "backtab", "f1", "space", "alt-x", "pagedown"] {
            assert_eq!(Key::parse(s).unwrap().to_string(), s);
        }
        let shifted = KeyEvent::new(KeyCode::Char('B'), KeyModifiers::SHIFT);
        assert_eq!(Key::from_event(&shifted), Some(Key::parse("B").unwrap()));
        let ctrl = KeyEvent::new(KeyCode::Char('s'), KeyModifiers::CONTROL);
        assert_eq!(Key::from_event(&ctrl), Some(Key::parse("ctrl-s").unwrap()));
    }
}
