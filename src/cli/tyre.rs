//! `setupbench tyre`: summarise a `.tir` file, sweep its Magic Formula, or
//! evaluate the points of a CSV file (see `docs/cli.md`).

use std::io::Write;
use std::path::{Path, PathBuf};

use rayon::prelude::*;
use serde::Serialize;

use super::format::{Table, fixed, write_csv, write_json};
use super::quantity_arg::{self, Hint, Range, range};
use super::{CliError, OutputFormat};
use crate::tyre::curves::TyreInfo;
use crate::tyre::{EvalOptions, TyreError, TyreInput, TyreModel, TyreOutput, axes};
use crate::units::{DEG_PER_RAD, dim};

/// Arguments of `setupbench tyre`.
#[derive(Debug, clap::Args)]
pub struct TyreArgs {
    /// The tyre property file (.tir).
    pub file: PathBuf,
    /// Print the file's summary: model version, dimensions, nominal load and pressure, limits, warnings.
    #[arg(long)]
    pub info: bool,
    /// Vertical load, with its unit: a value or start:stop:step (4kN, 500:4000:500N).
    #[arg(long, allow_hyphen_values = true, value_parser = range::<dim::Force>(quantity_arg::WHEEL_FORCE))]
    pub fz: Option<Range<dim::Force>>,
    /// Slip angle [deg]: a value or start:stop:step.
    #[arg(long = "alpha-deg", allow_hyphen_values = true, value_parser = range::<dim::Angle>(Hint::named("deg")))]
    pub alpha_deg: Option<Range<dim::Angle>>,
    /// Longitudinal slip ratio [-]: a value or start:stop:step.
    #[arg(long, allow_hyphen_values = true, value_parser = range::<dim::Ratio>(Hint::NONE))]
    pub kappa: Option<Range<dim::Ratio>>,
    /// Inclination angle [deg]: a value or start:stop:step.
    #[arg(long = "gamma-deg", allow_hyphen_values = true, value_parser = range::<dim::Angle>(Hint::named("deg")))]
    pub gamma_deg: Option<Range<dim::Angle>>,
    /// Forward speed, with its unit (default LONGVL): a value or start:stop:step (16.7m/s, 60km/h).
    #[arg(long, allow_hyphen_values = true, value_parser = range::<dim::Velocity>(quantity_arg::TYRE_SPEED))]
    pub vx: Option<Range<dim::Velocity>>,
    /// Inflation pressure, with its unit (85kPa, 1.2bar, 12psi; default INFLPRES): a value or start:stop:step.
    #[arg(long, allow_hyphen_values = true, value_parser = range::<dim::Pressure>(quantity_arg::TYRE_PRESSURE))]
    pub pressure: Option<Range<dim::Pressure>>,
    /// Read inputs and write outputs in SAE axes (y right, z down) instead of ISO-W.
    #[arg(long)]
    pub sae: bool,
    /// Evaluate every row of this CSV (columns Fz,kappa,alpha,gamma,Vx,p in SI and radians).
    #[arg(long)]
    pub inputs: Option<PathBuf>,
    /// Do not clip inputs to the file's ranges nor reduce below VXLOW.
    #[arg(long)]
    pub no_limits: bool,
    /// Use alpha* = tan(alpha) and gamma* = sin(gamma) (Pacejka book form).
    #[arg(long)]
    pub alpha_star: bool,
    /// Include turn slip (mfeval mode 1x2): the spin of --phit (or an --inputs phit column) and of camber.
    #[arg(long)]
    pub turn_slip: bool,
    /// Turn slip phit [1/m] (1/R on a path of radius R, positive turning left): a value or start:stop:step; needs --turn-slip.
    #[arg(long, allow_hyphen_values = true, value_parser = range::<dim::Ratio>(Hint::NONE))]
    pub phit: Option<Range<dim::Ratio>>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Table)]
    pub format: OutputFormat,
}

impl From<TyreError> for CliError {
    fn from(e: TyreError) -> Self {
        CliError::BadInput(e.to_string())
    }
}

