//! `setupbench check` says what the other commands will say (issue 17):
//! every warning they print, `--strict` turning warnings into exit 2, the
//! shipped setups clean under `--strict`, a typed track against the
//! hardpoints' and implausible values named with their plausible range.

use assert_cmd::Command;

const FSAE: &str = "setups/fsae_2022.toml";

fn bin() -> Command {
    Command::cargo_bin("setupbench").unwrap()
}

/// The FSAE setup with `from` replaced by `to`, in a temporary folder beside
/// a copy of its tyre file.
fn edited(from: &str, to: &str) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(FSAE).unwrap();
    assert!(text.contains(from), "{from}");
    let text = text.replace(from, to).replace("../tire_files/", "");
    std::fs::copy("tire_files/FSAE_Defaults.tir", dir.path().join("FSAE_Defaults.tir")).unwrap();
    let path = dir.path().join("setup.toml");
    std::fs::write(&path, text).unwrap();
    (dir, path)
}

/// The FSAE setup with `from` replaced by `to` warns with `expected` on
/// `check` (exit 0) and on `ride`, and `check --strict` refuses it.
fn warned_everywhere_and_refused_by_strict(from: &str, to: &str, expected: &str) {
    let (_d, path) = edited(from, to);
    let check = stderr(bin().arg("check").arg(&path), 0);
    assert!(check.contains(expected), "{check}");
    let ride = stderr(bin().arg("ride").arg(&path), 0);
    assert!(ride.contains(expected), "{ride}");
    stderr(bin().args(["check", "--strict"]).arg(&path), 2);
}

fn stderr(cmd: &mut Command, code: i32) -> String {
    String::from_utf8(cmd.assert().code(code).get_output().stderr.clone()).unwrap()
}

/// A new user's first commands print no warnings.
#[test]
fn the_shipped_setups_pass_check_strict_without_a_warning() {
    for setup in [FSAE, "setups/club_single_seater.toml", "setups/road_car_hatchback.toml"] {
        let err = stderr(bin().args(["check", "--strict", setup]), 0);
        assert_eq!(err, "", "{setup}");
        for command in ["ride", "ymd"] {
            let err = stderr(bin().args([command, setup, "--format", "json"]), 0);
            assert_eq!(err, "", "{command} {setup}");
        }
    }
}

/// Without `tyre_rate_reason` the FSAE car's 100 N/mm against the .tir's
/// 200 N/mm is a warning on check as on ymd, and `--strict` refuses it.
#[test]
fn an_unstated_tyre_rate_difference_is_a_warning_that_strict_refuses() {
    let reason = "tyre_rate_reason = \"Table 3.1 gives 100 N/mm; the generic .tir is not this car's tyre\"\n";
    let (_d, path) = edited(reason, "");
    let check = stderr(bin().arg("check").arg(&path), 0);
    assert!(check.contains("front.tyre_rate = 100.0 N/mm differs from the tyre file's"), "{check}");
    let ymd = stderr(bin().arg("ymd").arg(&path).args(["--format", "json"]), 0);
    for line in ymd.lines().filter(|l| l.contains("warning")) {
        assert!(check.contains(line), "check prints what ymd prints: {line}");
    }
    let strict = stderr(bin().args(["check", "--strict"]).arg(&path), 2);
    assert!(strict.contains("2 warning(s), refused by --strict"), "{strict}");
}

/// The typed track is compared with the hardpoints' contact points.
#[test]
fn a_typed_track_that_differs_from_the_hardpoints_is_warned_about() {
    let (_d, path) = edited("track = \"1.22 m\"", "track = \"1.25 m\"");
    let err = stderr(bin().args(["check", "--strict"]).arg(&path), 2);
    assert!(err.contains("front.track = 1250.0 mm differs from the hardpoints' 1220.0 mm"), "{err}");
}

/// A typed caster (the sheet's) is compared with the hardpoints' kingpin
/// axis: the FSAE car's front gives 1.40 deg (its sheet's alignment
/// section prints the same), so a typed 5 deg is a warning and --strict
/// refuses it; a typed 1.4 deg is within the 0.5 deg a gauge reads to.
#[test]
fn a_typed_caster_that_differs_from_the_hardpoints_is_warned_about() {
    let line = "corner_weight = [\"46.5 kg\", \"47.1 kg\"]";
    let (_d, path) = edited(line, &format!("{line}\ncaster = \"5 deg\""));
    let err = stderr(bin().args(["check", "--strict"]).arg(&path), 2);
    assert!(err.contains("front.sheet.caster = 5.00 deg differs from the hardpoints' 1.40 deg"), "{err}");
    let (_d, path) = edited(line, &format!("{line}\ncaster = \"1.4 deg\""));
    stderr(bin().args(["check", "--strict"]).arg(&path), 0);
}

