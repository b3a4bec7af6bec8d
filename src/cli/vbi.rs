//! `setupbench vbi CONFIG`: a vehicle crossing a bridge (thesis chapter 2).
//! Flags override the config; JSON keys and CSV columns are documented in
//! `docs/cli.md`.

use std::io::Write;
use std::path::PathBuf;

use serde::Serialize;

use super::format::{Table, write_csv, write_json};
use super::quantity_arg::{self, Hint, Range, parse_flag, quantity, range};
use super::{CliError, OutputFormat};
use crate::bridge::BridgeError;
use crate::bridge::config::{LoadedConfig, Scenario, load_config, parse_road_class};
use crate::bridge::outputs::{RunComparison, SpeedPoint, VbiRun, VbiSummary, compare, run, speed_sweep};
use crate::bridge::vehicles::{Vehicle, VehicleKind};
use crate::units::{Dimension, FlexuralRigidity, Force, Length, Mass, MassPerLength, Stiffness, Velocity, dim};

/// Arguments of `setupbench vbi`.
#[derive(Debug, clap::Args)]
pub struct VbiArgs {
    /// The run description (TOML), e.g. setups/vbi_table_2_3.toml.
    pub config: PathBuf,
    /// Vehicle: force, sprung-mass, one-wheel, two-wheel, or setup:FILE (half car of a setup).
    #[arg(long)]
    pub vehicle: Option<String>,
    /// Speed, with its unit, e.g. 100km/h.
    #[arg(long, allow_hyphen_values = true, value_parser = quantity::<dim::Velocity>(quantity_arg::SPEED))]
    pub speed: Option<Velocity>,
    /// ISO 8608 road class A..H, or none (smooth).
    #[arg(long = "road-class")]
    pub road_class: Option<String>,
    /// Seed of the road's random phases.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Gravity (vehicle weight and bridge self-weight): on or off.
    #[arg(long, value_parser = ["on", "off"])]
    pub gravity: Option<String>,
    /// Bridge span, with its unit (30m; 1 m to 10 km).
    #[arg(long = "bridge-length", allow_hyphen_values = true, value_parser = quantity::<dim::Length>(quantity_arg::ROAD_LENGTH))]
    pub bridge_length: Option<Length>,
    /// Bridge EI, with its unit ("2.5e12 N m^2"; 1e3 to 1e21 N m^2).
    #[arg(long = "bridge-ei", allow_hyphen_values = true, value_parser = quantity::<dim::FlexuralRigidity>(Hint::NONE))]
    pub bridge_ei: Option<FlexuralRigidity>,
    /// Bridge mass per length, with its unit (5000kg/m; 1 to 1e6 kg/m).
    #[arg(long = "bridge-mass-per-length", allow_hyphen_values = true, value_parser = quantity::<dim::MassPerLength>(Hint::NONE))]
    pub bridge_mass_per_length: Option<MassPerLength>,
    /// Bridge damping ratio at both Rayleigh modes [-].
    #[arg(long = "bridge-damping", allow_hyphen_values = true)]
    pub bridge_damping: Option<f64>,
    /// Moving force (vehicle force), with its unit (100kN).
    #[arg(long = "moving-force", allow_hyphen_values = true, value_parser = quantity::<dim::Force>(quantity_arg::WHEEL_FORCE))]
    pub moving_force: Option<Force>,
    /// Sprung mass (vehicle sprung-mass), with its unit (5750kg).
    #[arg(long = "vehicle-mass", allow_hyphen_values = true, value_parser = quantity::<dim::Mass>(Hint::NONE))]
    pub vehicle_mass: Option<Mass>,
    /// Sprung-mass stiffness (vehicle sprung-mass), with its unit (1595kN/m).
    #[arg(long = "vehicle-stiffness", allow_hyphen_values = true, value_parser = quantity::<dim::Stiffness>(Hint::NONE))]
    pub vehicle_stiffness: Option<Stiffness>,
    /// Number of beam elements.
    #[arg(long)]
    pub elements: Option<usize>,
    /// Write the time histories to this CSV file.
    #[arg(long = "time-series")]
    pub time_series: Option<PathBuf>,
    /// Replace the --time-series file if it exists (`--overwrite`, the
    /// older name, also works).
    #[arg(long, visible_alias = "overwrite")]
    pub force: bool,
    /// Speed sweep FROM:TO:STEP with a unit, e.g. 20:200:10km/h: DAF and maxima against speed.
    #[arg(long = "sweep-speed", conflicts_with = "compare", value_parser = range::<dim::Velocity>(quantity_arg::SPEED))]
    pub sweep_speed: Option<Range<dim::Velocity>>,
    /// Thesis comparisons: vehicles (one-wheel vs two-wheel, Figs. 2.38-2.40), gravity (on vs off),
    /// classes (road.classes of the config), ei:LIST (e.g. ei:1e11,2.5e12,1e13 N m^2).
    #[arg(long)]
    pub compare: Option<String>,
    /// Output format: table (engineering units), json (SI) or csv.
    #[arg(long, value_enum, default_value_t = OutputFormat::Table)]
    pub format: OutputFormat,
}

