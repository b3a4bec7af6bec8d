//! The quarter-car conic problem posed from a setup, and its answer mapped
//! back to the setup's elements.
//!
//! The quarter car is [`crate::dynamics::build_model`]'s (one corner of an
//! axle in heave: M = m_s / 2, m = m_u / 2, heave wheel rate, heave wheel
//! damping, tyre) with the tyre damping removed, since the tyre-load
//! variance is unbounded with it (see `dynamics::lyapunov`). The wheel rate
//! and damping are affine in the chosen element (energy balance of
//! `ride::installation`, MR = wheel travel per element travel: decoupled
//! heave element k_el = 2 MR^2 k_w with MR the heave mode ratio, since one
//! element serves two corners; corner spring k_el = MR^2 k_w, the bar not
//! acting in heave; dampers likewise), so the map is read off the
//! model itself at two element values rather than re-derived here:
//! k_w = offset + gain k_el, and back k_el = (k_w - offset) / gain.

use super::OptimiseError;
use super::quarter_car_conic::{QuarterCarPoint, QuarterCarProblem, VariableRange, Weights};
use super::quarter_car_variance::QuarterCarMasses;
use crate::dynamics::{ModelKind, RideModel, build_model};
use crate::kinematics::Resolved;
use crate::setup::{Setup, Suspension};
use crate::units::{Damping, Stiffness};

/// Which element a design variable sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ElementKind {
    /// A spring (corner, heave or roll element).
    Spring,
    /// A damper (corner, heave or roll element).
    Damper,
}

/// A design variable of the quarter-car problem.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct DesignVariable {
    /// `front_heave_spring`, `rear_damper`, ...
    pub name: String,
    /// The element is on the front axle (else the rear).
    pub front: bool,
    /// Spring or damper.
    pub kind: ElementKind,
    /// Bounds on the element [N/m or N s/m]; `None`: 1/4 to 4 times the baseline.
    pub bounds: Option<(f64, f64)>,
}

const NAMES: [&str; 8] = [
    "front_heave_spring",
    "front_heave_damper",
    "rear_heave_spring",
    "rear_heave_damper",
    "front_spring",
    "front_damper",
    "rear_spring",
    "rear_damper",
];

/// Default range of a free element about its baseline [-].
const DEFAULT_RANGE: (f64, f64) = (0.25, 4.0);

impl DesignVariable {
    /// A variable by name (see `NAMES`), with optional element bounds [SI].
    pub fn new(name: &str, bounds: Option<(f64, f64)>) -> Result<Self, OptimiseError> {
        if !NAMES.contains(&name) {
            return Err(OptimiseError::UnknownVariable { name: name.to_string(), allowed: NAMES.join(", ") });
        }
        let front = name.starts_with("front_");
        let kind = if name.ends_with("spring") { ElementKind::Spring } else { ElementKind::Damper };
        Ok(DesignVariable { name: name.to_string(), front, kind, bounds })
    }

    fn decoupled(&self) -> bool {
        self.name.contains("heave")
    }

    /// Dotted path of the element in the setup file.
    pub fn setup_path(&self) -> String {
        let axle = if self.front { "front" } else { "rear" };
        let key = match (self.decoupled(), self.kind) {
            (true, ElementKind::Spring) => "decoupled.heave_spring",
            (true, ElementKind::Damper) => "decoupled.heave_damper",
            (false, ElementKind::Spring) => "corner.spring",
            (false, ElementKind::Damper) => "corner.damper",
        };
        format!("{axle}.suspension.{key}")
    }
}

/// The element the quarter car's spring or damper is, on an axle of `setup`.
fn element(setup: &Setup, front: bool, kind: ElementKind) -> f64 {
    let axle = if front { &setup.front } else { &setup.rear };
    match (&axle.suspension, kind) {
        (Suspension::Decoupled(d), ElementKind::Spring) => d.heave_spring.si(),
        (Suspension::Decoupled(d), ElementKind::Damper) => d.heave_damper.si(),
        (Suspension::Corner(c), ElementKind::Spring) => c.spring.si(),
        (Suspension::Corner(c), ElementKind::Damper) => c.damper.si(),
    }
}

