//! The Setup tab: every parameter of the setup as a tree of sections and
//! values with their units (see [`setup_rows`](crate::tui::setup_rows)),
//! beside the live results panel ([`results`](crate::tui::results)): the
//! watched quantities with their change from the baseline, and what the
//! selected field moves. Enter (or a digit) opens the editor on the
//! selected value; `+`/`-` nudge it by a 1-2-5 step near 2 %; a refused
//! value keeps the old one and shows the reason on its row. `+` rows are
//! optional fields and sections the setup does not have (enter or `A` adds
//! one, validated like the file); delete removes an optional one; `/`
//! filters the rows by name. Columns size to their content.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::Line;
use ratatui::widgets::{Block, Borders, Cell, Row, Table, TableState};

use super::Tab;
use crate::ride::quantities::{BandStatus, display_value};
use crate::tui::action::Action;
use crate::tui::app::{EditTarget, Editor, Model};
use crate::tui::optional::Addable;
use crate::tui::results::{Focus, PanelRow, panel_rows};
use crate::tui::setup_rows::{RowValue, SetupRow, matches, nudged, number_and_unit, value_text};
use crate::units::{Dimension, round_significant};

/// Rows moved by page up/down.
const PAGE: usize = 15;
/// Narrowest note column when a long text value widens the value column [columns].
const NOTE_MIN: u16 = 16;
/// Narrowest body that shows the results panel beside the list [columns];
/// narrower, the panel goes below it.
const SIDE_BY_SIDE: u16 = 110;

/// View state of the Setup tab: the selected line, by id.
#[derive(Debug, Default)]
pub struct SetupTab {
    /// Id of the selected value row, or `+PATH` of an absent optional
    /// field; `None`: the first line.
    selected: Option<String>,
}

/// One line of the parameter list.
#[derive(Debug, Clone, Copy)]
enum Item<'m> {
    /// A section header or a value of the setup.
    Row(&'m SetupRow),
    /// An optional field or section the setup does not have.
    Absent(&'m Addable),
}

impl Item<'_> {
    fn id(&self) -> String {
        match self {
            Item::Row(r) => r.id(),
            Item::Absent(a) => format!("+{}", a.path),
        }
    }

    fn selectable(&self) -> bool {
        match self {
            Item::Row(r) => r.value.is_some(),
            Item::Absent(_) => true,
        }
    }
}

/// The list's lines: the setup rows that pass the filter (and the sections
/// above them), each absent optional entry after its parent's last row.
fn items(model: &Model) -> Vec<Item<'_>> {
    let filter = model.filter.as_str();
    let mut out: Vec<Item> = model.rows.iter().map(Item::Row).collect();
    for a in &model.addable {
        let parent = a.parent();
        let within = |p: &str| parent.is_empty() || p == parent || p.starts_with(&format!("{parent}."));
        let at = if parent.is_empty() {
            out.len()
        } else {
            let last = out.iter().rposition(|i| match i {
                Item::Row(r) => within(&r.path),
                Item::Absent(b) => within(&b.path),
            });
            last.map_or(out.len(), |i| i + 1)
        };
        out.insert(at, Item::Absent(a));
    }
    if filter.is_empty() {
        return out;
    }
    let shown = |i: &Item| match i {
        Item::Row(r) => r.value.is_some() && matches(r, filter),
        Item::Absent(a) => a.path.to_lowercase().contains(&filter.to_lowercase()),
    };
    let path = |i: &Item| match i {
        Item::Row(r) => r.path.clone(),
        Item::Absent(a) => a.path.clone(),
    };
    let kept: Vec<String> = out.iter().filter(|i| shown(i)).map(path).collect();
    out.into_iter()
        .filter(|i| match i {
            Item::Row(r) if r.value.is_none() => kept.iter().any(|p| p.starts_with(&format!("{}.", r.path))),
            other => shown(other),
        })
        .collect()
}

impl SetupTab {
    /// Index of the selected line in `items`.
    fn index(&self, items: &[Item]) -> Option<usize> {
        let chosen = self.selected.as_ref().and_then(|id| items.iter().position(|i| i.selectable() && i.id() == *id));
        chosen.or_else(|| items.iter().position(Item::selectable))
    }