/// The output columns appended to each point, in order (CSV header names).
const OUTPUT_COLUMNS: [&str; 12] = ["Fx", "Fy", "Mz", "Mx", "My", "t", "Mzr", "mux", "muy", "Kya", "Kxk", "Re"];
/// Input columns of `--inputs` (an optional `phit` column [1/m] adds turn slip).
const INPUT_COLUMNS: [&str; 6] = ["Fz", "kappa", "alpha", "gamma", "Vx", "p"];
/// Column naming the inputs the file's ranges clipped (`Fz;alpha`, empty if none).
const LIMITED_COLUMN: &str = "limited";

/// Run `setupbench tyre`.
pub fn run(args: &TyreArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let model = crate::setup::read_named_tyre(&args.file)?;
    let options = EvalOptions { apply_limits: !args.no_limits, alpha_star: args.alpha_star, turn_slip: args.turn_slip };
    let sweeping = [
        args.fz.is_some(),
        args.alpha_deg.is_some(),
        args.kappa.is_some(),
        args.gamma_deg.is_some(),
        args.vx.is_some(),
        args.pressure.is_some(),
        args.phit.is_some(),
    ]
    .contains(&true);
    if args.info && (sweeping || args.inputs.is_some()) || (sweeping && args.inputs.is_some()) {
        return Err(CliError::bad("give one of --info, --inputs FILE or sweep flags (--fz, --alpha-deg, ...)"));
    }
    if args.phit.is_some() && !args.turn_slip {
        return Err(CliError::bad(
            "--phit needs --turn-slip (without it the evaluator ignores turn slip, mfeval mode 1x1)",
        ));
    }
    if args.info {
        return write_info(&model.info(), args.format, out);
    }
    warn_file_wide(&model);
    let limited = match &args.inputs {
        Some(path) => run_inputs(&model, path, args, &options, out)?,
        None if sweeping => run_sweep(&model, args, &options, out)?,
        None => return write_info(&model.info(), args.format, out),
    };
    if limited > 0 {
        eprintln!(
            "setupbench: warning: {}: {limited} point(s) had inputs outside the file's ranges and were evaluated at \
             the range limits (see the `limited` column; --no-limits evaluates them as given)",
            model.file
        );
    }
    Ok(())
}

/// The file-wide warnings (line 0: the defaulted coefficients, an encoding
/// other than UTF-8), once, on stderr; `--info` lists them with the rest.
fn warn_file_wide(model: &TyreModel) {
    for w in model.warnings.iter().filter(|w| w.line == 0) {
        eprintln!("setupbench: warning: {}: {}", model.file, w.message);
    }
}

fn evaluate(model: &TyreModel, input: &TyreInput, sae: bool, options: &EvalOptions) -> TyreOutput {
    if sae {
        axes::output_to_sae(&model.evaluate(&axes::input_from_sae(input), options))
    } else {
        model.evaluate(input, options)
    }
}

fn output_values(o: &TyreOutput) -> [f64; 12] {
    [o.fx, o.fy, o.mz, o.mx, o.my, o.trail, o.mzr, o.mux, o.muy, o.kya, o.kxk, o.re]
}

/// Full-precision number for CSV/JSON-like text.
fn exact(v: f64) -> String {
    let mut text = Vec::new();
    push_exact(&mut text, v);
    String::from_utf8(text).expect("digits are ASCII")
}

/// Append `v` as `format!("{}", v + 0.0)` prints it (shortest round trip;
/// adding 0.0 turns -0 into 0, so zero forces print as 0).
fn push_exact(out: &mut Vec<u8>, v: f64) {
    crate::number_text::push_shortest(out, v + 0.0);
}

// ---------------------------------------------------------------- --inputs

/// Rows read, then evaluated over every core, per chunk: enough to keep the
/// cores busy, few enough that memory does not grow with the file.
const CHUNK_ROWS: usize = 4_096;
/// Rows one task of a chunk parses, evaluates and formats.
const TASK_ROWS: usize = 256;

/// Where the columns of an `--inputs` file are.
struct InputColumns {
    /// Index of each of [`INPUT_COLUMNS`] in a record.
    index: [usize; 6],
    /// Index of the optional `phit` column (turn slip [1/m]).
    phit: Option<usize>,
    /// Columns echoed: all but those named like an output (they are recomputed).
    kept: Vec<usize>,
}

