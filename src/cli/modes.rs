//! `setupbench modes FILE [--model quarter|half|full] [--axle front|rear]`:
//! damped modes of the linear ride model (state-space eigenproblem:
//! damped and undamped natural frequency, modal damping ratio, complex
//! shapes) and, as a separate result, its undamped modes.

use std::io::Write;
use std::path::PathBuf;

use super::CliError;
use super::format::{OutputFormat, Table, write_csv, write_json};
use super::vehicle_args::{AxleArg, ModelArg};
use crate::dynamics::build_model;
use crate::dynamics::damped_modes::{DampedMode, damped_modes};
use crate::dynamics::modal::{Mode, modes};
use crate::units::DEG_PER_RAD;

/// Arguments of `setupbench modes`.
#[derive(Debug, clap::Args)]
pub struct ModesArgs {
    /// Setup file (TOML).
    pub file: PathBuf,
    /// Ride model.
    #[arg(long, value_enum, default_value_t = ModelArg::Full)]
    pub model: ModelArg,
    /// Axle of the quarter car.
    #[arg(long, value_enum, default_value_t = AxleArg::Front)]
    pub axle: AxleArg,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Table)]
    pub format: OutputFormat,
}

impl From<crate::dynamics::model::ModelError> for CliError {
    fn from(e: crate::dynamics::model::ModelError) -> Self {
        CliError::BadInput(e.to_string())
    }
}

fn damped_json(m: &DampedMode) -> serde_json::Value {
    let shape: serde_json::Map<String, serde_json::Value> = m
        .shape
        .iter()
        .map(|(dof, e)| (dof.clone(), serde_json::json!({ "magnitude": e.magnitude, "phase": e.phase })))
        .collect();
    serde_json::json!({
        "name": m.name,
        "frequency": m.frequency,
        "undamped_natural_frequency": m.undamped_natural_frequency,
        "damping_ratio": m.damping_ratio,
        "overdamped": m.overdamped,
        "shape": shape,
    })
}

fn undamped_json(m: &Mode) -> serde_json::Value {
    let shape: serde_json::Map<String, serde_json::Value> =
        m.shape.iter().map(|(dof, v)| (dof.clone(), serde_json::json!(v))).collect();
    serde_json::json!({ "name": m.name, "frequency": m.frequency, "shape": shape })
}

/// CSV: one row per mode, `result` `damped` or `undamped`; shapes as
/// `<dof>_magnitude`, `<dof>_phase` [rad] (an undamped shape's sign is its
/// phase, 0 or pi).
fn write_modes_csv(
    out: &mut dyn Write,
    dofs: &[&str],
    damped: &[DampedMode],
    undamped: &[Mode],
) -> Result<(), CliError> {
    let mut header: Vec<String> =
        ["result", "name", "frequency", "undamped_natural_frequency", "damping_ratio", "overdamped"]
            .map(String::from)
            .to_vec();
    for d in dofs {
        header.push(format!("{d}_magnitude"));
        header.push(format!("{d}_phase"));
    }
    let mut rows: Vec<Vec<String>> = damped
        .iter()
        .map(|m| {
            let mut row = vec![
                "damped".to_string(),
                m.name.clone(),
                m.frequency.map(|f| f.to_string()).unwrap_or_default(),
                m.undamped_natural_frequency.to_string(),
                m.damping_ratio.to_string(),
                m.overdamped.to_string(),
            ];
            for (_, e) in &m.shape {
                row.push(e.magnitude.to_string());
                row.push(e.phase.to_string());
            }
            row
        })
        .collect();
    rows.extend(undamped.iter().map(|m| {
        let mut row = vec![
            "undamped".to_string(),
            m.name.clone(),
            m.frequency.to_string(),
            m.frequency.to_string(),
            String::new(),
            String::new(),
        ];
        for (_, v) in &m.shape {
            row.push(v.abs().to_string());
            let phase = if *v < 0.0 { std::f64::consts::PI } else { 0.0 };
            row.push(phase.to_string());
        }
        row
    }));
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    write_csv(out, &header, rows)
}

/// The two tables: damped modes (shape as magnitude @ phase in degrees)
/// and undamped modes (signed shape).
fn modes_tables(dofs: &[&str], damped: &[DampedMode], undamped: &[Mode]) -> String {
    let mut headers: Vec<String> = [
        "damped mode",
        "damped frequency [Hz]",
        "undamped natural frequency [Hz]",
        "modal damping ratio (state space)",
    ]
    .map(String::from)
    .to_vec();
    headers.extend(dofs.iter().map(|d| format!("{d} [-] @ [deg]")));
    let mut t = Table::new(headers);
    for m in damped {
        let mut row = vec![
            m.name.clone(),
            m.frequency.map_or_else(|| "overdamped".to_string(), |f| format!("{f:.3}")),
            format!("{:.3}", m.undamped_natural_frequency),
            format!("{:.3}", m.damping_ratio),
        ];
        row.extend(m.shape.iter().map(|(_, e)| format!("{:.3} @ {:+4.0}", e.magnitude, e.phase * DEG_PER_RAD)));
        t.row(row);
    }
    let mut headers = vec!["undamped mode".to_string(), "undamped natural frequency [Hz]".to_string()];
    headers.extend(dofs.iter().map(|d| format!("{d} [-]")));
    let mut u = Table::new(headers);
    for m in undamped {
        let mut row = vec![m.name.clone(), format!("{:.3}", m.frequency)];
        row.extend(m.shape.iter().map(|(_, v)| format!("{v:+.3}")));
        u.row(row);
    }
    format!(
        "damped modes: roots of det(lambda^2 M + lambda C + K) = 0, zeta = -Re(lambda)/|lambda|\n{}\n\
         undamped modes: K phi = omega^2 M phi (no damping)\n{}",
        t.render(),
        u.render()
    )
}

/// Run `setupbench modes`.
pub fn run(args: &ModesArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let setup = super::load_resolved(&args.file)?;
    let model = build_model(&setup, args.model.into(), args.axle == AxleArg::Front)?;
    let damped = damped_modes(&model);
    let undamped = modes(&model);
    match args.format {
        OutputFormat::Json => write_json(
            out,
            &serde_json::json!({
                "modes": damped.iter().map(damped_json).collect::<Vec<_>>(),
                "undamped_modes": undamped.iter().map(undamped_json).collect::<Vec<_>>(),
            }),
        ),
        OutputFormat::Csv => write_modes_csv(out, &model.dofs, &damped, &undamped),
        OutputFormat::Table => {
            writeln!(out, "{}  ({:?} car)\n", setup.car.name, model.kind)?;
            out.write_all(modes_tables(&model.dofs, &damped, &undamped).as_bytes())?;
            Ok(())
        }
    }
}
