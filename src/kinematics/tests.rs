//! Tests of the kinematics against closed forms, limit cases, symmetry,
//! virtual work and finite differences (the latter only here).

use nalgebra::{Rotation3, Vector2};

use super::axle::{AxleKinematics, Layout};
use super::constraints::Inputs;
use super::derivatives::velocities;
use super::geometry::{CornerGeometry, Lever, Side, V3, mirror};
use super::loads::{corner_loads, loads_at};
use super::outputs::{AxleContext, camber, toe};
use super::solver::solve;
use super::sweep::{SweepKind, sweep};

fn p(x: f64, y: f64, z: f64) -> V3 {
    V3::new(x, y, z)
}

/// A front-view-planar corner (wishbone axes along x): lower arm from
/// (y 0.2, z 0.1) to the ball joint at (0.55, z_lo), upper from (0.25,
/// z_up_in) to (0.53, 0.32). Rocker about an x axis with the pushrod and
/// the spring each perpendicular to their arms (arms r1, r2).
fn planar(lower_outer_z: f64, upper_inner_z: f64, r1: f64, r2: f64) -> CornerGeometry {
    let po = p(0.0, 0.52, 0.13);
    let u = p(0.0, -0.26, 0.32).normalize();
    let pi = po + u * 0.40;
    let n = p(0.0, u.z, -u.y);
    let pivot = pi - n * r1;
    let axis = V3::x();
    let m = -u;
    let sr = pivot + m * r2;
    let sc = sr + axis.cross(&m) * 0.2;
    CornerGeometry {
        side: Side::Left,
        upper_front: p(0.1, 0.25, upper_inner_z),
        upper_rear: p(-0.1, 0.25, upper_inner_z),
        upper_outer: p(0.0, 0.53, 0.32),
        lower_front: p(0.1, 0.2, 0.1),
        lower_rear: p(-0.1, 0.2, 0.1),
        lower_outer: p(0.0, 0.55, lower_outer_z),
        tie_rod_inner: p(-0.08, 0.22, 0.2),
        tie_rod_outer: p(-0.08, 0.54, 0.2),
        wheel_centre: p(0.0, 0.6, 0.23),
        spin_axis: V3::y(),
        loaded_radius: 0.23,
        pushrod_outer: po,
        pushrod_inner: pi,
        rocker_pivot: pivot,
        rocker_axis: axis,
        spring_rocker: sr,
        spring_chassis: Some(sc),
        lever: None,
    }
}

/// Equal, parallel wishbones and tie rod: a parallelogram in 3-D (all
/// three links of length 0.3 along y, inner ends on one vertical plane).
fn parallelogram() -> CornerGeometry {
    let mut g = planar(0.1, 0.3, 0.06, 0.06);
    g.upper_front = p(0.1, 0.25, 0.3);
    g.upper_rear = p(-0.1, 0.25, 0.3);
    g.upper_outer = p(0.0, 0.55, 0.3);
    g.lower_front = p(0.1, 0.25, 0.1);
    g.lower_rear = p(-0.1, 0.25, 0.1);
    g.lower_outer = p(0.0, 0.55, 0.1);
    g.tie_rod_inner = p(-0.08, 0.25, 0.2);
    g.tie_rod_outer = p(-0.08, 0.55, 0.2);
    g
}

/// A decoupled axle: rockers about x axes, heave element ends straight
/// above the pivots (moving laterally), drop links straight outboard of the
/// pivots (moving vertically) down to levers on one lateral axis.
fn decoupled() -> AxleKinematics {
    let mut g = planar(0.1, 0.3, 0.06, 0.06);
    g.rocker_axis = p(1.0, 0.0, 0.08).normalize();
    g.spring_rocker = g.rocker_pivot + p(0.0, -0.01, 0.06);
    g.spring_chassis = None;
    let dl = g.rocker_pivot + p(0.0, 0.05, 0.0);
    let arm = p(dl.x, dl.y, dl.z - 0.15);
    g.lever = Some(Lever { drop_link_rocker: dl, arm, axis_point: p(arm.x - 0.05, arm.y, arm.z) });
    // Non-planar wishbones so the test is 3-D: rake the upper axis.
    g.upper_front = p(0.1, 0.25, 0.31);
    g.upper_rear = p(-0.1, 0.26, 0.29);
    AxleKinematics::of_geometry(g, Layout::Decoupled)
}

