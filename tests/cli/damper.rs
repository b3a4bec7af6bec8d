//! The scripting contract of `setupbench damper`, run on the real binary:
//! the JSON keys scripts rely on, the design numbers, the click fit on the
//! shipped example dyno file, and bad input exiting 2 with a located message.

use std::fs;

use serde_json::Value;

use crate::binary::{json_stdout, setupbench as bin};

fn json(args: &[&str]) -> Value {
    json_stdout(bin().arg("damper").args(args).args(["--format", "json"]))
}

#[test]
fn design_json_has_every_damper_for_each_zeta() {
    let d = json(&["setups/fsae_2022.toml", "--zeta", "0.5:1.0:0.1", "--vmax", "300mm/s", "--knee", "0.05m/s"]);
    let dampers = d["dampers"].as_array().unwrap();
    assert_eq!(dampers.len(), 4 * 6);
    let names: Vec<&str> = dampers.iter().map(|x| x["name"].as_str().unwrap()).collect();
    for n in ["front_heave", "front_roll", "rear_heave", "rear_roll"] {
        assert_eq!(names.iter().filter(|x| **x == n).count(), 6);
    }
    let first = &dampers[0];
    for key in ["motion_ratio", "critical_damping", "design_damping_ratio", "knee_velocity"] {
        assert!(first[key].is_number(), "{key}");
    }
    for key in ["ls_bump", "hs_bump", "ls_rebound", "hs_rebound"] {
        assert!(first["slopes"][key].is_number(), "{key}");
    }
    // Front heave at zeta 0.5 by hand (see damper::design tests): c_crit 1006.305 N s/m at
    // the damper, LS bump 2/3 x 0.5 x 1006.305 = 335.435 N s/m; printed to 3 decimals.
    assert!((first["critical_damping"].as_f64().unwrap() - 1006.305).abs() < 5e-4);
    assert!((first["slopes"]["ls_bump"].as_f64().unwrap() - 335.435).abs() < 5e-4);
    let v = first["curve"]["velocity"].as_array().unwrap();
    let f = first["curve"]["force"].as_array().unwrap();
    assert_eq!(v.len(), f.len());
    assert!((v[v.len() - 1].as_f64().unwrap() - 0.3).abs() < 1e-12);
    // F(0.3) = 16.7718 + 167.718 x 0.25 = 58.7011 N
    assert!((f[f.len() - 1].as_f64().unwrap() - 58.7011).abs() < 5e-5);
    let modes: Vec<&str> =
        d["damping_ratios"].as_array().unwrap().iter().map(|m| m["mode"].as_str().unwrap()).collect();
    assert_eq!(modes, ["front_heave", "front_roll", "rear_heave", "rear_roll", "pitch"]);
}

#[test]
fn corner_setups_have_corner_dampers_and_all_formats_run() {
    for file in ["setups/club_single_seater.toml", "setups/road_car_hatchback.toml"] {
        let d = json(&[file, "--zeta", "0.7"]);
        let names: Vec<&str> = d["dampers"].as_array().unwrap().iter().map(|x| x["name"].as_str().unwrap()).collect();
        assert_eq!(names, ["fl", "fr", "rl", "rr"], "{file}");
        bin().args(["damper", file]).assert().success();
        let csv = bin().args(["damper", file, "--format", "csv"]).assert().success().get_output().stdout.clone();
        assert!(String::from_utf8(csv).unwrap().starts_with("name,design_damping_ratio,velocity,force"));
    }
}

#[test]
fn fit_on_the_example_dyno_file() {
    let d = json(&["setups/fsae_2022.toml", "--fit", "setups/dyno/example_damper.csv", "--zeta", "1.0"]);
    assert_eq!(d["status"], "Solved");
    assert_eq!(d["damper"], "front_heave");
    // Front heave at zeta 1: LS bump 670.87 N s/m = 600 + 40 k -> k = 1.77 in the
    // example's click model; HS bump 335.435 = 200 + 25 k -> 5.42; LS rebound
    // 1509.46 = 1200 + 80 k -> 3.87; HS rebound 754.73 = 400 + 60 k -> 5.91.
    let expected = [("ls_bump", 1.7717), ("hs_bump", 5.4174), ("ls_rebound", 3.8682), ("hs_rebound", 5.9121)];
    for (name, k) in expected {
        let a = d["adjusters"].as_array().unwrap().iter().find(|a| a["name"] == name).unwrap();
        // hand values to 4 decimals; the map is built from forces printed to 0.01 N
        assert!((a["continuous"].as_f64().unwrap() - k).abs() < 2e-3, "{name}: {}", a["continuous"]);
    }
    assert_eq!(d["clicks"]["ls_bump"], 2);
    assert!(d["rms_error_continuous"].as_f64().unwrap() < 0.05);
    assert!(d["rms_error_rounded"].as_f64().unwrap() > d["rms_error_continuous"].as_f64().unwrap());
}

