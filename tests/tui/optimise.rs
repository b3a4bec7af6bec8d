//! The Optimise tab driven through `update`: run -> accept writes exactly
//! the optimiser's rounded values (checked against the optimiser called
//! directly on a problem posed by hand, not by the tab, with the steps the
//! setup file states), one undo restores the original text, discard and
//! refusals leave the setup unchanged; and the same through the binary's
//! headless script mode, against `optimize --format json`.

use setupbench::dynamics::RoadRun;
use setupbench::optimise::{
    FullCarProblem, Limits, ObjectiveWeights, Scenario, SolveStatus, SqpOptions, Step, Variable, optimise, pareto_front,
};
use setupbench::road::{FrequencyBand, RoadClass, RoadPsd};
use setupbench::setup::{EMBEDDED_DEFAULT, Setup, SetupDocument};
use setupbench::tui::{Action, App, Keymap, render_text, update};

/// The four heave elements the test leaves free (roll elements fixed: rows 1, 3, 5, 7).
const FREE: [&str; 4] = ["front_heave_spring", "front_heave_damper", "rear_heave_spring", "rear_heave_damper"];

fn app() -> App {
    let doc = SetupDocument::embedded_default().unwrap();
    let mut app = App::new(doc, None, Keymap::defaults());
    assert!(app.select_tab("Optimise"));
    // Rows: front heave spring, roll spring, heave damper, roll damper, then rear the same.
    for row in 0..8 {
        if row % 2 == 1 {
            update(&mut app, Action::NudgeUp); // fix the roll element
        }
        update(&mut app, Action::Down);
    }
    app
}

fn run(app: &mut App) {
    update(app, Action::RunOptimisation);
    app.model.worker.wait_idle();
    update(app, Action::Home); // any action: the view reads the finished result
}

/// The steps `setups/fsae_2022.toml` states, typed here from the file's
/// text: springs in 2.5 N/mm steps, dampers on a 25-click map from 300 N s/m
/// (front) or 400 N s/m (rear) at 5 % a click, each to 4 digits.
fn fsae_step(name: &str) -> Step {
    if name.ends_with("spring") {
        Step::Multiple(2500.0)
    } else {
        let c0 = if name.starts_with("front") { 300.0 } else { 400.0 };
        Step::values((0..=25).map(|k| c0 * 1.05_f64.powi(k)).collect())
    }
}

/// Whether `x` [SI] is on `name`'s catalogue: a multiple of 2.5 N/mm, or
/// within 5e-4 (4 significant digits) of a click's coefficient.
fn on_fsae_step(name: &str, x: f64) -> bool {
    if name.ends_with("spring") {
        (x / 2500.0 - (x / 2500.0).round()).abs() < 1e-9
    } else {
        let c0 = if name.starts_with("front") { 300.0 } else { 400.0 };
        (0..=25).any(|k| (x - c0 * 1.05_f64.powi(k)).abs() <= 5e-4 * x)
    }
}

/// The problem posed by hand from the CLI's documented defaults: bounds
/// 1/4..4 x setup (the optimiser's default), class C geometric mean, w = 2,
/// 60 km/h (the embedded setup names no road of its own), weights comfort
/// 1, grip 1, travel 0.2, 3 sigma of travel in the available travel (the
/// file's 25 mm), each variable on the file's steps ([`fsae_step`]).
fn hand_problem(setup: &Setup) -> FullCarProblem {
    let psd = RoadPsd::iso_class(RoadClass::C);
    let run = RoadRun { psd, band: FrequencyBand::ISO, speed: 60.0 / 3.6, length: 500.0, dx: 0.05, seed: 1 };
    FullCarProblem {
        grids: Default::default(),
        baseline: setupbench::kinematics::resolve(&setup.clone()).unwrap(),
        variables: FREE
            .iter()
            .map(|n| Variable { step: Some(fsae_step(n)), ..Variable::new(n, None, None).unwrap() })
            .collect(),
        scenarios: vec![Scenario { name: "class C 60 km/h".into(), weight: 1.0, run }],
        weights: ObjectiveWeights { comfort: 1.0, grip: 1.0, travel: 0.2 },
        limits: Limits { available_travel: (0.025, 0.025), travel_sigmas: 3.0, max_static_sag: None },
    }
}