fn ctx() -> AxleContext {
    AxleContext { front: true, wheelbase: 1.53, cg_height: 0.28, brake_share: 0.6, drive_share: 0.0 }
}

/// Parallel equal wishbones: the upright translates, so camber and toe do
/// not change, and the wheel moves on the arms' circle: the lateral change
/// is sqrt(l^2 - z^2) - l with l = 0.3 m.
#[test]
fn parallel_equal_wishbones_keep_camber_and_follow_the_arc() {
    let k = AxleKinematics::of_geometry(parallelogram(), Layout::Corner { bar: false });
    let s = sweep(&k, &ctx(), SweepKind::Bump, -0.05, 0.05, 0.005);
    assert_eq!(s.points.len(), 21);
    for o in &s.points {
        assert!(o.camber.abs() < 1e-10, "camber {} at {}", o.camber, o.travel);
        assert!(o.toe.abs() < 1e-10, "toe {} at {}", o.toe, o.travel);
        let arc = (0.3f64.powi(2) - o.travel.powi(2)).sqrt() - 0.3;
        assert!((o.track_change - arc).abs() < 1e-10, "{} vs {arc}", o.track_change);
    }
}

/// Front-view four-bar: with the wishbone axes along x the front view is a
/// planar four-bar; the upper ball joint must sit where the two circles
/// (about the upper pivot and about the lower ball joint) intersect, and the
/// lower ball joint on its circle about the lower axis.
#[test]
fn planar_four_bar_matches_circle_intersection() {
    let g = planar(0.1, 0.3, 0.06, 0.06);
    let k = AxleKinematics::of_geometry(g, Layout::Corner { bar: false });
    let c = &k.left;
    let mut q = super::state::CornerState::design(&g);
    let lu = Vector2::new(0.53 - 0.25, 0.32 - 0.3).norm();
    let coupler: Vector2<f64> = Vector2::new(0.53 - 0.55, 0.32 - 0.1);
    for travel in [-0.04, -0.02, 0.01, 0.03, 0.05] {
        q = solve(c, &q, Inputs { travel, rack: 0.0 }).unwrap();
        let lo = q.upright(&g, g.lower_outer);
        let uo = q.upright(&g, g.upper_outer);
        let a = Vector2::new(lo.y, lo.z);
        let b = Vector2::new(0.25, 0.3);
        // Circle-circle intersection (the upper solution branch).
        let (r0, r1): (f64, f64) = (coupler.norm(), lu);
        let d = (b - a).norm();
        let along = (r0 * r0 - r1 * r1 + d * d) / (2.0 * d);
        let h = (r0 * r0 - along * along).sqrt();
        let e = (b - a) / d;
        let base = a + e * along;
        let cands = [base + Vector2::new(-e.y, e.x) * h, base - Vector2::new(-e.y, e.x) * h];
        let best = cands.iter().map(|c| (c - Vector2::new(uo.y, uo.z)).norm()).fold(f64::INFINITY, f64::min);
        assert!(best < 1e-10, "upper ball joint off the circles by {best}");
        assert!(uo.x.abs() < 1e-12, "planar motion stays in its plane");
        let lower_arm = (Vector2::new(lo.y, lo.z) - Vector2::new(0.2, 0.1)).norm();
        assert!((lower_arm - 0.35_f64).abs() < 1e-12);
    }
}

