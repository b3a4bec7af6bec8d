//! Drawing the whole screen from the app: tab bar, the shown tab, the
//! status line (editor, message or hint), and the overlays (key help
//! generated from the keymap, the unsaved-changes question). Below the
//! minimum size only a notice is drawn.

use ratatui::Frame;
use ratatui::layout::{Constraint, Flex, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph, Row, Table, Wrap};

use super::app::{App, EditTarget, Question};
use super::{tab_bar, text};

/// Smallest terminal the workbench draws in [columns, rows].
pub const MIN_SIZE: (u16, u16) = (80, 24);

/// The tab bar and the body of a screen `area`; `None` below the minimum
/// size (where only a notice is drawn).
pub fn regions(area: Rect) -> Option<(Rect, Rect)> {
    if area.width < MIN_SIZE.0 || area.height < MIN_SIZE.1 {
        return None;
    }
    let [bar, body, _] =
        Layout::vertical([Constraint::Length(1), Constraint::Min(0), Constraint::Length(1)]).areas(area);
    Some((bar, body))
}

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
    if let Some(message) = app.model.worker.failure(app.tabs[app.active].title()) {
        draw_job_failure(app.tabs[app.active].title(), message, frame, body);
    }
    draw_status(app, frame, status);
    if app.model.show_help {
        draw_help(app, frame, body);
    }
    if app.model.show_warnings {
        draw_warnings(app, frame, body);
    }
    if let Some(question) = app.model.question {
        draw_question(question, frame, body);
    }
}

/// The tab titles as drawn (with the "computing" or "failed" mark).
fn tab_titles(app: &App) -> Vec<String> {
    app.tabs
        .iter()
        .map(|t| {
            let mark = if app.model.worker.is_computing(t.title()) {
                " (computing)"
            } else if app.model.worker.failure(t.title()).is_some() {
                " (failed)"
            } else {
                ""
            };
            format!("{}{mark}", t.title())
        })
        .collect()
}

/// A tab's background computation panicked (a bug): say so over the top of
/// the tab, with the panic's message, and that the workbench goes on.
fn draw_job_failure(tab: &str, message: &str, frame: &mut Frame, area: Rect) {
    let inner = area.width.saturating_sub(2) as usize;
    let mut lines: Vec<Line> = Vec::new();
    let text = format!(
        "The {tab} computation failed (a bug in setupbench): {message}. The workbench keeps running and \
         nothing was lost; change the setup or its inputs to compute again."
    );
    for piece in text::wrap(&text, inner.max(1)).into_iter().take(area.height.saturating_sub(2).max(1) as usize) {
        lines.push(Line::from(piece));
    }
    let rect = Rect { height: (lines.len() as u16 + 2).min(area.height), ..area };
    frame.render_widget(Clear, rect);
    let block = Block::new().borders(Borders::ALL).title(" computation failed ").style(Style::new().fg(Color::Red));
    frame.render_widget(Paragraph::new(lines).block(block), rect);
}

/// The tab bar's layout at `width` columns (shared with the mouse's hit test).
pub fn tab_bar_layout(app: &App, width: u16) -> tab_bar::BarLayout {
    let lens: Vec<usize> = tab_titles(app).iter().map(|t| t.chars().count()).collect();
    tab_bar::layout(&lens, app.active, width)
}

