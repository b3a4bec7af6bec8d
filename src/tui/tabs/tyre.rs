//! The Tyre tab: the characteristic curves of a `.tir` property file as the
//! Magic Formula evaluates them (`tyre::curves`, every point from
//! `TyreModel::evaluate`, ISO-W axes): Fy–alpha, Fx–kappa and Mz–alpha at
//! three loads (0.5, 1 and 1.5 times the chosen load), the combined-slip
//! friction ellipse (Fx against Fy as kappa sweeps, one curve per slip
//! angle) at the chosen load, the peak forces, and the file's summary
//! (`TyreModel::info`: model version, dimensions, nominal load and
//! pressure, input limits, warnings).
//!
//! The tyre comes from a path held by the tab (default
//! `tire_files/FSAE_Defaults.tir` of the crate; the same file is compiled in
//! and used when the path cannot be read); `+`/`-` on the file row cycles
//! through the shipped `.tir` files. Load, camber and pressure are stepped
//! on their rows and kept inside the file's input limits, so what is drawn
//! is what the evaluator computes. The curves are computed on the worker.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::widgets::{Block, Borders, Chart, LegendPosition, Paragraph, Wrap};

use super::Tab;
use super::cursor::{PanelInput, panel_input};
use super::plot::{PALETTE, ParamRow, line, linear_x_axis, linear_y_axis, range, render_params};
use crate::tui::action::Action;
use crate::tui::app::{Message, Model};
use crate::tui::worker::JobKey;
use crate::tyre::TyreModel;
use crate::tyre::curves::{CurveConditions, TyreInfo, friction_ellipse, fx_kappa, fy_alpha, linspace, mz_alpha};

/// The default tyre file, relative to the crate root.
pub const DEFAULT_TYRE_FILE: &str = "tire_files/FSAE_Defaults.tir";
/// The default tyre file's text, compiled in: the fallback when the file
/// cannot be read, so the workbench always has a tyre.
pub const EMBEDDED_TYRE: &str = include_str!("../../../tire_files/FSAE_Defaults.tir");

/// Load multipliers of the three curves of each plot [-].
pub const LOAD_FACTORS: [f64; 3] = [0.5, 1.0, 1.5];
/// Slip-angle range of the Fy and Mz curves, +/- [rad] (15 deg).
pub const ALPHA_MAX: f64 = 15.0 * std::f64::consts::PI / 180.0;
/// Slip-ratio range of the Fx curves, +/- [-].
pub const KAPPA_MAX: f64 = 0.3;
/// Points per slip curve (0.25 deg or 0.005 slip-ratio spacing).
pub const CURVE_POINTS: usize = 121;
/// Slip angles of the friction-ellipse curves [deg].
pub const ELLIPSE_ALPHAS_DEG: [f64; 5] = [1.0, 2.0, 4.0, 6.0, 10.0];
/// Slip-ratio sweep of each friction-ellipse curve, +/- [-].
pub const ELLIPSE_KAPPA_MAX: f64 = 0.5;
/// Camber step [rad] (0.5 deg).
pub const CAMBER_STEP: f64 = 0.5 * std::f64::consts::PI / 180.0;
/// Pressure step [Pa] (5 kPa).
pub const PRESSURE_STEP: f64 = 5_000.0;
/// Load step as a fraction of FNOMIN [-].
pub const LOAD_STEP: f64 = 0.1;

const ROWS: [&str; 4] = ["file", "load Fz", "camber", "pressure"];

/// What the curves are computed for; a finished result is current when
/// its inputs equal the tab's.
#[derive(Debug, Clone, PartialEq)]
pub struct TyreInputs {
    /// The file shown (path or `(embedded)` name).
    pub file: String,
    /// The chosen load [N]; curves at [`LOAD_FACTORS`] times it.
    pub load: f64,
    /// Inclination angle [rad].
    pub gamma: f64,
    /// Inflation pressure [Pa]; `None` for the file's INFLPRES.
    pub pressure: Option<f64>,
}

/// Peak of a curve: largest |y| and the x where it occurs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// x at the peak (slip angle [rad] or slip ratio [-]).
    pub x: f64,
    /// |y| at the peak [N] or [N m].
    pub value: f64,
}

