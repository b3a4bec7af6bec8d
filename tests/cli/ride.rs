//! The scripting contract of `check`, `ride` and `springs`, run on the real
//! binary: every shipped setup reports, every bad setup exits 2 with a
//! message that names the file, the right line, the field and the problem.

use std::fs;
use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::binary::{json_stdout, setupbench as bin};

/// Standard output of `setupbench ARGS FILE`, which must succeed.
fn stdout_of(args: &[&str], file: &Path) -> String {
    String::from_utf8(bin().args(args).arg(file).assert().success().get_output().stdout.clone()).unwrap()
}

fn shipped_setups() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = fs::read_dir("setups")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        // `vbi_*.toml` are vehicle–bridge run files (`setupbench vbi`), not car setups.
        .filter(|p| !p.file_name().is_some_and(|n| n.to_string_lossy().starts_with("vbi_")))
        .collect();
    files.sort();
    assert!(files.len() >= 3, "at least three shipped setups");
    files
}

#[test]
fn every_shipped_setup_checks_and_reports_in_all_formats() {
    for file in shipped_setups() {
        bin().arg("check").arg(&file).assert().success();
        let table = stdout_of(&["ride"], &file);
        assert!(table.contains("sprung frequency [Hz]"), "{table}");
        let json: Value = serde_json::from_str(&stdout_of(&["ride", "--format", "json"], &file)).unwrap();
        for key in ["sprung_mass", "heave_frequency", "pitch_frequency", "roll_gradient_deg_per_g", "lltd_front"] {
            assert!(json[key].is_number(), "{}: {key}", file.display());
        }
        for axle in ["front", "rear"] {
            for key in [
                "sprung_mass",
                "unsprung_mass",
                "motion_ratio_heave",
                "motion_ratio_roll",
                "wheel_rate_heave",
                "wheel_rate_roll",
                "tyre_rate",
                "ride_rate",
                "sprung_frequency",
                "unsprung_frequency",
                "critical_damping",
                "quarter_car_damping_ratio",
                "quarter_car_damping_ratio_roll",
                "roll_stiffness",
            ] {
                assert!(json[axle][key].is_number(), "{}: {axle}.{key}", file.display());
            }
        }
        let csv = stdout_of(&["ride", "--format", "csv"], &file);
        assert!(csv.starts_with("section,name,value,unit\n"));
        assert!(csv.contains("front,sprung_frequency,"));
    }
}

/// The JSON values are those of the hand calculation of Table 3.1 (see
/// `src/ride/axle.rs`): front ride rate 4e6 / 140 N/m, front sprung
/// frequency 4.518793 Hz.
#[test]
fn ride_json_carries_the_hand_values() {
    let json: Value =
        serde_json::from_str(&stdout_of(&["ride", "--format", "json"], Path::new("setups/fsae_2022.toml"))).unwrap();
    let ride_rate = json["front"]["ride_rate"].as_f64().unwrap();
    assert!((ride_rate - 4.0e6 / 140.0).abs() < 1e-6);
    let f = json["front"]["sprung_frequency"].as_f64().unwrap();
    assert!((f - 4.518_792_5).abs() < 1e-6);
    assert!((json["sprung_mass"].as_f64().unwrap() - 164.85).abs() < 1e-9);
}

/// Each bad file states in its header the field it breaks and the words
/// the message must hold. The reported line must hold that field's key (or
/// its table's header when the key is missing).
#[test]
fn every_bad_setup_exits_2_with_a_located_message() {
    let dir = Path::new("tests/data/bad_setups");
    let mut count = 0;
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let text = fs::read_to_string(&path).unwrap();
        let header = |tag: &str| {
            text.lines()
                .find_map(|l| l.strip_prefix(tag))
                .unwrap_or_else(|| panic!("{}: no {tag}", path.display()))
                .trim()
                .to_string()
        };
        let (field, expect) = (header("# expect-field:"), header("# expect:"));
        let output = bin().arg("check").arg(&path).assert().code(2).get_output().clone();
        let stderr = String::from_utf8(output.stderr).unwrap();
        assert!(!stderr.contains("panicked"), "{stderr}");
        let first = stderr.lines().next().unwrap();
        let name = path.display().to_string();
        assert!(first.contains(&name), "{first}");
        assert!(first.contains(&expect), "{}: expected {expect:?} in {first}", path.display());
        if !expect.contains("TOML") {
            assert!(first.contains(&field), "{}: expected field {field} in {first}", path.display());
        }
        let line: usize =
            first[first.find(&name).unwrap() + name.len() + 1..].split(':').next().unwrap().parse().unwrap();
        let line_text = text.lines().nth(line - 1).unwrap();
        let key = field.rsplit('.').next().unwrap();
        let parent = field.rsplit('.').nth(1).unwrap_or(key);
        assert!(
            line_text.contains(key) || (line_text.starts_with('[') && line_text.contains(parent)),
            "{}: line {line} is {line_text:?}, which does not hold {field}",
            path.display()
        );
        count += 1;
    }
    assert!(count >= 15, "one file per error kind");
}

#[test]
fn missing_file_and_bad_arguments_exit_2() {
    bin().args(["check", "no/such/file.toml"]).assert().code(2).stderr(predicates::str::contains("no/such/file.toml"));
    bin().args(["ride", "setups/fsae_2022.toml", "--format", "xml"]).assert().code(2);
}