/// A rocker with both links perpendicular to their arms transmits travel in
/// the arm ratio: spring travel / pushrod-end travel = r2 / r1.
#[test]
fn rocker_matches_its_lever_ratio() {
    for (r1, r2) in [(0.06, 0.06), (0.05, 0.08), (0.07, 0.035)] {
        let g = planar(0.1, 0.3, r1, r2);
        let k = AxleKinematics::of_geometry(g, Layout::Corner { bar: false });
        let pos = k.solve(&k.design(), [Inputs::default(); 2]).unwrap();
        let rate = pos.velocities[0][0].rocker;
        let pushrod_dir = (g.pushrod_inner - g.pushrod_outer).normalize();
        let push = pushrod_dir.dot(&g.rocker_axis.cross(&(g.pushrod_inner - g.rocker_pivot))) * rate;
        let spring = k.spring_installation(&pos).x;
        assert!((spring.abs() / push.abs() - r2 / r1).abs() < 1e-12, "{} vs {}", spring / push, r2 / r1);
    }
}

/// The decoupled mechanism: heave leaves the roll element where it is (the
/// levers turn together about their common axis: exactly, at any travel),
/// and roll leaves the heave element still to first order (its motion is
/// even in the roll angle and its rate at static is zero).
#[test]
fn decoupled_heave_and_roll_do_not_cross_couple() {
    let k = decoupled();
    let pos = k.solve(&k.design(), [Inputs::default(); 2]).unwrap();
    let (h, r) = (k.spring_installation(&pos), k.lever_installation(&pos));
    assert!(h.dot(&Vector2::new(1.0, -1.0)).abs() < 1e-12, "heave element in roll {h}");
    assert!(r.dot(&Vector2::new(1.0, 1.0)).abs() < 1e-12, "roll element in heave {r}");
    assert!(h.dot(&Vector2::new(1.0, 1.0)) > 0.1 && r.dot(&Vector2::new(1.0, -1.0)) > 0.1);
    let heave = sweep(&k, &ctx(), SweepKind::Heave, -0.03, 0.03, 0.001);
    assert_eq!(heave.points.len(), 61);
    let mut start = k.design();
    for x in (-30..=30).map(|i| i as f64 * 1e-3) {
        let p = k.solve(&start, [Inputs { travel: x, rack: 0.0 }; 2]).unwrap();
        assert!(k.lever_travel(&p).abs() < 1e-12, "roll element moved {} in heave {x}", k.lever_travel(&p));
        start = p.corners;
    }
    let roll = sweep(&k, &ctx(), SweepKind::Roll, -0.03, 0.03, 0.01);
    let h0 = roll.points[3].spring_length;
    for i in 0..3 {
        let (lo, hi) = (roll.points[i].spring_length - h0, roll.points[6 - i].spring_length - h0);
        assert!((lo - hi).abs() < 1e-9, "heave element motion in roll is not even: {lo} vs {hi}");
    }
}

/// Rotation vector from `a` to `b` for small rotations: vee((D - D^T)/2)
/// with D = b a^T, exact to O(theta^3) (acos-based logs lose precision
/// near the identity).
fn rotation_vector(a: &Rotation3<f64>, b: &Rotation3<f64>) -> V3 {
    let d = (b * a.inverse()).into_inner();
    V3::new(d[(2, 1)] - d[(1, 2)], d[(0, 2)] - d[(2, 0)], d[(1, 0)] - d[(0, 1)]) / 2.0
}

