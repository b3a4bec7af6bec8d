//! The streaming CSV writers (`tyre --inputs`, `road`, `simulate
//! --time-series`) print the same bytes as the formatting they replaced:
//! the expected text is built here with the standard library's `{}` and
//! `{:.N}` and the csv crate, one row at a time, from the library's own
//! results.

use std::fmt::Write as _;
use std::path::Path;

use assert_cmd::Command;
use predicates::prelude::*;
use setupbench::dynamics::{ModelKind, RoadRun, time_run};
use setupbench::road::{FrequencyBand, Method, RoadClass, RoadPsd, RoadSpec, Tracks, generate};
use setupbench::setup::load_setup;
use setupbench::tyre::{EvalOptions, TyreInput, TyreModel, axes};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn setupbench() -> Command {
    Command::cargo_bin("setupbench").unwrap()
}

/// Rows spanning several read chunks (16384 rows) and tasks (1024), with a
/// text column that needs quoting, a stale output column (dropped), empty
/// pressures and signed zeros.
fn sample_inputs(rows: usize) -> String {
    let mut text = String::from("label,Fz,kappa,alpha,gamma,Vx,p,Fy\n");
    let mut state: u64 = 3;
    let mut uniform = |lo: f64, hi: f64| {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        lo + (hi - lo) * ((state >> 11) as f64 / (1u64 << 53) as f64)
    };
    for j in 0..rows {
        let label = if j % 7 == 0 { format!("\"run {j}, lap 2\"") } else { format!("r{j}") };
        let p = if j % 5 == 0 { String::new() } else { format!("{}", uniform(180e3, 260e3)) };
        let kappa = if j % 11 == 0 { "-0".to_string() } else { format!("{}", uniform(-0.3, 0.3)) };
        writeln!(
            text,
            "{label},{},{kappa},{},{},{},{p},123",
            uniform(200.0, 7000.0),
            uniform(-0.25, 0.25),
            uniform(-0.1, 0.1),
            uniform(0.5, 40.0)
        )
        .unwrap();
    }
    text
}

fn expected_tyre_csv(model: &TyreModel, text: &str, sae: bool) -> Vec<u8> {
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer
        .write_record([
            "label", "Fz", "kappa", "alpha", "gamma", "Vx", "p", "Fx", "Fy", "Mz", "Mx", "My", "t", "Mzr", "mux",
            "muy", "Kya", "Kxk", "Re", "limited",
        ])
        .unwrap();
    for record in reader.records() {
        let r = record.unwrap();
        let v = |i: usize| r[i].parse::<f64>().unwrap();
        let input = TyreInput {
            fz: v(1),
            kappa: v(2),
            alpha: v(3),
            gamma: v(4),
            vx: v(5),
            pressure: if r[6].is_empty() { None } else { Some(v(6)) },
            phit: 0.0,
        };
        let o = if sae {
            axes::output_to_sae(&model.evaluate(&axes::input_from_sae(&input), &EvalOptions::default()))
        } else {
            model.evaluate(&input, &EvalOptions::default())
        };
        let mut row: Vec<String> = (0..7).map(|i| r[i].to_string()).collect();
        for x in [o.fx, o.fy, o.mz, o.mx, o.my, o.trail, o.mzr, o.mux, o.muy, o.kya, o.kxk, o.re] {
            row.push(format!("{}", x + 0.0));
        }
        row.push(o.limited.names());
        writer.write_record(&row).unwrap();
    }
    writer.into_inner().unwrap()
}

#[test]
fn tyre_inputs_csv_is_byte_identical_to_row_by_row_formatting() {
    let dir = tempfile::tempdir().unwrap();
    let csv_path = dir.path().join("points.csv");
    let text = sample_inputs(40_000);
    std::fs::write(&csv_path, &text).unwrap();
    let tir = root().join("tire_files/MagicFormula61_Parameters.tir");
    let model = TyreModel::from_file(&tir).unwrap();
    for sae in [false, true] {
        let mut cmd = setupbench();
        cmd.args(["tyre", tir.to_str().unwrap(), "--inputs", csv_path.to_str().unwrap(), "--format", "csv"]);
        if sae {
            cmd.arg("--sae");
        }
        let output = cmd.output().unwrap();
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        let expected = expected_tyre_csv(&model, &text, sae);
        assert!(output.stdout == expected, "--sae {sae}: output differs from row-by-row formatting");
    }
}

