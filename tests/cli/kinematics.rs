//! The scripting contract of `setupbench kinematics` on the real binary:
//! the CSV columns the issue names, JSON, member loads, unreachable travel,
//! bad input (exit 2 naming file, line, field), and the ride's use of the
//! kinematic motion ratios with a warning for a typed value that differs.

use std::fs;

use serde_json::Value;

use crate::binary::{json_stdout, setupbench as bin};

const FSAE: &str = "setups/fsae_2022.toml";
const COLUMNS: &str = "travel,camber,toe,caster,kpi,scrub,trail,track_change,spring_length,motion_ratio,rc_height,rc_lateral,anti_dive,anti_squat,heave_motion_ratio,roll_motion_ratio";

fn stdout(args: &[&str]) -> String {
    let out = bin().args(args).assert().success().get_output().stdout.clone();
    String::from_utf8(out).unwrap()
}

fn csv_rows(text: &str) -> Vec<Vec<f64>> {
    text.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect()
}

#[test]
fn csv_has_the_issue_columns_and_the_static_values_of_the_file() {
    let text = stdout(&["kinematics", FSAE, "--sweep", "heave", "--format", "csv"]);
    assert_eq!(text.lines().next().unwrap(), COLUMNS);
    let rows = csv_rows(&text);
    assert_eq!(rows.len(), 61, "default range -30mm:30mm:1mm");
    assert!((rows[0][0] + 0.03).abs() < 1e-12 && (rows[60][0] - 0.03).abs() < 1e-12);
    let stat = &rows[30];
    assert_eq!(stat[0], 0.0);
    // The file states heave motion ratio 0.5, roll centre 30 mm, camber -1.5 deg.
    assert!((stat[9] - 0.5).abs() < 1e-9, "motion ratio {}", stat[9]);
    assert!((stat[10] - 0.03).abs() < 1e-9, "rc height {}", stat[10]);
    assert!((stat[1] + 1.5f64.to_radians()).abs() < 1e-9, "camber {}", stat[1]);
    // Track change is zero at static and the heave element shortens in bump.
    assert_eq!(stat[7], 0.0);
    assert!(rows[40][8] < stat[8] && rows[20][8] > stat[8]);
}

/// The sweep's motion ratio is the heave element's in one-wheel bump: with
/// installation g = (1, 1) / (2 MR_h) (docs/ride.md) that is 1 / g_L =
/// 2 MR_h = 1.0 for the file's MR_h = 0.5, while the heave- and roll-mode
/// ratios are the file's 0.5 and 0.5. The table header names element and mode.
#[test]
fn motion_ratio_column_names_its_element_and_mode_beside_the_mode_ratios() {
    let rows = csv_rows(&stdout(&["kinematics", FSAE, "--sweep", "bump", "--format", "csv"]));
    let stat = &rows[30];
    // The linkage reproduces the file's ratios to its design accuracy (1e-9, as above).
    assert!((stat[9] - 1.0).abs() < 1e-9, "bump MR {}", stat[9]);
    assert!((stat[14] - 0.5).abs() < 1e-9, "heave MR {}", stat[14]);
    assert!((stat[15] - 0.5).abs() < 1e-9, "roll MR {}", stat[15]);
    let table = stdout(&["kinematics", FSAE, "--sweep", "bump"]);
    for header in ["MR heave element, one-wheel bump [-]", "MR heave mode [-]", "MR roll mode [-]"] {
        assert!(table.contains(header), "{header}");
    }
    let roll = stdout(&["kinematics", FSAE, "--sweep", "roll"]);
    assert!(roll.contains("MR roll element, roll [-]"));
}

#[test]
fn roll_sweep_json_is_in_radians_and_mirrors_about_static() {
    let text = stdout(&["kinematics", FSAE, "--sweep", "roll", "--range=-1deg:1deg:0.5deg", "--format", "json"]);
    let json: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(json["axle"], "front");
    assert_eq!(json["kind"], "roll");
    let points = json["points"].as_array().unwrap();
    assert_eq!(points.len(), 5);
    assert!((points[4]["travel"].as_f64().unwrap() - 1f64.to_radians()).abs() < 1e-12);
    // Symmetric car: the roll-centre height is even and its lateral offset odd in roll.
    let f = |i: usize, k: &str| points[i][k].as_f64().unwrap();
    assert!((f(0, "rc_height") - f(4, "rc_height")).abs() < 1e-9);
    assert!((f(0, "rc_lateral") + f(4, "rc_lateral")).abs() < 1e-9);
    assert!(json["upper_limit"].is_null() && json["lower_limit"].is_null());
}

