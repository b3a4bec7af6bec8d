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
    #[error("{file}: cannot read the file: {reason}")]
    Read { file: String, reason: String },
    #[error("{file}:{line}: not valid TOML: {reason}")]
    Syntax { file: String, line: usize, reason: String },
    #[error("{}", join_lines(.0))]
    Invalid(Vec<FieldError>),
    #[error("{file}: cannot write the file: {reason}")]
    Write { file: String, reason: String },
    /// The target of a save exists and replacing it was not asked for.
    #[error("{file}: exists and was not replaced")]
    Exists { file: String },
    #[error("{path}: no such field in the setup file")]
    NoSuchField { path: String },
}

fn join_lines(errors: &[FieldError]) -> String {
    errors.iter().map(ToString::to_string).collect::<Vec<_>>().join("\n")
}
