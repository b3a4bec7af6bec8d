//! The Optimise tab driven through `update`: run -> accept writes exactly
//! the optimiser's `after` values (checked against the optimiser called
//! directly on a problem posed by hand, not by the tab), one undo restores
//! the original text, discard and refusals leave the setup unchanged.

use setupbench::dynamics::scenario::RoadRun;
use setupbench::optimise::pareto::pareto_front;
use setupbench::optimise::sqp::SqpOptions;
use setupbench::optimise::{FullCarProblem, Limits, ObjectiveWeights, Scenario, SolveStatus, Variable, optimise};
use setupbench::road::{ClassLevel, FrequencyBand, RoadClass, RoadPsd};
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

/// The problem posed by hand from the CLI's documented defaults: bounds
/// 1/4..4 x setup (the optimiser's default), class C geometric mean, w = 2,
/// 60 km/h, weights comfort 1, grip 1, travel 0.2, 3 sigma of travel in the
/// available travel (the embedded setup has no bump stops: the tab's 25 mm).
fn hand_problem(setup: &Setup) -> FullCarProblem {
    let psd = RoadPsd::from_class(RoadClass::C, ClassLevel::GeometricMean, 2.0).unwrap();
    let run = RoadRun { psd, band: FrequencyBand::ISO, speed: 60.0 / 3.6, length: 500.0, dx: 0.05, seed: 1 };
    FullCarProblem {
        baseline: setupbench::kinematics::resolve(&setup.clone()).unwrap(),
        variables: FREE.iter().map(|n| Variable::new(n, None, None).unwrap()).collect(),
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
    let after = direct.after.clone().unwrap();

    run(&mut app);
    let screen = render_text(&app, 160, 50);
    assert!(screen.contains("Solved: a accept") && screen.contains("SQP Solved"), "{screen}");
    assert!(screen.contains(&format!("{} iterations", direct.iterations)), "{screen}");
    update(&mut app, Action::AcceptOptimisation);
    assert_eq!(app.model.undo_depth(), 1, "one undoable step");
    assert!(!app.model.message.as_ref().unwrap().error, "{:?}", app.model.message);

    // The setup file stores 10 significant digits in display units
    // (units::format_display): equal to 1e-9 relative.
    for (name, x) in FREE.iter().zip(&after) {
        let got = Variable::new(name, None, None).unwrap().get(app.model.setup()).unwrap();
        assert!((got - x).abs() <= 1e-9 * x.abs(), "{name}: setup {got} vs optimiser {x}");
    }
    // The fixed elements kept their values.
    let roll = Variable::new("front_roll_spring", None, None).unwrap();
    let base = SetupDocument::embedded_default().unwrap();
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
    let after = front[4].outcome.after.clone().unwrap();
    // 10 significant digits in the file: 1e-9 relative.
    for (name, x) in FREE.iter().zip(&after) {
        let got = Variable::new(name, None, None).unwrap().get(app.model.setup()).unwrap();
        assert!((got - x).abs() <= 1e-9 * x.abs(), "{name}: setup {got} vs front {x}");
    }
    update(&mut app, Action::Undo);
    assert_eq!(app.model.doc.text(), original);
}
