//! Posing a full-car problem from a setup: the pieces the CLI
//! (`cli::optimise_full_car`) and the TUI Optimise tab share, so both pose
//! the same problem from the same choices.

use super::catalogue::Step;
use super::problem::{Element, Scenario, Variable};
use crate::dynamics::scenario::RoadRun;
use crate::dynamics::scenario_file::parse_scenario;
use crate::road::{FrequencyBand, RoadClass, RoadPsd};
use crate::setup::Setup;

/// The variables a setup's layout offers, in `variable_names` order:
/// every name whose element exists in `setup` (decoupled: heave/roll
/// spring and damper per axle; corner: spring, bar (where fitted), damper).
pub fn layout_variables(setup: &Setup) -> Vec<String> {
    super::problem::variable_names()
        .into_iter()
        .filter(|name| Variable::new(name, None, None).is_ok_and(|v| v.get(setup).is_ok_and(|x| x > 0.0)))
        .collect()
}

/// A road `psd` at `speed` [m/s] with objective `weight` [-], as the
/// `index`-th scenario (its seed for the time-domain check is `1 + index`).
/// `label` names it; `None`: `class C 60 km/h` (from `class`) or
/// `Gd 3.200e-5 m^3 w 2 60 km/h`.
pub fn road_scenario(
    psd: RoadPsd,
    class: Option<RoadClass>,
    speed: f64,
    weight: f64,
    label: Option<String>,
    index: usize,
) -> Scenario {
    let name = label.unwrap_or_else(|| {
        let road =
            class.map_or_else(|| format!("Gd {:.3e} m^3 w {}", psd.gd_n0, psd.w), |c| format!("class {}", c.letter()));
        format!("{road} {:.0} km/h", speed * 3.6)
    });
    let run = RoadRun { psd, band: FrequencyBand::ISO, speed, length: 500.0, dx: 0.05, seed: 1 + index as u64 };
    Scenario { name, weight, run }
}

/// The scenarios of a scenario file's text (`file` names it in errors).
pub fn file_scenarios(text: &str, file: &str) -> Result<Vec<Scenario>, String> {
    let runs = parse_scenario(text, file).map_err(|e| e.to_string())?;
    Ok(runs.into_iter().map(|r| Scenario { name: r.name, weight: r.weight, run: r.run }).collect())
}

/// Each axle's available travel [m] (front, rear), the default of the
/// travel constraint: the axle's `available_travel`, else its bump-stop gap;
/// `None` for an axle with neither.
pub fn bump_stop_travel(setup: &Setup) -> (Option<f64>, Option<f64>) {
    let gap = |axle: &crate::setup::Axle| {
        axle.available_travel.map(|t| t.si()).or_else(|| axle.bump_stop.as_ref().map(|b| b.gap.si()))
    };
    (gap(&setup.front), gap(&setup.rear))
}

/// Default spring catalogue step: 25 lbf/in (race springs are sold in
/// these steps), 4378.17 N/m [N/m].
pub const SPRING_STEP: f64 = 25.0 * 4.448_221_615_260_5 / 0.0254;

/// Default damper (and bar) step: 2 % of the force per adjuster click [-].
pub const RATIO_STEP: f64 = 0.02;

/// The default catalogue of an element: springs in multiples of
/// [`SPRING_STEP`] (setups carry no spring catalogue of their own), dampers
/// in [`RATIO_STEP`] steps about the baseline (setups carry no click map;
/// `damper --clicks` fits one from dyno data), bars likewise in 2 % steps
/// (blade or arm positions, not bought in steps).
pub fn default_step(element: Element) -> Step {
    match element {
        Element::HeaveSpring | Element::RollSpring | Element::Spring => Step::Multiple(SPRING_STEP),
        _ => Step::Ratio(RATIO_STEP),
    }
}

/// Every element of the setup's layout as a variable, with the default
/// bounds (1/4 to 4 times the baseline) and its default step.
pub fn default_variables(setup: &Setup) -> Vec<Variable> {
    layout_variables(setup)
        .iter()
        .filter_map(|name| Variable::new(name, None, None).ok())
        .map(|v| Variable { step: Some(default_step(v.element)), ..v })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::ClassLevel;
    use crate::setup::SetupDocument;

    #[test]
    fn the_decoupled_default_offers_its_eight_elements() {
        let doc = SetupDocument::embedded_default().unwrap();
        let names = layout_variables(doc.setup());
        let expected: Vec<String> = ["front", "rear"]
            .iter()
            .flat_map(|a| ["heave_spring", "roll_spring", "heave_damper", "roll_damper"].map(|k| format!("{a}_{k}")))
            .collect();
        assert_eq!(names, expected);
    }

    #[test]
    fn a_class_scenario_is_named_and_keeps_its_road() {
        let psd = RoadPsd::from_class(RoadClass::C, ClassLevel::GeometricMean, 2.0).unwrap();
        let s = road_scenario(psd, Some(RoadClass::C), 60.0 / 3.6, 1.0, None, 0);
        assert_eq!(s.name, "class C 60 km/h");
        assert_eq!(s.run.psd, psd);
        assert_eq!(s.run.seed, 1);
        // ISO 8608 class C geometric mean: Gd(n0) = 256e-6 m^3.
        assert!((s.run.psd.gd_n0 - 256e-6).abs() < 1e-12);
    }
}
