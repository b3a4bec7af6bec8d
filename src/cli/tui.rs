//! `setupbench tui [FILE]`: the interactive workbench on a setup file (the
//! embedded default without one), or with `--script` the headless runner
//! that plays a script on a virtual screen and dumps it (`docs/tui-script.md`).

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

use super::CliError;
use crate::setup::SetupDocument;
use crate::tui::{App, Keymap, Script, TuiError, run_interactive, run_script};

/// Arguments of `setupbench tui`.
#[derive(Debug, clap::Args)]
pub struct TuiArgs {
    /// Setup file (TOML); the embedded default setup when absent (then
    /// ctrl-s asks for a path).
    pub file: Option<PathBuf>,
    /// Play this script headless instead of opening the terminal.
    #[arg(long)]
    pub script: Option<PathBuf>,
    /// Virtual screen size for --script, COLUMNSxROWS.
    #[arg(long, default_value = "120x40", value_parser = parse_size)]
    pub size: (u16, u16),
    /// Where --script writes its dumps: a directory (one NAME.txt per
    /// dump) or `-` for stdout (the default).
    #[arg(long)]
    pub dump: Option<String>,
    /// Keymap file merged over the defaults (instead of the one in the
    /// config dir; --script uses only the defaults unless this is given).
    #[arg(long)]
    pub keymap: Option<PathBuf>,
}

fn parse_size(text: &str) -> Result<(u16, u16), String> {
    let bad = || format!("{text:?} is not a size; write COLUMNSxROWS, e.g. 120x40 (each 1..=1000)");
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let parse = |s: &str| s.trim().parse::<u16>().ok().filter(|n| (1..=1000).contains(n));
    Ok((parse(w).ok_or_else(bad)?, parse(h).ok_or_else(bad)?))
}

impl From<TuiError> for CliError {
    fn from(e: TuiError) -> Self {
        match e {
            TuiError::AssertFailed { .. } => CliError::CheckFailed(e.to_string()),
            // `tui --script ... | head`: the reader went away, exit 0 as
            // every other command does.
            TuiError::Io { source, .. } if source.kind() == std::io::ErrorKind::BrokenPipe => CliError::OutputClosed,
            TuiError::Io { .. } => CliError::Internal(e.to_string()),
            TuiError::Setup(s) => s.into(),
            TuiError::Keymap { .. } | TuiError::Script { .. } => CliError::BadInput(e.to_string()),
        }
    }
}

/// Run `setupbench tui`.
pub fn run(args: &TuiArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let (doc, path) = match &args.file {
        Some(path) => (SetupDocument::load(path)?, Some(path.clone())),
        None => (SetupDocument::embedded_default()?, None),
    };
    match &args.script {
        Some(script) => {
            let keymap = match &args.keymap {
                Some(file) => Keymap::with_user_file(file)?,
                None => Keymap::defaults(),
            };
            run_headless(App::new(doc, path, keymap), script, args, out)
        }
        None => {
            if args.dump.is_some() {
                return Err(CliError::bad("--dump needs --script"));
            }
            let keymap = match &args.keymap {
                Some(file) => Keymap::with_user_file(file)?,
                None => Keymap::load_user()?,
            };
            interactive(App::new(doc, path, keymap))
        }
    }
}

/// `setupbench` with no subcommand: the workbench on the embedded default.
pub fn run_default() -> Result<(), CliError> {
    let doc = SetupDocument::embedded_default()?;
    interactive(App::new(doc, None, Keymap::load_user()?))
}

fn interactive(mut app: App) -> Result<(), CliError> {
    if !std::io::stdout().is_terminal() || !std::io::stdin().is_terminal() {
        return Err(CliError::bad(
            "the interactive workbench needs a terminal, but stdin or stdout is not one; \
             run it in a terminal, use a subcommand (setupbench --help), or play a script \
             headless with `setupbench tui [FILE] --script SCRIPT`",
        ));
    }
    run_interactive(&mut app)?;
    Ok(())
}

fn run_headless(mut app: App, script_path: &Path, args: &TuiArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let file = script_path.display().to_string();
    let text = std::fs::read_to_string(script_path)
        .map_err(|e| CliError::bad(format!("{file}: cannot read the script: {e}")))?;
    let script = Script::parse(&text, &file)?;
    let dir = match args.dump.as_deref() {
        None | Some("-") => None,
        Some(dir) => {
            let dir = PathBuf::from(dir);
            std::fs::create_dir_all(&dir)
                .map_err(|e| CliError::bad(format!("{}: cannot create the dump directory: {e}", dir.display())))?;
            Some(dir)
        }
    };
    let mut sink = |name: &str, screen: &str| -> Result<(), TuiError> {
        match &dir {
            Some(dir) => {
                let path = dir.join(format!("{name}.txt"));
                crate::atomic_write::write_atomic(&path, screen.as_bytes(), true)
                    .map_err(|e| TuiError::io(path.display().to_string(), e))
            }
            None => write!(out, "--- dump {name} ---\n{screen}").map_err(|e| TuiError::io("stdout", e)),
        }
    };
    run_script(&mut app, &script, args.size, &mut sink)?;
    Ok(())
}
