//! Mutated real inputs through the real binary: the shipped setups, the
//! shipped `.tir` files, input CSVs (`tyre --inputs`, `--road-csv`), CLI
//! flags and TUI scripts, each changed the way a typo or a broken export
//! changes them (a number scaled by 10^k, its sign flipped, a key deleted,
//! `nan` / `inf` text). Every case must end within its time bound with
//! exit 0, 1 or 2 (never a panic, 101, or an abort, 134, or a signal) and
//! print no NaN or infinite number on stdout.
//!
//! Seeded (ChaCha8, `SETUPBENCH_FUZZ_SEED`, default 17), so a failure is
//! repeatable: its case is printed with the seed, the kind, the mutation
//! and the command. `SETUPBENCH_FUZZ_CASES` sets the number of cases per
//! input kind (default 24: about 120 cases in all, well under 30 s on two
//! cores); `SETUPBENCH_FUZZ_TIMEOUT` the time bound of one case in seconds
//! (default 60: a hang is a run past it, not a slow machine).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Duration;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use setupbench::cli::finite_guard::has_non_finite_word;

use crate::binary::setupbench;

const SETUPS: [&str; 3] = ["fsae_2022.toml", "club_single_seater.toml", "road_car_hatchback.toml"];
const TIRS: [&str; 6] = [
    "FSAE_Defaults.tir",
    "MagicFormula52_Parameters.tir",
    "MagicFormula61_Parameters.tir",
    "MagicFormula62_Parameters.tir",
    "PacejkaBook_Defaults.tir",
    "Sedan_Pac02Tire.tir",
];

fn env_number(name: &str, default: u64) -> u64 {
    std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

/// The byte ranges of the numbers in `text`: a digit run with an optional
/// sign, fraction and exponent, not part of a name (`PCX1`, `click_0`).
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut found = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let name_before = i > 0 && (b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_' || b[i - 1] == b'.');
        if b[i].is_ascii_digit() && !name_before {
            let start = if i > 0 && b[i - 1] == b'-' { i - 1 } else { i };
            let mut j = i;
            while j < b.len() && (b[j].is_ascii_digit() || b[j] == b'.') {
                j += 1;
            }
            if j + 1 < b.len() && (b[j] == b'e' || b[j] == b'E') && (b[j + 1].is_ascii_digit() || b[j + 1] == b'-') {
                j += 2;
                while j < b.len() && b[j].is_ascii_digit() {
                    j += 1;
                }
            }
            found.push((start, j));
            i = j;
        } else {
            i += 1;
        }
    }
    found
}

/// One mutation of a number's text: scaled by 10^k, sign flipped, zero,
/// or non-finite text.
fn mutate_number(rng: &mut ChaCha8Rng, number: &str) -> String {
    const POWERS: [i32; 14] = [-300, -100, -23, -12, -6, -3, -1, 1, 3, 6, 12, 23, 100, 300];
    match rng.random_range(0..10) {
        0..=4 => {
            let k = POWERS[rng.random_range(0..POWERS.len())];
            match number.parse::<f64>() {
                Ok(v) if v != 0.0 => format!("{:e}", v * 10f64.powi(k)),
                _ => format!("1e{k}"),
            }
        }
        5 | 6 => number.strip_prefix('-').map_or_else(|| format!("-{number}"), str::to_string),
        7 => "0".into(),
        _ => ["nan", "inf", "-inf", "NaN", "1e999", "-0"][rng.random_range(0..6)].into(),
    }
}

/// `text` with one to three mutations: a number changed or the line of a
/// number deleted (a key gone). Returns the text and what was done.
fn mutate_text(rng: &mut ChaCha8Rng, text: &str) -> (String, String) {
    let mut text = text.to_string();
    let mut done = Vec::new();
    for _ in 0..rng.random_range(1..=3) {
        let spots = numbers(&text);
        if spots.is_empty() {
            break;
        }
        let (start, end) = spots[rng.random_range(0..spots.len())];
        let line_start = text[..start].rfind('\n').map_or(0, |p| p + 1);
        let line_end = text[end..].find('\n').map_or(text.len(), |p| end + p);
        if rng.random_range(0..8) == 0 {
            done.push(format!("deleted `{}`", &text[line_start..line_end]));
            text.replace_range(line_start..line_end, "");
        } else {
            let new = mutate_number(rng, &text[start..end]);
            done.push(format!("`{}` -> `{new}` in `{}`", &text[start..end], &text[line_start..line_end].trim()));
            text.replace_range(start..end, &new);
        }
    }
    (text, done.join("; "))
}

