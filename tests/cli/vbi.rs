//! `setupbench vbi` through the real binary: the JSON contract, the speed
//! sweep CSV, flags overriding the config, and bad input (exit 2).

use assert_cmd::Command;

use crate::binary::{json_stdout, setupbench};

const CONFIG: &str = "setups/vbi_table_2_3.toml";

fn vbi_command(args: &[&str]) -> Command {
    let mut command = setupbench();
    command.arg("vbi").arg(CONFIG).args(args);
    command
}

fn vbi(args: &[&str]) -> assert_cmd::assert::Assert {
    vbi_command(args).assert()
}

fn json(args: &[&str]) -> serde_json::Value {
    json_stdout(&mut vbi_command(args))
}

/// Every documented key is present with its unit's magnitude: the Table 2.3
/// bridge's first frequency is (pi/30)^2 sqrt(2.5e12/5000) / (2 pi) = 39.03 Hz,
/// the static deflection of the 203.4 kN vehicle P L^3 / (48 EI) = 45.75 um.
#[test]
fn json_has_the_documented_keys() {
    let v = json(&["--format", "json", "--elements", "20"]);
    let f = v["bridge_frequencies"].as_array().unwrap();
    assert_eq!(f.len(), 5);
    let exact = (std::f64::consts::PI / 30.0).powi(2) * (2.5e12f64 / 5000.0).sqrt() / (2.0 * std::f64::consts::PI);
    assert!((f[0].as_f64().unwrap() / exact - 1.0).abs() < 1e-3);
    let weight = (17735.0 + 3000.0) * 9.80665;
    let w_static = weight * 30f64.powi(3) / (48.0 * 2.5e12);
    assert!((v["static_midspan_deflection"].as_f64().unwrap() / w_static - 1.0).abs() < 1e-9);
    for key in
        ["midspan_displacement_max", "midspan_acceleration_max", "daf", "vehicle_body_accel_rms", "contact_force_min"]
    {
        assert!(v[key].as_f64().is_some(), "{key}");
    }
    assert!(v["daf"].as_f64().unwrap() > 0.9);
}

/// Flags override the config: a moving force has no body (null RMS), its
/// static deflection is F L^3 / (48 EI) on the overridden span and EI.
#[test]
fn flags_override_the_config() {
    let v = json(&[
        "--vehicle",
        "force",
        "--moving-force",
        "50kN",
        "--bridge-length",
        "20m",
        "--bridge-ei",
        "1e11 N m^2",
        "--road-class",
        "none",
        "--elements",
        "10",
        "--format",
        "json",
    ]);
    let w = 50e3 * 20f64.powi(3) / (48.0 * 1e11);
    assert!((v["static_midspan_deflection"].as_f64().unwrap() / w - 1.0).abs() < 1e-9);
    assert!(v["vehicle_body_accel_rms"].is_null());
    assert_eq!(v["contact_force_min"].as_f64().unwrap(), 50e3);
}

#[test]
fn speed_sweep_writes_csv_rows() {
    let out = vbi(&["--sweep-speed", "40:120:40km/h", "--elements", "10", "--road-class", "none", "--format", "csv"])
        .success()
        .get_output()
        .stdout
        .clone();
    let text = String::from_utf8(out).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].starts_with("speed,speed_parameter,daf,midspan_displacement_max"));
    assert_eq!(lines.len(), 4);
    assert!(lines[1].starts_with("11.11"));
}

#[test]
fn time_series_file_has_the_histories() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("ts.csv");
    vbi(&["--elements", "10", "--time-series", path.to_str().unwrap()]).success();
    let text = std::fs::read_to_string(&path).unwrap();
    let header = text.lines().next().unwrap();
    assert!(header.starts_with("time,front_position,displacement_quarter,displacement_mid"), "{header}");
    assert!(header.ends_with("contact_force_front,contact_force_rear"), "{header}");
    assert!(text.lines().count() > 1000);
}

#[test]
fn bad_input_exits_2_naming_what_is_wrong() {
    let err = |args: &[&str]| String::from_utf8(vbi(args).code(2).get_output().stderr.clone()).unwrap();
    assert!(err(&["--bridge-length", "-3m"]).contains("--bridge-length"));
    assert!(err(&["--speed", "100kg"]).contains("velocity"));
    assert!(err(&["--road-class", "Z"]).contains("A (smoothest)"));
    assert!(err(&["--vehicle", "bus"]).contains("two-wheel"));
    assert!(err(&["--sweep-speed", "20:10:5km/h"]).contains("TO >= FROM"));
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    let text = std::fs::read_to_string(CONFIG).unwrap().replacen("elements = 40", "elements = 40\nspan = 3", 1);
    std::fs::write(&bad, text).unwrap();
    let out = Command::cargo_bin("setupbench").unwrap().arg("vbi").arg(&bad).assert().code(2);
    let message = String::from_utf8(out.get_output().stderr.clone()).unwrap();
    assert!(message.contains("bad.toml:") && message.contains("span") && message.contains("unknown key"), "{message}");
}

/// A deck outside the physical range (`bridge::beam::LENGTH_RANGE` and the
/// others) is exit 2 with the allowed range, in the file or from a flag:
/// before, 1e300 m and 1e-300 m spans made the mesh's h^2 over- and
/// underflow and reached the user as "internal error: bridge mass matrix is
/// singular" (exit 1).
#[test]
fn a_deck_outside_the_physical_range_is_bad_input_with_the_range() {
    let err = |args: &[&str]| String::from_utf8(vbi(args).code(2).get_output().stderr.clone()).unwrap();
    for (flag, value, range) in [
        ("--bridge-length", "1e300m", "1 m to 10000 m"),
        ("--bridge-length", "1e-300m", "1 m to 10000 m"),
        ("--bridge-ei", "1e300 N m^2", "1000 N m^2 to 1e21 N m^2"),
        ("--bridge-ei", "1e-300 N m^2", "1000 N m^2 to 1e21 N m^2"),
        ("--bridge-mass-per-length", "1e300 kg/m", "1 kg/m to 1000000 kg/m"),
    ] {
        let message = err(&[flag, value]);
        assert!(message.contains(flag) && message.contains(range) && !message.contains("internal"), "{message}");
    }
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("long.toml");
    let text = std::fs::read_to_string(CONFIG).unwrap().replacen("length = \"30 m\"", "length = \"1e300 m\"", 1);
    std::fs::write(&bad, text).unwrap();
    let out = Command::cargo_bin("setupbench").unwrap().arg("vbi").arg(&bad).assert().code(2);
    let message = String::from_utf8(out.get_output().stderr.clone()).unwrap();
    assert!(
        message.contains("long.toml:8: bridge.length = \"1e300 m\"") && message.contains("1 m to 10000 m"),
        "{message}"
    );
}