    /// The selected value row of `model` (`None` on a `+` row).
    pub fn selected<'m>(&self, model: &'m Model) -> Option<&'m SetupRow> {
        let items = items(model);
        match items.get(self.index(&items)?)? {
            Item::Row(r) => Some(r),
            Item::Absent(_) => None,
        }
    }

    fn selected_absent(&self, model: &Model) -> Option<String> {
        let items = items(model);
        match items.get(self.index(&items)?)? {
            Item::Absent(a) => Some(a.path.clone()),
            Item::Row(_) => None,
        }
    }

    fn move_by(&mut self, model: &Model, delta: isize) {
        let items = items(model);
        let selectable: Vec<usize> = (0..items.len()).filter(|&i| items[i].selectable()).collect();
        if selectable.is_empty() {
            return;
        }
        let here = self.index(&items).and_then(|i| selectable.iter().position(|&s| s == i)).unwrap_or(0);
        let next = (here as isize + delta).clamp(0, selectable.len() as isize - 1) as usize;
        self.selected = Some(items[selectable[next]].id());
    }
}

/// The list and panel areas of the tab's `area`.
fn split(model: &Model, focus: Focus, area: Rect) -> (Rect, Rect) {
    if area.width >= SIDE_BY_SIDE {
        let panel = (area.width * 2 / 5).clamp(64, 84);
        let [list, panel] = Layout::horizontal([Constraint::Min(0), Constraint::Length(panel)]).areas(area);
        (list, panel)
    } else {
        let wanted = panel_rows(&model.results, focus).len() as u16 + 3;
        let height = wanted.min(area.height / 2);
        let [list, panel] = Layout::vertical([Constraint::Min(0), Constraint::Length(height)]).areas(area);
        (list, panel)
    }
}

/// First line shown in a list of `visible` rows with line `selected`
/// selected: the list scrolls just enough to show it.
fn offset(selected: Option<usize>, visible: usize) -> usize {
    selected.map_or(0, |s| (s + 1).saturating_sub(visible.max(1)))
}

/// List rows visible in `list` (borders and the header take three).
fn visible_rows(list: Rect) -> usize {
    list.height.saturating_sub(3) as usize
}

