//! Drawing the whole screen from the app: tab bar, the shown tab, the
//! status line (editor, message or hint), and the overlays (key help
//! generated from the keymap, the unsaved-changes question). Below the
//! minimum size only a notice is drawn.

use ratatui::Frame;
use ratatui::layout::{Constraint, Flex, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph, Row, Table, Tabs, Wrap};

use super::app::{App, EditTarget, Question};

/// Smallest terminal the workbench draws in [columns, rows].
pub const MIN_SIZE: (u16, u16) = (80, 24);

/// Draw the app into the frame.
pub fn draw(app: &App, frame: &mut Frame) {
    let area = frame.area();
    if area.width < MIN_SIZE.0 || area.height < MIN_SIZE.1 {
        let text = format!(
            "Terminal too small: {}x{}.\nsetupbench needs at least {}x{}; enlarge the window (q quits).",
            area.width, area.height, MIN_SIZE.0, MIN_SIZE.1
        );
        frame.render_widget(Paragraph::new(text).wrap(Wrap { trim: true }), area);
        return;
    }
    let [bar, body, status] =
        Layout::vertical([Constraint::Length(1), Constraint::Min(0), Constraint::Length(1)]).areas(area);
    draw_tab_bar(app, frame, bar);
    app.tabs[app.active].render(&app.model, frame, body);
    draw_status(app, frame, status);
    if app.model.show_help {
        draw_help(app, frame, body);
    }
    if let Some(question) = app.model.question {
        draw_question(question, frame, body);
    }
}

fn draw_tab_bar(app: &App, frame: &mut Frame, area: Rect) {
    let titles: Vec<String> = app
        .tabs
        .iter()
        .map(|t| {
            let computing = if app.model.worker.is_computing(t.title()) { " (computing)" } else { "" };
            format!("{}{computing}", t.title())
        })
        .collect();
    let model = &app.model;
    let file = model.path.as_ref().map_or_else(|| model.doc.file().to_string(), |p| p.display().to_string());
    let mut marks = Vec::new();
    if model.is_dirty() {
        marks.push("modified".to_string());
    }
    if model.baseline.is_some() {
        marks.push("baseline set".to_string());
    }
    let right = format!(
        "{}  {file}{}  ? help ",
        model.setup().car.name,
        if marks.is_empty() { String::new() } else { format!(" [{}]", marks.join(", ")) }
    );
    // The tabs take the width they need (title plus padding each, and the
    // dividers); the car and file name get what is left and are cut first.
    let tabs_width: usize =
        titles.iter().map(|t| t.chars().count() + 2).sum::<usize>() + titles.len().saturating_sub(1);
    let [left_area, right_area] =
        Layout::horizontal([Constraint::Length(tabs_width as u16), Constraint::Min(0)]).areas(area);
    let tabs = Tabs::new(titles)
        .select(app.active)
        .highlight_style(Style::new().add_modifier(Modifier::REVERSED | Modifier::BOLD))
        .divider("|");
    frame.render_widget(tabs, left_area);
    frame.render_widget(Paragraph::new(right).style(Style::new().fg(Color::Gray)), right_area);
}

fn draw_status(app: &App, frame: &mut Frame, area: Rect) {
    let model = &app.model;
    let line = if let Some(editor) = &model.editor {
        let prompt = match &editor.target {
            EditTarget::Field(id) => {
                let now = model.row(id).map(super::setup_rows::value_text).unwrap_or_default();
                let unit = model.row(id).and_then(|r| r.dimension()).map_or("", |d| d.display_unit());
                let unit = if unit.is_empty() { String::new() } else { format!(", unit optional: {unit}") };
                format!("{id} (now {now}{unit}): ")
            }
            EditTarget::SavePath => "save as (file path): ".to_string(),
            EditTarget::ExportFormat => "export sheet, format (md, html, csv, json): ".to_string(),
            EditTarget::ExportPath(format) => format!("export {} sheet to (file path): ", format.extension()),
        };
        Line::from(vec![
            Span::styled(prompt, Style::new().fg(Color::Yellow)),
            Span::raw(format!("{}_", editor.buffer)),
            Span::styled("   enter apply, esc cancel", Style::new().fg(Color::Gray)),
        ])
    } else if let Some(message) = &model.message {
        let style = if message.error { Style::new().fg(Color::Red) } else { Style::new().fg(Color::Green) };
        Line::from(Span::styled(message.text.clone(), style))
    } else {
        Line::from(Span::styled(
            "tab: next tab  enter: edit  +/-: nudge  u: undo  b: baseline  ctrl-s: save  ?: help  q: quit",
            Style::new().fg(Color::Gray),
        ))
    };
    frame.render_widget(Paragraph::new(line), area);
}

fn centered(area: Rect, width: u16, height: u16) -> Rect {
    let [v] = Layout::vertical([Constraint::Length(height.min(area.height))]).flex(Flex::Center).areas(area);
    let [h] = Layout::horizontal([Constraint::Length(width.min(area.width))]).flex(Flex::Center).areas(v);
    h
}

fn draw_help(app: &App, frame: &mut Frame, area: Rect) {
    let mut rows = Vec::new();
    for (mode, lines) in app.keymap.help() {
        rows.push(Row::new([format!("[{}]", mode.name()), String::new()]).style(Style::new().fg(Color::Cyan)));
        for (keys, description) in lines {
            rows.push(Row::new([keys, description]));
        }
    }
    let height = rows.len() as u16 + 2;
    let help = Table::new(rows, [Constraint::Length(22), Constraint::Min(20)])
        .block(Block::new().borders(Borders::ALL).title(" keys (any key closes) "));
    let rect = centered(area, 96, height);
    frame.render_widget(Clear, rect);
    frame.render_widget(help, rect);
}

fn draw_question(question: Question, frame: &mut Frame, area: Rect) {
    let (title, text) = match question {
        Question::QuitUnsaved => (" quit ", "There are unsaved changes.\nQuit without saving?  y: quit   n: stay"),
        Question::OverwriteExport => (" export sheet ", "The file exists.\nReplace it?  y: replace   n: keep it"),
    };
    let rect = centered(area, 46, 4);
    frame.render_widget(Clear, rect);
    let block = Block::new().borders(Borders::ALL).title(title).style(Style::new().fg(Color::Yellow));
    frame.render_widget(Paragraph::new(text).block(block), rect);
}
