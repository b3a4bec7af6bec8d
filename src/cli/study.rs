//! `setupbench study FILE`: parameter sweeps (grid or Latin hypercube)
//! crossed with road scenarios, sensitivities at the setup, and
//! `setupbench study merge` to join the shards of one study. The numbers
//! come from `study` (the library); this module reads the arguments,
//! draws the progress bar, keeps the journal and writes the output.

use std::collections::HashSet;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

use super::CliError;
use crate::setup::load_setup;
use crate::study::design::split_vary;
use crate::study::journal;
use crate::study::run::{RunOptions, order, rows_to_compute, run as run_study};
use crate::study::scenario::{default_scenarios, from_file, parse_inline};
use crate::study::sensitivity::{DEFAULT_STEP, Sensitivities, sensitivities, sensitivity_study};
use crate::study::table::{write_csv_rows, write_json_rows};
use crate::study::{Design, Domain, Shard, Study, StudyError, StudyScenario, StudyTable, html, merge};

impl From<StudyError> for CliError {
    fn from(e: StudyError) -> Self {
        match e {
            StudyError::Internal(_) => CliError::Internal(e.to_string()),
            _ => CliError::BadInput(e.to_string()),
        }
    }
}

/// Domain of the ride dynamics (CLI form).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum DomainArg {
    /// Spectral RMS of the linear full car (as `response`).
    #[default]
    Spectral,
    /// Time-domain runs on generated roads (as `simulate`), --seeds of them.
    Time,
}

/// Output format of a study.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum StudyFormat {
    /// `# study HASH`, then a header row and one row per point and scenario (SI).
    Csv,
    /// `{"study": HASH, "rows": [...]}` (SI).
    Json,
    /// Self-contained page: contours (two-parameter grids) or tornado charts, and the table.
    Html,
}

/// Arguments of `setupbench study`.
#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct StudyArgs {
    #[command(subcommand)]
    pub command: Option<StudyCommand>,
    /// Setup file (TOML).
    #[arg(required = true)]
    pub file: Option<PathBuf>,
    /// Parameters: NAME=LO..HI:N (N grid levels; values in the parameter's units), comma separated or repeated.
    /// NAME is a design variable (front_heave_spring, rear_bar, ...) or a setup field path (front.tyre_rate).
    #[arg(long, value_delimiter = ',')]
    pub vary: Vec<String>,
    /// Latin hypercube of N points instead of the full grid (ranges LO..HI; :N not needed).
    #[arg(long, value_name = "N")]
    pub lhs: Option<usize>,
    /// Seed of the Latin hypercube.
    #[arg(long, requires = "lhs")]
    pub seed: Option<u64>,
    /// Road and speeds: CLASS@SPEED[,SPEED...] (C@60km/h) or a scenario file (.toml); repeat for more.
    #[arg(long)]
    pub scenario: Vec<String>,
    /// Metric keys, comma separated (`all` for every metric); see docs/study.md.
    #[arg(long, value_delimiter = ',')]
    pub metrics: Vec<String>,
    /// Ride dynamics: spectral (as `response`) or time domain (as `simulate`).
    #[arg(long, value_enum, default_value_t = DomainArg::Spectral)]
    pub model: DomainArg,
    /// Road seeds K of the time domain (mean and standard error over them).
    #[arg(long, default_value_t = 1)]
    pub seeds: usize,
    /// Elasticities of the metrics to the parameters at the setup (--vary NAME,...; default every design variable).
    #[arg(long, conflicts_with_all = ["lhs", "shard", "resume"])]
    pub sensitivity: bool,
    /// Relative step of the sensitivities' central differences.
    #[arg(long, default_value_t = DEFAULT_STEP)]
    pub step: f64,
    /// Worker threads (default: every core).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Run shard i of n (points p with p mod n = i - 1); join the parts with `study merge`.
    #[arg(long, value_name = "i/n")]
    pub shard: Option<String>,
    /// Continue the interrupted study of -o OUT from its journal (OUT.partial.jsonl).
    #[arg(long, requires = "out")]
    pub resume: bool,
    /// Output format (default: from the -o extension, else csv).
    #[arg(long, value_enum)]
    pub format: Option<StudyFormat>,
    /// Output file (default: standard output, without journal).
    #[arg(short = 'o', long = "out")]
    pub out: Option<PathBuf>,
    /// Replace -o OUT if it exists (`--resume` continues into it instead).
    #[arg(long)]
    pub force: bool,
}

