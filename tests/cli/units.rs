//! Units at the command line (issue 17): unit symbols are case-sensitive, a
//! dimensional value in a setup file or a flag needs its unit (exit 2 with
//! the value in its probable unit and the accepted units), and every range
//! flag is bounded by one stated limit.

use assert_cmd::Command;

const FSAE: &str = "setups/fsae_2022.toml";
const HEAVE: &str = "heave_spring = \"20 N/mm\"";

fn bin() -> Command {
    Command::cargo_bin("setupbench").unwrap()
}

/// The FSAE setup with its front heave spring line replaced, in a temporary folder
/// beside a copy of the tyre file it names.
fn with_heave(line: &str) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(FSAE).unwrap();
    assert!(text.contains(HEAVE));
    let text = text.replacen(HEAVE, line, 1).replace("../tire_files/", "");
    std::fs::copy("tire_files/FSAE_Defaults.tir", dir.path().join("FSAE_Defaults.tir")).unwrap();
    let path = dir.path().join("setup.toml");
    std::fs::write(&path, text).unwrap();
    (dir, path)
}

fn stderr_of(cmd: &mut Command) -> String {
    String::from_utf8(cmd.assert().code(2).get_output().stderr.clone()).unwrap()
}

/// `mN/m` was case-folded onto `MN/m`: 20000000 mN/m read as 2e13 N/m.
#[test]
fn millinewton_per_metre_is_twenty_newton_per_millimetre() {
    let ride = |path: &std::path::Path| {
        let out = bin().arg("ride").arg(path).args(["--format", "json"]).assert().success().get_output().stdout.clone();
        serde_json::from_slice::<serde_json::Value>(&out).unwrap()
    };
    let (_a, milli) = with_heave("heave_spring = \"20000000 mN/m\"");
    let (_b, plain) = with_heave(HEAVE);
    assert_eq!(ride(&milli), ride(&plain));
    let (_c, mega) = with_heave("heave_spring = \"20 Mn/m\"");
    let err = stderr_of(bin().arg("check").arg(&mega));
    assert!(err.contains("heave_spring") && err.contains("unknown unit \"Mn/m\""), "{err}");
}

#[test]
fn a_bare_spring_rate_in_a_setup_is_refused_with_its_probable_unit() {
    let (_d, path) = with_heave("heave_spring = 20");
    let err = stderr_of(bin().arg("check").arg(&path));
    let line =
        std::fs::read_to_string(&path).unwrap().lines().position(|l| l.starts_with("heave_spring = 20 ")).unwrap() + 1;
    assert!(err.contains(&format!("setup.toml:{line}: front.suspension.decoupled.heave_spring = 20")), "{err}");
    assert!(err.contains("\"20 N/mm\"") && err.contains("N/m, N/mm, mN/m"), "{err}");
}

#[test]
fn a_bare_speed_flag_is_refused_suggesting_km_per_h() {
    let err = stderr_of(bin().args(["simulate", FSAE, "--speed", "60"]));
    assert!(err.contains("--speed") && err.contains("\"60 km/h\"") && err.contains("m/s, km/h"), "{err}");
}

#[test]
fn a_bare_tyre_pressure_is_refused_suggesting_bar() {
    let err = stderr_of(bin().args(["tyre", "tire_files/FSAE_Defaults.tir", "--pressure", "1.2"]));
    assert!(err.contains("--pressure") && err.contains("\"1.2 bar\"") && err.contains("kPa"), "{err}");
    bin().args(["tyre", "tire_files/FSAE_Defaults.tir", "--pressure", "1.2bar", "--format", "json"]).assert().success();
}

/// One bound for every range flag, said before anything is allocated.
#[test]
fn every_range_flag_has_one_stated_bound() {
    for args in [
        &["tyre", "tire_files/FSAE_Defaults.tir", "--alpha-deg", "0:1e9:1"][..],
        &["damper", FSAE, "--zeta", "0.1:1e9:0.1"],
        &["kinematics", FSAE, "--range", "0:1e9:1mm"],
        &["vbi", "setups/vbi_table_2_3.toml", "--sweep-speed", "1:1e12:1km/h"],
        &["ymd", FSAE, "--beta-deg", "-1e9:1e9:1"],
    ] {
        let err = stderr_of(bin().args(args));
        assert!(err.contains("points; at most 10000"), "{args:?}: {err}");
    }
}
