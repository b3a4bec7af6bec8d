//! No command prints NaN or an infinite number: an input that would make
//! one is refused at the input with its bound (exit 2, naming the file,
//! line or flag, the value and what is allowed). Each case printed NaN,
//! `inf` or a 300-digit number with exit 0 before its bound existed.

use std::fs;
use std::path::Path;

use crate::binary::setupbench;

/// The run's stderr, after checking it exited 2 and printed nothing on stdout.
fn refused(args: &[&str]) -> String {
    let out = setupbench().args(args).timeout(std::time::Duration::from_secs(60)).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?}: {}", String::from_utf8_lossy(&out.stdout));
    stderr
}

/// `setups/fsae_2022.toml` with one edit, written beside a copy of
/// `tire_files/` so its relative tyre file still resolves.
fn edited_setup(dir: &Path, from: &str, to: &str) -> String {
    let text = fs::read_to_string("setups/fsae_2022.toml").unwrap();
    let edited = text.replacen(from, to, 1);
    assert_ne!(edited, text, "{from} not found");
    fs::create_dir_all(dir.join("setups")).unwrap();
    fs::create_dir_all(dir.join("tire_files")).unwrap();
    fs::copy("tire_files/FSAE_Defaults.tir", dir.join("tire_files/FSAE_Defaults.tir")).unwrap();
    let path = dir.join("setups/edited.toml");
    fs::write(&path, edited).unwrap();
    path.to_str().unwrap().to_string()
}

/// A 1e300 N/mm heave spring printed a 300-digit wheel rate; a rocker
/// pivot at 1e23 mm made the hardpoints' motion ratios NaN (blanks in
/// `ride`, nulls in `ymd --format json`). Both are past a thousand times
/// the plausible range for a car, so every command refuses them.
#[test]
fn a_setup_value_past_anything_a_vehicle_has_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        ("heave_spring = \"20 N/mm\"", "heave_spring = \"1e300 N/mm\"", ":70: front.suspension.decoupled.heave_spring"),
        (
            "rocker_pivot = [\"0.0000000000000 mm\", \"229.7270796892336 mm\"",
            "rocker_pivot = [\"0.0000000000000 mm\", \"1e23 mm\"",
            ":125: front.hardpoints.rocker_pivot[1]",
        ),
    ];
    for (i, (from, to, located)) in cases.into_iter().enumerate() {
        let setup = edited_setup(&dir.path().join(i.to_string()), from, to);
        for command in ["check", "ride", "sheet", "ymd"] {
            let e = refused(&[command, &setup]);
            assert!(e.contains(located) && e.contains("outside what any vehicle has"), "{command}: {e}");
        }
    }
}

/// LFZO = 0 divided every load term by zero: `tyre` printed NaN forces.
#[test]
fn a_zero_nominal_load_scale_in_a_tir_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let text = fs::read_to_string("tire_files/FSAE_Defaults.tir").unwrap();
    let line = text.lines().position(|l| l.starts_with("LFZO")).expect("LFZO in the shipped file") + 1;
    let edited: String =
        text.lines().map(|l| if l.starts_with("LFZO") { "LFZO = 0\n".to_string() } else { format!("{l}\n") }).collect();
    let tir = dir.path().join("lfzo.tir");
    fs::write(&tir, edited).unwrap();
    let e = refused(&["tyre", tir.to_str().unwrap(), "--fz", "1kN", "--alpha-deg", "2"]);
    assert!(e.contains(&format!("lfzo.tir:{line}")) && e.contains("LFZO") && e.contains("positive"), "{e}");
}

/// One road elevation of 1e300 m gave infinite RMS accelerations.
#[test]
fn a_road_elevation_above_any_road_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let mut csv = String::from("x,z\n");
    for i in 0..2000 {
        let z = if i == 9 { "1e300".to_string() } else { format!("{}", 0.001 * (i as f64 * 0.3).sin()) };
        csv.push_str(&format!("{},{z}\n", i as f64 * 0.1));
    }
    let road = dir.path().join("road.csv");
    fs::write(&road, csv).unwrap();
    let e = refused(&["simulate", "setups/fsae_2022.toml", "--road-csv", road.to_str().unwrap()]);
    assert!(e.contains("road.csv:11") && e.contains("1e300") && e.contains("at most 10000 m"), "{e}");
}

