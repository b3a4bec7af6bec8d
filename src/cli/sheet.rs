//! `setupbench sheet FILE [--compare OTHER] [--format md|html|csv|json] [-o
//! OUT] [--force]`: the setup sheet (or two setups side by side). Markdown
//! and HTML in engineering units; CSV `section,name,value,unit` and JSON in
//! SI (comparison: `section,name,base,compare,delta,unit`). Writes to stdout,
//! or atomically to OUT, refusing to replace an existing file without
//! `--force`. The TUI's `e` export calls [`render`] and [`write_output`]
//! so both write the same bytes. See `docs/sheet.md`.

use std::io::Write;
use std::path::{Path, PathBuf};

use super::CliError;
use super::format::{write_csv, write_json};
use super::loads::locate;
use crate::setup::SetupOrigin;
use crate::setup::{Setup, load_setup};
use crate::sheet::{Sheet, SheetError, build_sheet, compare, html, md};

/// Format of a sheet.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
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

    /// File extension.
    pub fn extension(self) -> &'static str {
        match self {
            SheetFormat::Md => "md",
            SheetFormat::Html => "html",
            SheetFormat::Csv => "csv",
            SheetFormat::Json => "json",
        }
    }
}

/// Arguments of `setupbench sheet`.
#[derive(Debug, clap::Args)]
pub struct SheetArgs {
    /// Setup file (TOML).
    pub file: PathBuf,
    /// A second setup to print beside the first, with the deltas.
    #[arg(long, value_name = "OTHER")]
    pub compare: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = SheetFormat::Md)]
    pub format: SheetFormat,
    /// Write to this file (atomically) instead of stdout.
    #[arg(short = 'o', long = "output", value_name = "OUT")]
    pub output: Option<PathBuf>,
    /// Replace OUT if it exists.
    #[arg(long)]
    pub force: bool,
}

/// A sheet error as the CLI reports it, naming the setup file `path`.
fn sheet_error(path: &Path, e: SheetError) -> CliError {
    match e {
        SheetError::Handling(h) => locate(path, h),
        SheetError::Internal(reason) => CliError::Internal(reason),
        other => CliError::bad(format!("{}: {other}", path.display())),
    }
}

/// The sheet of the setup file at `path`.
pub fn sheet_of_file(path: &Path) -> Result<Sheet, CliError> {
    let setup = load_setup(path)?;
    sheet_of(&setup, &SetupOrigin::File(path.to_path_buf()), &path.display().to_string())
}

/// The sheet of a validated setup from `origin`, named `source` on the sheet.
pub fn sheet_of(setup: &Setup, origin: &SetupOrigin, source: &str) -> Result<Sheet, CliError> {
    build_sheet(setup, origin, source).map_err(|e| sheet_error(Path::new(source), e))
}

/// `sheet` (or the comparison of `sheet` with `other`) in `format`.
pub fn render(sheet: Sheet, other: Option<Sheet>, format: SheetFormat) -> Result<Vec<u8>, CliError> {
    let mut out = Vec::new();
    match other {
        None => match format {
            SheetFormat::Md => out.extend(md::render(&sheet).into_bytes()),
            SheetFormat::Html => out.extend(html::render(&sheet).into_bytes()),
            SheetFormat::Csv => write_csv(&mut out, &["section", "name", "value", "unit"], sheet.csv_rows())?,
            SheetFormat::Json => write_json(&mut out, &sheet.flat_rows())?,
        },
        Some(other) => {
            let c = compare(sheet, other);
            match format {
                SheetFormat::Md => out.extend(c.markdown().into_bytes()),
                SheetFormat::Html => out.extend(c.html().into_bytes()),
                SheetFormat::Csv => {
                    write_csv(&mut out, &["section", "name", "base", "compare", "delta", "unit"], c.csv_rows())?
                }
                SheetFormat::Json => write_json(&mut out, &c.flat_rows())?,
            }
        }
    }
    Ok(out)
}

/// Write `bytes` to `path` atomically; an existing file is refused unless
/// `force`, and left as it was.
pub fn write_output(path: &Path, bytes: &[u8], force: bool) -> Result<(), CliError> {
    crate::atomic_write::write_atomic(path, bytes, force).map_err(|e| match e.kind() {
        std::io::ErrorKind::AlreadyExists => {
            CliError::bad(format!("{}: the file exists; give --force to replace it", path.display()))
        }
        _ => CliError::bad(format!("{}: cannot write the sheet: {e}", path.display())),
    })
}

/// Run `setupbench sheet`.
pub fn run(args: &SheetArgs, out: &mut dyn Write) -> Result<(), CliError> {
    if let Some(path) = &args.output
        && path.exists()
        && !args.force
    {
        // Refuse before computing anything.
        return Err(CliError::bad(format!("{}: the file exists; give --force to replace it", path.display())));
    }
    let sheet = sheet_of_file(&args.file)?;
    let other = args.compare.as_deref().map(sheet_of_file).transpose()?;
    let bytes = render(sheet, other, args.format)?;
    match &args.output {
        Some(path) => {
            write_output(path, &bytes, args.force)?;
            writeln!(out, "wrote {}", path.display())?;
            Ok(())
        }
        None => Ok(out.write_all(&bytes)?),
    }
}
