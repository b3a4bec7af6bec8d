//! Posing a full-car problem from a setup: the pieces the CLI
//! (`cli::optimise_full_car`) and the TUI Optimise tab share, so both pose
//! the same problem from the same choices.

use super::OptimiseError;
use super::catalogue::Step;
use super::problem::{Element, Scenario, Variable};
use crate::dynamics::scenario_file::{own_scenario, parse_scenario};
use crate::setup::{Setup, Suspension};

/// The variables a setup's layout offers, in `variable_names` order:
/// every name whose element exists in `setup` (decoupled: heave/roll
/// spring and damper per axle; corner: spring, bar (where fitted), damper).
pub fn layout_variables(setup: &Setup) -> Vec<String> {
    super::problem::variable_names()
        .into_iter()
        .filter(|name| Variable::new(name, None, None).is_ok_and(|v| v.get(setup).is_ok_and(|x| x > 0.0)))
        .collect()
}

/// A class or PSD road at `speed` [m/s] with `weight`, numbered `index` in
/// a scenario (`dynamics::scenario_file::road_run`, under the optimiser's name).
pub use crate::dynamics::scenario_file::road_run as road_scenario;

/// The scenarios of a scenario file's text (`file` names it in errors).
pub fn file_scenarios(text: &str, file: &str) -> Result<Vec<Scenario>, String> {
    parse_scenario(text, file).map_err(|e| e.to_string())
}