/// A damper of 5 N s/m is valid but no car's: a warning naming the field,
/// the value and the plausible range, from check and from ride alike.
#[test]
fn an_implausible_value_is_a_warning_with_its_range() {
    warned_everywhere_and_refused_by_strict(
        "heave_damper = \"503.2 N s/m\"",
        "heave_damper = \"5 N s/m\"",
        "front.suspension.decoupled.heave_damper = 5 N s/m is outside the plausible range for a car, \
         20 N s/m to 100000 N s/m",
    );
}

/// A tyre file that does not exist: check refuses what every handling
/// command would refuse.
#[test]
fn a_missing_tyre_file_fails_check() {
    let (_d, path) = edited(
        "tyre_file = \"../tire_files/FSAE_Defaults.tir\"\ntyre_rate_reason",
        "tyre_file = \"nope.tir\"\ntyre_rate_reason",
    );
    let err = stderr(bin().arg("check").arg(&path), 2);
    assert!(err.contains("nope.tir"), "{err}");
}

/// Pad data the linkage cannot reach (150 mm of droop on a car with 25 mm
/// of travel): `adjust` refuses the setup, so `check` does too, with the
/// same reason (before, check said ok).
#[test]
fn pad_data_that_adjust_refuses_fails_check() {
    let (_d, path) = edited(
        "spring_free_length = \"63.5 mm\"      # the heave spring",
        "spring_free_length = \"63.5 mm\"\ndroop = \"150 mm\"",
    );
    let adjust = stderr(bin().arg("adjust").arg(&path), 2);
    let check = stderr(bin().arg("check").arg(&path), 2);
    assert!(check.contains("front: the linkage does not reach wheel travels -150.00 mm"), "{check}");
    let reason = adjust.trim().rsplit(": front: ").next().unwrap();
    assert!(check.contains(reason), "check says what adjust says: {adjust} / {check}");
}

/// A `bar_rate` outside the rates of the bar's positions is a rate no
/// position gives: the pad reads it as the table's end, the ride uses it as
/// typed. A warning on check and ride alike, naming both fields (before,
/// check --strict said ok and the sheet showed "position 3 (6 N/mm)" beside
/// a ride on 12 N/mm).
#[test]
fn a_bar_rate_no_bar_position_gives_is_warned_about() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string("setups/road_car_hatchback.toml").unwrap();
    let from = "rates = [\"8 N/mm\", \"10 N/mm\", \"12 N/mm\", \"14 N/mm\"]";
    assert!(text.contains(from));
    let text = text.replace(from, "rates = [\"2 N/mm\", \"4 N/mm\", \"6 N/mm\"]").replace("../tire_files/", "");
    std::fs::copy("tire_files/Sedan_Pac02Tire.tir", dir.path().join("Sedan_Pac02Tire.tir")).unwrap();
    let path = dir.path().join("setup.toml");
    std::fs::write(&path, text).unwrap();
    let expected = "front.suspension.corner.bar_rate = 12 N/mm is outside the rates of front.adjusters.bar, \
                    2 N/mm to 6 N/mm";
    let check = stderr(bin().arg("check").arg(&path), 0);
    assert!(check.contains(expected), "{check}");
    let ride = stderr(bin().arg("ride").arg(&path), 0);
    assert!(ride.contains(expected), "{ride}");
    stderr(bin().args(["check", "--strict"]).arg(&path), 2);
}

/// Likewise a damper coefficient outside the click map that makes its
/// clicks an adjuster: the FSAE front heave damper at 200 N s/m, below the
/// map's click 0 (300 N s/m, 5 % a click to click 25).
#[test]
fn a_damper_coefficient_no_click_gives_is_warned_about() {
    warned_everywhere_and_refused_by_strict(
        "heave_damper = \"503.2 N s/m\"",
        "heave_damper = \"200 N s/m\"",
        "front.suspension.decoupled.heave_damper = 200 N s/m is outside the click map of front.dampers.heave, \
         300 N s/m to ",
    );
}

/// When the pad cannot be solved, the warnings come first: a fuel load of
/// 30 t (a unit slip for kg) is named as the probable cause before the
/// pad error it leads to (before, only the pad error was printed).
#[test]
fn a_pad_failure_is_preceded_by_the_warnings_that_explain_it() {
    let (_d, path) = edited(
        "[geometry]",
        "[fuel]\nmass = \"30 t\"\nx_from_front_axle = \"0.8 m\"\ncg_height = \"0.25 m\"\n\n[geometry]",
    );
    let err = stderr(bin().arg("check").arg(&path), 2);
    let warning = err.find("fuel.mass = 30000 kg is outside the plausible range").unwrap_or_else(|| panic!("{err}"));
    let failure = err.find("compression at the static position").unwrap_or_else(|| panic!("{err}"));
    assert!(warning < failure, "{err}");
}
