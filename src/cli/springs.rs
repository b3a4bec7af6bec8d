//! `setupbench springs`.

use std::io::Write;

use super::CliError;

/// Arguments of `setupbench springs`.
#[derive(Debug, clap::Args)]
pub struct SpringsArgs {}

/// Run `setupbench springs`.
pub fn run(_args: &SpringsArgs, _out: &mut dyn Write) -> Result<(), CliError> {
    Err(CliError::Internal("not built yet".into()))
}
