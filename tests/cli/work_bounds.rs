//! Inputs that set the size of the work are refused (exit 2, saying the
//! size and the bound) before anything is allocated, instead of running for
//! hours or aborting on a failed allocation (docs/cli.md, "Bounds").

use std::fs;

use crate::binary::setupbench;

/// The run's stderr, after checking it exited 2 (and so did not hang,
/// abort or panic).
fn refused(args: &[&str]) -> String {
    let out = setupbench().args(args).timeout(std::time::Duration::from_secs(60)).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    stderr
}

#[test]
fn a_crawling_speed_is_refused_by_the_time_step_bound() {
    // 500 m at 1e-12 m/s is 5e14 s of driving: about 1e17 steps.
    for speed in ["1e-12 m/s", "1e-300 m/s"] {
        let e = refused(&["simulate", "setups/fsae_2022.toml", "--speed", speed]);
        assert!(e.contains("time steps") && e.contains("more than the 5000000 allowed"), "{e}");
        assert!(e.contains("raise the speed"), "says what to change: {e}");
    }
}

#[test]
fn an_absurd_tyre_rate_is_refused_by_the_time_step_bound_not_an_allocation() {
    let dir = tempfile::tempdir().unwrap();
    let text = fs::read_to_string("setups/fsae_2022.toml").unwrap();
    let with_rate = |rate: &str| {
        let stiff = text.replacen("tyre_rate = \"100 N/mm\"", &format!("tyre_rate = \"{rate}\""), 1);
        assert_ne!(stiff, text);
        let setup = dir.path().join("stiff.toml");
        fs::write(&setup, stiff).unwrap();
        setup.to_str().unwrap().to_string()
    };
    // 1e23 N/mm is past anything a vehicle has (a thousand times the
    // plausible 2000 N/mm): refused at the input, before any work is sized.
    let e = refused(&["simulate", &with_rate("1e23 N/mm")]);
    assert!(e.contains("front.tyre_rate") && e.contains("outside what any vehicle has"), "{e}");
    // 2e6 N/mm, the largest possible, puts the wheel hop near 2 kHz, so the
    // step (a twentieth of its period) is about 2.3e-5 s: 1.3e7 steps over
    // 5 km at 60 km/h.
    let e = refused(&["simulate", &with_rate("2e6 N/mm"), "--length", "5km"]);
    assert!(e.contains("time steps") && e.contains("highest mode") && e.contains("tyre rate"), "{e}");
    // The time series is written as the run goes: a run refused leaves no
    // file, and an existing one (replaced only by --force) untouched.
    let series = dir.path().join("series.csv");
    let series_arg = series.to_str().unwrap();
    refused(&["simulate", &with_rate("2e6 N/mm"), "--length", "5km", "--time-series", series_arg]);
    assert!(!series.exists());
    fs::write(&series, "earlier run\n").unwrap();
    refused(&["simulate", &with_rate("2e6 N/mm"), "--length", "5km", "--time-series", series_arg, "--force"]);
    assert_eq!(fs::read_to_string(&series).unwrap(), "earlier run\n");
    assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 2, "a temporary file was left");
}

/// The time series is the first run's; a later run of a scenario that is
/// refused leaves no file either (the first run is made last, its file
/// saved only once every other run has succeeded).
#[test]
fn a_refused_later_run_of_a_scenario_leaves_no_time_series() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("two.toml");
    let text = "length = \"100 m\"\n\n[[road]]\nname = \"fine\"\nclass = \"C\"\nspeed = \"60 km/h\"\n\n\
                [[road]]\nname = \"crawl\"\nclass = \"C\"\nspeed = \"1e-12 m/s\"\n";
    fs::write(&scenario, text).unwrap();
    let series = dir.path().join("series.csv");
    let e = refused(&[
        "simulate",
        "setups/fsae_2022.toml",
        "--scenario",
        scenario.to_str().unwrap(),
        "--time-series",
        series.to_str().unwrap(),
    ]);
    assert!(e.contains("time steps"), "{e}");
    assert!(!series.exists());
    assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 1, "a temporary file was left");
}

#[test]
fn a_fine_road_spacing_on_the_default_length_is_refused_by_the_time_step_bound() {
    // 500 m at 60 km/h is 30 s; a 0.1 mm spacing sets the step to 6e-6 s:
    // 5e6 steps and more.
    let e = refused(&["simulate", "setups/fsae_2022.toml", "--dx", "1e-4m", "--length", "1km"]);
    assert!(e.contains("time steps"), "{e}");
}

#[test]
fn too_many_response_points_are_refused() {
    let e = refused(&["response", "setups/fsae_2022.toml", "--points", "99999999"]);
    assert!(e.contains("--points would be 99999999, more than the 100000 allowed"), "{e}");
    let e = refused(&["response", "setups/fsae_2022.toml", "--frequencies", "0.5:inf"]);
    assert!(e.contains("--frequencies"), "{e}");
}

/// The longest run of digits in `text`.
fn longest_digit_run(text: &str) -> usize {
    text.split(|c: char| !c.is_ascii_digit()).map(str::len).max().unwrap_or(0)
}

/// An absurd value is named in short form (`1e303`), not as the hundreds of
/// digits `{}` and `{:.0}` print for it: a crawling speed's step count and
/// duration, a damping ratio of 1e300, a .tir slip-angle limit of 1e30.
#[test]
fn absurd_values_are_named_in_short_form_not_hundreds_of_digits() {
    let dir = tempfile::tempdir().unwrap();
    let tir = fs::read_to_string("tire_files/FSAE_Defaults.tir").unwrap();
    let inverted = tir.lines().map(|l| if l.starts_with("ALPMIN") { "ALPMIN = 1e30" } else { l }).collect::<Vec<_>>();
    let tir_path = dir.path().join("inverted.tir");
    fs::write(&tir_path, inverted.join("\n")).unwrap();
    let tir_path = tir_path.to_str().unwrap();
    let fit = ["damper", "setups/fsae_2022.toml", "--fit", "setups/dyno/example_damper.csv", "--zeta", "1e300"];
    for (args, named) in [
        (&["simulate", "setups/fsae_2022.toml", "--speed", "1e-300 km/h"][..], "more than the 5000000 allowed"),
        (&fit[..], "1e300"),
        (&["tyre", "--info", tir_path][..], "1e30 rad"),
    ] {
        let e = refused(args);
        assert!(e.contains(named), "{args:?}: {e}");
        assert!(longest_digit_run(&e) <= 20, "{args:?}: a number in short form: {e}");
    }
}
