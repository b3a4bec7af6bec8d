//! The run parameters shared by the Response and Ride sim tabs: ride model,
//! ISO 8608 road class, speed (and, for the time domain, road length and
//! seed). Up/down select a parameter, +/- change it.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Paragraph};

use crate::dynamics::ModelKind;
use crate::dynamics::scenario::RoadRun;
use crate::road::{ClassLevel, FrequencyBand, RoadClass, RoadPsd};
use crate::tui::action::Action;

/// Which parameters a tab shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ParamSet {
    /// Model, road class, speed.
    Spectral,
    /// Also road length and seed.
    TimeDomain,
}

/// Run parameters and the selected row.
#[derive(Debug, Clone, PartialEq)]
pub struct RunParams {
    pub set: ParamSet,
    pub model: ModelKind,
    pub class: RoadClass,
    /// Speed [km/h].
    pub speed_kmh: f64,
    /// Road length [m].
    pub length: f64,
    pub seed: u64,
    pub selected: usize,
}

const MODELS: [ModelKind; 3] = [ModelKind::Quarter, ModelKind::Half, ModelKind::Full];

impl RunParams {
    /// The thesis's chapter 3 defaults: full car, class B, 60 km/h.
    pub fn new(set: ParamSet) -> Self {
        RunParams {
            set,
            model: ModelKind::Full,
            class: RoadClass::B,
            speed_kmh: 60.0,
            length: 500.0,
            seed: 1,
            selected: 0,
        }
    }

    fn rows(&self) -> usize {
        match self.set {
            ParamSet::Spectral => 3,
            ParamSet::TimeDomain => 5,
        }
    }

    /// The road and speed as the dynamics module takes them.
    pub fn road_run(&self) -> RoadRun {
        RoadRun {
            psd: RoadPsd::from_class(self.class, ClassLevel::GeometricMean, 2.0)
                .unwrap_or(RoadPsd { gd_n0: 64e-6, w: 2.0 }),
            band: FrequencyBand::ISO,
            speed: self.speed_kmh / 3.6,
            length: self.length,
            dx: 0.05,
            seed: self.seed,
        }
    }

    /// Apply an action; true when a parameter changed (the run must be redone).
    pub fn update(&mut self, action: &Action) -> bool {
        let step = |up: bool| if up { 1 } else { -1 };
        match action {
            Action::Up => self.selected = (self.selected + self.rows() - 1) % self.rows(),
            Action::Down => self.selected = (self.selected + 1) % self.rows(),
            Action::NudgeUp | Action::NudgeDown => {
                let dir = step(*action == Action::NudgeUp);
                match self.selected {
                    0 => {
                        let i = MODELS.iter().position(|m| *m == self.model).unwrap_or(2) as i64;
                        self.model = MODELS[(i + dir).rem_euclid(3) as usize];
                    }
                    1 => {
                        let i = RoadClass::ALL.iter().position(|c| *c == self.class).unwrap_or(1) as i64;
                        self.class = RoadClass::ALL[(i + dir).clamp(0, 7) as usize];
                    }
                    2 => self.speed_kmh = (self.speed_kmh + 10.0 * dir as f64).clamp(10.0, 300.0),
                    3 => self.length = (self.length + 100.0 * dir as f64).clamp(100.0, 5000.0),
                    _ => self.seed = (self.seed as i64 + dir).max(1) as u64,
                }
                return true;
            }
            _ => {}
        }
        false
    }

    /// Draw the parameter panel.
    pub fn render(&self, frame: &mut Frame, area: Rect) {
        let model = match self.model {
            ModelKind::Quarter => "quarter car (front)",
            ModelKind::Half => "half car",
            ModelKind::Full => "full car",
        };
        let mut rows = vec![
            ("model", model.to_string()),
            ("road", format!("ISO 8608 class {} (w = 2)", self.class.letter())),
            ("speed", format!("{:.0} km/h", self.speed_kmh)),
        ];
        if self.set == ParamSet::TimeDomain {
            rows.push(("length", format!("{:.0} m", self.length)));
            rows.push(("seed", self.seed.to_string()));
        }
        let lines: Vec<Line> = rows
            .into_iter()
            .enumerate()
            .map(|(i, (name, value))| {
                let style =
                    if i == self.selected { Style::new().add_modifier(Modifier::REVERSED) } else { Style::new() };
                Line::from(vec![
                    Span::styled(format!("{name:<7}"), Style::new().fg(Color::Cyan)),
                    Span::styled(value, style),
                ])
            })
            .collect();
        let block = Block::new().borders(Borders::ALL).title(" run (up/down, +/-) ");
        frame.render_widget(Paragraph::new(lines).block(block), area);
    }
}
