//! `setupbench ride FILE`: every static ride quantity of a setup, as a
//! table in engineering units, JSON (SI) or CSV (`section,name,value,unit`, SI).

use std::io::Write;
use std::path::PathBuf;

use super::CliError;
use super::format::{OutputFormat, Table, write_csv, write_json};
use crate::ride::quantities::{axle_quantities, car_quantities, display_value, label_with_unit};
use crate::ride::{RideReport, ride_report};
use crate::setup::{Setup, TyreRateSource};
use crate::units::round_significant;

/// Arguments of `setupbench ride`.
#[derive(Debug, clap::Args)]
pub struct RideArgs {
    /// Setup file (TOML).
    pub file: PathBuf,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Table)]
    pub format: OutputFormat,
}

/// Run `setupbench ride`.
pub fn run(args: &RideArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let setup = super::load_resolved(&args.file)?;
    let report = ride_report(&setup)?;
    match args.format {
        OutputFormat::Json => write_json(out, &report),
        OutputFormat::Csv => write_ride_csv(out, &setup, &report),
        OutputFormat::Table => {
            writeln!(out, "{}  ({})\n", setup.car.name, args.file.display())?;
            out.write_all(ride_tables(&setup, &report).as_bytes())?;
            Ok(())
        }
    }
}

/// The per-axle and whole-car tables of a report.
pub fn ride_tables(setup: &Setup, report: &RideReport) -> String {
    let mut axle = Table::new(["per wheel / per axle", "front", "rear"]);
    for q in axle_quantities(report, &setup.targets) {
        axle.row([
            label_with_unit(q.label, q.dimension),
            display_value(q.front, q.dimension, q.status[0]),
            display_value(q.rear, q.dimension, q.status[1]),
        ]);
    }
    let mut car = Table::new(["car", "value"]);
    for q in car_quantities(report, &setup.targets) {
        car.row([label_with_unit(q.label, q.dimension), display_value(q.value, q.dimension, q.status)]);
    }
    let mut notes = String::from("(! = outside the setup's target band)\n");
    for (name, a) in [("front", &setup.front), ("rear", &setup.rear)] {
        if let (TyreRateSource::TyreFile, Some(file)) = (a.tyre_rate_source, &a.tyre_file) {
            notes.push_str(&format!("({name} tyre rate: VERTICAL_STIFFNESS of {file})\n"));
        }
    }
    format!("{}\n{}\n{notes}", axle.render(), car.render())
}

fn write_ride_csv(out: &mut dyn Write, setup: &Setup, report: &RideReport) -> Result<(), CliError> {
    let mut rows = Vec::new();
    let cell = |v: f64| format!("{}", round_significant(v, 12));
    for q in axle_quantities(report, &setup.targets) {
        for (section, value) in [("front", q.front), ("rear", q.rear)] {
            rows.push(vec![section.to_string(), q.key.to_string(), cell(value), q.dimension.si_unit().to_string()]);
        }
    }
    for q in car_quantities(report, &setup.targets) {
        let unit = if q.key.ends_with("_deg_per_g") { "deg/g" } else { q.dimension.si_unit() };
        rows.push(vec!["car".to_string(), q.key.to_string(), cell(q.value), unit.to_string()]);
    }
    write_csv(out, &["section", "name", "value", "unit"], rows)
}
