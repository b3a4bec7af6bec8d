//! Errors of reading, validating and writing setup files. Each names the
//! file, the line, the field (dotted path), the value and what is allowed.

use std::fmt;

/// One bad field of a setup file.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldError {
    /// File name as given by the user (or `<embedded ...>`).
    pub file: String,
    /// 1-based line of the field (or of its table when the field is missing).
    pub line: usize,
    /// Dotted path of the field, e.g. `front.suspension.decoupled.heave_spring`.
    pub field: String,
    /// The value as written, or `(missing)`.
    pub value: String,
    /// What is wrong and what is allowed.
    pub reason: String,
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}: {} = {}: {}", self.file, self.line, self.field, self.value, self.reason)
    }
}

/// Why a setup could not be read, used or written.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SetupError {
    /// The file could not be read.
    #[error("{file}: cannot read the file: {reason}")]
    Read {
        /// The setup file's path.
        file: String,
        /// The system's reason.
        reason: String,
    },
    /// The file is not valid TOML.
    #[error("{file}:{line}: not valid TOML: {reason}")]
    Syntax {
        /// The setup file's path.
        file: String,
        /// 1-based line of the error.
        line: usize,
        /// The TOML parser's reason.
        reason: String,
    },
    /// One or more fields are missing or out of range, each located.
    #[error("{}", join_lines(.0))]
    Invalid(Vec<FieldError>),
    /// The file could not be written.
    #[error("{file}: cannot write the file: {reason}")]
    Write {
        /// The target's path.
        file: String,
        /// The system's reason.
        reason: String,
    },
    /// The target of a save exists and replacing it was not asked for.
    #[error("{file}: exists and was not replaced")]
    Exists {
        /// The target's path.
        file: String,
    },
    /// An edit named a key path the setup does not have.
    #[error("{path}: no such field in the setup file")]
    NoSuchField {
        /// The dotted key path (`front.suspension.decoupled.heave_spring`).
        path: String,
    },
}

fn join_lines(errors: &[FieldError]) -> String {
    errors.iter().map(ToString::to_string).collect::<Vec<_>>().join("\n")
}
