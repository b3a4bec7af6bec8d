//! `setupbench tire` (placeholder until its issue lands).

use std::io::Write;

use super::CliError;

/// Arguments of `setupbench tire`.
#[derive(Debug, clap::Args)]
pub struct TireArgs {}

/// Run `setupbench tire`.
pub fn run(_args: &TireArgs, _out: &mut dyn Write) -> Result<(), CliError> {
    Err(CliError::Internal("not built yet".into()))
}
