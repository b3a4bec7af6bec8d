//! `setupbench damper FILE [--zeta 0.5:1.0:0.1] [--vmax 0.3m/s] [--knee
//! 0.05m/s]`: designed damper curves for every damper of a setup and the
//! effective damping ratios per mode; `--fit DYNO.csv [--damper NAME]`:
//! clicks closest to the design curve. See `docs/cli.md`.

use std::io::Write;
use std::path::PathBuf;

use serde::Serialize;

use super::CliError;
use super::format::{OutputFormat, Table, fixed, write_csv, write_json};
use crate::damper::curve::Slopes;
use crate::damper::design::{DesignOptions, design_family};
use crate::damper::fit::{ClickFit, fit_clicks};
use crate::damper::readout::{ModeRatios, damping_readouts};
use crate::damper::site::{DamperSite, damper_sites, find_site};
use crate::damper::{ClickMap, DamperCurve, DamperError, read_dyno};

use super::quantity_arg::{self, Hint, parse_range, quantity};
use crate::units::{Dimension, Velocity, dim};

/// Arguments of `setupbench damper`.
#[derive(Debug, clap::Args)]
pub struct DamperArgs {
    /// Setup file (TOML).
    pub file: PathBuf,
    /// Damping ratio, or a range FROM:TO:STEP (design default 0.5:1.0:0.1; with --fit one value, default 0.5).
    #[arg(long)]
    pub zeta: Option<String>,
    /// Largest damper velocity of the curves and of the fit, with its unit (0.3m/s, 300mm/s).
    #[arg(long, default_value = "0.3m/s", value_parser = quantity::<dim::Velocity>(quantity_arg::DAMPER_VELOCITY))]
    pub vmax: Velocity,
    /// Knee velocity between low and high speed, with its unit (0.05m/s, 50mm/s).
    #[arg(long, default_value = "0.05m/s", value_parser = quantity::<dim::Velocity>(quantity_arg::DAMPER_VELOCITY))]
    pub knee: Velocity,
    /// Number of curve points from -vmax to vmax.
    #[arg(long, default_value_t = 31)]
    pub points: usize,
    /// Dyno CSV to fit clicks from (velocity,force plus one column per adjuster).
    #[arg(long, value_name = "DYNO.csv")]
    pub fit: Option<PathBuf>,
    /// Damper to fit (e.g. front_heave, rear_roll, fl); the first damper if absent.
    #[arg(long)]
    pub damper: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Table)]
    pub format: OutputFormat,
}

impl From<DamperError> for CliError {
    fn from(e: DamperError) -> Self {
        CliError::BadInput(e.to_string())
    }
}

/// Parse `0.7` or `FROM:TO:STEP` into damping ratios (the CLI's one range parser).
fn parse_zetas(text: &str) -> Result<Vec<f64>, CliError> {
    let values = parse_range("zeta", text, Dimension::Ratio, Hint::NONE)?;
    for &zeta in &values {
        crate::damper::check_damping_ratio(zeta).map_err(|e| CliError::bad(format!("--zeta {text}: {e}")))?;
    }
    Ok(values)
}

fn velocity(flag: &str, v: Velocity) -> Result<f64, CliError> {
    if v.si() > 0.0 { Ok(v.si()) } else { Err(CliError::bad(format!("--{flag} {v}: must be greater than zero"))) }
}

#[derive(Serialize)]
struct CurvePoints {
    velocity: Vec<f64>,
    force: Vec<f64>,
}

#[derive(Serialize)]
struct DesignedDamper {
    name: String,
    motion_ratio: f64,
    critical_damping: f64,
    design_damping_ratio: f64,
    slopes: Slopes,
    knee_velocity: f64,
    curve: CurvePoints,
}

#[derive(Serialize)]
struct SetupDamper {
    name: String,
    linear_coefficient: f64,
    slopes: Slopes,
    curve: CurvePoints,
}

#[derive(Serialize)]
struct DesignOutput {
    dampers: Vec<DesignedDamper>,
    /// Effective damping ratios of the setup's own dampers.
    damping_ratios: Vec<ModeRatios>,
    setup_dampers: Vec<SetupDamper>,
}

