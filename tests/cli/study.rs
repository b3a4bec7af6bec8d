//! The `study` contract on the real binary: output shape, identical bytes
//! for 1 and 2 threads, merged shards equal to the unsharded run, resume
//! after a kill equal to an uninterrupted run, HTML plots, and exit 2 with
//! a clear message for bad input.

use std::fs;
use std::path::Path;
use std::time::{Duration, Instant};

use assert_cmd::Command;
use serde_json::Value;

fn bin() -> Command {
    Command::cargo_bin("setupbench").unwrap()
}

const SETUP: &str = "setups/fsae_2022.toml";
const VARY: &str = "front_heave_spring=15N/mm..25N/mm:3,rear_heave_spring=30N/mm..40N/mm:3";

fn study(dir: &Path, out: &str, extra: &[&str]) -> Vec<u8> {
    let path = dir.join(out);
    let assert = bin()
        .args(["study", SETUP, "--vary", VARY, "--scenario", "B@60km/h,90km/h", "-o"])
        .arg(&path)
        .args(extra)
        .assert()
        .success();
    // No progress bar when stderr is not a terminal.
    assert!(assert.get_output().stderr.is_empty(), "{}", String::from_utf8_lossy(&assert.get_output().stderr));
    fs::read(&path).unwrap()
}

#[test]
fn csv_rows_follow_the_contract_and_threads_do_not_change_a_byte() {
    let dir = tempfile::tempdir().unwrap();
    let one = study(dir.path(), "one.csv", &["--threads", "1"]);
    let two = study(dir.path(), "two.csv", &["--threads", "2"]);
    assert_eq!(one, two);
    let text = String::from_utf8(one).unwrap();
    let mut lines = text.lines();
    let hash = lines.next().unwrap().strip_prefix("# study ").unwrap();
    assert_eq!(hash.len(), 16);
    let header = lines.next().unwrap();
    assert!(header.starts_with("point,front_heave_spring,rear_heave_spring,scenario,sprung_frequency_front,"));
    assert!(header.contains(",body_accel_weighted_rms,") && header.ends_with(",status,reason"), "{header}");
    // 9 points x 2 scenarios, in design order; the journal is gone.
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 18);
    assert!(rows[0].starts_with("0,15000,30000,class B 60 km/h,"), "{}", rows[0]);
    assert!(rows[1].starts_with("0,15000,30000,class B 90 km/h,"), "{}", rows[1]);
    assert!(rows[17].starts_with("8,25000,40000,class B 90 km/h,") && rows[17].ends_with(",ok,"));
    assert!(!dir.path().join("one.csv.partial.jsonl").exists());
}

