//! One edit -> recompute -> full redraw of the workbench at 200x60 on
//! ratatui's TestBackend (the frame budget at 60 Hz is 16.7 ms). The Setup
//! tab's edit includes its results panel (ride report, the full car's
//! spectral run on ISO B at 60 km/h, kinematics, warnings), recomputed
//! on every edit; at 80x24 the panel is drawn below the list.

use criterion::{Criterion, criterion_group, criterion_main};
use setupbench::setup::SetupDocument;
use setupbench::tui::{Action, App, Keymap, update};
use setupbench::tui::{redraw, test_terminal};

const HEAVE: &str = "front.suspension.decoupled.heave_spring";

fn app() -> App {
    let doc = SetupDocument::embedded_default().unwrap();
    let mut app = App::new(doc, None, Keymap::defaults());
    assert!(app.select_row(HEAVE));
    app
}

fn edit_recompute_redraw(c: &mut Criterion) {
    let mut terminal = test_terminal(200, 60);
    let mut app = app();
    let mut up = true;
    c.bench_function("tui nudge + recompute + redraw Setup tab with results panel 200x60", |b| {
        b.iter(|| {
            update(&mut app, if up { Action::NudgeUp } else { Action::NudgeDown });
            up = !up;
            redraw(&mut terminal, &app);
        })
    });
    let mut small = test_terminal(80, 24);
    c.bench_function("tui nudge + recompute + redraw Setup tab with results panel 80x24", |b| {
        b.iter(|| {
            update(&mut app, if up { Action::NudgeUp } else { Action::NudgeDown });
            up = !up;
            redraw(&mut small, &app);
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

/// Full redraw of each chart tab at 200x60 from finished worker results
/// (the Tyre and Road curves are computed once on the worker; the Dampers
/// tab computes its family and readouts while drawing), and one Tyre load
/// step with the curve job run to completion.
fn chart_tabs_redraw(c: &mut Criterion) {
    let mut terminal = test_terminal(200, 60);
    for tab in ["Dampers", "Tyre", "Road"] {
        let mut app = self::app();
        assert!(app.select_tab(tab));
        app.model.worker.wait_idle();
        c.bench_function(&format!("tui redraw {tab} tab 200x60"), |b| b.iter(|| redraw(&mut terminal, &app)));
    }
    let mut app = self::app();
    assert!(app.select_tab("Tyre"));
    update(&mut app, Action::Down);
    let mut up = true;
    c.bench_function("tui Tyre load step + curves on the worker + redraw 200x60", |b| {
        b.iter(|| {
            update(&mut app, if up { Action::NudgeUp } else { Action::NudgeDown });
            up = !up;
            app.model.worker.wait_idle();
            redraw(&mut terminal, &app);
        })
    });
    let mut app = self::app();
    assert!(app.select_tab("Road"));
    update(&mut app, Action::Down);
    c.bench_function("tui Road class step + 2 km road and Welch on the worker + redraw 200x60", |b| {
        b.iter(|| {
            update(&mut app, if up { Action::NudgeUp } else { Action::NudgeDown });
            up = !up;
            app.model.worker.wait_idle();
            redraw(&mut terminal, &app);
        })
    });
}

/// Redraw of the Optimise tab at 200x60 with a finished run (8 variables,
/// class C at 60 km/h: table and before/after FRF), and the run itself on
/// the worker (optimise + the two FRFs).
fn optimise_tab(c: &mut Criterion) {
    let mut terminal = test_terminal(200, 60);
    let mut app = self::app();
    assert!(app.select_tab("Optimise"));
    update(&mut app, Action::RunOptimisation);
    app.model.worker.wait_idle();
    c.bench_function("tui redraw Optimise tab with a result 200x60", |b| b.iter(|| redraw(&mut terminal, &app)));
    let mut group = c.benchmark_group("tui Optimise run");
    group.sample_size(10);
    group.bench_function("8 variables on the worker + redraw 200x60", |b| {
        b.iter(|| {
            update(&mut app, Action::RunOptimisation);
            app.model.worker.wait_idle();
            redraw(&mut terminal, &app);
        })
    });
    group.finish();
}

criterion_group!(benches, edit_recompute_redraw, chart_tabs_redraw, optimise_tab);
criterion_main!(benches);
