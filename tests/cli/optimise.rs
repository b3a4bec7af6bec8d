//! `setupbench optimise`: the JSON contract, --out keeping comments, the
//! infeasible report and bad input, for both methods (conic quarter car and
//! the default full-car SQP).

use assert_cmd::Command;
use serde_json::Value;

fn optimise(extra: &[&str]) -> (Value, std::process::Output) {
    let mut args = vec![
        "optimise",
        "setups/fsae_2022.toml",
        "--vars",
        "front_heave_spring=5N/mm..80N/mm,front_heave_damper=100Ns/m..3000Ns/m",
        "--scenario",
        "class=C,speed=60km/h",
        "--method",
        "conic",
        "--format",
        "json",
    ];
    args.extend_from_slice(extra);
    let output = Command::cargo_bin("setupbench").unwrap().args(&args).output().unwrap();
    let json = serde_json::from_slice(&output.stdout).unwrap_or(Value::Null);
    (json, output)
}

#[test]
fn fsae_front_quarter_car_is_solved_with_the_documented_keys_and_out_keeps_comments() {
    let dir = tempfile::tempdir().unwrap();
    let out_path = dir.path().join("OPT.toml");
    let (json, output) = optimise(&["--travel", "25mm", "--out", out_path.to_str().unwrap()]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert_eq!(json["status"], "solved");
    assert_eq!(json["solver_status"], "Solved");
    assert!(json["iterations"].as_u64().unwrap() > 0);
    let (before, after) = (json["objective_before"].as_f64().unwrap(), json["objective_after"].as_f64().unwrap());
    assert!(after < before, "{after} !< {before}");
    let spring = &json["variables"]["front_heave_spring"];
    // The file's 20 N/mm and 503.2 N s/m, recovered through the installation map (round-off only).
    assert!((spring["before"].as_f64().unwrap() - 20e3).abs() < 1e-6);
    assert!((json["variables"]["front_heave_damper"]["before"].as_f64().unwrap() - 503.2).abs() < 1e-9);
    for key in ["ride_frequency_min", "ride_frequency_max", "travel", "damping_ratio_max", "damping_ratio_min"] {
        let c = &json["constraints"][key];
        assert!(c["value"].is_f64() && c["bound"].is_f64() && c["active"].is_boolean(), "{key}: {c}");
    }
    assert!(json["scenarios"][0]["after"]["body_accel_rms"].is_f64());
    let text = std::fs::read_to_string(&out_path).unwrap();
    assert!(text.contains("# Table 3.1"), "comments lost");
    let tuned = setupbench::setup::load_setup(&out_path).unwrap();
    let setupbench::setup::Suspension::Decoupled(d) = &tuned.front.suspension else { panic!("layout changed") };
    let want = spring["after"].as_f64().unwrap();
    // Written in display units at the units module's significant digits (1e-3 relative covers them).
    assert!((d.heave_spring.si() - want).abs() < 1e-3 * want, "{} vs {want}", d.heave_spring.si());
}

#[test]
fn a_travel_budget_the_damping_ceiling_cannot_meet_is_reported_infeasible() {
    let (json, output) = optimise(&["--travel", "4mm"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert_eq!(json["status"], "infeasible");
    assert!(json["objective_after"].is_null());
    let named: Vec<&str> =
        json["conflicting_constraints"].as_array().unwrap().iter().map(|v| v.as_str().unwrap()).collect();
    assert!(named.contains(&"travel") && named.contains(&"damping_ratio_max"), "{named:?}");
}

#[test]
fn an_unknown_variable_is_bad_input() {
    let output = Command::cargo_bin("setupbench")
        .unwrap()
        .args(["optimise", "setups/fsae_2022.toml", "--vars", "front_bar", "--travel", "25mm"])
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&output.stderr).contains("front_bar"));
}

const SIX: &str = "front_heave_spring,rear_heave_spring,front_heave_damper,rear_heave_damper,\
                   front_roll_damper,rear_roll_damper";

fn sqp(args: &[&str]) -> (Value, std::process::Output) {
    let mut all = vec!["optimise", "setups/fsae_2022.toml", "--format", "json"];
    all.extend_from_slice(args);
    let output = Command::cargo_bin("setupbench").unwrap().args(&all).output().unwrap();
    (serde_json::from_slice(&output.stdout).unwrap_or(Value::Null), output)
}

#[test]
fn full_car_sqp_reports_the_issue_keys_and_out_keeps_comments() {
    let dir = tempfile::tempdir().unwrap();
    let out_path = dir.path().join("OPT.toml");
    let (json, output) = sqp(&[
        "--vars",
        SIX,
        "--scenario",
        "setups/scenarios/thesis_chapter3.toml",
        "--scenario",
        "class=A,speed=80km/h,weight=0.5",
        "--weights",
        "comfort=1,grip=1,travel=0.2",
        "--travel",
        "25mm",
        "--out",
        out_path.to_str().unwrap(),
    ]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(output.stderr.is_empty(), "json is quiet: {}", String::from_utf8_lossy(&output.stderr));
    assert_eq!(json["status"], "solved");
    assert_eq!(json["method"], "full_car_sqp");
    assert_eq!(json["solver_status"], "Solved");
    assert!(json["iterations"].as_u64().unwrap() > 0);
    assert!(json["kkt_residual"].as_f64().unwrap() <= json["kkt_tolerance"].as_f64().unwrap());
    let (before, after) = (json["objective_before"].as_f64().unwrap(), json["objective_after"].as_f64().unwrap());
    assert!(after < before, "{after} !< {before}");
    assert_eq!(json["variables"].as_object().unwrap().len(), 6);
    assert_eq!(json["variables"]["front_heave_spring"]["before"].as_f64().unwrap(), 20e3);
    for (name, c) in json["constraints"].as_object().unwrap() {
        assert!(c["value"].is_f64() && c["bound"].is_f64() && c["active"].is_boolean(), "{name}: {c}");
    }
    // Three thesis roads and one class A road, each with metrics before and after.
    let scenarios = json["scenarios"].as_array().unwrap();
    assert_eq!(scenarios.len(), 4);
    for s in scenarios {
        assert!(s["before"]["body_accel_weighted_rms"].is_f64() && s["after"]["tyre_load_ratio_rear"].is_f64());
    }
    assert_eq!(scenarios[3]["weight"], 0.5);
    let text = std::fs::read_to_string(&out_path).unwrap();
    assert!(text.contains("# Table 3.1"), "comments lost");
    let tuned = setupbench::setup::load_setup(&out_path).unwrap();
    let setupbench::setup::Suspension::Decoupled(d) = &tuned.rear.suspension else { panic!("layout changed") };
    let want = json["variables"]["rear_roll_damper"]["after"].as_f64().unwrap();
    assert!((d.roll_damper.si() - want).abs() < 1e-3 * want, "{} vs {want}", d.roll_damper.si());
}

#[test]
fn catalogue_steps_give_values_on_the_catalogue() {
    let (json, output) = sqp(&[
        "--vars",
        "front_heave_spring=10N/mm..40N/mm@2.5N/mm,front_heave_damper=100Ns/m..2000Ns/m@25Ns/m",
        "--travel",
        "25mm",
    ]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert_eq!(json["status"], "solved", "{}", json["catalogue"]);
    let spring = json["variables"]["front_heave_spring"]["after"].as_f64().unwrap();
    let damper = json["variables"]["front_heave_damper"]["after"].as_f64().unwrap();
    assert!(((spring / 2500.0) - (spring / 2500.0).round()).abs() < 1e-9, "{spring}");
    assert!(((damper / 25.0) - (damper / 25.0).round()).abs() < 1e-9, "{damper}");
    // The catalogue point cannot beat the continuous optimum.
    assert!(json["objective_after"].as_f64().unwrap() >= json["objective_continuous"].as_f64().unwrap());
}

#[test]
fn an_infeasible_full_car_set_names_its_constraints() {
    // 3 sigma of front travel within 3 mm needs more front heave damping than
    // the 600 N s/m cap allows.
    let (json, output) = sqp(&["--vars", "front_heave_damper=100Ns/m..600Ns/m", "--travel", "3mm"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert_eq!(json["status"], "infeasible");
    assert!(json["objective_after"].is_null());
    let named: Vec<&str> =
        json["conflicting_constraints"].as_array().unwrap().iter().map(|v| v.as_str().unwrap()).collect();
    assert!(named.iter().any(|n| n.starts_with("travel_front")), "{named:?}");
    assert!(named.contains(&"front_heave_damper_max"), "{named:?}");
}

#[test]
fn bad_full_car_input_is_exit_2_with_a_message() {
    for (args, needle) in [
        (vec!["--vars", "front_heave_spring", "--travel", "25mm", "--scenario", "class=C,speed=fast"], "fast"),
        (vec!["--vars", "front_heave_spring=10N/mm..5kg", "--travel", "25mm"], "5kg"),
        (vec!["--vars", "front_heave_spring=10N/mm..40N/mm@-1N/mm", "--travel", "25mm"], "step"),
        (vec!["--vars", "rear_spring", "--travel", "25mm"], "rear_spring"),
        (vec!["--vars", "front_heave_spring", "--travel", "25mm", "--scenario", "missing.toml"], "missing.toml"),
        (vec!["--vars", "front_heave_spring"], "--travel"),
    ] {
        let (_, output) = sqp(&args);
        assert_eq!(output.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&output.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}
