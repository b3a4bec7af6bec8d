//! The tyre module's error: where in which file a property file is wrong,
//! or which evaluator input is out of its domain.

use std::path::PathBuf;

/// What went wrong reading a `.tir` file or evaluating the Magic Formula.
/// `file` is the name the text was read under (its path, or a label).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TyreError {
    /// The file could not be read.
    #[error("{path}: cannot read the tyre property file: {reason}")]
    Io { path: PathBuf, reason: String },
    /// A line is neither a comment, a section header, `KEY = value` nor a table row.
    #[error("{file}:{line}: {reason} (line: `{text}`)")]
    Syntax { file: String, line: usize, text: String, reason: String },
    /// A value that must be a number is not one.
    #[error("{file}:{line}: {key} = `{value}` is not a number (expected e.g. 0.3135, -1.5, 8.731E-5)")]
    BadNumber { file: String, line: usize, key: String, value: String },
    /// The same key appears twice.
    #[error("{file}:{line}: {key} is given a second time (first at line {first_line}); each key may appear once")]
    DuplicateKey { file: String, line: usize, key: String, first_line: usize },
    /// A value the model cannot do without is absent.
    #[error("{file}: required key {key} is missing (expected in section [{section}])")]
    MissingKey { file: String, key: String, section: String },
    /// A value is present but outside what the model allows.
    #[error("{file}:{line}: {key} = {value}: {allowed}")]
    BadValue { file: String, line: usize, key: String, value: String, allowed: String },
    /// An evaluator input is not usable (not finite, or out of its physical domain).
    #[error("tyre input {field} = {value}: {allowed}")]
    BadInput { field: String, value: f64, allowed: String },
}