impl InputColumns {
    fn find(headers: &csv::StringRecord, file: &str) -> Result<Self, CliError> {
        let find = |name: &str| {
            crate::csv_header::find_unique(headers, name, |cell| cell.trim().to_ascii_lowercase())
                .map_err(|twice| CliError::bad(format!("{file}: {twice}")))
        };
        let mut index = [0usize; 6];
        for (slot, name) in index.iter_mut().zip(INPUT_COLUMNS) {
            *slot = find(name)?.ok_or_else(|| {
                CliError::bad(format!(
                    "{file}: missing column {name}; the inputs need columns {} (SI, radians){}",
                    INPUT_COLUMNS.join(","),
                    crate::csv_header::separator_hint(headers, &INPUT_COLUMNS)
                ))
            })?;
        }
        let kept = (0..headers.len())
            .filter(|&i| {
                !OUTPUT_COLUMNS
                    .iter()
                    .chain(["omega", LIMITED_COLUMN].iter())
                    .any(|o| headers[i].trim().eq_ignore_ascii_case(o))
            })
            .collect();
        Ok(InputColumns { index, phit: find("phit")?, kept })
    }

    /// The operating point of one record (file line `line`), checked.
    fn point(&self, record: &csv::StringRecord, file: &str, line: usize) -> Result<TyreInput, CliError> {
        let mut v = [0.0; 6];
        for (k, (&i, name)) in self.index.iter().zip(INPUT_COLUMNS).enumerate() {
            let text = record.get(i).unwrap_or("").trim();
            v[k] = if name == "p" && text.is_empty() {
                f64::NAN
            } else {
                text.parse::<f64>().map_err(|_| {
                    CliError::bad(format!(
                        "{file}:{line}: column {name} = {text:?} is not a number (SI units, radians)"
                    ))
                })?
            };
        }
        let input = TyreInput {
            fz: v[0],
            kappa: v[1],
            alpha: v[2],
            gamma: v[3],
            vx: v[4],
            pressure: if v[5].is_nan() { None } else { Some(v[5]) },
            phit: phit_cell(record, self.phit, file, line)?,
        };
        input.validate().map_err(|e| CliError::bad(format!("{file}:{line}: {e}")))?;
        Ok(input)
    }
}

/// Read up to [`CHUNK_ROWS`] records into `records`, reusing the records
/// it holds and adding more only while the file has them (a short file
/// allocates only what it needs); the count, and the CSV error that
/// stopped the read early, if any, naming its line.
fn read_chunk(
    reader: &mut csv::Reader<std::fs::File>,
    records: &mut Vec<csv::StringRecord>,
    first_line: usize,
    file: &str,
) -> (usize, Option<CliError>) {
    for filled in 0..CHUNK_ROWS {
        if filled == records.len() {
            records.push(csv::StringRecord::new());
        }
        match reader.read_record(&mut records[filled]) {
            Ok(true) => {}
            Ok(false) => return (filled, None),
            Err(e) => return (filled, Some(CliError::bad(format!("{file}:{}: {e}", first_line + filled)))),
        }
    }
    (CHUNK_ROWS, None)
}

/// Read `reader` in chunks of [`CHUNK_ROWS`] reused records; `work` a chunk
/// (with the file line of its first record) into `state` on every core while
/// the next chunk is read, then `emit` it. A CSV error is reported after
/// the rows before it, so the first bad row wins.
fn pipeline<S: Send>(
    reader: &mut csv::Reader<std::fs::File>,
    file: &str,
    state: &mut S,
    work: impl Fn(&[csv::StringRecord], usize, &mut S) -> Result<(), CliError> + Sync,
    mut emit: impl FnMut(&mut S) -> Result<(), CliError>,
) -> Result<(), CliError> {
    let mut current = Vec::new();
    let mut next = Vec::new();
    let mut first_line = 2;
    let (mut filled, mut failure) = read_chunk(reader, &mut current, first_line, file);
    loop {
        let more = failure.is_none() && filled == CHUNK_ROWS;
        let next_line = first_line + filled;
        let ((next_filled, next_failure), done) = rayon::join(
            || if more { read_chunk(reader, &mut next, next_line, file) } else { (0, None) },
            || work(&current[..filled], first_line, state),
        );
        done?;
        emit(state)?;
        if let Some(e) = failure {
            return Err(e);
        }
        if !more {
            return Ok(());
        }
        std::mem::swap(&mut current, &mut next);
        (first_line, filled, failure) = (next_line, next_filled, next_failure);
    }
}

