//! `setupbench springs FILE --heave-freq F,R --roll-gradient DEG_PER_G
//! --lltd FRACTION [--step 5N/mm] [--write OUT.toml]`: spring selection.

use std::io::Write;
use std::path::PathBuf;

use super::CliError;
use super::format::{OutputFormat, Table, write_json};
use super::quantity_arg::{Hint, parse_flag};
use crate::ride::{SelectionError, SpringTargets, select_springs};
use crate::setup::SetupDocument;
use crate::units::{Dimension, format_display};

/// Arguments of `setupbench springs`.
#[derive(Debug, clap::Args)]
pub struct SpringsArgs {
    /// Setup file (TOML) whose masses, geometry, layouts and motion ratios are used.
    pub file: PathBuf,
    /// Target heave ride frequencies front,rear, each with its unit, e.g. `4.0Hz,4.4Hz`.
    #[arg(long, value_name = "F,R")]
    pub heave_freq: String,
    /// Target roll gradient, with its unit (e.g. `0.6deg/g`).
    #[arg(long, value_name = "GRADIENT")]
    pub roll_gradient: String,
    /// Target front lateral load transfer distribution (fraction, or `48%`).
    #[arg(long, value_name = "FRACTION")]
    pub lltd: String,
    /// Round rates to this catalogue step, with its unit, e.g. `5N/mm`.
    #[arg(long)]
    pub step: Option<String>,
    /// Write a copy of the setup with the selected rates (comments kept).
    #[arg(long, value_name = "OUT.toml")]
    pub write: Option<PathBuf>,
    /// Replace OUT.toml if it exists.
    #[arg(long)]
    pub force: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Table)]
    pub format: OutputFormat,
}

impl From<SelectionError> for CliError {
    fn from(e: SelectionError) -> Self {
        CliError::BadInput(e.to_string())
    }
}

/// A ride frequency: Hz, 0.3 to 30 Hz.
const RIDE_FREQUENCY: Hint = Hint::new(&["Hz"], 0.3, 30.0);
/// A roll gradient: deg/g, 0.05 to 5 deg/g.
const ROLL_GRADIENT: Hint = Hint::new(&["deg/g"], 0.05 * DEG_PER_G, 5.0 * DEG_PER_G);
/// One degree per g [rad/(m/s^2)].
const DEG_PER_G: f64 = std::f64::consts::PI / 180.0 / crate::units::STANDARD_GRAVITY;
/// A spring-rate step: N/mm, 0.1 N/mm to 100 N/mm.
const RATE_STEP: Hint = Hint::new(&["N/mm"], 100.0, 1e5);

fn quantity(flag: &str, text: &str, dimension: Dimension, hint: Hint) -> Result<f64, CliError> {
    parse_flag(flag, text, dimension, hint)
}

/// Parse the targets from the flags.
fn targets(args: &SpringsArgs) -> Result<SpringTargets, CliError> {
    let parts: Vec<&str> = args.heave_freq.split(',').collect();
    let [front, rear] = parts[..] else {
        return Err(CliError::bad(format!(
            "--heave-freq {}: give two frequencies, front,rear (e.g. 4.0Hz,4.4Hz)",
            args.heave_freq
        )));
    };
    Ok(SpringTargets {
        heave_frequency: [
            quantity("heave-freq", front.trim(), Dimension::Frequency, RIDE_FREQUENCY)?,
            quantity("heave-freq", rear.trim(), Dimension::Frequency, RIDE_FREQUENCY)?,
        ],
        roll_gradient: quantity("roll-gradient", &args.roll_gradient, Dimension::RollGradient, ROLL_GRADIENT)?,
        lltd_front: quantity("lltd", &args.lltd, Dimension::Fraction, Hint::NONE)?,
        step: args.step.as_deref().map(|s| quantity("step", s, Dimension::Stiffness, RATE_STEP)).transpose()?,
    })
}

/// Run `setupbench springs`.
pub fn run(args: &SpringsArgs, out: &mut dyn Write) -> Result<(), CliError> {
    if let Some(path) = &args.write {
        super::refuse_existing(path, args.force)?;
    }
    let setup = super::load_resolved(&args.file)?;
    let targets = targets(args)?;
    let selection = select_springs(&setup, &targets)?;
    if let Some(path) = &args.write {
        let mut doc = SetupDocument::load(&args.file)?;
        for rate in &selection.rates {
            doc.set_quantity(&rate.field, rate.chosen, Dimension::Stiffness)?;
        }
        for (field, value) in &selection.assumed {
            doc.set_quantity(field, *value, Dimension::Ratio)?;
        }
        doc.save(path, args.force)?;
    }
    match args.format {
        OutputFormat::Json => write_json(out, &selection),
        OutputFormat::Table | OutputFormat::Csv => {
            let mut t = Table::new(["element", "exact [N/mm]", "chosen [N/mm]"]);
            for r in &selection.rates {
                t.row([r.field.clone(), format!("{:.2}", r.exact / 1e3), format!("{:.2}", r.chosen / 1e3)]);
            }
            let a = &selection.achieved;
            let mut achieved = Table::new(["achieved", "target", "with chosen rates"]);
            let hz = |f: f64| format!("{f:.3}");
            achieved.row([
                "front sprung frequency [Hz]".into(),
                hz(targets.heave_frequency[0]),
                hz(a.front.sprung_frequency),
            ]);
            achieved.row([
                "rear sprung frequency [Hz]".into(),
                hz(targets.heave_frequency[1]),
                hz(a.rear.sprung_frequency),
            ]);
            let per_g = crate::units::STANDARD_GRAVITY * crate::units::DEG_PER_RAD;
            achieved.row([
                "roll gradient [deg/g]".to_string(),
                format!("{:.3}", targets.roll_gradient * per_g),
                format!("{:.3}", a.roll_gradient_deg_per_g),
            ]);
            achieved.row([
                "LLTD front [%]".to_string(),
                format!("{:.2}", targets.lltd_front * 100.0),
                format!("{:.2}", a.lltd_front * 100.0),
            ]);
            write!(out, "{}\n{}", t.render(), achieved.render())?;
            writeln!(out, "front roll stiffness share: {:.2} %", selection.roll_stiffness_share_front * 100.0)?;
            for (field, value) in &selection.assumed {
                writeln!(out, "assumed {field} = {}", format_display(*value, Dimension::Ratio))?;
            }
            if let Some(path) = &args.write {
                writeln!(out, "wrote {}", path.display())?;
            }
            Ok(())
        }
    }
}
