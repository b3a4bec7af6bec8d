//! The scripting interface: one module per subcommand. Every subcommand
//! calls the same library functions the TUI calls, and prints tables in
//! engineering units or JSON/CSV in SI (see `docs/cli.md`).

pub mod error;
pub mod finite_guard;
pub mod format;

mod adjust;
mod check;
mod damper;
mod kinematics;
mod loads;
mod modes;
mod optimise;
mod optimise_full_car;
pub mod quantity_arg;
mod response;
mod ride;
mod road;
pub mod sheet;
mod simulate;
mod springs;
mod study;
pub mod tui;
mod tyre;
mod vbi;
mod vehicle_args;
mod ymd;

use std::io::Write;

use clap::{Parser, Subcommand};

pub use error::CliError;
pub use format::OutputFormat;

/// Load the setup at `path` and run the resolution stage on it once
/// (`kinematics::resolve`: tyre rate from the file, kinematics from the
/// hardpoints), printing each of its warnings on stderr. Every subcommand
/// that analyses a setup starts here, so every one says what `check` says.
pub fn load_resolved(path: &std::path::Path) -> Result<crate::kinematics::Resolved, CliError> {
    let (resolved, warnings) = load_resolved_quietly(path)?;
    for w in &warnings {
        eprintln!("setupbench: warning: {}: {w}", path.display());
    }
    Ok(resolved)
}

/// Refuse, before any work, to replace an existing output file unless the
/// user passed `--force`: exit 2, one line, the file left as it was.
pub fn refuse_existing(path: &std::path::Path, force: bool) -> Result<(), CliError> {
    refuse_existing_flag(path, force, "--force")
}

/// [`refuse_existing`] for a command whose replace flag is `flag` (`vbi`,
/// where `--force` is the moving force, says `--overwrite`).
pub fn refuse_existing_flag(path: &std::path::Path, force: bool, flag: &str) -> Result<(), CliError> {
    if path.exists() && !force {
        return Err(CliError::bad(format!("{}: exists; pass {flag} to replace it", path.display())));
    }
    Ok(())
}

/// A failed write of an output file the user named (no such folder, no
/// permission, the file appeared meanwhile): bad input, exit 2, one line
/// naming the file and the `flag` that named it.
pub fn output_error(flag: &str, path: &std::path::Path, e: &std::io::Error) -> CliError {
    match e.kind() {
        std::io::ErrorKind::AlreadyExists => {
            CliError::bad(format!("{flag} {}: exists and was not replaced", path.display()))
        }
        _ => CliError::bad(format!("{flag} {}: cannot write the file: {e}", path.display())),
    }
}

/// [`load_resolved`] returning its warnings instead of printing them: the
/// resolution's (typed values against the hardpoints) and every implausible
/// value (`setup::plausibility`).
pub fn load_resolved_quietly(path: &std::path::Path) -> Result<(crate::kinematics::Resolved, Vec<String>), CliError> {
    let setup = crate::setup::load_setup(path)?;
    let resolved = crate::kinematics::resolve(&setup).map_err(|e| CliError::bad(format!("{}: {e}", path.display())))?;
    let implausible = crate::setup::plausibility::implausible_values(&setup).into_iter().map(|w| w.to_string());
    let adjusters = crate::setup::adjuster_warnings(&setup);
    let warnings = resolved.warnings().iter().cloned().chain(implausible).chain(adjusters).collect();
    Ok((resolved, warnings))
}

/// setupbench: suspension design and tuning workbench.
#[derive(Debug, Parser)]
#[command(name = "setupbench", version, about, long_about = None)]
pub struct Cli {
    /// The subcommand; none opens the workbench on the embedded default.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Validate a setup file (exit 0 when valid, 2 otherwise).
    Check(check::CheckArgs),
    /// Static ride quantities: motion ratios, rates, frequencies, damping, roll.
    Ride(ride::RideArgs),
    /// Select springs (and bars) for target frequencies, roll gradient and LLTD.
    Springs(springs::SpringsArgs),
    /// Natural frequencies, damping ratios and shapes of the ride model.
    Modes(modes::ModesArgs),
    /// Time-domain ride simulation on an ISO 8608 road (or a scenario file).
    Simulate(simulate::SimulateArgs),
    /// Frequency responses and spectral RMS estimates on an ISO 8608 road.
    Response(response::ResponseArgs),
    /// Read a .tir file and evaluate its Magic Formula.
    #[command(visible_alias = "tire")]
    Tyre(tyre::TyreArgs),
    /// Generate or analyse ISO 8608 road profiles.
    Road(road::RoadArgs),
    /// Damper curves from damping ratios, damping-ratio readouts, click fits to dyno data.
    Damper(damper::DamperArgs),
    /// The interactive workbench (or, with --script, its headless runner).
    Tui(tui::TuiArgs),
    /// Yaw moment diagram over body slip and steer (constant speed or radius).
    Ymd(ymd::YmdArgs),
    /// Wheel loads, load transfer by path, roll and pitch at a steady acceleration.
    Loads(loads::LoadsArgs),
    /// Choose springs and dampers for comfort, grip and travel on random roads (full-car SQP; --pareto for the trade-off).
    #[command(visible_alias = "optimize")]
    Optimise(optimise::OptimiseArgs),
    /// Vehicle–bridge interaction: a vehicle crossing a simply supported bridge.
    Vbi(vbi::VbiArgs),
    /// Setup sheet (Markdown, HTML with plots, CSV, JSON); --compare for two setups side by side.
    Sheet(sheet::SheetArgs),
    /// Suspension kinematics from hardpoints: sweeps (camber, toe, motion ratio, roll centre, anti) and member loads.
    Kinematics(kinematics::KinematicsArgs),
    /// Parameter sweeps (grid, Latin hypercube) over road scenarios, sensitivities; `study merge` joins shards.
    Study(study::StudyArgs),
    /// The car on the setup pad: ride heights, corner weights, cross weight; adjuster changes, sensitivities, targets.
    Adjust(adjust::AdjustArgs),
}

/// Run one subcommand, writing its output to `out` through the
/// [`finite_guard::FiniteGuard`] (no NaN or infinite number is printed).
pub fn run(command: &Command, out: &mut dyn Write) -> Result<(), CliError> {
    let mut guard = finite_guard::FiniteGuard::new(out);
    let result = run_unguarded(command, &mut guard);
    let flushed = guard.flush();
    result?;
    Ok(flushed?)
}

fn run_unguarded(command: &Command, out: &mut dyn Write) -> Result<(), CliError> {
    match command {
        Command::Check(args) => check::run(args, out),
        Command::Ride(args) => ride::run(args, out),
        Command::Springs(args) => springs::run(args, out),
        Command::Modes(args) => modes::run(args, out),
        Command::Simulate(args) => simulate::run(args, out),
        Command::Response(args) => response::run(args, out),
        Command::Tyre(args) => tyre::run(args, out),
        Command::Road(args) => road::run(args, out),
        Command::Damper(args) => damper::run(args, out),
        Command::Tui(args) => tui::run(args, out),
        Command::Ymd(args) => ymd::run(args, out),
        Command::Loads(args) => loads::run(args, out),
        Command::Optimise(args) => optimise::run(args, out),
        Command::Vbi(args) => vbi::run_vbi(args, out),
        Command::Sheet(args) => sheet::run(args, out),
        Command::Kinematics(args) => kinematics::run(args, out),
        Command::Study(args) => study::run(args, out),
        Command::Adjust(args) => adjust::run(args, out),
    }
}
