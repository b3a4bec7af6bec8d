//! `setupbench ride`.

use std::io::Write;

use super::CliError;

/// Arguments of `setupbench ride`.
#[derive(Debug, clap::Args)]
pub struct RideArgs {}

/// Run `setupbench ride`.
pub fn run(_args: &RideArgs, _out: &mut dyn Write) -> Result<(), CliError> {
    Err(CliError::Internal("not built yet".into()))
}
