//! `setupbench simulate FILE`: time-domain ride simulation on a generated
//! ISO 8608 road (or every road of a scenario file).

use std::io::Write;
use std::ops::ControlFlow;
use std::path::{Path, PathBuf};

use serde_json::{Value, json};

use super::CliError;
use super::format::{OutputFormat, Table, write_json};
use super::vehicle_args::{AxleArg, ModelArg, RoadChoice, metrics_json, quarter_car_json, speed};
use crate::dynamics::ModelKind;
use crate::dynamics::metrics::RideMetrics;
use crate::dynamics::model::RideModel;
use crate::dynamics::scenario::{RoadRun, RunError, road_profile, time_run_observed};
use crate::dynamics::scenario_file::{NamedRun, parse_scenario};
use crate::dynamics::time_domain::{RunSummary, Step, StepObserver};
use crate::road::{FrequencyBand, Profile};

use super::quantity_arg::{self, quantity};
use crate::units::{Length, dim};

/// Arguments of `setupbench simulate`.
#[derive(Debug, clap::Args)]
pub struct SimulateArgs {
    /// Setup file (TOML).
    pub file: PathBuf,
    #[command(flatten)]
    pub road: RoadChoice,
    /// Forward speed, with its unit (60km/h, 16.7m/s).
    #[arg(long, default_value = "60km/h")]
    pub speed: String,
    /// Road length, with its unit (500m).
    #[arg(long, default_value = "500m", value_parser = quantity::<dim::Length>(quantity_arg::ROAD_LENGTH))]
    pub length: Length,
    /// Road sample spacing, with its unit (0.05m, 50mm).
    #[arg(long, default_value = "0.05m", value_parser = quantity::<dim::Length>(quantity_arg::ROAD_STEP))]
    pub dx: Length,
    /// Seed of the road's random phases.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Ride model.
    #[arg(long, value_enum, default_value_t = ModelArg::Full)]
    pub model: ModelArg,
    /// Axle of the quarter car.
    #[arg(long, value_enum, default_value_t = AxleArg::Front)]
    pub axle: AxleArg,
    /// Run every road of a scenario file instead of one road.
    #[arg(long, conflicts_with_all = ["road_class", "gd0", "gd0_omega"])]
    pub scenario: Option<PathBuf>,
    /// Drive a measured profile from CSV (`x,z` or `x,z_left,z_right`, metres) instead of a generated road.
    #[arg(long = "road-csv", value_name = "FILE.csv", conflicts_with_all = ["road_class", "gd0", "gd0_omega", "scenario"])]
    pub road_csv: Option<PathBuf>,
    /// Write the time histories as CSV.
    #[arg(long = "time-series", value_name = "OUT.csv")]
    pub time_series: Option<PathBuf>,
    /// Replace the --time-series file if it exists.
    #[arg(long)]
    pub force: bool,
    /// Output format (table or json).
    #[arg(long, value_enum, default_value_t = OutputFormat::Table)]
    pub format: OutputFormat,
}

impl From<RunError> for CliError {
    fn from(e: RunError) -> Self {
        CliError::BadInput(e.to_string())
    }
}

/// The runs the arguments ask for.
pub fn runs(
    args_road: &RoadChoice,
    scenario: Option<&PathBuf>,
    speed_text: &str,
    length_m: f64,
    dx: f64,
    seed: u64,
) -> Result<Vec<NamedRun>, CliError> {
    if let Some(path) = scenario {
        let text = std::fs::read_to_string(path).map_err(|e| CliError::bad(format!("{}: {e}", path.display())))?;
        return parse_scenario(&text, &path.display().to_string()).map_err(CliError::bad);
    }
    let psd = args_road.psd()?;
    let run = RoadRun { psd, band: FrequencyBand::ISO, speed: speed(speed_text)?, length: length_m, dx, seed };
    Ok(vec![NamedRun { name: format!("class {} road", psd.class().letter()), weight: 1.0, run }])
}

