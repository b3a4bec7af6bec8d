//! `setupbench optimize`: the JSON contract, --out keeping comments, the
//! infeasible report and bad input.

use assert_cmd::Command;
use serde_json::Value;

fn optimize(extra: &[&str]) -> (Value, std::process::Output) {
    let mut args = vec![
        "optimize",
        "setups/fsae_2022.toml",
        "--vars",
        "front_heave_spring=5N/mm..80N/mm,front_heave_damper=100Ns/m..3000Ns/m",
        "--scenario",
        "class=C,speed=60km/h",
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
    let (json, output) = optimize(&["--travel", "25mm", "--out", out_path.to_str().unwrap()]);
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
    let (json, output) = optimize(&["--travel", "4mm"]);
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
        .args(["optimize", "setups/fsae_2022.toml", "--vars", "front_bar", "--travel", "25mm"])
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&output.stderr).contains("front_bar"));
}
