//! The road module's error: bad parameters, bad CSV input, and samples
//! asked for outside a profile. Each variant names what was wrong, the value
//! and what is allowed.

use std::path::PathBuf;

/// What went wrong in `road`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RoadError {
    /// A numeric parameter outside its allowed range.
    #[error("{name} = {value}: {allowed}")]
    InvalidParameter {
        /// Parameter name as the user sees it (e.g. `length`, `dx`, `w`).
        name: &'static str,
        /// The value given (SI unit of the parameter).
        value: f64,
        /// What is allowed, in words.
        allowed: String,
    },
    /// A class limit that ISO 8608 does not define (A has no lower limit, H no upper).
    #[error("class {class} has no {limit} limit in ISO 8608; use the geometric mean or the other limit")]
    NoClassLimit {
        /// Class letter.
        class: char,
        /// `lower` or `upper`.
        limit: &'static str,
    },
    /// A profile too short for the analysis asked of it.
    #[error("profile has {samples} samples; {needed}")]
    ProfileTooShort {
        /// Number of samples given.
        samples: usize,
        /// What is needed, in words.
        needed: String,
    },
    /// Two tracks of different lengths, or x and z of different lengths.
    #[error("{what}: lengths differ ({a} and {b} samples)")]
    LengthMismatch {
        /// Which arrays.
        what: &'static str,
        /// Length of the first.
        a: usize,
        /// Length of the second.
        b: usize,
    },
    /// Spacing of a profile's x that is not uniform and increasing.
    #[error("x[{index}] = {x} m: samples must be equally spaced with dx = {dx} m (within 1 %), increasing")]
    NonUniformSpacing {
        /// Sample index (0-based).
        index: usize,
        /// Its position [m].
        x: f64,
        /// The spacing of the first two samples [m].
        dx: f64,
    },
    /// A position outside the profile.
    #[error("x = {x} m lies outside the profile [{start} m, {end} m]")]
    OutOfRange {
        /// Position asked for [m].
        x: f64,
        /// First sample position [m].
        start: f64,
        /// Last sample position [m].
        end: f64,
    },
    /// A CSV file that could not be read.
    #[error("{}: {reason}", file.display())]
    CsvRead {
        /// The file.
        file: PathBuf,
        /// The operating system's or parser's reason.
        reason: String,
    },
    /// A bad cell or row in a CSV profile.
    #[error("{}:{line}: column `{column}`: `{value}`: {reason}", file.display())]
    CsvField {
        /// The file.
        file: PathBuf,
        /// 1-based line number.
        line: u64,
        /// Column name from the header (or its position).
        column: String,
        /// The offending text.
        value: String,
        /// What is allowed.
        reason: String,
    },
}