fn run_inputs(
    model: &TyreModel,
    path: &Path,
    args: &TyreArgs,
    options: &EvalOptions,
    out: &mut dyn Write,
) -> Result<usize, CliError> {
    let file = path.display().to_string();
    let mut reader = csv::Reader::from_path(path).map_err(|e| CliError::bad(format!("{file}: cannot read: {e}")))?;
    let headers = reader.headers().map_err(|e| CliError::bad(format!("{file}: {e}")))?.clone();
    let columns = InputColumns::find(&headers, &file)?;
    if args.format == OutputFormat::Csv {
        let mut header: Vec<&str> = columns.kept.iter().map(|&i| &headers[i]).collect();
        header.extend(OUTPUT_COLUMNS);
        header.push(LIMITED_COLUMN);
        return stream_csv(model, &mut reader, &file, &columns, &header, args, options, out);
    }
    // JSON and the table need every point before the first line (one object, aligned columns).
    let mut points: Vec<(TyreInput, TyreOutput)> = Vec::new();
    let mut chunk: Vec<(TyreInput, TyreOutput)> = Vec::new();
    pipeline(
        &mut reader,
        &file,
        &mut chunk,
        |records, first_line, chunk| {
            *chunk = records
                .par_iter()
                .enumerate()
                .map(|(j, record)| {
                    let input = columns.point(record, &file, first_line + j)?;
                    Ok((input, evaluate(model, &input, args.sae, options)))
                })
                .collect::<Result<_, CliError>>()?;
            Ok(())
        },
        |chunk| {
            points.append(chunk);
            Ok(())
        },
    )?;
    let limited = points.iter().filter(|(_, o)| o.limited.any()).count();
    match args.format {
        OutputFormat::Json => write_json(out, &points_json(model, args, options, points.iter().map(|(i, o)| (i, o))))?,
        _ => write_points_table(points.iter().map(|(i, o)| (i, o)), model, out)?,
    }
    Ok(limited)
}

/// `--inputs` as CSV, streamed: each chunk is parsed, evaluated and
/// formatted in tasks on every core into reused buffers, written in order.
#[allow(clippy::too_many_arguments)]
fn stream_csv(
    model: &TyreModel,
    reader: &mut csv::Reader<std::fs::File>,
    file: &str,
    columns: &InputColumns,
    header: &[&str],
    args: &TyreArgs,
    options: &EvalOptions,
    out: &mut dyn Write,
) -> Result<usize, CliError> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record(header).map_err(|e| CliError::bad(format!("{file}: {e}")))?;
    out.write_all(&writer.into_inner().map_err(|e| CliError::bad(format!("{file}: {e}")))?)?;
    // Each task's rows as text and how many of them had limited inputs.
    let mut buffers: Vec<(Vec<u8>, usize)> = vec![(Vec::new(), 0); CHUNK_ROWS / TASK_ROWS];
    let mut limited = 0;
    pipeline(
        reader,
        file,
        &mut buffers,
        |records, first_line, buffers| {
            // Every task runs; the first failing one (in file order) is reported.
            let done: Vec<Result<(), CliError>> = records
                .par_chunks(TASK_ROWS)
                .zip(buffers.par_iter_mut())
                .enumerate()
                .map(|(task, (records, (buffer, count)))| {
                    let first = first_line + task * TASK_ROWS;
                    *count = format_rows(model, records, first, file, columns, args, options, buffer)?;
                    Ok(())
                })
                .collect();
            done.into_iter().collect()
        },
        |buffers| {
            for (buffer, count) in buffers.iter_mut() {
                out.write_all(buffer)?;
                buffer.clear();
                limited += std::mem::take(count);
            }
            Ok(())
        },
    )?;
    out.flush()?;
    Ok(limited)
}

