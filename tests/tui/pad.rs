//! The Pad tab: a nudge turns one adjuster one unit as one undoable edit
//! and the corner weights follow the statics; typed targets solve and apply
//! as one undoable edit.

use setupbench::setup::SetupDocument;
use setupbench::statics::Pad;
use setupbench::tui::{Action, App, Keymap, render_text, update};

fn club() -> App {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("setups/club_single_seater.toml");
    let doc = SetupDocument::load(&path).unwrap();
    App::new(doc, Some(path), Keymap::defaults())
}

fn cross_weight(app: &App) -> f64 {
    Pad::new(app.model.resolved().unwrap()).unwrap().solve().unwrap().cross_weight
}

/// `+` on the first row (fl_perch, 1.5 mm a turn) adds a turn: the file's
/// perch reads 3.5 mm, the screen shows the new cross weight the statics
/// give for it, and one undo restores the text.
#[test]
fn a_nudge_is_one_undoable_adjuster_edit() {
    let mut app = club();
    let text = app.model.doc.text();
    assert!(app.select_tab("Pad"));
    let before = cross_weight(&app);
    update(&mut app, Action::NudgeUp);
    let perch = app.model.setup().front.adjusters.as_ref().unwrap().perch.as_ref().unwrap().position;
    assert!((perch.left.si() - 3.5e-3).abs() < 1e-12 && (perch.right.si() - 2e-3).abs() < 1e-12);
    let after = cross_weight(&app);
    assert!(after < before - 1e-3, "more preload at FL loads the FL-RR diagonal: {before} -> {after}");
    let screen = render_text(&app, 140, 40);
    assert!(screen.contains(&format!("cross weight {:.2} %", after * 100.0)), "{screen}");
    assert!(screen.contains("fl_perch = 2.33 turns (3.5 mm)"), "{screen}");
    update(&mut app, Action::Undo);
    assert_eq!(app.model.doc.text(), text);
}

/// The targets row: typed targets move the perches (and nothing else) and
/// meet the cross weight; one undo restores every adjuster.
#[test]
fn typed_targets_solve_as_one_edit() {
    let mut app = club();
    let text = app.model.doc.text();
    assert!(app.select_tab("Pad"));
    update(&mut app, Action::End);
    update(&mut app, Action::StartEdit);
    "cross_weight=50.5%".chars().for_each(|c| update(&mut app, Action::Input(c)));
    update(&mut app, Action::SubmitEdit);
    assert!((cross_weight(&app) - 0.505).abs() < 1e-5, "{}", cross_weight(&app));
    let screen = render_text(&app, 140, 40);
    assert!(screen.contains("all met"), "{screen}");
    let a = app.model.setup().front.adjusters.as_ref().unwrap();
    assert_eq!(a.toe_link.as_ref().unwrap().position.left.si(), 0.0, "toe links are not for cross weight");
    update(&mut app, Action::Undo);
    assert_eq!(app.model.doc.text(), text);
}

/// Damper clicks on the Pad tab: `+` on `front_clicks` (the club car's
/// front dampers, click 6 = 3800 N s/m) is click 7, the map's 4050 N s/m,
/// written to the file as one undoable edit; the panel's heave damping
/// ratio follows (linear in the coefficient: x 4050 / 3800, shown to 3
/// decimals) and the corner weights stay.
#[test]
fn a_click_nudge_moves_the_damping_ratio_and_not_the_weights() {
    let mut app = club();
    let text = app.model.doc.text();
    assert!(app.select_tab("Pad"));
    let row = setupbench::statics::adjusters_of(app.model.setup())
        .iter()
        .position(|a| a.to_string() == "front_clicks")
        .expect("the club car's front dampers have a click map");
    let pad = |app: &App| Pad::new(app.model.resolved().unwrap()).unwrap().solve().unwrap();
    let before = pad(&app);
    (0..row).for_each(|_| update(&mut app, Action::Down));
    update(&mut app, Action::NudgeUp);
    let setupbench::setup::Suspension::Corner(c) = &app.model.setup().front.suspension else { panic!("corner") };
    assert_eq!(c.damper.si(), 4050.0);
    let after = pad(&app);
    let zeta = before.axles.front.heave_damping_ratio * 4050.0 / 3800.0;
    assert!((after.axles.front.heave_damping_ratio - zeta).abs() < 1e-12);
    assert_eq!(after.corners, before.corners);
    let screen = render_text(&app, 140, 40);
    assert!(screen.contains(&format!("damping ratio heave front {zeta:.3}")), "{screen}");
    assert!(screen.contains("front_clicks = 7 (4050 N s/m)"), "{screen}");
    update(&mut app, Action::Undo);
    assert_eq!(app.model.doc.text(), text);
}

/// A refused target on the Pad tab is worded for the tab, not for the
/// command line: no `--target` flag in the message (it said `targets not
/// solved: --target front_ride_height = "31": 31 has no unit...`).
#[test]
fn a_refused_target_names_the_target_not_a_flag() {
    let mut app = club();
    assert!(app.select_tab("Pad"));
    update(&mut app, Action::End);
    update(&mut app, Action::StartEdit);
    "front_ride_height=31".chars().for_each(|c| update(&mut app, Action::Input(c)));
    update(&mut app, Action::SubmitEdit);
    let screen = render_text(&app, 140, 40);
    assert!(screen.contains("front_ride_height = \"31\": 31 has no unit"), "{screen}");
    assert!(!screen.contains("--target"), "{screen}");
}
