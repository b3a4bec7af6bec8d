//! `setupbench check FILE`: validate a setup; exit 0 when valid, 2 otherwise,
//! with every problem listed on stderr.

use std::io::Write;
use std::path::PathBuf;

use super::CliError;
use crate::setup::load_setup;

/// Arguments of `setupbench check`.
#[derive(Debug, clap::Args)]
pub struct CheckArgs {
    /// Setup file (TOML).
    pub file: PathBuf,
}

/// Run `setupbench check`.
pub fn run(args: &CheckArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let setup = load_setup(&args.file)?;
    writeln!(out, "{}: ok ({})", args.file.display(), setup.car.name)?;
    Ok(())
}