/// The curves of one tyre at one set of inputs.
#[derive(Debug, Clone, PartialEq)]
pub struct TyreCurves {
    /// The inputs they were computed for.
    pub inputs: TyreInputs,
    /// The three loads [N].
    pub loads: [f64; 3],
    /// Fy [N] against alpha [rad], one per load.
    pub fy: Vec<crate::tyre::curves::Curve>,
    /// Fx [N] against kappa [-], one per load.
    pub fx: Vec<crate::tyre::curves::Curve>,
    /// Mz [N m] against alpha [rad], one per load.
    pub mz: Vec<crate::tyre::curves::Curve>,
    /// (Fx, Fy) [N] at the chosen load, one curve per slip angle.
    pub ellipse: Vec<crate::tyre::curves::Curve>,
    /// Peak |Fy| per load (x in rad).
    pub fy_peak: [Peak; 3],
    /// Peak |Fx| per load (x is kappa).
    pub fx_peak: [Peak; 3],
    /// Peak |Mz| per load (x in rad).
    pub mz_peak: [Peak; 3],
}

/// The largest |y| of `points` and where it is (first of equal maxima).
pub fn peak(points: &[(f64, f64)]) -> Peak {
    points.iter().fold(Peak { x: 0.0, value: f64::NEG_INFINITY }, |p, &(x, y)| {
        if y.abs() > p.value { Peak { x, value: y.abs() } } else { p }
    })
}

/// The curves of `model` at `inputs` (the Tyre tab's worker job).
pub fn tyre_curves(model: &TyreModel, inputs: &TyreInputs) -> TyreCurves {
    let loads = LOAD_FACTORS.map(|f| f * inputs.load);
    let cond = CurveConditions { gamma: inputs.gamma, pressure: inputs.pressure, ..CurveConditions::nominal(model) };
    let alphas = linspace(-ALPHA_MAX, ALPHA_MAX, CURVE_POINTS);
    let kappas = linspace(-KAPPA_MAX, KAPPA_MAX, CURVE_POINTS);
    let fy = fy_alpha(model, &loads, &alphas, &cond);
    let fx = fx_kappa(model, &loads, &kappas, &cond);
    let mz = mz_alpha(model, &loads, &alphas, &cond);
    let ellipse_alphas = ELLIPSE_ALPHAS_DEG.map(f64::to_radians);
    let ellipse = friction_ellipse(
        model,
        inputs.load,
        &ellipse_alphas,
        &linspace(-ELLIPSE_KAPPA_MAX, ELLIPSE_KAPPA_MAX, 81),
        &cond,
    );
    let peaks = |c: &[crate::tyre::curves::Curve]| [0, 1, 2].map(|i| peak(&c[i].points));
    TyreCurves {
        inputs: inputs.clone(),
        loads,
        fy_peak: peaks(&fy),
        fx_peak: peaks(&fx),
        mz_peak: peaks(&mz),
        fy,
        fx,
        mz,
        ellipse,
    }
}

/// The shipped `.tir` files: `tire_files/*.tir` of the crate, sorted by
/// name, as paths relative to the crate root. Empty when the folder is not
/// there (an installed binary).
pub fn shipped_tyre_files() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tire_files");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|entries| {
            entries
                .filter_map(|e| e.ok())
                .map(|e| e.path())
                .filter(|p| p.extension().is_some_and(|x| x.eq_ignore_ascii_case("tir")))
                .filter_map(|p| p.file_name().map(|n| Path::new("tire_files").join(n)))
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    files
}

/// Read the tyre at `path` (relative paths from the crate root, or a
/// `builtin:` name). The default path falls back to the compiled-in copy
/// when it cannot be read. Returns the name shown and the model, or why it
/// cannot be used.
pub fn load_tyre(path: &Path) -> (String, Result<TyreModel, String>) {
    let shown = path.display().to_string();
    if shown.starts_with(crate::setup::BUILTIN_PREFIX) {
        return (shown, crate::setup::read_named_tyre(path).map_err(|e| e.to_string()));
    }
    let full = if path.is_relative() { Path::new(env!("CARGO_MANIFEST_DIR")).join(path) } else { path.to_path_buf() };
    match std::fs::read(&full) {
        Ok(bytes) => {
            let model = TyreModel::from_bytes(&bytes, &shown).map_err(|e| e.to_string());
            (shown, model)
        }
        Err(_) if path == Path::new(DEFAULT_TYRE_FILE) => {
            let name = format!("{DEFAULT_TYRE_FILE} (embedded)");
            let model = TyreModel::from_text(EMBEDDED_TYRE, &name).map_err(|e| e.to_string());
            (name, model)
        }
        Err(e) => (shown.clone(), Err(format!("{shown}: cannot read: {e}"))),
    }
}

