//! `setupbench optimise FILE`: choose springs and dampers against the roads
//! of one or more scenarios, and optionally write the tuned setup. Two
//! methods: `sqp` (default; the full car, any scenarios, see
//! `optimise::full_car` and `cli::optimise_full_car`) and `conic` (one
//! axle's spring and damper on the quarter car under a w = 2 road, one
//! conic program, see `optimise::quarter_car_conic`).

use std::io::Write;
use std::path::PathBuf;

use serde_json::{Map, Value, json};

use super::CliError;
use super::format::{OutputFormat, Table, write_csv, write_json};
use super::road::parse_class;
use super::vehicle_args::speed;
use crate::dynamics::lyapunov::road_velocity_psd;
use crate::optimise::quarter_car_conic::{ConicOutcome, QuarterCarPoint};
use crate::optimise::{DesignVariable, OptimiseError, QuarterCarStudy, SetupRun, Weights, quarter_car_study};
use crate::road::{RoadClass, RoadPsd, iso8608::N0};
use crate::setup::SetupDocument;
use crate::units::{self, Dimension};

/// Arguments of `setupbench optimise`.
#[derive(Debug, clap::Args)]
pub struct OptimiseArgs {
    /// Setup file (TOML).
    pub file: PathBuf,
    /// Design variables, comma separated, each `NAME`, `NAME=LOW..HIGH` or `NAME=LOW..HIGH@STEP`
    /// (with units, e.g. `front_heave_spring=10N/mm..60N/mm@2.5N/mm`; STEP: catalogue step).
    /// NAME: front_/rear_ + heave_spring, roll_spring, heave_damper, roll_damper (decoupled) or
    /// spring, bar, damper (corner). Default (sqp): every spring, bar and damper of the layout,
    /// 1/4 to 4 times today's values. Method conic: one axle's heave spring and/or damper (required).
    #[arg(long)]
    pub vars: Option<String>,
    /// A road at a speed with a weight: `class=C,speed=60km/h,weight=1` (ISO 8608 class at its
    /// geometric mean) or `gd=32e-6,w=2.5,speed=60km/h` (Gd(n0) [m^3], waviness w, default 2),
    /// or a scenario file (`setups/scenarios/*.toml`). Repeat for several; conic: one, w = 2.
    /// Default (sqp): the setup's own `[scenario]`, else class C at 60 km/h; conic: class C at 60 km/h.
    #[arg(long)]
    pub scenario: Vec<String>,
    /// Keep the continuous optimum: no rounding to the default steps (the setup's
    /// `spring_catalogue` and damper `click_map`s, else springs 25 lbf/in, dampers and bars 2 %);
    /// a `@STEP` in --vars still rounds that variable.
    #[arg(long)]
    pub continuous: bool,
    /// Solve N weightings of comfort against grip and report the trade-off front (sqp).
    #[arg(long, value_name = "N")]
    pub pareto: Option<usize>,
    /// Check the gain in the time domain on this many fresh 2 km roads per scenario (sqp; 0: no check).
    #[arg(long, value_name = "SEEDS", default_value_t = 3)]
    pub verify: usize,
    /// Method: `sqp` (full car, trust-region SQP on Clarabel QPs) or `conic` (quarter car, one SOCP).
    #[arg(long, value_enum, default_value_t = Method::Sqp)]
    pub method: Method,
    /// Largest static wheel sag of the springs (sqp), e.g. `20mm`; not constrained when absent.
    #[arg(long)]
    pub max_sag: Option<String>,
    /// Objective weights on the mean squares of (body accel / g), (tyre load / static), (travel / available).
    #[arg(long, default_value = "comfort=1,grip=1,travel=0.2")]
    pub weights: String,
    /// Available suspension travel (static to bump) of both axles; else each axle's
    /// `available_travel`, else its bump-stop gap.
    #[arg(long)]
    pub travel: Option<String>,
    /// Standard deviations of travel that must fit the available travel.
    #[arg(long, default_value_t = 3.0)]
    pub travel_sigmas: f64,
    /// Write the optimised setup here (comments and layout of FILE kept).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Replace --out if it exists (`--overwrite` is an alias).
    #[arg(long, visible_alias = "overwrite")]
    pub force: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Table)]
    pub format: OutputFormat,
}

/// Which optimiser.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Method {
    Sqp,
    Conic,
}

impl From<OptimiseError> for CliError {
    fn from(e: OptimiseError) -> Self {
        match e {
            OptimiseError::Solver { .. } => CliError::Internal(e.to_string()),
            _ => CliError::BadInput(e.to_string()),
        }
    }
}

