//! `setupbench check`.

use std::io::Write;

use super::CliError;

/// Arguments of `setupbench check`.
#[derive(Debug, clap::Args)]
pub struct CheckArgs {}

/// Run `setupbench check`.
pub fn run(_args: &CheckArgs, _out: &mut dyn Write) -> Result<(), CliError> {
    Err(CliError::Internal("not built yet".into()))
}
