//! `setupbench loads FILE --ay 1.5g [--ax -1.0g] [--speed 20m/s]`: wheel
//! loads, lateral transfer by path, longitudinal transfer, downforce, roll,
//! pitch, camber and anti shares at one steady acceleration (JSON SI, CSV
//! `name,value,unit`, or a table in engineering units). See
//! `docs/cli.md`.

use std::io::Write;
use std::path::{Path, PathBuf};

use serde::Serialize;

use super::CliError;
use super::format::{OutputFormat, Table, write_csv, write_json};
use super::quantity_arg::{self, Hint, quantity};
use crate::handling::{HandlingCar, HandlingError, LoadState, WHEEL_NAMES};
use crate::setup::SetupOrigin;
use crate::setup::source::SourceMap;
use crate::units::{Acceleration, DEG_PER_RAD, STANDARD_GRAVITY, Velocity, dim, round_significant};

/// Arguments of `setupbench loads`.
#[derive(Debug, clap::Args)]
pub struct LoadsArgs {
    /// Setup file (TOML).
    pub file: PathBuf,
    /// Lateral acceleration, positive in a left turn, with its unit (1.5g, 14.7m/s2).
    #[arg(long, allow_hyphen_values = true, value_parser = quantity::<dim::Acceleration>(ACCELERATION))]
    pub ay: Acceleration,
    /// Longitudinal acceleration, negative braking (e.g. -1.0g).
    #[arg(long, allow_hyphen_values = true, default_value = "0g", value_parser = quantity::<dim::Acceleration>(ACCELERATION))]
    pub ax: Acceleration,
    /// Speed for the aero downforce (e.g. 20m/s, 120km/h).
    #[arg(long, default_value = "0m/s", value_parser = quantity::<dim::Velocity>(quantity_arg::SPEED))]
    pub speed: Velocity,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Table)]
    pub format: OutputFormat,
}

/// A car's acceleration: g first, 0.01 g to 5 g.
const ACCELERATION: Hint = Hint::new(&["g"], 0.098, 49.0);

/// Read a setup and build its handling model; tyre file problems are
/// located at the setup's line. Warnings go to stderr.
pub(super) fn handling_car(path: &Path) -> Result<HandlingCar, CliError> {
    let setup = super::load_resolved(path)?;
    let car = HandlingCar::from_setup(&setup, &SetupOrigin::File(path.to_path_buf())).map_err(|e| locate(path, e))?;
    for w in &car.warnings {
        eprintln!("setupbench: warning: {}: {w}", path.display());
    }
    Ok(car)
}

/// A handling error as bad input naming the setup file and line.
pub(super) fn locate(path: &Path, e: HandlingError) -> CliError {
    let field = match &e {
        HandlingError::TyreFile { field, .. } | HandlingError::MissingTyre { field, .. } => Some(field.clone()),
        _ => None,
    };
    let line = field.and_then(|f| {
        let text = std::fs::read_to_string(path).ok()?;
        SourceMap::new(&text).line_of_path(&f)
    });
    match line {
        Some(line) => CliError::bad(format!("{}:{line}: {e}", path.display())),
        None => CliError::bad(format!("{}: {e}", path.display())),
    }
}

#[derive(Serialize)]
struct LoadsJson<'a> {
    car: &'a str,
    #[serde(flatten)]
    state: &'a LoadState,
    /// Wheel loads by name [N].
    wheels: std::collections::BTreeMap<&'static str, f64>,
    /// Sum of the wheel loads [N].
    total_load: f64,
}

