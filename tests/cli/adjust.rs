//! `setupbench adjust`: the pad equilibrium, changes, sensitivities and
//! targets through the real binary; bad adjuster input is exit 2 naming it.

use crate::binary::{json_stdout, setupbench};

const CLUB: &str = "setups/club_single_seater.toml";
const G: f64 = 9.80665;

/// The JSON keys of the issue, and hand statics on them: the corner loads
/// sum to the weight (the club car with driver, by `ride --format json`'s
/// mass), the cross weight is (FR + RL) / total of those loads, the front
/// weight (FL + FR) / total, and the rake is atan of the ride-height
/// difference over the wheelbase (2.75 m in the file).
#[test]
fn equilibrium_json_has_the_corners_and_totals() {
    let eq = json_stdout(setupbench().args(["adjust", CLUB, "--format", "json"]));
    let load = |c: &str| eq["corners"][c]["load"].as_f64().unwrap();
    let total = load("fl") + load("fr") + load("rl") + load("rr");
    let ride = json_stdout(setupbench().args(["ride", CLUB, "--format", "json"]));
    let mass = ride["mass"]["total"].as_f64().unwrap();
    assert!((total - mass * G).abs() < 1e-6 * total, "{total} N against {} N", mass * G);
    let cross = (load("fr") + load("rl")) / total;
    assert!((eq["cross_weight"].as_f64().unwrap() - cross).abs() < 1e-12);
    assert!((eq["front_weight"].as_f64().unwrap() - (load("fl") + load("fr")) / total).abs() < 1e-12);
    for c in ["fl", "fr", "rl", "rr"] {
        for key in ["load", "ride_height", "spring_force", "travel", "camber", "toe"] {
            assert!(eq["corners"][c][key].is_number(), "corners.{c}.{key}: {}", eq["corners"][c]);
        }
    }
    let rh = |c: &str| eq["corners"][c]["ride_height"].as_f64().unwrap();
    let wheelbase = 2.75;
    let rake = (((rh("rl") + rh("rr")) - (rh("fl") + rh("fr"))) / 2.0 / wheelbase).atan();
    assert!((eq["rake"].as_f64().unwrap() - rake).abs() < 1e-12, "{} vs {rake}", eq["rake"]);
    // The measured sheet beside it: 122.0 kg at FL, 50.44 % cross by hand.
    assert!((eq["corners"]["fl"]["measured_load"].as_f64().unwrap() - 122.0 * G).abs() < 1e-9);
    let measured = (124.5 + 162.5) / (122.0 + 124.5 + 162.5 + 160.0);
    assert!((eq["measured_cross_weight"].as_f64().unwrap() - measured).abs() < 1e-12);
}

/// `--change` gives the state after with `before`; one front pushrod turn
/// moves load onto that corner's diagonal (cross weight down) and raises
/// its ride height; the bar position writes its rate.
#[test]
fn a_change_reports_before_and_after() {
    let out = json_stdout(setupbench().args([
        "adjust",
        CLUB,
        "--change",
        "fl_pushrod=+1turn,rear_bar=3",
        "--format",
        "json",
    ]));
    let before = &out["before"];
    assert!(out["cross_weight"].as_f64().unwrap() < before["cross_weight"].as_f64().unwrap());
    let rise = out["corners"]["fl"]["ride_height"].as_f64().unwrap()
        - before["corners"]["fl"]["ride_height"].as_f64().unwrap();
    assert!(rise > 0.5e-3 && rise < 1.5e-3, "{rise}");
    // A symmetric bar change on a symmetric car moves nothing on a flat pad
    // but the roll rate: the rear roll wheel rate gains 2 x 5 N/mm / 1.5^2
    // = 4.44 N/mm (ride::installation's bar term, the typed bar motion
    // ratio 1.5 that the hardpoints reproduce) within the kinematic ratio's 1 %.
    let roll = |v: &serde_json::Value| v["axles"]["rear"]["roll_wheel_rate"].as_f64().unwrap();
    let gain = roll(&out) - roll(before);
    assert!((gain - 2.0 * 5000.0 / 2.25).abs() < 0.01 * 4444.0, "{gain}");
}