/// `key=value` pairs of a comma list.
pub(super) fn pairs<'a>(flag: &str, text: &'a str) -> Result<Vec<(&'a str, &'a str)>, CliError> {
    text.split(',')
        .map(|p| {
            p.split_once('=')
                .map(|(k, v)| (k.trim(), v.trim()))
                .ok_or_else(|| CliError::bad(format!("{flag} {text}: `{p}` is not KEY=VALUE")))
        })
        .collect()
}

fn parse_vars(text: &str) -> Result<Vec<DesignVariable>, CliError> {
    text.split(',')
        .map(|item| {
            let (name, bounds) = match item.split_once('=') {
                None => (item.trim(), None),
                Some((name, range)) => {
                    let (lo, hi) = range.split_once("..").ok_or_else(|| {
                        CliError::bad(format!(
                            "--vars {item}: give NAME=LOW..HIGH, e.g. front_heave_spring=10N/mm..60N/mm"
                        ))
                    })?;
                    (name.trim(), Some((lo, hi)))
                }
            };
            let dim = if name.ends_with("spring") { Dimension::Stiffness } else { Dimension::Damping };
            let bounds = bounds
                .map(|(lo, hi)| -> Result<(f64, f64), CliError> {
                    let parse =
                        |t: &str| units::parse(t.trim(), dim).map_err(|e| CliError::bad(format!("--vars {item}: {e}")));
                    Ok((parse(lo)?, parse(hi)?))
                })
                .transpose()?;
            Ok(DesignVariable::new(name, bounds)?)
        })
        .collect()
}

fn parse_scenario(text: &str) -> Result<(RoadClass, f64), CliError> {
    let (mut class, mut v) = (RoadClass::C, 60.0 / 3.6);
    for (key, value) in pairs("--scenario", text)? {
        match key {
            "class" => class = parse_class(value).map_err(|e| CliError::bad(format!("--scenario {text}: {e}")))?,
            "speed" => v = speed(value)?,
            _ => return Err(CliError::bad(format!("--scenario {text}: unknown key `{key}`; allowed: class, speed"))),
        }
    }
    Ok((class, v))
}

pub(super) fn parse_weights(text: &str) -> Result<Weights, CliError> {
    let mut w = Weights { comfort: 0.0, road_holding: 0.0, travel: 0.0 };
    for (key, value) in pairs("--weights", text)? {
        let x: f64 =
            value.parse().map_err(|_| CliError::bad(format!("--weights {text}: `{value}` is not a number")))?;
        match key {
            "comfort" => w.comfort = x,
            "grip" => w.road_holding = x,
            "travel" => w.travel = x,
            _ => {
                return Err(CliError::bad(format!(
                    "--weights {text}: unknown key `{key}`; allowed: comfort, grip, travel"
                )));
            }
        }
    }
    Ok(w)
}

fn metrics(p: &QuarterCarPoint) -> Value {
    json!({
        "objective": p.objective,
        "body_accel_rms": p.variances.body_accel.sqrt(),
        "tyre_load_rms": p.variances.tyre_load.sqrt(),
        "travel_rms": p.variances.travel.sqrt(),
        "wheel_rate": p.rate,
        "wheel_damping": p.damping,
    })
}

fn report_json(study: &QuarterCarStudy, outcome: &ConicOutcome, class: RoadClass, v: f64, g_v: f64) -> Value {
    let mut variables = Map::new();
    for var in &study.variables {
        let after = outcome.optimum.map(|p| study.element_at(var, &p));
        variables.insert(
            var.name.clone(),
            json!({"before": study.element_at(var, &outcome.baseline), "after": after, "setup_path": var.setup_path()}),
        );
    }
    let mut constraints = Map::new();
    for c in &outcome.constraints {
        constraints
            .insert(c.name.clone(), json!({"value": c.value, "bound": c.bound, "kind": c.kind, "active": c.active}));
    }
    json!({
        "status": outcome.status,
        "solver_status": outcome.solver_status,
        "iterations": outcome.iterations,
        "passes": outcome.passes,
        "method": "quarter_car_conic",
        "axle": if study.front { "front" } else { "rear" },
        "objective_before": outcome.baseline.objective,
        "objective_after": outcome.optimum.map(|p| p.objective),
        "variables": variables,
        "constraints": constraints,
        "conflicting_constraints": outcome.conflicting,
        "scenarios": [{
            "road_class": class.letter().to_string(),
            "speed": v,
            "w": 2.0,
            "road_velocity_psd": g_v,
            "before": metrics(&outcome.baseline),
            "after": outcome.optimum.as_ref().map(metrics),
        }],
    })
}

/// Available travel of `--travel` [m], if given.
pub(super) fn travel_arg(args: &OptimiseArgs) -> Result<Option<f64>, CliError> {
    args.travel
        .as_deref()
        .map(|t| units::parse(t, Dimension::Length).map_err(|e| CliError::bad(format!("--travel {t}: {e}"))))
        .transpose()
}