#[derive(Serialize)]
struct FitOutput {
    damper: String,
    design_damping_ratio: f64,
    velocity_range: f64,
    status: String,
    clicks: std::collections::BTreeMap<String, i64>,
    map_rms_residual: f64,
    #[serde(flatten)]
    fit: ClickFit,
}

fn points(curve: &DamperCurve, vmax: f64, n: usize) -> CurvePoints {
    let (velocity, force) = curve.sample(vmax, n);
    CurvePoints { velocity, force }
}

/// Run `setupbench damper`.
pub fn run(args: &DamperArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let setup = super::load_resolved(&args.file)?;
    let vmax = velocity("vmax", args.vmax)?;
    let knee = velocity("knee", args.knee)?;
    if args.points < 2 {
        return Err(CliError::bad(format!("--points {}: need at least 2", args.points)));
    }
    let options = DesignOptions { knee_velocity: knee, ..DesignOptions::default() };
    let sites = damper_sites(&setup)?;
    if let Some(dyno) = &args.fit {
        let zetas = parse_zetas(args.zeta.as_deref().unwrap_or("0.5"))?;
        let [zeta] = zetas[..] else {
            return Err(CliError::bad("--zeta: give one damping ratio with --fit (the design curve to fit)"));
        };
        let site = match &args.damper {
            Some(name) => find_site(&sites, name)?,
            None => &sites[0],
        };
        return run_fit(args, out, site, zeta, vmax, &options, dyno);
    }
    if args.damper.is_some() {
        return Err(CliError::bad("--damper chooses the damper to fit; it needs --fit DYNO.csv"));
    }
    let zetas = parse_zetas(args.zeta.as_deref().unwrap_or("0.5:1.0:0.1"))?;
    let mut dampers = Vec::new();
    for site in &sites {
        for designed in design_family(site, &zetas, &options)? {
            let curve = DamperCurve::Piecewise(designed.curve);
            dampers.push(DesignedDamper {
                name: site.name.clone(),
                motion_ratio: site.motion_ratio,
                critical_damping: site.critical_damping,
                design_damping_ratio: designed.zeta,
                slopes: curve.slopes(vmax),
                knee_velocity: knee,
                curve: points(&curve, vmax, args.points),
            });
        }
    }
    let own: Vec<DamperCurve> = sites.iter().map(|s| s.curve(knee)).collect::<Result<_, _>>()?;
    let damping_ratios = damping_readouts(&setup, &sites, &own, vmax)?;
    let setup_dampers = sites
        .iter()
        .zip(&own)
        .map(|(s, c)| SetupDamper {
            name: s.name.clone(),
            linear_coefficient: c.linear_coefficient(),
            slopes: c.slopes(vmax),
            curve: points(c, vmax, args.points),
        })
        .collect();
    let output = DesignOutput { dampers, damping_ratios, setup_dampers };
    match args.format {
        OutputFormat::Json => write_json(out, &output),
        OutputFormat::Csv => {
            let rows = output.dampers.iter().flat_map(|d| {
                d.curve.velocity.iter().zip(&d.curve.force).map(move |(v, f)| {
                    vec![d.name.clone(), d.design_damping_ratio.to_string(), v.to_string(), f.to_string()]
                })
            });
            write_csv(out, &["name", "design_damping_ratio", "velocity", "force"], rows)
        }
        OutputFormat::Table => write_design_table(out, &output, vmax),
    }
}

