//! The Ride tab: the static ride quantities of the setup, from the same
//! rows the `ride` command prints (`ride::quantities`): a per-axle table
//! (motion ratios, wheel and ride rates, frequencies, damping ratios, roll
//! stiffness, loads) and the car summary (heave/pitch/roll, roll gradient,
//! LLTD). Values are coloured against the setup's target bands (green
//! inside, red and `!` outside) and, with a baseline marked, show their
//! change from it.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::widgets::{Block, Borders, Cell, Paragraph, Row, Table, Wrap};

use super::Tab;
use crate::ride::quantities::{BandStatus, axle_quantities, car_quantities};
use crate::ride::quantities::{display_value, label_with_unit};
use crate::tui::action::Action;
use crate::tui::app::Model;
use crate::units::Dimension;

/// The Ride tab (no view state: everything fits on one screen).
#[derive(Debug, Default)]
pub struct RideTab;

fn status_style(status: BandStatus) -> Style {
    match status {
        BandStatus::NoTarget => Style::new(),
        BandStatus::Inside => Style::new().fg(Color::Green),
        BandStatus::Outside => Style::new().fg(Color::Red).add_modifier(Modifier::BOLD),
    }
}

fn value_cell(si: f64, dimension: Dimension, status: BandStatus) -> Cell<'static> {
    Cell::from(display_value(si, dimension, status)).style(status_style(status))
}

/// Change from the baseline in display units: `+0.123`; empty when equal.
fn delta_cell(now: f64, base: Option<f64>, dimension: Dimension) -> Cell<'static> {
    let Some(base) = base else { return Cell::from("") };
    let d = now - base;
    if d.abs() <= 1e-12 * now.abs().max(base.abs()) {
        return Cell::from("");
    }
    let text = display_value(d, dimension, BandStatus::NoTarget);
    let text = if d > 0.0 { format!("+{text}") } else { text };
    Cell::from(text).style(Style::new().fg(Color::Yellow))
}

impl Tab for RideTab {
    fn title(&self) -> &'static str {
        "Ride"
    }

    fn update(&mut self, _model: &mut Model, _action: &Action) {}

    fn render(&self, model: &Model, frame: &mut Frame, area: Rect) {
        let report = match &model.ride {
            Ok(report) => report,
            Err(reason) => {
                let text = format!("The ride quantities cannot be computed for this setup:\n{reason}");
                let block = Block::new().borders(Borders::ALL).title(" ride ");
                frame.render_widget(Paragraph::new(text).wrap(Wrap { trim: false }).block(block), area);
                return;
            }
        };
        let targets = &model.setup().targets;
        let base = model.baseline.as_ref().and_then(|b| b.ride.as_ref().map(|r| (r, &b.setup.targets)));
        let base_axle = base.map(|(r, t)| axle_quantities(r, t));
        let base_car = base.map(|(r, t)| car_quantities(r, t));
        let header_style = Style::new().add_modifier(Modifier::UNDERLINED);

        let axle_rows: Vec<Row> = axle_quantities(report, targets)
            .iter()
            .enumerate()
            .map(|(i, q)| {
                let b = base_axle.as_ref().and_then(|rows| rows.get(i)).filter(|b| b.key == q.key);
                Row::new([
                    Cell::from(label_with_unit(q.label, q.dimension)),
                    value_cell(q.front, q.dimension, q.status[0]),
                    value_cell(q.rear, q.dimension, q.status[1]),
                    delta_cell(q.front, b.map(|b| b.front), q.dimension),
                    delta_cell(q.rear, b.map(|b| b.rear), q.dimension),
                ])
            })
            .collect();
        let car = car_quantities(report, targets);
        let half = car.len().div_ceil(2);
        let car_cells = |i: usize| -> [Cell<'static>; 3] {
            match car.get(i) {
                Some(q) => {
                    let b = base_car.as_ref().and_then(|rows| rows.get(i)).filter(|b| b.key == q.key);
                    [
                        Cell::from(label_with_unit(q.label, q.dimension)),
                        value_cell(q.value, q.dimension, q.status),
                        delta_cell(q.value, b.map(|b| b.value), q.dimension),
                    ]
                }
                None => [Cell::from(""), Cell::from(""), Cell::from("")],
            }
        };
        let car_rows: Vec<Row> = (0..half)
            .map(|i| {
                let [a, b, c] = car_cells(i);
                let [d, e, f] = car_cells(i + half);
                Row::new([a, b, c, d, e, f])
            })
            .collect();

        let [axle_area, car_area, legend_area] = Layout::vertical([
            Constraint::Length(axle_rows.len() as u16 + 3),
            Constraint::Length(car_rows.len() as u16 + 3),
            Constraint::Min(0),
        ])
        .areas(area);
        let delta_header = if base.is_some() { ["Δ front", "Δ rear"] } else { ["", ""] };
        let axle = Table::new(
            axle_rows,
            [
                Constraint::Length(40),
                Constraint::Length(11),
                Constraint::Length(11),
                Constraint::Length(11),
                Constraint::Length(11),
            ],
        )
        .header(
            Row::new(["per wheel / per axle", "front", "rear", delta_header[0], delta_header[1]]).style(header_style),
        )
        .block(Block::new().borders(Borders::ALL).title(" ride: per axle "));
        frame.render_widget(axle, axle_area);
        let delta = if base.is_some() { "Δ" } else { "" };
        let car_table = Table::new(
            car_rows,
            [
                Constraint::Length(36),
                Constraint::Length(9),
                Constraint::Length(8),
                Constraint::Length(36),
                Constraint::Length(9),
                Constraint::Length(8),
            ],
        )
        .header(Row::new(["car", "value", delta, "car", "value", delta]).style(header_style))
        .block(Block::new().borders(Borders::ALL).title(" ride: car "));
        frame.render_widget(car_table, car_area);
        let legend = if base.is_some() {
            "green: inside the target band   red !: outside   Δ: change from the baseline"
        } else {
            "green: inside the target band   red !: outside   (b marks a baseline to compare)"
        };
        frame.render_widget(Paragraph::new(legend), legend_area);
    }
}