#[test]
fn loads_report_every_member_and_the_jacking_force() {
    let text = stdout(&["kinematics", FSAE, "--loads", "0N,0N,1000N", "--format", "json"]);
    let json: Value = serde_json::from_str(&text).unwrap();
    let members: Vec<&str> =
        json["members"].as_array().unwrap().iter().map(|m| m["member"].as_str().unwrap()).collect();
    for m in
        ["lower_front_leg", "lower_rear_leg", "upper_front_leg", "upper_rear_leg", "tie_rod", "pushrod", "drop_link"]
    {
        assert!(members.contains(&m), "{members:?}");
    }
    let pushrod = json["members"].as_array().unwrap().iter().find(|m| m["member"] == "pushrod").unwrap();
    assert!(pushrod["force"].as_f64().unwrap() < -500.0, "a pushrod is in compression under vertical load");
    assert!(json["jacking_force"].is_number());
    let csv =
        stdout(&["kinematics", "setups/club_single_seater.toml", "--loads", "0N,-2000N,1500N", "--format", "csv"]);
    assert!(csv.starts_with("member,force,unit"));
    assert!(csv.contains("spring_force,") && csv.contains("jacking_force,"));
}

#[test]
fn unreachable_travel_ends_the_sweep_and_says_where() {
    let json = json_stdout(bin().args(["kinematics", FSAE, "--range", "0mm:400mm:10mm", "--format", "json"]));
    let limit = &json["upper_limit"];
    assert!(limit["at"].as_f64().unwrap() > 0.03 && limit["at"].as_f64().unwrap() < 0.4, "{limit}");
    assert!(["toggle", "lock_up", "interference"].contains(&limit["reason"].as_str().unwrap()));
    let last = json["points"].as_array().unwrap().last().unwrap()["travel"].as_f64().unwrap();
    assert!(last <= limit["at"].as_f64().unwrap());
    let err =
        bin().args(["kinematics", FSAE, "--range", "0mm:400mm:10mm"]).assert().success().get_output().stderr.clone();
    assert!(String::from_utf8(err).unwrap().contains("unreachable above"));
}

fn temp_with(from: &str, edit: (&str, &str)) -> (tempfile::TempDir, std::path::PathBuf) {
    let text = fs::read_to_string(from).unwrap();
    let edited = text.replacen(edit.0, edit.1, 1);
    assert_ne!(text, edited, "edit {edit:?} did not apply");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("car.toml");
    fs::write(&path, edited).unwrap();
    (dir, path)
}

#[test]
fn bad_input_exits_2_naming_file_line_and_field() {
    // No hardpoints on the axle.
    let hatch = "setups/road_car_hatchback.toml";
    let err = bin().args(["kinematics", hatch]).assert().code(2).get_output().stderr.clone();
    assert!(String::from_utf8(err).unwrap().contains("front.hardpoints = (missing)"));
    // A point with a unit of the wrong dimension.
    let text = fs::read_to_string(FSAE).unwrap();
    let wheel = text.lines().find(|l| l.starts_with("wheel_centre")).unwrap().to_string();
    let (_d, path) = temp_with(FSAE, (&wheel, &wheel.replacen(" mm\"", " kg\"", 1)));
    let err = bin().arg("kinematics").arg(&path).assert().code(2).get_output().stderr.clone();
    let err = String::from_utf8(err).unwrap();
    let line = fs::read_to_string(&path).unwrap().lines().position(|l| l.starts_with("wheel_centre")).unwrap() + 1;
    assert!(err.contains(&format!(":{line}:")) && err.contains("front.hardpoints.wheel_centre"), "{err}");
    // The corner layout needs the spring's chassis end.
    let club = "setups/club_single_seater.toml";
    let text = fs::read_to_string(club).unwrap();
    let spring_line = text.lines().find(|l| l.starts_with("spring_chassis")).unwrap().to_string();
    let (_d2, path) = temp_with(club, (&format!("{spring_line}\n"), ""));
    let err = bin().arg("kinematics").arg(&path).assert().code(2).get_output().stderr.clone();
    assert!(String::from_utf8(err).unwrap().contains("front.hardpoints.spring_chassis"));
    // Bad ranges and loads.
    for args in [["--range", "30mm:-30mm:1mm"], ["--range", "0:1:0"], ["--range", "1kg:2kg:1kg"], ["--loads", "1,2"]] {
        let err = bin().arg("kinematics").arg(FSAE).args(args).assert().code(2).get_output().stderr.clone();
        assert!(String::from_utf8(err).unwrap().contains(args[0]), "{args:?}");
    }
}

