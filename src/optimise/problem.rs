//! The full-car design problem as an engineer poses it: which elements of
//! the setup are free (with bounds and an optional catalogue step), on which
//! roads at which speeds with which weights, how comfort, road holding and
//! travel use are weighted, and which limits must hold.
//!
//! Variables are the elements as the setup file writes them (at the
//! element, not at the wheel): springs [N/m], bars [N/m], damper low-speed
//! coefficients [N s/m]. The linear ride models use a damper's mean
//! bump/rebound slope (see `dynamics::model`), so a bump/rebound ratio has
//! no effect on any spectral quantity and is not offered as a variable.

use super::OptimiseError;
use super::catalogue::Step;
use crate::dynamics::scenario::GridMemo;
use crate::kinematics::Resolved;
use crate::setup::{Setup, Suspension};
use crate::units::{Damping, Dimension, Stiffness};

/// An element of an axle that a design variable sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Element {
    /// Decoupled heave spring [N/m].
    HeaveSpring,
    /// Decoupled roll spring [N/m].
    RollSpring,
    /// Decoupled heave damper [N s/m].
    HeaveDamper,
    /// Decoupled roll damper [N s/m].
    RollDamper,
    /// Corner spring [N/m].
    Spring,
    /// Anti-roll bar rate [N/m].
    Bar,
    /// Corner damper [N s/m].
    Damper,
}

const ELEMENTS: [(&str, Element); 7] = [
    ("heave_spring", Element::HeaveSpring),
    ("roll_spring", Element::RollSpring),
    ("heave_damper", Element::HeaveDamper),
    ("roll_damper", Element::RollDamper),
    ("spring", Element::Spring),
    ("bar", Element::Bar),
    ("damper", Element::Damper),
];

impl Element {
    fn key(self) -> &'static str {
        ELEMENTS.iter().find(|(_, e)| *e == self).map(|(k, _)| *k).unwrap_or("")
    }

    fn decoupled(self) -> bool {
        matches!(self, Element::HeaveSpring | Element::RollSpring | Element::HeaveDamper | Element::RollDamper)
    }

    /// Heave, roll or corner spring (not a bar, not a damper).
    pub fn is_spring(self) -> bool {
        matches!(self, Element::HeaveSpring | Element::RollSpring | Element::Spring)
    }

    /// Stiffness for springs and bars, damping for dampers.
    pub fn dimension(self) -> Dimension {
        match self {
            Element::HeaveDamper | Element::RollDamper | Element::Damper => Dimension::Damping,
            _ => Dimension::Stiffness,
        }
    }
}

/// Every variable name `Variable::new` accepts.
pub fn variable_names() -> Vec<String> {
    ["front", "rear"].iter().flat_map(|a| ELEMENTS.iter().map(move |(k, _)| format!("{a}_{k}"))).collect()
}

/// One design variable: an axle's element, its bounds and catalogue step.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Variable {
    /// `front_heave_spring`, `rear_bar`, ...
    pub name: String,
    /// Front axle (else rear).
    pub front: bool,
    /// Which element of the axle.
    pub element: Element,
    /// Bounds on the element [N/m or N s/m]; `None`: 1/4 to 4 times the baseline.
    pub bounds: Option<(f64, f64)>,
    /// Catalogue of the element (multiples of a step, or ratio steps about
    /// the baseline); `None`: continuous.
    pub step: Option<Step>,
}

/// Default range of a free element about its baseline [-].
pub const DEFAULT_RANGE: (f64, f64) = (0.25, 4.0);

