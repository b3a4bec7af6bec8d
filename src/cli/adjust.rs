//! `setupbench adjust FILE [--change fl_pushrod=+1turn,rear_bar=3]
//! [--sensitivity] [--target front_ride_height=30mm,cross_weight=50%]
//! [--write OUT.toml]`: the car on the pad, what adjusters change, and the
//! changes that reach targets (`docs/statics.md`, `docs/cli.md`).

use std::collections::BTreeMap;
use std::io::Write;
use std::path::PathBuf;

use serde::Serialize;

use super::CliError;
use super::format::{OutputFormat, Table, write_csv, write_json};
use crate::kinematics::Resolved;
use crate::setup::SetupDocument;
use crate::statics::{
    AdjustError, Adjuster, Equilibrium, Pad, PadQuantity, StaticsError, TargetSolution, adjusters_for, corner_names,
    pad_quantities, parse_targets, sensitivity, solve_targets,
};
use crate::units::{Dimension, STANDARD_GRAVITY, display_number};

/// Arguments of `setupbench adjust`.
#[derive(Debug, clap::Args)]
pub struct AdjustArgs {
    /// Setup file (TOML) with its adjusters (`[front.adjusters]`) and pad data (`[front.pad]`).
    pub file: PathBuf,
    /// Adjuster changes, comma-separated: `name=+1turn` (a signed value is a change),
    /// `name=3` (an unsigned one is the new position); lengths take a unit, or `turn`.
    #[arg(long, value_name = "NAME=VALUE,...")]
    pub change: Option<String>,
    /// For one unit of each adjuster, the change of each pad quantity.
    #[arg(long, conflicts_with_all = ["change", "target"])]
    pub sensitivity: bool,
    /// Targets to reach, comma-separated `quantity=value` with units
    /// (`front_ride_height=30mm,cross_weight=50%,fl_camber=-1.8deg`).
    #[arg(long, value_name = "QUANTITY=VALUE,...", conflicts_with = "change")]
    pub target: Option<String>,
    /// The adjusters the targets may move (comma-separated names); default:
    /// those of the kinds each target calls for (perch and pushrod for ride
    /// heights and weights, camber_shim for camber, toe_link for toe, bar for rates).
    #[arg(long, value_name = "NAME,...", requires = "target")]
    pub using: Option<String>,
    /// Write a copy of the setup with the changed positions (comments kept).
    #[arg(long, value_name = "OUT.toml")]
    pub write: Option<PathBuf>,
    /// Replace OUT.toml if it exists.
    #[arg(long)]
    pub force: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Table)]
    pub format: OutputFormat,
}

impl From<AdjustError> for CliError {
    fn from(e: AdjustError) -> Self {
        CliError::BadInput(e.0)
    }
}

impl From<StaticsError> for CliError {
    fn from(e: StaticsError) -> Self {
        CliError::BadInput(e.to_string())
    }
}

/// Run `setupbench adjust`.
pub fn run(args: &AdjustArgs, out: &mut dyn Write) -> Result<(), CliError> {
    if let Some(path) = &args.write {
        if args.change.is_none() && args.target.is_none() {
            return Err(CliError::bad("--write needs --change or --target (what to write)"));
        }
        super::refuse_existing(path, args.force)?;
    }
    let file = args.file.display().to_string();
    let resolved = super::load_resolved(&args.file)?;
    let on = |e: StaticsError| CliError::bad(format!("{file}: {e}"));
    let base = Pad::new(&resolved).and_then(|p| p.solve()).map_err(on)?;
    if args.sensitivity {
        let rows = sensitivity(&resolved, &base).map_err(on)?;
        return write_sensitivity(out, args.format, &pad_quantities(&base), &rows);
    }
    let (after, moved) = match (&args.change, &args.target) {
        (Some(changes), _) => {
            let (setup, moved) = apply_changes(&resolved, changes)?;
            let edited = crate::kinematics::resolve(&setup).map_err(|e| CliError::bad(format!("{file}: {e}")))?;
            let eq = Pad::new(&edited).and_then(|p| p.solve()).map_err(on)?;
            (Some((setup, eq)), moved)
        }
        (None, Some(targets)) => {
            let targets =
                parse_targets(targets, &base, &resolved).map_err(|e| CliError::bad(format!("--target {}", e.0)))?;
            let vars = match &args.using {
                Some(list) => list
                    .split(',')
                    .filter(|n| !n.trim().is_empty())
                    .map(|n| Adjuster::parse(n.trim(), &resolved))
                    .collect::<Result<Vec<_>, _>>()?,
                None => adjusters_for(&resolved, &targets),
            };
            let solution = solve_targets(&resolved, &targets, &vars).map_err(on)?;
            let moved = adjusted(&resolved, &solution);
            write_solution(out, args.format, &solution, &base)?;
            if let Some(path) = &args.write {
                save(args, &solution.setup, &moved, path)?;
                if args.format == OutputFormat::Table {
                    writeln!(out, "wrote {}", path.display())?;
                }
            }
            return Ok(());
        }
        (None, None) => (None, Vec::new()),
    };
    match &after {
        None => write_equilibrium(out, args.format, &base, None),
        Some((setup, eq)) => {
            write_equilibrium(out, args.format, eq, Some(&base))?;
            if let Some(path) = &args.write {
                save(args, setup, &moved, path)?;
                if args.format == OutputFormat::Table {
                    writeln!(out, "wrote {}", path.display())?;
                }
            }
            Ok(())
        }
    }
}

