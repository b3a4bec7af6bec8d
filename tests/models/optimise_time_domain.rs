//! The optimised FSAE setup (`setups/fsae_2022.toml`, six variables, class A
//! at 60 km/h) simulated in the time domain (`dynamics::time_run`,
//! nonlinear tyre contact, Newmark) on road seeds the optimiser never saw
//! (the spectral objective uses no seed at all): the objective, computed by
//! the same formula from the time-domain metrics, improves by the predicted
//! amount within 5 %.
//!
//! Why class A: the spectral objective is linear and assumes the tyres stay
//! on the road. On class C at 60 km/h this car's RMS dynamic tyre load is
//! 0.86 of static and the time domain has the front tyres off the ground 18 %
//! of the time, so the linear prediction itself is 10 % off there (see
//! docs/optimise.md); on class A the Gaussian estimate of lift-off is < 1e-4,
//! the regime where a linear prediction can be checked.
//!
//! Statistics: the baseline and the optimum run on the same roads, so the
//! improvement is a paired difference; its mean over the seeds is compared
//! with the prediction and its standard error must be below 1.5 % of the
//! prediction, so a 5 % agreement is not luck of the draw.

use setupbench::dynamics::{ModelKind, RoadRun, time_run};
use setupbench::optimise::{
    FullCarProblem, Limits, ObjectiveWeights, Scenario, SqpOptions, Variable, optimise, scenario_metrics,
    weighted_objective,
};
use setupbench::road::{FrequencyBand, RoadClass, RoadPsd};
use setupbench::setup::parse_setup;

#[test]
fn the_optimised_fsae_setup_improves_in_the_time_domain_by_the_predicted_amount() {
    let run = RoadRun {
        psd: RoadPsd::iso_class(RoadClass::A),
        band: FrequencyBand::ISO,
        speed: 60.0 / 3.6,
        length: 2000.0,
        dx: 0.05,
        seed: 1,
    };
    let names = [
        "front_heave_spring",
        "rear_heave_spring",
        "front_heave_damper",
        "rear_heave_damper",
        "front_roll_damper",
        "rear_roll_damper",
    ];
    let problem = FullCarProblem {
        grids: Default::default(),
        baseline: setupbench::kinematics::resolve(
            &parse_setup(include_str!("../../setups/fsae_2022.toml"), "fsae_2022.toml").unwrap(),
        )
        .unwrap(),
        variables: names.iter().map(|n| Variable::new(n, None, None).unwrap()).collect(),
        scenarios: vec![Scenario { name: "A 60 km/h".into(), weight: 1.0, run }],
        weights: ObjectiveWeights { comfort: 1.0, grip: 1.0, travel: 0.2 },
        limits: Limits { available_travel: (0.025, 0.025), travel_sigmas: 3.0, max_static_sag: None },
    };
    let out = optimise(&problem, &SqpOptions::default(), &mut |_, _, _| {}).unwrap();
    let predicted = out.evaluation_before.objective - out.evaluation_after.as_ref().unwrap().objective;
    let optimum = problem.setup_at(out.after.as_ref().unwrap()).unwrap();
    let time_objective = |setup, seed| {
        let seeded = Scenario { run: RoadRun { seed, ..run }, ..problem.scenarios[0].clone() };
        let (_, _, m) = time_run(setup, ModelKind::Full, true, &seeded.run).unwrap();
        weighted_objective(&[scenario_metrics(&problem, &seeded, &m)])
    };
    let gains: Vec<f64> =
        (101..107).map(|seed| time_objective(&problem.baseline, seed) - time_objective(&optimum, seed)).collect();
    let n = gains.len() as f64;
    let mean = gains.iter().sum::<f64>() / n;
    let std_error = (gains.iter().map(|g| (g - mean).powi(2)).sum::<f64>() / (n - 1.0) / n).sqrt();
    eprintln!(
        "predicted {predicted}, time {mean} +- {std_error} ({gains:?}); J before {} time {}",
        out.evaluation_before.objective,
        time_objective(&problem.baseline, 101)
    );
    assert!(std_error < 0.015 * predicted, "too noisy to judge: {std_error} vs {predicted}");
    assert!((mean - predicted).abs() <= 0.05 * predicted, "time {mean} vs predicted {predicted}");
}
