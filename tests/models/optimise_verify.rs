//! `optimise --verify` on the shipped FSAE setup with the defaults a user
//! gets (every element free, default steps, travel from the setup): the
//! predicted change of the objective agrees with the time domain on fresh
//! road seeds (1001..1003, 2 km each) within 5 % on ISO class A and B roads
//! at 60 km/h. The paired standard error must be below 2.5 % of the
//! prediction, so the agreement is not luck of the draw.

use setupbench::optimise::{
    FullCarProblem, Limits, ObjectiveWeights, SolveStatus, SqpOptions, default_variables, optimise, road_scenario,
    verify,
};
use setupbench::road::{RoadClass, RoadPsd};
use setupbench::setup::parse_setup;

#[test]
fn verify_agrees_within_five_percent_on_class_a_and_b() {
    let setup = parse_setup(include_str!("../../setups/fsae_2022.toml"), "fsae_2022.toml").unwrap();
    for class in [RoadClass::A, RoadClass::B] {
        let psd = RoadPsd::iso_class(class);
        let problem = FullCarProblem {
            grids: Default::default(),
            baseline: setupbench::kinematics::resolve(&setup.clone()).unwrap(),
            variables: default_variables(&setup),
            scenarios: vec![road_scenario(psd, Some(class), 60.0 / 3.6, 1.0, None, 0)],
            weights: ObjectiveWeights { comfort: 1.0, grip: 1.0, travel: 0.2 },
            limits: Limits { available_travel: (0.025, 0.025), travel_sigmas: 3.0, max_static_sag: None },
        };
        let out = optimise(&problem, &SqpOptions::default(), &mut |_, _, _| {}).unwrap();
        assert_eq!(out.status, SolveStatus::Solved);
        let (values, _) = out.chosen().unwrap();
        let checks = verify(&problem, &values, &out.evaluation_before, out.evaluation_chosen().unwrap(), 3).unwrap();
        for m in &checks[0].metrics {
            eprintln!(
                "class {class:?} {}: predicted {:.4e} simulated {:.4e} +- {:.1e} ({:.2} %)",
                m.name,
                m.predicted,
                m.simulated,
                m.standard_error,
                100.0 * m.disagreement
            );
        }
        let objective = &checks[0].metrics[0];
        assert_eq!(objective.name, "objective");
        assert!(objective.standard_error < 0.025 * objective.predicted.abs(), "too noisy: {objective:?}");
        assert!(objective.agrees, "class {class:?}: {objective:?}");
    }
}