/// Run `setupbench simulate`.
pub fn run(args: &SimulateArgs, out: &mut dyn Write) -> Result<(), CliError> {
    if let Some(path) = &args.time_series {
        super::refuse_existing(path, args.force)?;
    }
    let setup = super::load_resolved(&args.file)?;
    let kind: ModelKind = args.model.into();
    let front = args.axle == AxleArg::Front;
    let time_series = args.time_series.as_deref().map(|path| (path, args.force));
    if let Some(csv) = &args.road_csv {
        let profile = crate::road::csv_import::read_profile_csv(csv)?;
        let v = speed(&args.speed)?;
        let (model, summary, m) =
            observed_run(time_series, |observer| time_run_observed(&setup, kind, front, &profile, v, observer))?;
        let run = RoadRun {
            psd: crate::road::RoadPsd { gd_n0: f64::NAN, w: f64::NAN },
            band: FrequencyBand::ISO,
            speed: v,
            length: profile.length(),
            dx: profile.dx(),
            seed: 0,
        };
        let named = NamedRun { name: csv.display().to_string(), weight: 1.0, run };
        return match args.format {
            OutputFormat::Json => write_json(out, &run_json(&named, &model, &summary, &m, kind)),
            _ => {
                writeln!(out, "{}: {:?} car on {} at {:.1} km/h\n", setup.car.name, kind, named.name, v * 3.6)?;
                out.write_all(metrics_table(&m).as_bytes())?;
                Ok(())
            }
        };
    }
    let list = runs(&args.road, args.scenario.as_ref(), &args.speed, args.length.si(), args.dx.si(), args.seed)?;
    let mut results = Vec::with_capacity(list.len());
    // The time series is the first run's, and that run is made last: its
    // file is saved only once every other run has succeeded, so a run that
    // fails leaves no file (and an existing one untouched).
    for index in (1..list.len()).chain([0]) {
        let named = &list[index];
        let profile: Profile = road_profile(&setup, kind, &named.run)?;
        let series = if index == 0 { time_series } else { None };
        let (model, summary, metrics) = observed_run(series, |observer| {
            time_run_observed(&setup, kind, front, &profile, named.run.speed, observer)
        })?;
        results.push((named, model, summary, metrics));
    }
    // Back into the order of the runs.
    results.rotate_right(1);
    match args.format {
        OutputFormat::Json => {
            let objects: Vec<Value> = results.iter().map(|(n, model, h, m)| run_json(n, model, h, m, kind)).collect();
            if args.scenario.is_some() {
                write_json(out, &json!({ "runs": objects }))
            } else {
                write_json(out, &objects[0])
            }
        }
        OutputFormat::Table | OutputFormat::Csv => {
            writeln!(out, "{}: {:?} car, time domain\n", setup.car.name, kind)?;
            for (named, _, _, m) in &results {
                writeln!(
                    out,
                    "{} at {:.1} km/h, {:.0} m, seed {}",
                    named.name,
                    named.run.speed * 3.6,
                    named.run.length,
                    named.run.seed
                )?;
                out.write_all(metrics_table(m).as_bytes())?;
                writeln!(out)?;
            }
            Ok(())
        }
    }
}

/// Make a run with `run`, its time series streamed to `time_series`
/// (path, overwrite) as it is made when asked for: written atomically, so
/// a run that fails leaves no file (and an existing one untouched). The
/// run steps on its own thread and hands blocks of steps to this one,
/// which formats and writes them: the two overlap, and memory holds only
/// the blocks in flight.
fn observed_run<T: Send>(
    time_series: Option<(&Path, bool)>,
    run: impl FnOnce(&mut dyn StepObserver) -> Result<T, RunError> + Send,
) -> Result<T, CliError> {
    let Some((path, force)) = time_series else {
        return Ok(run(&mut ())?);
    };
    let mut outcome = None;
    let written = crate::atomic_write::write_atomic_with(path, force, |out| {
        let (sender, receiver) = std::sync::mpsc::sync_channel(BLOCKS_IN_FLIGHT);
        std::thread::scope(|scope| {
            let stepping = scope.spawn(move || run(&mut StepBlocks { sender, stride: 0, block: Vec::new() }));
            let written = write_blocks(out, &receiver);
            // A write error drops the receiver, which stops the run at its next block.
            drop(receiver);
            let result = stepping.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic));
            let failed = result.is_err();
            outcome = Some(result);
            match written {
                Err(e) => Err(e),
                Ok(()) if failed => Err(std::io::Error::other("the run failed")),
                Ok(()) => Ok(()),
            }
        })
    });
    match (outcome, written) {
        (Some(Err(e)), _) => Err(e.into()),
        (_, Err(e)) => Err(super::output_error("--time-series", path, &e)),
        (Some(Ok(value)), Ok(())) => Ok(value),
        (None, Ok(())) => unreachable!("the writer ran the run"),
    }
}

/// Steps a block holds, and blocks queued between the run and the writer.
const BLOCK_STEPS: usize = 4096;
const BLOCKS_IN_FLIGHT: usize = 2;

/// What the run's thread sends the writer.
enum TimeSeriesBlock {
    /// The CSV header line and the numbers a row has.
    Header(String, usize),
    /// Rows of numbers, a row after the other.
    Rows(Vec<f64>),
}

/// The observer on the run's thread: each step's numbers, in the order of
/// the time series' columns, gathered into blocks and sent.
struct StepBlocks {
    sender: std::sync::mpsc::SyncSender<TimeSeriesBlock>,
    /// Numbers a row has.
    stride: usize,
    block: Vec<f64>,
}

