//! Key-sequence tests of the Tyre, Road and Dampers tabs: each action
//! changes what the tab computes by what the library (or a hand formula)
//! gives for the new state, and the screen shows it.

use setupbench::road::{FrequencyBand, RoadClass, target_line};
use setupbench::setup::{EMBEDDED_DEFAULT, EMBEDDED_DEFAULT_NAME, SetupDocument};
use setupbench::tui::RoadView;
use setupbench::tui::{ALPHA_MAX, CURVE_POINTS, TyreCurves};
use setupbench::tui::{App, Key, Keymap, handle_key, render_text};
use setupbench::tyre::curves::linspace;
use setupbench::tyre::{EvalOptions, TyreInput, TyreModel};

fn app_on(text: &str) -> App {
    let doc = SetupDocument::parse(text, EMBEDDED_DEFAULT_NAME).unwrap();
    let mut app = App::new(doc, None, Keymap::defaults());
    app.model.worker.wait_idle();
    app
}

fn keys(app: &mut App, spelled: &[&str]) {
    for k in spelled {
        handle_key(app, Key::parse(k).unwrap());
    }
    app.model.worker.wait_idle();
}

fn tyre(app: &App) -> TyreCurves {
    app.model.worker.result::<TyreCurves>("Tyre").unwrap().1.clone()
}

fn road(app: &App) -> RoadView {
    app.model.worker.result::<RoadView>("Road").unwrap().1.clone()
}

/// The shipped FSAE setup's front tyre as the Tyre tab shows it: the file
/// scaled by the setup's `[front.tyre_scaling]`.
fn fsae_tyre() -> TyreModel {
    let mut model =
        TyreModel::from_file(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tire_files/FSAE_Defaults.tir"))
            .unwrap();
    let setup = setupbench::setup::parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
    setupbench::handling::apply_tyre_scaling(&mut model, &setup.front);
    model
}

/// Largest |Fy| over the tab's slip-angle grid at load `fz` [N], camber
/// `gamma` [rad], evaluated point by point with `TyreModel::evaluate`.
fn peak_fy(model: &TyreModel, fz: f64, gamma: f64, pressure: Option<f64>) -> f64 {
    linspace(-ALPHA_MAX, ALPHA_MAX, CURVE_POINTS)
        .into_iter()
        .map(|alpha| {
            let input = TyreInput { fz, kappa: 0.0, alpha, gamma, vx: model.coefficients.longvl, pressure, phit: 0.0 };
            model.evaluate(&input, &EvalOptions::default()).fy.abs()
        })
        .fold(0.0, f64::max)
}

// The tab's curves and the test's evaluations are the same f64 operations
// on the same inputs; 1e-12 relative allows for nothing but rounding.
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1.0)
}

#[test]
fn tyre_load_camber_and_pressure_steps_change_the_curves_by_the_model() {
    let mut app = app_on(EMBEDDED_DEFAULT);
    assert!(app.select_tab("Tyre"));
    // A tab computes when shown: wait for its job.
    app.model.worker.wait_idle();
    let model = fsae_tyre();
    let fnomin = model.coefficients.fnomin;
    let c0 = tyre(&app);
    assert_eq!(c0.loads, [0.5 * fnomin, fnomin, 1.5 * fnomin]);
    assert!(close(c0.fy_peak[1].value, peak_fy(&model, fnomin, 0.0, None)));
    let screen = render_text(&app, 120, 40);
    assert!(screen.contains(&format!("{:.1}", c0.fy_peak[1].value)), "peak shown:\n{screen}");
    assert!(screen.contains("MF6.1") && screen.contains("FNOMIN 1000 N"), "{screen}");

    // Load row: + is 10 % of FNOMIN.
    keys(&mut app, &["down", "+"]);
    let c1 = tyre(&app);
    let load = 1.1 * fnomin;
    assert!(close(c1.inputs.load, load));
    for (i, f) in [0.5, 1.0, 1.5].into_iter().enumerate() {
        assert!(close(c1.fy_peak[i].value, peak_fy(&model, f * load, 0.0, None)), "curve {i}");
    }
    assert!(c1.fy_peak[1].value > c0.fy_peak[1].value, "more load, more peak force");
    assert!(c1.fy_peak[1].value / load < c0.fy_peak[1].value / fnomin, "load sensitivity: mu falls with load");

    // Camber row: + is 0.5 deg.
    keys(&mut app, &["down", "+", "+"]);
    let gamma = 1.0_f64.to_radians();
    let c2 = tyre(&app);
    assert!(close(c2.inputs.gamma, gamma));
    assert!(close(c2.fy_peak[1].value, peak_fy(&model, load, gamma, None)));

    // Pressure row: - is 5 kPa below INFLPRES (85 kPa).
    keys(&mut app, &["down", "-"]);
    let c3 = tyre(&app);
    assert_eq!(c3.inputs.pressure, Some(80_000.0));
    assert!(close(c3.fy_peak[1].value, peak_fy(&model, load, gamma, Some(80_000.0))));
    assert!(render_text(&app, 120, 40).contains("80 kPa"));
}

