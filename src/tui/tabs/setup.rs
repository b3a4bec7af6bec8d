//! The Setup tab: every parameter of the setup as a tree of sections and
//! values with their units, derived from the model (see
//! [`setup_rows`](crate::tui::setup_rows)). Enter (or a digit) opens the
//! editor on the selected value; `+`/`-` nudge it by a 1-2-5 step near 2 %;
//! a refused value keeps the old one and shows the reason on its row.

use ratatui::Frame;
use ratatui::layout::{Constraint, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::widgets::{Block, Borders, Cell, Row, Table, TableState};

use super::Tab;
use crate::tui::action::Action;
use crate::tui::app::{EditTarget, Editor, Model};
use crate::tui::setup_rows::{RowValue, SetupRow, nudged, number_and_unit, value_text};
use crate::units::round_significant;

/// Rows moved by page up/down.
const PAGE: usize = 15;

/// View state of the Setup tab: the selected row.
#[derive(Debug, Default)]
pub struct SetupTab {
    /// Index into the model's rows (a value row once moved).
    cursor: usize,
}

impl SetupTab {
    /// The selected value row of `model`.
    pub fn selected<'m>(&self, model: &'m Model) -> Option<&'m SetupRow> {
        let value_rows: Vec<usize> = value_indices(model);
        let i = value_rows.iter().copied().find(|&i| i >= self.cursor).or(value_rows.last().copied())?;
        model.rows.get(i)
    }

    fn move_by(&mut self, model: &Model, delta: isize) {
        let values = value_indices(model);
        if values.is_empty() {
            return;
        }
        let here = values.iter().position(|&i| i >= self.cursor).unwrap_or(values.len() - 1);
        let next = (here as isize + delta).clamp(0, values.len() as isize - 1) as usize;
        self.cursor = values[next];
    }
}

fn value_indices(model: &Model) -> Vec<usize> {
    model.rows.iter().enumerate().filter(|(_, r)| r.value.is_some()).map(|(i, _)| i).collect()
}

impl Tab for SetupTab {
    fn title(&self) -> &'static str {
        "Setup"
    }

    fn select_field(&mut self, model: &Model, id: &str) -> bool {
        match model.rows.iter().position(|r| r.id() == id && r.value.is_some()) {
            Some(i) => {
                self.cursor = i;
                true
            }
            None => false,
        }
    }

    fn update(&mut self, model: &mut Model, action: &Action) {
        match action {
            Action::Up => self.move_by(model, -1),
            Action::Down => self.move_by(model, 1),
            Action::PageUp => self.move_by(model, -(PAGE as isize)),
            Action::PageDown => self.move_by(model, PAGE as isize),
            Action::Home => self.move_by(model, -(model.rows.len() as isize)),
            Action::End => self.move_by(model, model.rows.len() as isize),
            Action::StartEdit | Action::Input(_) => {
                let Some(row) = self.selected(model) else { return };
                let mut editor = Editor { target: EditTarget::Field(row.id()), buffer: String::new() };
                if let Action::Input(c) = action {
                    editor.buffer.push(*c);
                }
                model.editor = Some(editor);
            }
            Action::NudgeUp | Action::NudgeDown => {
                let Some(row) = self.selected(model).cloned() else { return };
                let direction = if *action == Action::NudgeUp { 1.0 } else { -1.0 };
                if let Some(RowValue::Quantity { si, dimension }) = row.value {
                    model.set_field_si(&row.id(), nudged(si, dimension, direction));
                }
            }
            _ => {}
        }
    }

    fn render(&self, model: &Model, frame: &mut Frame, area: Rect) {
        let selected = self.selected(model).map(SetupRow::id);
        let base_rows = model.baseline.as_ref().map(|b| crate::tui::setup_rows::setup_rows(&b.setup));
        let editing = match &model.editor {
            Some(Editor { target: EditTarget::Field(id), buffer }) => Some((id.as_str(), buffer.as_str())),
            _ => None,
        };
        let note_for = |id: &str| model.message.as_ref().filter(|m| m.error && m.field.as_deref() == Some(id));
        let mut selected_index = None;
        let rows: Vec<Row> = model
            .rows
            .iter()
            .enumerate()
            .map(|(i, row)| {
                let id = row.id();
                let label = format!("{}{}", "  ".repeat(row.depth), row.label);
                if row.value.is_none() {
                    return Row::new([
                        Cell::from(label).style(Style::new().add_modifier(Modifier::BOLD).fg(Color::Cyan))
                    ]);
                }
                if Some(&id) == selected.as_ref() {
                    selected_index = Some(i);
                }
                let (value, unit) = match &row.value {
                    Some(RowValue::Quantity { si, dimension }) => number_and_unit(*si, *dimension),
                    _ => (value_text(row), ""),
                };
                let value_cell = match editing {
                    Some((eid, buffer)) if eid == id => {
                        Cell::from(format!("{buffer}_")).style(Style::new().fg(Color::Black).bg(Color::Yellow))
                    }
                    _ => Cell::from(value),
                };
                let base = base_rows.as_ref().and_then(|b| b.iter().find(|r| r.id() == id));
                let delta = base.map(|b| delta_text(row, b)).unwrap_or_default();
                let note = match note_for(&id) {
                    Some(m) => Cell::from(format!("x {}", m.text)).style(Style::new().fg(Color::Red)),
                    None => Cell::from(delta),
                };
                Row::new([Cell::from(label), value_cell, Cell::from(unit), note])
            })
            .collect();
        let title = if model.baseline.is_some() { " setup  (last column: change from baseline) " } else { " setup " };
        let table = Table::new(
            rows,
            [Constraint::Length(34), Constraint::Length(30), Constraint::Length(8), Constraint::Min(10)],
        )
        .header(Row::new(["parameter", "value", "unit", "note"]).style(Style::new().add_modifier(Modifier::UNDERLINED)))
        .block(Block::new().borders(Borders::ALL).title(title))
        .row_highlight_style(Style::new().add_modifier(Modifier::REVERSED))
        .highlight_symbol("> ");
        let mut state = TableState::new().with_selected(selected_index);
        frame.render_stateful_widget(table, area, &mut state);
    }
}

/// Change of a row from its baseline row, in display units; empty when equal.
fn delta_text(row: &SetupRow, base: &SetupRow) -> String {
    match (&row.value, &base.value) {
        (Some(RowValue::Quantity { si, dimension }), Some(RowValue::Quantity { si: b, .. })) => {
            let d = round_significant(dimension.to_display(*si) - dimension.to_display(*b), 6);
            if d == 0.0 {
                String::new()
            } else {
                let unit = dimension.display_unit();
                let sign = if d > 0.0 { "+" } else { "" };
                format!("{sign}{d} {unit}").trim_end().to_string()
            }
        }
        (Some(RowValue::Text(t)), Some(RowValue::Text(b))) if t != b => format!("was {b:?}"),
        _ => String::new(),
    }
}
