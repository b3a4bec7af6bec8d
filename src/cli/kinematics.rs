//! `setupbench kinematics FILE [--axle front|rear] [--sweep bump|heave|roll|steer]
//! [--range -30mm:30mm:1mm] [--loads FX,FY,FZ] [--format table|json|csv]`:
//! suspension kinematics from the setup's hardpoints (left corner of the
//! axle). CSV columns `travel,camber,toe,caster,kpi,scrub,trail,
//! track_change,spring_length,motion_ratio,rc_height,rc_lateral,anti_dive,
//! anti_squat,heave_motion_ratio,roll_motion_ratio` in SI and radians, the anti- columns as fractions, the roll
//! sweep's travel the roll angle [rad]. `--loads` prints the member loads
//! at the static position for that contact-patch force instead. A position
//! the linkage cannot reach ends the sweep; the reason and where go to
//! stderr (table, CSV) or into the JSON. See `docs/kinematics.md`.

use std::io::Write;
use std::path::PathBuf;

use serde::Serialize;

use super::CliError;
use super::format::{OutputFormat, Table, fixed, write_csv, write_json};
use crate::kinematics::constraints::Inputs;
use crate::kinematics::geometry::V3;
use crate::kinematics::loads::{CornerLoads, corner_loads};
use crate::kinematics::resolve::context;
use crate::kinematics::{AxleKinematics, AxleOutputs, Layout, Limit, Sweep, SweepKind, sweep};
use crate::ride::rate_curve::{WheelRatePoint, wheel_rates_along};

use super::quantity_arg::{self, parse_flag, parse_range_parts};
use crate::units::{DEG_PER_RAD, Dimension, round_significant};

/// Which axle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum AxleChoice {
    Front,
    Rear,
}

/// What to sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SweepChoice {
    /// Left wheel alone (the right held).
    Bump,
    /// Both wheels together.
    Heave,
    /// Body roll: wheels opposite; travel is the roll angle.
    Roll,
    /// Steering-rack travel (toe-link inner ends on a rear axle).
    Steer,
}

/// Arguments of `setupbench kinematics`.
#[derive(Debug, clap::Args)]
pub struct KinematicsArgs {
    /// Setup file (TOML) with `[front.hardpoints]` / `[rear.hardpoints]`.
    pub file: PathBuf,
    /// Axle.
    #[arg(long, value_enum, default_value_t = AxleChoice::Front)]
    pub axle: AxleChoice,
    /// Sweep.
    #[arg(long, value_enum, default_value_t = SweepChoice::Bump)]
    pub sweep: SweepChoice,
    /// START:END:STEP with units (a unit on STEP alone applies to all three).
    /// Default -30mm:30mm:1mm, or -2deg:2deg:0.1deg for roll.
    #[arg(long, allow_hyphen_values = true)]
    pub range: Option<String>,
    /// Contact-patch force FX,FY,FZ, each with its unit (0N,-1500N,1kN): print member loads at the static position.
    #[arg(long, allow_hyphen_values = true)]
    pub loads: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Table)]
    pub format: OutputFormat,
}

/// The CSV header, as scripts rely on it.
pub const CSV_COLUMNS: [&str; 16] = [
    "travel",
    "camber",
    "toe",
    "caster",
    "kpi",
    "scrub",
    "trail",
    "track_change",
    "spring_length",
    "motion_ratio",
    "rc_height",
    "rc_lateral",
    "anti_dive",
    "anti_squat",
    "heave_motion_ratio",
    "roll_motion_ratio",
];

fn parse_force(text: &str) -> Result<V3, CliError> {
    let parts: Vec<&str> = text.split(',').collect();
    if parts.len() != 3 {
        return Err(CliError::bad(format!("--loads {text:?}: give FX,FY,FZ, e.g. 0N,-1500N,1000N")));
    }
    let mut f = [0.0; 3];
    for (i, p) in parts.iter().enumerate() {
        f[i] = parse_flag("loads", p.trim(), Dimension::Force, quantity_arg::WHEEL_FORCE)?;
    }
    Ok(V3::new(f[0], f[1], f[2]))
}

#[derive(Serialize)]
struct SweepJson<'a> {
    car: &'a str,
    axle: &'static str,
    #[serde(flatten)]
    sweep: &'a Sweep,
    /// Wheel rates with each position's motion ratios (`ride::rate_curve`).
    wheel_rates: Vec<WheelRatePoint>,
}

