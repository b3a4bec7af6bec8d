//! `setupbench check FILE`: the resolution stage every analysis runs, and
//! its report. Exit 0 when the setup loads, resolves (hardpoints solved) and
//! its tyre files read; exit 2 otherwise, with every problem on stderr.
//! Every warning another command would print is printed here too (typed
//! values against the hardpoints, tyre rates against the files, implausible
//! values); `--strict` makes any warning exit 2.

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
    /// Treat every warning as an error (exit 2 when there is any).
    #[arg(long)]
    pub strict: bool,
}

/// Run `setupbench check`.
pub fn run(args: &CheckArgs, out: &mut dyn Write) -> Result<(), CliError> {
    // Load, validate and resolve (kinematics), with the resolution's warnings.
    let (setup, mut warnings) = super::load_resolved_quietly(&args.file)?;
    // The tyre files, read as the handling commands read them.
    let car = HandlingCar::from_setup(&setup, &SetupOrigin::File(args.file.clone()))
        .map_err(|e| CliError::bad(format!("{}: {e}", args.file.display())))?;
    warnings.extend(car.warnings.iter().cloned());
    for w in &warnings {
        eprintln!("setupbench: warning: {}: {w}", args.file.display());
    }
    // The car on the pad, solved as `adjust`, the sheet and the Pad tab
    // solve it: pad data the linkage cannot reach is refused here too,
    // after the warnings (an implausible value is often its cause).
    crate::statics::Pad::new(&setup)
        .and_then(|pad| pad.solve())
        .map_err(|e| CliError::bad(format!("{}: {e}", args.file.display())))?;
    if args.strict && !warnings.is_empty() {
        return Err(CliError::bad(format!(
            "{}: {} warning(s), refused by --strict",
            args.file.display(),
            warnings.len()
        )));
    }
    writeln!(out, "{}: ok ({})", args.file.display(), setup.car.name)?;
    Ok(())
}