/// A waviness of 1e12 overflowed (n / n0)^-w: `road` printed a NaN RMS.
#[test]
fn a_waviness_past_five_is_refused() {
    let e = refused(&["road", "--class", "C", "--w", "1e12", "--length", "100m", "--dx", "0.1m"]);
    assert!(e.contains("w = 1000000000000") && e.contains("at most 5"), "{e}");
    let ok =
        setupbench().args(["road", "--class", "C", "--w", "5", "--length", "100m", "--dx", "0.1m"]).output().unwrap();
    assert!(ok.status.success() && !String::from_utf8_lossy(&ok.stdout).contains("NaN"));
}

/// `ymd --speed 1e-300m/s` printed a diagram of blanks with exit 0.
#[test]
fn a_ymd_speed_below_walking_pace_is_refused() {
    for (flag, value, allowed) in [
        ("--speed", "1e-300m/s", "1 m/s to 150 m/s"),
        ("--speed", "1000km/h", "1 m/s to 150 m/s"),
        ("--radius", "0.5m", "1 m to 100000 m"),
    ] {
        let e = refused(&["ymd", "setups/fsae_2022.toml", flag, value]);
        assert!(e.contains(allowed), "{flag} {value}: {e}");
    }
}

/// Found by the fuzz harness (`fuzz.rs`, seed 17): an `--inputs` row with
/// Vx = 1.67e301 m/s, and the flags `--kappa 1e300`, `--gamma-deg 1e300`,
/// `--vx 1e300m/s`, printed NaN forces (the output guard stopped them with
/// exit 1). Each input now has its physical range (`tyre::INPUT_RANGES`):
/// exit 2 naming the file's line or the input, the value and the range.
#[test]
fn tyre_inputs_outside_their_physical_range_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("inputs.csv");
    fs::write(&csv, "Fz,kappa,alpha,gamma,Vx,p\n2300,0.01,0.02,0.01,16.7,85000\n2300,0.01,0.02,0.01,1.67e301,85000\n")
        .unwrap();
    let e = refused(&["tyre", "tire_files/FSAE_Defaults.tir", "--inputs", csv.to_str().unwrap()]);
    assert!(e.contains("inputs.csv:3") && e.contains("Vx = 1.67e301") && e.contains("at most 150 m/s"), "{e}");
    for (flag, value, allowed) in [
        ("--kappa", "1e300", "slip ratio from -10 to 10"),
        ("--gamma-deg", "1e300", "at most 90 deg"),
        ("--alpha-deg", "91", "at most 90 deg"),
        ("--vx", "1e300m/s", "at most 150 m/s"),
        ("--pressure", "1e300Pa", "at most 5e6 Pa"),
    ] {
        let e = refused(&["tyre", "tire_files/FSAE_Defaults.tir", "--fz", "1kN", flag, value, "--no-limits"]);
        assert!(e.contains(allowed), "{flag} {value}: {e}");
    }
    // The ends of the ranges are evaluated, to finite numbers.
    let out = setupbench()
        .args([
            "tyre",
            "tire_files/FSAE_Defaults.tir",
            "--fz",
            "1kN",
            "--kappa",
            "10",
            "--alpha-deg",
            "90",
            "--vx",
            "150m/s",
        ])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}

/// Found by the full-size fuzz run (seed 17, cases 218, 993 and 1401): a
/// road speed of 6e301 km/h (`simulate`) or 1e302 km/h (`vbi`) gave NaN
/// accelerations, and `LMUY = 0` in a .tir NaN in `ymd`; the output guard
/// stopped them with exit 1. Every road speed now has one bound,
/// `road::MAX_SPEED` (540 km/h), and the friction scales must be positive.
#[test]
fn a_speed_past_any_vehicle_and_a_frictionless_tyre_are_refused() {
    let e = refused(&["simulate", "setups/fsae_2022.toml", "--length", "100m", "--speed", "6e301km/h"]);
    assert!(e.contains("--speed") && e.contains("at most 540 km/h"), "{e}");
    let e = refused(&["vbi", "setups/vbi_table_2_3.toml", "--elements", "10", "--speed", "1e302km/h"]);
    assert!(e.contains("run.speed = 2.777777778e301") && e.contains("at most 150 m/s"), "{e}");
    let dir = tempfile::tempdir().unwrap();
    let text = fs::read_to_string("tire_files/FSAE_Defaults.tir").unwrap();
    let edited: String = text
        .lines()
        .map(|l| if l.starts_with("LMUY ") { "LMUY = 0\n".to_string() } else { format!("{l}\n") })
        .collect();
    assert_ne!(edited, text);
    let tir = dir.path().join("lmuy.tir");
    fs::write(&tir, edited).unwrap();
    let e = refused(&["tyre", tir.to_str().unwrap(), "--fz", "1kN", "--alpha-deg", "2"]);
    assert!(e.contains("LMUY") && e.contains("positive factor"), "{e}");
}