/// Select springs, write the new setup, read it back with `ride`, and find
/// the targets met within what the 1 N/mm rounding allows.
#[test]
fn springs_write_round_trip() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("selected.toml");
    bin()
        .args([
            "springs",
            "setups/fsae_2022.toml",
            "--heave-freq",
            "4.0Hz,4.4Hz",
            "--roll-gradient",
            "0.6deg/g",
            "--lltd",
            "0.48",
        ])
        .args(["--step", "1N/mm", "--write"])
        .arg(&out)
        .assert()
        .success();
    let text = fs::read_to_string(&out).unwrap();
    assert!(text.contains("# Formula Student car of the thesis"), "comments kept");
    let json: Value = serde_json::from_str(&stdout_of(&["ride", "--format", "json"], &out)).unwrap();
    // A 1 N/mm step moves a 14-28 N/mm spring by at most 0.5 N/mm, under 4 %
    // in rate and so under 2 % in frequency (f ~ sqrt(k)).
    assert!((json["front"]["sprung_frequency"].as_f64().unwrap() - 4.0).abs() < 0.02 * 4.0);
    assert!((json["rear"]["sprung_frequency"].as_f64().unwrap() - 4.4).abs() < 0.02 * 4.4);
    assert!((json["roll_gradient_deg_per_g"].as_f64().unwrap() - 0.6).abs() < 0.04 * 0.6);
    assert!((json["lltd_front"].as_f64().unwrap() - 0.48).abs() < 0.01);
    // It refuses to overwrite without --force and leaves the file as it was.
    bin()
        .args([
            "springs",
            "setups/fsae_2022.toml",
            "--heave-freq",
            "3Hz,3Hz",
            "--roll-gradient",
            "0.6deg/g",
            "--lltd",
            "0.48",
            "--write",
        ])
        .arg(&out)
        .assert()
        .code(2);
    assert_eq!(fs::read_to_string(&out).unwrap(), text);
}

#[test]
fn springs_for_corner_layouts_set_the_bar() {
    let json = json_stdout(
        bin()
            .args([
                "springs",
                "setups/road_car_hatchback.toml",
                "--heave-freq",
                "1.3Hz,1.45Hz",
                "--roll-gradient",
                "5deg/g",
                "--lltd",
                "0.6",
            ])
            .args(["--format", "json"]),
    );
    let fields: Vec<&str> = json["rates"].as_array().unwrap().iter().map(|r| r["field"].as_str().unwrap()).collect();
    assert!(fields.contains(&"front.suspension.corner.bar_rate"), "{fields:?}");
    assert!((json["achieved"]["roll_gradient_deg_per_g"].as_f64().unwrap() - 5.0).abs() < 1e-9);
}

#[test]
fn impossible_spring_targets_exit_2() {
    bin()
        .args([
            "springs",
            "setups/fsae_2022.toml",
            "--heave-freq",
            "9Hz,4Hz",
            "--roll-gradient",
            "0.6deg/g",
            "--lltd",
            "0.48",
        ])
        .assert()
        .code(2)
        .stderr(predicates::str::contains("ride rate must stay below the tyre rate"));
    bin()
        .args([
            "springs",
            "setups/fsae_2022.toml",
            "--heave-freq",
            "4Hz,4Hz",
            "--roll-gradient",
            "0.6deg/g",
            "--lltd",
            "0.95",
        ])
        .assert()
        .code(2)
        .stderr(predicates::str::contains("reachable"));
    bin()
        .args([
            "springs",
            "setups/fsae_2022.toml",
            "--heave-freq",
            "4Hz",
            "--roll-gradient",
            "0.6deg/g",
            "--lltd",
            "0.5",
        ])
        .assert()
        .code(2)
        .stderr(predicates::str::contains("front,rear"));
}

/// A setup that leaves `tyre_rate` out takes the tyre file's
/// VERTICAL_STIFFNESS (read here from the file's text), and the ride rate is
/// then the wheel rate in series with it (thesis eq. 3.4).
#[test]
fn tyre_rate_comes_from_the_tyre_file_when_absent() {
    let tir = fs::canonicalize("tire_files/FSAE_Defaults.tir").unwrap();
    let stiffness: f64 = fs::read_to_string(&tir)
        .unwrap()
        .lines()
        .find(|l| l.starts_with("VERTICAL_STIFFNESS"))
        .and_then(|l| l.split('=').nth(1))
        .and_then(|v| v.split('$').next())
        .map(|v| v.trim().parse().unwrap())
        .unwrap();
    let text: String = fs::read_to_string("setups/fsae_2022.toml")
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with("tyre_rate"))
        .map(|l| l.replace("../tire_files/FSAE_Defaults.tir", &tir.display().to_string().replace('\\', "/")))
        .collect::<Vec<_>>()
        .join("\n");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("from_file.toml");
    fs::write(&path, text).unwrap();
    let json: Value = serde_json::from_str(&stdout_of(&["ride", "--format", "json"], &path)).unwrap();
    for axle in ["front", "rear"] {
        let a = &json[axle];
        assert_eq!(a["tyre_rate"].as_f64().unwrap(), stiffness);
        let kw = a["wheel_rate_heave"].as_f64().unwrap();
        let series = kw * stiffness / (kw + stiffness);
        assert!((a["ride_rate"].as_f64().unwrap() - series).abs() < 1e-9 * series, "{axle}");
    }
    assert!(stdout_of(&["ride"], &path).contains("front tyre rate: VERTICAL_STIFFNESS of"));
}