/// The Tyre tab.
pub struct TyreTab {
    path: PathBuf,
    files: Vec<PathBuf>,
    shown: String,
    model: Result<Arc<TyreModel>, String>,
    /// The chosen load [N].
    load: f64,
    /// Inclination [rad].
    gamma: f64,
    /// Pressure [Pa]; `None` for INFLPRES.
    pressure: Option<f64>,
    selected: usize,
    /// Jobs submitted (the worker key's revision: increases with every job).
    jobs: u64,
    /// The setup's `[front.tyre_scaling]` as applied to the shown file, if
    /// the file is the setup's own and it scales anything.
    scaling: Option<String>,
}

impl Default for TyreTab {
    fn default() -> Self {
        TyreTab::with_file(Path::new(DEFAULT_TYRE_FILE))
    }
}

impl TyreTab {
    /// The tab on the tyre at `path` (relative paths from the crate root),
    /// at FNOMIN, zero camber and the file's inflation pressure.
    pub fn with_file(path: &Path) -> TyreTab {
        let mut tab = TyreTab {
            path: PathBuf::new(),
            files: shipped_tyre_files(),
            shown: String::new(),
            model: Err(String::new()),
            load: 0.0,
            gamma: 0.0,
            pressure: None,
            selected: 0,
            jobs: 0,
            scaling: None,
        };
        tab.open(path);
        tab
    }

    fn open(&mut self, path: &Path) {
        let (shown, model) = load_tyre(path);
        self.path = path.to_path_buf();
        self.shown = shown;
        self.scaling = None;
        self.model = model.map(Arc::new);
        if let Ok(m) = &self.model {
            self.load = m.coefficients.fnomin;
            self.gamma = 0.0;
            self.pressure = None;
            self.clamp();
        }
    }

    /// Open the setup's `tyre_file` given relative to its folder (the
    /// embedded default sits in the crate's `setups/`); a shipped file opens
    /// under its shipped name, so cycling with the next-file key continues
    /// from it. A file that is not there leaves the tab as it is.
    fn open_relative(&mut self, model: &Model, file: &str) {
        let folder = model
            .path
            .as_ref()
            .and_then(|p| p.parent().map(Path::to_path_buf))
            .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("setups"));
        let path = folder.join(file);
        let shipped = self.files.iter().find(|f| {
            f.file_name() == path.file_name()
                && path.canonicalize().ok() == Path::new(env!("CARGO_MANIFEST_DIR")).join(f).canonicalize().ok()
        });
        match shipped.cloned() {
            Some(f) => self.open(&f),
            None if path.exists() => self.open(&path),
            None => {}
        }
    }

    /// Scale the shown file's factors by the axle's `[tyre_scaling]` (as
    /// the handling model does), and say so in the file panel.
    fn apply_scaling(&mut self, axle: &crate::setup::Axle) {
        let Some(text) = axle.tyre_scaling_text() else { return };
        if let Ok(m) = &mut self.model {
            crate::handling::tyres::apply_tyre_scaling(Arc::make_mut(m), axle);
            self.scaling = Some(text);
        }
    }

    /// The curve inputs of the current state.
    pub fn inputs(&self) -> TyreInputs {
        TyreInputs { file: self.shown.clone(), load: self.load, gamma: self.gamma, pressure: self.pressure }
    }

    fn info(&self) -> Option<TyreInfo> {
        self.model.as_ref().ok().map(|m| m.info())
    }

    /// Keep load, camber and pressure inside the file's input limits (the
    /// three loads inside [FZMIN, FZMAX], at least 10 % of FNOMIN).
    fn clamp(&mut self) {
        let Some(info) = self.info() else { return };
        let (fz_lo, fz_hi) = info.limits.fz;
        let lo = (fz_lo / LOAD_FACTORS[0]).max(LOAD_STEP * info.nominal_load);
        let hi = (fz_hi / LOAD_FACTORS[2]).max(lo);
        self.load = self.load.clamp(lo, hi);
        let (g_lo, g_hi) = info.limits.gamma;
        self.gamma = self.gamma.clamp(g_lo.min(0.0), g_hi.max(0.0));
        if let (Some(p), Some(inflation)) = (self.pressure, info.inflation_pressure) {
            let (p_lo, p_hi) = info.limits.pressure;
            let p = p.clamp(p_lo.min(inflation), p_hi.max(inflation));
            self.pressure = if p == inflation { None } else { Some(p) };
        }
    }

    fn submit(&mut self, model: &mut Model) {
        let Ok(tyre) = &self.model else { return };
        self.jobs += 1;
        let (tyre, inputs) = (Arc::clone(tyre), self.inputs());
        model.worker.submit(
            JobKey { tab: self.title(), revision: self.jobs },
            Box::new(move || Box::new(tyre_curves(&tyre, &inputs))),
        );
    }

    fn step(&mut self, model: &mut Model, up: bool) {
        let sign = if up { 1.0 } else { -1.0 };
        match self.selected {
            0 => {
                if self.files.is_empty() {
                    model.message = Some(Message {
                        text: "no shipped .tir files found (tire_files/ is not next to this build)".into(),
                        error: true,
                        field: None,
                    });
                    return;
                }
                let here = self.files.iter().position(|f| *f == self.path);
                let n = self.files.len();
                let next = match here {
                    Some(i) if up => (i + 1) % n,
                    Some(i) => (i + n - 1) % n,
                    None => 0,
                };
                let path = self.files[next].clone();
                self.open(&path);
                let text = match &self.model {
                    Ok(_) => format!("tyre: {}", self.shown),
                    Err(e) => format!("tyre file refused: {e}"),
                };
                model.message = Some(Message { error: self.model.is_err(), text, field: None });
            }
            _ => {
                let Some(info) = self.info() else { return };
                match self.selected {
                    1 => self.load += sign * LOAD_STEP * info.nominal_load,
                    2 => self.gamma += sign * CAMBER_STEP,
                    _ => match info.inflation_pressure {
                        Some(inflation) => {
                            self.pressure = Some(self.pressure.unwrap_or(inflation) + sign * PRESSURE_STEP)
                        }
                        None => {
                            model.message = Some(Message {
                                text: format!(
                                    "{} has no pressure terms (MF 5.2): pressure is not a model input",
                                    self.shown
                                ),
                                error: true,
                                field: None,
                            });
                            return;
                        }
                    },
                }
                self.clamp();
            }
        }
        self.submit(model);
    }

    fn param_rows(&self) -> Vec<ParamRow> {
        let info = self.info();
        let pressure = match info.as_ref().and_then(|i| i.inflation_pressure) {
            Some(inflation) => format!("{:.0} kPa", self.pressure.unwrap_or(inflation) / 1e3),
            None => "n/a (MF 5.2)".into(),
        };
        vec![
            ParamRow::new(ROWS[0], self.shown.trim_start_matches("tire_files/").to_string()),
            ParamRow::new(ROWS[1], format!("{:.0} N (curves x0.5 x1 x1.5)", self.load)),
            ParamRow::new(ROWS[2], format!("{:.1} deg", self.gamma.to_degrees())),
            ParamRow::new(ROWS[3], pressure),
        ]
    }
}

