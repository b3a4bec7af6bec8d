//! The scripting contract of `ymd` and `loads`, run on the real binary:
//! CSV columns and JSON keys of `docs/cli-handling.md`, every shipped
//! setup, and bad input (exit 2 naming the file, line and field).

use std::fs;

use assert_cmd::Command;
use serde_json::Value;
use setupbench::units::STANDARD_GRAVITY;

fn bin() -> Command {
    Command::cargo_bin("setupbench").unwrap()
}

fn stdout(args: &[&str]) -> Vec<u8> {
    bin().args(args).assert().success().get_output().stdout.clone()
}

fn json(args: &[&str]) -> Value {
    serde_json::from_slice(&stdout(args)).unwrap()
}

#[test]
fn ymd_csv_has_the_documented_columns_and_one_row_per_point() {
    let out = String::from_utf8(stdout(&["ymd", "setups/club_single_seater.toml", "--format", "csv"])).unwrap();
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("beta,delta,ay,n,converged"));
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 17 * 25, "default grid -8:8:1 x -12:12:1 deg");
    for r in &rows {
        assert_eq!(r.len(), 5);
        for cell in &r[..4] {
            assert!(cell.parse::<f64>().is_ok(), "{r:?}");
        }
        assert!(r[4] == "true" || r[4] == "false");
    }
    // Radians: the first point is beta = -8 deg, delta = -12 deg.
    let beta: f64 = rows[0][0].parse().unwrap();
    assert!((beta + 8f64.to_radians()).abs() < 1e-12);
}

#[test]
fn ymd_json_has_points_and_summary_keys_for_every_shipped_setup() {
    for file in ["setups/fsae_2022.toml", "setups/club_single_seater.toml", "setups/road_car_hatchback.toml"] {
        let v = json(&["ymd", file, "--beta-deg", "-4:4:2", "--delta-deg", "-6:6:3", "--format", "json"]);
        let points = v["points"].as_array().unwrap();
        assert_eq!(points.len(), 25, "{file}");
        for key in ["beta", "delta", "ay", "n"] {
            assert!(points[0][key].is_number(), "{file}: {key}");
        }
        assert!(points[0]["converged"].is_boolean());
        for key in ["max_ay", "balance_at_max_ay", "trim_ay", "converged_fraction"] {
            assert!(v[key].is_number(), "{file}: {key} = {}", v[key]);
        }
        for key in ["stability", "control"] {
            assert!(v[key]["origin"].is_number(), "{file}: {key}");
        }
        let fraction = v["converged_fraction"].as_f64().unwrap();
        let counted = points.iter().filter(|p| p["converged"] == true).count() as f64 / 25.0;
        assert_eq!(fraction, counted);
    }
}

/// `--linear-tyres` replaces each tyre by its slope at zero slip and the
/// static load, so the control derivative at the origin (where the MF
/// tyres sit near zero slip) stays within 10 % of the MF diagram's: the
/// rest is camber and toe, which the linear tyre ignores.
#[test]
fn linear_tyres_and_constant_radius_run() {
    let args = ["ymd", "setups/road_car_hatchback.toml", "--beta-deg", "-2:2:1", "--delta-deg", "-2:2:1"];
    let mf = json(&[&args[..], &["--format", "json"]].concat());
    let lin = json(&[&args[..], &["--format", "json", "--linear-tyres"]].concat());
    let (a, b) = (mf["control"]["origin"].as_f64().unwrap(), lin["control"]["origin"].as_f64().unwrap());
    assert!(a > 0.0 && (a - b).abs() < 0.1 * b, "{a} {b}");
    let r =
        json(&["ymd", "setups/road_car_hatchback.toml", "--radius", "30m", "--delta-deg", "0:6:2", "--format", "json"]);
    assert_eq!(r["mode"], "constant_radius");
    assert_eq!(r["radius"], 30.0);
}

#[test]
fn ymd_compare_reports_both_and_the_difference() {
    let v = json(&[
        "ymd",
        "setups/club_single_seater.toml",
        "--compare",
        "setups/road_car_hatchback.toml",
        "--beta-deg",
        "-2:2:2",
        "--delta-deg",
        "-4:4:4",
        "--format",
        "json",
    ]);
    let d = v["difference"]["max_ay_change"].as_f64().unwrap();
    let expected = v["compare"]["max_ay"].as_f64().unwrap() - v["base"]["max_ay"].as_f64().unwrap();
    assert_eq!(d, expected);
    let table = String::from_utf8(stdout(&[
        "ymd",
        "setups/club_single_seater.toml",
        "--compare",
        "setups/road_car_hatchback.toml",
        "--beta-deg",
        "0",
        "--delta-deg",
        "0:4:2",
    ]))
    .unwrap();
    assert!(table.contains("max a_y [g]") && table.contains("Road car"), "{table}");
}

