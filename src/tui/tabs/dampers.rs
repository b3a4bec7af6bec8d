//! The Dampers tab: the force–velocity curve of each damper of the setup
//! (at the damper, bump positive; `damper::DamperSite::curve`) drawn over
//! its design family, the thesis's shaped curves for damping ratios zeta
//! from..to in steps of 0.1 (eqs. 3.16–3.24: c_crit = 4 pi f_s m_s referred
//! to the damper, F0 = zeta c_crit v, slopes r zeta c_crit with the heave
//! ratios 2/3, 1/3, 3/2, 3/4 or the roll ratios 1, 1/2; `design_family`),
//! the design slopes of the family, the effective damping ratios of every
//! mode (slope / c_crit for low/high-speed bump/rebound, pitch about the
//! sprung CG; `damping_readouts`), and the adjuster clicks the setup states
//! for the damper.
//!
//! Everything here is a few hundred curve evaluations (microseconds), so
//! it is computed while drawing, from the current setup.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::widgets::{Block, Borders, Chart, LegendPosition, Paragraph, Row, Table, Wrap};

use super::Tab;
use super::cursor::{PanelInput, panel_input};
use super::plot::{PALETTE, ParamRow, line, linear_x_axis, linear_y_axis, range, render_params};
use crate::damper::design::DesignedCurve;
use crate::damper::{
    DamperCurve, DamperError, DamperMode, DamperSite, DesignOptions, ModeRatios, damper_sites, damping_readouts,
    design_family,
};
use crate::kinematics::Resolved;
use crate::tui::action::Action;
use crate::tui::app::{Message, Model};

/// Plot ranges the range row steps through, +/- [m/s].
pub const VELOCITY_RANGES: [f64; 4] = [0.1, 0.2, 0.3, 0.5];
/// Step of the zeta range ends [-].
pub const ZETA_STEP: f64 = 0.1;
/// Points per plotted curve.
pub const CURVE_POINTS: usize = 101;

const ROWS: [&str; 4] = ["damper", "zeta from", "zeta to", "plot range"];

/// Everything the tab draws for one damper, computed from the setup.
#[derive(Debug, Clone, PartialEq)]
pub struct DamperView {
    /// Every damper of the setup.
    pub sites: Vec<DamperSite>,
    /// Index of the damper shown.
    pub index: usize,
    /// Its curve in the setup.
    pub curve: DamperCurve,
    /// The design family over the zeta range.
    pub family: Vec<DesignedCurve>,
    /// Effective damping ratios of every mode with the setup's curves.
    pub readouts: Vec<ModeRatios>,
    /// The adjuster clicks the setup gives for the damper (name, click).
    pub clicks: Vec<(String, i64)>,
}

/// Damping ratios zeta from `from` to `to` [-] in steps of [`ZETA_STEP`].
pub fn zetas(from: f64, to: f64) -> Vec<f64> {
    let n = ((to - from) / ZETA_STEP).round().max(0.0) as usize;
    (0..=n).map(|i| ((from + ZETA_STEP * i as f64) * 100.0).round() / 100.0).collect()
}

/// The view of damper `index` (wrapped) of `setup` with the family over
/// `zetas` [-]; table curves are read for their high-speed slope at `vmax` [m/s].
pub fn damper_view(setup: &Resolved, index: usize, zetas: &[f64], vmax: f64) -> Result<DamperView, DamperError> {
    let options = DesignOptions::default();
    let sites = damper_sites(setup)?;
    if sites.is_empty() {
        return Err(DamperError::NoSuchDamper { name: "(any)".into(), available: "none".into() });
    }
    let index = index % sites.len();
    let curves = sites.iter().map(|s| s.curve(options.knee_velocity)).collect::<Result<Vec<_>, _>>()?;
    let readouts = damping_readouts(setup, &sites, &curves, vmax)?;
    let site = &sites[index];
    let family = design_family(site, zetas, &options)?;
    let clicks = site
        .spec(setup)
        .and_then(|s| s.clicks.as_ref())
        .map(|c| c.iter().map(|(k, v)| (k.clone(), *v)).collect())
        .unwrap_or_default();
    Ok(DamperView { curve: curves[index].clone(), sites, index, family, readouts, clicks })
}

/// The Dampers tab.
#[derive(Debug)]
pub struct DampersTab {
    damper: usize,
    /// Lowest zeta of the family [-].
    zeta_from: f64,
    /// Highest zeta of the family [-].
    zeta_to: f64,
    /// Index into [`VELOCITY_RANGES`].
    range: usize,
    selected: usize,
}

impl Default for DampersTab {
    fn default() -> Self {
        DampersTab { damper: 0, zeta_from: 0.5, zeta_to: 1.0, range: 2, selected: 0 }
    }
}

impl DampersTab {
    /// The view of the current state on `setup`.
    pub fn view(&self, setup: &Resolved) -> Result<DamperView, DamperError> {
        damper_view(setup, self.damper, &zetas(self.zeta_from, self.zeta_to), VELOCITY_RANGES[self.range])
    }

