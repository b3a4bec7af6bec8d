//! Writing files: a saved setup keeps finding its tyre files, an existing
//! output is replaced only with `--force`, a refused or failed write is exit
//! 2 with one line, and a SIGKILL at any point of a save leaves the target
//! whole (old or new content), its temporary file removed by the next write.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use assert_cmd::Command;

fn bin() -> Command {
    Command::cargo_bin("setupbench").unwrap()
}

fn shipped(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("setups").join(name)
}

fn stderr_of(assert: &assert_cmd::assert::Assert) -> String {
    String::from_utf8_lossy(&assert.get_output().stderr).to_string()
}

const SPRINGS: [&str; 7] = ["--heave-freq", "4.0Hz,4.4Hz", "--roll-gradient", "0.5deg/g", "--lltd", "0.5", "--format"];

/// Each command that writes a file: its arguments up to the output path,
/// the flag that lets it replace an existing file, and the output's
/// extension.
fn writers(setup: &Path) -> Vec<(Vec<String>, &'static str, &'static str)> {
    let setup = setup.display().to_string();
    let args = |words: &[&str]| -> Vec<String> {
        let (command, rest) = words.split_first().unwrap();
        [command.to_string(), setup.clone()].into_iter().chain(rest.iter().map(|w| w.to_string())).collect()
    };
    vec![
        (
            args(&[
                "springs",
                "--heave-freq",
                "4.0Hz,4.4Hz",
                "--roll-gradient",
                "0.5deg/g",
                "--lltd",
                "0.5",
                "--write",
            ]),
            "--force",
            "toml",
        ),
        (
            args(&[
                "optimize",
                "--method",
                "conic",
                "--vars",
                "front_heave_spring=5N/mm..80N/mm",
                "--travel",
                "25mm",
                "--out",
            ]),
            "--overwrite",
            "toml",
        ),
        (args(&["simulate", "--length", "100m", "--time-series"]), "--force", "csv"),
        (args(&["sheet", "-o"]), "--force", "md"),
        (
            args(&["study", "--vary", "front_heave_spring=15N/mm..25N/mm:2", "--scenario", "C@60km/h", "-o"]),
            "--force",
            "csv",
        ),
        (args(&["adjust", "--change", "front_perch=+1mm", "--write"]), "--force", "toml"),
    ]
}

fn springs(file: &Path) -> Command {
    let mut c = bin();
    c.arg("springs").arg(file).args(SPRINGS).arg("json");
    c
}

/// `springs --write` into another folder rewrites `tyre_file` so it still
/// names the shipped file (before: `../tire_files/...` was copied as it was
/// and pointed nowhere), so `check` and `ymd` on the copy succeed.
#[test]
fn springs_write_to_another_folder_keeps_the_tyre_file_found() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("runs").join("day1").join("car.toml");
    std::fs::create_dir_all(out.parent().unwrap()).unwrap();
    springs(&shipped("fsae_2022.toml")).arg("--write").arg(&out).assert().success();
    let text = std::fs::read_to_string(&out).unwrap();
    let value = text.lines().find(|l| l.starts_with("tyre_file")).unwrap();
    assert!(!value.contains("\"../tire_files/"), "not rebased: {value}");
    let named = value.split('"').nth(1).unwrap();
    let resolved = out.parent().unwrap().join(named).canonicalize().unwrap();
    let expected = Path::new(env!("CARGO_MANIFEST_DIR")).join("tire_files/FSAE_Defaults.tir").canonicalize().unwrap();
    assert_eq!(resolved, expected);
    bin().arg("check").arg(&out).assert().success();
    bin().arg("ymd").arg(&out).args(["--format", "json"]).assert().success();
}

