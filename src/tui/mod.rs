//! The interactive workbench, Elm style: [`App`] is the model, [`Action`]
//! the verbs, [`update`] the only state change, [`view::draw`] a pure
//! function of the app. Keys come through the [`Keymap`] (data, merged
//! from the embedded defaults and the user's file). Tabs live in
//! [`tabs`], one module each, listed in [`tabs::registry`]. Work longer
//! than a frame goes to the [`worker`]. The [`script`] runner drives the
//! same code on a `TestBackend`. See `docs/tui.md` and `docs/tui-script.md`.

pub mod action;
pub mod app;
pub mod editor;
pub mod error;
pub mod keymap;
pub mod mouse;
pub mod optional;
pub mod results;
pub mod script;
pub mod setup_rows;
pub mod tab_bar;
pub mod tabs;
pub mod text;
pub mod view;
pub mod worker;

use std::time::Duration;

use crossterm::event::{self, DisableMouseCapture, EnableMouseCapture, Event, KeyEventKind};

pub use action::Action;
pub use app::{App, Model, handle_key, update};
pub use error::TuiError;
pub use keymap::{Key, Keymap};
pub use script::{Script, render_text, run_script};

/// How long the event loop waits for input before polling the worker.
const POLL: Duration = Duration::from_millis(50);

/// Run the workbench on the real terminal until the user quits. The
/// terminal is restored on return and, through the panic hook ratatui
/// installs, before a panic message is printed.
pub fn run_interactive(app: &mut App) -> Result<(), TuiError> {
    let mut terminal = ratatui::try_init().map_err(|e| TuiError::io("cannot set up the terminal", e))?;
    // Without mouse reporting (a terminal that refuses it) the keyboard still does everything.
    let mouse = crossterm::execute!(std::io::stdout(), EnableMouseCapture).is_ok();
    let result = event_loop(app, &mut terminal);
    if mouse {
        let _ = crossterm::execute!(std::io::stdout(), DisableMouseCapture);
    }
    ratatui::restore();
    result
}

fn event_loop(app: &mut App, terminal: &mut ratatui::DefaultTerminal) -> Result<(), TuiError> {
    let mut redraw = true;
    while !app.should_quit {
        if redraw {
            terminal.draw(|frame| view::draw(app, frame)).map_err(|e| TuiError::io("drawing", e))?;
            redraw = false;
        }
        if event::poll(POLL).map_err(|e| TuiError::io("reading the terminal", e))? {
            match event::read().map_err(|e| TuiError::io("reading the terminal", e))? {
                Event::Key(key) if key.kind != KeyEventKind::Release => {
                    if let Some(key) = Key::from_event(&key) {
                        handle_key(app, key);
                    }
                    redraw = true;
                }
                Event::Mouse(event) => {
                    if let Some(input) = mouse::MouseInput::from_event(&event) {
                        let size = terminal.size().map_err(|e| TuiError::io("reading the terminal size", e))?;
                        mouse::handle_mouse(app, input, (size.width, size.height));
                        redraw = true;
                    }
                }
                Event::Resize(..) => redraw = true,
                _ => {}
            }
        }
        redraw |= app.model.worker.poll();
    }
    Ok(())
}
