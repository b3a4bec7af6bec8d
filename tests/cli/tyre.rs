//! `setupbench tyre` through the real binary.

use std::path::Path;

use assert_cmd::Command;
use predicates::prelude::*;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn setupbench() -> Command {
    Command::cargo_bin("setupbench").unwrap()
}

/// Run `--inputs` on a reference CSV (with the mode's flags) and compare each
/// appended column in `compared` with the reference's own column of that
/// name. Tolerance: 1e-6 of the column's largest magnitude within the case
/// (the issue's acceptance criterion); the CSV output carries full f64
/// precision so printing adds nothing.
fn inputs_reproduce_reference(tir: &str, reference: &str, flags: &[&str], compared: &[&str]) {
    let reference_path = root().join("tests/data").join(reference);
    let output = setupbench()
        .args(["tyre", root().join("tire_files").join(tir).to_str().unwrap(), "--inputs"])
        .arg(&reference_path)
        .args(["--format", "csv"])
        .args(flags)
        .output()
        .unwrap();
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let mut got = csv::Reader::from_reader(output.stdout.as_slice());
    let got_header = got.headers().unwrap().clone();
    let expected_header = [
        "case", "Fz", "kappa", "alpha", "gamma", "phit", "Vx", "p", "Fx", "Fy", "Mz", "Mx", "My", "t", "Mzr", "mux",
        "muy", "Kya", "Kxk", "Re", "limited",
    ];
    assert_eq!(got_header.iter().collect::<Vec<_>>(), expected_header);
    let mut want = csv::Reader::from_path(&reference_path).unwrap();
    let want_header = want.headers().unwrap().clone();
    let got_rows: Vec<csv::StringRecord> = got.records().map(Result::unwrap).collect();
    let want_rows: Vec<csv::StringRecord> = want.records().map(Result::unwrap).collect();
    assert_eq!(got_rows.len(), want_rows.len());
    let wcol = |name: &str| want_header.iter().position(|h| h == name).unwrap();
    let mut scale = std::collections::HashMap::new();
    for r in &want_rows {
        for name in compared {
            let s = scale.entry((r[0].to_string(), *name)).or_insert(0.0_f64);
            *s = s.max(r[wcol(name)].parse::<f64>().unwrap().abs());
        }
    }
    for (g, w) in got_rows.iter().zip(&want_rows) {
        for (i, name) in expected_header.iter().enumerate() {
            if i < 8 {
                assert_eq!(&g[i], &w[wcol(name)], "input column {name} echoed unchanged");
                continue;
            }
            if !compared.contains(name) {
                continue;
            }
            let (gv, wv): (f64, f64) = (g[i].parse().unwrap(), w[wcol(name)].parse().unwrap());
            let allowed = 1e-6 * scale[&(w[0].to_string(), *name)];
            assert!((gv - wv).abs() <= allowed, "{name}: got {gv}, reference {wv} (case {})", &w[0]);
        }
    }
}

const ALL_OUTPUTS: [&str; 12] = ["Fx", "Fy", "Mz", "Mx", "My", "t", "Mzr", "mux", "muy", "Kya", "Kxk", "Re"];

#[test]
fn inputs_csv_reproduces_mfeval_fsae() {
    inputs_reproduce_reference("FSAE_Defaults.tir", "reference_FSAE_Defaults_mode111.csv", &[], &ALL_OUTPUTS);
}

#[test]
fn inputs_csv_reproduces_mfeval_mf52() {
    let reference = "reference_MagicFormula52_Parameters_mode111.csv";
    inputs_reproduce_reference("MagicFormula52_Parameters.tir", reference, &[], &ALL_OUTPUTS);
}

#[test]
fn inputs_csv_reproduces_mfeval_mode_121_with_alpha_star() {
    let reference = "reference_MagicFormula61_Parameters_mode121.csv";
    inputs_reproduce_reference("MagicFormula61_Parameters.tir", reference, &["--alpha-star"], &ALL_OUTPUTS);
}