#[derive(Serialize)]
struct LoadsJson<'a> {
    car: &'a str,
    axle: &'static str,
    corner: &'static str,
    #[serde(flatten)]
    loads: &'a CornerLoads,
}

/// Run `setupbench kinematics`.
pub fn run(args: &KinematicsArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let setup = super::load_resolved(&args.file)?;
    let (name, axle) = match args.axle {
        AxleChoice::Front => ("front", &setup.front),
        AxleChoice::Rear => ("rear", &setup.rear),
    };
    let Some(h) = &axle.hardpoints else {
        return Err(CliError::bad(format!(
            "{}: {name}.hardpoints = (missing): the kinematics need the axle's hardpoints (see docs/kinematics.md)",
            args.file.display()
        )));
    };
    let k = AxleKinematics::new(h, &axle.suspension);
    let ctx = context(&setup, args.axle == AxleChoice::Front);
    if let Some(text) = &args.loads {
        let f = parse_force(text)?;
        let p = k.solve(&k.design(), [Inputs::default(); 2]).map_err(|e| {
            CliError::bad(format!("{}: {name}.hardpoints: the linkage does not assemble: {e}", args.file.display()))
        })?;
        let loads =
            corner_loads(&k.left, &p, 0, f).map_err(|e| CliError::bad(format!("{}: {e}", args.file.display())))?;
        return write_loads(out, args, &setup.car.name, name, &loads);
    }
    let (kind, dimension, hint, default) = match args.sweep {
        SweepChoice::Bump => (SweepKind::Bump, Dimension::Length, quantity_arg::WHEEL_TRAVEL, "-30mm:30mm:1mm"),
        SweepChoice::Heave => (SweepKind::Heave, Dimension::Length, quantity_arg::WHEEL_TRAVEL, "-30mm:30mm:1mm"),
        SweepChoice::Roll => (SweepKind::Roll, Dimension::Angle, quantity_arg::ROLL_ANGLE, "-2deg:2deg:0.1deg"),
        SweepChoice::Steer => (SweepKind::Steer, Dimension::Length, quantity_arg::WHEEL_TRAVEL, "-30mm:30mm:1mm"),
    };
    let (start, end, step) = parse_range_parts("range", args.range.as_deref().unwrap_or(default), dimension, hint)?;
    let s = sweep(&k, &ctx, kind, start, end, step);
    if args.format != OutputFormat::Json {
        for (side, limit) in [("below", s.lower_limit), ("above", s.upper_limit)] {
            if let Some(Limit { reason, at }) = limit {
                let at = if kind == SweepKind::Roll {
                    format!("{:.3} deg", at * DEG_PER_RAD)
                } else {
                    format!("{:.2} mm", at * 1e3)
                };
                eprintln!(
                    "setupbench: note: {}: {name} {kind:?} sweep unreachable {side} {at}: {reason}",
                    args.file.display()
                );
            }
        }
    }
    match args.format {
        OutputFormat::Json => {
            let wheel_rates = wheel_rates_along(axle, name, &k, &s.points);
            write_json(out, &SweepJson { car: &setup.car.name, axle: name, sweep: &s, wheel_rates })
        }
        OutputFormat::Csv => write_csv(out, &CSV_COLUMNS, s.points.iter().map(csv_row)),
        OutputFormat::Table => {
            writeln!(out, "{}  ({}), {name} axle, left corner, {kind:?} sweep\n", setup.car.name, args.file.display())?;
            out.write_all(table(&s, k.layout).render().as_bytes())?;
            Ok(())
        }
    }
}

fn csv_row(o: &AxleOutputs) -> Vec<String> {
    [
        o.travel,
        o.camber,
        o.toe,
        o.caster,
        o.kpi,
        o.scrub,
        o.trail,
        o.track_change,
        o.spring_length,
        o.motion_ratio,
        o.rc_height,
        o.rc_lateral,
        o.anti_dive,
        o.anti_squat,
        o.heave_motion_ratio,
        o.roll_motion_ratio,
    ]
    .iter()
    .map(|v| format!("{}", round_significant(*v, 12)))
    .collect()
}