/// The sensitivity JSON: adjuster -> quantity -> change per unit, with the
/// unit of each row. A perch turn at FL and at FR move the cross weight
/// equally and oppositely (mirror symmetry of the car).
#[test]
fn sensitivity_is_adjuster_by_quantity() {
    let out = json_stdout(setupbench().args(["adjust", CLUB, "--sensitivity", "--format", "json"]));
    let s = &out["sensitivity"];
    let fl = s["fl_perch"]["cross_weight"].as_f64().unwrap();
    let fr = s["fr_perch"]["cross_weight"].as_f64().unwrap();
    assert!(fl < 0.0 && (fl + fr).abs() < 1e-9, "{fl} {fr}");
    assert_eq!(out["units"]["fl_pushrod"], "turn");
    assert_eq!(out["units"]["front_bar"], "position");
    assert_eq!(out["units"]["fl_camber_shim"], "mm");
}

/// Targets: ride heights, cross weight and a camber, met and written to a
/// copy that keeps the file's comments; re-reading the copy gives the
/// targets (an independent solve of the written file).
#[test]
fn targets_are_met_and_written() {
    let dir = tempfile::tempdir().unwrap();
    let out_file = dir.path().join("pad.toml");
    let targets = "front_ride_height=31mm,rear_ride_height=46mm,cross_weight=50.5%,fl_camber=-2.3deg";
    let out = json_stdout(
        setupbench().args(["adjust", CLUB, "--target", targets, "--format", "json", "--write"]).arg(&out_file),
    );
    for m in out["misses"].as_array().unwrap() {
        assert!(m["met"].as_bool().unwrap(), "{m}");
    }
    let text = std::fs::read_to_string(&out_file).unwrap();
    assert!(text.contains("# On the setup pad"), "comments kept");
    let again = json_stdout(setupbench().args(["adjust", "--format", "json"]).arg(&out_file));
    let axle = |a: [&str; 2]| {
        (again["corners"][a[0]]["ride_height"].as_f64().unwrap()
            + again["corners"][a[1]]["ride_height"].as_f64().unwrap())
            / 2.0
    };
    // Met means within 1e-3 of each scale: 1 um, 1e-6 of cross weight, 1e-5 deg.
    assert!((axle(["fl", "fr"]) - 0.031).abs() < 2e-6, "{}", axle(["fl", "fr"]));
    assert!((axle(["rl", "rr"]) - 0.046).abs() < 2e-6);
    assert!((again["cross_weight"].as_f64().unwrap() - 0.505).abs() < 2e-6);
    assert!((again["corners"]["fl"]["camber"].as_f64().unwrap().to_degrees() + 2.3).abs() < 2e-5);
    // Whole turns only on the pushrods: the written positions are whole.
    let doc: toml::Value = toml::from_str(&text).unwrap();
    let pushrod = &doc["front"]["adjusters"]["pushrod"]["position"];
    for p in pushrod.as_array().map(|a| a.to_vec()).unwrap_or_else(|| vec![pushrod.clone()]) {
        let mm: f64 = p.as_str().unwrap().trim_end_matches(" mm").parse().unwrap();
        assert!((mm - mm.round()).abs() < 1e-9, "{p}");
    }
}

/// A target out of reach is said plainly, naming the adjuster at its limit.
#[test]
fn an_unreachable_target_names_the_adjuster_at_its_limit() {
    let out = setupbench().args(["adjust", CLUB, "--target", "front_ride_height=80mm"]).assert().success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    assert!(text.contains("missed") && text.contains("at its max"), "{text}");
}

