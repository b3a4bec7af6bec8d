//! One edit -> recompute -> full redraw of the workbench at 200x60 on
//! ratatui's TestBackend (the frame budget at 60 Hz is 16.7 ms).

use criterion::{Criterion, criterion_group, criterion_main};
use setupbench::setup::{EMBEDDED_DEFAULT, EMBEDDED_DEFAULT_NAME, SetupDocument};
use setupbench::tui::script::{redraw, test_terminal};
use setupbench::tui::{Action, App, Keymap, update};

const HEAVE: &str = "front.suspension.decoupled.heave_spring";

fn app() -> App {
    let doc = SetupDocument::parse(EMBEDDED_DEFAULT, EMBEDDED_DEFAULT_NAME).unwrap();
    let mut app = App::new(doc, None, Keymap::defaults());
    assert!(app.select_row(HEAVE));
    app
}

fn edit_recompute_redraw(c: &mut Criterion) {
    let mut terminal = test_terminal(200, 60);
    let mut app = app();
    let mut up = true;
    c.bench_function("tui nudge + recompute + redraw Setup tab 200x60", |b| {
        b.iter(|| {
            update(&mut app, if up { Action::NudgeUp } else { Action::NudgeDown });
            up = !up;
            redraw(&mut terminal, &app);
        })
    });
    let mut app = self::app();
    assert!(app.select_tab("Ride"));
    let mut k = 20.0;
    c.bench_function("tui typed edit + recompute + redraw Ride tab 200x60", |b| {
        b.iter(|| {
            k = if k > 30.0 { 20.0 } else { k + 0.5 };
            app.model.set_field_text(HEAVE, &format!("{k} N/mm"));
            redraw(&mut terminal, &app);
        })
    });
}

criterion_group!(benches, edit_recompute_redraw);
criterion_main!(benches);
