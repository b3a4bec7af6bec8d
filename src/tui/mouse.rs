//! Mouse input (crossterm events): a click on a tab selects it, a click on
//! a row of a list selects that row, the wheel scrolls the list (three
//! rows a notch). The keyboard stays complete on its own; the headless
//! script plays the same inputs (`click X Y`, `scroll up|down X Y`).

use crossterm::event::{MouseEvent, MouseEventKind};
use ratatui::layout::Rect;

use super::action::Action;
use super::app::{App, update};
use super::view;

/// Rows the wheel moves per notch.
const WHEEL_ROWS: usize = 3;

/// A mouse input the workbench acts on, at a cell (column, row from the
/// top-left corner, 0-based).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MouseInput {
    /// Left button pressed.
    Click { column: u16, row: u16 },
    /// Wheel towards the user's screen top (scroll up).
    ScrollUp { column: u16, row: u16 },
    /// Wheel the other way.
    ScrollDown { column: u16, row: u16 },
}

impl MouseInput {
    /// The input of a terminal mouse event, if the workbench uses it.
    pub fn from_event(event: &MouseEvent) -> Option<MouseInput> {
        let (column, row) = (event.column, event.row);
        match event.kind {
            MouseEventKind::Down(crossterm::event::MouseButton::Left) => Some(MouseInput::Click { column, row }),
            MouseEventKind::ScrollUp => Some(MouseInput::ScrollUp { column, row }),
            MouseEventKind::ScrollDown => Some(MouseInput::ScrollDown { column, row }),
            _ => None,
        }
    }
}

/// Apply a mouse input on a screen of `size` [columns, rows]. Popups close
/// on a click; an open editor or question ignores the mouse.
pub fn handle_mouse(app: &mut App, input: MouseInput, size: (u16, u16)) {
    let model = &mut app.model;
    if model.show_help || model.show_warnings {
        if let MouseInput::Click { .. } = input {
            model.show_help = false;
            model.show_warnings = false;
        }
        return;
    }
    if model.editor.is_some() || model.question.is_some() {
        return;
    }
    let screen = Rect::new(0, 0, size.0, size.1);
    let Some((bar, body)) = view::regions(screen) else { return };
    match input {
        MouseInput::Click { column, row } if row == bar.y => {
            if let Some(i) = view::tab_bar_layout(app, bar.width).hit(column) {
                app.show_tab(i);
            }
        }
        MouseInput::Click { column, row } => {
            if body.contains((column, row).into()) {
                let tab = &mut app.tabs[app.active];
                tab.click(&mut app.model, body, column, row);
            }
        }
        MouseInput::ScrollUp { .. } => (0..WHEEL_ROWS).for_each(|_| update(app, Action::Up)),
        MouseInput::ScrollDown { .. } => (0..WHEEL_ROWS).for_each(|_| update(app, Action::Down)),
    }
}
