//! `setupbench sheet FILE [--compare OTHER] [--format md|html|csv|json] [-o
//! OUT] [--force]`: the setup sheet (or two setups side by side). Markdown
//! and HTML in engineering units; CSV `section,name,value,unit` and JSON in
//! SI (comparison: `section,name,base,compare,delta,unit`). Writes to stdout,
//! or atomically to OUT, refusing to replace an existing file without
//! `--force`. Rendering and writing are `sheet::export`'s, which the TUI's
//! `e` export calls too, so both write the same bytes. See `docs/sheet.md`.

use std::io::Write;
use std::path::{Path, PathBuf};

use super::CliError;
use super::loads::locate;
use crate::setup::SetupOrigin;
use crate::sheet::export::{SheetFormat, render, write_output};
use crate::sheet::{Sheet, SheetError, build_sheet};

/// The sheet's formats as `--format` values.
impl clap::ValueEnum for SheetFormat {
    fn value_variants<'a>() -> &'a [Self] {
        &SheetFormat::ALL
    }

    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        Some(clap::builder::PossibleValue::new(self.extension()))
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
    /// The JSON of `optimise FILE --pareto N --format json`: the sheet plots its
    /// comfort/grip front (HTML; Markdown lists the plot's caption only).
    #[arg(long, value_name = "FRONT.json")]
    pub pareto: Option<PathBuf>,
}

/// The (comfort, grip) terms of the solved points of an `optimise --pareto`
/// JSON file, in weight order.
fn pareto_points(path: &Path) -> Result<Vec<(f64, f64)>, CliError> {
    let bad = |why: String| CliError::bad(format!("--pareto {}: {why}", path.display()));
    let text = std::fs::read_to_string(path).map_err(|e| bad(e.to_string()))?;
    let json: serde_json::Value = serde_json::from_str(&text).map_err(|e| bad(format!("not JSON: {e}")))?;
    let points = json["pareto"].as_array().ok_or_else(|| {
        bad("no `pareto` list; write it with `setupbench optimise FILE --pareto N --format json`".into())
    })?;
    let solved: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| p["status"] == "solved")
        .filter_map(|p| Some((p["terms"]["comfort"].as_f64()?, p["terms"]["grip"].as_f64()?)))
        .collect();
    if solved.is_empty() {
        return Err(bad("no solved point with `terms.comfort` and `terms.grip`".into()));
    }
    Ok(solved)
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
    let setup = super::load_resolved(path)?;
    sheet_of(&setup, &SetupOrigin::File(path.to_path_buf()), &path.display().to_string())
}

/// The sheet of a validated setup from `origin`, named `source` on the sheet.
pub fn sheet_of(setup: &crate::kinematics::Resolved, origin: &SetupOrigin, source: &str) -> Result<Sheet, CliError> {
    build_sheet(setup, origin, source).map_err(|e| sheet_error(Path::new(source), e))
}

/// Run `setupbench sheet`.
pub fn run(args: &SheetArgs, out: &mut dyn Write) -> Result<(), CliError> {
    if let Some(path) = &args.output
        && path.exists()
        && !args.force
    {
        // Refuse before computing anything.
        return Err(CliError::bad(SheetError::Exists { path: path.display().to_string() }.to_string()));
    }
    let mut sheet = sheet_of_file(&args.file)?;
    if let Some(path) = &args.pareto {
        let points = pareto_points(path)?;
        sheet.plots.push(crate::sheet::model::Plot {
            key: "pareto_front".into(),
            caption: format!(
                "Comfort / road-holding trade-off of the optimiser ({}, {} points; lower is better)",
                path.display(),
                points.len()
            ),
            svg: crate::sheet::plots::pareto_front(&points).map_err(|e| sheet_error(&args.file, e))?,
        });
    }
    let other = args.compare.as_deref().map(sheet_of_file).transpose()?;
    let bytes = render(sheet, other, args.format).map_err(|e| sheet_error(&args.file, e))?;
    match &args.output {
        Some(path) => {
            write_output(path, &bytes, args.force).map_err(|e| CliError::bad(e.to_string()))?;
            writeln!(out, "wrote {}", path.display())?;
            Ok(())
        }
        None => Ok(out.write_all(&bytes)?),
    }
}