impl Variable {
    /// A variable by name (see [`variable_names`]) with optional bounds and
    /// a step the element comes in multiples of [SI].
    pub fn new(name: &str, bounds: Option<(f64, f64)>, step: Option<f64>) -> Result<Variable, OptimiseError> {
        let unknown =
            || OptimiseError::UnknownVariable { name: name.to_string(), allowed: variable_names().join(", ") };
        let (front, key) = if let Some(k) = name.strip_prefix("front_") {
            (true, k)
        } else if let Some(k) = name.strip_prefix("rear_") {
            (false, k)
        } else {
            return Err(unknown());
        };
        let element = ELEMENTS.iter().find(|(k, _)| *k == key).map(|(_, e)| *e).ok_or_else(unknown)?;
        if let Some((lo, hi)) = bounds
            && !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi >= lo)
        {
            return Err(OptimiseError::BadRange { variable: name.to_string(), range: format!("{lo}..{hi}") });
        }
        if let Some(s) = step
            && !(s.is_finite() && s > 0.0)
        {
            return Err(OptimiseError::BadParameter { name: format!("{name} catalogue step"), value: s });
        }
        Ok(Variable { name: name.to_string(), front, element, bounds, step: step.map(Step::Multiple) })
    }

    /// Dotted path of the element in the setup file.
    pub fn setup_path(&self) -> String {
        let axle = if self.front { "front" } else { "rear" };
        let key = match self.element {
            Element::Bar => "corner.bar_rate".to_string(),
            e if e.decoupled() => format!("decoupled.{}", e.key()),
            e => format!("corner.{}", e.key()),
        };
        format!("{axle}.suspension.{key}")
    }

    /// The element's value in `setup` [N/m or N s/m].
    pub fn get(&self, setup: &Setup) -> Result<f64, OptimiseError> {
        let axle = if self.front { &setup.front } else { &setup.rear };
        let value = match (&axle.suspension, self.element) {
            (Suspension::Decoupled(d), Element::HeaveSpring) => Some(d.heave_spring.si()),
            (Suspension::Decoupled(d), Element::RollSpring) => Some(d.roll_spring.si()),
            (Suspension::Decoupled(d), Element::HeaveDamper) => Some(d.heave_damper.si()),
            (Suspension::Decoupled(d), Element::RollDamper) => Some(d.roll_damper.si()),
            (Suspension::Corner(c), Element::Spring) => Some(c.spring.si()),
            (Suspension::Corner(c), Element::Damper) => Some(c.damper.si()),
            (Suspension::Corner(c), Element::Bar) => {
                return c.bar_rate.map(|b| b.si()).ok_or_else(|| OptimiseError::UnsupportedVariable {
                    name: self.name.clone(),
                    reason: "the axle has no anti-roll bar (give bar_rate and bar_motion_ratio first)".to_string(),
                });
            }
            _ => None,
        };
        value.ok_or_else(|| OptimiseError::UnsupportedVariable {
            name: self.name.clone(),
            reason: "the axle has the other suspension layout (heave_/roll_ spring and damper for decoupled; \
                     spring, bar, damper for corner)"
                .to_string(),
        })
    }

    /// Set the element in `setup` to `value` [N/m or N s/m] (layout checked by [`Variable::get`]).
    pub fn set(&self, setup: &mut Setup, value: f64) {
        let axle = if self.front { &mut setup.front } else { &mut setup.rear };
        match (&mut axle.suspension, self.element) {
            (Suspension::Decoupled(d), Element::HeaveSpring) => d.heave_spring = Stiffness::new(value),
            (Suspension::Decoupled(d), Element::RollSpring) => d.roll_spring = Stiffness::new(value),
            (Suspension::Decoupled(d), Element::HeaveDamper) => d.heave_damper = Damping::new(value),
            (Suspension::Decoupled(d), Element::RollDamper) => d.roll_damper = Damping::new(value),
            (Suspension::Corner(c), Element::Spring) => c.spring = Stiffness::new(value),
            (Suspension::Corner(c), Element::Damper) => c.damper = Damping::new(value),
            (Suspension::Corner(c), Element::Bar) => c.bar_rate = Some(Stiffness::new(value)),
            _ => {}
        }
    }
}

/// One weighted road at a speed: the scenario files' run, one type for both.
pub use crate::dynamics::scenario_file::NamedRun as Scenario;

/// Weights of the three mean squares of the objective [-].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ObjectiveWeights {
    /// On (a_w / g)^2, a_w the Wk-weighted RMS body acceleration.
    pub comfort: f64,
    /// On (sigma_F / F_static)^2, mean over the axles.
    pub grip: f64,
    /// On (sigma_s / s_available)^2, mean over the axles.
    pub travel: f64,
}

