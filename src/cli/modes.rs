//! `setupbench modes FILE [--model quarter|half|full] [--axle front|rear]`:
//! natural frequencies, damping ratios and shapes of the linear ride model.

use std::io::Write;
use std::path::PathBuf;

use super::CliError;
use super::format::{OutputFormat, Table, write_csv, write_json};
use super::vehicle_args::{AxleArg, ModelArg};
use crate::dynamics::build_model;
use crate::dynamics::modal::modes;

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

/// Run `setupbench modes`.
pub fn run(args: &ModesArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let setup = super::load_resolved(&args.file)?;
    let model = build_model(&setup, args.model.into(), args.axle == AxleArg::Front)?;
    let list = modes(&model);
    match args.format {
        OutputFormat::Json => {
            let json: Vec<serde_json::Value> = list
                .iter()
                .map(|m| {
                    let shape: serde_json::Map<String, serde_json::Value> =
                        m.shape.iter().map(|(dof, v)| (dof.clone(), serde_json::json!(v))).collect();
                    serde_json::json!({
                        "name": m.name,
                        "frequency": m.frequency,
                        "damping_ratio": m.damping_ratio,
                        "shape": shape,
                    })
                })
                .collect();
            write_json(out, &serde_json::json!({ "modes": json }))
        }
        OutputFormat::Csv => {
            let mut header = vec!["name".to_string(), "frequency".to_string(), "damping_ratio".to_string()];
            header.extend(model.dofs.iter().map(|d| d.to_string()));
            let rows = list.iter().map(|m| {
                let mut row = vec![m.name.clone(), m.frequency.to_string(), m.damping_ratio.to_string()];
                row.extend(m.shape.iter().map(|(_, v)| v.to_string()));
                row
            });
            let header: Vec<&str> = header.iter().map(String::as_str).collect();
            write_csv(out, &header, rows)
        }
        OutputFormat::Table => {
            let mut headers = vec!["mode".to_string(), "frequency [Hz]".to_string(), "damping ratio".to_string()];
            headers.extend(model.dofs.iter().map(|d| d.to_string()));
            let mut t = Table::new(headers);
            for m in &list {
                let mut row = vec![m.name.clone(), format!("{:.3}", m.frequency), format!("{:.3}", m.damping_ratio)];
                row.extend(m.shape.iter().map(|(_, v)| format!("{v:+.3}")));
                t.row(row);
            }
            writeln!(out, "{}  ({:?} car)\n", setup.car.name, model.kind)?;
            out.write_all(t.render().as_bytes())?;
            Ok(())
        }
    }
}