/// A NaN or infinite number on stdout: the first line the binary's own
/// output guard would refuse (`cli::finite_guard`: `NaN`, `inf`,
/// `infinity` as a word outside quotes), one rule for both.
fn non_finite_word(stdout: &str) -> Option<String> {
    stdout.lines().find(|l| has_non_finite_word(l.as_bytes())).map(|l| l.trim().to_string())
}

/// One case to run: its kind, what was mutated, and the arguments.
struct Case {
    kind: &'static str,
    mutation: String,
    args: Vec<String>,
}

/// The outcome counts of one kind.
#[derive(Default, Clone, Copy)]
struct Counts {
    cases: usize,
    /// Exit 0.
    ok: usize,
    /// Exit 1: an internal failure or a failed check, reported in one line.
    internal: usize,
    /// Exit 2: the input refused.
    bad_input: usize,
    failed: usize,
}

/// Where a case writes its files: a folder with `setups/` and a copy of
/// `tire_files/`, so a setup's `../tire_files/...` still resolves.
struct Workspace {
    dir: tempfile::TempDir,
}

impl Workspace {
    fn new() -> Workspace {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir_all(dir.path().join("setups")).unwrap();
        std::fs::create_dir_all(dir.path().join("tire_files")).unwrap();
        for tir in TIRS {
            std::fs::copy(Path::new("tire_files").join(tir), dir.path().join("tire_files").join(tir)).unwrap();
        }
        Workspace { dir }
    }

    fn write(&self, relative: &str, text: &str) -> String {
        let path: PathBuf = self.dir.path().join(relative);
        std::fs::write(&path, text).unwrap();
        path.to_str().unwrap().to_string()
    }
}

fn strings(args: &[&str]) -> Vec<String> {
    args.iter().map(|s| s.to_string()).collect()
}

/// A mutated shipped setup, under one of the analysis commands.
fn setup_case(rng: &mut ChaCha8Rng, ws: &Workspace, n: usize) -> Case {
    let name = SETUPS[rng.random_range(0..SETUPS.len())];
    let (text, mutation) = mutate_text(rng, &std::fs::read_to_string(Path::new("setups").join(name)).unwrap());
    let file = ws.write(&format!("setups/setup{n}.toml"), &text);
    let commands: [&[&str]; 7] = [
        &["check"],
        &["ride"],
        &["loads"],
        &["modes"],
        &["sheet"],
        &["ymd", "--beta-deg", "-6:6:3", "--delta-deg", "-8:8:4"],
        &["response", "--points", "200"],
    ];
    let command = commands[rng.random_range(0..commands.len())];
    let mut args = strings(&command[..1]);
    args.push(file);
    args.extend(strings(&command[1..]));
    Case { kind: "setup", mutation: format!("{name}: {mutation}"), args }
}

/// A mutated shipped `.tir`, read and evaluated by `tyre`, or as a setup's tyre by `ymd`.
fn tir_case(rng: &mut ChaCha8Rng, ws: &Workspace, n: usize) -> Case {
    let name = TIRS[rng.random_range(0..TIRS.len())];
    let (text, mutation) = mutate_text(rng, &std::fs::read_to_string(Path::new("tire_files").join(name)).unwrap());
    let tir = format!("tire{n}.tir");
    let file = ws.write(&format!("tire_files/{tir}"), &text);
    let args = match rng.random_range(0..4) {
        0 => strings(&["tyre", &file, "--info"]),
        1 => {
            let setup = std::fs::read_to_string("setups/fsae_2022.toml")
                .unwrap()
                .replace("../tire_files/FSAE_Defaults.tir", &format!("../tire_files/{tir}"));
            let setup = ws.write(&format!("setups/tyre{n}.toml"), &setup);
            strings(&["ymd", &setup, "--beta-deg", "-6:6:3", "--delta-deg", "-8:8:4"])
        }
        _ => strings(&["tyre", &file, "--fz", "500:4000:500N", "--alpha-deg", "-12:12:3", "--kappa", "0.05"]),
    };
    Case { kind: "tir", mutation: format!("{name}: {mutation}"), args }
}

/// A mutated input CSV: `tyre --inputs` rows, or a measured road profile.
fn csv_case(rng: &mut ChaCha8Rng, ws: &Workspace, n: usize) -> Case {
    if rng.random_range(0..2) == 0 {
        let mut text = String::from("Fz,kappa,alpha,gamma,Vx,p\n");
        for i in 0..12 {
            let f = i as f64;
            writeln!(text, "{},{},{},{},16.7,85000", 500.0 + 300.0 * f, 0.01 * f - 0.05, 0.02 * f - 0.1, 0.01).unwrap();
        }
        let (text, mutation) = mutate_text(rng, &text);
        let file = ws.write(&format!("inputs{n}.csv"), &text);
        let args = strings(&["tyre", "tire_files/FSAE_Defaults.tir", "--inputs", &file]);
        Case { kind: "csv", mutation: format!("tyre inputs: {mutation}"), args }
    } else {
        let mut text = String::from("x,z\n");
        for i in 0..1200 {
            let x = i as f64 * 0.1;
            writeln!(text, "{x:.1},{:.6}", 0.004 * (x * 0.7).sin() + 0.001 * (x * 5.3).cos()).unwrap();
        }
        let (text, mutation) = mutate_text(rng, &text);
        let file = ws.write(&format!("road{n}.csv"), &text);
        let args = if rng.random_range(0..2) == 0 {
            strings(&["road", "--analyze", &file])
        } else {
            strings(&["simulate", "setups/fsae_2022.toml", "--road-csv", &file, "--speed", "60km/h"])
        };
        Case { kind: "csv", mutation: format!("road profile: {mutation}"), args }
    }
}