/// Subcommands of `study`.
#[derive(Debug, clap::Subcommand)]
pub enum StudyCommand {
    /// Join the CSV or JSON outputs of a study's shards (refuses parts of different studies).
    Merge(MergeArgs),
}

/// Arguments of `setupbench study merge`.
#[derive(Debug, clap::Args)]
pub struct MergeArgs {
    /// The shards' outputs (CSV or JSON, by extension).
    #[arg(required = true)]
    pub parts: Vec<PathBuf>,
    /// Output file.
    #[arg(short = 'o', long = "out")]
    pub out: PathBuf,
    /// Replace -o OUT if it exists.
    #[arg(long)]
    pub force: bool,
    /// Output format (default: from the -o extension, else csv).
    #[arg(long, value_enum)]
    pub format: Option<StudyFormat>,
}

fn format_of(format: Option<StudyFormat>, out: Option<&Path>) -> StudyFormat {
    format.unwrap_or_else(|| match out.and_then(|p| p.extension()).and_then(|e| e.to_str()) {
        Some("json") => StudyFormat::Json,
        Some("html" | "htm") => StudyFormat::Html,
        _ => StudyFormat::Csv,
    })
}

fn read(path: &Path) -> Result<String, CliError> {
    std::fs::read_to_string(path).map_err(|e| CliError::bad(format!("{}: {e}", path.display())))
}

fn scenarios(specs: &[String]) -> Result<Vec<StudyScenario>, CliError> {
    if specs.is_empty() {
        return Ok(default_scenarios());
    }
    let mut out = Vec::new();
    for spec in specs {
        let path = Path::new(spec);
        if spec.ends_with(".toml") || path.is_file() {
            out.extend(from_file(&read(path)?, spec)?);
        } else {
            out.extend(parse_inline(spec)?);
        }
    }
    Ok(out)
}

fn write_out(path: Option<&Path>, bytes: &[u8], out: &mut dyn Write) -> Result<(), CliError> {
    match path {
        Some(p) => crate::atomic_write::write_atomic(p, bytes, true).map_err(|e| super::output_error("-o", p, &e)),
        None => Ok(out.write_all(bytes)?),
    }
}

fn table_bytes(table: &StudyTable, format: StudyFormat, title: &str) -> Result<Vec<u8>, CliError> {
    let mut bytes = Vec::new();
    match format {
        StudyFormat::Csv => table.write_csv(&mut bytes)?,
        StudyFormat::Json => table.write_json(&mut bytes)?,
        StudyFormat::Html => bytes = html::study_html(table, title)?.into_bytes(),
    }
    Ok(bytes)
}

fn read_table(path: &Path) -> Result<StudyTable, CliError> {
    let text = read(path)?;
    let file = path.display().to_string();
    match path.extension().and_then(|e| e.to_str()) {
        Some("json") => Ok(StudyTable::parse_json(&text, &file)?),
        Some("html" | "htm") => Err(CliError::bad(format!("{file}: merge reads CSV or JSON parts, not HTML"))),
        _ => Ok(StudyTable::parse_csv(&text, &file)?),
    }
}