/// A bad value deep in the file (past the first chunks) names its line.
#[test]
fn tyre_inputs_error_past_the_first_chunk_names_its_line() {
    let dir = tempfile::tempdir().unwrap();
    let csv_path = dir.path().join("points.csv");
    let mut text = sample_inputs(30_000);
    text.push_str("bad,1000,zero,0,0,10,,0\n");
    std::fs::write(&csv_path, &text).unwrap();
    setupbench()
        .args(["tyre", root().join("tire_files/FSAE_Defaults.tir").to_str().unwrap(), "--inputs"])
        .arg(&csv_path)
        .args(["--format", "csv"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains(":30002: column kappa"));
}

#[test]
fn road_csv_is_byte_identical_to_fixed_decimal_formatting() {
    for tracks in [1u8, 2] {
        let output = setupbench()
            .args(["road", "--class", "C", "--length", "600m", "--dx", "1cm", "--seed", "4", "--format", "csv"])
            .args(["--tracks", &tracks.to_string()])
            .output()
            .unwrap();
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        let spec = RoadSpec {
            psd: RoadPsd::iso_class(RoadClass::C),
            band: FrequencyBand::ISO,
            length: 600.0,
            dx: 0.01,
            seed: 4,
            tracks: if tracks == 2 { Tracks::Two { track_width: 1.2 } } else { Tracks::Single },
        };
        let p = generate(&spec, Method::Ifft).unwrap();
        let mut expected = String::from(if tracks == 2 { "x,z_left,z_right\n" } else { "x,z\n" });
        for j in 0..p.len() {
            write!(expected, "{:.6},{:.9}", p.x[j], p.z_left[j]).unwrap();
            if let Some(right) = &p.z_right {
                write!(expected, ",{:.9}", right[j]).unwrap();
            }
            expected.push('\n');
        }
        assert!(output.stdout == expected.as_bytes(), "{tracks} track(s): output differs");
    }
}

/// The time series is streamed from the run's thread in blocks of 4096
/// steps: over several blocks (2 km at 5 cm, 7200 steps) and through
/// lift-off and bump-stop contact (the club car on class H at 100 km/h),
/// it is the whole-run history of `time_run`, formatted row by row.
#[test]
fn time_series_is_byte_identical_to_row_by_row_formatting() {
    for (setup_file, class, speed_kmh, length) in [
        ("setups/fsae_2022.toml", RoadClass::C, 60.0, 2000.0),
        ("setups/club_single_seater.toml", RoadClass::H, 100.0, 300.0),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("ts.csv");
        let setup_path = root().join(setup_file);
        setupbench()
            .args(["simulate", setup_path.to_str().unwrap(), "--road-class", class.letter().to_string().as_str()])
            .args(["--speed", &format!("{speed_kmh}km/h"), "--length", &format!("{length}m"), "--time-series"])
            .arg(&out)
            .assert()
            .success();
        let setup = load_setup(&setup_path).unwrap();
        let run = RoadRun {
            psd: RoadPsd::iso_class(class),
            band: FrequencyBand::ISO,
            speed: speed_kmh / 3.6,
            length,
            dx: 0.05,
            seed: 1,
        };
        let (model, h, _) =
            time_run(&setupbench::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true, &run).unwrap();
        let mut expected = String::from("t,body_accel,pitch_accel,roll_accel");
        for c in &model.corners {
            write!(expected, ",travel_{0},tyre_load_{0}", c.name).unwrap();
        }
        expected.push('\n');
        for k in 0..h.time.len() {
            write!(expected, "{},{},{},{}", h.time[k], h.body_accel[k], h.pitch_accel[k], h.roll_accel[k]).unwrap();
            for i in 0..model.corners.len() {
                write!(expected, ",{},{}", h.travel[i][k], h.tyre_load[i][k]).unwrap();
            }
            expected.push('\n');
        }
        let got = std::fs::read_to_string(&out).unwrap();
        assert!(h.time.len() > 4096 || class == RoadClass::H, "{setup_file}: {} steps, one block", h.time.len());
        assert!(got == expected, "{setup_file}: time series differs from row-by-row formatting");
    }
}
