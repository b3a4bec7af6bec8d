//! The one-line text entry shared by every prompt (a value, a file name,
//! the export format, the `/` filter, a field to add): a buffer with a
//! cursor. A prefilled entry starts *selected*, as in the forms users know:
//! the first typed character replaces it, backspace or delete clears it,
//! and a cursor key keeps it and moves the cursor.

use ratatui::style::{Modifier, Style};
use ratatui::text::Span;

/// What the open editor is typing.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum EditTarget {
    /// A setup field, by row id (`front.suspension.decoupled.heave_spring`).
    Field(String),
    /// A file name to save to.
    SavePath,
    /// The format of the setup sheet to export (`md`, `html`, `csv`, `json`).
    ExportFormat,
    /// The file to export the setup sheet to, in this format.
    ExportPath(crate::sheet::export::SheetFormat),
    /// The Setup tab's name filter (applied while typing).
    Filter,
    /// A field or section to add, typed as `PATH = VALUE`.
    AddField,
    /// The Pad tab's targets, `quantity=value,...`.
    PadTargets,
}

/// A cursor movement or deletion inside the entry.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EditKey {
    /// One character to the left.
    Left,
    /// One character to the right.
    Right,
    /// To the start.
    Home,
    /// To the end.
    End,
    /// Delete the character before the cursor.
    Backspace,
    /// Delete the character under the cursor.
    Delete,
}

/// The one-line editor.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Editor {
    /// What the text is for.
    pub target: EditTarget,
    buffer: String,
    /// Cursor position [characters from the start], 0..=len.
    cursor: usize,
    /// True while a prefilled text is untouched (shown selected).
    selected: bool,
}

impl Editor {
    /// An empty editor for `target`.
    pub fn new(target: EditTarget) -> Editor {
        Editor { target, buffer: String::new(), cursor: 0, selected: false }
    }

    /// An editor for `target` prefilled with `text`, selected (the first
    /// typed character replaces it), the cursor at its end.
    pub fn prefilled(target: EditTarget, text: impl Into<String>) -> Editor {
        let buffer: String = text.into();
        let cursor = buffer.chars().count();
        Editor { target, selected: !buffer.is_empty(), buffer, cursor }
    }

    /// The text typed so far.
    pub fn text(&self) -> &str {
        &self.buffer
    }

    /// True while the prefilled text is untouched.
    pub fn is_selected(&self) -> bool {
        self.selected
    }

    /// Cursor position [characters from the start].
    pub fn cursor(&self) -> usize {
        self.cursor
    }

    fn byte_at(&self, chars: usize) -> usize {
        self.buffer.char_indices().nth(chars).map_or(self.buffer.len(), |(i, _)| i)
    }

    fn clear(&mut self) {
        self.buffer.clear();
        self.cursor = 0;
        self.selected = false;
    }

    /// Type `c` at the cursor (replacing a selected prefill).
    pub fn insert(&mut self, c: char) {
        if self.selected {
            self.clear();
        }
        let at = self.byte_at(self.cursor);
        self.buffer.insert(at, c);
        self.cursor += 1;
    }

    /// Apply a cursor movement or deletion.
    pub fn apply(&mut self, key: EditKey) {
        let len = self.buffer.chars().count();
        if self.selected && matches!(key, EditKey::Backspace | EditKey::Delete) {
            self.clear();
            return;
        }
        self.selected = false;
        match key {
            EditKey::Left => self.cursor = self.cursor.saturating_sub(1),
            EditKey::Right => self.cursor = (self.cursor + 1).min(len),
            EditKey::Home => self.cursor = 0,
            EditKey::End => self.cursor = len,
            EditKey::Backspace if self.cursor > 0 => {
                self.cursor -= 1;
                let at = self.byte_at(self.cursor);
                self.buffer.remove(at);
            }
            EditKey::Delete if self.cursor < len => {
                let at = self.byte_at(self.cursor);
                self.buffer.remove(at);
            }
            EditKey::Backspace | EditKey::Delete => {}
        }
    }

    /// The entry as spans: a selected prefill reversed; else the text with
    /// the character under the cursor reversed, or `_` at the end.
    pub fn spans(&self) -> Vec<Span<'static>> {
        let reversed = Style::new().add_modifier(Modifier::REVERSED);
        if self.selected {
            return vec![Span::styled(self.buffer.clone(), reversed), Span::raw("_")];
        }
        let at = self.byte_at(self.cursor);
        let (before, rest) = self.buffer.split_at(at);
        let mut chars = rest.chars();
        match chars.next() {
            Some(c) => vec![
                Span::raw(before.to_string()),
                Span::styled(c.to_string(), reversed),
                Span::raw(chars.as_str().to_string()),
            ],
            None => vec![Span::raw(before.to_string()), Span::raw("_")],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn typed(editor: &mut Editor, text: &str) {
        text.chars().for_each(|c| editor.insert(c));
    }

    #[test]
    fn a_prefilled_entry_is_replaced_by_the_first_typed_character() {
        let mut e = Editor::prefilled(EditTarget::ExportFormat, "html");
        typed(&mut e, "md");
        assert_eq!(e.text(), "md");
        let mut e = Editor::prefilled(EditTarget::ExportFormat, "html");
        e.apply(EditKey::Backspace);
        assert_eq!(e.text(), "", "backspace clears a selected prefill");
        let mut e = Editor::prefilled(EditTarget::ExportFormat, "html");
        e.apply(EditKey::End);
        typed(&mut e, "x");
        assert_eq!(e.text(), "htmlx", "a cursor key keeps the prefill");
    }

    #[test]
    fn cursor_keys_home_end_backspace_and_delete_edit_in_place() {
        let mut e = Editor::new(EditTarget::SavePath);
        typed(&mut e, "car.toml");
        e.apply(EditKey::Home);
        typed(&mut e, "my_");
        assert_eq!(e.text(), "my_car.toml");
        e.apply(EditKey::End);
        (0..5).for_each(|_| e.apply(EditKey::Left));
        e.apply(EditKey::Backspace);
        assert_eq!(e.text(), "my_ca.toml");
        e.apply(EditKey::Delete);
        assert_eq!(e.text(), "my_catoml", "delete takes the `.` under the cursor");
        e.apply(EditKey::Right);
        e.apply(EditKey::Right);
        assert_eq!(e.cursor(), 7);
        (0..20).for_each(|_| e.apply(EditKey::Right));
        assert_eq!(e.cursor(), 9, "stops at the end");
        e.apply(EditKey::Delete);
        assert_eq!(e.text(), "my_catoml", "delete at the end does nothing");
        // Multi-byte characters move by character, not byte.
        let mut e = Editor::new(EditTarget::SavePath);
        typed(&mut e, "Δx");
        e.apply(EditKey::Left);
        e.apply(EditKey::Backspace);
        assert_eq!(e.text(), "x");
    }
}