impl From<BridgeError> for CliError {
    fn from(e: BridgeError) -> Self {
        match e {
            BridgeError::Singular { .. } => CliError::Internal(e.to_string()),
            _ => CliError::BadInput(e.to_string()),
        }
    }
}

fn vehicle_kind(text: &str) -> Result<(VehicleKind, Option<PathBuf>), CliError> {
    Ok(match text {
        "force" => (VehicleKind::Force, None),
        "sprung-mass" => (VehicleKind::SprungMass, None),
        "one-wheel" => (VehicleKind::OneWheel, None),
        "two-wheel" => (VehicleKind::TwoWheel, None),
        _ => match text.strip_prefix("setup:") {
            Some(file) if !file.is_empty() => (VehicleKind::Setup, Some(PathBuf::from(file))),
            _ => {
                return Err(CliError::bad(format!(
                    "--vehicle `{text}`: use force, sprung-mass, one-wheel, two-wheel or setup:FILE"
                )));
            }
        },
    })
}

/// Apply the flags to the config; returns the vehicle's setup file from `--vehicle setup:FILE`.
fn apply_flags(args: &VbiArgs, loaded: &mut LoadedConfig) -> Result<Option<PathBuf>, CliError> {
    let mut setup_file = None;
    if let Some(v) = &args.vehicle {
        let (kind, file) = vehicle_kind(v)?;
        loaded.config.run.vehicle = kind;
        setup_file = file;
    }
    let mut marks: Vec<(&str, &str)> = Vec::new();
    let c = &mut loaded.config;
    if let Some(s) = args.speed {
        c.run.speed = s;
        marks.push(("run.speed", "--speed"));
    }
    if let Some(class) = &args.road_class {
        parse_road_class(class).map_err(|allowed| CliError::bad(format!("--road-class `{class}`: use {allowed}")))?;
        c.road.class = class.clone();
    }
    if let Some(seed) = args.seed {
        c.road.seed = seed;
    }
    if let Some(g) = &args.gravity {
        c.run.gravity = g == "on";
    }
    if let Some(s) = args.bridge_length {
        c.bridge.length = s;
        marks.push(("bridge.length", "--bridge-length"));
    }
    if let Some(s) = args.bridge_ei {
        c.bridge.flexural_rigidity = s;
        marks.push(("bridge.flexural_rigidity", "--bridge-ei"));
    }
    if let Some(s) = args.bridge_mass_per_length {
        c.bridge.mass_per_length = s;
        marks.push(("bridge.mass_per_length", "--bridge-mass-per-length"));
    }
    if let Some(z) = args.bridge_damping {
        c.bridge.damping_ratio = z;
        marks.push(("bridge.damping_ratio", "--bridge-damping"));
    }
    if let Some(n) = args.elements {
        c.bridge.elements = n;
        marks.push(("bridge.elements", "--elements"));
    }
    if let Some(force) = args.moving_force {
        c.vehicles.force = Some(crate::bridge::config::ForceConfig { force });
        marks.push(("vehicles.force.force", "--moving-force"));
    }
    if args.vehicle_mass.is_some() || args.vehicle_stiffness.is_some() {
        let mut s = c.vehicles.sprung_mass.clone().ok_or_else(|| {
            CliError::bad("--vehicle-mass/--vehicle-stiffness: the config has no [vehicles.sprung_mass] table")
        })?;
        if let Some(m) = args.vehicle_mass {
            s.mass = m;
            marks.push(("vehicles.sprung_mass.mass", "--vehicle-mass"));
        }
        if let Some(k) = args.vehicle_stiffness {
            s.stiffness = k;
            marks.push(("vehicles.sprung_mass.stiffness", "--vehicle-stiffness"));
        }
        c.vehicles.sprung_mass = Some(s);
    }
    if args.road_class.is_some() {
        marks.push(("road.class", "--road-class"));
    }
    for (field, flag) in marks {
        loaded.mark_overridden(field, flag);
    }
    Ok(setup_file)
}

