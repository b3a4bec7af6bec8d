//! Characteristic curves of a tyre for plots and tables: Fy-alpha, Fx-kappa
//! and Mz-alpha at several loads, the combined-slip friction ellipse at one
//! load, and the file's summary. Pure data; every point comes from
//! [`TyreModel::evaluate`].

use super::limits::InputLimits;
use super::model::{DefaultedCoefficient, TirWarning, TyreModel};
use super::vertical::VerticalStiffness;
use super::{EvalOptions, TyreInput, TyreOutput};

/// Conditions held fixed along a curve.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct CurveConditions {
    /// Inclination angle [rad].
    pub gamma: f64,
    /// Inflation pressure [Pa]; `None` uses the file's INFLPRES.
    pub pressure: Option<f64>,
    /// Forward speed [m/s].
    pub vx: f64,
    /// Evaluator options (input limits, turn slip) for every point.
    pub options: EvalOptions,
}

impl CurveConditions {
    /// Zero camber, the file's pressure and its measurement speed LONGVL.
    pub fn nominal(model: &TyreModel) -> Self {
        CurveConditions { gamma: 0.0, pressure: None, vx: model.coefficients.longvl, options: EvalOptions::default() }
    }
}

/// One curve: y against x at one load.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Curve {
    /// Vertical load of the curve [N].
    pub fz: f64,
    /// Slip angle [rad] of a constant-alpha curve (friction ellipse), else 0.
    pub alpha: f64,
    /// Points (x, y) in SI: x is alpha [rad] or kappa [-] (or Fx [N] on the
    /// ellipse), y is a force [N] or moment [N m].
    pub points: Vec<(f64, f64)>,
}

/// `n` evenly spaced values from `start` to `end` inclusive (`n` >= 2).
pub fn linspace(start: f64, end: f64, n: usize) -> Vec<f64> {
    let n = n.max(2);
    (0..n).map(|i| start + (end - start) * i as f64 / (n - 1) as f64).collect()
}

fn curves(
    model: &TyreModel,
    loads: &[f64],
    xs: &[f64],
    cond: &CurveConditions,
    input: impl Fn(f64, f64) -> TyreInput,
    y: impl Fn(&TyreOutput) -> f64,
) -> Vec<Curve> {
    loads
        .iter()
        .map(|&fz| Curve {
            fz,
            alpha: 0.0,
            points: xs.iter().map(|&x| (x, y(&model.evaluate(&input(fz, x), &cond.options)))).collect(),
        })
        .collect()
}

/// Lateral force Fy [N] against slip angle (`alphas` [rad]) at zero kappa, one curve per load [N].
pub fn fy_alpha(model: &TyreModel, loads: &[f64], alphas: &[f64], cond: &CurveConditions) -> Vec<Curve> {
    let at = |fz, alpha| TyreInput {
        fz,
        kappa: 0.0,
        alpha,
        gamma: cond.gamma,
        vx: cond.vx,
        pressure: cond.pressure,
        phit: 0.0,
    };
    curves(model, loads, alphas, cond, at, |o| o.fy)
}

/// Longitudinal force Fx [N] against slip ratio (`kappas` [-]) at zero alpha, one curve per load [N].
pub fn fx_kappa(model: &TyreModel, loads: &[f64], kappas: &[f64], cond: &CurveConditions) -> Vec<Curve> {
    let at = |fz, kappa| TyreInput {
        fz,
        kappa,
        alpha: 0.0,
        gamma: cond.gamma,
        vx: cond.vx,
        pressure: cond.pressure,
        phit: 0.0,
    };
    curves(model, loads, kappas, cond, at, |o| o.fx)
}

/// Aligning moment Mz [N m] against slip angle (`alphas` [rad]) at zero kappa, one curve per load [N].
pub fn mz_alpha(model: &TyreModel, loads: &[f64], alphas: &[f64], cond: &CurveConditions) -> Vec<Curve> {
    let at = |fz, alpha| TyreInput {
        fz,
        kappa: 0.0,
        alpha,
        gamma: cond.gamma,
        vx: cond.vx,
        pressure: cond.pressure,
        phit: 0.0,
    };
    curves(model, loads, alphas, cond, at, |o| o.mz)
}

