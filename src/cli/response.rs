//! `setupbench response FILE`: frequency responses of the ride model and
//! the spectral RMS estimates on an ISO 8608 road at a speed.

use crate::work_bounds;
use std::io::Write;
use std::path::PathBuf;

use serde_json::{Value, json};

use super::CliError;
use super::format::{OutputFormat, write_csv, write_json};
use super::simulate::metrics_table;
use super::vehicle_args::{AxleArg, ModelArg, RoadChoice, metrics_json, speed};
use crate::dynamics::frf::road_gain_curves;
use crate::dynamics::scenario::{RoadRun, spectral_run};
use crate::dynamics::spectral::log_grid;
use crate::road::FrequencyBand;

/// Arguments of `setupbench response`.
#[derive(Debug, clap::Args)]
pub struct ResponseArgs {
    /// Setup file (TOML).
    pub file: PathBuf,
    #[command(flatten)]
    pub road: RoadChoice,
    /// Forward speed, with its unit (60km/h); sets the wheelbase delay and the road's temporal PSD.
    #[arg(long, default_value = "60km/h")]
    pub speed: String,
    /// Ride model.
    #[arg(long, value_enum, default_value_t = ModelArg::Full)]
    pub model: ModelArg,
    /// Axle of the quarter car.
    #[arg(long, value_enum, default_value_t = AxleArg::Front)]
    pub axle: AxleArg,
    /// Lowest and highest frequency of the FRF table [Hz].
    #[arg(long, default_value = "0.5:30")]
    pub frequencies: String,
    /// Number of frequencies of the FRF table (log spaced).
    #[arg(long, default_value_t = 200)]
    pub points: usize,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Table)]
    pub format: OutputFormat,
}

/// Run `setupbench response`.
pub fn run(args: &ResponseArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let setup = super::load_resolved(&args.file)?;
    let v = speed(&args.speed)?;
    let (lo, hi) = args
        .frequencies
        .split_once(':')
        .and_then(|(a, b)| Some((a.trim().parse::<f64>().ok()?, b.trim().parse::<f64>().ok()?)))
        .filter(|(a, b)| *a > 0.0 && b > a && b.is_finite())
        .ok_or_else(|| {
            CliError::bad(format!("--frequencies {}: give LOW:HIGH in Hz, 0 < LOW < HIGH", args.frequencies))
        })?;
    let run = RoadRun { psd: args.road.psd()?, band: FrequencyBand::ISO, speed: v, length: 0.0, dx: 0.05, seed: 0 };
    let (model, metrics) = spectral_run(&setup, args.model.into(), args.axle == AxleArg::Front, &run)?;
    let points = work_bounds::check(
        "--points",
        args.points as f64,
        work_bounds::FREQUENCY_POINTS,
        "ask for fewer frequencies (log spaced, 200 by default)",
    )
    .map_err(CliError::bad)?;
    let freqs = log_grid(lo, hi, points.max(2));
    let curves = road_gain_curves(&model, v, &freqs);
    match args.format {
        OutputFormat::Json => {
            let mut frf = serde_json::Map::new();
            frf.insert("frequency".into(), json!(freqs));
            for c in &curves {
                frf.insert(c.name.clone(), json!(c.magnitude));
            }
            let mut map = metrics_json(&metrics);
            map.insert("frf".into(), Value::Object(frf));
            write_json(out, &Value::Object(map))
        }
        OutputFormat::Csv => {
            let mut header = vec!["frequency".to_string()];
            header.extend(curves.iter().map(|c| c.name.clone()));
            let header: Vec<&str> = header.iter().map(String::as_str).collect();
            let rows = (0..freqs.len()).map(|k| {
                let mut row = vec![freqs[k].to_string()];
                row.extend(curves.iter().map(|c| c.magnitude[k].to_string()));
                row
            });
            write_csv(out, &header, rows)
        }
        OutputFormat::Table => {
            writeln!(out, "{}: {:?} car, spectral estimates at {:.1} km/h\n", setup.car.name, model.kind, v * 3.6)?;
            out.write_all(metrics_table(&metrics).as_bytes())?;
            Ok(())
        }
    }
}