/// The optimiser's default road: the setup's own (`[scenario]`), else
/// class C at 60 km/h (`dynamics::scenario_file::own_scenario`).
pub fn own_road(setup: &Setup) -> Result<Scenario, OptimiseError> {
    own_scenario(setup).map_err(|e| OptimiseError::Road { reason: format!("the setup's scenario.{e}") })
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

/// Default spring catalogue step where the setup gives none: 25 lbf/in
/// (race springs are sold in these steps), 4378.17 N/m [N/m].
pub const SPRING_STEP: f64 = 25.0 * 4.448_221_615_260_5 / 0.0254;

/// Default damper (and bar) step where the setup gives no click map: 2 %
/// of the force per adjuster click [-].
pub const RATIO_STEP: f64 = 0.02;

/// The default catalogue of `variable` in `setup`: the setup's own where it
/// gives one, else the built-in default.
///
/// - Springs (heave, roll, corner): the axle's `spring_catalogue`, its
///   `rates` (to [`super::catalogue::SIGNIFICANT_DIGITS`]) or multiples of
///   its `step`; without one, multiples of [`SPRING_STEP`] (25 lbf/in).
/// - Dampers: the coefficients of the damper's `click_map`
///   (`[axle.dampers.heave|roll|corner]`); without one, [`RATIO_STEP`]
///   (2 %) steps about the baseline.
/// - Bars: 2 % steps (blade or arm positions, not bought in steps).
pub fn default_step(setup: &Setup, variable: &Variable) -> Step {
    let axle = if variable.front { &setup.front } else { &setup.rear };
    match variable.element {
        Element::HeaveSpring | Element::RollSpring | Element::Spring => match &axle.spring_catalogue {
            Some(c) => match (&c.rates, c.step) {
                (Some(rates), _) => Step::values(rates.iter().map(|r| r.si()).collect()),
                (None, Some(step)) => Step::Multiple(step.si()),
                (None, None) => Step::Multiple(SPRING_STEP),
            },
            None => Step::Multiple(SPRING_STEP),
        },
        Element::HeaveDamper | Element::RollDamper | Element::Damper => {
            let dampers = axle.dampers.as_ref();
            let spec = match (&axle.suspension, variable.element) {
                (Suspension::Decoupled(_), Element::HeaveDamper) => dampers.and_then(|d| d.heave.as_ref()),
                (Suspension::Decoupled(_), Element::RollDamper) => dampers.and_then(|d| d.roll.as_ref()),
                (Suspension::Corner(_), Element::Damper) => dampers.and_then(|d| d.corner.as_ref()),
                _ => None,
            };
            let clicks = spec.and_then(|s| s.click_map.as_ref()).map(|m| m.coefficients()).unwrap_or_default();
            if clicks.len() >= 2 { Step::values(clicks) } else { Step::Ratio(RATIO_STEP) }
        }
        Element::Bar => Step::Ratio(RATIO_STEP),
    }
}

/// Every element of the setup's layout as a variable, with the default
/// bounds (1/4 to 4 times the baseline) and its default step.
pub fn default_variables(setup: &Setup) -> Vec<Variable> {
    layout_variables(setup)
        .iter()
        .filter_map(|name| Variable::new(name, None, None).ok())
        .map(|v| Variable { step: Some(default_step(setup, &v)), ..v })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::{RoadClass, RoadPsd};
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

    /// Steps from the shipped setups' own data, against the values typed in
    /// the files: FSAE springs in 2.5 N/mm steps, its front heave damper's
    /// click map 300 N s/m x 1.05^k, k = 0..=25 (to 4 digits: 300, 315, 330.8,
    /// ...); the club's listed front rates and click coefficients; its bars
    /// (no catalogue) in 2 % steps; a setup without any: 25 lbf/in and 2 %.
    #[test]
    fn default_steps_come_from_the_setups_catalogue_and_click_map() {
        let doc = SetupDocument::embedded_default().unwrap();
        let fsae = doc.setup();
        let var = |name: &str| Variable::new(name, None, None).unwrap();
        assert_eq!(default_step(fsae, &var("front_heave_spring")), Step::Multiple(2500.0));
        let Step::Values(clicks) = default_step(fsae, &var("front_heave_damper")) else { panic!("no click map") };
        assert_eq!(clicks.len(), 26);
        assert_eq!(&clicks[..3], &[300.0, 315.0, 330.8]);
        assert_eq!(clicks[25], 1016.0); // 300 x 1.05^25 = 1015.9
        let text = std::fs::read_to_string("setups/club_single_seater.toml").unwrap();
        let club = crate::setup::parse_setup(&text, "club").unwrap();
        let Step::Values(rates) = default_step(&club, &var("front_spring")) else { panic!("no rates") };
        assert_eq!(rates, [50e3, 55e3, 60e3, 65e3, 70e3, 75e3, 80e3, 90e3, 100e3]);
        let Step::Values(damper) = default_step(&club, &var("rear_damper")) else { panic!("no click map") };
        assert_eq!((damper[0], damper[6], damper.len()), (4000.0, 5850.0, 12));
        assert_eq!(default_step(&club, &var("front_bar")), Step::Ratio(0.02));
        let mut bare = club.clone();
        (bare.front.spring_catalogue, bare.front.dampers) = (None, None);
        assert_eq!(default_step(&bare, &var("front_spring")), Step::Multiple(SPRING_STEP));
        assert_eq!(default_step(&bare, &var("front_damper")), Step::Ratio(RATIO_STEP));
        // 25 lbf/in = 25 x 4.4482216152605 N / 0.0254 m = 4378.17 N/m.
        assert!((SPRING_STEP - 4_378.170_881).abs() < 1e-3);
    }

    /// The setup's `[scenario]` is the default road, named as written; a
    /// setup without one gets class C (ISO 8608 geometric mean 256e-6 m^3)
    /// at 60 km/h.
    #[test]
    fn the_own_road_is_the_setups_scenario_else_class_c_at_60() {
        let text = std::fs::read_to_string("setups/road_car_hatchback.toml").unwrap();
        let road_car = crate::setup::parse_setup(&text, "road car").unwrap();
        let own = own_road(&road_car).unwrap();
        assert_eq!(own.name, "country road, class C, 80 km/h");
        assert!((own.run.speed - 80.0 / 3.6).abs() < 1e-12 && (own.run.psd.gd_n0 - 256e-6).abs() < 1e-15);
        let doc = SetupDocument::embedded_default().unwrap();
        let default = own_road(doc.setup()).unwrap();
        assert_eq!(default.name, "class C 60 km/h");
        assert!((default.run.speed - 60.0 / 3.6).abs() < 1e-12 && (default.run.psd.gd_n0 - 256e-6).abs() < 1e-15);
        assert_eq!((default.run.seed, default.weight), (1, 1.0));
    }

    #[test]
    fn a_class_scenario_is_named_and_keeps_its_road() {
        let psd = RoadPsd::iso_class(RoadClass::C);
        let s = road_scenario(psd, Some(RoadClass::C), 60.0 / 3.6, 1.0, None, 0);
        assert_eq!(s.name, "class C 60 km/h");
        assert_eq!(s.run.psd, psd);
        assert_eq!(s.run.seed, 1);
        // ISO 8608 class C geometric mean: Gd(n0) = 256e-6 m^3.
        assert!((s.run.psd.gd_n0 - 256e-6).abs() < 1e-12);
    }
}