/// One flag of a command with its value mutated.
fn flag_case(rng: &mut ChaCha8Rng, _ws: &Workspace, _n: usize) -> Case {
    let cases: [(&[&str], &str, &str); 20] = [
        (&["road", "--class", "C", "--length", "200m"], "--w", "2"),
        (&["road", "--class", "C"], "--length", "200m"),
        (&["road", "--class", "C", "--length", "200m"], "--dx", "0.1m"),
        (&["road", "--class", "C", "--length", "200m"], "--n-max", "2.83"),
        (&["road", "--gd0", "32e-6", "--length", "200m"], "--gd0", "32e-6"),
        (&["ymd", "setups/fsae_2022.toml", "--beta-deg", "-6:6:3", "--delta-deg", "-8:8:4"], "--speed", "15m/s"),
        (&["ymd", "setups/fsae_2022.toml", "--beta-deg", "-6:6:3", "--delta-deg", "-8:8:4"], "--radius", "15m"),
        (&["ymd", "setups/fsae_2022.toml", "--delta-deg", "-8:8:4"], "--beta-deg", "-6:6:3"),
        (&["simulate", "setups/fsae_2022.toml", "--length", "100m"], "--speed", "60km/h"),
        (&["simulate", "setups/fsae_2022.toml", "--length", "100m"], "--dx", "0.05m"),
        (&["simulate", "setups/fsae_2022.toml"], "--length", "100m"),
        (&["response", "setups/fsae_2022.toml"], "--points", "200"),
        (&["damper", "setups/fsae_2022.toml"], "--zeta", "0.5"),
        (&["damper", "setups/fsae_2022.toml"], "--vmax", "0.3m/s"),
        (&["vbi", "setups/vbi_table_2_3.toml", "--elements", "10"], "--bridge-length", "30m"),
        (&["vbi", "setups/vbi_table_2_3.toml", "--elements", "10"], "--speed", "100km/h"),
        (&["vbi", "setups/vbi_table_2_3.toml", "--elements", "10"], "--bridge-ei", "2.5e12Nm^2"),
        (&["tyre", "tire_files/FSAE_Defaults.tir", "--alpha-deg", "4"], "--fz", "1kN"),
        (&["tyre", "tire_files/FSAE_Defaults.tir", "--fz", "1kN"], "--alpha-deg", "4"),
        (&["loads", "setups/fsae_2022.toml"], "--ay", "1.2"),
    ];
    let (base, flag, value) = cases[rng.random_range(0..cases.len())];
    let (value, mutation) = mutate_text(rng, value);
    let mut args = strings(base);
    args.extend([flag.to_string(), value.clone()]);
    Case { kind: "flag", mutation: format!("{flag} {value} ({mutation})"), args }
}

/// A TUI script typing a mutated number into a setup field, then visiting tabs.
fn tui_case(rng: &mut ChaCha8Rng, ws: &Workspace, n: usize) -> Case {
    let fields = [
        ("front.tyre_rate", "100"),
        ("front.track", "1220"),
        ("front.suspension.decoupled.heave_spring", "20"),
        ("rear.suspension.decoupled.roll_spring", "50"),
        ("front.suspension.decoupled.heave_damper", "503.2"),
        ("mass.total", "208"),
        ("mass.cg_height", "280"),
        ("mass.front_distribution", "43"),
        ("geometry.wheelbase", "1530"),
    ];
    let (field, value) = fields[rng.random_range(0..fields.len())];
    let (value, mutation) = mutate_text(rng, value);
    let tabs = rng.random_range(1..6);
    let mut script = format!("select {field}\ntype {value}\nkey enter\n");
    for _ in 0..tabs {
        script.push_str("action next_tab\n");
    }
    script.push_str("dump end\n");
    let file = ws.write(&format!("case{n}.script"), &script);
    let args = strings(&["tui", "setups/fsae_2022.toml", "--script", &file]);
    Case { kind: "tui", mutation: format!("{field} = {value} ({mutation}), {tabs} tabs"), args }
}