/// `adjust --write` (the newest writer) follows the same rules as the
/// others: into another folder the tyre file is rebased and the copy
/// checks, and replacing a file with `--force` keeps its mode.
#[cfg(unix)]
#[test]
fn adjust_write_rebases_the_tyre_file_and_keeps_the_mode() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("pad").join("car.toml");
    std::fs::create_dir_all(out.parent().unwrap()).unwrap();
    let adjust = || {
        let mut c = bin();
        c.arg("adjust").arg(shipped("fsae_2022.toml")).args(["--change", "front_perch=+1mm", "--write"]).arg(&out);
        c
    };
    adjust().assert().success();
    bin().args(["check", "--strict"]).arg(&out).assert().success();
    bin().arg("ymd").arg(&out).args(["--format", "json"]).assert().success();
    std::fs::set_permissions(&out, std::fs::Permissions::from_mode(0o640)).unwrap();
    adjust().arg("--force").assert().success();
    assert_eq!(std::fs::metadata(&out).unwrap().permissions().mode() & 0o7777, 0o640);
}

/// An existing output is refused without `--force` (exit 2, one line, the
/// file untouched, before any work), replaced with it; `optimize` takes
/// `--overwrite` as an alias of `--force`.
#[test]
fn an_existing_output_is_replaced_only_with_force() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.toml");
    let setup = shipped("fsae_2022.toml");
    let cases = writers(&setup);
    for (args, force, extension) in cases {
        let out = out.with_extension(extension);
        std::fs::write(&out, "keep me").unwrap();
        let assert = bin().args(&args).arg(&out).assert().code(2);
        let err = stderr_of(&assert);
        assert!(err.contains("exists") && err.contains("--force") && !err.contains("internal"), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: one line: {err}");
        assert_eq!(std::fs::read_to_string(&out).unwrap(), "keep me", "{args:?}");
        bin().args(&args).arg(&out).arg(force).assert().success();
        assert_ne!(std::fs::read_to_string(&out).unwrap(), "keep me", "{args:?} {force}");
    }
}

/// A write into a folder that does not exist is the user's path: exit 2
/// with one line naming it, not exit 1 "internal error".
#[test]
fn an_unwritable_output_is_bad_input_in_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let nowhere = dir.path().join("no").join("such").join("folder");
    let setup = shipped("fsae_2022.toml");
    let cases: Vec<Vec<String>> = writers(&setup)
        .into_iter()
        .map(|(mut args, _, extension)| {
            args.push(nowhere.join(format!("a.{extension}")).display().to_string());
            args
        })
        .collect();
    for args in cases {
        let assert = bin().args(&args).assert().code(2);
        let err = stderr_of(&assert);
        assert!(err.contains("no/such/folder") && !err.contains("internal"), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: one line: {err}");
    }
}

/// `tui --script ... | head`: the reader closing the pipe is exit 0, as
/// for every other command (it was exit 1, "internal error").
#[cfg(unix)]
#[test]
fn tui_script_into_a_closed_pipe_exits_0() {
    use std::io::Read;
    use std::process::Stdio;
    let dir = tempfile::tempdir().unwrap();
    let script = dir.path().join("dumps.script");
    std::fs::write(&script, "dump a\ndump b\ndump c\ndump d\ndump e\ndump f\n".repeat(20)).unwrap();
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("setupbench"))
        .arg("tui")
        .arg("--script")
        .arg(&script)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Read one line, then close the pipe as `head -1` does.
    let mut stdout = child.stdout.take().unwrap();
    let mut byte = [0u8; 1];
    while stdout.read(&mut byte).unwrap() == 1 && byte[0] != b'\n' {}
    drop(stdout);
    let output = child.wait_with_output().unwrap();
    assert_eq!(output.status.code(), Some(0), "{}", String::from_utf8_lossy(&output.stderr));
}

/// Runs only when `kill_during_save_leaves_old_or_new_content` starts this
/// test binary for it: saves two contents in turn to the target, forever,
/// until killed.
#[test]
#[ignore = "helper process of kill_during_save_leaves_old_or_new_content"]
fn save_loop_child() {
    let Ok(target) = std::env::var("SETUPBENCH_SAVE_LOOP") else { return };
    let target = PathBuf::from(target);
    let contents = contents();
    std::fs::write(target.with_extension("started"), "").unwrap();
    for k in 0.. {
        setupbench::atomic_write::write_atomic(&target, &contents[k % 2], true).unwrap();
    }
}