/// Bad adjuster input is exit 2 naming it: an unknown adjuster, a change
/// past its range, a part turn where only whole turns exist, a bare number
/// for a length, a bar position that does not exist.
#[test]
fn bad_adjuster_input_is_exit_2_naming_it() {
    for (change, expect) in [
        ("fl_spring=+1mm", "fl_spring"),
        ("front_pushrod=+1turn", "per corner"),
        ("fl_pushrod=+9turn", "runs out of its range"),
        ("fl_pushrod=+0.5turn", "whole turns"),
        ("fl_perch=+2", "needs a unit"),
        ("rear_bar=7", "runs out of its range"),
        ("rear_bar=2.5", "whole positions"),
        ("front_clicks=6.5", "whole clicks"),
        ("front_clicks=12", "runs out of its range"),
        ("fl_bump_clicks=+1", "no damper of the setup's front axle has a click map counting this adjuster"),
        ("fl_pushrod", "name=value"),
    ] {
        let out = setupbench().args(["adjust", CLUB, "--change", change]).assert().code(2);
        let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
        assert!(err.contains(expect), "{change}: {err}");
    }
    let out = setupbench().args(["adjust", CLUB, "--target", "front_ride_hieght=30mm"]).assert().code(2);
    assert!(String::from_utf8_lossy(&out.get_output().stderr).contains("unknown quantity"));
    // A ride-height target without the design ride height to measure from.
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("no_design.toml");
    let text = std::fs::read_to_string(CLUB).unwrap().replace("design_ride_height = \"30 mm\"", "");
    std::fs::write(&file, text.replace("../tire_files/", &format!("{}/tire_files/", env!("CARGO_MANIFEST_DIR"))))
        .unwrap();
    let out = setupbench().args(["adjust", "--target", "front_ride_height=31mm"]).arg(&file).assert().code(2);
    let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(err.contains("front.pad.design_ride_height"), "{err}");
}

/// A damper click from the command line: the club car's front dampers at
/// click 6 of their map (3800 N s/m) go to click 7 (4050 N s/m, the map's
/// next entry); the damping ratios scale by 4050 / 3800 (linear in the
/// coefficient; 1e-12 for the rounding of the divisions) and nothing on
/// the pad moves. `--write` keeps the file's comments and writes the
/// coefficient and the damper's record of its clicks.
#[test]
fn a_damper_click_scales_the_damping_ratios_and_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let out_file = dir.path().join("clicked.toml");
    let out = json_stdout(
        setupbench()
            .args(["adjust", CLUB, "--change", "front_clicks=+1", "--format", "json", "--write"])
            .arg(&out_file),
    );
    let ratio = |eq: &serde_json::Value, key: &str| eq["axles"]["front"][key].as_f64().unwrap();
    for key in ["heave_damping_ratio", "roll_damping_ratio"] {
        let scale = ratio(&out, key) / ratio(&out["before"], key);
        assert!((scale - 4050.0 / 3800.0).abs() < 1e-12, "{key}: {scale}");
    }
    assert_eq!(out["corners"], out["before"]["corners"]);
    let text = std::fs::read_to_string(&out_file).unwrap();
    assert!(text.contains("# On the setup pad"), "comments kept");
    let doc: toml::Value = toml::from_str(&text).unwrap();
    assert_eq!(doc["front"]["suspension"]["corner"]["damper"].as_str(), Some("4050 N s/m"));
    assert_eq!(doc["front"]["dampers"]["corner"]["clicks"]["ls"].as_integer(), Some(7));
    assert_eq!(doc["rear"]["suspension"]["corner"]["damper"].as_str(), Some("5850 N s/m"), "the rear stays");
}