/// `setup` with the element set to `value` [N/m or N s/m].
pub fn with_element(setup: &Setup, front: bool, kind: ElementKind, value: f64) -> Setup {
    let mut s = setup.clone();
    let axle = if front { &mut s.front } else { &mut s.rear };
    match (&mut axle.suspension, kind) {
        (Suspension::Decoupled(d), ElementKind::Spring) => d.heave_spring = Stiffness::new(value),
        (Suspension::Decoupled(d), ElementKind::Damper) => d.heave_damper = Damping::new(value),
        (Suspension::Corner(c), ElementKind::Spring) => c.spring = Stiffness::new(value),
        (Suspension::Corner(c), ElementKind::Damper) => c.damper = Damping::new(value),
    }
    s
}

/// `setup` without tyre damping (the quarter car the closed forms describe).
pub fn without_tyre_damping(setup: &Setup) -> Setup {
    let mut s = setup.clone();
    for axle in [&mut s.front, &mut s.rear] {
        axle.tyre_damping = None;
        axle.tyre_damping_ratio = None;
    }
    s
}

/// Wheel rate [N/m] and wheel damping [N s/m] of a quarter-car model.
pub fn quarter_car_rates(model: &RideModel) -> (f64, f64) {
    (-model.stiffness[(0, 1)], -model.damping[(0, 1)])
}

/// The road and objective of a run.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SetupRun {
    /// One-sided road velocity PSD G_v [m^2/s^2 per Hz] (w = 2 road at speed).
    pub velocity_psd: f64,
    /// Weights of the objective's mean squares.
    pub weights: Weights,
    /// Available travel [m]; the axle's bump-stop gap when `None`.
    pub available_travel: Option<f64>,
    /// Standard deviations of travel that must fit [-].
    pub travel_sigmas: f64,
}

/// A quarter-car problem posed from a setup, with the element maps.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct QuarterCarStudy {
    /// The axle is the front one (else the rear).
    pub front: bool,
    /// The problem in wheel terms.
    pub problem: QuarterCarProblem,
    /// The setup elements the problem's variables map to.
    pub variables: Vec<DesignVariable>,
    /// Wheel rate = offset [N/m] + gain [-] x element spring [N/m].
    pub spring_map: (f64, f64),
    /// Wheel damping = offset [N s/m] + gain [-] x element damper [N s/m].
    pub damper_map: (f64, f64),
}

impl QuarterCarStudy {
    /// Element value [N/m or N s/m] of `variable` at a quarter-car point.
    pub fn element_at(&self, variable: &DesignVariable, point: &QuarterCarPoint) -> f64 {
        let ((offset, gain), wheel) = match variable.kind {
            ElementKind::Spring => (self.spring_map, point.rate),
            ElementKind::Damper => (self.damper_map, point.damping),
        };
        (wheel - offset) / gain
    }

    /// `setup` with every design variable set to its value at `point`.
    pub fn apply(&self, setup: &Setup, point: &QuarterCarPoint) -> Setup {
        self.variables.iter().fold(setup.clone(), |s, v| with_element(&s, v.front, v.kind, self.element_at(v, point)))
    }
}

/// `setup` after `edit`, as an optimiser error when the edit does not resolve.
fn edited(setup: &Resolved, edit: impl FnOnce(&mut Setup)) -> Result<Resolved, OptimiseError> {
    setup.edited(edit).map_err(|e| OptimiseError::Model(crate::dynamics::model::ModelError::from(e)))
}

/// Affine map wheel = offset + gain element, read off the model at the
/// baseline and twice the baseline element.
fn element_map(setup: &Resolved, var: &DesignVariable) -> Result<(f64, f64), OptimiseError> {
    let base = element(setup, var.front, var.kind);
    let wheel = |s: &Resolved| -> Result<f64, OptimiseError> {
        let (k, c) = quarter_car_rates(&build_model(s, ModelKind::Quarter, var.front)?);
        Ok(if var.kind == ElementKind::Spring { k } else { c })
    };
    let doubled = edited(setup, |s| *s = with_element(s, var.front, var.kind, 2.0 * base))?;
    let (w1, w2) = (wheel(setup)?, wheel(&doubled)?);
    let gain = (w2 - w1) / base;
    if !(gain.is_finite() && gain > 1e-12) {
        return Err(OptimiseError::UnsupportedVariable {
            name: var.name.clone(),
            reason: "it does not act on the quarter car (a [dampers] curve overrides the linear coefficient, \
                     or the element is zero)"
                .to_string(),
        });
    }
    Ok((w1 - gain * base, gain))
}