/// Two contents of 1 MiB, different in every byte, so a torn or mixed
/// write cannot equal either.
fn contents() -> [Vec<u8>; 2] {
    let make = |salt: u8| (0..1 << 20).map(|i: u32| (i % 251) as u8 ^ salt).collect::<Vec<u8>>();
    [make(0x55), make(0xAA)]
}

/// SIGKILL the saving process at random points (seeded), many times: the
/// target is always one of the two complete contents, and the temporary
/// files the kills leave are named for the target and removed by the next
/// write. 30 kills here (a few seconds); set SETUPBENCH_KILLS for more.
#[cfg(unix)]
#[test]
fn kill_during_save_leaves_old_or_new_content() {
    use rand::{RngExt, SeedableRng};
    let kills: usize = std::env::var("SETUPBENCH_KILLS").ok().and_then(|n| n.parse().ok()).unwrap_or(30);
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("car.toml");
    let contents = contents();
    std::fs::write(&target, &contents[0]).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(17);
    let leftovers = |dir: &Path| {
        std::fs::read_dir(dir)
            .unwrap()
            .filter(|e| e.as_ref().unwrap().file_name().to_string_lossy().starts_with(".car.toml.setupbench-tmp-"))
            .count()
    };
    let mut mid_write = 0;
    for kill in 0..kills {
        let started = target.with_extension("started");
        let _ = std::fs::remove_file(&started);
        let mut child = std::process::Command::new(std::env::current_exe().unwrap())
            .args(["files::save_loop_child", "--exact", "--ignored", "--nocapture"])
            .env("SETUPBENCH_SAVE_LOOP", &target)
            .stdout(std::process::Stdio::null())
            .spawn()
            .unwrap();
        let start = Instant::now();
        while !started.exists() {
            assert!(start.elapsed() < Duration::from_secs(30), "the save loop did not start");
            std::thread::sleep(Duration::from_micros(200));
        }
        std::thread::sleep(Duration::from_micros(rng.random_range(0..20_000)));
        child.kill().unwrap(); // SIGKILL
        child.wait().unwrap();
        let now = std::fs::read(&target).unwrap();
        assert!(now == contents[0] || now == contents[1], "kill {kill}: the target is neither content");
        mid_write += leftovers(dir.path()).min(1);
        assert!(leftovers(dir.path()) <= 1, "kill {kill}: each write removes the leftovers before it");
    }
    // The kills landed inside writes (a temporary file was left), so the
    // test saw the interesting case, not only kills between writes.
    assert!(mid_write > 0, "no kill landed inside a write in {kills}");
    setupbench::atomic_write::write_atomic(&target, b"next", true).unwrap();
    assert_eq!(leftovers(dir.path()), 0);
    assert_eq!(std::fs::read(&target).unwrap(), b"next");
}

/// `vbi --time-series` follows the writers' rule too: an existing file is
/// refused naming `--force`, replaced with `--force` or the older
/// `--overwrite` (the moving force, once `--force`, is `--moving-force`;
/// the old `--force 100kN` is a usage error, exit 2, not a silent change).
#[test]
fn vbi_replaces_its_time_series_only_with_force() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("vbi.csv");
    let vbi = || {
        let mut c = bin();
        c.args(["vbi", "setups/vbi_table_2_3.toml", "--elements", "10", "--time-series"]).arg(&out);
        c
    };
    std::fs::write(&out, "keep me").unwrap();
    let err = stderr_of(&vbi().assert().code(2));
    assert!(err.contains("exists") && err.contains("--force"), "{err}");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "keep me");
    for flag in ["--force", "--overwrite"] {
        std::fs::write(&out, "keep me").unwrap();
        vbi().arg(flag).assert().success();
        assert!(std::fs::read_to_string(&out).unwrap().starts_with("time,"), "{flag}");
    }
    bin().args(["vbi", "setups/vbi_table_2_3.toml", "--vehicle", "force", "--force", "100kN"]).assert().code(2);
}