#[test]
fn accept_writes_the_optimisers_values_as_one_undoable_step() {
    let mut app = app();
    let original = app.model.doc.text();
    let direct = optimise(&hand_problem(app.model.setup()), &SqpOptions::default(), &mut |_, _, _| {}).unwrap();
    assert_eq!(direct.status, SolveStatus::Solved);
    let (rounded, _) = direct.chosen().unwrap();
    let continuous = direct.after.clone().unwrap();
    assert_ne!(rounded, continuous, "the rounding moves the point: the test tells the two apart");

    run(&mut app);
    let screen = render_text(&app, 160, 50);
    assert!(screen.contains("Solved: a accept") && screen.contains("SQP Solved"), "{screen}");
    assert!(screen.contains(&format!("{} iterations", direct.iterations)), "{screen}");
    update(&mut app, Action::AcceptOptimisation);
    assert_eq!(app.model.undo_depth(), 1, "one undoable step");
    assert!(!app.model.message.as_ref().unwrap().error, "{:?}", app.model.message);

    // The setup file stores 10 significant digits in display units
    // (units::format_display): equal to 1e-9 relative. Each value is on
    // the file's steps, or the baseline kept exactly (it did not move).
    let base = SetupDocument::embedded_default().unwrap();
    for ((name, x), b) in FREE.iter().zip(&rounded).zip(&direct.before) {
        let got = Variable::new(name, None, None).unwrap().get(app.model.setup()).unwrap();
        assert!((got - x).abs() <= 1e-9 * x.abs(), "{name}: setup {got} vs rounded optimum {x}");
        if x == b {
            assert_eq!(got, Variable::new(name, None, None).unwrap().get(base.setup()).unwrap(), "{name} untouched");
        } else {
            assert!(on_fsae_step(name, got), "{name}: {got} is not on the file's steps");
        }
    }
    // The fixed elements kept their values.
    let roll = Variable::new("front_roll_spring", None, None).unwrap();
    assert_eq!(roll.get(app.model.setup()).unwrap(), roll.get(base.setup()).unwrap());

    update(&mut app, Action::Undo);
    assert_eq!(app.model.doc.text(), original, "one undo restores the text exactly");
    assert_eq!(app.model.doc.text(), EMBEDDED_DEFAULT);
}

#[test]
fn discard_leaves_the_setup_unchanged_and_nothing_to_accept() {
    let mut app = app();
    let original = app.model.doc.text();
    run(&mut app);
    update(&mut app, Action::DiscardOptimisation);
    assert!(app.model.message.as_ref().unwrap().text.contains("discarded"));
    update(&mut app, Action::AcceptOptimisation);
    let message = app.model.message.clone().unwrap();
    assert!(message.error && message.text.contains("nothing to accept"), "{message:?}");
    assert_eq!(app.model.doc.text(), original);
    assert_eq!(app.model.undo_depth(), 0);
}

#[test]
fn a_result_of_an_older_setup_is_not_applied() {
    let mut app = app();
    run(&mut app);
    assert!(app.model.set_field_si("front.suspension.decoupled.heave_spring", 22_000.0));
    let edited = app.model.doc.text();
    update(&mut app, Action::AcceptOptimisation);
    let message = app.model.message.clone().unwrap();
    assert!(message.error && message.text.contains("setup changed"), "{message:?}");
    assert_eq!(app.model.doc.text(), edited);
    assert_eq!(app.model.undo_depth(), 1, "only the hand edit");
}

#[test]
fn a_result_that_is_not_solved_is_refused() {
    // 5 mm of travel for 3 sigma on a class F road at 120 km/h (travel RMS
    // about 40 mm at the setup) conflicts with the ride-frequency and
    // damping-ratio bands of [targets]: the SQP ends Infeasible.
    let mut app = app();
    let original = app.model.doc.text();
    update(&mut app, Action::End); // travel row
    for _ in 0..10 {
        update(&mut app, Action::NudgeDown);
    }
    update(&mut app, Action::Up);
    update(&mut app, Action::Up);
    update(&mut app, Action::Up); // w comfort
    update(&mut app, Action::Up); // speed
    for _ in 0..6 {
        update(&mut app, Action::NudgeUp);
    }
    update(&mut app, Action::Up); // class
    for _ in 0..3 {
        update(&mut app, Action::NudgeUp);
    }
    run(&mut app);
    let screen = render_text(&app, 160, 50);
    assert!(screen.contains("5/5 mm") && screen.contains("120 km/h") && screen.contains(" F "), "{screen}");
    assert!(screen.contains("Infeasible, not Solved: cannot accept"), "{screen}");
    update(&mut app, Action::AcceptOptimisation);
    let message = app.model.message.clone().unwrap();
    assert!(message.error && message.text.contains("not Solved"), "{message:?}");
    assert_eq!(app.model.doc.text(), original);
}

/// `P` solves the comfort/grip front; `]` chooses the next point; `a`
/// writes exactly that point's values (the front computed directly on the
/// hand-posed problem) as one undoable step.
#[test]
fn a_point_of_the_front_is_accepted_as_one_undoable_step() {
    let mut app = app();
    let original = app.model.doc.text();
    let front =
        pareto_front(&hand_problem(app.model.setup()), 7, &SqpOptions::default(), &mut |_, _, _, _| {}).unwrap();
    update(&mut app, Action::RunPareto);
    app.model.worker.wait_idle();
    update(&mut app, Action::Home);
    update(&mut app, Action::NextParetoPoint); // from the middle (index 3) to index 4
    let screen = render_text(&app, 160, 50);
    assert!(screen.contains("point 5 of 7") && screen.contains("grip vs comfort"), "{screen}");
    update(&mut app, Action::AcceptOptimisation);
    assert_eq!(app.model.undo_depth(), 1, "one undoable step");
    let (rounded, _) = front[4].outcome.chosen().unwrap();
    // 10 significant digits in the file: 1e-9 relative; on the steps or untouched.
    for ((name, x), b) in FREE.iter().zip(&rounded).zip(&front[4].outcome.before) {
        let got = Variable::new(name, None, None).unwrap().get(app.model.setup()).unwrap();
        assert!((got - x).abs() <= 1e-9 * x.abs(), "{name}: setup {got} vs front's rounded {x}");
        assert!(x == b || on_fsae_step(name, got), "{name}: {got} is not on the file's steps");
    }
    update(&mut app, Action::Undo);
    assert_eq!(app.model.doc.text(), original);
}

