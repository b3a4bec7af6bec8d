//! Studies against the single-point paths and hand results: a study row's
//! metrics are what `ride_report` (`setupbench ride`), `spectral_run`
//! (`setupbench response`) and `time_run` (`setupbench simulate`) give for
//! the same setup, built here independently of the study (a variable set
//! on a clone, a field edited through `SetupDocument`); the sensitivities
//! match closed forms of the static ride.

use setupbench::dynamics::{ModelKind, RoadRun, spectral_run, time_run};
use setupbench::optimise::Variable;
use setupbench::ride::ride_report;
use setupbench::setup::{Setup, SetupDocument, parse_embedded_default};
use setupbench::study::{
    Design, Domain, Row, RunOptions, Sensitivities, Status, Study, order, parse_inline, run, sensitivities,
    sensitivity_study,
};
use setupbench::units::Dimension;

fn fsae() -> Setup {
    parse_embedded_default().unwrap()
}

fn strings(items: &[&str]) -> Vec<String> {
    items.iter().map(|s| s.to_string()).collect()
}

fn rows_of(study: &Study, threads: usize) -> Vec<Row> {
    let mut rows = Vec::new();
    let options = RunOptions { threads, ..RunOptions::default() };
    run(study, &options, |r| {
        rows.push(r);
        Ok::<(), ()>(())
    })
    .unwrap()
    .unwrap();
    order(&mut rows);
    rows
}

/// Every row of a 3 x 2 grid on two scenarios equals the single-point
/// library calls on the setup with the same element values. Same code path
/// and no parallel reduction: the numbers agree to the last bit.
#[test]
fn study_rows_equal_the_single_point_results() {
    let scenarios = [parse_inline("C@40km/h").unwrap(), parse_inline("B@80km/h").unwrap()].concat();
    let metrics = strings(&[
        "sprung_frequency_front",
        "roll_gradient_deg_per_g",
        "lltd_front",
        "body_accel_weighted_rms",
        "fl_tyre_load_rms_ratio",
        "rr_travel_rms",
        "travel_3sigma_rear",
    ]);
    let vary = strings(&["front_heave_spring=15N/mm..25N/mm:3", "rear_roll_damper=300Ns/m..600Ns/m:2"]);
    let study = Study::new(fsae(), &vary, Design::Grid, scenarios.clone(), &metrics, Domain::Spectral).unwrap();
    let rows = rows_of(&study, 2);
    assert_eq!(rows.len(), 12);
    let heave = Variable::new("front_heave_spring", None, None).unwrap();
    let damper = Variable::new("rear_roll_damper", None, None).unwrap();
    for row in &rows {
        let mut setup = fsae();
        heave.set(&mut setup, row.values[0]);
        damper.set(&mut setup, row.values[1]);
        let report = ride_report(&setupbench::kinematics::resolve(&setup).unwrap()).unwrap();
        let (_, m) = spectral_run(
            &setupbench::kinematics::resolve(&setup).unwrap(),
            ModelKind::Full,
            true,
            &scenarios[row.scenario].run,
        )
        .unwrap();
        let corner = |n: &str| m.corners.iter().find(|c| c.name == n).unwrap().clone();
        let rear_travel = corner("rl").travel_rms.max(corner("rr").travel_rms);
        let expected = [
            report.front.sprung_frequency,
            report.roll_gradient_deg_per_g,
            report.lltd_front,
            m.body_accel_weighted_rms,
            corner("fl").tyre_load_rms_ratio,
            corner("rr").travel_rms,
            3.0 * rear_travel,
        ];
        let got: Vec<f64> = row.metrics.iter().map(|v| v.unwrap()).collect();
        assert_eq!(got, expected, "point {} scenario {}", row.point, row.scenario);
    }
    // The grid's levels: 15, 20, 25 N/mm (first parameter slowest).
    assert_eq!(rows[0].values, vec![15_000.0, 300.0]);
    assert_eq!(rows[4].values, vec![20_000.0, 300.0]);
}