impl StepBlocks {
    fn send(&mut self, block: TimeSeriesBlock) -> ControlFlow<()> {
        match self.sender.send(block) {
            Ok(()) => ControlFlow::Continue(()),
            Err(_) => ControlFlow::Break(()),
        }
    }
}

impl StepObserver for StepBlocks {
    fn start(&mut self, model: &RideModel, _dt: f64, _steps: usize) {
        let mut header = String::from("t,body_accel,pitch_accel,roll_accel");
        for c in &model.corners {
            header.push_str(&format!(",travel_{0},tyre_load_{0}", c.name));
        }
        header.push('\n');
        self.stride = 4 + 2 * model.corners.len();
        self.block = Vec::with_capacity(BLOCK_STEPS * self.stride);
        let _ = self.send(TimeSeriesBlock::Header(header, self.stride));
    }

    fn step(&mut self, step: &Step) -> ControlFlow<()> {
        self.block.extend_from_slice(&[step.t, step.body_accel, step.pitch_accel, step.roll_accel]);
        for (travel, load) in step.travel.iter().zip(step.tyre_load) {
            self.block.extend_from_slice(&[*travel, *load]);
        }
        if self.block.len() < BLOCK_STEPS * self.stride {
            return ControlFlow::Continue(());
        }
        let full = std::mem::replace(&mut self.block, Vec::with_capacity(BLOCK_STEPS * self.stride));
        self.send(TimeSeriesBlock::Rows(full))
    }

    /// The last, partly filled block.
    fn end(&mut self, _summary: &RunSummary) {
        if !self.block.is_empty() {
            let rest = std::mem::take(&mut self.block);
            let _ = self.send(TimeSeriesBlock::Rows(rest));
        }
    }
}

/// Write the time series as its blocks arrive: the header, then a row per
/// step, `t,body_accel,pitch_accel,roll_accel` and `travel_<corner>,tyre_load_<corner>`
/// per corner (SI: s, m/s^2, rad/s^2, m, N), numbers as Rust's `{}`.
fn write_blocks(out: &mut dyn Write, receiver: &std::sync::mpsc::Receiver<TimeSeriesBlock>) -> std::io::Result<()> {
    let mut stride = 1;
    let mut text = Vec::new();
    for block in receiver {
        match block {
            TimeSeriesBlock::Header(header, numbers) => {
                stride = numbers;
                out.write_all(header.as_bytes())?;
            }
            TimeSeriesBlock::Rows(values) => {
                text.clear();
                for row in values.chunks(stride) {
                    for (i, value) in row.iter().enumerate() {
                        if i > 0 {
                            text.push(b',');
                        }
                        crate::number_text::push_shortest(&mut text, *value);
                    }
                    text.push(b'\n');
                }
                out.write_all(&text)?;
            }
        }
    }
    Ok(())
}

fn run_json(named: &NamedRun, model: &RideModel, summary: &RunSummary, m: &RideMetrics, kind: ModelKind) -> Value {
    let mut map = metrics_json(m);
    map.insert("name".into(), json!(named.name));
    map.insert("speed".into(), json!(named.run.speed));
    map.insert("time_step".into(), json!(summary.dt));
    map.insert("unconverged_steps".into(), json!(summary.unconverged_steps));
    if kind == ModelKind::Quarter {
        map.insert("quarter_car".into(), quarter_car_json(model));
    }
    Value::Object(map)
}

/// The metrics as a table in engineering units.
pub fn metrics_table(m: &RideMetrics) -> String {
    let mut body = Table::new(["body", "value"]);
    body.row(["vertical accel RMS [m/s^2]".to_string(), format!("{:.4}", m.body_accel_rms)]);
    if let Some(p) = m.body_accel_peak {
        body.row(["vertical accel peak [m/s^2]".to_string(), format!("{p:.4}")]);
    }
    body.row(["vertical accel Wk RMS [m/s^2]".to_string(), format!("{:.4}", m.body_accel_weighted_rms)]);
    body.row(["pitch accel RMS [rad/s^2]".to_string(), format!("{:.4}", m.pitch_accel_rms)]);
    body.row(["roll accel RMS [rad/s^2]".to_string(), format!("{:.4}", m.roll_accel_rms)]);
    let mut corners =
        Table::new(["corner", "travel RMS [mm]", "travel max [mm]", "tyre load RMS / static", "below 10 % load [%]"]);
    for c in &m.corners {
        corners.row([
            c.name.clone(),
            format!("{:.2}", c.travel_rms * 1e3),
            c.travel_max.map_or("-".to_string(), |t| format!("{:.2}", t * 1e3)),
            format!("{:.4}", c.tyre_load_rms_ratio),
            format!("{:.2}", c.lift_off_fraction * 100.0),
        ]);
    }
    format!("{}{}", body.render(), corners.render())
}