/// Friction ellipse at load `fz` [N]: for each slip angle in `alphas` [rad]
/// a curve of (Fx, Fy) [N] as kappa runs through `kappas` [-].
pub fn friction_ellipse(
    model: &TyreModel,
    fz: f64,
    alphas: &[f64],
    kappas: &[f64],
    cond: &CurveConditions,
) -> Vec<Curve> {
    alphas
        .iter()
        .map(|&alpha| Curve {
            fz,
            alpha,
            points: kappas
                .iter()
                .map(|&kappa| {
                    let o = model.evaluate(
                        &TyreInput {
                            fz,
                            kappa,
                            alpha,
                            gamma: cond.gamma,
                            vx: cond.vx,
                            pressure: cond.pressure,
                            phit: 0.0,
                        },
                        &cond.options,
                    );
                    (o.fx, o.fy)
                })
                .collect(),
        })
        .collect()
}

/// Summary of a property file.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TyreInfo {
    /// File name as given.
    pub file: String,
    /// `MF5.2`, `MF6.1` or `MF6.2`.
    pub model_version: String,
    /// `FITTYP` as written, if present.
    pub fittyp: Option<i64>,
    /// `PROPERTY_FILE_FORMAT` as written, if present.
    pub property_file_format: Option<String>,
    /// `TYRESIDE` as written (`LEFT`/`RIGHT`), if present.
    pub tyre_side: Option<String>,
    /// UNLOADED_RADIUS [m].
    pub unloaded_radius: f64,
    /// WIDTH [m] (0 if absent).
    pub width: f64,
    /// ASPECT_RATIO [-] (0 if absent).
    pub aspect_ratio: f64,
    /// RIM_RADIUS [m] (0 if absent).
    pub rim_radius: f64,
    /// RIM_WIDTH [m] (0 if absent).
    pub rim_width: f64,
    /// FNOMIN [N].
    pub nominal_load: f64,
    /// NOMPRES [Pa]; `None` for MF 5.2 files without it.
    pub nominal_pressure: Option<f64>,
    /// INFLPRES [Pa] (NOMPRES when absent).
    pub inflation_pressure: Option<f64>,
    /// LONGVL [m/s].
    pub measurement_speed: f64,
    /// VXLOW [m/s].
    pub vxlow: f64,
    /// Input ranges (infinite where the file gives none; JSON null).
    pub limits: InputLimits,
    /// Vertical stiffness and damping.
    pub vertical: VerticalStiffness,
    /// Warnings raised while reading (unknown keys, absent coefficients).
    pub warnings: Vec<TirWarning>,
    /// Coefficients the file omits and the value used for each (SI).
    pub defaulted: Vec<DefaultedCoefficient>,
}

impl TyreModel {
    /// The file's summary.
    pub fn info(&self) -> TyreInfo {
        let c = &self.coefficients;
        let positive = |v: f64| (v > 0.0).then_some(v);
        TyreInfo {
            file: self.file.clone(),
            model_version: self.version.name().to_string(),
            fittyp: self.fittyp,
            property_file_format: self.property_file_format.clone(),
            tyre_side: self.tyre_side.clone(),
            unloaded_radius: c.unloaded_radius,
            width: c.width,
            aspect_ratio: c.aspect_ratio,
            rim_radius: c.rim_radius,
            rim_width: c.rim_width,
            nominal_load: c.fnomin,
            nominal_pressure: positive(c.nompres),
            inflation_pressure: positive(c.inflpres),
            measurement_speed: c.longvl,
            vxlow: c.vxlow,
            limits: InputLimits::of(c),
            vertical: self.vertical_stiffness(),
            warnings: self.warnings.clone(),
            defaulted: self.defaulted.clone(),
        }
    }
}