    fn step(&mut self, model: &mut Model, up: bool) {
        let sign = if up { 1.0 } else { -1.0 };
        let round = |z: f64| (z * 10.0).round() / 10.0;
        match self.selected {
            0 => {
                let n = model.resolved().ok().and_then(|r| damper_sites(r).ok()).map_or(1, |s| s.len()).max(1);
                self.damper = if up { (self.damper + 1) % n } else { (self.damper + n - 1) % n };
            }
            1 | 2 => {
                let (from, to) = if self.selected == 1 {
                    (round(self.zeta_from + sign * ZETA_STEP), self.zeta_to)
                } else {
                    (self.zeta_from, round(self.zeta_to + sign * ZETA_STEP))
                };
                if !(from > 0.0 && from <= to && to <= 3.0) {
                    model.message = Some(Message {
                        text: format!(
                            "refused: zeta range {from:.1}..{to:.1}: need 0 < from <= to <= 3 (kept {:.1}..{:.1})",
                            self.zeta_from, self.zeta_to
                        ),
                        error: true,
                        field: None,
                    });
                    return;
                }
                (self.zeta_from, self.zeta_to) = (from, to);
            }
            _ => {
                self.range =
                    if up { (self.range + 1).min(VELOCITY_RANGES.len() - 1) } else { self.range.saturating_sub(1) }
            }
        }
    }

    fn param_rows(&self, view: Option<&DamperView>) -> Vec<ParamRow> {
        let name =
            view.map_or("-".to_string(), |v| format!("{} ({}/{})", v.sites[v.index].name, v.index + 1, v.sites.len()));
        vec![
            ParamRow::new(ROWS[0], name),
            ParamRow::new(ROWS[1], format!("{:.1}", self.zeta_from)),
            ParamRow::new(ROWS[2], format!("{:.1}", self.zeta_to)),
            ParamRow::new(ROWS[3], format!("+/- {:.1} m/s", VELOCITY_RANGES[self.range])),
        ]
    }
}

fn mode_name(mode: DamperMode) -> &'static str {
    match mode {
        DamperMode::Heave => "heave",
        DamperMode::Roll => "roll",
        DamperMode::Corner => "corner",
    }
}

fn render_site(view: &DamperView, frame: &mut Frame, area: Rect) {
    let site = &view.sites[view.index];
    let s = view.curve.slopes(0.0);
    let mut text = format!(
        "{} ({} damper)  MR {:.3}\n\
         c_crit at damper {:.1} N s/m\n\
         setup: LS bump {:.0}  HS bump {:.0}\n\
         \x20      LS reb  {:.0}  HS reb  {:.0} N s/m\n\
         linear coefficient {:.0} N s/m = zeta {:.3}\n",
        site.name,
        mode_name(site.mode),
        site.motion_ratio,
        site.critical_damping,
        s.ls_bump,
        s.hs_bump,
        s.ls_rebound,
        s.hs_rebound,
        view.curve.linear_coefficient(),
        view.curve.linear_coefficient() / site.critical_damping,
    );
    if let DamperCurve::Table(_) = view.curve {
        text.push_str("(measured table: HS slopes read at the plot range)\n");
    }
    if view.clicks.is_empty() {
        text.push_str("clicks: none given in the setup");
    } else {
        let clicks: Vec<String> = view.clicks.iter().map(|(k, v)| format!("{k} {v}")).collect();
        text.push_str(&format!("clicks: {}", clicks.join(", ")));
    }
    frame.render_widget(
        Paragraph::new(text).wrap(Wrap { trim: false }).block(Block::new().borders(Borders::ALL).title(" damper ")),
        area,
    );
}

fn render_family(view: &DamperView, frame: &mut Frame, area: Rect) {
    let header = Row::new(["zeta", "LS bump", "HS bump", "LS reb", "HS reb"])
        .style(Style::new().add_modifier(Modifier::UNDERLINED));
    let rows: Vec<Row> = view
        .family
        .iter()
        .map(|d| {
            Row::new([
                format!("{:.1}", d.zeta),
                format!("{:.1}", d.curve.bump.low_speed_slope),
                format!("{:.1}", d.curve.bump.high_speed_slope),
                format!("{:.1}", d.curve.rebound.low_speed_slope),
                format!("{:.1}", d.curve.rebound.high_speed_slope),
            ])
        })
        .collect();
    let widths = [
        Constraint::Length(5),
        Constraint::Length(9),
        Constraint::Length(9),
        Constraint::Length(9),
        Constraint::Min(8),
    ];
    let table = Table::new(rows, widths)
        .header(header)
        .block(Block::new().borders(Borders::ALL).title(" design slopes [N s/m] (eqs. 3.18-3.24) "));
    frame.render_widget(table, area);
}

