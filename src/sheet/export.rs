//! A sheet as the bytes of a file: the four formats and the atomic write
//! that refuses to replace a file unless told to. `setupbench sheet` and the
//! TUI's `e` export both go through here, so they write the same bytes.
//! Markdown and HTML are in engineering units; CSV (`section,name,value,unit`,
//! comparison `section,name,base,compare,delta,unit`) and JSON in SI.

use std::path::Path;

use super::{Sheet, SheetError, compare, html, md};
use crate::text_output::{write_csv, write_json};

/// Format of a sheet.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SheetFormat {
    /// Markdown, engineering units (the default).
    #[default]
    Md,
    /// One self-contained HTML file with inline SVG plots, for printing.
    Html,
    /// `section,name,value,unit`, SI.
    Csv,
    /// The CSV's rows as a JSON array of objects, SI.
    Json,
}

impl SheetFormat {
    /// Every format, in the order the CLI lists them.
    pub const ALL: [SheetFormat; 4] = [SheetFormat::Md, SheetFormat::Html, SheetFormat::Csv, SheetFormat::Json];

    /// Parse a format name (`md`, `html`, `csv`, `json`), as the TUI prompt takes it.
    pub fn from_name(name: &str) -> Option<SheetFormat> {
        match name.trim().to_ascii_lowercase().as_str() {
            "md" | "markdown" => Some(SheetFormat::Md),
            "html" | "htm" => Some(SheetFormat::Html),
            "csv" => Some(SheetFormat::Csv),
            "json" => Some(SheetFormat::Json),
            _ => None,
        }
    }

    /// File extension (also the format's name).
    pub fn extension(self) -> &'static str {
        match self {
            SheetFormat::Md => "md",
            SheetFormat::Html => "html",
            SheetFormat::Csv => "csv",
            SheetFormat::Json => "json",
        }
    }
}

/// `sheet` (or the comparison of `sheet` with `other`) in `format`.
pub fn render(sheet: Sheet, other: Option<Sheet>, format: SheetFormat) -> Result<Vec<u8>, SheetError> {
    let mut out = Vec::new();
    let encoded = match (other, format) {
        (None, SheetFormat::Md) => return Ok(md::render(&sheet).into_bytes()),
        (None, SheetFormat::Html) => return Ok(html::render(&sheet).into_bytes()),
        (None, SheetFormat::Csv) => write_csv(&mut out, &["section", "name", "value", "unit"], sheet.csv_rows()),
        (None, SheetFormat::Json) => write_json(&mut out, &sheet.flat_rows()),
        (Some(other), format) => {
            let c = compare(sheet, other);
            match format {
                SheetFormat::Md => return Ok(c.markdown().into_bytes()),
                SheetFormat::Html => return Ok(c.html().into_bytes()),
                SheetFormat::Csv => {
                    write_csv(&mut out, &["section", "name", "base", "compare", "delta", "unit"], c.csv_rows())
                }
                SheetFormat::Json => write_json(&mut out, &c.flat_rows()),
            }
        }
    };
    encoded.map_err(|e| SheetError::Internal(format!("the sheet could not be encoded: {e}")))?;
    Ok(out)
}

/// Write `bytes` to `path` atomically; an existing file is refused unless
/// `force`, and left as it was.
pub fn write_output(path: &Path, bytes: &[u8], force: bool) -> Result<(), SheetError> {
    crate::atomic_write::write_atomic(path, bytes, force).map_err(|e| match e.kind() {
        std::io::ErrorKind::AlreadyExists => SheetError::Exists { path: path.display().to_string() },
        _ => SheetError::Write { path: path.display().to_string(), reason: e.to_string() },
    })
}
