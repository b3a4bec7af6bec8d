//! Key-sequence tests of the workbench's `update` alone (no terminal): an
//! edit changes the derived ride values by the amount energy balance
//! predicts, undo restores them, a refused entry changes nothing.

use setupbench::setup::{EMBEDDED_DEFAULT, SetupDocument, Suspension};
use setupbench::tui::{Action, App, Key, Keymap, handle_key, render_text, update};
use setupbench::tui::{EditTarget, Question};

const HEAVE: &str = "front.suspension.decoupled.heave_spring";

fn app() -> App {
    let doc = SetupDocument::embedded_default().unwrap();
    App::new(doc, None, Keymap::defaults())
}

fn keys(app: &mut App, spelled: &[&str]) {
    for k in spelled {
        handle_key(app, Key::parse(k).unwrap());
    }
}

fn front_heave_spring(app: &App) -> f64 {
    let Suspension::Decoupled(d) = &app.model.setup().front.suspension else { panic!("decoupled") };
    d.heave_spring.si()
}

/// Hand calculation for the front axle of the embedded setup with heave
/// spring `k` [N/m]: decoupled heave wheel rate WR = k / (2 MR^2) (energy
/// balance, both wheels share the element), ride rate WR KT / (WR + KT),
/// sprung frequency sqrt(RR / m_corner) / (2 pi). Masses from the file:
/// m = 208 kg, 45 % front, unsprung 43.15 kg with 43 % sprung front.
fn hand_front(k: f64) -> (f64, f64) {
    let mr = 0.5;
    let kt = 100_000.0;
    let wr = k / (2.0 * mr * mr);
    let rr = wr * kt / (wr + kt);
    let (m, unsprung) = (208.0, 43.15);
    let sprung_front_axle = (m - unsprung) * 0.43;
    let f = (rr / (sprung_front_axle / 2.0)).sqrt() / (2.0 * std::f64::consts::PI);
    (wr, f)
}

// Relative tolerance 1e-12: the same arithmetic in a different order, a few
// ulps of f64 at most.
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs()
}

#[test]
fn editing_the_heave_spring_moves_wheel_rate_and_frequency_by_energy_balance() {
    let mut app = app();
    let (wr0, f0) = hand_front(20_000.0);
    let ride0 = app.model.ride.clone().unwrap();
    assert!(close(ride0.front.wheel_rate_heave, wr0), "{} vs {wr0}", ride0.front.wheel_rate_heave);
    assert!(close(ride0.front.sprung_frequency, f0));

    assert!(app.select_row(HEAVE));
    keys(&mut app, &["enter", "2", "5", "enter"]); // bare number: read in N/mm
    assert_eq!(front_heave_spring(&app), 25_000.0);
    let (wr1, f1) = hand_front(25_000.0);
    let ride1 = app.model.ride.clone().unwrap();
    assert!(close(ride1.front.wheel_rate_heave, wr1), "{} vs {wr1}", ride1.front.wheel_rate_heave);
    assert!((wr1 - 50_000.0).abs() < 1e-9, "25 N/mm over 2 * 0.5^2 is 50 N/mm");
    assert!(close(ride1.front.sprung_frequency, f1));
    assert!(ride1.front.sprung_frequency > ride0.front.sprung_frequency);
    // The rear axle is untouched.
    assert_eq!(ride1.rear, ride0.rear);
    assert!(app.model.is_dirty());
    assert!(app.model.doc.text().contains("heave_spring = \"25 N/mm\""));

    keys(&mut app, &["u"]);
    assert_eq!(front_heave_spring(&app), 20_000.0);
    assert_eq!(app.model.ride.clone().unwrap(), ride0);
    assert_eq!(app.model.doc.text(), EMBEDDED_DEFAULT, "undo restores the text, comments and all");
    assert!(!app.model.is_dirty());

    keys(&mut app, &["ctrl-r"]);
    assert_eq!(front_heave_spring(&app), 25_000.0);
}