fn chart<'a>(title: &str, curves: &'a [crate::tyre::curves::Curve], x_title: &str, y_title: &str) -> Chart<'a> {
    let (x_lo, x_hi) = range(curves.iter().flat_map(|c| c.points.iter().map(|p| p.0)));
    let (y_lo, y_hi) = range(curves.iter().flat_map(|c| c.points.iter().map(|p| p.1)));
    let datasets =
        curves.iter().zip(PALETTE).map(|(c, color)| line(format!("{:.0} N", c.fz), &c.points, color)).collect();
    Chart::new(datasets)
        .block(Block::new().borders(Borders::ALL).title(format!(" {title} ")))
        .x_axis(linear_x_axis(x_title, x_lo, x_hi))
        .y_axis(linear_y_axis(y_title, y_lo, y_hi))
        .legend_position(Some(LegendPosition::TopLeft))
        .hidden_legend_constraints((Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)))
}

/// Curves with x scaled for display (rad -> deg).
fn scaled(curves: &[crate::tyre::curves::Curve], x_scale: f64) -> Vec<crate::tyre::curves::Curve> {
    curves
        .iter()
        .map(|c| crate::tyre::curves::Curve {
            points: c.points.iter().map(|&(x, y)| (x * x_scale, y)).collect(),
            ..c.clone()
        })
        .collect()
}