/// A field-path parameter gives the setup `SetupDocument::set` (the TUI's
/// editing path) gives for the same value.
#[test]
fn field_path_parameters_equal_an_edited_document() {
    let vary = strings(&["front.tyre_rate=80N/mm..120N/mm:2", "mass.total=200kg..230kg:2"]);
    let metrics = strings(&["sprung_frequency_front", "ride_rate_front", "roll_gradient_deg_per_g"]);
    let study =
        Study::new(fsae(), &vary, Design::Grid, parse_inline("B@60km/h").unwrap(), &metrics, Domain::Spectral).unwrap();
    assert_eq!(study.parameters[0].dimension, Dimension::Stiffness);
    assert_eq!(study.parameters[1].dimension, Dimension::Mass);
    for row in rows_of(&study, 1) {
        let mut doc = SetupDocument::embedded_default().unwrap();
        doc.set_quantity("front.tyre_rate", row.values[0], Dimension::Stiffness).unwrap();
        doc.set_quantity("mass.total", row.values[1], Dimension::Mass).unwrap();
        let r = ride_report(&setupbench::kinematics::resolve(doc.setup()).unwrap()).unwrap();
        let expected = [r.front.sprung_frequency, r.front.ride_rate, r.roll_gradient_deg_per_g];
        let got: Vec<f64> = row.metrics.iter().map(|v| v.unwrap()).collect();
        // Error budget: a field-path point is rebuilt from the serialized
        // setup, which writes every quantity with 10 significant digits;
        // the shipped hardpoints are typed with 16, so the linkage inputs
        // move by up to 5e-10 relative and the kinematic motion ratios with
        // them (measured 3.6e-10 on the frequency). 2e-9 allows for that
        // rounding, not for any difference of model.
        for (g, e) in got.iter().zip(expected) {
            assert!((g - e).abs() <= 2e-9 * e.abs(), "{g} vs {e}");
        }
    }
}

/// Time domain on K seeds: K = 1 is `time_run` on seed 1 (`simulate`'s
/// default); K = 3 is the mean of seeds 1, 2, 3 and its standard error.
#[test]
fn time_domain_rows_are_the_mean_of_simulate_runs() {
    let scenarios = parse_inline("C@60km/h").unwrap();
    let metrics = strings(&["body_accel_weighted_rms", "fl_travel_max"]);
    let vary = strings(&["front_heave_spring=20N/mm..20N/mm:1"]);
    let runs: Vec<_> = (1..=3u64)
        .map(|seed| {
            let run = RoadRun { seed, ..scenarios[0].run };
            time_run(&setupbench::kinematics::resolve(&fsae()).unwrap(), ModelKind::Full, true, &run).unwrap().2
        })
        .collect();
    let one = Study::new(fsae(), &vary, Design::Grid, scenarios.clone(), &metrics, Domain::Time { seeds: 1 }).unwrap();
    let row = &rows_of(&one, 1)[0];
    assert_eq!(row.metrics[0], Some(runs[0].body_accel_weighted_rms));
    assert_eq!(row.metrics[1], None, "no standard error from one seed");
    let three = Study::new(fsae(), &vary, Design::Grid, scenarios, &metrics, Domain::Time { seeds: 3 }).unwrap();
    let row = &rows_of(&three, 2)[0];
    let x: Vec<f64> = runs.iter().map(|m| m.body_accel_weighted_rms).collect();
    let mean = (x[0] + x[1] + x[2]) / 3.0;
    let se = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / 2.0 / 3.0).sqrt();
    // Summation order may differ in the last bits.
    assert!((row.metrics[0].unwrap() - mean).abs() < 1e-14 * mean);
    assert!((row.metrics[1].unwrap() - se).abs() < 1e-12 * mean);
    let fl_max = runs.iter().map(|m| m.corners[0].travel_max.unwrap()).sum::<f64>() / 3.0;
    assert!((row.metrics[2].unwrap() - fl_max).abs() < 1e-14 * fl_max);
}

