//! The scripting interface: one module per subcommand. Every subcommand
//! calls the same library functions the TUI calls, and prints tables in
//! engineering units or JSON/CSV in SI (see `docs/cli.md`).

pub mod error;
pub mod format;

mod check;
mod modes;
mod ride;
mod road;
mod springs;
mod tire;
mod vbi;

use std::io::Write;

use clap::{Parser, Subcommand};

pub use error::CliError;
pub use format::OutputFormat;

/// setupbench: suspension design and tuning workbench.
#[derive(Debug, Parser)]
#[command(name = "setupbench", version, about, long_about = None)]
pub struct Cli {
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
    /// Read a .tir file and evaluate its Magic Formula.
    Tire(tire::TireArgs),
    /// Generate or analyse ISO 8608 road profiles.
    Road(road::RoadArgs),
    /// Vehicle–bridge interaction: a vehicle crossing a simply supported bridge.
    Vbi(vbi::VbiArgs),
}

/// Run one subcommand, writing its output to `out`.
pub fn run(command: &Command, out: &mut dyn Write) -> Result<(), CliError> {
    match command {
        Command::Check(args) => check::run(args, out),
        Command::Ride(args) => ride::run(args, out),
        Command::Springs(args) => springs::run(args, out),
        Command::Modes(args) => modes::run(args, out),
        Command::Tire(args) => tire::run(args, out),
        Command::Road(args) => road::run(args, out),
        Command::Vbi(args) => vbi::run_vbi(args, out),
    }
}
