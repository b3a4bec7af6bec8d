//! The headless runner: plays a script of keys, typed text and actions
//! against ratatui's `TestBackend` through the same [`update`] and [`draw`]
//! as the interactive app, and hands the screen (plain text) to a sink at
//! each `dump`. Format: `docs/tui-script.md`.
//!
//! ```text
//! # comment
//! key tab            # a key, spelled as in the keymap
//! type 25 N/mm       # characters typed into the editor (opened if closed)
//! action next_tab    # an action by name
//! select front.suspension.decoupled.heave_spring   # select a Setup row
//! click 12 0         # a left click at column 12, row 0 (0-based)
//! scroll down 10 5   # a wheel notch at column 10, row 5
//! dump NAME          # write the screen
//! assert-contains TEXT
//! ```

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;

use super::action::Action;
use super::app::{App, handle_key, update};
use super::error::TuiError;
use super::keymap::Key;
use super::mouse::{MouseInput, handle_mouse};
use super::view::draw;

/// One script command.
#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    Key(Key),
    Type(String),
    Action(Action),
    Select(String),
    Tab(String),
    Mouse(MouseInput),
    Dump(String),
    AssertContains(String),
}

/// A parsed script: commands with their 1-based line numbers.
#[derive(Debug, Clone, PartialEq)]
pub struct Script {
    /// Name used in messages (path or label).
    pub file: String,
    /// Each command with its 1-based line number, in file order.
    pub commands: Vec<(usize, Command)>,
}

impl Script {
    /// Parse script `text` (named `file` in errors). Every bad line is an
    /// error with its line number; nothing runs until all lines parse.
    pub fn parse(text: &str, file: &str) -> Result<Script, TuiError> {
        let mut commands = Vec::new();
        for (i, raw) in text.lines().enumerate() {
            let line = i + 1;
            let trimmed = raw.trim();
            if trimmed.is_empty() || trimmed.starts_with('#') {
                continue;
            }
            let (word, rest) = trimmed.split_once(char::is_whitespace).unwrap_or((trimmed, ""));
            let rest = rest.trim();
            let bad = |reason: String| TuiError::Script { file: file.to_string(), line, reason };
            let need = |what: &str| {
                if rest.is_empty() { Err(bad(format!("`{word}` needs {what}"))) } else { Ok(rest.to_string()) }
            };
            let command = match word {
                "key" => Command::Key(Key::parse(&need("a key name")?).map_err(bad)?),
                // Text after `type ` is typed verbatim, inner spaces included.
                "type" => Command::Type(need("text to type")?),
                "action" => {
                    let name = need("an action name")?;
                    Command::Action(Action::from_name(&name).ok_or_else(|| {
                        bad(format!("unknown action {name:?}; actions: {}", Action::unit_names().join(", ")))
                    })?)
                }
                "select" => Command::Select(need("a setup field path")?),
                "tab" => Command::Tab(need("a tab title")?),
                "click" | "scroll" => Command::Mouse(parse_mouse(word, rest).map_err(bad)?),
                "dump" => {
                    let name = need("a name")?;
                    if name.contains(['/', '\\']) || name.starts_with('.') {
                        return Err(bad(format!("dump name {name:?} must be a plain file name")));
                    }
                    Command::Dump(name)
                }
                "assert-contains" => Command::AssertContains(need("the text to look for")?),
                other => {
                    return Err(bad(format!(
                        "unknown command {other:?}; commands: key, type, action, select, tab, click, scroll, dump, assert-contains, # comment"
                    )));
                }
            };
            commands.push((line, command));
        }
        Ok(Script { file: file.to_string(), commands })
    }
}

/// `click COLUMN ROW` or `scroll up|down COLUMN ROW` (0-based cells).
fn parse_mouse(word: &str, rest: &str) -> Result<MouseInput, String> {
    let parts: Vec<&str> = rest.split_whitespace().collect();
    let cell = |c: &str, r: &str| -> Result<(u16, u16), String> {
        let n = |s: &str| s.parse::<u16>().map_err(|_| format!("{s:?} is not a cell number (0-based, 0..65535)"));
        Ok((n(c)?, n(r)?))
    };
    match (word, parts.as_slice()) {
        ("click", [c, r]) => cell(c, r).map(|(column, row)| MouseInput::Click { column, row }),
        ("scroll", ["up", c, r]) => cell(c, r).map(|(column, row)| MouseInput::ScrollUp { column, row }),
        ("scroll", ["down", c, r]) => cell(c, r).map(|(column, row)| MouseInput::ScrollDown { column, row }),
        ("click", _) => Err("`click` needs COLUMN ROW (0-based): click 12 0".into()),
        _ => Err("`scroll` needs up|down COLUMN ROW (0-based): scroll down 10 5".into()),
    }
}

