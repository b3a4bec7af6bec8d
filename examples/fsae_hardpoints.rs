//! How the shipped hardpoints of `setups/fsae_2022.toml` were designed: a
//! plausible Formula Student double wishbone (pushrods, rockers about
//! longitudinal axes, heave element between the rockers, roll element on
//! coaxial levers), with five coordinates per axle solved by Newton (finite
//! differences over the library's kinematics) so that the static heave and
//! roll motion ratios, roll centre height and camber gain with roll equal
//! the values the file types, and zero bump steer. Prints the `[front.hardpoints]` and
//! `[rear.hardpoints]` tables.
//!
//! Run: `cargo run --example fsae_hardpoints` (or `... -- club` for
//! `setups/club_single_seater.toml`: corner springs on the rockers, the
//! levers as the anti-roll bar's arms; targets its spring and bar motion
//! ratios, roll centres and camber gains).

use setupbench::kinematics::{AxleKinematics, context, static_values};
use setupbench::setup::{EMBEDDED_DEFAULT, Hardpoints, Point, parse_setup};
use setupbench::units::Length;

const N: usize = 5;

struct Design {
    /// Setup text and whether it is the rear axle.
    setup: &'static str,
    /// Loaded radius [mm].
    radius: f64,
    /// Ball joints (y, z) lower and upper, inner pivot y lower and upper [mm].
    joints: [(f64, f64); 2],
    inner_y: [f64; 2],
    /// Rocker end of the pushrod (y, z) [mm].
    pushrod_inner: (f64, f64),
    /// Corner layout: the spring lies along -y from the rocker, this long [mm].
    corner_spring: Option<f64>,
    track: f64,
    camber_deg: f64,
    toe_in_deg: f64,
    /// Targets: heave (spring) MR, roll (bar) MR, RC height [mm], camber
    /// gain with roll [deg/deg], bump steer [rad/m].
    targets: [f64; N],
    /// Unknowns: lower pivot z, upper pivot z, heave (spring) arm, drop-link
    /// arm, tie-rod inner z [mm].
    unknowns: [f64; N],
    rear: bool,
    /// Caster [deg]: the upper ball joint sits behind the lower (at x = 0)
    /// by its height above it times tan(caster), the upper wishbone's inner
    /// pivots moved back with it (front view unchanged).
    caster_deg: f64,
}

fn pt(x: f64, y: f64, z: f64) -> Point {
    [Length::new(x / 1e3), Length::new(y / 1e3), Length::new(z / 1e3)]
}

fn hardpoints(d: &Design, u: &[f64; N]) -> Hardpoints {
    let r = d.radius;
    let cam = d.camber_deg.to_radians();
    let toe = d.toe_in_deg.to_radians();
    let cp_y = d.track / 2.0;
    let wc_y = cp_y + r * cam.sin();
    let s = [50.0 * toe.sin(), 50.0 * cam.cos() * toe.cos(), -50.0 * cam.sin()];
    let (lo_y, up_y, lo_bj, up_bj) = (d.inner_y[0], d.inner_y[1], d.joints[0], d.joints[1]);
    // Side view: the rear lower axis rises forward (anti-squat), the front
    // upper axis falls rearward (anti-dive).
    let (lo_tilt, up_tilt) = if d.rear { (6.0, 0.0) } else { (0.0, 6.0) };
    let steer_x = if d.rear { -70.0 } else { 65.0 };
    let po = (lo_bj.0 - 25.0, lo_bj.1 + 25.0);
    let pi: (f64, f64) = d.pushrod_inner;
    let dir = ((pi.0 - po.0), (pi.1 - po.1));
    let n = (dir.0 * dir.0 + dir.1 * dir.1).sqrt();
    let arm = (dir.1 / n * 40.0, -dir.0 / n * 40.0);
    let pivot = (pi.0 - arm.0, pi.1 - arm.1);
    let drop = (pivot.0 + u[3], pivot.1);
    let upper_x = -(up_bj.1 - lo_bj.1) * d.caster_deg.to_radians().tan();
    Hardpoints {
        upper_front: pt(135.0 + upper_x, up_y, u[1] + up_tilt),
        upper_rear: pt(-125.0 + upper_x, up_y, u[1] - up_tilt),
        upper_outer: pt(upper_x, up_bj.0, up_bj.1),
        lower_front: pt(130.0, lo_y, u[0] + lo_tilt),
        lower_rear: pt(-130.0, lo_y, u[0] - lo_tilt),
        lower_outer: pt(0.0, lo_bj.0, lo_bj.1),
        tie_rod_inner: pt(steer_x, lo_y + 30.0, u[4]),
        tie_rod_outer: pt(steer_x, lo_bj.0 - 10.0, lo_bj.1 + 25.0),
        wheel_centre: pt(0.0, wc_y, r),
        spindle_point: pt(s[0], wc_y + s[1], r + s[2]),
        loaded_radius: Length::new(r / 1e3),
        pushrod_outer: pt(0.0, po.0, po.1),
        pushrod_inner: pt(0.0, pi.0, pi.1),
        rocker_pivot: pt(0.0, pivot.0, pivot.1),
        rocker_axis: pt(100.0, pivot.0, pivot.1),
        spring_rocker: pt(0.0, pivot.0, pivot.1 + u[2]),
        spring_chassis: d.corner_spring.map(|l| pt(0.0, pivot.0 - l, pivot.1 + u[2])),
        drop_link_rocker: Some(pt(0.0, drop.0, drop.1)),
        lever_arm: Some(pt(0.0, drop.0, drop.1 - 120.0)),
        lever_axis: Some(pt(-60.0, drop.0, drop.1 - 120.0)),
    }
}