#[test]
fn tyre_file_cycles_through_the_shipped_files() {
    let mut app = app_on(EMBEDDED_DEFAULT);
    assert!(app.select_tab("Tyre"));
    // A tab computes when shown: wait for its job.
    app.model.worker.wait_idle();
    let files = setupbench::tui::shipped_tyre_files();
    let here = files.iter().position(|f| f.ends_with("FSAE_Defaults.tir")).unwrap();
    let next = &files[(here + 1) % files.len()];
    keys(&mut app, &["F"]);
    let c = tyre(&app);
    assert_eq!(c.inputs.file, next.display().to_string());
    let model = TyreModel::from_file(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(next)).unwrap();
    // A new file starts at its own FNOMIN, zero camber, its INFLPRES.
    assert!(close(c.inputs.load, model.coefficients.fnomin));
    assert!(close(c.fy_peak[1].value, peak_fy(&model, model.coefficients.fnomin, 0.0, None)));
    assert!(render_text(&app, 120, 40).contains(model.version.name()));
}

#[test]
fn road_class_steps_scale_the_target_by_four() {
    let mut app = app_on(EMBEDDED_DEFAULT);
    assert!(app.select_tab("Road"));
    // A tab computes when shown: wait for its job.
    app.model.worker.wait_idle();
    let r0 = road(&app);
    // Default: class C at its geometric mean, 16e-6 * 4^2 m^3 (ISO 8608 Table 1).
    assert_eq!(r0.inputs.psd.gd_n0, 16e-6 * 16.0);
    assert!(render_text(&app, 120, 40).contains("256.00"));
    keys(&mut app, &["down", "+"]);
    let r1 = road(&app);
    assert_eq!(r1.inputs.psd.class(), RoadClass::D);
    let band = FrequencyBand::ISO;
    let (l0, l1) = (target_line(&r0.inputs.psd, &band, 20), target_line(&r1.inputs.psd, &band, 20));
    for (a, b) in l0.iter().zip(&l1) {
        // Same n, Gd four times larger: one class is a factor 4 (exact in binary).
        assert_eq!(a.0, b.0);
        assert!((b.1 / a.1 - 4.0).abs() < 1e-12, "{} / {}", b.1, a.1);
    }
    assert!(render_text(&app, 120, 40).contains("1024.00"));
    // At the roughest class + stays at H.
    keys(&mut app, &["+", "+", "+", "+", "+", "+"]);
    assert_eq!(road(&app).inputs.psd.class(), RoadClass::H);
}

#[test]
fn road_custom_parameters_and_seed() {
    let mut app = app_on(EMBEDDED_DEFAULT);
    assert!(app.select_tab("Road"));
    // A tab computes when shown: wait for its job.
    app.model.worker.wait_idle();
    let r0 = road(&app);
    // Source row: + switches to custom, starting from the class's Gd(n0).
    keys(&mut app, &["+"]);
    assert_eq!(road(&app).inputs.psd.gd_n0, r0.inputs.psd.gd_n0);
    assert!(render_text(&app, 120, 40).contains("custom"));
    keys(&mut app, &["down", "down", "+", "down", "+"]);
    let r1 = road(&app);
    assert_eq!(r1.inputs.psd.gd_n0, 2.0 * r0.inputs.psd.gd_n0, "custom Gd(n0) steps by 2");
    assert!((r1.inputs.psd.w - 2.1).abs() < 1e-12);
    assert_eq!(r1.profile.first().map(|p| p.0), Some(0.0));
    // A new seed: a different road of the same PSD.
    keys(&mut app, &["S"]);
    let r2 = road(&app);
    assert_eq!(r2.inputs.seed, r1.inputs.seed + 1);
    assert_eq!(r2.inputs.psd, r1.inputs.psd);
    assert_ne!(r2.profile, r1.profile);
    // w (still the selected row) cannot go to zero.
    for _ in 0..25 {
        keys(&mut app, &["-"]);
    }
    assert!((road(&app).inputs.psd.w - 0.1).abs() < 1e-12);
    assert!(app.model.message.as_ref().is_some_and(|m| m.error && m.text.contains("must be > 0")));
}