/// The screen buffer as plain text: one line per row, trailing blanks cut.
pub fn buffer_text(buffer: &Buffer) -> String {
    let area = buffer.area;
    let mut out = String::new();
    for y in area.top()..area.bottom() {
        let mut line = String::new();
        for x in area.left()..area.right() {
            line.push_str(buffer[(x, y)].symbol());
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

/// Draw `app` at `width` x `height` and return the screen as text.
pub fn render_text(app: &App, width: u16, height: u16) -> String {
    let mut terminal = test_terminal(width, height);
    redraw(&mut terminal, app);
    buffer_text(terminal.backend().buffer())
}

/// A terminal on a `TestBackend` (which cannot fail).
pub fn test_terminal(width: u16, height: u16) -> Terminal<TestBackend> {
    let Ok(terminal) = Terminal::new(TestBackend::new(width, height));
    terminal
}

/// Draw `app` on a test terminal.
pub fn redraw(terminal: &mut Terminal<TestBackend>, app: &App) {
    let Ok(_) = terminal.draw(|frame| draw(app, frame));
}

/// Play `script` on `app` at `size` [columns, rows]; `dump(name, screen)`
/// receives each dumped screen. Stops early when the app quits.
pub fn run_script(
    app: &mut App,
    script: &Script,
    size: (u16, u16),
    dump: &mut dyn FnMut(&str, &str) -> Result<(), TuiError>,
) -> Result<(), TuiError> {
    let mut terminal = test_terminal(size.0, size.1);
    for (line, command) in &script.commands {
        match command {
            Command::Key(key) => handle_key(app, *key),
            Command::Type(text) => text.chars().for_each(|c| update(app, Action::Input(c))),
            Command::Action(action) => update(app, action.clone()),
            Command::Select(id) => {
                if !app.select_row(id) {
                    return Err(TuiError::Script {
                        file: script.file.clone(),
                        line: *line,
                        reason: format!("no setup field {id:?} in this setup"),
                    });
                }
            }
            Command::Tab(title) => {
                if !app.select_tab(title) {
                    let titles: Vec<&str> = app.tabs.iter().map(|t| t.title()).collect();
                    return Err(TuiError::Script {
                        file: script.file.clone(),
                        line: *line,
                        reason: format!("no tab {title:?}; tabs: {}", titles.join(", ")),
                    });
                }
            }
            Command::Mouse(input) => handle_mouse(app, *input, size),
            Command::Dump(_) | Command::AssertContains(_) => {}
        }
        app.model.worker.wait_idle();
        redraw(&mut terminal, app);
        let screen = || buffer_text(terminal.backend().buffer());
        match command {
            Command::Dump(name) => dump(name, &screen())?,
            Command::AssertContains(text) if !screen().contains(text.as_str()) => {
                return Err(TuiError::AssertFailed {
                    file: script.file.clone(),
                    line: *line,
                    text: text.clone(),
                    screen: screen(),
                });
            }
            _ => {}
        }
        if app.should_quit {
            break;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_lines_name_file_and_line() {
        let e = Script::parse("# ok\nkey tab\nfly away\n", "s.txt").unwrap_err().to_string();
        assert!(e.starts_with("s.txt:3: unknown command \"fly\""), "{e}");
        let e = Script::parse("key hyper\n", "s.txt").unwrap_err().to_string();
        assert!(e.starts_with("s.txt:1: unknown key"), "{e}");
        let e = Script::parse("\naction jump\n", "s.txt").unwrap_err().to_string();
        assert!(e.starts_with("s.txt:2: unknown action \"jump\""), "{e}");
        let e = Script::parse("dump\n", "s.txt").unwrap_err().to_string();
        assert!(e.contains("s.txt:1: `dump` needs a name"), "{e}");
    }

    #[test]
    fn mouse_lines_parse_and_bad_ones_say_the_form() {
        let s = Script::parse("click 12 0\nscroll down 3 4\nscroll up 0 1\n", "s").unwrap();
        assert_eq!(s.commands[0].1, Command::Mouse(MouseInput::Click { column: 12, row: 0 }));
        assert_eq!(s.commands[1].1, Command::Mouse(MouseInput::ScrollDown { column: 3, row: 4 }));
        assert_eq!(s.commands[2].1, Command::Mouse(MouseInput::ScrollUp { column: 0, row: 1 }));
        let e = Script::parse("click 1\n", "s.txt").unwrap_err().to_string();
        assert!(e.starts_with("s.txt:1: `click` needs COLUMN ROW"), "{e}");
        let e = Script::parse("\nscroll sideways 1 2\n", "s.txt").unwrap_err().to_string();
        assert!(e.starts_with("s.txt:2: `scroll` needs up|down"), "{e}");
        let e = Script::parse("click -1 2\n", "s.txt").unwrap_err().to_string();
        assert!(e.contains("\"-1\" is not a cell number"), "{e}");
    }

    #[test]
    fn type_keeps_inner_spaces() {
        let s = Script::parse("type 25 N/mm\n", "s").unwrap();
        assert_eq!(s.commands, vec![(1, Command::Type("25 N/mm".into()))]);
    }
}
