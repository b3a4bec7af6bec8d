//! The workbench through the binary: the headless script mode end to end
//! (edit, check the Ride tab, save, reload with `ride --format json`), its
//! errors and exit codes, and the refusal to start without a terminal.

use assert_cmd::Command;
use predicates::prelude::*;

fn setupbench() -> Command {
    Command::cargo_bin("setupbench").unwrap()
}

fn shipped(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("setups").join(name)
}

/// Front sprung frequency of the FSAE setup with front heave spring `k`
/// [N/m], by hand: WR = k / (2 MR^2) with MR = 0.5, ride rate in series
/// with the 100 N/mm tyre, corner sprung mass (208 - 43.15) kg * 43 % / 2.
fn front_frequency(k: f64) -> f64 {
    let wr = k / (2.0 * 0.5 * 0.5);
    let rr = wr * 100_000.0 / (wr + 100_000.0);
    let corner = (208.0 - 43.15) * 0.43 / 2.0;
    (rr / corner).sqrt() / (2.0 * std::f64::consts::PI)
}

/// Saving the embedded default from the workbench to another folder keeps
/// it working: its shipped tyre file is written as the built-in name
/// `builtin:FSAE_Defaults.tir` (before, `../tire_files/...` was kept and
/// pointed nowhere), so `check` and `ymd` on the saved copy succeed.
#[test]
fn the_embedded_default_saved_elsewhere_still_finds_its_tyre() {
    let dir = tempfile::tempdir().unwrap();
    let saved = dir.path().join("my car.toml");
    let script = dir.path().join("save.script");
    std::fs::write(&script, format!("key ctrl-s\ntype {}\nkey enter\nassert-contains saved\nkey q\n", saved.display()))
        .unwrap();
    setupbench().arg("tui").arg("--script").arg(&script).assert().success();
    let text = std::fs::read_to_string(&saved).unwrap();
    assert_eq!(text.matches("tyre_file = \"builtin:FSAE_Defaults.tir\"").count(), 2, "{text}");
    setupbench().arg("check").arg(&saved).assert().success();
    let out = setupbench().arg("ymd").arg(&saved).args(["--format", "json"]).assert().success();
    let json: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    assert!(json.is_object(), "{json}");
}

#[test]
fn script_edits_checks_ride_tab_saves_and_the_file_reloads() {
    let dir = tempfile::tempdir().unwrap();
    let setup = dir.path().join("fsae.toml");
    std::fs::copy(shipped("fsae_2022.toml"), &setup).unwrap();
    let f_new = front_frequency(25_000.0);
    let f_text = format!("{f_new:.3}"); // the Ride tab shows 3 decimals below 10
    assert_ne!(f_text, format!("{:.3}", front_frequency(20_000.0)));
    let script = dir.path().join("edit.script");
    std::fs::write(
        &script,
        format!(
            "# change the front heave spring and look at the Ride tab\n\
             select front.suspension.decoupled.heave_spring\n\
             type 25 N/mm\n\
             key enter\n\
             assert-contains heave_spring = 25 N/mm\n\
             action next_tab\n\
             assert-contains {f_text}\n\
             dump ride\n\
             key ctrl-s\n\
             assert-contains saved\n\
             key q\n"
        ),
    )
    .unwrap();
    let dumps = dir.path().join("dumps");
    setupbench()
        .arg("tui")
        .arg(&setup)
        .arg("--script")
        .arg(&script)
        .args(["--size", "120x40", "--dump"])
        .arg(&dumps)
        .assert()
        .success();
    let ride = std::fs::read_to_string(dumps.join("ride.txt")).unwrap();
    let line = ride.lines().find(|l| l.contains("sprung frequency [Hz]")).unwrap();
    let values: Vec<&str> = line.split("[Hz]").nth(1).unwrap().split_whitespace().collect();
    assert_eq!(values[0], f_text, "front value on the sprung frequency row: {line}");

    let text = std::fs::read_to_string(&setup).unwrap();
    assert!(text.contains("heave_spring = \"25 N/mm\"            # Table 3.1"), "value and comment kept:\n{text}");
    let out = setupbench().arg("ride").arg(&setup).args(["--format", "json"]).assert().success();
    let json: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    let wr = json["front"]["wheel_rate_heave"].as_f64().unwrap();
    let f = json["front"]["sprung_frequency"].as_f64().unwrap();
    // 25 N/mm / (2 * 0.5^2) = 50 N/mm exactly in f64 up to rounding (1e-9 N/m).
    assert!((wr - 50_000.0).abs() < 1e-9, "{wr}");
    // Same formula, different operation order: a few ulps.
    assert!((f - f_new).abs() < 1e-12 * f_new, "{f} vs {f_new}");
    // Rear untouched: bit for bit what the shipped file gives, and by hand
    // 35 / (2 x 0.25) N/mm; the file's motion ratio is its hardpoints'
    // kinematic 0.5, exact to the last printed digit of the points
    // (relative 1e-14 covers it; docs/kinematics.md).
    let out = setupbench().arg("ride").arg(shipped("fsae_2022.toml")).args(["--format", "json"]).assert().success();
    let shipped_json: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    let rear = json["rear"]["wheel_rate_heave"].as_f64().unwrap();
    assert_eq!(rear, shipped_json["rear"]["wheel_rate_heave"].as_f64().unwrap(), "rear untouched");
    assert!((rear - 70_000.0).abs() < 1e-14 * 70_000.0, "35/(2*0.25): {rear}");
}