fn render_readouts(view: &DamperView, frame: &mut Frame, area: Rect) {
    let header = Row::new(["mode", "c_crit", "LS bump", "HS bump", "LS reb", "HS reb"])
        .style(Style::new().add_modifier(Modifier::UNDERLINED));
    let rows: Vec<Row> = view
        .readouts
        .iter()
        .map(|r| {
            Row::new([
                r.mode.clone(),
                format!("{:.0}", r.critical_damping),
                format!("{:.3}", r.ls_bump),
                format!("{:.3}", r.hs_bump),
                format!("{:.3}", r.ls_rebound),
                format!("{:.3}", r.hs_rebound),
            ])
        })
        .collect();
    let widths = [
        Constraint::Length(11),
        Constraint::Length(7),
        Constraint::Length(8),
        Constraint::Length(8),
        Constraint::Length(8),
        Constraint::Min(7),
    ];
    let table = Table::new(rows, widths).header(header).block(
        Block::new().borders(Borders::ALL).title(" 1-DOF damping ratios of the setup (c_crit N s/m; pitch N m s/rad) "),
    );
    frame.render_widget(table, area);
}

impl Tab for DampersTab {
    fn title(&self) -> &'static str {
        "Dampers"
    }

    fn update(&mut self, model: &mut Model, action: &Action) {
        match panel_input(&mut self.selected, ROWS.len(), action) {
            PanelInput::Step { up } => self.step(model, up),
            PanelInput::Other(Action::NextDamper) => {
                let keep = self.selected;
                self.selected = 0;
                self.step(model, true);
                self.selected = keep;
            }
            _ => {}
        }
    }

    fn render(&self, model: &Model, frame: &mut Frame, area: Rect) {
        let view = match model.resolved().and_then(|r| self.view(r).map_err(|e| e.to_string())) {
            Ok(v) => v,
            Err(e) => {
                render_params(frame, area, "dampers", &self.param_rows(None), self.selected);
                let text = format!("The dampers cannot be shown for this setup:\n{e}");
                let [_, below] = Layout::vertical([Constraint::Length(6), Constraint::Min(0)]).areas(area);
                frame.render_widget(Paragraph::new(text).style(Style::new().fg(Color::Red)), below);
                return;
            }
        };
        let [left, right] = Layout::horizontal([Constraint::Length(50), Constraint::Min(0)]).areas(area);
        let family_height = view.family.len() as u16 + 3;
        let [params_area, site_area, family_area] =
            Layout::vertical([Constraint::Length(6), Constraint::Length(9), Constraint::Length(family_height)])
                .areas(left);
        render_params(frame, params_area, "dampers", &self.param_rows(Some(&view)), self.selected);
        render_site(&view, frame, site_area);
        render_family(&view, frame, family_area);

        let readout_height = view.readouts.len() as u16 + 3;
        let [chart_area, readout_area] =
            Layout::vertical([Constraint::Min(10), Constraint::Length(readout_height)]).areas(right);
        render_readouts(&view, frame, readout_area);

        let vmax = VELOCITY_RANGES[self.range];
        let sampled = |c: &DamperCurve| -> Vec<(f64, f64)> {
            let (v, f) = c.sample(vmax, CURVE_POINTS);
            v.into_iter().zip(f).collect()
        };
        let family: Vec<(String, Vec<(f64, f64)>)> = view
            .family
            .iter()
            .map(|d| (format!("zeta {:.1}", d.zeta), sampled(&DamperCurve::Piecewise(d.curve))))
            .collect();
        let setup_curve = sampled(&view.curve);
        let (f_lo, f_hi) =
            range(family.iter().flat_map(|(_, p)| p.iter().map(|q| q.1)).chain(setup_curve.iter().map(|q| q.1)));
        let mut datasets: Vec<_> = family
            .iter()
            .zip(PALETTE.iter().cycle())
            .map(|((name, points), color)| line(name.clone(), points, *color))
            .collect();
        datasets.push(
            line("setup".into(), &setup_curve, Color::White)
                .style(Style::new().fg(Color::White).add_modifier(Modifier::BOLD)),
        );
        let site = &view.sites[view.index];
        let chart = Chart::new(datasets)
            .block(
                Block::new()
                    .borders(Borders::ALL)
                    .title(format!(" {}: F [N] vs v [m/s] at the damper (bump +) ", site.name)),
            )
            .x_axis(linear_x_axis("v m/s", -vmax, vmax))
            .y_axis(linear_y_axis("F N", f_lo, f_hi))
            .legend_position(Some(LegendPosition::TopLeft))
            .hidden_legend_constraints((Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)));
        frame.render_widget(chart, chart_area);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zeta_range_in_tenths() {
        assert_eq!(zetas(0.5, 1.0), vec![0.5, 0.6, 0.7, 0.8, 0.9, 1.0]);
        assert_eq!(zetas(0.7, 0.7), vec![0.7]);
    }
}
