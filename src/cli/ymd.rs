//! `setupbench ymd FILE [--speed 15m/s | --radius 15m] [--beta-deg -8:8:1]
//! [--delta-deg -12:12:1] [--linear-tyres] [--compare OTHER]`: the yaw moment
//! diagram. CSV rows `beta,delta,ay,n,converged` (rad, rad, m/s^2, N m,
//! bool); JSON `points` plus the summary keys; a table of the summary in
//! engineering units. See `docs/cli.md`.

use std::io::Write;
use std::path::PathBuf;

use serde::Serialize;

use super::CliError;
use super::format::{OutputFormat, Table, write_csv, write_json};
use super::loads::{handling_car, locate};
use super::quantity_arg::{self, Hint, Range, quantity, range};
use crate::handling::{Ymd, YmdComparison, YmdMode, YmdPoint, YmdRequest, YmdSummary, compare, yaw_moment_diagram};
use crate::units::{DEG_PER_RAD, Length, STANDARD_GRAVITY, Velocity, dim, round_significant};

/// Arguments of `setupbench ymd`.
#[derive(Debug, clap::Args)]
pub struct YmdArgs {
    /// Setup file (TOML) with a `tyre_file` on both axles.
    pub file: PathBuf,
    /// Constant-speed diagram at this speed, with its unit (default 15m/s).
    #[arg(long, conflicts_with = "radius", value_parser = quantity::<dim::Velocity>(quantity_arg::SPEED))]
    pub speed: Option<Velocity>,
    /// Constant-radius diagram on a left-hand circle of this radius, with its unit (15m).
    #[arg(long, value_parser = quantity::<dim::Length>(CORNER_RADIUS))]
    pub radius: Option<Length>,
    /// Body slip angles [deg]: start:stop:step or one value.
    #[arg(long, allow_hyphen_values = true, default_value = "-8:8:1", value_parser = range::<dim::Angle>(Hint::named("deg")))]
    pub beta_deg: Range<dim::Angle>,
    /// Road-wheel steer angles [deg]: start:stop:step or one value.
    #[arg(long, allow_hyphen_values = true, default_value = "-12:12:1", value_parser = range::<dim::Angle>(Hint::named("deg")))]
    pub delta_deg: Range<dim::Angle>,
    /// Replace each axle's tyre by its cornering stiffness at the static load.
    #[arg(long)]
    pub linear_tyres: bool,
    /// With --radius: evaluate the tyres with turn slip (each wheel turns at the car's yaw rate, mfeval mode 1x2).
    #[arg(long, requires = "radius")]
    pub turn_slip: bool,
    /// A second setup to compute on the same grid and compare.
    #[arg(long)]
    pub compare: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Table)]
    pub format: OutputFormat,
}

#[derive(Serialize)]
struct YmdJson<'a> {
    car: &'a str,
    #[serde(flatten)]
    mode: YmdMode,
    points: &'a [YmdPoint],
    #[serde(flatten)]
    summary: &'a YmdSummary,
}

#[derive(Serialize)]
struct CompareJson<'a> {
    base: YmdJson<'a>,
    compare: YmdJson<'a>,
    difference: YmdComparison,
}

/// A corner radius: m first, 2 m to 10 km.
const CORNER_RADIUS: Hint = Hint::new(&["m"], 2.0, 1e4);

fn request(args: &YmdArgs) -> Result<YmdRequest, CliError> {
    let mode = match (args.speed, args.radius) {
        (_, Some(r)) => YmdMode::ConstantRadius { radius: r.si() },
        (Some(v), None) => YmdMode::ConstantSpeed { speed: v.si() },
        (None, None) => YmdMode::ConstantSpeed { speed: 15.0 },
    };
    mode.validate().map_err(CliError::bad)?;
    let mut request = YmdRequest::new(mode, args.beta_deg.si().to_vec(), args.delta_deg.si().to_vec());
    request.settings.turn_slip = args.turn_slip;
    Ok(request)
}

fn diagram(path: &std::path::Path, linear: bool, request: &YmdRequest) -> Result<(String, Ymd), CliError> {
    let mut car = handling_car(path)?;
    if linear {
        car = car.linearised().map_err(|e| locate(path, e))?;
    }
    let ymd = yaw_moment_diagram(&car, request).map_err(|e| locate(path, e))?;
    Ok((car.name, ymd))
}