/// Evaluate `records` (the first on file line `first_line`) and write them
/// as CSV rows into `buffer` (cleared first, its capacity reused); the
/// number of rows whose inputs the file's ranges limited.
#[allow(clippy::too_many_arguments)]
fn format_rows(
    model: &TyreModel,
    records: &[csv::StringRecord],
    first_line: usize,
    file: &str,
    columns: &InputColumns,
    args: &TyreArgs,
    options: &EvalOptions,
    buffer: &mut Vec<u8>,
) -> Result<usize, CliError> {
    use crate::text_output::push_csv_field;
    buffer.clear();
    let mut limited = 0;
    for (j, record) in records.iter().enumerate() {
        let input = columns.point(record, file, first_line + j)?;
        let o = evaluate(model, &input, args.sae, options);
        for &i in &columns.kept {
            push_csv_field(buffer, record.get(i).unwrap_or("").as_bytes());
            buffer.push(b',');
        }
        for x in output_values(&o) {
            push_exact(buffer, x);
            buffer.push(b',');
        }
        // Names joined by `;`: never quoted.
        o.limited.push_names(buffer);
        buffer.push(b'\n');
        limited += usize::from(o.limited.any());
    }
    Ok(limited)
}

/// The turn slip [1/m] of a row: its `phit` cell, 0 without the column or when empty.
fn phit_cell(record: &csv::StringRecord, index: Option<usize>, file: &str, line: usize) -> Result<f64, CliError> {
    let text = index.and_then(|i| record.get(i)).unwrap_or("").trim();
    if text.is_empty() {
        return Ok(0.0);
    }
    text.parse::<f64>()
        .map_err(|_| CliError::bad(format!("{file}:{line}: column phit = {text:?} is not a number (turn slip, 1/m)")))
}

// ---------------------------------------------------------------- sweep

fn run_sweep(
    model: &TyreModel,
    args: &TyreArgs,
    options: &EvalOptions,
    out: &mut dyn Write,
) -> Result<usize, CliError> {
    let c = &model.coefficients;
    fn list<D: crate::units::Dim>(range: &Option<Range<D>>, default: f64) -> Vec<f64> {
        range.as_ref().map_or_else(|| vec![default], |r| r.si().to_vec())
    }
    let fzs = list(&args.fz, c.fnomin);
    let alphas = list(&args.alpha_deg, 0.0);
    let kappas = list(&args.kappa, 0.0);
    let gammas = list(&args.gamma_deg, 0.0);
    let vxs = list(&args.vx, c.longvl);
    let pressures: Vec<Option<f64>> = match &args.pressure {
        Some(r) => r.si().iter().copied().map(Some).collect(),
        None => vec![None],
    };
    let phits = list(&args.phit, 0.0);
    let total = fzs.len() * alphas.len() * kappas.len() * gammas.len() * vxs.len() * pressures.len() * phits.len();
    if total > 1_000_000 {
        return Err(CliError::bad(format!("the sweep has {total} points; at most 1000000")));
    }
    let mut points = Vec::with_capacity(total);
    for &fz in &fzs {
        for &gamma in &gammas {
            for &pressure in &pressures {
                for &vx in &vxs {
                    for &phit in &phits {
                        for &kappa in &kappas {
                            for &alpha in &alphas {
                                let input = TyreInput { fz, kappa, alpha, gamma, vx, pressure, phit };
                                input.validate()?;
                                points.push((input, evaluate(model, &input, args.sae, options)));
                            }
                        }
                    }
                }
            }
        }
    }
    let limited = points.iter().filter(|(_, o)| o.limited.any()).count();
    match args.format {
        OutputFormat::Table => write_points_table(points.iter().map(|(i, o)| (i, o)), model, out)?,
        OutputFormat::Json => write_json(out, &points_json(model, args, options, points.iter().map(|(i, o)| (i, o))))?,
        OutputFormat::Csv => {
            let mut header: Vec<&str> = INPUT_COLUMNS.to_vec();
            header.push("phit");
            header.extend(OUTPUT_COLUMNS);
            header.extend(["omega", LIMITED_COLUMN]);
            let rows = points.iter().map(|(i, o)| {
                let p = i.pressure.unwrap_or(model.coefficients.inflpres);
                let mut r: Vec<String> =
                    [i.fz, i.kappa, i.alpha, i.gamma, i.vx, p, i.phit].iter().map(|&x| exact(x)).collect();
                r.extend(output_values(o).iter().map(|&x| exact(x)));
                r.push(exact(o.omega));
                r.push(o.limited.names());
                r
            });
            write_csv(out, &header, rows)?
        }
    }
    Ok(limited)
}