/// The adjusters a target solution moved.
fn adjusted(resolved: &Resolved, solution: &TargetSolution) -> Vec<Adjuster> {
    solution.changes.iter().filter_map(|c| Adjuster::parse(&c.adjuster, resolved).ok()).collect()
}

/// Apply `name=value,...` to the setup as written: the new setup and the
/// adjusters changed.
fn apply_changes(resolved: &Resolved, text: &str) -> Result<(crate::setup::Setup, Vec<Adjuster>), CliError> {
    let mut setup = resolved.source().clone();
    let mut moved = Vec::new();
    for part in text.split(',').filter(|p| !p.trim().is_empty()) {
        let (name, value) = part.split_once('=').ok_or_else(|| {
            CliError::bad(format!("--change {part:?}: give name=value (fl_pushrod=+1turn, rear_bar=3)"))
        })?;
        let adjuster = Adjuster::parse(name.trim(), &setup)?;
        let change = adjuster.parse_change(&setup, value)?;
        let position = adjuster.apply(&setup, change);
        adjuster.set(&mut setup, position)?;
        moved.push(adjuster);
    }
    Ok((setup, moved))
}

/// Write the setup file with the moved adjusters' keys (comments kept).
fn save(
    args: &AdjustArgs,
    setup: &crate::setup::Setup,
    moved: &[Adjuster],
    path: &std::path::Path,
) -> Result<(), CliError> {
    let mut doc = SetupDocument::load(&args.file)?;
    let keys: Vec<(String, toml_edit::Value)> = moved.iter().flat_map(|a| a.keys(setup)).collect();
    doc.set_all(&keys)?;
    doc.save(path, args.force).map_err(|e| match e {
        crate::setup::SetupError::Write { .. } | crate::setup::SetupError::Exists { .. } => {
            CliError::bad(format!("--write: {e}"))
        }
        e => e.into(),
    })?;
    Ok(())
}

/// A quantity as text in its display unit (fractions in %).
fn shown(si: f64, dimension: Dimension) -> String {
    match dimension {
        Dimension::Fraction => format!("{:.3}", si * 100.0),
        Dimension::Angle => format!("{:.4}", si.to_degrees()),
        Dimension::Length => format!("{:.3}", si * 1e3),
        Dimension::Force => format!("{:.2}", si),
        Dimension::Stiffness => format!("{:.3}", si / 1e3),
        Dimension::Frequency => format!("{:.4}", si),
        Dimension::Ratio => format!("{:.4}", si),
        d => display_number(si, d),
    }
}

/// A quantity's name with its unit in brackets (none for a bare ratio).
fn labelled(name: &str, unit: &str) -> String {
    if unit.is_empty() { name.to_string() } else { format!("{name} [{unit}]") }
}

fn unit(dimension: Dimension) -> &'static str {
    match dimension {
        Dimension::Fraction => "%",
        Dimension::Angle => "deg",
        Dimension::Length => "mm",
        Dimension::Force => "N",
        Dimension::Stiffness => "N/mm",
        Dimension::Frequency => "Hz",
        d => d.display_unit(),
    }
}

/// The JSON of an equilibrium, with `before` when it follows a change.
#[derive(Serialize)]
struct EquilibriumJson<'a> {
    #[serde(flatten)]
    after: &'a Equilibrium,
    #[serde(skip_serializing_if = "Option::is_none")]
    before: Option<&'a Equilibrium>,
}