/// Wheel loads sum to the weight (Table 3.1: 208 kg, no aero) and the
/// lateral transfers' moments to m a_y h = 208 x 1.2 g x 0.28 m.
#[test]
fn loads_json_sums_to_the_weight() {
    let v = json(&["loads", "setups/fsae_2022.toml", "--ay", "1.2g", "--ax", "-0.5g", "--format", "json"]);
    let total: f64 = v["wheel_loads"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).sum();
    let weight = 208.0 * STANDARD_GRAVITY;
    // Relative 1e-12: four additions of SI numbers printed with full precision.
    assert!((total - weight).abs() < 1e-12 * weight, "{total}");
    assert_eq!(v["total_load"].as_f64().unwrap(), total);
    let t: Vec<f64> = v["lateral_transfer"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    let moment = t[0] * 1.22 + t[1] * 1.18;
    let expected = 208.0 * 1.2 * STANDARD_GRAVITY * 0.28;
    assert!((moment - expected).abs() < 1e-9 * expected, "{moment}");
    for key in ["roll", "pitch", "longitudinal_transfer", "downforce_front"] {
        assert!(v[key].is_number(), "{key}");
    }
    for key in ["unsprung", "geometric", "elastic", "total"] {
        assert!(v["front_lateral"][key].is_number(), "{key}");
    }
    assert!(v["wheels"]["front_right"].as_f64().unwrap() > v["wheels"]["front_left"].as_f64().unwrap());
    let out =
        bin().args(["loads", "setups/club_single_seater.toml", "--ay", "1g", "--speed", "40m/s"]).assert().success();
    let table = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    assert!(table.contains("anti front [%]") && table.contains("downforce front [N]"), "{table}");
}

fn bad_setup(edit: (&str, &str)) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let text = fs::read_to_string("setups/fsae_2022.toml").unwrap();
    let edited = text.replacen(edit.0, edit.1, 1);
    assert_ne!(edited, text, "edit {edit:?} did not apply");
    fs::write(dir.path().join("car.toml"), edited).unwrap();
    dir
}

fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

#[test]
fn missing_tyre_file_is_bad_input_at_its_line() {
    let dir = bad_setup(("../tire_files/FSAE_Defaults.tir", "no_such.tir"));
    let file = dir.path().join("car.toml");
    let out = bin().arg("ymd").arg(&file).assert().code(2).get_output().stderr.clone();
    let err = String::from_utf8(out).unwrap();
    let line = line_of(&fs::read_to_string(&file).unwrap(), "no_such.tir");
    assert!(err.contains(&format!("car.toml:{line}: front.tyre_file")), "{err}");
}

#[test]
fn bad_handling_values_are_named_with_their_line() {
    let dir = bad_setup(("static_camber = \"-1.5 deg\"", "static_camber = \"-25 deg\""));
    let file = dir.path().join("car.toml");
    let err = String::from_utf8(
        bin().arg("loads").arg(&file).args(["--ay", "1g"]).assert().code(2).get_output().stderr.clone(),
    )
    .unwrap();
    let line = line_of(&fs::read_to_string(&file).unwrap(), "-25 deg");
    assert!(err.contains(&format!(":{line}: front.alignment.static_camber")) && err.contains("-10 deg"), "{err}");

    let dir = bad_setup(("ratio = 4.5", "ratio = \"4.5 mm\""));
    let err = String::from_utf8(
        bin().arg("check").arg(dir.path().join("car.toml")).assert().code(2).get_output().stderr.clone(),
    )
    .unwrap();
    assert!(err.contains("steering.ratio"), "{err}");
}

#[test]
fn ymd_without_tyre_files_and_bad_flags_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let text = fs::read_to_string("setups/fsae_2022.toml").unwrap();
    fs::write(dir.path().join("car.toml"), text.replace("tyre_file = \"../tire_files/FSAE_Defaults.tir\"\n", ""))
        .unwrap();
    let err = String::from_utf8(
        bin().arg("ymd").arg(dir.path().join("car.toml")).assert().code(2).get_output().stderr.clone(),
    )
    .unwrap();
    assert!(err.contains("front.tyre_file") && err.contains("needs a tyre"), "{err}");
    bin().args(["ymd", "setups/fsae_2022.toml", "--speed", "15 kg"]).assert().code(2);
    bin().args(["ymd", "setups/fsae_2022.toml", "--speed", "-3"]).assert().code(2);
    bin().args(["ymd", "setups/fsae_2022.toml", "--beta-deg", "8:-8:1"]).assert().code(2);
    bin().args(["ymd", "setups/fsae_2022.toml", "--delta-deg", "-80:80:10"]).assert().code(2);
    bin().args(["ymd", "setups/fsae_2022.toml", "--speed", "10", "--radius", "10"]).assert().code(2);
    bin().args(["loads", "setups/fsae_2022.toml", "--ay", "1.5 N"]).assert().code(2);
}

/// The yaw-moment derivatives are in one unit, N m/deg, in the `ymd`
/// table and on the printed sheet (JSON and sheet CSV stay SI, N m/rad):
/// the same SI value from `ymd --format json`, converted by pi / 180, within
/// each table's printed rounding (0.05 N m/deg at 1 decimal, 0.005 at 2).
#[test]
fn yaw_moment_derivatives_are_n_m_per_deg_in_every_table() {
    let file = "setups/club_single_seater.toml";
    let si = json(&["ymd", file, "--format", "json"])["stability"]["origin"].as_f64().unwrap();
    let per_deg = si * std::f64::consts::PI / 180.0;
    let table = String::from_utf8(stdout(&["ymd", file])).unwrap();
    let line = table.lines().find(|l| l.starts_with("stability at origin [N m/deg]")).expect("ymd table row");
    let printed: f64 = line.split_whitespace().last().unwrap().parse().unwrap();
    assert!((printed - per_deg).abs() <= 0.05 + 1e-9, "ymd table {printed} vs {per_deg}");
    let md = String::from_utf8(stdout(&["sheet", file, "--format", "md"])).unwrap();
    let row = md.lines().find(|l| l.contains("stability dN/dbeta at origin")).expect("sheet row");
    assert!(row.contains("[N m/deg]"), "{row}");
    let cell: f64 = row.trim_end_matches('|').rsplit('|').next().unwrap().trim().parse().unwrap();
    assert!((cell - per_deg).abs() <= 0.005 * per_deg.abs().max(1.0), "sheet {cell} vs {per_deg}");
}
