//! The Tyre, Road and Dampers tabs through the binary's script mode: each
//! visit asserts a number the test computes on its own (the tyre's peak Fy
//! by `TyreModel::evaluate`, the ISO class Gd(n0), the hand design slope
//! zeta c_crit ratio).

use assert_cmd::Command;
use setupbench::tui::{ALPHA_MAX, CURVE_POINTS};
use setupbench::tyre::curves::linspace;
use setupbench::tyre::{EvalOptions, TyreInput, TyreModel};

fn root() -> &'static std::path::Path {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn script_visits_tyre_road_and_dampers_tabs() {
    // Tyre: |Fy| peak over the tab's alpha grid at FNOMIN * 1.1 (one load
    // step), zero camber, INFLPRES, evaluated point by point.
    // The tab shows the setup's front tyre scaled by its [front.tyre_scaling].
    let mut tyre = TyreModel::from_file(&root().join("tire_files/FSAE_Defaults.tir")).unwrap();
    let setup = setupbench::setup::load_setup(&root().join("setups/fsae_2022.toml")).unwrap();
    setupbench::handling::apply_tyre_scaling(&mut tyre, &setup.front);
    let fz = 1.1 * tyre.coefficients.fnomin;
    let peak = linspace(-ALPHA_MAX, ALPHA_MAX, CURVE_POINTS)
        .into_iter()
        .map(|alpha| {
            let input = TyreInput {
                fz,
                kappa: 0.0,
                alpha,
                gamma: 0.0,
                vx: tyre.coefficients.longvl,
                pressure: None,
                phit: 0.0,
            };
            tyre.evaluate(&input, &EvalOptions::default()).fy.abs()
        })
        .fold(0.0, f64::max);
    // Road: class D at its geometric mean, 16e-6 * 4^3 m^3 (ISO 8608 Table 1), in 1e-6 m^3.
    let class_d = 16.0 * 4f64.powi(3);
    // Dampers: front heave c_crit at the damper by hand (Table 3.1 car,
    // see tests/tui_tabs.rs), LS rebound at zeta 0.7 = 0.7 c_crit 3/2.
    let wr: f64 = 20_000.0 / (2.0 * 0.25);
    let kr = wr * 100_000.0 / (wr + 100_000.0);
    let c_crit = 2.0 * (kr * (208.0 - 43.15) * 0.43 / 2.0).sqrt() * 0.5;
    let ls_rebound = 0.7 * c_crit * 1.5;

    let dir = tempfile::tempdir().unwrap();
    let script = dir.path().join("tabs.script");
    std::fs::write(
        &script,
        format!(
            "tab Tyre\nkey down\nkey +\nassert-contains {fz:.0} N (curves\nassert-contains {peak:.1}\ndump tyre\n\
             tab Road\nkey down\nkey +\nassert-contains {class_d:.2}\ndump road\n\
             tab Dampers\nassert-contains 0.7   \nassert-contains {ls_rebound:.1}\ndump dampers\nkey q\n"
        ),
    )
    .unwrap();
    let dumps = dir.path().join("dumps");
    Command::cargo_bin("setupbench")
        .unwrap()
        .arg("tui")
        .arg(root().join("setups/fsae_2022.toml"))
        .arg("--script")
        .arg(&script)
        .args(["--size", "120x40", "--dump"])
        .arg(&dumps)
        .assert()
        .success();
    let tyre_screen = std::fs::read_to_string(dumps.join("tyre.txt")).unwrap();
    let row = tyre_screen.lines().find(|l| l.contains(&format!("│ {fz:.0} "))).unwrap();
    assert!(row.contains(&format!("{peak:.1}")), "peak on the chosen load's row: {row}");
    let road_screen = std::fs::read_to_string(dumps.join("road.txt")).unwrap();
    let line = road_screen.lines().find(|l| l.contains("Gd(n0) [e-6 m^3]")).unwrap();
    assert!(line.contains(&format!("{class_d:.2}")), "{line}");
    let dampers = std::fs::read_to_string(dumps.join("dampers.txt")).unwrap();
    let line = dampers.lines().find(|l| l.contains("│0.7 ")).unwrap();
    assert!(line.contains(&format!("{ls_rebound:.1}")), "{line}");
}