fn write_equilibrium(
    out: &mut dyn Write,
    format: OutputFormat,
    eq: &Equilibrium,
    before: Option<&Equilibrium>,
) -> Result<(), CliError> {
    match format {
        OutputFormat::Json => write_json(out, &EquilibriumJson { after: eq, before }),
        OutputFormat::Csv => {
            let header = [
                "corner",
                "load_n",
                "ride_height_m",
                "ride_height_change_m",
                "spring_force_n",
                "spring_length_m",
                "travel_m",
                "camber_rad",
                "toe_rad",
                "measured_load_n",
                "measured_ride_height_m",
            ];
            let opt = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
            let rows = corner_names().into_iter().zip(eq.corners.all()).map(|(name, c)| {
                vec![
                    name.to_string(),
                    c.load.to_string(),
                    opt(c.ride_height),
                    c.ride_height_change.to_string(),
                    c.spring_force.to_string(),
                    opt(c.spring_length),
                    c.travel.to_string(),
                    c.camber.to_string(),
                    c.toe.to_string(),
                    opt(c.measured_load),
                    opt(c.measured_ride_height),
                ]
            });
            write_csv(out, &header, rows)
        }
        OutputFormat::Table => {
            let opt = |v: Option<f64>, f: fn(f64) -> String| v.map_or("-".to_string(), f);
            let mm = |v: f64| format!("{:.2}", v * 1e3);
            let kg = |v: f64| format!("{:.2}", v / STANDARD_GRAVITY);
            let mut t = Table::new([
                "corner",
                "weight [kg]",
                "measured [kg]",
                "- measured [kg]",
                "ride height [mm]",
                "measured [mm]",
                "- measured [mm]",
                "spring force [N]",
                "spring length [mm]",
                "travel [mm]",
                "camber [deg]",
                "toe [deg]",
            ]);
            for (name, c) in corner_names().into_iter().zip(eq.corners.all()) {
                t.row([
                    name.to_string(),
                    kg(c.load),
                    opt(c.measured_load, kg),
                    opt(c.measured_load.map(|m| c.load - m), kg),
                    c.ride_height.map_or_else(|| format!("{:+.2} (change)", c.ride_height_change * 1e3), mm),
                    opt(c.measured_ride_height, mm),
                    opt(c.ride_height.zip(c.measured_ride_height).map(|(h, m)| h - m), mm),
                    format!("{:.1}", c.spring_force),
                    opt(c.spring_length, mm),
                    mm(c.travel),
                    format!("{:.3}", c.camber.to_degrees()),
                    format!("{:.3}", c.toe.to_degrees()),
                ]);
            }
            write!(out, "{}", t.render())?;
            let measured =
                eq.measured_cross_weight.map_or(String::new(), |m| format!(" (measured {:.2} %)", m * 100.0));
            writeln!(
                out,
                "cross weight {:.2} %{measured}, front weight {:.2} %",
                eq.cross_weight * 100.0,
                eq.front_weight * 100.0
            )?;
            match eq.rake {
                Some(r) => writeln!(out, "rake {:.3} deg (nose down positive)", r.to_degrees())?,
                None => writeln!(
                    out,
                    "rake: give both axles' pad.design_ride_height (body pitch {:.3} deg)",
                    eq.pitch.to_degrees()
                )?,
            }
            if let Some(before) = before {
                let mut t = Table::new(["quantity", "before", "after", "change"]);
                for (a, b) in pad_quantities(eq).iter().zip(pad_quantities(before)) {
                    let d = shown(a.value - b.value, a.dimension);
                    // Only what moves at the shown precision (the rates' differences carry noise).
                    if d.trim_start_matches('-').chars().any(|c| c.is_ascii_digit() && c != '0') {
                        let label = labelled(&a.name, unit(a.dimension));
                        t.row([label, shown(b.value, b.dimension), shown(a.value, a.dimension), d]);
                    }
                }
                write!(out, "{}", t.render())?;
            }
            Ok(())
        }
    }
}

/// `sensitivity`: adjuster -> quantity -> change per unit.
#[derive(Serialize)]
struct SensitivityJson<'a> {
    sensitivity: BTreeMap<&'a str, BTreeMap<&'a str, f64>>,
    units: BTreeMap<&'a str, &'static str>,
}

