//! The verbs of the workbench. Every key binding names one of these, the
//! headless script can send them by name (`action next_tab`), and
//! [`update`](super::app::update) is the only place that interprets them.
//!
//! Serialized in snake_case: `"next_tab"`, `"mark_baseline"`, `{"input": "5"}`.

use serde::de::{self, Deserializer, Visitor};
use serde::{Deserialize, Serialize};

/// Something the user asked the workbench to do.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Action {
    /// Quit; asks first when there are unsaved changes.
    Quit,
    /// Show the next tab.
    NextTab,
    /// Show the previous tab.
    PrevTab,
    /// Move the selection up one row.
    Up,
    /// Move the selection down one row.
    Down,
    /// Move the selection up one page.
    PageUp,
    /// Move the selection down one page.
    PageDown,
    /// Select the first row.
    Home,
    /// Select the last row.
    End,
    /// Open the value editor on the selected field.
    StartEdit,
    /// Apply the typed value (or the typed path when saving).
    SubmitEdit,
    /// Close the editor without applying.
    CancelEdit,
    /// Type one character into the open editor (opening it if closed).
    Input(char),
    /// Delete the character before the editor's cursor.
    Backspace,
    /// Delete the character under the editor's cursor.
    DeleteForward,
    /// Move the editor's cursor one character left.
    CursorLeft,
    /// Move the editor's cursor one character right.
    CursorRight,
    /// Filter the Setup tab's parameters by name (opens the filter entry).
    Filter,
    /// Setup tab: add the selected absent optional field or section (a `+`
    /// row), or open the entry to type `PATH = VALUE`.
    AddField,
    /// Setup tab: remove the selected optional field (or the optional
    /// section whose fields are required together).
    RemoveField,
    /// Show or hide the warnings of the setup, in full.
    ToggleWarnings,
    /// Increase the selected value by one step (1-2-5 series, about 2 %).
    NudgeUp,
    /// Decrease the selected value by one step.
    NudgeDown,
    /// Undo the last edit.
    Undo,
    /// Redo the last undone edit.
    Redo,
    /// Mark the current setup as the baseline; values show their delta to it.
    MarkBaseline,
    /// Forget the baseline.
    ClearBaseline,
    /// Save the setup (asks for a path when it has none).
    Save,
    /// Export the current setup's sheet (asks for the format and the path).
    ExportSheet,
    /// Show or hide the key help.
    ToggleHelp,
    /// Answer yes to the open question.
    Confirm,
    /// Answer no to the open question, or close it.
    Cancel,
    /// Tyre tab: show the next shipped `.tir` file.
    NextTyreFile,
    /// Road tab: a new random seed for the generated road.
    NewRoadSeed,
    /// Dampers tab: show the next damper of the setup.
    NextDamper,
    /// Optimise tab: run the optimiser on the chosen problem (on the worker).
    RunOptimisation,
    /// Optimise tab: apply a solved result to the setup as one undoable edit.
    AcceptOptimisation,
    /// Optimise tab: drop the result, leaving the setup unchanged.
    DiscardOptimisation,
    /// Optimise tab: solve the comfort/grip trade-off front (on the worker).
    RunPareto,
    /// Optimise tab: choose the next point of the front (more grip).
    NextParetoPoint,
    /// Optimise tab: choose the previous point of the front (more comfort).
    PrevParetoPoint,
}

impl Action {
    /// Parse a unit action by its snake_case name (`"next_tab"`).
    pub fn from_name(name: &str) -> Option<Action> {
        serde_json::from_value(serde_json::Value::String(name.to_string())).ok()
    }

    /// The snake_case names of every action that takes no argument, in
    /// declaration order: the list an error message offers. Read from the
    /// derived `Deserialize`, so a new variant is listed without being
    /// written down twice.
    pub fn unit_names() -> Vec<&'static str> {
        let mut variants: &'static [&'static str] = &[];
        let _ = Action::deserialize(VariantNames(&mut variants));
        variants.iter().copied().filter(|name| Action::from_name(name).is_some()).collect()
    }

    /// The snake_case name of the action.
    pub fn name(&self) -> String {
        match serde_json::to_value(self) {
            Ok(serde_json::Value::String(s)) => s,
            Ok(serde_json::Value::Object(map)) => map.keys().next().cloned().unwrap_or_default(),
            _ => String::new(),
        }
    }
}

/// A deserializer that only records the variant names an enum's derived
/// `Deserialize` asks for, then stops.
struct VariantNames<'a>(&'a mut &'static [&'static str]);

impl<'de> Deserializer<'de> for VariantNames<'_> {
    type Error = de::value::Error;

    fn deserialize_any<V: Visitor<'de>>(self, _visitor: V) -> Result<V::Value, Self::Error> {
        Err(de::Error::custom("only enums are introspected"))
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _name: &'static str,
        variants: &'static [&'static str],
        _visitor: V,
    ) -> Result<V::Value, Self::Error> {
        *self.0 = variants;
        Err(de::Error::custom("variant names recorded"))
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
        bytes byte_buf option unit unit_struct newtype_struct seq tuple
        tuple_struct map struct identifier ignored_any
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for a in [Action::NextTab, Action::MarkBaseline, Action::Save, Action::NudgeUp] {
            assert_eq!(Action::from_name(&a.name()), Some(a));
        }
        assert_eq!(Action::from_name("no_such_action"), None);
        assert_eq!(serde_json::to_string(&Action::Input('5')).unwrap(), r#"{"input":"5"}"#);
    }

    #[test]
    fn unit_names_are_every_unit_variant() {
        let names = Action::unit_names();
        assert_eq!(names.first(), Some(&"quit"));
        assert_eq!(names.last(), Some(&"prev_pareto_point"));
        assert!(names.contains(&"next_tyre_file") && names.contains(&"run_optimisation"));
        assert!(!names.contains(&"input"), "input takes a character");
        for name in &names {
            assert_eq!(Action::from_name(name).map(|a| a.name()).as_deref(), Some(*name));
        }
    }
}
