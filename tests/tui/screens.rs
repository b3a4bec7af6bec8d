//! Snapshots of each tab at 120x40 on every shipped setup, drawn on
//! ratatui's TestBackend through the same view code as the terminal.

use setupbench::setup::SetupDocument;
use setupbench::tui::{Action, App, Keymap, render_text, update};

const SETUPS: [&str; 3] = ["fsae_2022", "road_car_hatchback", "club_single_seater"];

fn app(name: &str) -> App {
    // A relative path so the title bar (which shows it) is the same everywhere.
    let path = std::path::PathBuf::from(format!("setups/{name}.toml"));
    let doc = SetupDocument::load(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(&path)).unwrap();
    let mut app = App::new(doc, Some(path), Keymap::defaults());
    // Several tabs compute on the worker: draw finished results.
    app.model.worker.wait_idle();
    app
}

#[test]
fn every_tab_of_every_shipped_setup() {
    for name in SETUPS {
        let mut app = app(name);
        for tab in app.tabs.iter().map(|t| t.title()).collect::<Vec<_>>() {
            assert!(app.select_tab(tab));
            // A tab computes when it is shown: draw its finished result.
            app.model.worker.wait_idle();
            insta::assert_snapshot!(format!("{name}_{}", tab.to_lowercase()), render_text(&app, 120, 40));
        }
    }
}

#[test]
fn setup_tab_scrolls_to_the_last_rows() {
    for name in SETUPS {
        let mut app = app(name);
        update(&mut app, Action::End);
        insta::assert_snapshot!(format!("{name}_setup_end"), render_text(&app, 120, 40));
    }
}

#[test]
fn optimise_tab_after_a_run() {
    let mut app = app("fsae_2022");
    assert!(app.select_tab("Optimise"));
    update(&mut app, Action::RunOptimisation);
    app.model.worker.wait_idle();
    update(&mut app, Action::Home);
    insta::assert_snapshot!("fsae_2022_optimise_run", render_text(&app, 120, 40));
}
