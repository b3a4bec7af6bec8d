//! The Pad tab: the car on the setup pad (`statics`, the same equilibrium
//! `setupbench adjust` prints). Left, the setup's adjusters: `+`/`-` turn
//! the selected one by one unit (a turn, 1 mm or a bar position) as one
//! undoable edit; the last row, `targets`, takes `quantity=value,...`
//! (enter, type, enter) and solves for them, applying every adjuster change
//! as one undoable edit. Right, each corner's weight (with the measured
//! one), ride height, spring force, camber and toe, then cross weight,
//! front weight and rake, with the change from before the last edit.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::widgets::{Block, Borders, Cell, Paragraph, Row, Table, Wrap};

use super::Tab;
use super::cursor::{PanelInput, panel_input};
use crate::statics::{
    Adjuster, Equilibrium, Pad, adjusters_for, adjusters_of, corner_names, parse_targets, solve_targets,
};
use crate::tui::action::Action;
use crate::tui::app::{EditTarget, Editor, Model};
use crate::units::STANDARD_GRAVITY;

/// The Pad tab's state: the selected row, the equilibrium now and before
/// the last edit.
#[derive(Debug, Default)]
pub struct PadTab {
    selected: usize,
    now: Option<Result<Equilibrium, String>>,
    before: Option<Equilibrium>,
}

/// The equilibrium of the model's setup, or why there is none.
fn equilibrium(model: &Model) -> Result<Equilibrium, String> {
    let resolved = model.resolved()?;
    Pad::new(resolved).and_then(|p| p.solve()).map_err(|e| e.to_string())
}

/// Turn `adjuster` one unit up or down, as one undoable edit.
fn nudge(model: &mut Model, adjuster: Adjuster, up: bool) {
    let mut setup = model.setup().clone();
    let (unit, _) = adjuster.unit(&setup);
    let to = adjuster.position(&setup) + if up { unit } else { -unit };
    if let Err(e) = adjuster.set(&mut setup, to) {
        model.refuse(format!("refused: {e}"), None);
        return;
    }
    let shown = adjuster.show(&setup, to);
    if model.set_keys(&adjuster.to_string(), &adjuster.keys(&setup)) {
        model.info(format!("{adjuster} = {shown}"));
    }
}

/// Solve for the typed targets (`front_ride_height=31mm,cross_weight=50%`)
/// and apply every adjuster change as one undoable edit.
pub fn solve_typed_targets(model: &mut Model, text: &str) {
    let outcome = (|| {
        let resolved = model.resolved()?.clone();
        let base = Pad::new(&resolved).and_then(|p| p.solve()).map_err(|e| e.to_string())?;
        let targets = parse_targets(text, &base, &resolved).map_err(|e| e.to_string())?;
        let vars = adjusters_for(&resolved, &targets);
        solve_targets(&resolved, &targets, &vars).map_err(|e| e.to_string())
    })();
    match outcome {
        Err(e) => model.refuse(format!("targets not solved: {e}"), None),
        Ok(solution) => {
            let moved: Vec<Adjuster> =
                solution.changes.iter().filter_map(|c| Adjuster::parse(&c.adjuster, &solution.setup).ok()).collect();
            let keys: Vec<_> = moved.iter().flat_map(|a| a.keys(&solution.setup)).collect();
            let missed = solution.misses.iter().filter(|m| !m.met).count();
            if keys.is_empty() {
                model.info("targets: nothing to change");
            } else if model.set_keys("targets", &keys) {
                let met = if missed == 0 { "all met".to_string() } else { format!("{missed} missed") };
                model.info(format!("targets: {} adjusters moved, {met} (one undo restores them)", moved.len()));
            }
        }
    }
}

fn kg(load: f64) -> String {
    format!("{:.2}", load / STANDARD_GRAVITY)
}

fn delta(now: f64, before: Option<f64>, scale: f64, decimals: usize) -> Cell<'static> {
    match before {
        Some(b) if (now - b).abs() * scale >= 0.5 * 10f64.powi(-(decimals as i32)) => {
            Cell::from(format!("{:+.decimals$}", (now - b) * scale)).style(Style::new().fg(Color::Yellow))
        }
        _ => Cell::from(""),
    }
}