fn info_lines(info: &TyreInfo) -> String {
    let kpa = |p: Option<f64>| p.map_or("-".to_string(), |p| format!("{:.0} kPa", p / 1e3));
    let lim = |(a, b): (f64, f64), scale: f64, d: usize| {
        let f = |v: f64| if v.is_finite() { format!("{:.d$}", v * scale) } else { "-".into() };
        format!("{} .. {}", f(a), f(b))
    };
    let deg = 180.0 / std::f64::consts::PI;
    let mut s = format!(
        "{}{}  side {}\n\
         R0 {:.1} mm  width {:.0} mm\n\
         aspect {:.2}  rim R {:.1} W {:.0} mm\n\
         FNOMIN {:.0} N  LONGVL {:.1} m/s\n\
         NOMPRES {}  INFLPRES {}\n\
         Cz {:.1} N/mm at FNOMIN\n\
         limits Fz {} N\n\
         \x20 kappa {}\n\
         \x20 p {} kPa\n\
         \x20 alpha {} deg\n\
         \x20 gamma {} deg\n",
        info.model_version,
        info.fittyp.map_or(String::new(), |f| format!(" (FITTYP {f})")),
        info.tyre_side.as_deref().unwrap_or("-"),
        info.unloaded_radius * 1e3,
        info.width * 1e3,
        info.aspect_ratio,
        info.rim_radius * 1e3,
        info.rim_width * 1e3,
        info.nominal_load,
        info.measurement_speed,
        kpa(info.nominal_pressure),
        kpa(info.inflation_pressure),
        info.vertical.nominal_rate / 1e3,
        lim(info.limits.fz, 1.0, 0),
        lim(info.limits.kappa, 1.0, 2),
        lim(info.limits.pressure, 1e-3, 0),
        lim(info.limits.alpha, deg, 1),
        lim(info.limits.gamma, deg, 1),
    );
    if info.warnings.is_empty() {
        s.push_str("no warnings");
    } else {
        s.push_str(&format!("{} warning(s):\n", info.warnings.len()));
        for w in &info.warnings {
            s.push_str(&format!(" line {} [{}] {}: {}\n", w.line, w.section, w.key, w.message));
        }
    }
    s
}