#[test]
fn ride_uses_the_kinematic_motion_ratio_and_warns_about_a_typed_one() {
    let (_d, path) = temp_with(FSAE, ("heave_motion_ratio = 0.5 ", "heave_motion_ratio = 0.6 "));
    let out = bin().args(["ride", "--format", "json"]).arg(&path).assert().success().get_output().clone();
    let json: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!((json["front"]["motion_ratio_heave"].as_f64().unwrap() - 0.5).abs() < 1e-9);
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("front.suspension.decoupled.heave_motion_ratio = 0.6000"), "{err}");
    // The shipped file types exactly what its hardpoints give: no warning.
    let out = bin().args(["ride", FSAE]).assert().success().get_output().stderr.clone();
    assert!(!String::from_utf8(out).unwrap().contains("hardpoints"));
}

/// Wheel rate against travel (heave sweep, JSON `wheel_rates`): at the static
/// position it is the ride calculation's heave wheel rate, and along the
/// sweep it is the energy-balance rate k (ds/dz)^2 / 2 of the heave element,
/// with ds/dz taken by central differences of the sweep's own
/// `spring_length` column (independent of the motion-ratio derivatives).
/// With 1 mm steps the difference quotient's truncation error is of order
/// h^2 s''' / (6 s'), about 1e-5 here, hence the 2e-4 relative tolerance.
#[test]
fn wheel_rate_against_travel_follows_the_spring_length() {
    let json: Value = serde_json::from_str(&stdout(&[
        "kinematics",
        FSAE,
        "--sweep",
        "heave",
        "--range",
        "-20mm:20mm:1mm",
        "--format",
        "json",
    ]))
    .unwrap();
    let ride: Value = serde_json::from_str(&stdout(&["ride", FSAE, "--format", "json"])).unwrap();
    let setup = setupbench::setup::load_setup(std::path::Path::new(FSAE)).unwrap();
    let setupbench::setup::Suspension::Decoupled(d) = &setup.front.suspension else { panic!("decoupled front") };
    let k = d.heave_spring.si();
    let points = json["points"].as_array().unwrap();
    let rates = json["wheel_rates"].as_array().unwrap();
    assert_eq!(points.len(), rates.len());
    let at = |i: usize, key: &str| points[i][key].as_f64().unwrap();
    let static_index = (0..points.len()).find(|&i| at(i, "travel").abs() < 1e-12).unwrap();
    let static_rate = rates[static_index]["heave"].as_f64().unwrap();
    let ride_rate = ride["front"]["wheel_rate_heave"].as_f64().unwrap();
    assert!((static_rate - ride_rate).abs() < 1e-9 * ride_rate, "{static_rate} {ride_rate}");
    let mut spread = (f64::MAX, f64::MIN);
    for (i, point_rates) in rates.iter().enumerate().take(points.len() - 1).skip(1) {
        let ds_dz =
            (at(i + 1, "spring_length") - at(i - 1, "spring_length")) / (at(i + 1, "travel") - at(i - 1, "travel"));
        let expected = k * ds_dz * ds_dz / 2.0;
        let rate = point_rates["heave"].as_f64().unwrap();
        assert!((rate - expected).abs() < 2e-4 * expected, "travel {}: {rate} vs {expected}", at(i, "travel"));
        spread = (spread.0.min(rate), spread.1.max(rate));
    }
    // The shipped linkage is progressive enough to see: the rate changes along the sweep.
    assert!(spread.1 - spread.0 > 0.02 * ride_rate, "{spread:?}");
}