/// Front heave damper of the Table 3.1 car at the damper, by hand
/// (see src/damper/design.rs): WR = 20 N/mm / (2 x 0.5^2) = 40 N/mm, ride
/// rate with the 100 N/mm tyre 28.5714 N/mm, corner sprung mass
/// (208 - 43.15) x 0.43 / 2 kg; c_crit = 2 sqrt(K_R m_s) at the wheel,
/// times 2 MR^2 = 0.5 at the shared heave damper.
fn front_heave_c_crit() -> f64 {
    let wr: f64 = 20_000.0 / (2.0 * 0.25);
    let kr: f64 = wr * 100_000.0 / (wr + 100_000.0);
    let ms = (208.0 - 43.15) * 0.43 / 2.0;
    2.0 * (kr * ms).sqrt() * 2.0 * 0.25
}

#[test]
fn dampers_family_follows_the_hand_design_and_the_zeta_range() {
    let mut app = app_on(EMBEDDED_DEFAULT);
    assert!(app.select_tab("Dampers"));
    let c = front_heave_c_crit();
    let screen = render_text(&app, 120, 40);
    assert!(screen.contains(&format!("c_crit at damper {c:.1} N s/m")), "{screen}");
    // Row zeta 0.5: LS bump 2/3, HS bump 1/3, LS rebound 3/2, HS rebound 3/4 of zeta c_crit.
    let row = format!(
        "0.5   {:<9.1} {:<9.1} {:<9.1} {:.1}",
        0.5 * c * 2.0 / 3.0,
        0.5 * c / 3.0,
        0.5 * c * 1.5,
        0.5 * c * 0.75
    );
    assert!(screen.contains(&row), "{row}\n{screen}");
    assert!(screen.contains("1.0   "));
    // zeta from: + raises the lower end to 0.6; the 0.5 row goes.
    keys(&mut app, &["down", "+"]);
    let screen = render_text(&app, 120, 40);
    assert!(!screen.contains("0.5   ") && screen.contains(&format!("0.6   {:<9.1}", 0.6 * c * 2.0 / 3.0)));
    // zeta to below zeta from is refused.
    keys(&mut app, &["down", "-", "-", "-", "-", "-"]);
    assert!(app.model.message.as_ref().is_some_and(|m| m.error && m.text.contains("zeta range")));
    // Next damper: the front roll damper with the roll shaping 1 and 1/2.
    keys(&mut app, &["D"]);
    let screen = render_text(&app, 120, 40);
    assert!(screen.contains("front_roll (2/4)"), "{screen}");
}

#[test]
fn dampers_tab_shows_the_setups_clicks() {
    let text = format!(
        "{EMBEDDED_DEFAULT}\n[front.dampers.heave]\nls_bump = \"400 N s/m\"\nhs_bump = \"200 N s/m\"\n\
         ls_rebound = \"800 N s/m\"\nhs_rebound = \"400 N s/m\"\nknee_velocity = \"50 mm/s\"\n\
         clicks = {{ ls_bump = 3, hs_bump = 5 }}\n"
    );
    let mut app = app_on(&text);
    assert!(app.select_tab("Dampers"));
    let screen = render_text(&app, 120, 40);
    assert!(screen.contains("clicks: hs_bump 5, ls_bump 3"), "{screen}");
    // The readout of front heave LS bump is slope / c_crit = 400 / c_crit.
    let zeta = 400.0 / front_heave_c_crit();
    let line = screen.lines().find(|l| l.contains(&format!("front_heave {:<6.0}", front_heave_c_crit()))).unwrap();
    assert!(line.contains(&format!("{zeta:.3}")), "{line}");
    keys(&mut app, &["D"]);
    assert!(render_text(&app, 120, 40).contains("clicks: none given in the setup"));
}