// ---------------------------------------------------------------- output

#[derive(Serialize)]
struct PointJson {
    fz: f64,
    kappa: f64,
    alpha: f64,
    gamma: f64,
    vx: f64,
    p: f64,
    phit: f64,
    fx: f64,
    fy: f64,
    mz: f64,
    mx: f64,
    my: f64,
    t: f64,
    mzr: f64,
    mux: f64,
    muy: f64,
    kya: f64,
    kxk: f64,
    re: f64,
    omega: f64,
    limited: Vec<&'static str>,
}

#[derive(Serialize)]
struct PointsJson {
    file: String,
    model_version: &'static str,
    axes: &'static str,
    options: EvalOptions,
    points: Vec<PointJson>,
}

fn points_json<'a>(
    model: &TyreModel,
    args: &TyreArgs,
    options: &EvalOptions,
    points: impl Iterator<Item = (&'a TyreInput, &'a TyreOutput)>,
) -> PointsJson {
    PointsJson {
        file: model.file.clone(),
        model_version: model.version.name(),
        axes: if args.sae { "SAE" } else { "ISO-W" },
        options: *options,
        points: points
            .map(|(i, o)| PointJson {
                fz: i.fz,
                kappa: i.kappa,
                alpha: i.alpha,
                gamma: i.gamma,
                vx: i.vx,
                p: i.pressure.unwrap_or(model.coefficients.inflpres),
                phit: i.phit,
                fx: o.fx,
                fy: o.fy,
                mz: o.mz,
                mx: o.mx,
                my: o.my,
                t: o.trail,
                mzr: o.mzr,
                mux: o.mux,
                muy: o.muy,
                kya: o.kya,
                kxk: o.kxk,
                re: o.re,
                omega: o.omega,
                limited: o.limited.list(),
            })
            .collect(),
    }
}

fn write_points_table<'a>(
    points: impl Iterator<Item = (&'a TyreInput, &'a TyreOutput)>,
    model: &TyreModel,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let mut t = Table::new([
        "Fz [N]",
        "kappa [-]",
        "alpha [deg]",
        "gamma [deg]",
        "Vx [m/s]",
        "p [kPa]",
        "Fx [N]",
        "Fy [N]",
        "Mz [N m]",
        "Mx [N m]",
        "My [N m]",
        "t [mm]",
        "Mzr [N m]",
        "mux [-]",
        "muy [-]",
        "Kya [N/deg]",
        "Kxk [N]",
        "Re [mm]",
        "omega [rad/s]",
        "limited",
    ]);
    for (i, o) in points {
        let p = i.pressure.unwrap_or(model.coefficients.inflpres);
        t.row([
            fixed(i.fz, 0),
            fixed(i.kappa, 3),
            fixed(i.alpha * DEG_PER_RAD, 2),
            fixed(i.gamma * DEG_PER_RAD, 2),
            fixed(i.vx, 2),
            fixed(p / 1e3, 1),
            fixed(o.fx, 1),
            fixed(o.fy, 1),
            fixed(o.mz, 2),
            fixed(o.mx, 2),
            fixed(o.my, 2),
            fixed(o.trail * 1e3, 2),
            fixed(o.mzr, 2),
            fixed(o.mux, 3),
            fixed(o.muy, 3),
            fixed(o.kya / DEG_PER_RAD, 1),
            fixed(o.kxk, 0),
            fixed(o.re * 1e3, 2),
            fixed(o.omega, 2),
            o.limited.names(),
        ]);
    }
    out.write_all(t.render().as_bytes())?;
    Ok(())
}

fn range_text(range: (f64, f64), scale: f64, decimals: usize) -> String {
    let end = |v: f64| if v.is_finite() { fixed(v * scale, decimals) } else { "none".to_string() };
    format!("{} .. {}", end(range.0), end(range.1))
}