impl Tab for SetupTab {
    fn title(&self) -> &'static str {
        "Setup"
    }

    fn select_field(&mut self, model: &Model, id: &str) -> bool {
        match model.rows.iter().find(|r| r.id() == id && r.value.is_some()) {
            Some(r) => {
                self.selected = Some(r.id());
                true
            }
            None => false,
        }
    }

    fn click(&mut self, model: &mut Model, area: Rect, column: u16, row: u16) {
        let focus = Focus::of(&self.selected(model).map(|r| r.path.clone()).unwrap_or_default());
        let (list, _) = split(model, focus, area);
        // Rows start below the top border and the header.
        if !list.contains((column, row).into()) || row < list.y + 2 {
            return;
        }
        let items = items(model);
        let first = offset(self.index(&items), visible_rows(list));
        if let Some(item) = items.get(first + (row - list.y - 2) as usize).filter(|i| i.selectable()) {
            self.selected = Some(item.id());
        }
    }

    fn update(&mut self, model: &mut Model, action: &Action) {
        match action {
            Action::Up => self.move_by(model, -1),
            Action::Down => self.move_by(model, 1),
            Action::PageUp => self.move_by(model, -(PAGE as isize)),
            Action::PageDown => self.move_by(model, PAGE as isize),
            Action::Home => self.move_by(model, -(items(model).len() as isize)),
            Action::End => self.move_by(model, items(model).len() as isize),
            Action::AddField | Action::StartEdit if self.selected_absent(model).is_some() => {
                let Some(path) = self.selected_absent(model) else { return };
                if model.add_optional(&path) {
                    // Select the first value of what was added.
                    let first = model
                        .rows
                        .iter()
                        .find(|r| r.value.is_some() && (r.path == path || r.path.starts_with(&format!("{path}."))));
                    self.selected = first.map(SetupRow::id);
                }
            }
            Action::AddField => model.editor = Some(Editor::new(EditTarget::AddField)),
            Action::RemoveField => {
                if let Some(row) = self.selected(model).cloned() {
                    model.remove_field(&row.path);
                }
            }
            Action::StartEdit | Action::Input(_) => {
                let Some(row) = self.selected(model) else { return };
                let mut editor = Editor::prefilled(EditTarget::Field(row.id()), value_text(row));
                if let Action::Input(c) = action {
                    editor.insert(*c);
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
        let selected_row = self.selected(model);
        let focus = Focus::of(&selected_row.map(|r| r.path.clone()).unwrap_or_default());
        let (list, panel) = split(model, focus, area);
        render_list(self, model, frame, list);
        render_panel(model, focus, selected_row, frame, panel);
    }
}

fn render_list(tab: &SetupTab, model: &Model, frame: &mut Frame, area: Rect) {
    let items = items(model);
    let selected = tab.index(&items);
    let base_rows = model.baseline.as_ref().map(|b| crate::tui::setup_rows::setup_rows(&b.setup));
    let editing = match &model.editor {
        Some(editor @ Editor { target: EditTarget::Field(id), .. }) => Some((id.as_str(), editor)),
        _ => None,
    };
    let note_for = |id: &str| model.message.as_ref().filter(|m| m.error && m.field.as_deref() == Some(id));
    let label_of = |item: &Item| match item {
        Item::Row(r) => format!("{}{}", "  ".repeat(r.depth), r.label),
        Item::Absent(a) => format!("{}+ {}", "  ".repeat(a.path.matches('.').count()), a.key()),
    };
    let value_of = |item: &Item| match item {
        Item::Row(r) => match &r.value {
            Some(RowValue::Quantity { si, dimension }) => {
                let (v, u) = number_and_unit(*si, *dimension);
                (v, u.to_string())
            }
            Some(RowValue::Text(_)) => (value_text(r), String::new()),
            None => (String::new(), String::new()),
        },
        Item::Absent(_) => (String::new(), String::new()),
    };
    // Columns as wide as their widest entry (headers included).
    let widest = |f: &dyn Fn(&Item) -> usize, header: &str| {
        items.iter().map(f).max().unwrap_or(0).max(header.chars().count()) as u16
    };
    let label_w = widest(&|i| label_of(i).chars().count(), "parameter");
    let unit_w = widest(&|i| value_of(i).1.chars().count(), "unit");
    // A long text (a description) may not squeeze the note column below
    // NOTE_MIN; the highlight symbol, borders and spacing take 7.
    let room = area.width.saturating_sub(label_w + unit_w + NOTE_MIN + 7);
    let value_w = widest(&|i| value_of(i).0.chars().count(), "value").max(8).min(room.max(8));
    let rows: Vec<Row> = items
        .iter()
        .map(|item| {
            let label = label_of(item);
            let row = match item {
                Item::Absent(a) => {
                    let note = format!("not set: enter adds it ({}'s values)", a.source);
                    let style = Style::new().fg(Color::DarkGray);
                    return Row::new([Cell::from(label), Cell::from(""), Cell::from(""), Cell::from(note)])
                        .style(style);
                }
                Item::Row(r) if r.value.is_none() => {
                    return Row::new([
                        Cell::from(label).style(Style::new().add_modifier(Modifier::BOLD).fg(Color::Cyan))
                    ]);
                }
                Item::Row(r) => r,
            };
            let id = row.id();
            let (value, unit) = value_of(item);
            let value_cell = match editing {
                Some((eid, editor)) if eid == id => {
                    Cell::from(Line::from(editor.spans())).style(Style::new().fg(Color::Black).bg(Color::Yellow))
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
    let mut title =
        if model.baseline.is_some() { " setup  (note: change from baseline) " } else { " setup " }.to_string();
    if !model.filter.is_empty() {
        title = format!(" setup  (filter \"{}\": / changes it, esc in it clears) ", model.filter);
    }
    let table = Table::new(
        rows,
        [Constraint::Length(label_w), Constraint::Length(value_w), Constraint::Length(unit_w), Constraint::Fill(1)],
    )
    .header(Row::new(["parameter", "value", "unit", "note"]).style(Style::new().add_modifier(Modifier::UNDERLINED)))
    .block(Block::new().borders(Borders::ALL).title(title))
    .row_highlight_style(Style::new().add_modifier(Modifier::REVERSED))
    .highlight_symbol("> ");
    let mut state = TableState::new().with_offset(offset(selected, visible_rows(area))).with_selected(selected);
    frame.render_stateful_widget(table, area, &mut state);
}

/// Change from the baseline in display units (`+0.123`); empty when equal
/// to the last shown digit or without a baseline value.
pub(crate) fn panel_delta(now: f64, base: Option<f64>, dimension: Dimension) -> String {
    let Some(base) = base else { return String::new() };
    let d = now - base;
    let text = display_value(d, dimension, BandStatus::NoTarget);
    if !d.is_finite() || text.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        return String::new();
    }
    if d > 0.0 { format!("+{text}") } else { text }
}

fn status_style(status: BandStatus) -> Style {
    match status {
        BandStatus::NoTarget => Style::new(),
        BandStatus::Inside => Style::new().fg(Color::Green),
        BandStatus::Outside => Style::new().fg(Color::Red).add_modifier(Modifier::BOLD),
    }
}

fn render_panel(model: &Model, focus: Focus, selected: Option<&SetupRow>, frame: &mut Frame, area: Rect) {
    let now = panel_rows(&model.results, focus);
    let base = model.baseline.as_ref().map(|b| panel_rows(&b.results, focus));
    let base_of = |label: &str| {
        base.as_ref()?.iter().find_map(|r| match r {
            PanelRow::Value { label: l, front, rear, .. } if l == label => Some((*front, *rear)),
            _ => None,
        })
    };
    let heading = Style::new().fg(Color::Cyan).add_modifier(Modifier::BOLD);
    let rows: Vec<Row> = now
        .iter()
        .map(|row| match row {
            PanelRow::Heading(t) => Row::new([Cell::from(t.clone())]).style(heading),
            PanelRow::Missing(t) => Row::new([Cell::from(format!("  {t}"))]).style(Style::new().fg(Color::DarkGray)),
            PanelRow::Value { label, dimension, front, rear, status } => {
                let b = base_of(label);
                Row::new([
                    Cell::from(format!("  {label}")),
                    Cell::from(display_value(*front, *dimension, status[0])).style(status_style(status[0])),
                    Cell::from(rear.map(|r| display_value(r, *dimension, status[1])).unwrap_or_default())
                        .style(status_style(status[1])),
                    Cell::from(panel_delta(*front, b.map(|b| b.0), *dimension)).style(Style::new().fg(Color::Yellow)),
                    Cell::from(match (rear, b.and_then(|b| b.1)) {
                        (Some(r), Some(br)) => panel_delta(*r, Some(br), *dimension),
                        _ => String::new(),
                    })
                    .style(Style::new().fg(Color::Yellow)),
                ])
            }
        })
        .collect();
    let (d1, d2) = if base.is_some() { ("Δ front", "Δ rear") } else { ("", "") };
    let on = selected.map_or(String::new(), |r| format!(" at {}", r.label));
    let title = if base.is_some() {
        format!(" results{on}  (Δ: change from baseline) ")
    } else {
        format!(" results{on}  (b marks a baseline) ")
    };
    // Values are at most 8 characters (`display_value`: "-1.234 !"); the
    // delta columns only with a baseline.
    let (w, dw) = (8, if base.is_some() { 8 } else { 0 });
    let table = Table::new(
        rows,
        [
            Constraint::Fill(1),
            Constraint::Length(w),
            Constraint::Length(w),
            Constraint::Length(dw),
            Constraint::Length(dw),
        ],
    )
    .header(Row::new(["", "front", "rear", d1, d2]).style(Style::new().add_modifier(Modifier::UNDERLINED)))
    .block(Block::new().borders(Borders::ALL).title(title));
    frame.render_widget(table, area);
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