/// Implicit-function derivatives equal central finite differences of the
/// solved positions (step 1e-6 m: truncation ~1e-12, round-off ~1e-10).
#[test]
fn ift_derivatives_match_finite_differences() {
    let k = decoupled();
    let c = &k.left;
    let h = 1e-6;
    for (travel, rack) in [(0.0, 0.0), (0.02, 0.0), (-0.015, 0.01)] {
        let base = Inputs { travel, rack };
        let q0 = solve(c, &super::state::CornerState::design(&c.geometry), base).unwrap();
        let v = velocities(c, &q0, base).unwrap();
        for (col, du) in [(0, Inputs { travel: h, rack: 0.0 }), (1, Inputs { travel: 0.0, rack: h })] {
            let plus = solve(c, &q0, Inputs { travel: travel + du.travel, rack: rack + du.rack }).unwrap();
            let minus = solve(c, &q0, Inputs { travel: travel - du.travel, rack: rack - du.rack }).unwrap();
            let dc = (plus.wheel_centre - minus.wheel_centre) / (2.0 * h);
            let dw = rotation_vector(&minus.rotation, &plus.rotation) / (2.0 * h);
            let dphi = (plus.rocker_angle - minus.rocker_angle) / (2.0 * h);
            let dpsi = (plus.lever_angle - minus.lever_angle) / (2.0 * h);
            assert!((dc - v[col].wheel_centre).norm() < 1e-7, "dc {dc} vs {}", v[col].wheel_centre);
            assert!((dw - v[col].omega).norm() < 1e-7, "case {travel} {rack} col {col}: dw {dw} vs {}", v[col].omega);
            assert!((dphi - v[col].rocker).abs() < 1e-7 && (dpsi - v[col].lever).abs() < 1e-7);
        }
    }
    // Output derivatives: camber gain, bump steer and motion ratio.
    let s = sweep(&k, &ctx(), SweepKind::Bump, -0.01, 0.01, 1e-5);
    let mid = s.points.len() / 2;
    let (a, b, o) = (&s.points[mid - 1], &s.points[mid + 1], &s.points[mid]);
    let fd = |f: fn(&super::AxleOutputs) -> f64| (f(b) - f(a)) / (b.travel - a.travel);
    assert!((fd(|o| o.camber) - o.camber_gain).abs() < 1e-6, "{} vs {}", fd(|o| o.camber), o.camber_gain);
    assert!((fd(|o| o.toe) - o.bump_steer).abs() < 1e-6);
    let spring_rate = -fd(|o| o.spring_length);
    assert!((1.0 / spring_rate - o.motion_ratio).abs() < 1e-5, "{} vs {}", 1.0 / spring_rate, o.motion_ratio);
}

/// Virtual work: a vertical force at the wheel centre loads the spring by
/// F_z x MR (force ratio = motion ratio), and for any patch force the
/// rocker torque times the rocker rate balances F . dCP/dz.
#[test]
fn statics_agree_with_the_position_derivatives() {
    let g = planar(0.1, 0.3, 0.05, 0.07);
    let k = AxleKinematics::of_geometry(g, Layout::Corner { bar: false });
    for travel in [0.0, 0.025, -0.02] {
        let pos = k.solve(&k.design(), [Inputs { travel, rack: 0.0 }, Inputs::default()]).unwrap();
        let mr = 1.0 / k.spring_installation(&pos).x;
        let wc = pos.corners[0].wheel_centre;
        let l = loads_at(&k.left, &pos, 0, V3::new(0.0, 0.0, 1000.0), wc).unwrap();
        assert!((l.spring_force.unwrap() / 1000.0 - mr).abs() < 1e-9, "{:?} vs MR {mr}", l.spring_force);
        let f = V3::new(300.0, -1500.0, 900.0);
        let l = corner_loads(&k.left, &pos, 0, f).unwrap();
        // F . dX/dz by central differences of the upright's material point X
        // at the patch (the force acts on the upright: a braked wheel).
        let h = 1e-6;
        let q0 = &pos.corners[0];
        let material = g.wheel_centre + q0.rotation.inverse() * (q0.contact_patch(&g) - q0.wheel_centre);
        let cp = |t: f64| {
            let q = k.solve(&pos.corners, [Inputs { travel: t, rack: 0.0 }, Inputs::default()]).unwrap();
            q.corners[0].upright(&g, material)
        };
        let dcp = (cp(travel + h) - cp(travel - h)) / (2.0 * h);
        let work = f.dot(&dcp);
        assert!((l.rocker_torque * pos.velocities[0][0].rocker + work).abs() < 1e-6 * f.norm());
        // Jacking force: what the springs do not carry, F_z - F . dX/dz.
        assert!((l.jacking_force - (f.z - work)).abs() < 1e-6 * f.norm());
    }
}