/// The entries of the list at dotted `path` of a setup's TOML text [SI],
/// read with the units module's parser (not through the setup model).
fn listed(text: &str, path: &str, dimension: setupbench::units::Dimension) -> Vec<f64> {
    let doc: toml::Table = toml::from_str(text).unwrap();
    let mut item = &toml::Value::Table(doc);
    for key in path.split('.') {
        item = &item[key];
    }
    let list = item.as_array().unwrap_or_else(|| panic!("{path} is not a list"));
    list.iter().map(|v| setupbench::units::parse(v.as_str().unwrap(), dimension).unwrap()).collect()
}

/// Headless `tui --script` on the club single-seater (corner layout, listed
/// spring catalogues and click maps): `r`, `a`, `ctrl-s` write the rounded
/// optimum. Each saved value is the `after` of `optimize FILE --format
/// json` (the tab poses the CLI's defaults), the moved springs and dampers
/// are entries of the file's own lists (read from its TOML here) and the
/// bars sit on 2 % steps; the unmoved keep their text.
#[test]
fn a_script_run_and_accept_saves_the_rounded_optimum_on_the_setups_steps() {
    use setupbench::units::Dimension;
    let dir = tempfile::tempdir().unwrap();
    let setup = dir.path().join("club.toml");
    let shipped = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("setups/club_single_seater.toml");
    std::fs::copy(&shipped, &setup).unwrap();
    let original = std::fs::read_to_string(&setup).unwrap();
    let cli = assert_cmd::Command::cargo_bin("setupbench")
        .unwrap()
        .args(["optimize", shipped.to_str().unwrap(), "--format", "json", "--verify", "0"])
        .output()
        .unwrap();
    assert!(cli.status.success(), "{}", String::from_utf8_lossy(&cli.stderr));
    let json: serde_json::Value = serde_json::from_slice(&cli.stdout).unwrap();
    assert_eq!(json["status"], "solved", "{}", json["catalogue"]);
    let script = dir.path().join("optimise.script");
    std::fs::write(
        &script,
        "tab Optimise\nkey r\nassert-contains Solved: a accept\nassert-contains rounded\ndump run\nkey a\n\
         assert-contains optimiser result\nkey ctrl-s\nassert-contains saved\nkey q\n",
    )
    .unwrap();
    let run = assert_cmd::Command::cargo_bin("setupbench")
        .unwrap()
        .arg("tui")
        .arg(&setup)
        .arg("--script")
        .arg(&script)
        .args(["--size", "160x50", "--dump", "-"])
        .output()
        .unwrap();
    assert!(run.status.success(), "{}\n{}", String::from_utf8_lossy(&run.stdout), String::from_utf8_lossy(&run.stderr));
    let saved = setupbench::setup::load_setup(&setup).unwrap();
    let saved_text = std::fs::read_to_string(&setup).unwrap();
    let springs = |axle: &str| listed(&original, &format!("{axle}.spring_catalogue.rates"), Dimension::Stiffness);
    let clicks =
        |axle: &str| listed(&original, &format!("{axle}.dampers.corner.click_map.coefficients"), Dimension::Damping);
    let mut moved = 0;
    for (name, v) in json["variables"].as_object().unwrap() {
        let (before, after) = (v["before"].as_f64().unwrap(), v["after"].as_f64().unwrap());
        let got = Variable::new(name, None, None).unwrap().get(&saved).unwrap();
        // The file keeps 10 significant digits of 4-digit values: 1e-9 relative.
        assert!((got - after).abs() <= 1e-9 * after, "{name}: saved {got}, optimize says {after}");
        if after == before {
            continue;
        }
        moved += 1;
        let axle = if name.starts_with("front") { "front" } else { "rear" };
        let on_step = match name.rsplit('_').next().unwrap() {
            "spring" => springs(axle).iter().any(|r| (r - got).abs() <= 1e-9 * got),
            "damper" => clicks(axle).iter().any(|c| (c - got).abs() <= 1e-9 * got),
            // 2 % steps about the baseline, to 4 digits (5e-4: 0.03 of a step).
            _ => {
                let k = (got / before).ln() / 1.02_f64.ln();
                (k - k.round()).abs() <= 0.03
            }
        };
        assert!(on_step, "{name}: {got} is not on the setup's steps");
    }
    assert!(moved > 0, "the run moved nothing: the test would not tell rounding from none");
    assert_eq!(saved_text.lines().count(), original.lines().count(), "comments and layout kept");
}
