//! The car as data: the serde model of a setup file, its validation with
//! errors that name file, line, field and value, and editing that keeps the
//! file's comments and layout.
//!
//! File format: see `README.md` ("Setup files") and `setups/*.toml`.

pub mod document;
pub mod error;
pub mod handling;
pub mod hardpoints;
pub mod load;
pub mod model;
pub mod source;
pub mod validate;

pub use document::SetupDocument;
pub use error::{FieldError, SetupError};
pub use load::{EMBEDDED_DEFAULT, EMBEDDED_DEFAULT_NAME, load_setup, parse_setup};
pub use model::*;