/// Pose the quarter-car problem for `variables` (one axle's spring and/or
/// damper; the other held at the setup's value) on `run`, with the setup's
/// ride-frequency and damping-ratio targets as constraints.
pub fn quarter_car_study(
    setup: &Resolved,
    variables: &[DesignVariable],
    run: &SetupRun,
) -> Result<QuarterCarStudy, OptimiseError> {
    let names = || variables.iter().map(|v| v.name.as_str()).collect::<Vec<_>>().join(", ");
    let front = variables.first().ok_or_else(|| OptimiseError::MixedAxles { names: "none".to_string() })?.front;
    let layout_ok = |v: &DesignVariable| {
        let axle = if v.front { &setup.front } else { &setup.rear };
        matches!(axle.suspension, Suspension::Decoupled(_)) == v.decoupled()
    };
    if let Some(v) = variables.iter().find(|v| !layout_ok(v)) {
        return Err(OptimiseError::UnsupportedVariable {
            name: v.name.clone(),
            reason: "the axle has the other suspension layout (heave_* for decoupled, spring/damper for corner)"
                .to_string(),
        });
    }
    let kinds: Vec<ElementKind> = variables.iter().map(|v| v.kind).collect();
    let repeated = kinds.len() != 1 && (kinds.len() != 2 || kinds[0] == kinds[1]);
    if variables.iter().any(|v| v.front != front) || repeated {
        return Err(OptimiseError::MixedAxles { names: names() });
    }
    // The variables are rates, which do not move the linkage: the edits
    // below re-apply the resolved kinematics without solving them again.
    let setup = edited(setup, |s| *s = without_tyre_damping(s))?;
    let model = build_model(&setup, ModelKind::Quarter, front)?;
    let (k0, c0) = quarter_car_rates(&model);
    let corner = &model.corners[0];
    let masses = QuarterCarMasses {
        sprung_mass: model.mass[(0, 0)],
        unsprung_mass: model.mass[(1, 1)],
        tyre_rate: corner.tyre_rate,
    };
    let maps = [ElementKind::Spring, ElementKind::Damper].map(|kind| {
        let var = DesignVariable { name: String::new(), front, kind, bounds: None };
        element_map(&setup, &var)
    });
    let range = |kind: ElementKind, baseline: f64, map: (f64, f64)| -> VariableRange {
        match variables.iter().find(|v| v.kind == kind) {
            None => VariableRange::Fixed(baseline),
            Some(v) => {
                let e = element(&setup, front, kind);
                let (lo, hi) = v.bounds.unwrap_or((DEFAULT_RANGE.0 * e, DEFAULT_RANGE.1 * e));
                VariableRange::Free { min: map.0 + map.1 * lo, max: map.0 + map.1 * hi }
            }
        }
    };
    let need = |kind| variables.iter().any(|v| v.kind == kind);
    let spring_map = if need(ElementKind::Spring) { maps[0].clone()? } else { (0.0, 1.0) };
    let damper_map = if need(ElementKind::Damper) { maps[1].clone()? } else { (0.0, 1.0) };
    let axle = if front { &setup.front } else { &setup.rear };
    let available_travel = run.available_travel.or(axle.bump_stop.as_ref().map(|b| b.gap.si())).ok_or_else(|| {
        OptimiseError::BadParameter {
            name: "available travel (the axle has no bump stop: give the travel)".to_string(),
            value: f64::NAN,
        }
    })?;
    let targets = &setup.targets;
    let frequency = if front { &targets.ride_frequency_front } else { &targets.ride_frequency_rear };
    let problem = QuarterCarProblem {
        masses,
        road_intensity: run.velocity_psd / 2.0,
        weights: run.weights,
        static_load: corner.static_load,
        available_travel,
        travel_sigmas: run.travel_sigmas,
        rate: range(ElementKind::Spring, k0, spring_map),
        damping: range(ElementKind::Damper, c0, damper_map),
        baseline: (k0, c0),
        ride_frequency: frequency.as_ref().map(|b| (b.min.si(), b.max.si())),
        damping_ratio_max: targets.damping_ratio.as_ref().map(|b| b.max.si()),
        damping_ratio_min: targets.damping_ratio.as_ref().map(|b| b.min.si()),
    };
    Ok(QuarterCarStudy { front, problem, variables: variables.to_vec(), spring_map, damper_map })
}
