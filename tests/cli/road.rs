//! `setupbench road` through the real binary: output contracts and bad input.

use assert_cmd::Command;
use predicates::prelude::*;

fn road() -> Command {
    let mut cmd = Command::cargo_bin("setupbench").unwrap();
    cmd.arg("road");
    cmd
}

fn stdout_of(args: &[&str]) -> String {
    let output = road().args(args).output().unwrap();
    assert!(output.status.success(), "{args:?}: {}", String::from_utf8_lossy(&output.stderr));
    String::from_utf8(output.stdout).unwrap()
}

#[test]
fn csv_of_one_track_is_x_z_in_metres() {
    let text = stdout_of(&["--class", "C", "--length", "256m", "--dx", "0.05m", "--seed", "7", "--format", "csv"]);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "x,z");
    assert_eq!(lines.len(), 1 + 5121);
    assert!(lines[1].starts_with("0.000000,"));
    assert!(lines[5121].starts_with("256.000000,"));
    // RMS of class C over the ISO band: sqrt(256e-6_f64 * 0.01 * (1/0.011 - 1/2.83)) = 15.23 mm.
    let z: Vec<f64> = lines[1..5121].iter().map(|l| l.split(',').nth(1).unwrap().parse().unwrap()).collect();
    let rms = (z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64).sqrt();
    let expected = (256e-6_f64 * 0.01 * (1.0 / 0.011 - 1.0 / 2.83)).sqrt();
    // Printed to 1 nm: the RMS is exact to far below 0.1 %.
    assert!((rms / expected - 1.0).abs() < 1e-3, "{rms} vs {expected}");
}

#[test]
fn same_seed_same_csv_and_methods_agree() {
    let base = ["--class", "B", "--length", "150m", "--dx", "0.1m", "--tracks", "2", "--format", "csv"];
    let a = stdout_of(&[&base[..], &["--seed", "3"]].concat());
    let b = stdout_of(&[&base[..], &["--seed", "3"]].concat());
    let c = stdout_of(&[&base[..], &["--seed", "4"]].concat());
    let cosines = stdout_of(&[&base[..], &["--seed", "3", "--method", "cosines"]].concat());
    assert_eq!(a, b);
    assert_ne!(a, c);
    assert!(a.starts_with("x,z_left,z_right\n"));
    // The two methods evaluate the same sum: identical to the 9 printed decimals
    // except for rare last-digit rounding ties.
    let differing = a.lines().zip(cosines.lines()).filter(|(p, q)| p != q).count();
    assert!(differing < a.lines().count() / 100, "{differing} lines differ");
}

#[test]
fn omega_form_and_n_form_describe_the_same_road() {
    // Gd(Omega0) = Gd(n0) 2 pi n0^2 for w = 2: 32e-6 m^3 <-> 2.0106193e-6 m^3.
    let omega = 32e-6 * 2.0 * std::f64::consts::PI * 0.01;
    let n_form = stdout_of(&["--gd0", "32e-6", "--w", "2", "--format", "csv"]);
    let omega_form = stdout_of(&["--gd0-omega", &format!("{omega:e}"), "--w", "2", "--format", "csv"]);
    assert_eq!(n_form, omega_form);
}