impl Tab for TyreTab {
    fn title(&self) -> &'static str {
        "Tyre"
    }

    fn update(&mut self, model: &mut Model, action: &Action) {
        match panel_input(&mut self.selected, ROWS.len(), action) {
            PanelInput::Step { up } => self.step(model, up),
            PanelInput::Other(Action::NextTyreFile) => {
                self.selected = 0;
                self.step(model, true);
            }
            _ => {}
        }
    }

    fn setup_changed(&mut self, model: &mut Model) {
        // The first time, open the setup's own front tyre file when it names
        // one (relative to the setup's folder; the embedded default sits in
        // the crate's `setups/`); later the tab keeps what the user chose.
        if self.jobs == 0 {
            if let Some(file) = model.setup().front.tyre_file.clone() {
                match file.strip_prefix(crate::setup::BUILTIN_PREFIX) {
                    // The shipped file of that name when the folder is here
                    // (so the next-file key continues from it), else the
                    // compiled-in copy.
                    Some(name) => {
                        let shipped = self.files.iter().find(|f| f.file_name().is_some_and(|n| n == name)).cloned();
                        self.open(&shipped.unwrap_or_else(|| PathBuf::from(&file)));
                    }
                    None => self.open_relative(model, &file),
                }
                self.apply_scaling(&model.setup().front);
            }
            self.submit(model);
        }
    }

    fn render(&self, model: &Model, frame: &mut Frame, area: Rect) {
        let [top, bottom] = Layout::vertical([Constraint::Percentage(55), Constraint::Min(0)]).areas(area);
        let [ellipse_area, params_area, info_area] =
            Layout::horizontal([Constraint::Min(0), Constraint::Length(41), Constraint::Length(38)]).areas(bottom);
        let [params_area, peaks_area] =
            Layout::vertical([Constraint::Length(6), Constraint::Min(0)]).areas(params_area);
        render_params(frame, params_area, "tyre", &self.param_rows(), self.selected);
        let info_block = Block::new().borders(Borders::ALL).title(" file ");
        let info = match &self.model {
            Ok(m) => {
                let scaling = self.scaling.as_ref().map(|t| format!("setup front scaling: {t}\n"));
                scaling.unwrap_or_default() + &info_lines(&m.info())
            }
            Err(e) => {
                let text = format!("This tyre file cannot be used:\n{e}\n\n+/- on the file row picks another.");
                let p = Paragraph::new(text).style(Style::new().fg(Color::Red)).wrap(Wrap { trim: false });
                frame.render_widget(p.block(Block::new().borders(Borders::ALL).title(" tyre ")), top);
                return;
            }
        };
        frame.render_widget(Paragraph::new(info).wrap(Wrap { trim: false }).block(info_block), info_area);

        let current = self.inputs();
        let Some((_, curves)) = model.worker.result::<TyreCurves>(self.title()) else {
            frame.render_widget(
                Paragraph::new("computing the curves ...").block(Block::new().borders(Borders::ALL)),
                top,
            );
            return;
        };
        let stale = if curves.inputs == current { "" } else { " (updating)" };
        let to_deg = 180.0 / std::f64::consts::PI;
        let [fy_area, fx_area, mz_area] =
            Layout::horizontal([Constraint::Ratio(1, 3), Constraint::Ratio(1, 3), Constraint::Ratio(1, 3)]).areas(top);
        let fy = scaled(&curves.fy, to_deg);
        let fx = scaled(&curves.fx, 1.0);
        let mz = scaled(&curves.mz, to_deg);
        frame.render_widget(chart(&format!("Fy [N] vs alpha{stale}"), &fy, "alpha deg", "Fy N"), fy_area);
        frame.render_widget(chart(&format!("Fx [N] vs kappa{stale}"), &fx, "kappa", "Fx N"), fx_area);
        frame.render_widget(chart(&format!("Mz [N m] vs alpha{stale}"), &mz, "alpha deg", "Mz Nm"), mz_area);

        let (x_lo, x_hi) = range(curves.ellipse.iter().flat_map(|c| c.points.iter().map(|p| p.0)));
        let (y_lo, y_hi) = range(curves.ellipse.iter().flat_map(|c| c.points.iter().map(|p| p.1)));
        let datasets = curves
            .ellipse
            .iter()
            .zip(PALETTE)
            .map(|(c, color)| line(format!("{:.0} deg", c.alpha.to_degrees()), &c.points, color))
            .collect();
        let ellipse = Chart::new(datasets)
            .block(
                Block::new()
                    .borders(Borders::ALL)
                    .title(format!(" ellipse {:.0} N: Fy vs Fx [N]{stale} ", curves.inputs.load)),
            )
            .x_axis(linear_x_axis("Fx", x_lo, x_hi))
            .y_axis(linear_y_axis("Fy", y_lo, y_hi))
            .legend_position(Some(LegendPosition::TopLeft))
            .hidden_legend_constraints((Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)));
        frame.render_widget(ellipse, ellipse_area);

        let mut peaks = String::from("Fz N   |Fy| N   deg  |Fx| N kappa  |Mz|\n");
        for i in 0..3 {
            peaks.push_str(&format!(
                "{:>5.0} {:>7.1} {:>5.1} {:>7.1} {:>5.2} {:>5.1}\n",
                curves.loads[i],
                curves.fy_peak[i].value,
                curves.fy_peak[i].x.to_degrees(),
                curves.fx_peak[i].value,
                curves.fx_peak[i].x,
                curves.mz_peak[i].value,
            ));
        }
        let mu = curves.fy_peak[1].value / curves.loads[1];
        peaks.push_str(&format!("peak mu_y at {:.0} N: {mu:.3}", curves.loads[1]));
        frame.render_widget(
            Paragraph::new(peaks).block(Block::new().borders(Borders::ALL).title(" peaks (Mz in N m) ")),
            peaks_area,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_file_and_its_embedded_copy_are_the_same_tyre() {
        let (_, on_disk) = load_tyre(Path::new(DEFAULT_TYRE_FILE));
        let embedded = TyreModel::from_text(EMBEDDED_TYRE, "x").unwrap();
        assert_eq!(on_disk.unwrap().coefficients, embedded.coefficients);
        assert!(shipped_tyre_files().contains(&PathBuf::from(DEFAULT_TYRE_FILE)));
    }

    #[test]
    fn peak_is_the_largest_magnitude() {
        let p = peak(&[(0.0, 1.0), (1.0, -3.0), (2.0, 2.0)]);
        assert_eq!(p, Peak { x: 1.0, value: 3.0 });
    }

    #[test]
    fn loads_stay_inside_the_file_limits() {
        // FSAE_Defaults: FNOMIN 1000 N, FZMAX 2000 N: the 1.5x curve may
        // reach 2000 N at most, so the chosen load stops at 1333 N.
        let mut tab = TyreTab { load: 10_000.0, ..TyreTab::default() };
        tab.clamp();
        assert!((tab.load - 2000.0 / 1.5).abs() < 1e-9, "{}", tab.load);
        tab.load = 0.0;
        tab.clamp();
        assert!((tab.load - 100.0).abs() < 1e-9, "10 % of FNOMIN: {}", tab.load);
    }
}