/// Run `setupbench loads`.
pub fn run(args: &LoadsArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let (ay, ax, speed) = (args.ay.si(), args.ax.si(), args.speed.si());
    if speed < 0.0 {
        return Err(CliError::bad(format!("--speed {}: must not be negative", args.speed)));
    }
    let car = handling_car(&args.file)?;
    let s = car.load_state(ay, ax, speed);
    match args.format {
        OutputFormat::Json => write_json(
            out,
            &LoadsJson {
                car: &car.name,
                state: &s,
                wheels: s.wheel_rows().collect(),
                total_load: s.wheel_loads.iter().sum(),
            },
        ),
        OutputFormat::Csv => write_csv(
            out,
            &["name", "value", "unit"],
            rows(&s).into_iter().map(|(n, v, u)| vec![n, format!("{}", round_significant(v, 12)), u.to_string()]),
        ),
        OutputFormat::Table => {
            writeln!(out, "{}  ({})", car.name, args.file.display())?;
            writeln!(
                out,
                "a_y {:.3} g, a_x {:.3} g, speed {:.1} m/s\n",
                ay / STANDARD_GRAVITY,
                ax / STANDARD_GRAVITY,
                speed
            )?;
            out.write_all(load_tables(&s).as_bytes())?;
            Ok(())
        }
    }
}

/// Flat `(name, SI value, SI unit)` rows of a load state (CSV).
fn rows(s: &LoadState) -> Vec<(String, f64, &'static str)> {
    let mut r: Vec<(String, f64, &'static str)> = Vec::new();
    for (name, load) in s.wheel_rows() {
        r.push((format!("load_{name}"), load, "N"));
    }
    for (axle, t) in [("front", &s.front_lateral), ("rear", &s.rear_lateral)] {
        for (part, v) in
            [("unsprung", t.unsprung), ("geometric", t.geometric), ("elastic", t.elastic), ("total", t.total)]
        {
            r.push((format!("{axle}_lateral_{part}"), v, "N"));
        }
    }
    r.push(("longitudinal_transfer".into(), s.longitudinal_transfer, "N"));
    r.push(("downforce_front".into(), s.downforce_front, "N"));
    r.push(("downforce_rear".into(), s.downforce_rear, "N"));
    r.push(("roll".into(), s.roll, "rad"));
    r.push(("pitch".into(), s.pitch, "rad"));
    for (name, c) in WHEEL_NAMES.iter().zip(s.camber) {
        r.push((format!("camber_{name}"), c, "rad"));
    }
    if let Some(a) = s.anti {
        r.push(("anti_front".into(), a.front, ""));
        r.push(("anti_rear".into(), a.rear, ""));
    }
    r
}

/// The load table and the transfer table, engineering units (the TUI's
/// load table shows the same rows).
pub fn load_tables(s: &LoadState) -> String {
    let mut wheels = Table::new(["wheel", "load [N]", "camber [deg]"]);
    for (i, (name, load)) in s.wheel_rows().enumerate() {
        wheels.row([name.to_string(), format!("{load:.1}"), format!("{:.3}", s.camber[i] * DEG_PER_RAD)]);
    }
    let mut transfer = Table::new(["lateral transfer [N]", "unsprung", "geometric", "elastic", "total"]);
    for (axle, t) in [("front", &s.front_lateral), ("rear", &s.rear_lateral)] {
        transfer.row([
            axle.to_string(),
            format!("{:.1}", t.unsprung),
            format!("{:.1}", t.geometric),
            format!("{:.1}", t.elastic),
            format!("{:.1}", t.total),
        ]);
    }
    let mut car = Table::new(["car", "value"]);
    car.row(["longitudinal transfer to rear [N]".to_string(), format!("{:.1}", s.longitudinal_transfer)]);
    car.row(["downforce front [N]".to_string(), format!("{:.1}", s.downforce_front)]);
    car.row(["downforce rear [N]".to_string(), format!("{:.1}", s.downforce_rear)]);
    car.row(["roll (leaning right +) [deg]".to_string(), format!("{:.3}", s.roll * DEG_PER_RAD)]);
    car.row(["pitch (nose down +) [deg]".to_string(), format!("{:.3}", s.pitch * DEG_PER_RAD)]);
    if let Some(a) = s.anti {
        car.row(["anti front [%]".to_string(), format!("{:.1}", a.front * 100.0)]);
        car.row(["anti rear [%]".to_string(), format!("{:.1}", a.rear * 100.0)]);
    }
    let lift = if s.wheel_lift { "\n(a negative load: that wheel has lifted)\n" } else { "" };
    format!("{}\n{}\n{}{lift}", wheels.render(), transfer.render(), car.render())
}