/// Every mode in every format on the three shipped setups: the equilibrium
/// (its loads sum to the total, within the Newton residual of 1e-9 m g per
/// equation), a change (with `before`), the sensitivity table (one row per
/// adjuster, every entry a number) and a target solve; CSV with its rows.
#[test]
fn every_mode_and_format_works_on_the_shipped_setups() {
    for (file, change) in [
        ("setups/club_single_seater.toml", "fl_pushrod=+1turn,front_clicks=+1"),
        ("setups/fsae_2022.toml", "front_perch=+1turn,rear_heave_clicks=+1"),
        ("setups/road_car_hatchback.toml", "rear_bar=3,front_clicks=-1"),
    ] {
        let eq = json_stdout(setupbench().args(["adjust", file, "--format", "json"]));
        let loads: f64 = ["fl", "fr", "rl", "rr"].iter().map(|c| eq["corners"][c]["load"].as_f64().unwrap()).sum();
        let total = eq["total_load"].as_f64().unwrap();
        assert!((loads - total).abs() < 1e-8 * total, "{file}: {loads} against {total}");
        let csv = setupbench().args(["adjust", file, "--format", "csv"]).assert().success();
        assert_eq!(
            String::from_utf8_lossy(&csv.get_output().stdout).lines().count(),
            5,
            "{file}: header and 4 corners"
        );
        setupbench().args(["adjust", file]).assert().success();

        let changed = json_stdout(setupbench().args(["adjust", file, "--change", change, "--format", "json"]));
        assert!(changed["before"]["corners"]["fl"]["load"].is_number(), "{file}");
        setupbench().args(["adjust", file, "--change", change]).assert().success();
        setupbench().args(["adjust", file, "--change", change, "--format", "csv"]).assert().success();

        let s = json_stdout(setupbench().args(["adjust", file, "--sensitivity", "--format", "json"]));
        let rows = s["sensitivity"].as_object().unwrap();
        assert!(rows.len() >= 6, "{file}: {} adjusters", rows.len());
        for (adjuster, row) in rows {
            for (quantity, v) in row.as_object().unwrap() {
                assert!(v.as_f64().is_some_and(f64::is_finite), "{file}: {adjuster} -> {quantity} = {v}");
            }
        }
        setupbench().args(["adjust", file, "--sensitivity"]).assert().success();
        setupbench().args(["adjust", file, "--sensitivity", "--format", "csv"]).assert().success();

        let target = json_stdout(setupbench().args([
            "adjust",
            file,
            "--target",
            "front_ride_height=31mm,cross_weight=50%",
            "--format",
            "json",
        ]));
        assert_eq!(target["misses"].as_array().unwrap().len(), 2, "{file}");
        setupbench().args(["adjust", file, "--target", "front_ride_height=31mm"]).assert().success();
        setupbench().args(["adjust", file, "--target", "front_ride_height=31mm", "--format", "csv"]).assert().success();
    }
}

/// The table shows the measured sheet beside the statics with the
/// difference: on each corner row, weight - measured and ride height -
/// measured agree with the two columns before them (to the 0.01 shown,
/// plus one rounding of each: 0.015).
#[test]
fn the_table_gives_computed_minus_measured() {
    let out = setupbench().args(["adjust", CLUB]).assert().success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    let header = text.lines().next().unwrap();
    assert!(header.contains("- measured [kg]") && header.contains("- measured [mm]"), "{header}");
    for corner in ["fl", "fr", "rl", "rr"] {
        let row: Vec<f64> = text
            .lines()
            .find(|l| l.starts_with(corner))
            .unwrap()
            .split_whitespace()
            .skip(1)
            .take(6)
            .map(|c| c.parse().unwrap())
            .collect();
        assert!((row[0] - row[1] - row[2]).abs() < 0.015, "{corner}: {row:?}");
        assert!((row[3] - row[4] - row[5]).abs() < 0.015, "{corner}: {row:?}");
    }
}

/// A target no car on a pad can have is exit 2 with the allowed range,
/// before any solve: a bare cross weight of 50.5 is a fraction, 5050 %
/// (before, it ran and reported 80 % and a miss with exit 0), as is a front
/// weight of 1.5; a camber of -90 deg and a negative ride height.
#[test]
fn a_target_outside_what_a_car_can_reach_is_refused_with_the_range() {
    for (target, expect) in [
        ("cross_weight=50.5", "cross_weight = 5050 %: must lie between 0 % and 100 %"),
        ("front_weight=1.5", "front_weight = 150 %: must lie between 0 % and 100 %"),
        ("fl_camber=-90deg", "fl_camber = -90 deg: must lie between -20 deg and 20 deg"),
        ("front_ride_height=-5mm", "front_ride_height = -5 mm: must lie between 0 mm and 500 mm"),
        ("front_heave_wheel_rate=0N/mm", "front_heave_wheel_rate = 0 N/mm: must be above 0"),
    ] {
        let out = setupbench().args(["adjust", CLUB, "--target", target]).assert().code(2);
        let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
        assert!(err.contains(expect), "{target}: {err}");
        assert_eq!(out.get_output().stdout, b"", "{target}: refused before any output");
    }
    let out = setupbench().args(["adjust", CLUB, "--target", "cross_weight=50.5"]).assert().code(2);
    let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(err.contains("\"50.5 %\""), "suggests the percent: {err}");
}
