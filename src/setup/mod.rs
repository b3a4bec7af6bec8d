//! The car as data: the serde model of a setup file, its validation with
//! errors that name file, line, field and value, and editing that keeps the
//! file's comments and layout.
//!
//! File format: see `README.md` ("Setup files") and `setups/*.toml`.

pub mod catalogue;
pub mod document;
pub mod error;
pub mod handling;
pub mod hardpoints;
pub mod load;
pub mod model;
pub mod plausibility;
pub mod scenario;
pub mod sheet_info;
pub mod source;
pub mod tyre_file;
pub mod validate;

pub use document::SetupDocument;
pub use error::{FieldError, SetupError};
pub use load::{
    EMBEDDED_DEFAULT, EMBEDDED_DEFAULT_NAME, load_setup, parse_embedded_default, parse_setup, parse_setup_at,
};
pub use model::*;
pub use tyre_file::{
    BUILTIN_PREFIX, EMBEDDED_TIR_FILES, SetupOrigin, TyreFileError, read_named_tyre, read_tyre_file, rebase_tyre_file,
    resolve_tyre_path,
};
