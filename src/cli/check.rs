//! `setupbench check FILE`: the resolution stage every analysis runs, and
//! its report. Exit 0 when the setup loads, resolves (hardpoints solved) and
//! its tyre files read; exit 2 otherwise, with every problem on stderr.
//! Every warning another command would print is printed here too.

use std::io::Write;
use std::path::PathBuf;

use super::CliError;
use crate::handling::HandlingCar;
use crate::setup::SetupOrigin;

/// Arguments of `setupbench check`.
#[derive(Debug, clap::Args)]
pub struct CheckArgs {
    /// Setup file (TOML).
    pub file: PathBuf,
}

/// Run `setupbench check`.
pub fn run(args: &CheckArgs, out: &mut dyn Write) -> Result<(), CliError> {
    // Load, validate and resolve (kinematics), printing the resolution's warnings.
    let setup = super::load_resolved(&args.file)?;
    // The tyre files, read as the handling commands read them.
    let car = HandlingCar::from_setup(&setup, &SetupOrigin::File(args.file.clone()))
        .map_err(|e| CliError::bad(format!("{}: {e}", args.file.display())))?;
    for w in &car.warnings {
        eprintln!("setupbench: warning: {}: {w}", args.file.display());
    }
    writeln!(out, "{}: ok ({})", args.file.display(), setup.car.name)?;
    Ok(())
}
