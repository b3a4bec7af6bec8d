//! The scripting contract of `simulate`, `response` and `modes`.

use serde_json::Value;

use crate::binary::{json_stdout, setupbench as bin};

fn json(args: &[&str]) -> Value {
    json_stdout(bin().args(args))
}

#[test]
fn simulate_json_has_the_contract_keys_for_every_model() {
    for (model, corners) in
        [("full", vec!["fl", "fr", "rl", "rr"]), ("half", vec!["front", "rear"]), ("quarter", vec!["front"])]
    {
        let j = json(&[
            "simulate",
            "setups/fsae_2022.toml",
            "--road-class",
            "B",
            "--length",
            "200m",
            "--model",
            model,
            "--format",
            "json",
        ]);
        for key in ["body_accel_rms", "body_accel_weighted_rms", "pitch_accel_rms", "roll_accel_rms"] {
            assert!(j[key].is_number(), "{model}: {key}");
        }
        for c in corners {
            for key in ["travel_rms", "travel_max", "tyre_load_rms_ratio", "lift_off_fraction"] {
                assert!(j[c][key].is_number(), "{model}: {c}.{key}");
            }
        }
        assert_eq!(j["quarter_car"].is_object(), model == "quarter");
    }
}

/// The quarter car's parameters are those of the ride report: spring rate
/// = front heave wheel rate, damping = front heave wheel damping.
#[test]
fn quarter_car_parameters_match_the_ride_report() {
    let q = json(&["simulate", "setups/fsae_2022.toml", "--model", "quarter", "--length", "200m", "--format", "json"]);
    let r = json(&["ride", "setups/fsae_2022.toml", "--format", "json"]);
    let qc = &q["quarter_car"];
    let close = |a: &Value, b: &Value| (a.as_f64().unwrap() - b.as_f64().unwrap()).abs() < 1e-9 * b.as_f64().unwrap();
    assert!(close(&qc["spring_rate"], &r["front"]["wheel_rate_heave"]));
    assert!(close(&qc["damping"], &r["front"]["wheel_damping_heave"]));
    assert!(close(&qc["tyre_rate"], &r["front"]["tyre_rate"]));
    assert!((qc["sprung_mass"].as_f64().unwrap() - r["front"]["sprung_mass"].as_f64().unwrap() / 2.0).abs() < 1e-9);
}

/// Time domain and spectral estimates agree on a linear run (smooth road,
/// tyres in contact): 2 km is two minutes of driving, and the generated
/// road's exact line amplitudes leave only the start-up window and the
/// interpolation between samples to differ: 5 % bounds them.
#[test]
fn response_spectral_estimates_agree_with_simulate() {
    let args = ["setups/fsae_2022.toml", "--road-class", "A", "--speed", "60km/h"];
    let t = json(&[&["simulate"][..], &args[..], &["--length", "2km", "--format", "json"][..]].concat());
    let s = json(&[&["response"][..], &args[..], &["--format", "json"][..]].concat());
    let rel = |k: &str| (t[k].as_f64().unwrap() - s[k].as_f64().unwrap()).abs() / s[k].as_f64().unwrap();
    assert!(rel("body_accel_rms") < 0.05, "{}", rel("body_accel_rms"));
    assert!(s["frf"]["frequency"].as_array().unwrap().len() == 200);
    assert!(s["frf"]["body_accel"].as_array().unwrap().iter().all(Value::is_number));
}

