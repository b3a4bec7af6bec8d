//! The CLI's error and its exit code: 2 for bad input, 1 for internal failure.

/// What went wrong in a subcommand, mapped to an exit code by `main`.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// Bad input: a file, a parse, a validation or an argument. Exit code 2.
    #[error("{0}")]
    BadInput(String),
    /// A check the user asked for did not hold (e.g. a script's
    /// `assert-contains`). Exit code 1.
    #[error("{0}")]
    CheckFailed(String),
    /// Something failed that is not the user's input. Exit code 1.
    #[error("internal error: {0}")]
    Internal(String),
    /// The reader of stdout went away (e.g. `| head`): stop quietly, exit 0.
    #[error("output closed")]
    OutputClosed,
}

impl CliError {
    /// Process exit code for this error.
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::BadInput(_) => 2,
            CliError::CheckFailed(_) | CliError::Internal(_) => 1,
            CliError::OutputClosed => 0,
        }
    }

    /// A bad-input error from anything printable.
    pub fn bad(message: impl std::fmt::Display) -> Self {
        CliError::BadInput(message.to_string())
    }
}

impl From<std::io::Error> for CliError {
    fn from(e: std::io::Error) -> Self {
        // Writing to stdout failed: a closed pipe is normal in scripts, any
        // other failure is not the user's input.
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            CliError::OutputClosed
        } else {
            CliError::Internal(e.to_string())
        }
    }
}

impl From<serde_json::Error> for CliError {
    fn from(e: serde_json::Error) -> Self {
        CliError::Internal(e.to_string())
    }
}

impl From<crate::setup::SetupError> for CliError {
    fn from(e: crate::setup::SetupError) -> Self {
        // A refused write (no such folder, no permission, the file exists)
        // is the user's path: bad input, one line, like `sheet -o`.
        match e {
            crate::setup::SetupError::Exists { file } => {
                CliError::BadInput(format!("{file}: exists; pass --force to replace it"))
            }
            e => CliError::BadInput(e.to_string()),
        }
    }
}

impl From<crate::ride::RideError> for CliError {
    fn from(e: crate::ride::RideError) -> Self {
        CliError::BadInput(e.to_string())
    }
}