fn build_vehicle(loaded: &LoadedConfig, setup_file: &Option<PathBuf>) -> Result<Vehicle, CliError> {
    match setup_file {
        Some(file) => {
            let setup = super::load_resolved(file)?;
            Ok(Vehicle::from_setup(&setup)?)
        }
        None => Ok(loaded.vehicle(&loaded.config.run.vehicle)?),
    }
}

/// Run `setupbench vbi`.
pub fn run_vbi(args: &VbiArgs, out: &mut dyn Write) -> Result<(), CliError> {
    if let Some(path) = &args.time_series {
        super::refuse_existing_flag(path, args.force, "--force")?;
    }
    let mut loaded = load_config(&args.config)?;
    let setup_file = apply_flags(args, &mut loaded)?;
    let vehicle = build_vehicle(&loaded, &setup_file)?;
    let scenario = loaded.scenario_with(vehicle, loaded.road_class()?)?;
    if let Some(spec) = &args.sweep_speed {
        let speeds = spec.si().to_vec();
        if speeds.first().is_some_and(|v| *v <= 0.0) {
            return Err(CliError::bad("--sweep-speed: need 0 < FROM; e.g. 20:200:10km/h"));
        }
        let points = speed_sweep(&scenario.bridge, &scenario.vehicle, &scenario.road, &scenario.crossing, &speeds)?;
        return write_sweep(&points, args.format, out);
    }
    if let Some(what) = &args.compare {
        return run_compare(what, args, &loaded, &setup_file, &scenario, out);
    }
    let result = run_scenario(&scenario)?;
    if let Some(path) = &args.time_series {
        write_time_series(path, &result, args.force)?;
    }
    write_summary(&result.summary, args.format, out)
}

fn run_scenario(s: &Scenario) -> Result<VbiRun, CliError> {
    Ok(run(&s.bridge, &s.vehicle, &s.road, &s.crossing)?)
}