#[test]
fn dumps_go_to_stdout_with_a_dash() {
    let dir = tempfile::tempdir().unwrap();
    let script = dir.path().join("s");
    std::fs::write(&script, "key tab\ndump first\n").unwrap();
    setupbench()
        .args(["tui", "--dump", "-", "--size", "100x30", "--script"])
        .arg(&script)
        .assert()
        .success()
        .stdout(predicate::str::starts_with("--- dump first ---\n").and(predicate::str::contains("ride: per axle")));
}

#[test]
fn a_bad_script_line_is_exit_2_with_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let script = dir.path().join("bad.script");
    std::fs::write(&script, "key tab\n# fine\nkey hyperspace\n").unwrap();
    setupbench()
        .args(["tui", "--script"])
        .arg(&script)
        .assert()
        .code(2)
        .stderr(predicate::str::contains(format!("{}:3: unknown key \"hyperspace\"", script.display())));
    std::fs::write(&script, "select front.nope\n").unwrap();
    setupbench()
        .args(["tui", "--script"])
        .arg(&script)
        .assert()
        .code(2)
        .stderr(predicate::str::contains(":1: no setup field \"front.nope\""));
}

#[test]
fn a_failed_assertion_is_exit_1() {
    let dir = tempfile::tempdir().unwrap();
    let script = dir.path().join("a.script");
    std::fs::write(&script, "assert-contains Setup\nassert-contains no such text here\n").unwrap();
    setupbench().args(["tui", "--script"]).arg(&script).assert().code(1).stderr(
        predicate::str::contains(":2: assert-contains failed").and(predicate::str::contains("no such text here")),
    );
}

#[test]
fn a_bad_keymap_or_size_is_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let script = dir.path().join("s");
    std::fs::write(&script, "key tab\n").unwrap();
    let keymap = dir.path().join("keymap.toml");
    std::fs::write(&keymap, "[normal]\n\"x\" = { action = \"explode\" }\n").unwrap();
    setupbench()
        .args(["tui", "--script"])
        .arg(&script)
        .arg("--keymap")
        .arg(&keymap)
        .assert()
        .code(2)
        .stderr(predicate::str::contains("bad keymap").and(predicate::str::contains("unknown action \"explode\"")));
    // The user keymap in the config dir is read by the interactive app;
    // its error comes before the terminal check.
    std::fs::create_dir_all(dir.path().join("setupbench")).unwrap();
    std::fs::copy(&keymap, dir.path().join("setupbench/keymap.toml")).unwrap();
    setupbench()
        .env("XDG_CONFIG_HOME", dir.path())
        .assert()
        .code(2)
        .stderr(predicate::str::contains("setupbench/keymap.toml: bad keymap"));
    setupbench()
        .args(["tui", "--size", "wide", "--script"])
        .arg(&script)
        .assert()
        .code(2)
        .stderr(predicate::str::contains("COLUMNSxROWS"));
}

#[test]
fn without_a_terminal_it_says_so_instead_of_hanging() {
    setupbench()
        .env("XDG_CONFIG_HOME", tempfile::tempdir().unwrap().path())
        .assert()
        .code(2)
        .stderr(predicate::str::contains("needs a terminal"));
    setupbench()
        .arg("tui")
        .arg(shipped("fsae_2022.toml"))
        .assert()
        .code(2)
        .stderr(predicate::str::contains("needs a terminal"));
}

/// Typing 99999999999999999999999 (1e23 N/mm) into the tyre-rate field
/// aborted the whole workbench (the Ride sim tab's time step asked for
/// terabytes). The edit is now refused by the loader's own rule, a value
/// past anything a vehicle has (`setup::plausibility::impossible_values`),
/// with the reason on screen, and so is the same number in the heave
/// spring and the track (a 1e6 m track aborted too); the setup is
/// unchanged and the workbench runs on (the Ride sim tab computes, `q` quits with nothing to save).
#[test]
fn an_absurd_value_typed_into_a_field_that_sizes_the_work_is_refused_with_the_reason() {
    let dir = tempfile::tempdir().unwrap();
    let setup = dir.path().join("fsae.toml");
    std::fs::copy(shipped("fsae_2022.toml"), &setup).unwrap();
    let mut script = String::new();
    for field in ["front.tyre_rate", "rear.suspension.decoupled.heave_spring", "front.track"] {
        script.push_str(&format!(
            "select {field}\ntype 99999999999999999999999\nkey enter\nassert-contains outside what any vehicle has\n"
        ));
    }
    script.push_str("tab Ride sim\nassert-contains Ride sim\nkey q\n");
    let path = dir.path().join("absurd.script");
    std::fs::write(&path, script).unwrap();
    let out = setupbench()
        .arg("tui")
        .arg(&setup)
        .arg("--script")
        .arg(&path)
        .timeout(std::time::Duration::from_secs(120))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(std::fs::read_to_string(&setup).unwrap(), std::fs::read_to_string(shipped("fsae_2022.toml")).unwrap());
}