/// Limits beyond the setup's `[targets]` (which give ride-frequency,
/// frequency-ratio, damping-ratio, roll-gradient and LLTD bands).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Available travel, static to bump, front and rear [m].
    pub available_travel: (f64, f64),
    /// Standard deviations of travel that must fit the available travel [-].
    pub travel_sigmas: f64,
    /// Largest static wheel sag of the springs [m]; not posed when `None`.
    pub max_static_sag: Option<f64>,
}

/// The posed problem.
#[derive(Debug, Clone)]
pub struct FullCarProblem {
    /// The setup at the start (the baseline), resolved once: every
    /// evaluation edits its rates (`Resolved::edited`), which does not solve
    /// the linkage again.
    pub baseline: Resolved,
    /// The free elements.
    pub variables: Vec<Variable>,
    /// The roads at their speeds, weighted.
    pub scenarios: Vec<Scenario>,
    /// Weights of the objective's terms.
    pub weights: ObjectiveWeights,
    /// Limits beyond the setup's targets.
    pub limits: Limits,
    /// The scenarios' roads sampled on the spectral grid, once for all
    /// iterates (start with `GridMemo::default()`).
    pub grids: GridMemo,
}

impl FullCarProblem {
    /// Check the problem can be posed: variables exist in this layout and are
    /// distinct, weights non-negative with one positive, scenarios present.
    pub fn check(&self) -> Result<(), OptimiseError> {
        if self.variables.is_empty() {
            return Err(OptimiseError::UnknownVariable { name: "(none)".into(), allowed: variable_names().join(", ") });
        }
        for (i, v) in self.variables.iter().enumerate() {
            let value = v.get(&self.baseline)?;
            if !(value.is_finite() && value > 0.0) {
                return Err(OptimiseError::UnsupportedVariable {
                    name: v.name.clone(),
                    reason: format!("its baseline value {value} is not positive"),
                });
            }
            if self.variables[..i].iter().any(|w| w.name == v.name) {
                return Err(OptimiseError::UnsupportedVariable { name: v.name.clone(), reason: "given twice".into() });
            }
        }
        let w = self.weights;
        if [w.comfort, w.grip, w.travel].iter().any(|x| !(x.is_finite() && *x >= 0.0))
            || w.comfort + w.grip + w.travel <= 0.0
        {
            return Err(OptimiseError::BadWeights { weights: format!("{w:?}") });
        }
        if self.scenarios.is_empty() || self.scenarios.iter().all(|s| s.weight <= 0.0) {
            return Err(OptimiseError::Road { reason: "give at least one scenario with a positive weight".into() });
        }
        let l = self.limits;
        for (name, value) in [
            ("available travel front", l.available_travel.0),
            ("available travel rear", l.available_travel.1),
            ("travel sigmas", l.travel_sigmas),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(OptimiseError::BadParameter { name: name.to_string(), value });
            }
        }
        Ok(())
    }

    /// Bounds of each variable [SI].
    pub fn bounds(&self) -> Result<Vec<(f64, f64)>, OptimiseError> {
        self.variables
            .iter()
            .map(|v| {
                let base = v.get(&self.baseline)?;
                Ok(v.bounds.unwrap_or((DEFAULT_RANGE.0 * base, DEFAULT_RANGE.1 * base)))
            })
            .collect()
    }

    /// Baseline values of the variables [SI].
    pub fn baseline_values(&self) -> Result<Vec<f64>, OptimiseError> {
        self.variables.iter().map(|v| v.get(&self.baseline)).collect()
    }

    /// The baseline with the variables set to `values` [SI].
    pub fn setup_at(&self, values: &[f64]) -> Result<Resolved, OptimiseError> {
        let edited = self.baseline.edited(|s| {
            for (v, x) in self.variables.iter().zip(values) {
                v.set(s, *x);
            }
        });
        edited.map_err(|e| OptimiseError::Model(crate::dynamics::model::ModelError::from(e)))
    }
}
