//! The `setupbench` binary: parse arguments, dispatch, map errors to exit
//! codes. No logic lives here.

use std::io::Write;
use std::process::ExitCode;

use clap::Parser;
use setupbench::cli::{self, Cli};

fn main() -> ExitCode {
    let args = match Cli::try_parse() {
        Ok(args) => args,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let result = match args.command {
        // No subcommand: the workbench on the embedded default setup.
        None => cli::tui::run_default(),
        Some(command) => {
            let stdout = std::io::stdout();
            let mut out = stdout.lock();
            let result = cli::run(&command, &mut out);
            let _ = out.flush();
            result
        }
    };
    match result {
        Ok(()) | Err(cli::CliError::OutputClosed) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("setupbench: {e}");
            ExitCode::from(e.exit_code() as u8)
        }
    }
}