/// Mode 112: the `phit` column is read with --turn-slip; Fx and Fy are the
/// reference (not Mz, t, Mzr: `tests/data/README.md`).
#[test]
fn inputs_csv_reproduces_mfeval_mode_112_turn_slip_fx_fy() {
    let reference = "reference_MagicFormula61_Parameters_mode112_turnslip.csv";
    let compared = ["Fx", "Fy", "Mx", "My", "t", "mux", "muy", "Kya", "Kxk", "Re"];
    inputs_reproduce_reference("MagicFormula61_Parameters.tir", reference, &["--turn-slip"], &compared);
}

/// A load past FZMAX (2000 N in FSAE_Defaults) is evaluated at FZMAX, as
/// mfeval does, and said so: a warning with the count and the `limited` column.
#[test]
fn loads_past_fzmax_are_flagged_and_warned() {
    let file = root().join("tire_files/FSAE_Defaults.tir");
    let run = |fz: &str| {
        let out = setupbench()
            .args(["tyre", file.to_str().unwrap(), "--fz", fz, "--alpha-deg", "3", "--format", "json"])
            .output()
            .unwrap();
        assert!(out.status.success());
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        (v["points"][0].clone(), String::from_utf8(out.stderr).unwrap())
    };
    let (over, warning) = run("5000N");
    let (at, quiet) = run("2000N");
    assert_eq!(over["fz"], 5000.0);
    assert_eq!(over["fy"], at["fy"]);
    assert_eq!(over["limited"], serde_json::json!(["Fz"]));
    assert_eq!(at["limited"], serde_json::json!([]));
    assert!(warning.contains("1 point(s) had inputs outside the file's ranges"), "{warning}");
    assert!(!quiet.contains("outside the file's ranges"), "{quiet}");
    let csv = setupbench()
        .args(["tyre", file.to_str().unwrap(), "--fz", "1000:5000:2000N", "--format", "csv"])
        .output()
        .unwrap();
    let text = String::from_utf8(csv.stdout).unwrap();
    let mut lines = text.lines();
    assert!(lines.next().unwrap().ends_with(",omega,limited"));
    let flags: Vec<&str> = lines.map(|l| l.rsplit(',').next().unwrap()).collect();
    assert_eq!(flags, ["", "Fz", "Fz"]);
    assert!(String::from_utf8(csv.stderr).unwrap().contains("2 point(s)"));
}

/// The Sedan PAC2002 file lacks its combined-slip and rolling-resistance
/// coefficients: `--info` lists each with mfeval's value, in the table and
/// in JSON, and the warning count is no longer 0.
#[test]
fn info_lists_the_defaulted_coefficients() {
    let file = root().join("tire_files/Sedan_Pac02Tire.tir");
    let out = setupbench().args(["tyre", file.to_str().unwrap(), "--info"]).output().unwrap();
    let table = String::from_utf8(out.stdout).unwrap();
    assert!(table.contains("default RBX1") && table.contains("default QSY1"), "{table}");
    let out = setupbench().args(["tyre", file.to_str().unwrap(), "--info", "--format", "json"]).output().unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let defaulted = v["defaulted"].as_array().unwrap();
    let value = |key: &str| defaulted.iter().find(|d| d["key"] == key).map(|d| d["value"].as_f64().unwrap());
    assert_eq!((value("RBX1"), value("RBX2"), value("RCX1")), (Some(20.0), Some(15.0), Some(1.0)));
    assert_eq!(
        (value("RBY1"), value("RBY2"), value("RCY1"), value("QSY1")),
        (Some(10.0), Some(10.0), Some(1.0), Some(0.01))
    );
    assert_eq!(v["warnings"].as_array().unwrap().len(), 1);
    let sweep = setupbench().args(["tyre", file.to_str().unwrap(), "--fz", "4000N"]).output().unwrap();
    let stderr = String::from_utf8(sweep.stderr).unwrap();
    assert_eq!(stderr.matches("mfeval's defaults used").count(), 1, "{stderr}");
}