#[test]
fn bad_input_exits_2_with_a_located_message() {
    let err = bin()
        .args(["damper", "setups/fsae_2022.toml", "--fit", "tests/data/bad_dyno.csv"])
        .assert()
        .code(2)
        .get_output()
        .stderr
        .clone();
    let err = String::from_utf8(err).unwrap();
    assert!(err.contains("tests/data/bad_dyno.csv:4") && err.contains("`force`") && err.contains("abc"), "{err}");
    let cases: [&[&str]; 5] = [
        &["setups/fsae_2022.toml", "--zeta", "1:0.5:0.1"],
        &["setups/fsae_2022.toml", "--vmax", "3 kg"],
        &["setups/fsae_2022.toml", "--fit", "setups/dyno/example_damper.csv", "--damper", "fl"],
        &["setups/fsae_2022.toml", "--fit", "setups/dyno/example_damper.csv", "--vmax", "0.5m/s"],
        &["setups/fsae_2022.toml", "--fit", "no/such/file.csv"],
    ];
    for args in cases {
        bin().arg("damper").args(args).assert().code(2);
    }
}

/// A design damping ratio above five times critical is bad input naming
/// the bound, with or without `--fit`: before, `--fit ... --zeta 1e300` made
/// Clarabel fail and was reported as an internal error (exit 1). At the
/// bound itself the fit still runs (its clicks at the adjusters' ends).
#[test]
fn a_damping_ratio_past_the_bound_is_bad_input() {
    for zeta in ["1e300", "5.01", "0.5:6:0.5"] {
        for fit in [&["--fit", "setups/dyno/example_damper.csv"][..], &[]] {
            if fit.is_empty() || !zeta.contains(':') {
                let out = bin().args(["damper", "setups/fsae_2022.toml", "--zeta", zeta]).args(fit).assert().code(2);
                let err = String::from_utf8(out.get_output().stderr.clone()).unwrap();
                assert!(err.contains("--zeta") && err.contains("at most 5") && !err.contains("internal"), "{err}");
            }
        }
    }
    let d = json(&["setups/fsae_2022.toml", "--fit", "setups/dyno/example_damper.csv", "--zeta", "5"]);
    assert_eq!(d["design_damping_ratio"].as_f64(), Some(5.0), "{d}");
}

#[test]
fn setup_damper_curves_are_read_and_validated() {
    let base = fs::read_to_string("setups/fsae_2022.toml").unwrap();
    let dir = tempfile::tempdir().unwrap();
    let good = base.clone()
        + "\n[front.dampers.heave]\nls_bump = \"800 N s/m\"\nhs_bump = \"300 N s/m\"\nls_rebound = \"1600 N s/m\"\nhs_rebound = \"700 N s/m\"\nknee_velocity = \"50 mm/s\"\nclicks = { ls_bump = 3 }\n";
    let path = dir.path().join("good.toml");
    fs::write(&path, &good).unwrap();
    let d = json(&[path.to_str().unwrap()]);
    let fh = &d["setup_dampers"][0];
    assert_eq!(fh["name"], "front_heave");
    assert!((fh["linear_coefficient"].as_f64().unwrap() - 1200.0).abs() < 1e-9); // (800 + 1600) / 2
    // LS bump ratio 800 / 1006.305
    assert!((d["damping_ratios"][0]["ls_bump"].as_f64().unwrap() - 800.0 / 1006.305).abs() < 1e-6);
    let bad = base
        + "\n[front.dampers.heave]\nls_bump = \"800 N s/m\"\nhs_bump = \"300 N s/m\"\nls_rebound = \"1600 N s/m\"\nknee_velocity = \"0.05 m/s\"\n";
    let path = dir.path().join("bad.toml");
    fs::write(&path, &bad).unwrap();
    let err = bin().args(["damper"]).arg(&path).assert().code(2).get_output().stderr.clone();
    let err = String::from_utf8(err).unwrap();
    assert!(err.contains("front.dampers.heave.hs_rebound") && err.contains("required"), "{err}");
    let corner = fs::read_to_string("setups/club_single_seater.toml").unwrap()
        + "\n[front.dampers.heave]\ntable = { velocity = [\"-0.1 m/s\", \"0.1 m/s\"], force = [\"-100 N\", \"50 N\"] }\n";
    let path = dir.path().join("corner.toml");
    fs::write(&path, &corner).unwrap();
    let err = bin().args(["check"]).arg(&path).assert().code(2).get_output().stderr.clone();
    assert!(String::from_utf8(err).unwrap().contains("use `corner`"));
}