/// `FROM:TO:STEP` speeds [m/s] (`20:200:10km/h`), through the CLI's one range parser.
fn write_summary(s: &VbiSummary, format: OutputFormat, out: &mut dyn Write) -> Result<(), CliError> {
    match format {
        OutputFormat::Json => write_json(out, s),
        OutputFormat::Csv => write_csv(out, &["name", "value", "unit"], summary_rows(s)),
        OutputFormat::Table => {
            let mut t = Table::new(["quantity", "value"]);
            let mm = |m: f64| format!("{:.4} mm", m * 1e3);
            t.row(["vehicle".to_string(), s.vehicle.clone()]);
            t.row(["speed".to_string(), format!("{:.1} km/h", s.speed * 3.6)]);
            t.row(["road class".to_string(), s.road_class.clone().unwrap_or_else(|| "none".into())]);
            let f: Vec<String> = s.bridge_frequencies.iter().map(|f| format!("{f:.2}")).collect();
            t.row(["bridge frequencies [Hz]".to_string(), f.join(", ")]);
            t.row(["static midspan deflection".to_string(), mm(s.static_midspan_deflection)]);
            t.row(["midspan displacement max".to_string(), mm(s.midspan_displacement_max)]);
            t.row(["midspan acceleration max".to_string(), format!("{:.4} m/s^2", s.midspan_acceleration_max)]);
            t.row(["DAF".to_string(), format!("{:.4}", s.daf)]);
            if let Some(a) = s.vehicle_body_accel_rms {
                t.row(["body acceleration RMS".to_string(), format!("{a:.4} m/s^2")]);
            }
            if let Some(a) = s.vehicle_pitch_accel_rms {
                t.row(["pitch acceleration RMS".to_string(), format!("{a:.4} rad/s^2")]);
            }
            t.row(["contact force min".to_string(), format!("{:.1} kN", s.contact_force_min / 1e3)]);
            if s.contact_lost {
                t.row(["contact".to_string(), "LOST (force below zero; the model keeps contact)".to_string()]);
            }
            t.row(["time step".to_string(), format!("{:.3} ms ({} steps)", s.time_step * 1e3, s.steps)]);
            write!(out, "{}", t.render())?;
            Ok(())
        }
    }
}

fn summary_rows(s: &VbiSummary) -> Vec<Vec<String>> {
    let mut rows = vec![
        vec!["speed".into(), s.speed.to_string(), "m/s".into()],
        vec!["static_midspan_deflection".into(), s.static_midspan_deflection.to_string(), "m".into()],
        vec!["midspan_displacement_max".into(), s.midspan_displacement_max.to_string(), "m".into()],
        vec!["midspan_acceleration_max".into(), s.midspan_acceleration_max.to_string(), "m/s^2".into()],
        vec!["daf".into(), s.daf.to_string(), "-".into()],
        vec!["contact_force_min".into(), s.contact_force_min.to_string(), "N".into()],
    ];
    for (i, f) in s.bridge_frequencies.iter().enumerate() {
        rows.push(vec![format!("bridge_frequency_{}", i + 1), f.to_string(), "Hz".into()]);
    }
    if let Some(a) = s.vehicle_body_accel_rms {
        rows.push(vec!["vehicle_body_accel_rms".into(), a.to_string(), "m/s^2".into()]);
    }
    if let Some(a) = s.vehicle_pitch_accel_rms {
        rows.push(vec!["vehicle_pitch_accel_rms".into(), a.to_string(), "rad/s^2".into()]);
    }
    rows
}

fn opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |v| v.to_string())
}

const SWEEP_COLUMNS: [&str; 7] = [
    "speed",
    "speed_parameter",
    "daf",
    "midspan_displacement_max",
    "midspan_acceleration_max",
    "vehicle_body_accel_rms",
    "contact_force_min",
];

fn write_sweep(points: &[SpeedPoint], format: OutputFormat, out: &mut dyn Write) -> Result<(), CliError> {
    match format {
        OutputFormat::Json => {
            #[derive(Serialize)]
            struct Sweep<'a> {
                sweep: &'a [SpeedPoint],
            }
            write_json(out, &Sweep { sweep: points })
        }
        OutputFormat::Csv => write_csv(
            out,
            &SWEEP_COLUMNS,
            points.iter().map(|p| {
                vec![
                    p.speed.to_string(),
                    p.speed_parameter.to_string(),
                    p.daf.to_string(),
                    p.midspan_displacement_max.to_string(),
                    p.midspan_acceleration_max.to_string(),
                    opt(p.vehicle_body_accel_rms),
                    p.contact_force_min.to_string(),
                ]
            }),
        ),
        OutputFormat::Table => {
            let mut t =
                Table::new(["speed [km/h]", "alpha", "DAF", "w max [mm]", "acc max [m/s^2]", "body RMS [m/s^2]"]);
            for p in points {
                t.row([
                    format!("{:.1}", p.speed * 3.6),
                    format!("{:.4}", p.speed_parameter),
                    format!("{:.4}", p.daf),
                    format!("{:.4}", p.midspan_displacement_max * 1e3),
                    format!("{:.4}", p.midspan_acceleration_max),
                    p.vehicle_body_accel_rms.map_or("-".into(), |a| format!("{a:.4}")),
                ]);
            }
            write!(out, "{}", t.render())?;
            Ok(())
        }
    }
}

