//! The tyre module's error: where in which file a property file is wrong,
//! or which evaluator input is out of its domain.

use std::path::PathBuf;

/// What went wrong reading a `.tir` file or evaluating the Magic Formula.
/// `file` is the name the text was read under (its path, or a label).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TyreError {
    /// The file could not be read.
    #[error("{path}: cannot read the tyre property file: {reason}")]
    Io {
        /// The path as given.
        path: PathBuf,
        /// The operating system's reason.
        reason: String,
    },
    /// A line is neither a comment, a section header, `KEY = value` nor a table row.
    #[error("{file}:{line}: {reason} (line: `{text}`)")]
    Syntax {
        /// File name as given.
        file: String,
        /// 1-based line.
        line: usize,
        /// The line as written.
        text: String,
        /// What is wrong with it.
        reason: String,
    },
    /// A value that must be a number is not one.
    #[error("{file}:{line}: {key} = `{value}` is not a number (expected e.g. 0.3135, -1.5, 8.731E-5)")]
    BadNumber {
        /// File name as given.
        file: String,
        /// 1-based line.
        line: usize,
        /// The key, e.g. `FNOMIN`.
        key: String,
        /// The value as written.
        value: String,
    },
    /// The same key appears twice.
    #[error("{file}:{line}: {key} is given a second time (first at line {first_line}); each key may appear once")]
    DuplicateKey {
        /// File name as given.
        file: String,
        /// 1-based line of the second occurrence.
        line: usize,
        /// The repeated key.
        key: String,
        /// 1-based line of the first occurrence.
        first_line: usize,
    },
    /// A value the model cannot do without is absent.
    #[error("{file}: required key {key} is missing (expected in section [{section}])")]
    MissingKey {
        /// File name as given.
        file: String,
        /// The missing key.
        key: String,
        /// The section it belongs in, e.g. `VERTICAL`.
        section: String,
    },
    /// A value is present but outside what the model allows.
    #[error("{file}:{line}: {key} = {value}: {allowed}")]
    BadValue {
        /// File name as given.
        file: String,
        /// 1-based line.
        line: usize,
        /// The key.
        key: String,
        /// The value as written.
        value: String,
        /// What is allowed.
        allowed: String,
    },
    /// An evaluator input is not usable (not finite, or out of its physical domain).
    #[error("tyre input {field} = {}: {allowed}", crate::units::short_number(*.value))]
    BadInput {
        /// The input, e.g. `fz`.
        field: String,
        /// The value given (SI).
        value: f64,
        /// What is allowed.
        allowed: String,
    },
}