/// Planar unequal wishbones: the roll centre is where the lines from each
/// contact patch through its front-view instant centre (the crossing of the
/// two wishbone lines) meet: for a symmetric axle on the centreline at
/// height h_ic (t/2) / (t/2 - y_ic)... computed here by intersecting the lines.
/// The jacking force for a lateral force is F_y times the slope of that line.
#[test]
fn roll_centre_and_jacking_match_the_wishbone_lines() {
    let g = planar(0.09, 0.3, 0.06, 0.06);
    let k = AxleKinematics::of_geometry(g, Layout::Corner { bar: false });
    let s = sweep(&k, &ctx(), SweepKind::Heave, 0.0, 0.0, 0.001);
    let o = &s.points[0];
    let line = |a: (f64, f64), b: (f64, f64)| (a, (b.0 - a.0, b.1 - a.1));
    let (la, ld) = line((0.2, 0.1), (0.55, 0.09));
    let (ua, ud) = line((0.25, 0.3), (0.53, 0.32));
    let det = ld.0 * (-ud.1) - ld.1 * (-ud.0);
    let t = ((ua.0 - la.0) * (-ud.1) - (ua.1 - la.1) * (-ud.0)) / det;
    let ic = (la.0 + ld.0 * t, la.1 + ld.1 * t);
    let fvic = o.fvic.unwrap();
    assert!((fvic[0] - ic.0).abs() < 1e-9 && (fvic[1] - ic.1).abs() < 1e-9, "{fvic:?} vs {ic:?}");
    let cp = g.contact_patch();
    // By symmetry the roll centre is on the centreline.
    let rc = (cp.z + (ic.1 - cp.z) * (0.0 - cp.y) / (ic.0 - cp.y)) - cp.z;
    assert!((o.rc_height - rc).abs() < 1e-9 && o.rc_lateral.abs() < 1e-12, "{} vs {rc}", o.rc_height);
    let pos = k.solve(&k.design(), [Inputs::default(); 2]).unwrap();
    let fy = -2000.0;
    let l = corner_loads(&k.left, &pos, 0, V3::new(0.0, fy, 0.0)).unwrap();
    let slope = (ic.1 - cp.z) / (cp.y - ic.0);
    assert!((l.jacking_force - (-fy * slope)).abs() < 1e-6, "{} vs {}", l.jacking_force, -fy * slope);
}

/// Mirror: the right corner (its own Newton solve on the mirrored
/// geometry) is the mirror image of the left at the same travel, and the
/// angles match.
#[test]
fn left_and_right_are_mirror_images() {
    let k = decoupled();
    let (gl, gr) = (&k.left.geometry, &k.right.geometry);
    for travel in [-0.03, -0.01, 0.02, 0.035] {
        let u = Inputs { travel, rack: 0.0 };
        let pos = k.solve(&k.design(), [u, u]).unwrap();
        let (ql, qr) = (&pos.corners[0], &pos.corners[1]);
        for (a, b) in [(gl.upper_outer, gr.upper_outer), (gl.tie_rod_outer, gr.tie_rod_outer)] {
            assert!((mirror(ql.upright(gl, a)) - qr.upright(gr, b)).norm() < 1e-11);
        }
        assert!((camber(ql.spin_axis(gl)) - camber(qr.spin_axis(gr))).abs() < 1e-11);
        assert!((toe(ql.spin_axis(gl)) - toe(qr.spin_axis(gr))).abs() < 1e-11);
        assert!((ql.lever_angle - qr.lever_angle).abs() < 1e-11);
    }
}