/// One labelled run of a comparison.
#[derive(Serialize)]
struct Labelled {
    label: String,
    #[serde(flatten)]
    summary: VbiSummary,
}

#[derive(Serialize)]
struct Comparison {
    compare: String,
    runs: Vec<Labelled>,
    /// Present for `vehicles`: one-wheel (reference) vs two-wheel.
    #[serde(skip_serializing_if = "Option::is_none")]
    relative_error: Option<RunComparisonSummary>,
}

#[derive(Serialize)]
struct RunComparisonSummary {
    displacement_relative_error: f64,
    acceleration_relative_error: f64,
    daf_relative_error: f64,
}

impl From<&RunComparison> for RunComparisonSummary {
    fn from(c: &RunComparison) -> Self {
        RunComparisonSummary {
            displacement_relative_error: c.displacement_relative_error,
            acceleration_relative_error: c.acceleration_relative_error,
            daf_relative_error: c.daf_relative_error,
        }
    }
}

fn run_compare(
    what: &str,
    args: &VbiArgs,
    loaded: &LoadedConfig,
    setup_file: &Option<PathBuf>,
    base: &Scenario,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let class = loaded.road_class()?;
    let mut runs: Vec<(String, VbiRun)> = Vec::new();
    let mut relative = None;
    match what {
        "vehicles" => {
            let one = loaded.scenario_with(loaded.vehicle(&VehicleKind::OneWheel)?, class)?;
            let mut two = loaded.scenario_with(loaded.vehicle(&VehicleKind::TwoWheel)?, class)?;
            // Same time step for both so the histories compare sample by sample.
            let dt = crate::bridge::coupled::time_step(&one.bridge, &one.vehicle, &one.road, &one.crossing)
                .min(crate::bridge::coupled::time_step(&two.bridge, &two.vehicle, &two.road, &two.crossing));
            let mut one = one;
            one.crossing.time_step = Some(dt);
            two.crossing.time_step = Some(dt);
            let (a, b) = (run_scenario(&one)?, run_scenario(&two)?);
            relative = Some(compare(&a, &b));
            runs.push(("one_wheel".into(), a));
            runs.push(("two_wheel".into(), b));
        }
        "gravity" => {
            for gravity in [true, false] {
                let mut s = base.clone();
                s.crossing.gravity = gravity;
                runs.push((if gravity { "gravity_on" } else { "gravity_off" }.into(), run_scenario(&s)?));
            }
        }
        "classes" => {
            let classes = loaded.road_classes()?;
            if classes.is_empty() {
                return Err(CliError::bad(format!("{}: --compare classes needs road.classes", loaded.file)));
            }
            for c in classes {
                let s = loaded.scenario_with(build_vehicle(loaded, setup_file)?, c)?;
                runs.push((c.map_or("none".into(), |c| c.to_string()), run_scenario(&s)?));
            }
        }
        _ => {
            let Some(list) = what.strip_prefix("ei:") else {
                return Err(CliError::bad(format!(
                    "--compare `{what}`: use vehicles, gravity, classes or ei:LIST (e.g. ei:1e11,2.5e12)"
                )));
            };
            for item in list.split(',') {
                let ei = parse_flag("compare ei", item.trim(), Dimension::FlexuralRigidity, Hint::NONE)?;
                let mut l = loaded.clone();
                l.config.bridge.flexural_rigidity = FlexuralRigidity::new(ei);
                l.mark_overridden("bridge.flexural_rigidity", "--compare ei");
                let s = l.scenario_with(build_vehicle(&l, setup_file)?, class)?;
                runs.push((format!("ei_{item}"), run_scenario(&s)?));
            }
        }
    }
    let comparison = Comparison {
        compare: what.to_string(),
        runs: runs.iter().map(|(label, r)| Labelled { label: label.clone(), summary: r.summary.clone() }).collect(),
        relative_error: relative.as_ref().map(RunComparisonSummary::from),
    };
    match args.format {
        OutputFormat::Json => write_json(out, &comparison),
        OutputFormat::Csv | OutputFormat::Table => {
            let header =
                ["run", "daf", "midspan_displacement_max", "midspan_acceleration_max", "vehicle_body_accel_rms"];
            let rows = comparison.runs.iter().map(|r| {
                vec![
                    r.label.clone(),
                    r.summary.daf.to_string(),
                    r.summary.midspan_displacement_max.to_string(),
                    r.summary.midspan_acceleration_max.to_string(),
                    opt(r.summary.vehicle_body_accel_rms),
                ]
            });
            if args.format == OutputFormat::Csv {
                return write_csv(out, &header, rows);
            }
            let mut t = Table::new(["run", "DAF", "w max [mm]", "acc max [m/s^2]", "body RMS [m/s^2]"]);
            for r in &comparison.runs {
                t.row([
                    r.label.clone(),
                    format!("{:.4}", r.summary.daf),
                    format!("{:.4}", r.summary.midspan_displacement_max * 1e3),
                    format!("{:.4}", r.summary.midspan_acceleration_max),
                    r.summary.vehicle_body_accel_rms.map_or("-".into(), |a| format!("{a:.4}")),
                ]);
            }
            write!(out, "{}", t.render())?;
            if let Some(e) = &comparison.relative_error {
                writeln!(
                    out,
                    "relative error two-wheel vs one-wheel: midspan displacement {:.2} %, acceleration {:.2} %, DAF {:.2} %",
                    e.displacement_relative_error * 100.0,
                    e.acceleration_relative_error * 100.0,
                    e.daf_relative_error * 100.0
                )?;
            }
            Ok(())
        }
    }
}

