//! The car as data: the serde model of a setup file, its validation with
//! errors that name file, line, field and value, and editing that keeps the
//! file's comments and layout.
//!
//! File format: see `README.md` ("Setup files") and `setups/*.toml`.

pub(crate) mod adjusters;
pub(crate) mod catalogue;
pub(crate) mod document;
pub(crate) mod error;
pub(crate) mod handling;
pub(crate) mod hardpoints;
pub(crate) mod load;
pub(crate) mod model;
pub(crate) mod plausibility;
pub(crate) mod scenario;
pub(crate) mod sheet_info;
pub(crate) mod source;
pub(crate) mod tyre_file;
pub(crate) mod validate;

pub use adjusters::warnings as adjuster_warnings;
pub use adjusters::{ClickDamper, click_dampers};
pub use document::SetupDocument;
pub use error::{FieldError, SetupError};
pub use hardpoints::named_points;
pub use load::{
    EMBEDDED_DEFAULT, EMBEDDED_DEFAULT_NAME, load_setup, parse_embedded_default, parse_setup, parse_setup_at,
};
pub use model::*;
pub use scenario::RoadEntryError;
pub use tyre_file::{
    BUILTIN_PREFIX, EMBEDDED_TIR_FILES, SetupOrigin, TyreFileError, read_named_tyre, read_tyre_file, rebase_tyre_file,
    resolve_tyre_path,
};