type Generator = fn(&mut ChaCha8Rng, &Workspace, usize) -> Case;

#[test]
fn mutated_inputs_never_panic_abort_hang_or_print_non_finite_numbers() {
    let seed = env_number("SETUPBENCH_FUZZ_SEED", 17);
    let per_kind = env_number("SETUPBENCH_FUZZ_CASES", 24) as usize;
    let timeout = Duration::from_secs(env_number("SETUPBENCH_FUZZ_TIMEOUT", 60));
    let kinds: [(&str, Generator); 5] =
        [("setup", setup_case), ("tir", tir_case), ("csv", csv_case), ("flag", flag_case), ("tui", tui_case)];
    let ws = Workspace::new();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut cases = Vec::new();
    for _ in 0..per_kind {
        for (_, generate) in &kinds {
            cases.push(generate(&mut rng, &ws, cases.len()));
        }
    }
    let next = Mutex::new(0usize);
    let results = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let i = {
                        let mut n = next.lock().unwrap();
                        *n += 1;
                        *n - 1
                    };
                    let Some(case) = cases.get(i) else { break };
                    let out = setupbench().args(&case.args).timeout(timeout).output().unwrap();
                    let stdout = String::from_utf8_lossy(&out.stdout);
                    let stderr = String::from_utf8_lossy(&out.stderr);
                    let problem = match out.status.code() {
                        None => Some(format!("killed (a hang past {timeout:?}, or a signal)")),
                        Some(101) => Some(format!("panicked: {}", stderr.trim())),
                        Some(134) => Some(format!("aborted: {}", stderr.trim())),
                        // The output guard stopping a NaN is a defect caught late: a
                        // failure here too, though nothing non-finite was printed.
                        Some(1) if stderr.contains("holds a number that is not finite") => {
                            Some(format!("stopped by the output guard: {}", stderr.trim()))
                        }
                        Some(0..=2) => {
                            non_finite_word(&stdout).map(|line| format!("printed a non-finite number: {line}"))
                        }
                        Some(code) => Some(format!("exit {code}: {}", stderr.trim())),
                    };
                    let last_line = stderr.lines().last().unwrap_or("").to_string();
                    results.lock().unwrap().push((i, out.status.code(), problem, last_line));
                }
            });
        }
    });
    let mut results = results.into_inner().unwrap();
    results.sort_by_key(|r| r.0);
    let mut counts = std::collections::BTreeMap::<&str, Counts>::new();
    let mut failures = Vec::new();
    let mut internal = std::collections::BTreeMap::<&str, Vec<String>>::new();
    for (i, code, problem, stderr) in &results {
        let case = &cases[*i];
        let c = counts.entry(case.kind).or_default();
        c.cases += 1;
        if *code == Some(1) {
            internal.entry(case.kind).or_default().push(format!("{}: {stderr}", case.args.join(" ")));
        }
        match (code, problem) {
            (_, Some(p)) => {
                c.failed += 1;
                failures.push(format!(
                    "seed {seed} case {i} [{}] {}\n  setupbench {}\n  {p}",
                    case.kind,
                    case.mutation,
                    case.args.join(" ")
                ));
            }
            (Some(2), None) => c.bad_input += 1,
            (Some(1), None) => c.internal += 1,
            _ => c.ok += 1,
        }
    }
    for (kind, c) in &counts {
        eprintln!(
            "fuzz {kind}: {} cases, {} exit 0, {} exit 1, {} exit 2, {} failed",
            c.cases, c.ok, c.internal, c.bad_input, c.failed
        );
    }
    // Exit 1 is allowed (a failed check, an internal failure reported in one
    // line), but shown: each is a candidate for a bound at its input.
    for (kind, lines) in &internal {
        for line in lines.iter().take(5) {
            eprintln!("fuzz {kind} exit 1: {line}");
        }
    }
    assert!(failures.is_empty(), "{} of {} cases failed:\n{}", failures.len(), results.len(), failures.join("\n"));
}

#[test]
fn the_number_scanner_finds_values_not_names() {
    let text = "PCX1 = 1.65 $ x\nheave_spring = \"20 N/mm\"\nrocker = [\"-1.5e-3 mm\"]\nclick_0 = 3";
    let found: Vec<&str> = numbers(text).into_iter().map(|(a, b)| &text[a..b]).collect();
    assert_eq!(found, ["1.65", "20", "-1.5e-3", "3"]);
    assert_eq!(non_finite_word("a  NaN  b"), Some("a  NaN  b".into()));
    assert_eq!(non_finite_word("info: infinite\nx -inf"), Some("x -inf".into()));
    assert_eq!(non_finite_word("tyre info ok\nrefused: \"nan\" is not a number"), None);
}