/// Run `setupbench ymd`.
pub fn run(args: &YmdArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let request = request(args)?;
    let (name, ymd) = diagram(&args.file, args.linear_tyres, &request)?;
    let other = match &args.compare {
        Some(path) => Some(diagram(path, args.linear_tyres, &request)?),
        None => None,
    };
    match args.format {
        OutputFormat::Json => {
            let base = YmdJson { car: &name, mode: ymd.mode, points: &ymd.points, summary: &ymd.summary };
            match &other {
                None => write_json(out, &base),
                Some((other_name, o)) => write_json(
                    out,
                    &CompareJson {
                        base,
                        compare: YmdJson { car: other_name, mode: o.mode, points: &o.points, summary: &o.summary },
                        difference: compare(&ymd.summary, &o.summary),
                    },
                ),
            }
        }
        OutputFormat::Csv => {
            let cell = |v: f64| format!("{}", round_significant(v, 12));
            let point_row =
                |p: &YmdPoint| vec![cell(p.beta), cell(p.delta), cell(p.ay), cell(p.n), p.converged.to_string()];
            match &other {
                None => write_csv(out, &["beta", "delta", "ay", "n", "converged"], ymd.points.iter().map(point_row)),
                Some((_, o)) => {
                    let tagged = |tag: &'static str, points: &[YmdPoint]| {
                        points
                            .iter()
                            .map(|p| std::iter::once(tag.to_string()).chain(point_row(p)).collect::<Vec<_>>())
                            .collect::<Vec<_>>()
                    };
                    let rows = tagged("base", &ymd.points).into_iter().chain(tagged("compare", &o.points));
                    write_csv(out, &["setup", "beta", "delta", "ay", "n", "converged"], rows)
                }
            }
        }
        OutputFormat::Table => {
            let mode = match ymd.mode {
                YmdMode::ConstantSpeed { speed } => format!("constant speed {speed:.2} m/s"),
                YmdMode::ConstantRadius { radius } => format!("constant radius {radius:.2} m (left turn)"),
            };
            let tyres = if args.linear_tyres { ", linear tyres" } else { "" };
            writeln!(
                out,
                "yaw moment diagram, {mode}{tyres}, {} x {} points\n",
                request.betas.len(),
                request.deltas.len()
            )?;
            let mut summaries = vec![(name.as_str(), &ymd.summary)];
            if let Some((n, o)) = &other {
                summaries.push((n.as_str(), &o.summary));
            }
            out.write_all(summary_table(&summaries).as_bytes())?;
            Ok(())
        }
    }
}

fn opt(v: Option<f64>, scale: f64, decimals: usize) -> String {
    v.map_or_else(|| "-".to_string(), |v| format!("{:.decimals$}", v * scale))
}

/// How one table cell is read off a summary.
type SummaryCell = dyn Fn(&YmdSummary) -> String;

/// The derived values of one or more diagrams side by side, engineering units.
pub fn summary_table(summaries: &[(&str, &YmdSummary)]) -> String {
    let mut t = Table::new(std::iter::once("").chain(summaries.iter().map(|(n, _)| *n)));
    const PER_DEG: f64 = 1.0 / DEG_PER_RAD;
    let rows: [(&str, &SummaryCell); 11] = [
        ("max a_y [g]", &|s| opt(s.max_ay, 1.0 / STANDARD_GRAVITY, 3)),
        ("balance at max a_y [N m]", &|s| opt(s.balance_at_max_ay, 1.0, 1)),
        ("  at beta [deg]", &|s| opt(s.max_ay_point.map(|p| p.beta), DEG_PER_RAD, 2)),
        ("  at delta [deg]", &|s| opt(s.max_ay_point.map(|p| p.delta), DEG_PER_RAD, 2)),
        ("trim a_y [g]", &|s| opt(s.trim_ay, 1.0 / STANDARD_GRAVITY, 3)),
        ("stability at origin [N m/deg]", &|s| opt(s.stability.origin, PER_DEG, 1)),
        ("control at origin [N m/deg]", &|s| opt(s.control.origin, PER_DEG, 1)),
        ("stability at trim [N m/deg]", &|s| opt(s.stability.trim, PER_DEG, 1)),
        ("control at trim [N m/deg]", &|s| opt(s.control.trim, PER_DEG, 1)),
        ("converged [%]", &|s| format!("{:.1}", s.converged_fraction * 100.0)),
        ("(balance < 0: understeer)", &|_| String::new()),
    ];
    for (label, f) in rows {
        t.row(std::iter::once(label.to_string()).chain(summaries.iter().map(|(_, s)| f(s))));
    }
    t.render()
}
