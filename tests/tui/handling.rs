//! The Handling tab shows the yaw moment diagram's derived values of the
//! `ymd` command (same grid and speed), and reacts to its speed parameter.

use setupbench::setup::SetupDocument;
use setupbench::tui::{Action, App, Keymap, render_text, update};

use crate::binary::{json_stdout, setupbench};

fn app() -> App {
    let path = std::path::PathBuf::from("setups/club_single_seater.toml");
    let doc = SetupDocument::load(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(&path)).unwrap();
    let mut app = App::new(doc, Some(path), Keymap::defaults());
    assert!(app.select_tab("Handling"));
    app.model.worker.wait_idle();
    app
}

fn ymd_max_ay_g(speed: &str) -> f64 {
    let json = json_stdout(setupbench().args([
        "ymd",
        "setups/club_single_seater.toml",
        "--speed",
        speed,
        "--beta-deg",
        "-8:8:1",
        "--delta-deg",
        "-12:12:1",
        "--format",
        "json",
    ]));
    json["max_ay"].as_f64().unwrap() / 9.80665
}

#[test]
fn handling_tab_shows_the_ymd_commands_values() {
    let mut app = app();
    let screen = render_text(&app, 120, 40);
    assert!(screen.contains(&format!("{:.3}", ymd_max_ay_g("15m/s"))), "{screen}");
    // +5 m/s on the speed row recomputes the diagram at 20 m/s.
    update(&mut app, Action::NudgeUp);
    app.model.worker.wait_idle();
    let screen = render_text(&app, 120, 40);
    assert!(screen.contains("20 m/s"), "{screen}");
    assert!(screen.contains(&format!("{:.3}", ymd_max_ay_g("20m/s"))), "{screen}");
}

/// The Bridge tab shows the `vbi` command's DAF for the same run (Table 2.3
/// two-wheel vehicle, class A, 100 km/h).
#[test]
fn bridge_tab_shows_the_vbi_commands_daf() {
    let path = std::path::PathBuf::from("setups/fsae_2022.toml");
    let doc = SetupDocument::load(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(&path)).unwrap();
    let mut app = App::new(doc, Some(path), Keymap::defaults());
    assert!(app.select_tab("Bridge"));
    app.model.worker.wait_idle();
    let json = json_stdout(setupbench().args([
        "vbi",
        "setups/vbi_table_2_3.toml",
        "--vehicle",
        "two-wheel",
        "--road-class",
        "A",
        "--speed",
        "100km/h",
        "--format",
        "json",
    ]));
    let screen = render_text(&app, 120, 40);
    assert!(screen.contains(&format!("{:.4}", json["daf"].as_f64().unwrap())), "{screen}");
}