/// Run `setupbench study`.
pub fn run(args: &StudyArgs, out: &mut dyn Write) -> Result<(), CliError> {
    if let Some(StudyCommand::Merge(m)) = &args.command {
        return run_merge(m);
    }
    if let Some(path) = &args.out {
        super::refuse_existing(path, args.force || args.resume)?;
    }
    let file = args.file.as_ref().ok_or_else(|| CliError::bad("give the setup file"))?;
    let setup = load_setup(file)?;
    let domain = match args.model {
        DomainArg::Spectral => Domain::Spectral,
        DomainArg::Time => Domain::Time { seeds: args.seeds },
    };
    let scenarios = scenarios(&args.scenario)?;
    let format = format_of(args.format, args.out.as_deref());
    let title = format!("Study of {}", setup.car.name);
    if args.sensitivity {
        let names: Vec<String> = args.vary.iter().map(|v| split_vary(v).0.to_string()).collect();
        let study = sensitivity_study(setup, &names, scenarios, &args.metrics, domain)?;
        let table = sensitivities(&study, args.step, args.threads)?;
        let bytes = sensitivity_bytes(&table, format, &title)?;
        return write_out(args.out.as_deref(), &bytes, out);
    }
    let design = match args.lhs {
        Some(samples) => Design::Lhs { samples, seed: args.seed.unwrap_or(1) },
        None => Design::Grid,
    };
    let study = Study::new(setup, &args.vary, design, scenarios, &args.metrics, domain)?;
    let shard = args.shard.as_deref().map(Shard::parse).transpose()?;
    let mut options = RunOptions { threads: args.threads, shard, done: HashSet::new() };
    let show_progress = format != StudyFormat::Json && std::io::stderr().is_terminal();
    let Some(path) = args.out.as_deref() else {
        let mut rows = Vec::new();
        let bar = progress(show_progress, rows_to_compute(&study, &options));
        run_study(&study, &options, |row| {
            bar.inc(1);
            rows.push(row);
            Ok::<(), CliError>(())
        })??;
        bar.finish_and_clear();
        return finish(&study, rows, format, &title, None, out);
    };
    let journal_path = journal_path(path);
    let mut journal_file = None;
    if args.resume {
        if journal_path.exists() {
            let text = read(&journal_path)?;
            let (done, good) = journal::read(&text, &study, &journal_path.display().to_string())?;
            options.done = done.iter().map(|r| (r.point, r.scenario)).collect();
            let f = std::fs::OpenOptions::new()
                .write(true)
                .open(&journal_path)
                .map_err(|e| CliError::Internal(format!("{}: {e}", journal_path.display())))?;
            f.set_len(good as u64).map_err(|e| CliError::Internal(e.to_string()))?;
            drop(f);
            journal_file = Some(
                std::fs::OpenOptions::new()
                    .append(true)
                    .open(&journal_path)
                    .map_err(|e| CliError::Internal(format!("{}: {e}", journal_path.display())))?,
            );
        } else if path.exists() && format != StudyFormat::Html {
            let done = read_table(path)?;
            if done.study == study.hash() {
                eprintln!("setupbench: {}: study {} is complete; nothing to resume", path.display(), done.study);
                return Ok(());
            }
            return Err(StudyError::OtherStudy {
                file: path.display().to_string(),
                found: done.study,
                expected: study.hash(),
                reason: "run with --force instead of --resume to replace it".into(),
            }
            .into());
        }
    }
    let mut journal_file = match journal_file {
        Some(f) => f,
        None => {
            let mut f = std::fs::File::create(&journal_path)
                .map_err(|e| CliError::bad(format!("{}: {e}", journal_path.display())))?;
            f.write_all(journal::header_line(&study).as_bytes())?;
            f
        }
    };
    let bar = progress(show_progress, rows_to_compute(&study, &options));
    run_study(&study, &options, |row| {
        // One write per whole line: a kill leaves at most one cut line.
        journal_file.write_all(journal::row_line(&row).as_bytes())?;
        bar.inc(1);
        Ok::<(), CliError>(())
    })??;
    bar.finish_and_clear();
    journal_file.flush()?;
    drop(journal_file);
    finish_from_journal(&study, &journal_path, format, &title, path, out)?;
    std::fs::remove_file(&journal_path).map_err(|e| CliError::Internal(format!("{}: {e}", journal_path.display())))
}