#[test]
fn phit_needs_turn_slip() {
    let file = root().join("tire_files/MagicFormula61_Parameters.tir");
    setupbench()
        .args(["tyre", file.to_str().unwrap(), "--phit", "0.1"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--turn-slip"));
    setupbench()
        .args(["tyre", file.to_str().unwrap(), "--turn-slip", "--phit", "-0.1:0.1:0.1", "--alpha-deg", "4"])
        .assert()
        .success();
}

#[test]
fn info_names_version_load_and_limits() {
    setupbench()
        .args(["tyre", root().join("tire_files/FSAE_Defaults.tir").to_str().unwrap(), "--info"])
        .assert()
        .success()
        .stdout(predicate::str::contains("MF6.1"))
        .stdout(predicate::str::contains("1000.0"))
        .stdout(predicate::str::contains("0 .. 2000"));
}

#[test]
fn info_json_is_si() {
    let out = setupbench()
        .args(["tyre", root().join("tire_files/Sedan_Pac02Tire.tir").to_str().unwrap(), "--info", "--format", "json"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["model_version"], "MF5.2");
    assert_eq!(v["unloaded_radius"], 0.344);
    assert_eq!(v["nominal_load"], 4850.0);
    assert_eq!(v["limits"]["fz"][1], 10125.0);
    assert!(v["limits"]["pressure"][0].is_null(), "an MF 5.2 file has no pressure range");
}

#[test]
fn sweep_json_has_one_point_per_value_and_odd_symmetry_without_shifts() {
    // FSAE_Defaults has no lateral shifts (PHY*, PVY* = 0): Fy(-alpha) = -Fy(alpha) exactly.
    let out = setupbench()
        .args(["tyre", root().join("tire_files/FSAE_Defaults.tir").to_str().unwrap()])
        .args(["--fz", "1000N", "--alpha-deg", "-12:12:0.5", "--pressure", "85kPa", "--format", "json"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 49);
    let fy = |i: usize| points[i]["fy"].as_f64().unwrap();
    for i in 0..49 {
        assert!((fy(i) + fy(48 - i)).abs() < 1e-9 * fy(0).abs(), "row {i}");
    }
    assert_eq!(points[0]["p"], 85000.0);
}

#[test]
fn sae_flag_flips_alpha_and_lateral_outputs() {
    let run = |sae: bool| {
        let mut cmd = setupbench();
        cmd.args(["tyre", root().join("tire_files/MagicFormula61_Parameters.tir").to_str().unwrap()]).args([
            "--fz",
            "4000N",
            "--alpha-deg",
            "3",
            "--format",
            "json",
        ]);
        if sae {
            cmd.arg("--sae");
        }
        let v: serde_json::Value = serde_json::from_slice(&cmd.output().unwrap().stdout).unwrap();
        v["points"][0].clone()
    };
    let iso = run(false);
    let sae = run(true);
    let iso_neg = {
        let v: serde_json::Value = serde_json::from_slice(
            &setupbench()
                .args(["tyre", root().join("tire_files/MagicFormula61_Parameters.tir").to_str().unwrap()])
                .args(["--fz", "4000N", "--alpha-deg", "-3", "--format", "json"])
                .output()
                .unwrap()
                .stdout,
        )
        .unwrap();
        v["points"][0].clone()
    };
    // SAE alpha = +3 deg is ISO alpha = -3 deg; Fy, Mz, My change sign, Fx and Mx do not.
    assert_eq!(sae["fy"].as_f64().unwrap(), -iso_neg["fy"].as_f64().unwrap());
    assert_eq!(sae["mz"].as_f64().unwrap(), -iso_neg["mz"].as_f64().unwrap());
    assert_eq!(sae["my"].as_f64().unwrap(), -iso_neg["my"].as_f64().unwrap());
    assert_eq!(sae["fx"], iso_neg["fx"]);
    assert_eq!(sae["mx"], iso_neg["mx"]);
    assert_ne!(sae["fy"], iso["fy"]);
}

#[test]
fn bad_inputs_exit_2_with_a_message() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.tir");
    std::fs::write(&bad, "[MODEL]\nFITTYP = 61\nLONGVL = 1x\n").unwrap();
    setupbench()
        .args(["tyre", bad.to_str().unwrap(), "--info"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("bad.tir:3: LONGVL"));
    let csv = dir.path().join("points.csv");
    std::fs::write(&csv, "Fz,kappa,alpha,gamma,Vx\n1000,0,0,0,10\n").unwrap();
    setupbench()
        .args(["tyre", root().join("tire_files/FSAE_Defaults.tir").to_str().unwrap(), "--inputs"])
        .arg(&csv)
        .assert()
        .code(2)
        .stderr(predicate::str::contains("missing column p"));
    std::fs::write(&csv, "Fz,kappa,alpha,gamma,Vx,p\n1000,zero,0,0,10,85000\n").unwrap();
    setupbench()
        .args(["tyre", root().join("tire_files/FSAE_Defaults.tir").to_str().unwrap(), "--inputs"])
        .arg(&csv)
        .assert()
        .code(2)
        .stderr(predicate::str::contains(":2: column kappa"));
    setupbench()
        .args(["tyre", root().join("tire_files/FSAE_Defaults.tir").to_str().unwrap(), "--fz", "1000N", "--vx", "3 N"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--vx"));
}

/// A header that names an input twice, in any case, is refused in every
/// output format (which of the two columns is the load would be a guess),
/// and a semicolon-separated export is named as such.
#[test]
fn inputs_named_twice_or_split_by_semicolons_exit_2_naming_them() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("points.csv");
    let tir = root().join("tire_files/FSAE_Defaults.tir");
    for (text, message) in [
        (
            "Fz,kappa,alpha,gamma,Vx,p,fz\n1000,0,0,0,10,,2000\n",
            "points.csv: column `Fz` is named twice (columns 1 and 7); name each column once",
        ),
        (
            "Fz,kappa,alpha,gamma,Vx,p,phit,PHIT\n1000,0,0,0,10,,0,0.1\n",
            "column `phit` is named twice (columns 7 and 8)",
        ),
        ("Fz;kappa;alpha;gamma;Vx;p\n1000;0;0;0;10;\n", "the header looks separated by `;`"),
    ] {
        std::fs::write(&csv, text).unwrap();
        for format in ["csv", "json", "table"] {
            setupbench()
                .args(["tyre", tir.to_str().unwrap(), "--format", format, "--inputs"])
                .arg(&csv)
                .assert()
                .code(2)
                .stdout(predicate::str::is_empty())
                .stderr(predicate::str::contains(message));
        }
    }
}

/// A shipped file saved by a Windows editor (byte-order mark, CRLF, a
/// Latin-1 degree sign in a comment) gives the same numbers as the file
/// itself; the encoding is named in one warning, not refused. A UTF-16
/// save is refused, saying so.
#[test]
fn a_tir_file_with_a_byte_order_mark_crlf_and_latin1_comment_reads_as_the_original() {
    let dir = tempfile::tempdir().unwrap();
    let original = root().join("tire_files/MagicFormula61_Parameters.tir");
    let text = std::fs::read(&original).unwrap();
    let mut windows = b"\xef\xbb\xbf$ camber limits in \xb0, written on Windows\r\n".to_vec();
    for line in text.split(|&b| b == b'\n') {
        windows.extend_from_slice(line.strip_suffix(b"\r").unwrap_or(line));
        windows.extend_from_slice(b"\r\n");
    }
    let edited = dir.path().join("windows.tir");
    std::fs::write(&edited, &windows).unwrap();
    let run = |path: &Path| {
        let out = setupbench()
            .args(["tyre", path.to_str().unwrap(), "--fz", "4000 N", "--alpha-deg", "4", "--kappa", "0.05"])
            .args(["--gamma-deg", "1", "--format", "json"])
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        (json["points"].clone(), String::from_utf8(out.stderr).unwrap())
    };
    let (expected, _) = run(&original);
    let (got, warnings) = run(&edited);
    assert!(expected.as_array().is_some_and(|p| !p.is_empty()), "{expected}");
    assert_eq!(got, expected);
    assert_eq!(warnings.matches("windows.tir: not UTF-8: read as Windows-1252").count(), 1, "{warnings}");
    let mut utf16 = b"\xff\xfe".to_vec();
    for b in text.iter().take(200) {
        utf16.extend_from_slice(&[*b, 0]);
    }
    std::fs::write(&edited, &utf16).unwrap();
    setupbench()
        .args(["tyre", edited.to_str().unwrap(), "--info"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("windows.tir: cannot read the tyre property file: the file is UTF-16"));
}

/// A shipped file with an extra line inserted after `[section]`'s header.
fn fsae_with(section: &str, line: &str) -> String {
    let text = std::fs::read_to_string(root().join("tire_files/FSAE_Defaults.tir")).unwrap();
    let header = format!("[{section}]");
    let at = text.find(&header).unwrap() + header.len();
    format!("{}\n{line}{}", &text[..at], &text[at..])
}

/// Inverted and absurd input ranges were a panic (exit 101) in the limit
/// clamping; they are exit 2 naming the file, the line and the key.
#[test]
fn inverted_or_absurd_input_ranges_are_exit_2_with_file_line_and_key() {
    let dir = tempfile::tempdir().unwrap();
    for (section, line, key) in
        [("VERTICAL_FORCE_RANGE", "FZMIN = 9000", "FZMIN"), ("SLIP_ANGLE_RANGE", "ALPMIN = 1e30", "ALPMIN")]
    {
        let text = fsae_with(section, line);
        // Remove the file's own key of that name so it is given once.
        let text: String = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !(l.starts_with(key) && *l != line))
            .map(|(_, l)| format!("{l}\n"))
            .collect();
        let number = text.lines().position(|l| l == line).unwrap() + 1;
        let file = dir.path().join(format!("{key}.tir"));
        std::fs::write(&file, &text).unwrap();
        let out = setupbench().args(["tyre", file.to_str().unwrap(), "--fz", "500N"]).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{key}: {err}");
        assert!(err.contains(&format!("{}:{number}: {key} = ", file.display())), "{key}: {err}");
    }
}

/// `tyre --info` on a file with a 100,000-character key panicked in the
/// table formatter ("Formatting argument out of range"); it prints.
#[test]
fn info_on_a_file_with_a_huge_key_prints_the_table() {
    let dir = tempfile::tempdir().unwrap();
    let key = "Q".repeat(100_000);
    let file = dir.path().join("long.tir");
    std::fs::write(&file, fsae_with("MODEL", &format!("{key} = 1"))).unwrap();
    for format in ["table", "json"] {
        let out = setupbench().args(["tyre", file.to_str().unwrap(), "--info", "--format", format]).output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{format}: {}", String::from_utf8_lossy(&out.stderr));
        assert!(String::from_utf8_lossy(&out.stdout).contains(&key), "{format}");
    }
}

/// A built-in name reads the compiled-in shipped file.
#[test]
fn builtin_names_are_tyre_files() {
    let by_name =
        setupbench().args(["tyre", "builtin:FSAE_Defaults.tir", "--info", "--format", "json"]).output().unwrap();
    assert!(by_name.status.success(), "{}", String::from_utf8_lossy(&by_name.stderr));
    let path = root().join("tire_files/FSAE_Defaults.tir");
    let by_path = setupbench().args(["tyre", path.to_str().unwrap(), "--info", "--format", "json"]).output().unwrap();
    let strip = |o: &[u8]| {
        let mut v: serde_json::Value = serde_json::from_slice(o).unwrap();
        v.as_object_mut().unwrap().remove("file");
        v
    };
    assert_eq!(strip(&by_name.stdout), strip(&by_path.stdout));
    let out = setupbench().args(["tyre", "builtin:Nope.tir", "--info"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("builtin:FSAE_Defaults.tir"));
}
