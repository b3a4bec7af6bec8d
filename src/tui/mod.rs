//! The interactive workbench, Elm style: [`App`] is the model, [`Action`]
//! the verbs, [`update`] the only state change, `view::draw` a pure
//! function of the app. Keys come through the [`Keymap`] (data, merged
//! from the embedded defaults and the user's file). Tabs live in `tabs`,
//! one module each, listed in `tabs::registry`. Work longer than a frame
//! goes to the worker thread (results keyed by [`JobKey`]). The script
//! runner ([`Script`], [`run_script`]) drives the same code on a
//! `TestBackend` ([`test_terminal`], [`render_text`]). See `docs/tui.md` and
//! `docs/tui-script.md`.
//!
//! The submodules are private to the crate; what a caller needs (the
//! terminal entry point, the script runner, and the types the tests
//! inspect) is re-exported here.

pub(crate) mod action;
pub(crate) mod app;
pub(crate) mod editor;
pub(crate) mod error;
pub(crate) mod keymap;
pub(crate) mod mouse;
pub(crate) mod optional;
pub(crate) mod results;
pub(crate) mod script;
pub(crate) mod setup_rows;
pub(crate) mod tab_bar;
pub(crate) mod tabs;
pub(crate) mod text;
pub(crate) mod view;
pub(crate) mod worker;

use std::time::Duration;

use crossterm::event::{self, DisableMouseCapture, EnableMouseCapture, Event, KeyEventKind};

pub use action::Action;
pub use app::{App, EditTarget, Model, Question, handle_key, update};
pub use error::TuiError;
pub use keymap::{Key, Keymap};
pub use script::{Script, redraw, render_text, run_script, test_terminal};
pub use tabs::road::RoadView;
pub use tabs::tyre::{ALPHA_MAX, CURVE_POINTS, TyreCurves, shipped_tyre_files};
pub use worker::JobKey;

/// How long the event loop waits for input before polling the worker.
const POLL: Duration = Duration::from_millis(50);

/// Run the workbench on the real terminal until the user quits. The
/// terminal (alternate screen, cursor, raw mode, mouse reporting) is
/// restored on return, on SIGTERM, SIGINT and SIGHUP (after which the
/// process ends as the signal's default action would, so the shell sees
/// the usual status), and before a panic's message is printed. A panic in
/// the worker thread is the worker's to catch and show on its tab: the
/// hook leaves the terminal alone for it.
pub fn run_interactive(app: &mut App) -> Result<(), TuiError> {
    #[cfg(unix)]
    let mut signals = signal_hook::iterator::Signals::new(TERMINATING_SIGNALS)
        .map_err(|e| TuiError::io("cannot watch for termination signals", e))?;
    let mut terminal = ratatui::try_init().map_err(|e| TuiError::io("cannot set up the terminal", e))?;
    install_panic_hook();
    // Without mouse reporting (a terminal that refuses it) the keyboard still does everything.
    let _ = crossterm::execute!(std::io::stdout(), EnableMouseCapture);
    #[cfg(unix)]
    let (result, signal) = {
        let mut signal = None;
        let result = event_loop(app, &mut terminal, &mut || {
            signal = signals.pending().next();
            signal.is_some()
        });
        (result, signal)
    };
    #[cfg(not(unix))]
    let result = event_loop(app, &mut terminal, &mut || false);
    restore_terminal();
    #[cfg(unix)]
    if let Some(signal) = signal {
        // End as the signal would have ended us, now that the terminal is back.
        let _ = signal_hook::low_level::emulate_default_handler(signal);
    }
    result
}

/// Install the interactive workbench's panic hook over the current one: a
/// panic on any thread but the worker's restores the terminal (mouse
/// reporting off, alternate screen left, cursor shown, raw mode off), then
/// the current hook prints the message on the shell's screen. A panic on
/// the worker thread ([`WORKER_THREAD_NAME`]) is left to the worker, which
/// catches it and shows it on its tab: the hook does nothing, so the
/// workbench's screen stays as it is.
pub fn install_panic_hook() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if std::thread::current().name() == Some(worker::THREAD_NAME) {
            return;
        }
        restore_terminal();
        previous(info);
    }));
}

/// The name of the worker thread, whose panics the worker catches.
pub const WORKER_THREAD_NAME: &str = worker::THREAD_NAME;

/// The signals that end the workbench, after the terminal is restored.
#[cfg(unix)]
const TERMINATING_SIGNALS: [i32; 3] =
    [signal_hook::consts::SIGTERM, signal_hook::consts::SIGINT, signal_hook::consts::SIGHUP];

/// Put the terminal back as the shell had it: mouse reporting off, the
/// alternate screen left, the cursor shown, raw mode off (best effort: each
/// step is tried whatever the others do).
fn restore_terminal() {
    let mut out = std::io::stdout();
    let _ = crossterm::execute!(out, DisableMouseCapture, crossterm::cursor::Show);
    ratatui::restore();
}

/// Draw, read input and poll the worker until the user quits or
/// `interrupted` says a termination signal arrived.
fn event_loop(
    app: &mut App,
    terminal: &mut ratatui::DefaultTerminal,
    interrupted: &mut dyn FnMut() -> bool,
) -> Result<(), TuiError> {
    let mut redraw = true;
    while !app.should_quit && !interrupted() {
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