#[test]
fn json_has_the_hash_and_the_csv_keys() {
    let dir = tempfile::tempdir().unwrap();
    let csv = String::from_utf8(study(dir.path(), "s.csv", &[])).unwrap();
    let json: Value = serde_json::from_slice(&study(dir.path(), "s.json", &[])).unwrap();
    assert_eq!(json["study"].as_str().unwrap(), csv.lines().next().unwrap().strip_prefix("# study ").unwrap());
    let rows = json["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 18);
    for key in csv.lines().nth(1).unwrap().split(',') {
        assert!(rows[3].get(key).is_some(), "{key}");
    }
    assert_eq!(rows[3]["point"], 1);
    assert_eq!(rows[3]["status"], "ok");
}

#[test]
fn merged_shards_equal_the_unsharded_run() {
    let dir = tempfile::tempdir().unwrap();
    for format in ["csv", "json"] {
        let whole = study(dir.path(), &format!("whole.{format}"), &[]);
        let mut parts = Vec::new();
        for i in 1..=3 {
            let name = format!("part{i}.{format}");
            study(dir.path(), &name, &["--shard", &format!("{i}/3")]);
            parts.push(dir.path().join(name));
        }
        // Parts in any order.
        parts.reverse();
        let merged = dir.path().join(format!("merged.{format}"));
        bin().args(["study", "merge"]).args(&parts).arg("-o").arg(&merged).assert().success();
        assert_eq!(fs::read(&merged).unwrap(), whole, "{format}");
    }
}

#[test]
fn resume_after_a_kill_gives_the_uninterrupted_result() {
    let dir = tempfile::tempdir().unwrap();
    let vary = "front_heave_spring=15N/mm..25N/mm:6,rear_heave_spring=30N/mm..40N/mm:5";
    let args = ["study", SETUP, "--vary", vary, "--scenario", "C@60km/h", "--model", "time", "--threads", "1"];
    let whole = dir.path().join("whole.csv");
    bin().args(args).arg("-o").arg(&whole).assert().success();
    let out = dir.path().join("killed.csv");
    let journal = dir.path().join("killed.csv.partial.jsonl");
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("setupbench"))
        .args(args)
        .arg("-o")
        .arg(&out)
        .spawn()
        .unwrap();
    // Kill once a few rows are in the journal (or the run ends first:
    // then the resume below has nothing left to compute).
    let start = Instant::now();
    while start.elapsed() < Duration::from_secs(120) {
        let rows = fs::read_to_string(&journal).map(|t| t.lines().count()).unwrap_or(0);
        if rows >= 4 || child.try_wait().unwrap().is_some() {
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let _ = child.kill();
    let _ = child.wait();
    bin().args(args).arg("-o").arg(&out).arg("--resume").assert().success();
    assert_eq!(fs::read(&out).unwrap(), fs::read(&whole).unwrap());
}

/// A journal cut in the middle of a line (a kill during a write) resumes
/// from its whole lines; a journal of another study is refused.
#[test]
fn resume_drops_a_cut_line_and_refuses_another_study() {
    use setupbench::study::{Design, Domain, RunOptions, Study, journal, parse_inline, run};
    let dir = tempfile::tempdir().unwrap();
    let whole = study(dir.path(), "whole.csv", &[]);
    // The same study through the library, its first rows as a journal.
    let setup = setupbench::setup::load_setup(Path::new(SETUP)).unwrap();
    let vary: Vec<String> = VARY.split(',').map(String::from).collect();
    let scenarios = parse_inline("B@60km/h,90km/h").unwrap();
    let posed = Study::new(setup, &vary, Design::Grid, scenarios, &[], Domain::Spectral).unwrap();
    let mut lines = vec![journal::header_line(&posed)];
    run(&posed, &RunOptions { threads: 1, ..RunOptions::default() }, |row| {
        lines.push(journal::row_line(&row));
        Ok::<(), ()>(())
    })
    .unwrap()
    .unwrap();
    let cut = &lines[6][..lines[6].len() / 2];
    let text = format!("{}{cut}", lines[..6].concat());
    let out = dir.path().join("cut.csv");
    let journal_path = dir.path().join("cut.csv.partial.jsonl");
    fs::write(&journal_path, text).unwrap();
    let args = ["study", SETUP, "--vary", VARY, "--scenario", "B@60km/h,90km/h"];
    bin().args(args).arg("-o").arg(&out).arg("--resume").assert().success();
    assert_eq!(fs::read(&out).unwrap(), whole);
    assert!(!journal_path.exists());
    // Resuming a finished study: nothing to do, the file stays.
    bin().args(args).arg("-o").arg(&out).arg("--resume").assert().success();
    assert_eq!(fs::read(&out).unwrap(), whole);
    // Another study's journal.
    fs::write(&journal_path, "{\"study\":\"0000000000000000\",\"columns\":[]}\n").unwrap();
    let assert = bin().args(args).arg("-o").arg(&out).arg("--resume").assert().code(2);
    let err = String::from_utf8_lossy(&assert.get_output().stderr).to_string();
    assert!(err.contains("0000000000000000") && err.contains("belongs to study"), "{err}");
}

#[test]
fn html_has_contours_for_a_two_parameter_grid_and_a_tornado_for_sensitivities() {
    let dir = tempfile::tempdir().unwrap();
    let page =
        String::from_utf8(study(dir.path(), "s.html", &["--metrics", "body_accel_weighted_rms,lltd_front"])).unwrap();
    // Two metrics x two scenarios.
    assert_eq!(page.matches("<svg").count(), 4);
    assert!(page.contains("body_accel_weighted_rms on class B 90 km/h"));
    assert!(!page.contains("http://") || page.contains("xmlns"), "nothing fetched");
    let out = dir.path().join("sens.html");
    bin()
        .args(["study", SETUP, "--sensitivity", "--metrics", "sprung_frequency_front,body_accel_weighted_rms", "-o"])
        .arg(&out)
        .assert()
        .success();
    let page = fs::read_to_string(&out).unwrap();
    assert_eq!(page.matches("<svg").count(), 2);
    assert!(page.contains("front_heave_spring") && page.contains("relative step 0.001"));
}

#[test]
fn sensitivity_csv_states_the_step_and_ranks() {
    let out = bin()
        .args(["study", SETUP, "--sensitivity", "--vary", "front_heave_spring,rear_heave_spring,front.tyre_rate"])
        .args(["--metrics", "sprung_frequency_front", "--step", "0.002"])
        .assert()
        .success();
    let text = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].starts_with("# study "));
    assert_eq!(lines[1], "metric,scenario,rank,parameter,parameter_value,metric_value,elasticity,step");
    assert_eq!(lines.len(), 5);
    assert!(lines[2].starts_with("sprung_frequency_front,-,1,front_heave_spring,20000,"), "{}", lines[2]);
    assert!(lines[4].contains(",3,rear_heave_spring,") && lines[4].ends_with(",0,0.002"), "{}", lines[4]);
}

