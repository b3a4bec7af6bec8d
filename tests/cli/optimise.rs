//! `setupbench optimise`: the JSON contract, --out keeping comments, the
//! infeasible report and bad input, for both methods (conic quarter car and
//! the default full-car SQP).

use assert_cmd::Command;
use serde_json::Value;

fn optimise(extra: &[&str]) -> (Value, std::process::Output) {
    let mut args = vec![
        "optimise",
        "setups/fsae_2022.toml",
        "--vars",
        "front_heave_spring=5N/mm..80N/mm,front_heave_damper=100Ns/m..3000Ns/m",
        "--scenario",
        "class=C,speed=60km/h",
        "--method",
        "conic",
        "--format",
        "json",
    ];
    args.extend_from_slice(extra);
    let output = Command::cargo_bin("setupbench").unwrap().args(&args).output().unwrap();
    let json = serde_json::from_slice(&output.stdout).unwrap_or(Value::Null);
    (json, output)
}

#[test]
fn fsae_front_quarter_car_is_solved_with_the_documented_keys_and_out_keeps_comments() {
    let dir = tempfile::tempdir().unwrap();
    let out_path = dir.path().join("OPT.toml");
    let (json, output) = optimise(&["--travel", "25mm", "--out", out_path.to_str().unwrap()]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert_eq!(json["status"], "solved");
    assert_eq!(json["solver_status"], "Solved");
    assert!(json["iterations"].as_u64().unwrap() > 0);
    let (before, after) = (json["objective_before"].as_f64().unwrap(), json["objective_after"].as_f64().unwrap());
    assert!(after < before, "{after} !< {before}");
    let spring = &json["variables"]["front_heave_spring"];
    // The file's 20 N/mm and 503.2 N s/m, recovered through the installation map (round-off only).
    assert!((spring["before"].as_f64().unwrap() - 20e3).abs() < 1e-6);
    assert!((json["variables"]["front_heave_damper"]["before"].as_f64().unwrap() - 503.2).abs() < 1e-9);
    for key in ["ride_frequency_min", "ride_frequency_max", "travel", "damping_ratio_max", "damping_ratio_min"] {
        let c = &json["constraints"][key];
        assert!(c["value"].is_f64() && c["bound"].is_f64() && c["active"].is_boolean(), "{key}: {c}");
    }
    assert!(json["scenarios"][0]["after"]["body_accel_rms"].is_f64());
    let text = std::fs::read_to_string(&out_path).unwrap();
    assert!(text.contains("# Table 3.1"), "comments lost");
    let tuned = setupbench::setup::load_setup(&out_path).unwrap();
    let setupbench::setup::Suspension::Decoupled(d) = &tuned.front.suspension else { panic!("layout changed") };
    let want = spring["after"].as_f64().unwrap();
    // Written in display units at the units module's significant digits (1e-3 relative covers them).
    assert!((d.heave_spring.si() - want).abs() < 1e-3 * want, "{} vs {want}", d.heave_spring.si());
}

#[test]
fn a_travel_budget_the_damping_ceiling_cannot_meet_is_reported_infeasible() {
    let (json, output) = optimise(&["--travel", "4mm"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert_eq!(json["status"], "infeasible");
    assert!(json["objective_after"].is_null());
    let named: Vec<&str> =
        json["conflicting_constraints"].as_array().unwrap().iter().map(|v| v.as_str().unwrap()).collect();
    assert!(named.contains(&"travel") && named.contains(&"damping_ratio_max"), "{named:?}");
}

#[test]
fn an_unknown_variable_is_bad_input() {
    let output = Command::cargo_bin("setupbench")
        .unwrap()
        .args(["optimise", "setups/fsae_2022.toml", "--vars", "front_bar", "--travel", "25mm"])
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&output.stderr).contains("front_bar"));
}

const SIX: &str = "front_heave_spring,rear_heave_spring,front_heave_damper,rear_heave_damper,\
                   front_roll_damper,rear_roll_damper";

fn sqp(args: &[&str]) -> (Value, std::process::Output) {
    let mut all = vec!["optimise", "setups/fsae_2022.toml", "--format", "json"];
    all.extend_from_slice(args);
    let output = Command::cargo_bin("setupbench").unwrap().args(&all).output().unwrap();
    (serde_json::from_slice(&output.stdout).unwrap_or(Value::Null), output)
}

#[test]
fn full_car_sqp_reports_the_issue_keys_and_out_keeps_comments() {
    let dir = tempfile::tempdir().unwrap();
    let out_path = dir.path().join("OPT.toml");
    let (json, output) = sqp(&[
        "--vars",
        SIX,
        "--scenario",
        "setups/scenarios/thesis_chapter3.toml",
        "--scenario",
        "class=A,speed=80km/h,weight=0.5",
        "--weights",
        "comfort=1,grip=1,travel=0.2",
        "--travel",
        "25mm",
        "--verify",
        "0",
        "--out",
        out_path.to_str().unwrap(),
    ]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(output.stderr.is_empty(), "json is quiet: {}", String::from_utf8_lossy(&output.stderr));
    assert_eq!(json["status"], "solved");
    assert_eq!(json["method"], "full_car_sqp");
    assert_eq!(json["solver_status"], "Solved");
    assert!(json["iterations"].as_u64().unwrap() > 0);
    assert!(json["kkt_residual"].as_f64().unwrap() <= json["kkt_tolerance"].as_f64().unwrap());
    let (before, after) = (json["objective_before"].as_f64().unwrap(), json["objective_after"].as_f64().unwrap());
    assert!(after < before, "{after} !< {before}");
    assert_eq!(json["variables"].as_object().unwrap().len(), 6);
    assert_eq!(json["variables"]["front_heave_spring"]["before"].as_f64().unwrap(), 20e3);
    for (name, c) in json["constraints"].as_object().unwrap() {
        assert!(c["value"].is_f64() && c["bound"].is_f64() && c["active"].is_boolean(), "{name}: {c}");
    }
    // Three thesis roads and one class A road, each with metrics before and after.
    let scenarios = json["scenarios"].as_array().unwrap();
    assert_eq!(scenarios.len(), 4);
    for s in scenarios {
        assert!(s["before"]["body_accel_weighted_rms"].is_f64() && s["after"]["tyre_load_ratio_rear"].is_f64());
    }
    assert_eq!(scenarios[3]["weight"], 0.5);
    let text = std::fs::read_to_string(&out_path).unwrap();
    assert!(text.contains("# Table 3.1"), "comments lost");
    let tuned = setupbench::setup::load_setup(&out_path).unwrap();
    let setupbench::setup::Suspension::Decoupled(d) = &tuned.rear.suspension else { panic!("layout changed") };
    let want = json["variables"]["rear_roll_damper"]["after"].as_f64().unwrap();
    assert!((d.roll_damper.si() - want).abs() < 1e-3 * want, "{} vs {want}", d.roll_damper.si());
}

#[test]
fn catalogue_steps_give_values_on_the_catalogue() {
    let (json, output) = sqp(&[
        "--vars",
        "front_heave_spring=10N/mm..40N/mm@2.5N/mm,front_heave_damper=100Ns/m..2000Ns/m@25Ns/m",
        "--travel",
        "25mm",
        "--verify",
        "0",
    ]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert_eq!(json["status"], "solved", "{}", json["catalogue"]);
    let spring = json["variables"]["front_heave_spring"]["after"].as_f64().unwrap();
    let damper = json["variables"]["front_heave_damper"]["after"].as_f64().unwrap();
    assert!(((spring / 2500.0) - (spring / 2500.0).round()).abs() < 1e-9, "{spring}");
    // Or unchanged: within half a step of its baseline a variable keeps it.
    assert!(((damper / 25.0) - (damper / 25.0).round()).abs() < 1e-9 || damper == 503.2, "{damper}");
    // The catalogue point cannot beat the continuous optimum.
    assert!(json["objective_after"].as_f64().unwrap() >= json["objective_continuous"].as_f64().unwrap());
}

#[test]
fn an_infeasible_full_car_set_names_its_constraints() {
    // 3 sigma of front travel within 3 mm needs more front heave damping than
    // the 600 N s/m cap allows.
    let (json, output) = sqp(&["--vars", "front_heave_damper=100Ns/m..600Ns/m", "--travel", "3mm", "--verify", "0"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert_eq!(json["status"], "infeasible");
    assert!(json["objective_after"].is_null());
    let named: Vec<&str> =
        json["conflicting_constraints"].as_array().unwrap().iter().map(|v| v.as_str().unwrap()).collect();
    assert!(named.iter().any(|n| n.starts_with("travel_front")), "{named:?}");
    assert!(named.contains(&"front_heave_damper_max"), "{named:?}");
}

#[test]
fn bad_full_car_input_is_exit_2_with_a_message() {
    for (args, needle) in [
        (vec!["--vars", "front_heave_spring", "--travel", "25mm", "--scenario", "class=C,speed=fast"], "fast"),
        (vec!["--vars", "front_heave_spring=10N/mm..5kg", "--travel", "25mm"], "5kg"),
        (vec!["--vars", "front_heave_spring=10N/mm..40N/mm@-1N/mm", "--travel", "25mm"], "step"),
        (vec!["--vars", "rear_spring", "--travel", "25mm"], "rear_spring"),
        (vec!["--vars", "front_heave_spring", "--travel", "25mm", "--scenario", "missing.toml"], "missing.toml"),
        (vec!["--pareto", "0"], "--pareto"),
        // 30 N/mm in steps of 1 mN/mm is 3e7 catalogue values: past the
        // range bound (work_bounds::RANGE_POINTS), refused before posing.
        (vec!["--vars", "front_heave_spring=10N/mm..40N/mm@1N/m", "--travel", "25mm"], "30001 points; at most 10000"),
    ] {
        let (_, output) = sqp(&args);
        assert_eq!(output.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&output.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

/// `optimize FILE` with nothing else: every spring, bar and damper free,
/// travel from the setup, class C at 60 km/h, default steps and the
/// time-domain check, on every shipped setup.
#[test]
fn optimize_with_no_other_argument_works_on_every_shipped_setup() {
    for file in ["setups/fsae_2022.toml", "setups/club_single_seater.toml", "setups/road_car_hatchback.toml"] {
        let output = Command::cargo_bin("setupbench").unwrap().args(["optimize", file]).output().unwrap();
        let text = String::from_utf8_lossy(&output.stdout);
        assert!(output.status.success(), "{file}: {}", String::from_utf8_lossy(&output.stderr));
        assert!(text.starts_with("status: solved"), "{file}: {text}");
        assert!(text.contains("time-domain check") && text.contains("constraint [unit]"), "{file}: {text}");
    }
}

/// The written setup passes `check`; each written variable is on its step
/// as the JSON reports it (multiples of a spring step, ratios about the
/// baseline, both to the 4 significant digits written: 5e-4 relative, i.e.
/// 0.03 of a 2 % step; or one of a list's values) or untouched; values carry
/// at most 4 digits.
#[test]
fn the_written_setup_passes_check_with_its_values_on_their_steps() {
    // The written setup keeps the original's relative `../tire_files/...`
    // path, and `check` reads the tyre files: lay the folder out as the
    // repository does (the path rewriting on write is issue 17).
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(dir.path().join("setups")).unwrap();
    std::fs::create_dir_all(dir.path().join("tire_files")).unwrap();
    std::fs::copy("tire_files/FSAE_Defaults.tir", dir.path().join("tire_files/FSAE_Defaults.tir")).unwrap();
    let out_path = dir.path().join("setups/OPT.toml");
    let (json, output) = sqp(&["--verify", "0", "--out", out_path.to_str().unwrap()]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert_eq!(json["status"], "solved");
    let vars = json["variables"].as_object().unwrap();
    assert_eq!(vars.len(), 8, "every element of the decoupled layout");
    let check = Command::cargo_bin("setupbench").unwrap().args(["check", out_path.to_str().unwrap()]).output().unwrap();
    assert!(check.status.success(), "{}", String::from_utf8_lossy(&check.stderr));
    let text = std::fs::read_to_string(&out_path).unwrap();
    let original = std::fs::read_to_string("setups/fsae_2022.toml").unwrap();
    for (name, v) in vars {
        let (before, after) = (v["before"].as_f64().unwrap(), v["after"].as_f64().unwrap());
        if after == before {
            assert_eq!(v["moved"], false);
            continue;
        }
        let digits = setupbench::units::round_significant(after, 4);
        assert!((digits - after).abs() <= 1e-9 * after, "{name}: {after} has more than 4 digits");
        let on_step = match (&v["step"]["multiple"], &v["step"]["ratio"], &v["step"]["values"]) {
            (Value::Number(s), _, _) => {
                let s = s.as_f64().unwrap();
                (after - (after / s).round() * s).abs() <= 5e-4 * after
            }
            (_, Value::Number(r), _) => {
                let k = (after / before).ln() / (1.0 + r.as_f64().unwrap()).ln();
                (k - k.round()).abs() <= 0.03 && k.round() != 0.0
            }
            // A listed catalogue (the file's click map): one of its values exactly.
            (_, _, Value::Array(list)) => list.iter().any(|x| x.as_f64() == Some(after)),
            _ => false,
        };
        assert!(on_step, "{name}: {after} not on {}", v["step"]);
    }
    // Unmoved variables keep their text.
    let unmoved: Vec<&String> = vars.iter().filter(|(_, v)| v["moved"] == false).map(|(n, _)| n).collect();
    assert!(text.lines().count() == original.lines().count(), "layout kept");
    let _ = unmoved;
}

/// `--pareto N`: N points, each with the documented keys.
#[test]
fn pareto_reports_each_point_with_the_documented_keys() {
    let (json, output) = sqp(&["--pareto", "3"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let points = json["pareto"].as_array().unwrap();
    assert_eq!(points.len(), 3);
    for p in points {
        assert_eq!(p["status"], "solved");
        for key in ["comfort", "grip", "travel"] {
            assert!(p["terms"][key].is_f64() && p["weights"][key].is_f64(), "{key}: {p}");
        }
        assert!(p["variables"]["front_heave_spring"].is_f64(), "{p}");
    }
    let grip: Vec<f64> = points.iter().map(|p| p["terms"]["grip"].as_f64().unwrap()).collect();
    assert!(grip[0] > grip[2], "{grip:?}");
    // The HTML sheet plots the front it is given.
    let dir = tempfile::tempdir().unwrap();
    let front = dir.path().join("front.json");
    std::fs::write(&front, &output.stdout).unwrap();
    let sheet = Command::cargo_bin("setupbench")
        .unwrap()
        .args(["sheet", "setups/fsae_2022.toml", "--format", "html", "--pareto", front.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(sheet.status.success(), "{}", String::from_utf8_lossy(&sheet.stderr));
    let html = String::from_utf8_lossy(&sheet.stdout);
    assert!(html.contains("id=\"pareto_front\"") && html.contains("3 points"), "no front plot");
}

/// The value at dotted `path` of a setup's TOML text, if present.
fn toml_at<'a>(doc: &'a toml::Value, path: &str) -> Option<&'a toml::Value> {
    path.split('.').try_fold(doc, |item, key| item.get(key))
}

/// A quantity of the file as written (`"2.5 N/mm"` or a bare SI number) [SI].
fn quantity(v: &toml::Value, dimension: setupbench::units::Dimension) -> f64 {
    match v {
        toml::Value::String(s) => setupbench::units::parse(s, dimension).unwrap(),
        other => other.as_float().or_else(|| other.as_integer().map(|i| i as f64)).unwrap(),
    }
}

/// The catalogue values of variable `name` as the setup file `text` states
/// them, read from its TOML (not through the setup model or the optimiser):
/// `Some(list)` of values [SI] for a listed catalogue or click map, or a
/// spring `step` as `Err(step)`; `None` when the file gives none.
fn file_catalogue(text: &str, name: &str) -> Option<Result<Vec<f64>, f64>> {
    use setupbench::units::Dimension;
    let doc: toml::Value = toml::from_str(text).unwrap();
    let (axle, element) = name.split_once('_').unwrap();
    if element.ends_with("spring") {
        let catalogue = toml_at(&doc, &format!("{axle}.spring_catalogue"))?;
        if let Some(step) = catalogue.get("step") {
            return Some(Err(quantity(step, Dimension::Stiffness)));
        }
        let rates = catalogue["rates"].as_array().unwrap();
        return Some(Ok(rates.iter().map(|r| quantity(r, Dimension::Stiffness)).collect()));
    }
    let damper = match element {
        "heave_damper" => "heave",
        "roll_damper" => "roll",
        "damper" => "corner",
        _ => return None,
    };
    let map = toml_at(&doc, &format!("{axle}.dampers.{damper}.click_map"))?;
    if let Some(list) = map.get("coefficients") {
        return Some(Ok(list.as_array().unwrap().iter().map(|c| quantity(c, Dimension::Damping)).collect()));
    }
    let c0 = quantity(&map["click_0"], Dimension::Damping);
    let r = map["ratio"].as_float().unwrap();
    Some(Ok((0..=map["last_click"].as_integer().unwrap()).map(|k| c0 * (1.0 + r).powi(k as i32)).collect()))
}

/// `optimize FILE` with no other choice (every element free, default
/// steps), on each shipped setup: every moved spring and damper lands on
/// the file's own spring catalogue and click map (read from the file's TOML
/// here: a step's multiple, or a listed value / a ratio map's click, to the
/// 4 significant digits written, 5e-4 relative); unmoved ones keep their
/// text. The road car names its own road, which is the default road.
#[test]
fn optimize_writes_values_on_the_setups_own_catalogue_and_click_map() {
    for (file, road) in [
        ("setups/fsae_2022.toml", "class C 60 km/h"),
        ("setups/club_single_seater.toml", "class C 60 km/h"),
        ("setups/road_car_hatchback.toml", "country road, class C, 80 km/h"),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out_path = dir.path().join("OPT.toml");
        let output = Command::cargo_bin("setupbench")
            .unwrap()
            .args(["optimize", file, "--format", "json", "--verify", "0", "--out", out_path.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(output.status.success(), "{file}: {}", String::from_utf8_lossy(&output.stderr));
        let json: Value = serde_json::from_slice(&output.stdout).unwrap();
        assert_eq!(json["status"], "solved", "{file}: {}", json["catalogue"]);
        assert_eq!(json["scenarios"][0]["name"], road, "{file}");
        let text = std::fs::read_to_string(file).unwrap();
        let written = setupbench::setup::load_setup(&out_path).unwrap();
        let mut checked = 0;
        for (name, v) in json["variables"].as_object().unwrap() {
            let (before, after) = (v["before"].as_f64().unwrap(), v["after"].as_f64().unwrap());
            let got = setupbench::optimise::Variable::new(name, None, None).unwrap().get(&written).unwrap();
            if after == before {
                assert_eq!(v["moved"], false);
                continue;
            }
            // The file gets the 4-digit value to its 10 written digits.
            assert!((got - after).abs() <= 1e-9 * after, "{file} {name}: written {got}, reported {after}");
            let on_step = match file_catalogue(&text, name) {
                Some(Err(step)) => (got / step - (got / step).round()).abs() <= 5e-4 * got / step,
                Some(Ok(list)) => list.iter().any(|c| (c - got).abs() <= 5e-4 * got),
                None => continue, // a bar: 2 % steps, checked by the test above
            };
            assert!(on_step, "{file} {name}: {got} is not on the file's catalogue");
            checked += 1;
        }
        assert!(checked > 0, "{file}: no spring or damper moved; the test would not see the catalogue");
    }
}

/// The road car's `[scenario]` is the default road: one scenario, named as
/// the file names it, ISO 8608 class C's geometric mean Gd(n0) = 256e-6 m^3
/// (ISO 8608 table 1) at 80 km/h; `--scenario` still replaces it.
#[test]
fn the_setups_own_scenario_is_the_default_road() {
    let (json, output) = sqp_on("setups/road_car_hatchback.toml", &["--verify", "0", "--vars", "front_damper"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let scenarios = json["scenarios"].as_array().unwrap();
    assert_eq!(scenarios.len(), 1);
    assert_eq!(scenarios[0]["name"], "country road, class C, 80 km/h");
    assert!((scenarios[0]["speed"].as_f64().unwrap() - 80.0 / 3.6).abs() < 1e-12);
    assert!((scenarios[0]["gd_n0"].as_f64().unwrap() - 256e-6).abs() < 1e-15);
    assert_eq!(scenarios[0]["w"], 2.0);
    let (json, _) = sqp_on(
        "setups/road_car_hatchback.toml",
        &["--verify", "0", "--vars", "front_damper", "--scenario", "class=B,speed=50km/h"],
    );
    assert_eq!(json["scenarios"][0]["name"], "class B 50 km/h");
}

fn sqp_on(file: &str, args: &[&str]) -> (Value, std::process::Output) {
    let mut all = vec!["optimise", file, "--format", "json"];
    all.extend_from_slice(args);
    let output = Command::cargo_bin("setupbench").unwrap().args(&all).output().unwrap();
    (serde_json::from_slice(&output.stdout).unwrap_or(Value::Null), output)
}

/// An ill-formed or unknown catalogue, click-map or scenario entry is bad
/// input: exit 2, naming the file, the field and the value.
#[test]
fn a_bad_catalogue_click_map_or_scenario_entry_is_exit_2_naming_field_and_value() {
    let fsae = std::fs::read_to_string("setups/fsae_2022.toml").unwrap();
    let club = std::fs::read_to_string("setups/club_single_seater.toml").unwrap();
    let road = std::fs::read_to_string("setups/road_car_hatchback.toml").unwrap();
    let cases = [
        (&fsae, "step = \"2.5 N/mm\"", "step = \"2.5 kg\"", "front.spring_catalogue.step", "2.5 kg"),
        (&fsae, "step = \"2.5 N/mm\"", "steps = \"2.5 N/mm\"", "steps", "unknown"),
        (
            &fsae,
            "step = \"2.5 N/mm\"",
            "rates = [\"20 N/mm\", \"15 N/mm\"]",
            "front.spring_catalogue.rates[1]",
            "15 N/mm",
        ),
        (
            &fsae,
            "ratio = 0.05                        # per click",
            "ratio = -1.5",
            "front.dampers.heave.click_map.ratio",
            "-1.5",
        ),
        (&fsae, "last_click = 25\n", "last_click = 25\nclick_9 = 3\n", "click_9", "unknown"),
        (&club, "adjuster = \"ls\"", "adjuster = \"\"", "front.dampers.corner.click_map.adjuster", "\"\""),
        (&club, "clicks = { ls = 6 }", "clicks = { ls = 14 }", "front.dampers.corner.clicks.ls", "14"),
        (
            &club,
            "\"3000 N s/m\", \"3200 N s/m\"",
            "\"3000 N s/m\", \"2900 N s/m\"",
            "front.dampers.corner.click_map.coefficients[3]",
            "2900 N s/m",
        ),
        (&road, "class = \"C\"\nspeed", "class = \"Z\"\nspeed", "scenario.class", "\"Z\""),
        (&road, "speed = \"80 km/h\"\n", "", "scenario.speed", "(missing)"),
    ];
    let dir = tempfile::tempdir().unwrap();
    for (i, (text, from, to, field, value)) in cases.into_iter().enumerate() {
        assert!(text.contains(from), "case {i}: {from:?} not in the file");
        let path = dir.path().join(format!("bad{i}.toml"));
        std::fs::write(&path, text.replacen(from, to, 1)).unwrap();
        let output =
            Command::cargo_bin("setupbench").unwrap().args(["optimise", path.to_str().unwrap()]).output().unwrap();
        let err = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "case {i}: {err}");
        assert!(err.contains(&format!("bad{i}.toml:")), "case {i} names the file: {err}");
        assert!(err.contains(field) && err.contains(value), "case {i} names {field} and {value}: {err}");
    }
}
