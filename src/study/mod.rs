//! Studies: parameter sweeps, designs of experiments and sensitivities over
//! a setup. A study varies setup parameters (the optimiser's variable names
//! or the Setup tab's field paths) over a full-factorial grid or a Latin
//! hypercube, crosses every point with road scenarios, and evaluates the
//! metrics the single-point commands compute (`ride`, `response`,
//! `simulate`) through the same library calls. Points run in parallel; a
//! row depends only on its point, so the output is the same for any thread
//! count, any shard split and any resume. See `docs/study.md`.
//!
//! Nothing here prints or touches the terminal: the CLI (`cli::study`)
//! draws the progress bar, writes the journal and the output file.

pub(crate) mod design;
pub(crate) mod evaluate;
pub(crate) mod hash;
pub(crate) mod html;
pub mod journal;
pub(crate) mod merge;
pub(crate) mod metric;
pub(crate) mod parameter;
pub(crate) mod plan;
pub(crate) mod plots;
pub(crate) mod run;
pub(crate) mod scenario;
pub(crate) mod sensitivity;
pub(crate) mod shard;
pub(crate) mod table;

pub use design::{Design, Range};
pub use evaluate::{Row, Status};
pub use html::{sensitivity_html, study_html};
pub use merge::merge;
pub use metric::{Domain, Metric};
pub use parameter::Parameter;
pub use plan::Study;
pub use run::{RunOptions, order, rows_to_compute, run};
pub use scenario::{StudyScenario, default_scenarios, from_file as scenarios_from_file, parse_inline};
pub use sensitivity::{
    DEFAULT_STEP as DEFAULT_SENSITIVITY_STEP, Elasticity, Sensitivities, sensitivities, sensitivity_study,
};
pub use shard::Shard;
pub use table::{Cell, StudyTable};

/// Why a study could not be posed, run or merged (a point that cannot be
/// evaluated is not an error: it is a row with status `infeasible`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StudyError {
    /// A parameter name that is neither a design variable nor a numeric field of the setup.
    #[error("unknown parameter `{name}`: {reason}")]
    UnknownParameter {
        /// The name as given.
        name: String,
        /// What is allowed.
        reason: String,
    },
    /// A `--vary` range that cannot be read.
    #[error("--vary {text}: {reason}")]
    BadRange {
        /// The range as given.
        text: String,
        /// What is wrong and what is allowed.
        reason: String,
    },
    /// A metric key not in the catalogue.
    #[error("unknown metric `{name}`; allowed: {allowed}")]
    UnknownMetric {
        /// The key as given.
        name: String,
        /// The keys allowed.
        allowed: String,
    },
    /// A scenario that cannot be read.
    #[error("--scenario {text}: {reason}")]
    BadScenario {
        /// The scenario as given.
        text: String,
        /// What is wrong and what is allowed.
        reason: String,
    },
    /// A `--shard` that is not `i/n` with 1 <= i <= n.
    #[error("--shard {text}: give i/n with 1 <= i <= n (for example 1/4)")]
    BadShard {
        /// The shard as given.
        text: String,
    },
    /// Any other option out of its range.
    #[error("{name} = {value}: {reason}")]
    BadOption {
        /// The option.
        name: String,
        /// The value as given.
        value: String,
        /// What is allowed.
        reason: String,
    },
    /// A study file (output part or journal) that cannot be read back.
    #[error("{file}: line {line}: {reason}")]
    BadFile {
        /// The file.
        file: String,
        /// 1-based line.
        line: usize,
        /// What is wrong.
        reason: String,
    },
    /// Parts or a journal of different studies.
    #[error("{file}: belongs to study {found}, not to study {expected} ({reason})")]
    OtherStudy {
        /// The file that differs.
        file: String,
        /// Its study hash.
        found: String,
        /// The hash expected.
        expected: String,
        /// What to do about it.
        reason: String,
    },
    /// The thread pool could not be built, or a plot could not be drawn.
    #[error("internal: {0}")]
    Internal(String),
}
