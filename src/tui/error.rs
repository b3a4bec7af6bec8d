//! Errors of the workbench: a bad keymap, a bad script line, a failed
//! script assertion, a setup that cannot be read, or the terminal.

use crate::setup::SetupError;

/// Why the workbench could not start or a script could not run.
#[derive(Debug, thiserror::Error)]
pub enum TuiError {
    /// The keymap file is not valid: names the file and what is wrong.
    #[error("{file}: bad keymap: {reason}")]
    Keymap {
        /// The keymap file (path or label).
        file: String,
        /// What is wrong, with the key or value at fault.
        reason: String,
    },
    /// A script line cannot be understood.
    #[error("{file}:{line}: {reason}")]
    Script {
        /// The script file (path or label).
        file: String,
        /// 1-based line number of the command.
        line: usize,
        /// What is wrong and what is allowed.
        reason: String,
    },
    /// A script's `assert-contains` did not hold.
    #[error("{file}:{line}: assert-contains failed: the screen does not contain {text:?}\n{screen}")]
    AssertFailed {
        /// The script file (path or label).
        file: String,
        /// 1-based line number of the assertion.
        line: usize,
        /// The text the screen was expected to contain.
        text: String,
        /// The screen as rendered at that point, as text.
        screen: String,
    },
    /// The setup could not be read.
    #[error(transparent)]
    Setup(#[from] SetupError),
    /// The terminal or a dump file failed.
    #[error("{context}: {source}")]
    Io {
        /// What was being done.
        context: String,
        /// The underlying error.
        source: std::io::Error,
    },
}

impl TuiError {
    /// An I/O error with what was being done.
    pub fn io(context: impl Into<String>, source: std::io::Error) -> Self {
        TuiError::Io { context: context.into(), source }
    }
}