fn write_info(info: &TyreInfo, format: OutputFormat, out: &mut dyn Write) -> Result<(), CliError> {
    if format == OutputFormat::Json {
        return write_json(out, info);
    }
    let opt = |v: Option<f64>, scale: f64| v.map_or("-".to_string(), |p| fixed(p * scale, 1));
    let rows: Vec<(String, String)> = vec![
        ("file".into(), info.file.clone()),
        ("model version".into(), info.model_version.clone()),
        ("FITTYP".into(), info.fittyp.map_or("-".into(), |f| f.to_string())),
        ("property file format".into(), info.property_file_format.clone().unwrap_or_else(|| "-".into())),
        ("tyre side".into(), info.tyre_side.clone().unwrap_or_else(|| "-".into())),
        ("unloaded radius [mm]".into(), fixed(info.unloaded_radius * 1e3, 1)),
        ("width [mm]".into(), fixed(info.width * 1e3, 1)),
        ("aspect ratio [-]".into(), fixed(info.aspect_ratio, 3)),
        ("rim radius [mm]".into(), fixed(info.rim_radius * 1e3, 1)),
        ("rim width [mm]".into(), fixed(info.rim_width * 1e3, 1)),
        ("nominal load FNOMIN [N]".into(), fixed(info.nominal_load, 1)),
        ("nominal pressure NOMPRES [kPa]".into(), opt(info.nominal_pressure, 1e-3)),
        ("inflation pressure INFLPRES [kPa]".into(), opt(info.inflation_pressure, 1e-3)),
        ("measurement speed LONGVL [m/s]".into(), fixed(info.measurement_speed, 2)),
        ("low-speed limit VXLOW [m/s]".into(), fixed(info.vxlow, 2)),
        ("vertical stiffness [N/mm]".into(), fixed(info.vertical.nominal_rate * 1e-3, 2)),
        ("vertical damping [N s/m]".into(), fixed(info.vertical.damping, 1)),
        ("Fz range [N]".into(), range_text(info.limits.fz, 1.0, 0)),
        ("kappa range [-]".into(), range_text(info.limits.kappa, 1.0, 3)),
        ("alpha range [deg]".into(), range_text(info.limits.alpha, DEG_PER_RAD, 2)),
        ("gamma range [deg]".into(), range_text(info.limits.gamma, DEG_PER_RAD, 2)),
        ("pressure range [kPa]".into(), range_text(info.limits.pressure, 1e-3, 1)),
        ("warnings".into(), info.warnings.len().to_string()),
        ("defaulted coefficients".into(), info.defaulted.len().to_string()),
    ];
    let warnings: Vec<(String, String)> = info
        .warnings
        .iter()
        .filter(|w| w.key != crate::tyre::model::ABSENT_COEFFICIENTS)
        .map(|w| (format!("warning line {}", w.line), format!("[{}] {}: {}", w.section, w.key, w.message)))
        .chain(
            info.defaulted
                .iter()
                .map(|d| (format!("default {}", d.key), format!("{} (absent; mfeval default)", d.value))),
        )
        .collect();
    match format {
        OutputFormat::Csv => {
            write_csv(out, &["field", "value"], rows.into_iter().chain(warnings).map(|(k, v)| vec![k, v]))
        }
        _ => {
            let mut t = Table::new(["field", "value"]);
            for (k, v) in rows.into_iter().chain(warnings) {
                t.row([k, v]);
            }
            out.write_all(t.render().as_bytes())?;
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bare_pressure_is_refused_suggesting_the_plausible_unit() {
        let pressure = range::<dim::Pressure>(quantity_arg::TYRE_PRESSURE);
        let e = pressure("1.2").unwrap_err();
        assert!(e.contains("\"1.2 bar\""), "{e}");
        let e = pressure("85").unwrap_err();
        assert!(e.contains("\"85 kPa\""), "{e}");
        assert_eq!(pressure("85kPa").unwrap().si(), [85_000.0]);
        // 1 bar = 1e5 Pa exactly.
        assert!((pressure("1.2 bar").unwrap().si()[0] - 1.2e5).abs() < 1e-9);
    }
}