/// Columns of `--time-series`.
fn write_time_series(path: &std::path::Path, r: &VbiRun, overwrite: bool) -> Result<(), CliError> {
    let h = &r.history;
    let mut header = vec![
        "time".to_string(),
        "front_position".into(),
        "displacement_quarter".into(),
        "displacement_mid".into(),
        "displacement_three_quarter".into(),
        "acceleration_quarter".into(),
        "acceleration_mid".into(),
        "acceleration_three_quarter".into(),
        "body_accel".into(),
        "pitch_accel".into(),
    ];
    header.extend(h.contact_names.iter().map(|n| format!("contact_force_{n}")));
    let mut buffer = Vec::new();
    {
        let mut w = csv::Writer::from_writer(&mut buffer);
        w.write_record(&header).map_err(|e| CliError::Internal(e.to_string()))?;
        for i in 0..h.time.len() {
            let mut row = vec![h.time[i].to_string(), h.front_position[i].to_string()];
            row.extend((0..3).map(|k| h.displacement[k][i].to_string()));
            row.extend((0..3).map(|k| h.acceleration[k][i].to_string()));
            row.push(h.body_accel.get(i).map_or(String::new(), |a| a.to_string()));
            row.push(h.pitch_accel.get(i).map_or(String::new(), |a| a.to_string()));
            row.extend(h.contact_force.iter().map(|f| f[i].to_string()));
            w.write_record(&row).map_err(|e| CliError::Internal(e.to_string()))?;
        }
        w.flush()?;
    }
    crate::atomic_write::write_atomic(path, &buffer, overwrite)
        .map_err(|e| super::output_error("--time-series", path, &e))
}