fn write_design_table(out: &mut dyn Write, o: &DesignOutput, vmax: f64) -> Result<(), CliError> {
    let mut t = Table::new([
        "damper",
        "zeta",
        "MR",
        "c_crit [N s/m]",
        "LS bump [N s/m]",
        "HS bump [N s/m]",
        "LS rebound [N s/m]",
        "HS rebound [N s/m]",
        "knee [m/s]",
        &format!("F(+{vmax}) [N]"),
        &format!("F(-{vmax}) [N]"),
    ]);
    for d in &o.dampers {
        let last = d.curve.force.len() - 1;
        t.row([
            d.name.clone(),
            fixed(d.design_damping_ratio, 2),
            fixed(d.motion_ratio, 3),
            fixed(d.critical_damping, 1),
            fixed(d.slopes.ls_bump, 1),
            fixed(d.slopes.hs_bump, 1),
            fixed(d.slopes.ls_rebound, 1),
            fixed(d.slopes.hs_rebound, 1),
            fixed(d.knee_velocity, 3),
            fixed(d.curve.force[last], 1),
            fixed(d.curve.force[0], 1),
        ]);
    }
    let mut r = Table::new(["mode (setup dampers)", "LS bump", "HS bump", "LS rebound", "HS rebound"]);
    for m in &o.damping_ratios {
        r.row([
            m.mode.clone(),
            fixed(m.ls_bump, 3),
            fixed(m.hs_bump, 3),
            fixed(m.ls_rebound, 3),
            fixed(m.hs_rebound, 3),
        ]);
    }
    write!(out, "{}\n{}", t.render(), r.render())?;
    writeln!(out, "pitch: bump = nose down (front bump, rear rebound); curves: --format csv or json")?;
    Ok(())
}

fn run_fit(
    args: &DamperArgs,
    out: &mut dyn Write,
    site: &DamperSite,
    zeta: f64,
    vmax: f64,
    options: &DesignOptions,
    dyno: &std::path::Path,
) -> Result<(), CliError> {
    let data = read_dyno(dyno)?;
    let map = ClickMap::from_dyno(&data)?;
    let target = DamperCurve::Piecewise(crate::damper::design_curve(site, zeta, options)?);
    let outcome = fit_clicks(&map, &target, vmax)?;
    let Some(fit) = outcome.fit else {
        return Err(CliError::Internal(format!(
            "Clarabel status {}: no fit is reported for {} from {}",
            outcome.status,
            site.name,
            dyno.display()
        )));
    };
    let output = FitOutput {
        damper: site.name.clone(),
        design_damping_ratio: zeta,
        velocity_range: vmax,
        status: outcome.status,
        clicks: fit.adjusters.iter().map(|a| (a.name.clone(), a.click)).collect(),
        map_rms_residual: map.rms_residual,
        fit,
    };
    match args.format {
        OutputFormat::Json => write_json(out, &output),
        OutputFormat::Csv => {
            let rows = output.fit.adjusters.iter().map(|a| {
                vec![
                    a.name.clone(),
                    a.continuous.to_string(),
                    a.click.to_string(),
                    a.min.to_string(),
                    a.max.to_string(),
                ]
            });
            write_csv(out, &["adjuster", "continuous", "click", "min", "max"], rows)
        }
        OutputFormat::Table => {
            let mut t = Table::new(["adjuster", "continuous [clicks]", "recommended [click]", "range"]);
            for a in &output.fit.adjusters {
                t.row([a.name.clone(), fixed(a.continuous, 2), a.click.to_string(), format!("{}..{}", a.min, a.max)]);
            }
            write!(out, "{}", t.render())?;
            writeln!(
                out,
                "{} at zeta {zeta}, |v| <= {vmax} m/s: solver {}; RMS error {:.2} N continuous, {:.2} N rounded (max {:.2} N); click map residual {:.3} N",
                output.damper,
                output.status,
                output.fit.rms_error_continuous,
                output.fit.rms_error_rounded,
                output.fit.max_error_rounded,
                output.map_rms_residual
            )?;
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zeta_ranges() {
        let z = parse_zetas("0.5:1.0:0.1").unwrap();
        assert_eq!(z.len(), 6);
        assert!((z[5] - 1.0).abs() < 1e-12);
        assert_eq!(parse_zetas("0.7").unwrap(), [0.7]);
        assert!(parse_zetas("1.0:0.5:0.1").is_err());
        assert!(parse_zetas("a").is_err());
        assert!(parse_zetas("0").is_err());
    }
}