/// Run `setupbench optimise`.
pub fn run(args: &OptimiseArgs, out: &mut dyn Write) -> Result<(), CliError> {
    // Refuse before the (long) optimisation, not after it.
    if let Some(path) = &args.out {
        super::refuse_existing(path, args.force)?;
    }
    match args.method {
        Method::Sqp => super::optimise_full_car::run(args, out),
        Method::Conic => run_conic(args, out),
    }
}

fn run_conic(args: &OptimiseArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let doc = SetupDocument::load(&args.file)?;
    let setup = doc.setup().clone();
    let Some(var_text) = args.vars.as_deref() else {
        return Err(CliError::bad(
            "--method conic: give --vars with one axle's heave spring and/or damper, e.g. \
             --vars front_heave_spring,front_heave_damper",
        ));
    };
    let vars = parse_vars(var_text)?;
    let default_scenario = ["class=C,speed=60km/h".to_string()];
    let scenarios = if args.scenario.is_empty() { &default_scenario[..] } else { args.scenario.as_slice() };
    let [scenario] = scenarios else {
        return Err(CliError::bad(format!(
            "--scenario: the conic method takes exactly one scenario; got {}",
            args.scenario.len()
        )));
    };
    let (class, v) = parse_scenario(scenario)?;
    let psd = RoadPsd::iso_class(class);
    let g_v = road_velocity_psd(psd.gd_n0, N0, v);
    let front = vars.first().is_some_and(|v| v.name.starts_with("front_"));
    let axle_travel = {
        let (f, r) = crate::optimise::posing::bump_stop_travel(&setup);
        if front { f } else { r }
    };
    let available_travel = match travel_arg(args)?.or(axle_travel) {
        Some(t) => Some(t),
        None => {
            return Err(CliError::bad(format!(
                "{}: the {} axle has no available_travel and no bump stop, so the travel constraint has no \
                 limit; give --travel (e.g. --travel 25mm) or set {}.available_travel",
                args.file.display(),
                if front { "front" } else { "rear" },
                if front { "front" } else { "rear" }
            )));
        }
    };
    let run = SetupRun {
        velocity_psd: g_v,
        weights: parse_weights(&args.weights)?,
        available_travel,
        travel_sigmas: args.travel_sigmas,
    };
    let study = quarter_car_study(&crate::kinematics::resolve(&setup).map_err(CliError::bad)?, &vars, &run)?;
    let outcome = study.problem.solve()?;
    if let (Some(path), Some(opt)) = (&args.out, outcome.optimum) {
        let mut tuned = doc.clone();
        for var in &study.variables {
            let dim = if var.name.ends_with("spring") { Dimension::Stiffness } else { Dimension::Damping };
            tuned.set_quantity(&var.setup_path(), study.element_at(var, &opt), dim)?;
        }
        tuned.save(path, args.force)?;
    }
    let report = report_json(&study, &outcome, class, v, g_v);
    match args.format {
        OutputFormat::Json => write_json(out, &report),
        OutputFormat::Csv => write_csv(
            out,
            &["variable", "before", "after"],
            study.variables.iter().map(|var| {
                let after = outcome.optimum.map(|p| study.element_at(var, &p).to_string()).unwrap_or_default();
                vec![var.name.clone(), study.element_at(var, &outcome.baseline).to_string(), after]
            }),
        ),
        OutputFormat::Table => {
            writeln!(
                out,
                "status: {} (Clarabel {}, {} iterations)",
                report["status"], outcome.solver_status, outcome.iterations
            )?;
            if !outcome.conflicting.is_empty() {
                writeln!(out, "conflicting constraints: {}", outcome.conflicting.join(", "))?;
            }
            let mut table = Table::new(["variable", "before", "after"]);
            for var in &study.variables {
                let dim = if var.name.ends_with("spring") { Dimension::Stiffness } else { Dimension::Damping };
                let after = outcome.optimum.map(|p| units::format_display(study.element_at(var, &p), dim));
                table.row([
                    var.name.clone(),
                    units::format_display(study.element_at(var, &outcome.baseline), dim),
                    after.unwrap_or_else(|| "-".to_string()),
                ]);
            }
            table.row([
                "objective".to_string(),
                format!("{:.6}", outcome.baseline.objective),
                outcome.optimum.map(|p| format!("{:.6}", p.objective)).unwrap_or_else(|| "-".to_string()),
            ]);
            write!(out, "{}", table.render())?;
            let mut t = Table::new(["constraint", "value", "bound", "active"]);
            for c in &outcome.constraints {
                t.row([c.name.clone(), format!("{:.6}", c.value), format!("{:.6}", c.bound), c.active.to_string()]);
            }
            write!(out, "{}", t.render())?;
            Ok(())
        }
    }
}