fn fails_with(args: &[&str], needles: &[&str]) {
    let assert = bin().args(args).assert().code(2);
    let err = String::from_utf8_lossy(&assert.get_output().stderr).to_string();
    for n in needles {
        assert!(err.contains(n), "{args:?}: `{n}` not in {err}");
    }
}

#[test]
fn bad_input_exits_2_with_a_clear_message() {
    fails_with(&["study", SETUP, "--vary", "front_heave_sprnig=1..2:2"], &["front_heave_sprnig", "front_heave_spring"]);
    fails_with(&["study", SETUP, "--vary", "front_heave_spring=80mm..160mm:3"], &["length", "stiffness", "N/mm"]);
    // One range of more levels than a range may have, a grid or hypercube of
    // more points than a study may have (work_bounds): exit 2 before any
    // allocation (a grid of 1e10 x 1e10 levels overflowed the point count).
    fails_with(
        &["study", SETUP, "--vary", "front_heave_spring=80N/mm..160N/mm:10001"],
        &["front_heave_spring", "10001 levels; at most 10000"],
    );
    fails_with(
        &["study", SETUP, "--vary", "front_heave_spring=80N/mm..160N/mm:1001,rear_heave_spring=80N/mm..160N/mm:1000"],
        &["--vary", "would be 1001000, more than the 1000000 allowed"],
    );
    fails_with(
        &["study", SETUP, "--vary", "front_heave_spring=80N/mm..160N/mm", "--lhs", "99999999999"],
        &["--lhs", "more than the 1000000 allowed"],
    );
    fails_with(
        &["study", SETUP, "--vary", "front_heave_spring=80N/mm..160N/mm:3", "--shard", "3/2"],
        &["3/2", "1 <= i <= n"],
    );
    fails_with(
        &["study", SETUP, "--vary", "front_heave_spring=80N/mm..160N/mm:3", "--metrics", "comfort"],
        &["comfort", "body_accel_weighted_rms"],
    );
    fails_with(
        &["study", SETUP, "--vary", "front_heave_spring=80N/mm..160N/mm:3", "--scenario", "Q@60km/h"],
        &["Q@60km/h", "A to H"],
    );
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a.csv");
    let b = dir.path().join("b.csv");
    bin()
        .args(["study", SETUP, "--vary", "front_heave_spring=80N/mm..160N/mm:2", "--shard", "1/2", "-o"])
        .arg(&a)
        .assert()
        .success();
    bin()
        .args(["study", SETUP, "--vary", "front_heave_spring=80N/mm..170N/mm:2", "--shard", "2/2", "-o"])
        .arg(&b)
        .assert()
        .success();
    let merged = dir.path().join("m.csv");
    let assert = bin().args(["study", "merge"]).arg(&a).arg(&b).arg("-o").arg(&merged).assert().code(2);
    let err = String::from_utf8_lossy(&assert.get_output().stderr).to_string();
    assert!(err.contains("b.csv") && err.contains("belongs to study"), "{err}");
    assert!(!merged.exists());
    // The same shard twice.
    let assert = bin().args(["study", "merge"]).arg(&a).arg(&a).arg("-o").arg(&merged).assert().code(2);
    assert!(String::from_utf8_lossy(&assert.get_output().stderr).contains("point 0"));
}

/// With `-o` the output is written a row at a time from the journal (rows
/// in completion order, sorted by where they sit); without it the rows are
/// kept and sorted in memory. Both give the same bytes, in CSV and JSON,
/// on 2 threads (rayon hands each thread a half of the points, so the
/// journal interleaves them out of design order).
#[test]
fn output_from_the_journal_equals_the_rows_kept_in_memory() {
    let dir = tempfile::tempdir().unwrap();
    for (format, name) in [("csv", "s.csv"), ("json", "s.json")] {
        let file = study(dir.path(), name, &["--threads", "2", "--format", format]);
        let kept = bin()
            .args(["study", SETUP, "--vary", VARY, "--scenario", "B@60km/h,90km/h", "--threads", "2"])
            .args(["--format", format])
            .assert()
            .success();
        assert!(file == kept.get_output().stdout, "{format}: -o differs from standard output");
    }
}