impl Tab for PadTab {
    fn title(&self) -> &'static str {
        "Pad"
    }

    fn update(&mut self, model: &mut Model, action: &Action) {
        let adjusters = adjusters_of(model.setup());
        let rows = adjusters.len() + 1;
        match panel_input(&mut self.selected, rows, action) {
            PanelInput::Moved => {}
            PanelInput::Step { up } => match adjusters.get(self.selected) {
                Some(&a) => nudge(model, a, up),
                None => model.info("targets: press enter and type quantity=value,... (front_ride_height=31mm)"),
            },
            PanelInput::Other(Action::StartEdit) => match adjusters.get(self.selected) {
                Some(a) => model.info(format!("{a}: + and - turn it one unit; the targets row takes typed targets")),
                None => model.editor = Some(Editor::new(EditTarget::PadTargets)),
            },
            PanelInput::Other(_) => {}
        }
    }

    fn setup_changed(&mut self, model: &mut Model) {
        let next = equilibrium(model);
        self.before = match self.now.take() {
            Some(Ok(old)) => Some(old),
            _ => None,
        };
        self.now = Some(next);
    }

    fn render(&self, model: &Model, frame: &mut Frame, area: Rect) {
        let setup = model.setup();
        let adjusters = adjusters_of(setup);
        // The names whole ("front_heave_clicks"), 20 columns for the position.
        let name_width = adjusters.iter().map(|a| a.to_string().len() + 1).max().unwrap_or(0).max(15) as u16;
        let [left, right] = Layout::horizontal([Constraint::Length(name_width + 23), Constraint::Min(0)]).areas(area);
        let selected = Style::new().add_modifier(Modifier::REVERSED);
        let mut rows: Vec<Row> = adjusters
            .iter()
            .enumerate()
            .map(|(i, a)| {
                let row = Row::new([a.to_string(), a.show_short(setup, a.position(setup))]);
                if i == self.selected { row.style(selected) } else { row }
            })
            .collect();
        let targets = Row::new(["targets".to_string(), "(enter: type them)".to_string()]);
        rows.push(if self.selected == adjusters.len() { targets.style(selected) } else { targets });
        let list = Table::new(rows, [Constraint::Length(name_width), Constraint::Min(10)])
            .header(Row::new(["adjuster", "position"]).style(Style::new().add_modifier(Modifier::UNDERLINED)))
            .block(Block::new().borders(Borders::ALL).title(" adjusters (+/- one unit) "));
        frame.render_widget(list, left);

        let eq = match &self.now {
            Some(Ok(eq)) => eq,
            Some(Err(reason)) => {
                let text = format!("No static equilibrium for this setup:\n{reason}");
                let block = Block::new().borders(Borders::ALL).title(" pad ");
                frame.render_widget(Paragraph::new(text).wrap(Wrap { trim: false }).block(block), right);
                return;
            }
            None => return,
        };
        let before = self.before.as_ref();
        let opt = |v: Option<f64>, scale: f64, d: usize| v.map_or("-".to_string(), |v| format!("{:.d$}", v * scale));
        let corner_rows: Vec<Row> = corner_names()
            .into_iter()
            .enumerate()
            .map(|(k, name)| {
                let c = eq.corners.all()[k];
                let b = before.map(|b| b.corners.all()[k]);
                let height = c.ride_height.unwrap_or(c.ride_height_change);
                let b_height = b.map(|b| b.ride_height.unwrap_or(b.ride_height_change));
                Row::new([
                    Cell::from(name),
                    Cell::from(kg(c.load)),
                    delta(c.load, b.map(|b| b.load), 1.0 / STANDARD_GRAVITY, 2),
                    Cell::from(opt(c.measured_load, 1.0 / STANDARD_GRAVITY, 2)),
                    Cell::from(format!("{:.2}", height * 1e3)),
                    delta(height, b_height, 1e3, 2),
                    Cell::from(opt(c.measured_ride_height, 1e3, 2)),
                    Cell::from(format!("{:.0}", c.spring_force)),
                    Cell::from(format!("{:.3}", c.camber.to_degrees())),
                    delta(c.camber, b.map(|b| b.camber), 180.0 / std::f64::consts::PI, 3),
                    Cell::from(format!("{:.3}", c.toe.to_degrees())),
                ])
            })
            .collect();
        let height_title = if eq.corners.fl.ride_height.is_some() { "rh mm" } else { "rise mm" };
        let [corners_area, totals_area] =
            Layout::vertical([Constraint::Length(corner_rows.len() as u16 + 3), Constraint::Min(0)]).areas(right);
        let widths = [3, 7, 6, 6, 7, 6, 6, 6, 7, 6, 6].map(Constraint::Length);
        let header = ["", "wt kg", "Δ", "meas.", height_title, "Δ", "meas.", "spr N", "camber", "Δ", "toe"];
        let table = Table::new(corner_rows, widths)
            .header(Row::new(header).style(Style::new().add_modifier(Modifier::UNDERLINED)))
            .block(Block::new().borders(Borders::ALL).title(" pad: corners (camber to the pad, toe to the car, deg) "));
        frame.render_widget(table, corners_area);
        let measured = eq.measured_cross_weight.map_or(String::new(), |m| format!(" (measured {:.2} %)", m * 100.0));
        let cross_delta = before.map_or(String::new(), |b| {
            let d = (eq.cross_weight - b.cross_weight) * 100.0;
            if d.abs() >= 0.005 { format!("  Δ {d:+.2}") } else { String::new() }
        });
        let rake = eq.rake.map_or("rake: -".to_string(), |r| format!("rake {:.3} deg", r.to_degrees()));
        let text = format!(
            "cross weight {:.2} %{cross_delta}{measured}\nfront weight {:.2} %\n{rake}\nfront heave wheel rate {:.2} N/mm, rear {:.2} N/mm\n\
             damping ratio heave front {:.3}, rear {:.3}; roll front {:.3}, rear {:.3}",
            eq.cross_weight * 100.0,
            eq.front_weight * 100.0,
            eq.axles.front.heave_wheel_rate / 1e3,
            eq.axles.rear.heave_wheel_rate / 1e3,
            eq.axles.front.heave_damping_ratio,
            eq.axles.rear.heave_damping_ratio,
            eq.axles.front.roll_damping_ratio,
            eq.axles.rear.roll_damping_ratio,
        );
        let block = Block::new().borders(Borders::ALL).title(" pad: car ");
        frame.render_widget(Paragraph::new(text).block(block), totals_area);
    }
}