#[test]
fn values_with_units_are_converted() {
    let mut app = app();
    assert!(app.select_row(HEAVE));
    update(&mut app, Action::StartEdit);
    "114.2 lbf/in".chars().for_each(|c| update(&mut app, Action::Input(c)));
    update(&mut app, Action::SubmitEdit);
    // 114.2 lbf/in = 114.2 * 4.4482216152605 N / 0.0254 m = 19999.4846 N/m.
    // The file stores it in N/mm with 10 significant digits (19.99948459):
    // the last digit is 1e-8 N/mm = 1e-5 N/m, so rounding is within half of it.
    let expected = 114.2 * 4.448_221_615_260_5 / 0.0254;
    assert!((front_heave_spring(&app) - expected).abs() <= 0.5e-5, "{}", front_heave_spring(&app));
    assert!(app.model.doc.text().contains("heave_spring = \"19.99948459 N/mm\""));
}

#[test]
fn refused_entries_leave_the_setup_unchanged_and_say_why() {
    let mut app = app();
    assert!(app.select_row(HEAVE));
    let before = app.model.doc.text();
    keys(&mut app, &["enter", "-", "5", "enter"]);
    assert_eq!(app.model.doc.text(), before);
    let message = app.model.message.clone().unwrap();
    assert!(message.error);
    assert!(message.text.contains("greater than zero") && message.text.contains("kept 20 N/mm"), "{}", message.text);
    assert_eq!(message.field.as_deref(), Some(HEAVE));
    assert!(render_text(&app, 120, 40).contains("greater than zero"), "the reason is on screen");

    keys(&mut app, &["enter"]);
    "25 kg".chars().for_each(|c| update(&mut app, Action::Input(c)));
    keys(&mut app, &["enter"]);
    assert_eq!(app.model.doc.text(), before);
    let text = app.model.message.clone().unwrap().text;
    assert!(text.contains("mass") && text.contains("stiffness"), "{text}");
    assert_eq!(app.model.undo_depth(), 0, "refusals are not edits");
}

/// Typed into a field, a bare number is in the unit shown beside it: 0.45
/// in the % field `front_distribution` is 0.45 %, which the setup refuses;
/// the refusal says how the number was read.
#[test]
fn a_fraction_typed_into_a_percent_field_is_read_in_percent_and_the_refusal_says_so() {
    let mut app = app();
    let before = app.model.doc.text();
    assert!(!app.model.set_field_text("mass.front_distribution", "0.45"));
    assert_eq!(app.model.doc.text(), before);
    let text = app.model.message.clone().unwrap().text;
    assert!(text.contains("0.45 in this field is 0.45 %") && text.contains("type 45 for 45 %"), "{text}");
    assert!(app.model.set_field_text("mass.front_distribution", "46"));
    assert!((app.model.setup().mass.front_distribution.si() - 0.46).abs() < 1e-15);
}

/// 1e-300 N/mm was refused as "NaN N/mm" (the display rounding overflowed).
#[test]
fn a_tiny_typed_value_is_not_reported_as_nan() {
    let mut app = app();
    app.model.set_field_text(HEAVE, "1e-300");
    let text = app.model.message.clone().unwrap().text;
    assert!(!text.contains("NaN"), "{text}");
    assert!(text.contains("1e-300 N/mm"), "{text}");
}

#[test]
fn nudge_steps_by_about_two_percent() {
    let mut app = app();
    assert!(app.select_row(HEAVE));
    keys(&mut app, &["+"]);
    // 2 % of 20 N/mm is 0.4; the nearest 1-2-5 step is 0.5 N/mm.
    assert_eq!(front_heave_spring(&app), 20_500.0);
    keys(&mut app, &["-", "-"]);
    assert_eq!(front_heave_spring(&app), 19_500.0);
    assert_eq!(app.model.undo_depth(), 3);
}

#[test]
fn baseline_shows_deltas_on_the_ride_tab() {
    let mut app = app();
    keys(&mut app, &["b"]);
    assert!(app.select_row(HEAVE));
    keys(&mut app, &["2", "5", "enter", "tab"]);
    assert_eq!(app.active_title(), "Ride");
    let screen = render_text(&app, 120, 40);
    // Wheel rate heave went from 40 to 50 N/mm.
    let line = screen.lines().find(|l| l.contains("wheel rate heave")).unwrap();
    assert!(line.contains("+10.00"), "{line}");
    assert!(screen.contains("Δ front"), "{screen}");
}