fn values(d: &Design, u: &[f64; N]) -> [f64; N] {
    let setup = parse_setup(d.setup, "design").unwrap();
    let axle = if d.rear { &setup.rear } else { &setup.front };
    let k = AxleKinematics::new(&hardpoints(d, u), &axle.suspension);
    let v = static_values(&k, &context(&setup, !d.rear)).expect("assembles");
    let second = if d.corner_spring.is_some() { v.heave.bar_motion_ratio.unwrap() } else { v.heave.roll_motion_ratio };
    [v.heave.heave_motion_ratio, second, v.heave.rc_height * 1e3, v.camber_gain_roll, v.heave.bump_steer]
}

fn solve(d: &mut Design) {
    for _ in 0..20 {
        let f0 = values(d, &d.unknowns);
        let r: Vec<f64> = (0..N).map(|i| f0[i] - d.targets[i]).collect();
        if r.iter().all(|e| e.abs() < 1e-15) {
            break;
        }
        let mut j = nalgebra::SMatrix::<f64, N, N>::zeros();
        for c in 0..N {
            let mut u = d.unknowns;
            u[c] += 1e-4;
            let f1 = values(d, &u);
            for i in 0..N {
                j[(i, c)] = (f1[i] - f0[i]) / 1e-4;
            }
        }
        let step = j.lu().solve(&nalgebra::SVector::<f64, N>::from_column_slice(&r)).unwrap();
        for c in 0..N {
            d.unknowns[c] -= step[c];
        }
    }
}

fn show(p: &Point) -> String {
    let mm = |l: Length| format!("\"{:.13} mm\"", l.si() * 1e3);
    format!("[{}, {}, {}]", mm(p[0]), mm(p[1]), mm(p[2]))
}

fn main() {
    let club = include_str!("../setups/club_single_seater.toml");
    let fsae = |rear: bool| Design {
        setup: EMBEDDED_DEFAULT,
        radius: 228.0,
        joints: if rear { [(550.0, 120.0), (535.0, 320.0)] } else { [(570.0, 125.0), (555.0, 330.0)] },
        inner_y: if rear { [220.0, 260.0] } else { [200.0, 250.0] },
        pushrod_inner: (260.0, 480.0),
        corner_spring: None,
        track: if rear { 1180.0 } else { 1220.0 },
        camber_deg: if rear { -1.0 } else { -1.5 },
        toe_in_deg: if rear { 0.1 } else { 0.0 },
        targets: if rear { [0.5, 0.5, 50.0, 0.7, 0.0] } else { [0.5, 0.5, 30.0, 0.6, 0.0] },
        unknowns: if rear { [128.0, 298.0, 55.0, 55.0, 135.0] } else { [112.5, 277.0, 55.0, 55.0, 140.0] },
        rear,
        // The upper joint 5 mm behind the lower, as designed first.
        caster_deg: (5.0f64 / if rear { 200.0 } else { 205.0 }).atan().to_degrees(),
    };
    let club_axle = |rear: bool| Design {
        setup: club,
        radius: if rear { 300.0 } else { 290.0 },
        joints: if rear { [(680.0, 130.0), (660.0, 420.0)] } else { [(705.0, 130.0), (685.0, 410.0)] },
        inner_y: if rear { [250.0, 300.0] } else { [230.0, 280.0] },
        pushrod_inner: (300.0, 600.0),
        corner_spring: Some(200.0),
        track: if rear { 1450.0 } else { 1500.0 },
        camber_deg: if rear { -1.5 } else { -2.5 },
        toe_in_deg: if rear { 0.15 } else { -0.05 },
        targets: if rear { [1.25, 1.5, 45.0, 0.65, 0.0] } else { [1.2, 1.5, 20.0, 0.55, 0.0] },
        unknowns: if rear { [140.0, 400.0, 35.0, 30.0, 145.0] } else { [135.0, 390.0, 35.0, 30.0, 145.0] },
        rear,
        // Front: 8 deg, as the sheet and camber_gain_steer (about sin 8 deg) say.
        caster_deg: if rear { (5.0f64 / 290.0).atan().to_degrees() } else { 8.0 },
    };
    let which = std::env::args().nth(1).unwrap_or_else(|| "fsae".into());
    let axles = if which == "club" { [club_axle(false), club_axle(true)] } else { [fsae(false), fsae(true)] };
    for (name, mut d) in ["front", "rear"].into_iter().zip(axles) {
        solve(&mut d);
        println!("# solved: {:?} -> {:?}", d.unknowns, values(&d, &d.unknowns));
        let h = hardpoints(&d, &d.unknowns);
        println!("[{name}.hardpoints]");
        for (key, p) in setupbench::setup::named_points(&h) {
            println!("{key} = {}", show(&p));
        }
        println!("loaded_radius = \"{:.1} mm\"\n", h.loaded_radius.si() * 1e3);
    }
}