/// The sweep is continuous (each step changes camber by no more than the
/// local gain times the step, with margin for curvature) and reversible
/// (walking down from the top gives the same positions as walking up).
#[test]
fn sweep_is_continuous_and_reversible() {
    let k = decoupled();
    let s = sweep(&k, &ctx(), SweepKind::Bump, -0.03, 0.03, 0.001);
    assert_eq!(s.points.len(), 61);
    for w in s.points.windows(2) {
        let gain = w[0].camber_gain.abs().max(w[1].camber_gain.abs());
        assert!((w[1].camber - w[0].camber).abs() <= 1.1 * gain * 0.001 + 1e-12);
    }
    let mut q = k.design();
    let top = k.solve(&q, [Inputs { travel: 0.03, rack: 0.0 }, Inputs::default()]).unwrap();
    q = top.corners;
    for o in s.points.iter().rev() {
        let p = k.solve(&q, [Inputs { travel: o.travel, rack: 0.0 }, Inputs::default()]).unwrap();
        q = p.corners;
        assert!((camber(q[0].spin_axis(&k.left.geometry)) - o.camber).abs() < 1e-11);
    }
}

/// Beyond reach: parallel arms of 0.3 m stand vertical at 0.3 m of bump,
/// where the wheel centre can rise no further (a toggle of the arm). The
/// sweep stops there and says so.
#[test]
fn unreachable_travel_is_reported_where_it_happens() {
    let mut g = parallelogram();
    // A long rocker arm (0.5 m) and pushrod clear of the arms, so that the
    // wishbones, not the rocker, reach their limit first.
    g.pushrod_outer = p(0.03, 0.55, 0.2);
    g.pushrod_inner = p(0.03, 0.55, 0.7);
    g.rocker_pivot = p(0.03, 0.05, 0.7);
    g.spring_rocker = p(0.03, 0.15, 0.7);
    g.spring_chassis = Some(p(0.03, 0.15, 1.0));
    let k = AxleKinematics::of_geometry(g, Layout::Corner { bar: false });
    let s = sweep(&k, &ctx(), SweepKind::Bump, 0.0, 0.5, 0.01);
    let limit = s.upper_limit.expect("the sweep must stop");
    assert!((limit.at - 0.3).abs() < 2e-3, "{limit:?}");
    assert!(s.points.iter().all(|o| o.travel < 0.3));
}

/// An edit of rates re-applies the stored kinematics without solving them:
/// it must give exactly the setup a full resolution of the edited source
/// gives, for both shipped setups with hardpoints; an edit of a hardpoint
/// must solve again (the kinematic motion ratio moves).
#[test]
fn an_edited_resolution_equals_a_fresh_one() {
    use crate::setup::Suspension;
    for file in ["setups/fsae_2022.toml", "setups/club_single_seater.toml"] {
        let setup = crate::setup::load_setup(std::path::Path::new(file)).unwrap();
        assert!(setup.front.hardpoints.is_some(), "{file}");
        let resolved = super::resolve(&setup).unwrap();
        let soften = |s: &mut crate::setup::Setup| match &mut s.front.suspension {
            Suspension::Decoupled(d) => d.heave_spring = crate::units::Stiffness::new(0.7 * d.heave_spring.si()),
            Suspension::Corner(c) => c.spring = crate::units::Stiffness::new(0.7 * c.spring.si()),
        };
        let edited = resolved.edited(soften).unwrap();
        let mut source = setup.clone();
        soften(&mut source);
        assert_eq!(edited, super::resolve(&source).unwrap(), "{file}: rate edit");

        let move_pivot = |s: &mut crate::setup::Setup| {
            let h = s.front.hardpoints.as_mut().unwrap();
            h.rocker_pivot[2] = crate::units::Length::new(h.rocker_pivot[2].si() + 0.01);
        };
        let moved = resolved.edited(move_pivot).unwrap();
        let mut source = setup.clone();
        move_pivot(&mut source);
        assert_eq!(moved, super::resolve(&source).unwrap(), "{file}: hardpoint edit");
        assert_ne!(moved.kinematics(0), resolved.kinematics(0), "{file}: the linkage was solved again");
    }
}