fn draw_tab_bar(app: &App, frame: &mut Frame, area: Rect) {
    let titles = tab_titles(app);
    let bar = tab_bar_layout(app, area.width);
    let model = &app.model;
    let file = model.path.as_ref().map_or_else(|| model.doc.file().to_string(), |p| p.display().to_string());
    let mut marks = Vec::new();
    if model.is_dirty() {
        marks.push("modified".to_string());
    }
    if model.baseline.is_some() {
        marks.push("baseline set".to_string());
    }
    let marks = if marks.is_empty() { String::new() } else { format!(" [{}]", marks.join(", ")) };
    let mut spans = Vec::new();
    if bar.hidden_left {
        spans.push(Span::styled("‹ ", Style::new().fg(Color::Yellow)));
    }
    for (k, slot) in bar.slots.iter().enumerate() {
        if k > 0 {
            spans.push(Span::raw("|"));
        }
        let style = if slot.index == app.active {
            Style::new().add_modifier(Modifier::REVERSED | Modifier::BOLD)
        } else {
            Style::new()
        };
        spans.push(Span::styled(format!(" {} ", titles[slot.index]), style));
    }
    if bar.hidden_right {
        spans.push(Span::styled(" ›", Style::new().fg(Color::Yellow)));
    }
    // The car and file get what the tabs leave; the path is shortened from
    // the left so its file name stays.
    let room = area.width.saturating_sub(bar.used) as usize;
    let fixed = format!("{}  ", model.setup().car.name);
    let tail = format!("{marks}  ? help ");
    let path_room = room.saturating_sub(fixed.chars().count() + tail.chars().count() + 2);
    let right = if path_room >= 12 {
        format!("  {fixed}{}{tail}", text::shorten_left(&file, path_room))
    } else {
        // Little room: the file (its name last, so it stays) and the marks.
        format!("  {}", text::shorten_left(&format!("{file}{marks}"), room.saturating_sub(2)))
    };
    spans.push(Span::styled(right, Style::new().fg(Color::Gray)));
    frame.render_widget(Paragraph::new(Line::from(spans)), area);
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
            EditTarget::Filter => "filter parameters by name: ".to_string(),
            EditTarget::AddField => "add field (PATH = VALUE, e.g. front.sheet.caster = 7 deg): ".to_string(),
            EditTarget::PadTargets => "pad targets (e.g. front_ride_height=31mm,cross_weight=50%): ".to_string(),
        };
        let hint = match editor.target {
            EditTarget::Filter => "   enter keep, esc clear",
            _ => "   enter apply, esc cancel",
        };
        let mut spans = vec![Span::styled(prompt, Style::new().fg(Color::Yellow))];
        spans.extend(editor.spans());
        spans.push(Span::styled(hint, Style::new().fg(Color::Gray)));
        Line::from(spans)
    } else if let Some(message) = &model.message {
        let style = if message.error { Style::new().fg(Color::Red) } else { Style::new().fg(Color::Green) };
        Line::from(warning_mark(app).into_iter().chain([Span::styled(message.text.clone(), style)]).collect::<Vec<_>>())
    } else if let Some(mark) = warning_mark(app) {
        Line::from(vec![
            mark,
            Span::styled("tab: next tab  enter: edit  ?: help  q: quit", Style::new().fg(Color::Gray)),
        ])
    } else {
        Line::from(Span::styled(
            "tab: next tab  enter: edit  +/-: nudge  u: undo  b: baseline  ctrl-s: save  ?: help  q: quit",
            Style::new().fg(Color::Gray),
        ))
    };
    frame.render_widget(Paragraph::new(line), area);
}

/// `! N warning(s) (w shows them)` when the setup has warnings.
fn warning_mark(app: &App) -> Option<Span<'static>> {
    let n = app.model.warnings.len();
    (n > 0).then(|| {
        let s = if n == 1 { "" } else { "s" };
        Span::styled(format!("! {n} warning{s} (w shows) "), Style::new().fg(Color::Black).bg(Color::Yellow))
    })
}

fn centered(area: Rect, width: u16, height: u16) -> Rect {
    let [v] = Layout::vertical([Constraint::Length(height.min(area.height))]).flex(Flex::Center).areas(area);
    let [h] = Layout::horizontal([Constraint::Length(width.min(area.width))]).flex(Flex::Center).areas(v);
    h
}

fn draw_help(app: &App, frame: &mut Frame, area: Rect) {
    let width = area.width.min(110);
    let keys_width = 22u16;
    // Borders (2) and the table's column spacing (1).
    let text_width = width.saturating_sub(keys_width + 3).max(10) as usize;
    let mut rows = Vec::new();
    // Borders.
    let mut height = 2u16;
    for (mode, lines) in app.keymap.help() {
        rows.push(Row::new([format!("[{}]", mode.name()), String::new()]).style(Style::new().fg(Color::Cyan)));
        height += 1;
        for (keys, description) in lines {
            let wrapped = text::wrap(&description, text_width);
            let lines = wrapped.len() as u16;
            rows.push(Row::new([keys, wrapped.join("\n")]).height(lines));
            height += lines;
        }
    }
    let help = Table::new(rows, [Constraint::Length(keys_width), Constraint::Min(10)])
        .block(Block::new().borders(Borders::ALL).title(" keys (any key closes) "));
    let rect = centered(area, width, height);
    frame.render_widget(Clear, rect);
    frame.render_widget(help, rect);
}

/// The setup's warnings in full, wrapped, in a popup.
fn draw_warnings(app: &App, frame: &mut Frame, area: Rect) {
    let width = area.width.min(110);
    let inner = width.saturating_sub(4) as usize;
    let mut lines: Vec<Line> = Vec::new();
    if app.model.warnings.is_empty() {
        lines.push(Line::from("no warnings"));
    }
    for w in &app.model.warnings {
        for (k, piece) in text::wrap(w, inner.saturating_sub(2)).into_iter().enumerate() {
            lines.push(Line::from(format!("{}{piece}", if k == 0 { "- " } else { "  " })));
        }
    }
    let rect = centered(area, width, lines.len() as u16 + 2);
    frame.render_widget(Clear, rect);
    let block =
        Block::new().borders(Borders::ALL).title(" warnings (any key closes) ").style(Style::new().fg(Color::Yellow));
    frame.render_widget(Paragraph::new(lines).block(block), rect);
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