fn write_sensitivity(
    out: &mut dyn Write,
    format: OutputFormat,
    quantities: &[PadQuantity],
    rows: &[crate::statics::SensitivityRow],
) -> Result<(), CliError> {
    if rows.is_empty() {
        return Err(CliError::bad("the setup has no adjusters ([front.adjusters], [rear.adjusters])"));
    }
    match format {
        OutputFormat::Json => {
            let sensitivity = rows
                .iter()
                .map(|r| {
                    (
                        r.adjuster.as_str(),
                        quantities.iter().map(|q| q.name.as_str()).zip(r.change.iter().copied()).collect(),
                    )
                })
                .collect();
            let units = rows.iter().map(|r| (r.adjuster.as_str(), r.unit)).collect();
            write_json(out, &SensitivityJson { sensitivity, units })
        }
        OutputFormat::Csv => {
            let lines = rows.iter().flat_map(|r| {
                quantities
                    .iter()
                    .zip(&r.change)
                    .map(move |(q, c)| vec![r.adjuster.clone(), r.unit.to_string(), q.name.clone(), c.to_string()])
            });
            write_csv(out, &["adjuster", "unit", "quantity", "change_per_unit_si"], lines)
        }
        OutputFormat::Table => {
            // The garage-wall columns: ride heights, corner weights, cross
            // weight, camber, toe; the heave damping ratios where clicks move them.
            let clicks = rows.iter().any(|r| r.unit == "click");
            let wanted: Vec<usize> = quantities
                .iter()
                .enumerate()
                .filter(|(_, q)| {
                    q.name.len() > 3
                        && ["_ride_height", "_load", "_camber", "_toe"].iter().any(|s| q.name.ends_with(s))
                        && q.name.as_bytes()[2] == b'_'
                        || q.name == "cross_weight"
                        || q.name == "rake"
                        || clicks && q.name.ends_with("_heave_damping_ratio")
                })
                .map(|(i, _)| i)
                .collect();
            let mut headers = vec!["per unit of".to_string()];
            headers.extend(wanted.iter().map(|&i| {
                let q = &quantities[i];
                let unit = if q.dimension == Dimension::Force { "kg" } else { unit(q.dimension) };
                labelled(&q.name, unit)
            }));
            let mut t = Table::new(headers);
            for r in rows {
                let mut cells = vec![format!("{} (1 {})", r.adjuster, r.unit)];
                cells.extend(wanted.iter().map(|&i| {
                    let q = &quantities[i];
                    if q.dimension == Dimension::Force {
                        format!("{:.3}", r.change[i] / STANDARD_GRAVITY)
                    } else {
                        shown(r.change[i], q.dimension)
                    }
                }));
                t.row(cells);
            }
            write!(out, "{}", t.render())?;
            Ok(())
        }
    }
}

fn write_solution(
    out: &mut dyn Write,
    format: OutputFormat,
    s: &TargetSolution,
    before: &Equilibrium,
) -> Result<(), CliError> {
    match format {
        OutputFormat::Json => {
            #[derive(Serialize)]
            struct SolutionJson<'a> {
                #[serde(flatten)]
                solution: &'a TargetSolution,
                before: &'a Equilibrium,
            }
            write_json(out, &SolutionJson { solution: s, before })
        }
        OutputFormat::Csv => {
            let rows = s.changes.iter().map(|c| {
                vec![c.adjuster.clone(), c.from.to_string(), c.to.to_string(), c.at_limit.unwrap_or("").to_string()]
            });
            write_csv(out, &["adjuster", "from_si", "to_si", "at_limit"], rows)
        }
        OutputFormat::Table => {
            let mut t = Table::new(["adjuster", "from", "to", "limit"]);
            for c in &s.changes {
                let a = Adjuster::parse(&c.adjuster, &s.setup).ok();
                let show = |x: f64| a.map_or(x.to_string(), |a| a.show(&s.setup, x));
                t.row([c.adjuster.clone(), show(c.from), show(c.to), c.at_limit.unwrap_or("").to_string()]);
            }
            write!(out, "{}", t.render())?;
            let quantities = pad_quantities(&s.equilibrium);
            let mut m = Table::new(["target", "wanted", "reached", "miss", "met"]);
            for miss in &s.misses {
                let d = quantities.iter().find(|q| q.name == miss.quantity).map_or(Dimension::Ratio, |q| q.dimension);
                m.row([
                    labelled(&miss.quantity, unit(d)),
                    shown(miss.target, d),
                    shown(miss.achieved, d),
                    shown(miss.miss, d),
                    if miss.met { "yes" } else { "no" }.to_string(),
                ]);
            }
            write!(out, "{}", m.render())?;
            for note in &s.notes {
                writeln!(out, "note: {note}")?;
            }
            write_equilibrium(out, OutputFormat::Table, &s.equilibrium, Some(before))
        }
    }
}