/// A spring below zero and a wheel that lifts off are rows with a reason.
#[test]
fn infeasible_points_are_rows_with_a_reason() {
    let vary = strings(&["front_heave_spring=-10N/mm..20N/mm:2"]);
    let study =
        Study::new(fsae(), &vary, Design::Grid, parse_inline("B@60km/h").unwrap(), &[], Domain::Spectral).unwrap();
    let rows = rows_of(&study, 1);
    assert_eq!(rows[0].status, Status::Infeasible);
    assert!(
        rows[0].reason.contains("heave_spring") && rows[0].reason.contains("greater than zero"),
        "{}",
        rows[0].reason
    );
    assert!(rows[0].metrics.iter().all(Option::is_none));
    assert_eq!(rows[1].status, Status::Ok);
    // Class H at 150 km/h: the tyre load is below 10 % of static far more than 5 % of the time.
    let study = Study::new(
        fsae(),
        &strings(&["front_heave_spring=20N/mm..20N/mm:1"]),
        Design::Grid,
        parse_inline("H@150km/h").unwrap(),
        &strings(&["fl_lift_off_fraction"]),
        Domain::Spectral,
    )
    .unwrap();
    let row = &rows_of(&study, 1)[0];
    assert_eq!(row.status, Status::Infeasible);
    assert!(row.reason.contains("lifts off"), "{}", row.reason);
    assert!(row.metrics[0].unwrap() > 0.05);
}

/// Latin hypercube rows: each stratum of each range once, the same rows for 1 and 2 threads.
#[test]
fn latin_hypercube_rows_fill_the_strata_for_any_thread_count() {
    let vary = strings(&["front_heave_spring=12N/mm..28N/mm", "rear_heave_spring=25N/mm..45N/mm"]);
    let design = Design::Lhs { samples: 8, seed: 5 };
    let metrics = strings(&["body_accel_weighted_rms"]);
    let study =
        Study::new(fsae(), &vary, design, parse_inline("B@60km/h").unwrap(), &metrics, Domain::Spectral).unwrap();
    let a = rows_of(&study, 1);
    assert_eq!(a, rows_of(&study, 2));
    let mut strata: Vec<usize> = a.iter().map(|r| ((r.values[0] - 12_000.0) / 2_000.0).floor() as usize).collect();
    strata.sort();
    assert_eq!(strata, (0..8).collect::<Vec<_>>());
}

fn elasticity(s: &Sensitivities, metric: &str, parameter: &str) -> f64 {
    s.rows.iter().find(|r| r.metric == metric && r.parameter == parameter).unwrap().elasticity.unwrap()
}

/// Closed forms of the static ride: f = sqrt(K_ride / m) / 2 pi with
/// 1 / K_ride = 1 / K_wheel + 1 / K_tyre and K_wheel proportional to the
/// heave spring, so d ln f / d ln k = 0.5 K_ride / K_wheel; the heave
/// wheel rate's elasticity to its spring is 1, to the other axle's 0.
/// Central differences at h = 1e-3: truncation ~h^2 = 1e-6 relative.
#[test]
fn sensitivities_match_the_static_closed_forms() {
    let metrics =
        strings(&["sprung_frequency_front", "wheel_rate_heave_front", "lltd_front", "roll_gradient_deg_per_g"]);
    let study = sensitivity_study(fsae(), &[], parse_inline("B@60km/h").unwrap(), &metrics, Domain::Spectral).unwrap();
    assert_eq!(study.parameters.len(), 8, "the decoupled layout's eight elements");
    let s = sensitivities(&study, 1e-3, 2).unwrap();
    let r = ride_report(&setupbench::kinematics::resolve(&fsae()).unwrap()).unwrap();
    let expected = 0.5 * r.front.ride_rate / r.front.wheel_rate_heave;
    let e = elasticity(&s, "sprung_frequency_front", "front_heave_spring");
    assert!((e - expected).abs() < 1e-5 * expected, "{e} vs {expected}");
    let e = elasticity(&s, "wheel_rate_heave_front", "front_heave_spring");
    assert!((e - 1.0).abs() < 1e-9, "{e}");
    assert_eq!(elasticity(&s, "wheel_rate_heave_front", "rear_heave_spring"), 0.0);
    // Dampers move no static quantity.
    assert_eq!(elasticity(&s, "sprung_frequency_front", "front_heave_damper"), 0.0);
    // Signs: a stiffer front roll spring moves LLTD forward and lowers the roll gradient.
    assert!(elasticity(&s, "lltd_front", "front_roll_spring") > 0.0);
    assert!(elasticity(&s, "roll_gradient_deg_per_g", "front_roll_spring") < 0.0);
    // Ranked by |e| within each metric: the front heave spring leads the front frequency.
    let first = s.rows.iter().find(|r| r.metric == "sprung_frequency_front" && r.rank == 1).unwrap();
    assert_eq!(first.parameter, "front_heave_spring");
}