/// Write `path` from the journal, which holds every row now, in design
/// order. CSV and JSON are written a row at a time from the journal (what
/// is held is where each row sits, 24 bytes a row); HTML plots every row,
/// so its rows are read whole.
fn finish_from_journal(
    study: &Study,
    journal_path: &Path,
    format: StudyFormat,
    title: &str,
    path: &Path,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let name = journal_path.display().to_string();
    if format == StudyFormat::Html {
        let (all, _) = journal::read(&read(journal_path)?, study, &name)?;
        return finish(study, all, format, title, Some(path), out);
    }
    let index = journal::sorted_index(journal_path, study)?;
    let mut journal = std::fs::File::open(journal_path).map_err(|e| CliError::Internal(format!("{name}: {e}")))?;
    let (hash, columns) = (study.hash(), study.columns());
    // A failure to read the journal is reported against the journal, not as a write of -o.
    let mut read_failure = None;
    let written = crate::atomic_write::write_atomic_with(path, true, |w| {
        let rows = index.iter().map(|at| match journal::row_at(&mut journal, at) {
            Ok(row) => Ok(StudyTable::cells(study, &row)),
            Err(e) => {
                read_failure = Some(e);
                Err(std::io::Error::other("the journal could not be read"))
            }
        });
        match format {
            StudyFormat::Json => write_json_rows(&hash, &columns, rows, w),
            _ => write_csv_rows(&hash, &columns, rows, w),
        }
    });
    if let Some(e) = read_failure {
        return Err(CliError::Internal(format!("{name}: {e}; the journal is kept")));
    }
    written.map_err(|e| super::output_error("-o", path, &e))
}

/// The journal beside `out`: `OUT.partial.jsonl`.
pub fn journal_path(out: &Path) -> PathBuf {
    let mut name = out.as_os_str().to_owned();
    name.push(".partial.jsonl");
    PathBuf::from(name)
}

fn progress(show: bool, total: usize) -> indicatif::ProgressBar {
    if !show {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(total as u64);
    let style = indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} rows, {per_sec}, ETA {eta}")
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar());
    bar.set_style(style);
    bar
}

fn finish(
    study: &Study,
    mut rows: Vec<crate::study::Row>,
    format: StudyFormat,
    title: &str,
    path: Option<&Path>,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    order(&mut rows);
    let mut table = StudyTable::of(study);
    table.rows = rows.iter().map(|r| StudyTable::cells(study, r)).collect();
    let bytes = table_bytes(&table, format, title)?;
    write_out(path, &bytes, out)
}

fn sensitivity_bytes(s: &Sensitivities, format: StudyFormat, title: &str) -> Result<Vec<u8>, CliError> {
    let mut bytes = Vec::new();
    match format {
        StudyFormat::Json => crate::text_output::write_json(&mut bytes, s)?,
        StudyFormat::Html => bytes = html::sensitivity_html(s, title)?.into_bytes(),
        StudyFormat::Csv => {
            writeln!(bytes, "# study {}", s.study)?;
            let cell = |x: Option<f64>| x.map_or(String::new(), |v| format!("{v}"));
            let rows = s.rows.iter().map(|r| {
                vec![
                    r.metric.clone(),
                    r.scenario.clone(),
                    r.rank.to_string(),
                    r.parameter.clone(),
                    format!("{}", r.parameter_value),
                    cell(r.metric_value),
                    cell(r.elasticity),
                    format!("{}", r.step),
                ]
            });
            let header =
                ["metric", "scenario", "rank", "parameter", "parameter_value", "metric_value", "elasticity", "step"];
            crate::text_output::write_csv(&mut bytes, &header, rows)?;
        }
    }
    Ok(bytes)
}

fn run_merge(args: &MergeArgs) -> Result<(), CliError> {
    super::refuse_existing(&args.out, args.force)?;
    let mut parts = Vec::new();
    for p in &args.parts {
        parts.push((p.display().to_string(), read_table(p)?));
    }
    let table = merge::merge(parts)?;
    let format = format_of(args.format, Some(&args.out));
    let bytes = table_bytes(&table, format, &format!("Study {}", table.study))?;
    write_out(Some(&args.out), &bytes, &mut std::io::sink())
}