#[test]
fn json_of_a_generated_road() {
    let text =
        stdout_of(&["--gd0-omega", "5.3e-6", "--w", "2.4", "--length", "100m", "--dx", "0.1m", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    // Table 3.2's "class A" road converts to Gd(n0) = 101.6e-6 m^3: ISO class B.
    assert_eq!(v["class"], "B");
    assert!((v["gd_n0"].as_f64().unwrap() / 101.583_706e-6 - 1.0).abs() < 1e-7);
    assert_eq!(v["x"].as_array().unwrap().len(), 1001);
    assert_eq!(v["z"].as_array().unwrap().len(), 1001);
    assert!(v.get("z_left").is_none());
}

#[test]
fn analyze_reports_the_contract_keys() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("road.csv");
    let csv = stdout_of(&[
        "--class", "D", "--length", "5km", "--dx", "0.1m", "--tracks", "2", "--seed", "9", "--format", "csv",
    ]);
    std::fs::write(&file, csv).unwrap();
    let text = stdout_of(&["--analyze", file.to_str().unwrap(), "--track-width", "1.2m", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["class"], "D");
    let gd = v["gd_n0"].as_f64().unwrap();
    // Class D geometric mean 1024e-6 m^3; a 5 km road's fit scatters by ~1 %, 10 % is a bias.
    assert!((gd / 1024e-6 - 1.0).abs() < 0.1, "{gd}");
    assert!((v["w"].as_f64().unwrap() - 2.0).abs() < 0.05);
    let rms = v["rms"].as_f64().unwrap();
    assert!((rms / (1024e-6_f64 * 0.01 * (1.0 / 0.011 - 1.0 / 2.83)).sqrt() - 1.0).abs() < 0.03);
    let coherence = &v["coherence"];
    let n = coherence["n"].as_array().unwrap();
    assert_eq!(n.len(), coherence["gamma2"].as_array().unwrap().len());
    assert_eq!(n.len(), coherence["model_gamma2"].as_array().unwrap().len());
    assert_eq!(v["left"]["class"], "D");

    // One track: no coherence.
    let single = dir.path().join("single.csv");
    std::fs::write(&single, stdout_of(&["--class", "A", "--length", "500m", "--format", "csv"])).unwrap();
    let v: serde_json::Value =
        serde_json::from_str(&stdout_of(&["--analyze", single.to_str().unwrap(), "--format", "json"])).unwrap();
    assert!(v["coherence"].is_null());
    assert_eq!(v["tracks"], 1);
    let table = stdout_of(&["--analyze", single.to_str().unwrap()]);
    assert!(table.contains("ISO 8608 class"), "{table}");
    let spectrum = stdout_of(&["--analyze", single.to_str().unwrap(), "--format", "csv"]);
    assert!(spectrum.starts_with("n,g\n"));
}

fn fails_with(args: &[&str], message: &str) {
    road().args(args).assert().code(2).stderr(predicate::str::contains(message));
}

#[test]
fn bad_input_is_exit_code_2_with_a_clear_message() {
    fails_with(&["--class", "C", "--length", "-5m"], "length = -5");
    fails_with(&["--class", "C", "--dx", "0.2m"], "half the shortest wavelength");
    fails_with(&["--class", "C", "--length", "50m"], "longest wavelength");
    fails_with(&["--gd0", "32e-6", "--w", "0"], "w = 0");
    fails_with(&["--gd0", "32e-6", "--w", "-1.5"], "w = -1.5");
    fails_with(&["--class", "Q"], "not an ISO 8608 class");
    fails_with(&["--class", "A", "--limit", "lower"], "class A has no lower limit");
    fails_with(&["--class", "C", "--length", "10 kg"], "--length");
    fails_with(&["--class", "C", "--tracks", "3"], "tracks");
    fails_with(&[], "give --class");
    fails_with(&["--class", "C", "--gd0", "1e-6"], "cannot be used with");

    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "x,z\n0,0.001\n0.1,0.002\n0.2,oops\n").unwrap();
    let shown = bad.display().to_string();
    fails_with(&["--analyze", &shown], &format!("{shown}:4: column `z`: `oops`"));
    std::fs::write(&bad, "x,z_left,z_right\n0,0,0\n0.1,0\n").unwrap();
    fails_with(&["--analyze", &shown], ":3: column `z_right`");
    std::fs::write(&bad, "x,z\n0,0\n0.1,0\n0.25,0\n").unwrap();
    fails_with(&["--analyze", &shown], ":4: column `x`");
    std::fs::write(&bad, "distance,height\n0,0\n").unwrap();
    fails_with(&["--analyze", &shown], "expected columns `x,z` or `x,z_left,z_right`");
    fails_with(&["--analyze", "/nonexistent/road.csv"], "/nonexistent/road.csv");
    // Too short to fit over the band: a clear message, not a panic.
    std::fs::write(&bad, "x,z\n0,0\n0.1,0.001\n0.2,0\n0.3,0.001\n").unwrap();
    fails_with(&["--analyze", &shown], "samples");
}
