//! `setupbench road` (placeholder until its issue lands).

use std::io::Write;

use super::CliError;

/// Arguments of `setupbench road`.
#[derive(Debug, clap::Args)]
pub struct RoadArgs {}

/// Run `setupbench road`.
pub fn run(_args: &RoadArgs, _out: &mut dyn Write) -> Result<(), CliError> {
    Err(CliError::Internal("not built yet".into()))
}