#[test]
fn thesis_scenario_runs() {
    let j = json(&[
        "simulate",
        "setups/fsae_2022.toml",
        "--scenario",
        "setups/scenarios/thesis_chapter3.toml",
        "--format",
        "json",
    ]);
    let runs = j["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 3);
    assert!(runs.iter().all(|r| r["body_accel_rms"].as_f64().unwrap() > 0.0));
}

/// The `modes` JSON contract (docs/cli.md): damped modes with damped and
/// undamped natural frequency, modal damping ratio, overdamped flag and
/// complex shapes; undamped modes with frequency and signed shapes. The
/// numbers are checked against closed forms in tests/models/modes.rs; here
/// the keys and the relations between them: f_d = f_n sqrt(1 - zeta^2).
#[test]
fn modes_json_has_the_damped_and_undamped_results() {
    for file in ["setups/fsae_2022.toml", "setups/club_single_seater.toml"] {
        let j = json(&["modes", file, "--format", "json"]);
        let damped = j["modes"].as_array().unwrap();
        let names: Vec<&str> = damped.iter().map(|m| m["name"].as_str().unwrap()).collect();
        for n in ["heave", "pitch", "roll"] {
            assert!(names.contains(&n), "{names:?}");
        }
        for m in damped {
            let fn_ = m["undamped_natural_frequency"].as_f64().unwrap();
            let zeta = m["damping_ratio"].as_f64().unwrap();
            if m["overdamped"].as_bool().unwrap() {
                assert!(m["frequency"].is_null() && zeta == 1.0, "{m}");
            } else {
                // Identity in double precision: 1e-12 relative.
                let fd = m["frequency"].as_f64().unwrap();
                assert!((fd - fn_ * (1.0 - zeta * zeta).sqrt()).abs() < 1e-12 * fn_, "{m}");
            }
            for dof in ["heave", "pitch", "roll", "wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"] {
                let e = &m["shape"][dof];
                assert!(e["magnitude"].as_f64().unwrap() <= 1.0 + 1e-12, "{m}");
                assert!(e["phase"].as_f64().unwrap().abs() <= std::f64::consts::PI, "{m}");
            }
        }
        let undamped = j["undamped_modes"].as_array().unwrap();
        assert_eq!(undamped.len(), 7);
        for m in undamped {
            assert!(m["name"].is_string() && m["frequency"].as_f64().unwrap() > 0.0 && m["shape"]["heave"].is_number());
            assert!(m.get("damping_ratio").is_none(), "an undamped mode has no damping ratio: {m}");
        }
    }
    // The club car has overdamped roots; each is reported with no frequency.
    let j = json(&["modes", "setups/club_single_seater.toml", "--format", "json"]);
    assert!(j["modes"].as_array().unwrap().iter().any(|m| m["overdamped"].as_bool().unwrap()));
}

/// Table and CSV say which damping ratio they show and which frequency.
#[test]
fn modes_table_and_csv_label_their_quantities() {
    let table = String::from_utf8(
        bin().args(["modes", "setups/fsae_2022.toml"]).assert().success().get_output().stdout.clone(),
    )
    .unwrap();
    for label in ["damped frequency [Hz]", "undamped natural frequency [Hz]", "modal damping ratio", "undamped mode"] {
        assert!(table.contains(label), "{label}: {table}");
    }
    let csv = String::from_utf8(
        bin()
            .args(["modes", "setups/fsae_2022.toml", "--format", "csv"])
            .assert()
            .success()
            .get_output()
            .stdout
            .clone(),
    )
    .unwrap();
    assert!(csv.starts_with(
        "result,name,frequency,undamped_natural_frequency,damping_ratio,overdamped,heave_magnitude,heave_phase,"
    ));
    assert_eq!(csv.lines().filter(|l| l.starts_with("undamped,")).count(), 7);
}

#[test]
fn bad_dynamics_input_exits_2() {
    for args in [
        vec!["simulate", "setups/fsae_2022.toml", "--speed", "-3m/s"],
        vec!["simulate", "setups/fsae_2022.toml", "--speed", "60 kg"],
        vec!["simulate", "setups/fsae_2022.toml", "--length", "10m"],
        vec!["simulate", "setups/fsae_2022.toml", "--road-class", "Q"],
        vec!["simulate", "setups/fsae_2022.toml", "--gd0", "-1"],
        vec!["response", "setups/fsae_2022.toml", "--frequencies", "5:1"],
        vec!["simulate", "setups/fsae_2022.toml", "--scenario", "no/such.toml"],
    ] {
        let out = bin().args(&args).assert().code(2).get_output().clone();
        let stderr = String::from_utf8(out.stderr).unwrap();
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    }
}

/// A measured profile read from CSV drives the same simulation as the road
/// generated in place: write the very road `simulate` would generate
/// (class B, 500 m, 5 cm, seed 1, two tracks 1.2 m apart = the FSAE car's
/// mean track) with `setupbench road`, then drive it with `--road-csv`. The
/// CSV rounds heights to 10 significant digits, so the metrics agree to far
/// better than the 1e-4 asserted.
#[test]
fn measured_road_csv_drives_the_same_run() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("road.csv");
    let out = bin()
        .args([
            "road",
            "--class",
            "B",
            "--length",
            "500m",
            "--dx",
            "0.05m",
            "--seed",
            "1",
            "--tracks",
            "2",
            "--track-width",
            "1.2m",
            "--format",
            "csv",
        ])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    std::fs::write(&csv, out).unwrap();
    let generated =
        json(&["simulate", "setups/fsae_2022.toml", "--road-class", "B", "--length", "500m", "--format", "json"]);
    let measured =
        json(&["simulate", "setups/fsae_2022.toml", "--road-csv", csv.to_str().unwrap(), "--format", "json"]);
    for key in ["body_accel_rms", "pitch_accel_rms", "roll_accel_rms"] {
        let (a, b) = (generated[key].as_f64().unwrap(), measured[key].as_f64().unwrap());
        assert!((a - b).abs() < 1e-4 * a, "{key}: {a} vs {b}");
    }
    bin().args(["simulate", "setups/fsae_2022.toml", "--road-csv", "no/such.csv"]).assert().code(2);
}