#[test]
fn quitting_with_unsaved_changes_asks_first() {
    let mut app = app();
    keys(&mut app, &["q"]);
    assert!(app.should_quit, "nothing to lose: quits at once");

    let mut app = self::app();
    assert!(app.select_row(HEAVE));
    keys(&mut app, &["+", "q"]);
    assert_eq!(app.model.question, Some(Question::QuitUnsaved));
    assert!(!app.should_quit);
    assert!(render_text(&app, 120, 40).contains("Quit without saving?"));
    keys(&mut app, &["n"]);
    assert_eq!(app.model.question, None);
    keys(&mut app, &["q", "y"]);
    assert!(app.should_quit);
}

#[test]
fn saving_the_embedded_default_asks_for_a_path() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("mine.toml");
    let mut app = app();
    assert!(app.select_row(HEAVE));
    keys(&mut app, &["+", "ctrl-s"]);
    assert!(matches!(app.model.editor.as_ref().map(|e| &e.target), Some(EditTarget::SavePath)));
    path.display().to_string().chars().for_each(|c| update(&mut app, Action::Input(c)));
    keys(&mut app, &["enter"]);
    assert!(!app.model.is_dirty(), "{:?}", app.model.message);
    let saved = SetupDocument::load(&path).unwrap();
    let Suspension::Decoupled(d) = &saved.setup().front.suspension else { panic!() };
    assert_eq!(d.heave_spring.si(), 20_500.0);
    assert!(saved.text().contains("# Table 3.1"), "comments kept");
    // From now on ctrl-s writes to that path without asking.
    keys(&mut app, &["+", "ctrl-s"]);
    assert!(app.model.editor.is_none());
    assert!(std::fs::read_to_string(&path).unwrap().contains("heave_spring = \"21 N/mm\""));
}

#[test]
fn help_lists_every_binding_from_the_keymap() {
    let mut app = app();
    keys(&mut app, &["?"]);
    let screen = render_text(&app, 120, 40);
    assert!(screen.contains("ctrl-s") && screen.contains("save the setup"), "{screen}");
    assert!(screen.contains("mark the current setup as baseline"));
    keys(&mut app, &["x"]);
    assert!(!app.model.show_help, "any key closes the help");
}

#[test]
fn below_the_minimum_size_it_says_so() {
    let app = app();
    let screen = render_text(&app, 60, 20);
    assert!(screen.contains("Terminal too small: 60x20") && screen.contains("80x24"), "{screen}");
    let screen = render_text(&app, 80, 24);
    assert!(screen.contains("Setup") && !screen.contains("too small"));
}

/// A background job that panics (injected here; a bug in a tab's
/// computation in life) is caught: the tab that asked shows the failure
/// with the panic's message, the tab bar marks it, and the workbench keeps
/// running: keys still work and the next job's result replaces the failure.
#[test]
fn a_panicking_background_job_is_shown_on_its_tab_and_the_app_keeps_running() {
    use setupbench::tui::JobKey;
    let mut app = app();
    let tyre = app.tabs.iter().position(|t| t.title() == "Tyre").unwrap();
    app.show_tab(tyre);
    app.model.worker.wait_idle();
    assert!(!render_text(&app, 120, 40).contains("computation failed"));
    app.model.worker.submit(JobKey { tab: "Tyre", revision: 1 }, Box::new(|| panic!("injected: index out of range")));
    app.model.worker.wait_idle();
    let screen = render_text(&app, 120, 40);
    assert!(screen.contains("computation failed") && screen.contains("injected: index out of range"), "{screen}");
    assert!(screen.lines().next().unwrap().contains("Tyre (failed)"), "{screen}");
    // Still running: another tab draws, and back on the Tyre tab a nudge
    // submits a new job whose result replaces the failure.
    keys(&mut app, &["tab"]);
    app.model.worker.wait_idle();
    assert!(!render_text(&app, 120, 40).contains("computation failed"));
    app.show_tab(tyre);
    update(&mut app, Action::NudgeUp);
    app.model.worker.wait_idle();
    let screen = render_text(&app, 120, 40);
    assert!(!screen.contains("computation failed") && !screen.contains("(failed)"), "{screen}");
}