/// Header of the sweep's motion-ratio column: which element, in which
/// mode (the sweep's: a steer sweep reads the heave element in heave).
fn motion_ratio_header(kind: SweepKind, layout: Layout) -> String {
    let element = match (layout, kind) {
        (Layout::Decoupled, SweepKind::Roll) => "roll element",
        (Layout::Decoupled, _) => "heave element",
        (Layout::Corner { .. }, _) => "spring",
    };
    let mode = match kind {
        SweepKind::Bump => "one-wheel bump",
        SweepKind::Heave | SweepKind::Steer => "heave",
        SweepKind::Roll => "roll",
    };
    format!("MR {element}, {mode} [-]")
}

/// The sweep as a table in engineering units; `layout` names the element
/// of the motion-ratio column.
pub fn table(s: &Sweep, layout: Layout) -> Table {
    let roll = s.kind == SweepKind::Roll;
    let mr = motion_ratio_header(s.kind, layout);
    let mut t = Table::new([
        if roll { "roll [deg]" } else { "travel [mm]" },
        "camber [deg]",
        "toe [deg]",
        "caster [deg]",
        "KPI [deg]",
        "scrub [mm]",
        "trail [mm]",
        "track chg [mm]",
        "spring [mm]",
        mr.as_str(),
        "MR heave mode [-]",
        "MR roll mode [-]",
        "RC h [mm]",
        "RC y [mm]",
        "anti-dive [%]",
        "anti-squat [%]",
    ]);
    for o in &s.points {
        let travel = if roll { fixed(o.travel * DEG_PER_RAD, 2) } else { fixed(o.travel * 1e3, 1) };
        let deg = |v: f64| fixed(v * DEG_PER_RAD, 3);
        let mm = |v: f64| fixed(v * 1e3, 2);
        t.row([
            travel,
            deg(o.camber),
            deg(o.toe),
            deg(o.caster),
            deg(o.kpi),
            mm(o.scrub),
            mm(o.trail),
            mm(o.track_change),
            mm(o.spring_length),
            fixed(o.motion_ratio, 4),
            fixed(o.heave_motion_ratio, 4),
            fixed(o.roll_motion_ratio, 4),
            mm(o.rc_height),
            mm(o.rc_lateral),
            // + 0.0 turns -0 (a zero share times a negative slope) into 0.
            fixed(o.anti_dive * 100.0 + 0.0, 1),
            fixed(o.anti_squat * 100.0 + 0.0, 1),
        ]);
    }
    t
}

fn write_loads(
    out: &mut dyn Write,
    args: &KinematicsArgs,
    car: &str,
    axle: &'static str,
    l: &CornerLoads,
) -> Result<(), CliError> {
    match args.format {
        OutputFormat::Json => write_json(out, &LoadsJson { car, axle, corner: "left", loads: l }),
        OutputFormat::Csv => {
            let mut rows: Vec<Vec<String>> = l
                .members
                .iter()
                .map(|m| vec![m.member.to_string(), format!("{}", round_significant(m.force, 12)), "N".into()])
                .collect();
            rows.push(vec![
                "rocker_torque".into(),
                format!("{}", round_significant(l.rocker_torque, 12)),
                "N m".into(),
            ]);
            if let Some(f) = l.spring_force {
                rows.push(vec!["spring_force".into(), format!("{}", round_significant(f, 12)), "N".into()]);
            }
            rows.push(vec!["jacking_force".into(), format!("{}", round_significant(l.jacking_force, 12)), "N".into()]);
            write_csv(out, &["member", "force", "unit"], rows)
        }
        OutputFormat::Table => {
            let [fx, fy, fz] = l.patch_force;
            writeln!(out, "{car}, {axle} axle, left corner at static; patch force ({fx:.0}, {fy:.0}, {fz:.0}) N\n")?;
            let mut t = Table::new(["member", "axial force [N] (tension +)"]);
            for m in &l.members {
                t.row([m.member.to_string(), fixed(m.force, 1)]);
            }
            t.row(["rocker torque [N m]".to_string(), fixed(l.rocker_torque, 2)]);
            if let Some(f) = l.spring_force {
                t.row(["spring force [N] (compression +)".to_string(), fixed(f, 1)]);
            }
            t.row(["jacking force [N] (body up +)".to_string(), fixed(l.jacking_force, 1)]);
            out.write_all(t.render().as_bytes())?;
            Ok(())
        }
    }
}
