//! The Kinematics tab follows the setup: editing a hardpoint on the Setup
//! tab moves the ride's motion ratio by the lever law and redraws the tab.

use setupbench::setup::{EMBEDDED_DEFAULT, EMBEDDED_DEFAULT_NAME, SetupDocument};
use setupbench::tui::{Action, App, Keymap, render_text, update};

#[test]
fn editing_a_hardpoint_moves_the_motion_ratio_and_the_drawing() {
    let doc = SetupDocument::parse(EMBEDDED_DEFAULT, EMBEDDED_DEFAULT_NAME).unwrap();
    let mut app = App::new(doc, None, Keymap::defaults());
    let h = app.model.setup().front.hardpoints.clone().unwrap();
    // The heave element's rocker end sits straight above the pivot on an
    // axis along x, so its travel is r dphi along y: the mode motion ratio
    // scales as 1 / r. Lengthen the arm by 10 mm.
    let r = h.spring_rocker[2].si() - h.rocker_pivot[2].si();
    assert!(app.select_tab("Kinematics"));
    let before = render_text(&app, 120, 40);
    assert!(before.contains("front view") && before.contains("camber"), "{before}");
    assert!(app.select_row("front.hardpoints.spring_rocker[2]"));
    update(&mut app, Action::StartEdit);
    format!("{} mm", (h.spring_rocker[2].si() + 0.010) * 1e3).chars().for_each(|c| update(&mut app, Action::Input(c)));
    update(&mut app, Action::SubmitEdit);
    let ride = app.model.ride.as_ref().unwrap();
    let expected = 0.5 * r / (r + 0.010);
    assert!((ride.front.motion_ratio_heave - expected).abs() < 1e-9, "{} vs {expected}", ride.front.motion_ratio_heave);
    assert!(app.select_tab("Kinematics"));
    let after = render_text(&app, 120, 40);
    assert_ne!(before, after, "the tab re-sweeps after the edit");
}
