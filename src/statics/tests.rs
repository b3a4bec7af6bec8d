//! The pad against hand statics and the kinematics.

use super::*;
use crate::kinematics::{Resolved, resolve};
use crate::setup::{LengthAdjuster, Setup, Suspension, parse_setup};
use crate::units::STANDARD_GRAVITY as G;

fn shipped(name: &str) -> Setup {
    let path = format!("{}/setups/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    crate::setup::load_setup(std::path::Path::new(&path)).unwrap()
}

/// A shipped setup without its adjusters, pad data and sheet: the car at
/// its hardpoints, each test adding the adjuster it studies.
fn bare(name: &str) -> Setup {
    let mut setup = shipped(name);
    for axle in [&mut setup.front, &mut setup.rear] {
        axle.adjusters = None;
        axle.sheet = None;
        axle.pad = None;
    }
    setup
}

fn solve(setup: &Setup) -> (Resolved, Equilibrium) {
    let resolved = resolve(setup).unwrap();
    let eq = Pad::new(&resolved).unwrap().solve().unwrap();
    (resolved, eq)
}

fn loads(eq: &Equilibrium) -> [f64; 4] {
    eq.corners.all().map(|c| c.load)
}

/// Sum of the corner loads is m g (heave equilibrium; Newton's residual is
/// 1e-9 m g per equation, so 1e-8 relative covers it), and a car symmetric
/// about its centreline has 50 % cross weight. Without perches the springs
/// are preloaded so the design position is static: no travel, no body motion
/// (the residual's 1e-9 m g over a wheel rate of 10 N/mm and more is far
/// below 1e-9 m).
#[test]
fn weight_balance_symmetry_and_the_design_position() {
    for name in ["fsae_2022", "club_single_seater", "road_car_hatchback"] {
        let setup = bare(name);
        let (resolved, eq) = solve(&setup);
        let weight = crate::ride::mass_breakdown(&resolved).unwrap().total * G;
        assert!((loads(&eq).iter().sum::<f64>() - weight).abs() <= 1e-8 * weight, "{name}");
        assert!((eq.cross_weight - 0.5).abs() < 1e-9, "{name}: {}", eq.cross_weight);
        for c in eq.corners.all() {
            assert!(c.travel.abs() < 1e-9 && c.ride_height_change.abs() < 1e-9, "{name}: {c:?}");
        }
        assert!(eq.iterations <= 10, "{name}: {} iterations", eq.iterations);
    }
}

/// A perch change on one corner of a car on corner springs without bars
/// moves the cross weight by what the warp stiffness gives (hand statics,
/// derived here, independent of the solver):
///
/// Let k_i be each corner's ride rate (wheel rate k/MR^2 in series with the
/// tyre). A perch change dp at FL acts as a jack of MR dp in FL's spring
/// chain. The load changes dF carry no net force, pitch or roll moment, so
/// dF = a (1, -1, -t_f/t_r, t_f/t_r) (fl, fr, rl, rr). Each spring's
/// deflection is the jack less a rigid-body motion r (affine in the corner's
/// position), dF_i = k_i (jack_i - r_i); an affine r has no warp,
/// (r_fl - r_fr)/t_f - (r_rl - r_rr)/t_r = 0, so
/// a = (MR dp / t_f) / [(1/k_fl + 1/k_fr)/t_f + (t_f/t_r^2)(1/k_rl + 1/k_rr)],
/// and the cross weight (FR + RL)/W moves by -a (1 + t_f/t_r)/W.
/// The model is linear here (springs stay compressed, tyres on the pad), so
/// the budget is Newton's 1e-9 m g residual: 1e-8 on the fraction.
#[test]
fn perch_change_moves_cross_weight_by_the_warp_stiffness() {
    let mut setup = shipped("road_car_hatchback");
    for axle in [&mut setup.front, &mut setup.rear] {
        if let Suspension::Corner(c) = &mut axle.suspension {
            c.bar_rate = None;
            c.bar_motion_ratio = None;
        }
        axle.bump_stop = None;
        axle.sheet = None;
        axle.adjusters = Some(crate::setup::Adjusters {
            perch: Some(LengthAdjuster::new(0.03, 0.03, 0.0, 0.06)),
            ..Default::default()
        });
    }
    let (resolved, base) = solve(&setup);
    let dp = 0.002;
    let fl_perch = Adjuster::parse("fl_perch", &resolved).unwrap();
    let moved = solve_with(&resolved, fl_perch, 0.03 + dp, &base).unwrap();

    let ride_rate = |a: &crate::setup::Axle| {
        let Suspension::Corner(c) = &a.suspension else { unreachable!() };
        let wheel = c.spring.si() / c.motion_ratio.si().powi(2);
        (wheel * a.tyre_rate.si() / (wheel + a.tyre_rate.si()), c.motion_ratio.si())
    };
    let (kf, mr) = ride_rate(&setup.front);
    let (kr, _) = ride_rate(&setup.rear);
    let (tf, tr) = (setup.front.track.si(), setup.rear.track.si());
    let a = (mr * dp / tf) / ((2.0 / kf) / tf + tf / (tr * tr) * (2.0 / kr));
    let weight = loads(&base).iter().sum::<f64>();
    let expected = -a * (1.0 + tf / tr) / weight;
    let got = moved.cross_weight - base.cross_weight;
    assert!((got - expected).abs() < 1e-8, "cross weight moved {got}, hand statics {expected}");
    assert!(expected.abs() > 1e-3, "the case must move the cross weight visibly: {expected}");
    // The load pattern is the warp pattern.
    let d: Vec<f64> = loads(&moved).iter().zip(loads(&base)).map(|(m, b)| m - b).collect();
    assert!((d[0] + d[1]).abs() < 1e-5 && (d[2] + d[3]).abs() < 1e-5, "{d:?}");
    assert!((d[2] / d[0] + tf / tr).abs() < 1e-6, "{d:?}");
}

/// A pushrod lengthened by dL on both front corners: the axle's loads stay
/// (a symmetric change moves no load on a flat pad). With springs rigid
/// next to the tyres (the limit case: rates x1000, preloads carrying the
/// same weight) the spring keeps its length and the rocker its angle, so the
/// wheel drops by the travel at which the lengthened linkage puts the
/// rocker back where it was: found here by the kinematics alone (a secant
/// on the rocker angle); the ride height rises by as much. Budget: the
/// spring's deflection change as the motion ratio moves, about 2 % of the
/// change at the real rate (measured), so 2e-5 of it at x1000; 1e-4.
#[test]
fn pushrod_length_changes_ride_height_as_the_linkage_gives() {
    let mut setup = bare("club_single_seater");
    setup.front.adjusters = Some(crate::setup::Adjusters {
        pushrod: Some(LengthAdjuster::new(0.0, 0.0, -0.01, 0.01)),
        ..Default::default()
    });
    if let Suspension::Corner(c) = &mut setup.front.suspension {
        c.spring = crate::units::Stiffness::new(c.spring.si() * 1000.0);
    }
    let (resolved, base) = solve(&setup);
    let dl = 0.5e-3;
    let mut moved_setup = setup.clone();
    for name in ["fl_pushrod", "fr_pushrod"] {
        Adjuster::parse(name, &resolved).unwrap().set(&mut moved_setup, dl).unwrap();
    }
    let (_, moved) = solve(&moved_setup);

    // The kinematics alone: rocker angle of the plain linkage at the base
    // travel, then the travel at which the lengthened one has that angle.
    let h = setup.front.hardpoints.as_ref().unwrap();
    let plain = crate::kinematics::AxleKinematics::new(h, &setup.front.suspension);
    let mut longer = plain.clone();
    longer.left.links.iter_mut().find(|l| l.name == "pushrod").unwrap().length += dl;
    let rocker = |axle: &crate::kinematics::AxleKinematics, z: f64| {
        let inputs = [crate::kinematics::Inputs { travel: z, rack: 0.0 }; 2];
        axle.solve(&axle.design(), inputs).unwrap().corners[0].rocker_angle
    };
    let z0 = base.corners.fl.travel;
    let target = rocker(&plain, z0);
    let (mut za, mut zb) = (z0, z0 - 1e-3);
    for _ in 0..30 {
        let (fa, fb) = (rocker(&longer, za) - target, rocker(&longer, zb) - target);
        if fa == fb {
            break;
        }
        (za, zb) = (za - fa * (za - zb) / (fa - fb), za);
    }
    let drop = z0 - za;
    let rise = moved.corners.fl.ride_height_change - base.corners.fl.ride_height_change;
    assert!(drop > 0.2e-3, "lengthening the pushrod lowers the wheel: {drop}");
    assert!((rise - drop).abs() < 1e-4 * drop, "ride height rose {rise} m, the linkage gives {drop} m");
    assert!((moved.cross_weight - 0.5).abs() < 1e-9);
}

/// A camber shim of t moves the upper ball joint inboard on the upright,
/// the wishbone legs keeping their lengths. The kinematic solve of that
/// shimmed corner, built here from the hardpoints by hand, at the wheel
/// travel the pad found, gives the camber the pad must show (to the pad:
/// turned by the body's pitch and roll); budget: the two Newton solves'
/// 1e-12 m residuals, 1e-9 rad. And the closed form: the upright turns
/// about the lower joint L, the shimmed upper joint U moving out by t. For
/// a small rotation w, U moves by w x (U - L); with r = U - L = (dx, 0, h)
/// (dx < 0: caster), its outward part is w_z dx - w_x h = -t. The tie rod
/// (outer end T) holds T's outward motion at nil: w_z (T - L)_x = w_x
/// (T - L)_z. So the camber, w_x, is t / (h - dx (T - L)_z / (T - L)_x):
/// t / h without caster; the club car's 8 deg make it 5 % less. Within 5 %
/// (the wishbone arcs, the wheel centre held at its height).
#[test]
fn camber_shim_turns_the_upright_as_the_kinematics_give() {
    let mut setup = bare("club_single_seater");
    setup.front.adjusters = Some(crate::setup::Adjusters {
        camber_shim: Some(crate::setup::CamberShim {
            point: crate::setup::ShimPoint::UpperOuter,
            position: crate::setup::PerSide {
                left: crate::units::Length::new(0.0),
                right: crate::units::Length::new(0.0),
            },
            range: [crate::units::Length::new(-0.003), crate::units::Length::new(0.003)],
        }),
        ..Default::default()
    });
    let (resolved, base) = solve(&setup);
    let t = 0.5e-3;
    let moved = solve_with(&resolved, Adjuster::parse("fl_camber_shim", &resolved).unwrap(), t, &base).unwrap();

    let h = setup.front.hardpoints.as_ref().unwrap();
    let geometry = crate::kinematics::CornerGeometry::left(h);
    let mut shimmed = crate::kinematics::Constraints::of(&geometry);
    let joint = geometry.upper_outer;
    for link in &mut shimmed.links {
        if link.a == crate::kinematics::End::Upright(joint) {
            link.a = crate::kinematics::End::Upright(joint - nalgebra::Vector3::y() * t);
        }
    }
    let inputs = crate::kinematics::Inputs { travel: moved.corners.fl.travel, rack: 0.0 };
    let corner =
        crate::kinematics::solve_corner(&shimmed, &crate::kinematics::CornerState::design(&geometry), inputs).unwrap();
    let body = nalgebra::Rotation3::from_axis_angle(&nalgebra::Vector3::y_axis(), moved.pitch)
        * nalgebra::Rotation3::from_axis_angle(&nalgebra::Vector3::x_axis(), moved.roll);
    let expected = crate::kinematics::camber(body * corner.spin_axis(&geometry));
    assert!(
        (moved.corners.fl.camber - expected).abs() < 1e-9,
        "pad {} rad, kinematics {expected} rad",
        moved.corners.fl.camber
    );

    let (u, l, tie) = (h.upper_outer.map(|c| c.si()), h.lower_outer.map(|c| c.si()), h.tie_rod_outer.map(|c| c.si()));
    let (dx, height) = (u[0] - l[0], u[2] - l[2]);
    let lever = height - dx * (tie[2] - l[2]) / (tie[0] - l[0]);
    let gain = moved.corners.fl.camber - base.corners.fl.camber;
    assert!((gain - t / lever).abs() < 0.05 * t / lever, "camber gained {gain} rad, t / lever = {}", t / lever);
}

/// A bar position writes the bar rate from its table; a change past the
/// range, a fractional bar position and a part turn of a whole-turn
/// adjuster are refused, naming it.
#[test]
fn adjuster_positions_are_checked() {
    let text =
        std::fs::read_to_string(format!("{}/setups/club_single_seater.toml", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let mut setup = parse_setup(&text, "club").unwrap();
    setup.front.adjusters = Some(crate::setup::Adjusters {
        pushrod: Some(LengthAdjuster {
            pitch: Some(crate::units::Length::new(1e-3)),
            whole_turns: true,
            ..LengthAdjuster::new(0.0, 0.0, -0.005, 0.005)
        }),
        bar: Some(crate::setup::BarAdjuster {
            rates: [10.0, 15.0, 20.0, 25.0].map(|r| crate::units::Stiffness::new(r * 1e3)).to_vec(),
        }),
        ..Default::default()
    });
    let bar = Adjuster::parse("front_bar", &setup).unwrap();
    assert_eq!(bar.position(&setup), 3.0, "the club car's 20 N/mm is the third rate");
    let mut edited = setup.clone();
    bar.set(&mut edited, 4.0).unwrap();
    let Suspension::Corner(c) = &edited.front.suspension else { unreachable!() };
    assert_eq!(c.bar_rate.unwrap().si(), 25e3);
    let err = bar.set(&mut edited, 5.0).unwrap_err().to_string();
    assert!(err.contains("front_bar") && err.contains("range"), "{err}");
    assert!(bar.set(&mut edited, 2.5).unwrap_err().to_string().contains("whole positions"));
    // A rate between positions (an optimiser's) reads as between them, and
    // a step goes to the next position in its direction.
    if let Suspension::Corner(c) = &mut edited.front.suspension {
        c.bar_rate = Some(crate::units::Stiffness::new(17.5e3));
    }
    assert_eq!(bar.position(&edited), 2.5);
    assert_eq!(bar.apply(&edited, Change::By(1.0)), 3.0);
    assert_eq!(bar.apply(&edited, Change::By(-1.0)), 2.0);
    assert!(bar.show(&edited, 2.5).starts_with("between 2 and 3"), "{}", bar.show(&edited, 2.5));
    let push = Adjuster::parse("fl_pushrod", &setup).unwrap();
    let change = push.parse_change(&setup, "+1.5turn").unwrap();
    let err = push.set(&mut edited, push.apply(&setup, change)).unwrap_err().to_string();
    assert!(err.contains("fl_pushrod") && err.contains("whole turns"), "{err}");
    assert_eq!(push.parse_change(&setup, "+2turns").unwrap(), Change::By(2e-3));
    assert_eq!(push.parse_change(&setup, "-1 mm").unwrap(), Change::By(-1e-3));
    assert_eq!(push.parse_change(&setup, "3mm").unwrap(), Change::To(3e-3));
    assert!(push.parse_change(&setup, "+2").unwrap_err().to_string().contains("needs a unit"));
    for bad in ["front_pushrod", "fl_spring", "xx_pushrod", "rl_bar", "pushrod"] {
        let err = Adjuster::parse(bad, &setup).unwrap_err().to_string();
        assert!(err.contains(bad), "{err}");
    }
}

/// Without hardpoints the typed motion ratio is the whole linkage: a perch
/// change dp on both front corners keeps the front loads (a symmetric
/// change on a flat pad), so each spring keeps its compression
/// c = p + z / MR and the front rises by exactly MR dp (budget: Newton's
/// residual over the wheel rate, below 1e-9 m); the rear stays within the
/// pitch's share.
#[test]
fn perch_on_typed_motion_ratios_raises_the_corner_by_mr_times_the_change() {
    let mut setup = shipped("road_car_hatchback");
    for axle in [&mut setup.front, &mut setup.rear] {
        axle.sheet = None;
        axle.pad = None;
        axle.adjusters = Some(crate::setup::Adjusters {
            perch: Some(LengthAdjuster::new(0.0, 0.0, -0.05, 0.05)),
            ..Default::default()
        });
    }
    let (resolved, base) = solve(&setup);
    let mut moved = resolved.source().clone();
    let dp = 3e-3;
    for name in ["fl_perch", "fr_perch"] {
        Adjuster::parse(name, &resolved).unwrap().set(&mut moved, dp).unwrap();
    }
    let (_, after) = solve(&moved);
    let Suspension::Corner(c) = &setup.front.suspension else { unreachable!() };
    let mr = c.motion_ratio.si();
    for (a, b) in [(&after.corners.fl, &base.corners.fl), (&after.corners.fr, &base.corners.fr)] {
        let rise = a.ride_height_change - b.ride_height_change;
        assert!((rise - mr * dp).abs() < 1e-9, "rose {rise} m, MR dp = {} m", mr * dp);
        assert!((a.load - b.load).abs() < 1e-6, "front loads stay");
    }
}

/// Damper clicks: the club car's corner dampers click together (one
/// coefficient per axle in the ride models). Its map lists the coefficient
/// at each click and the setup's 3800 N s/m is click 6; one click more is
/// click 7, 4050 N s/m. The statics do not see dampers (nothing on the pad
/// moves), and a damping ratio c / (2 sqrt(k m)) is linear in the
/// coefficient, so both of the axle's ratios scale by 4050 / 3800 exactly
/// (1e-12: the division's rounding).
#[test]
fn a_damper_click_moves_the_damping_ratios_by_the_click_map_and_nothing_on_the_pad() {
    let setup = shipped("club_single_seater");
    let clicks = Adjuster::parse("front_clicks", &setup).unwrap();
    assert_eq!(clicks.kind, Kind::Clicks);
    assert_eq!(clicks.position(&setup), 6.0);
    assert_eq!(clicks.range(&setup), (0.0, 11.0));
    assert_eq!(clicks.show(&setup, 6.0), "6 (3800 N s/m)");
    let (_, before) = solve(&setup);
    let mut moved = setup.clone();
    let to = clicks.apply(&setup, clicks.parse_change(&setup, "+1").unwrap());
    clicks.set(&mut moved, to).unwrap();
    let Suspension::Corner(c) = &moved.front.suspension else { panic!("corner layout") };
    assert_eq!(c.damper.si(), 4050.0);
    let spec = moved.front.dampers.as_ref().unwrap().corner.as_ref().unwrap();
    assert_eq!(spec.clicks.as_ref().unwrap()["ls"], 7, "the damper's record of its clicks follows");
    let (_, after) = solve(&moved);
    for (b, a) in [
        (before.axles.front.heave_damping_ratio, after.axles.front.heave_damping_ratio),
        (before.axles.front.roll_damping_ratio, after.axles.front.roll_damping_ratio),
    ] {
        assert!((a / b - 4050.0 / 3800.0).abs() < 1e-12, "{b} -> {a}");
    }
    assert_eq!(before.axles.rear, after.axles.rear);
    assert_eq!(loads(&before), loads(&after));
    assert_eq!(before.corners.fl.ride_height, after.corners.fl.ride_height);
    // Whole clicks, inside the map, plain numbers.
    let refused = |text: &str| {
        let change = clicks.parse_change(&setup, text);
        change.and_then(|c| clicks.set(&mut setup.clone(), clicks.apply(&setup, c))).unwrap_err().to_string()
    };
    assert!(refused("6.5").contains("whole clicks only"), "{}", refused("6.5"));
    assert!(refused("12").contains("runs out of its range [0 (2600 N s/m), 11 (5200 N s/m)]"), "{}", refused("12"));
    assert!(refused("+1mm").contains("clicks are a plain number"), "{}", refused("+1mm"));
}

/// The FSAE car's dampers (decoupled: a heave and a roll damper per axle)
/// were designed for a damping ratio and lie between clicks of a ratio map
/// (300 N s/m at click 0, 5 % a click): 503.2 N s/m is click
/// ln(503.2 / 300) / ln(1.05) = 10.6, between 10 and 11. A click up goes to
/// click 11, 300 * 1.05^11 N s/m. On typed motion ratios (no hardpoints:
/// constant installation ratios, so the springs' preload adds no geometric
/// stiffness) the pad's damping ratio is the Ride tab's quarter-car one:
/// the pad's wheel rate is then a central difference of forces linear in
/// the travel, exact but for rounding (1e-6 leaves room for the Newton
/// residual's 1e-9 m g over the rate). With hardpoints the pad's tangent
/// rate adds the preload times the change of the installation ratio with
/// travel (0.7 % on this car's front), as `docs/statics.md` says.
#[test]
fn decoupled_dampers_click_from_between_clicks_and_match_the_ride_damping_ratio() {
    let setup = shipped("fsae_2022");
    let heave = Adjuster::parse("front_heave_clicks", &setup).unwrap();
    let now = heave.position(&setup);
    assert!(now > 10.0 && now < 11.0, "{now}");
    assert!(heave.show(&setup, now).starts_with("between 10 and 11"), "{}", heave.show(&setup, now));
    let mut moved = setup.clone();
    heave.set(&mut moved, heave.apply(&setup, Change::By(1.0))).unwrap();
    let Suspension::Decoupled(d) = &moved.front.suspension else { panic!("decoupled layout") };
    assert!((d.heave_damper.si() - 300.0 * 1.05f64.powi(11)).abs() < 1e-9, "{}", d.heave_damper);
    assert!(
        Adjuster::parse("front_roll_clicks", &setup).is_ok() && Adjuster::parse("rear_heave_clicks", &setup).is_ok()
    );
    let e = Adjuster::parse("front_clicks", &setup).unwrap_err().to_string();
    assert!(e.contains("front_heave_clicks"), "{e}");

    let mut typed = setup.clone();
    for axle in [&mut typed.front, &mut typed.rear] {
        axle.hardpoints = None;
        axle.adjusters = None;
    }
    let (resolved, eq) = solve(&typed);
    let ride = crate::ride::ride_report(&resolved).unwrap();
    for (pad, ride) in [(&eq.axles.front, &ride.front), (&eq.axles.rear, &ride.rear)] {
        let rel = |a: f64, b: f64| ((a - b) / b).abs();
        assert!(
            rel(pad.heave_damping_ratio, ride.damping_ratio) < 1e-6,
            "{} {}",
            pad.heave_damping_ratio,
            ride.damping_ratio
        );
        assert!(
            rel(pad.roll_damping_ratio, ride.damping_ratio_roll) < 1e-6,
            "{} {}",
            pad.roll_damping_ratio,
            ride.damping_ratio_roll
        );
    }
}

/// With hardpoints, the pad's tangent heave rate is k g^2 + F dg/dz per
/// wheel (g: spring compression per wheel travel): Ride's wheel rate k g^2
/// plus the preload's geometric stiffness. The preload F carries the car's
/// weight whatever the spring, so the difference does not change with k:
/// doubling and quadrupling the FSAE front heave spring leaves it where it
/// is (within 1e-8 of the stiffest rate: the central difference's
/// truncation and rounding over 1e-5 m), and it is not zero (the linkage's
/// ratio changes with travel).
#[test]
fn the_pad_rate_adds_the_preloads_geometric_stiffness_to_the_ride_rate() {
    let difference = |factor: f64| {
        let mut setup = shipped("fsae_2022");
        if let Suspension::Decoupled(d) = &mut setup.front.suspension {
            d.heave_spring = crate::units::Stiffness::new(d.heave_spring.si() * factor);
        }
        let (resolved, eq) = solve(&setup);
        let ride = crate::ride::ride_report(&resolved).unwrap();
        (eq.axles.front.heave_wheel_rate - ride.front.wheel_rate_heave, ride.front.wheel_rate_heave)
    };
    let (d1, _) = difference(1.0);
    assert!(d1.abs() > 1e-3 * 40_000.0, "{d1}");
    for factor in [2.0, 4.0] {
        let (d, rate) = difference(factor);
        assert!((d - d1).abs() < 1e-8 * rate, "x{factor}: {d} against {d1}");
    }
}

/// The click kind is the adjuster the map counts: `bump` and `rebound` give
/// `bump_clicks` and `rebound_clicks` (the names), another name
/// `clicks`; a damper with a force-velocity curve has no click adjuster
/// (the map gives only the linear coefficient at each click).
#[test]
fn click_kinds_follow_the_maps_adjuster_and_a_curve_has_none() {
    let mut setup = shipped("club_single_seater");
    let spec = setup.front.dampers.as_mut().unwrap().corner.as_mut().unwrap();
    spec.click_map.as_mut().unwrap().adjuster = "rebound".into();
    spec.clicks = Some([("rebound".to_string(), 6)].into_iter().collect());
    let rebound = Adjuster::parse("front_rebound_clicks", &setup).unwrap();
    assert_eq!((rebound.kind, rebound.position(&setup)), (Kind::ReboundClicks, 6.0));
    let e = Adjuster::parse("front_clicks", &setup).unwrap_err().to_string();
    assert!(e.contains("front_rebound_clicks"), "{e}");
    let mut written = setup.clone();
    rebound.set(&mut written, 8.0).unwrap();
    let keys = rebound.keys(&written);
    let shown: Vec<String> = keys.iter().map(|(k, v)| format!("{k}={v}")).collect();
    assert_eq!(shown, ["front.suspension.corner.damper=\"4300 N s/m\"", "front.dampers.corner.clicks.rebound=8"]);
    setup.rear.dampers.as_mut().unwrap().corner.as_mut().unwrap().click_map.as_mut().unwrap().adjuster = "bump".into();
    assert_eq!(Adjuster::parse("rear_bump_clicks", &setup).unwrap().kind, Kind::BumpClicks);
    let rear = setup.rear.dampers.as_mut().unwrap().corner.as_mut().unwrap();
    rear.ls_bump = Some(crate::units::Damping::new(5000.0));
    assert!(!adjusters_of(&setup).iter().any(|a| a.to_string() == "rear_bump_clicks"), "a curve: no clicks");
}

/// A spring free length shorter than the spring's compression at the
/// static position would give a negative spring length (the hatchback's
/// front coil, 3.7 kN on 28 N/mm, is compressed about 131 mm: a 100 mm free
/// length printed -31 mm with exit 0). It is refused, naming the field, the
/// free length and the compression; the shipped 330 mm stands.
#[test]
fn a_free_length_shorter_than_the_compression_is_refused() {
    let mut setup = shipped("road_car_hatchback");
    let (_, eq) = solve(&setup);
    let compression = eq.corners.fl.spring_compression;
    assert!((compression - 0.131).abs() < 2e-3, "{compression}");
    setup.front.pad.as_mut().unwrap().spring_free_length = Some(crate::units::Length::new(0.100));
    let resolved = resolve(&setup).unwrap();
    let e = Pad::new(&resolved).unwrap().solve().unwrap_err().to_string();
    assert!(
        e.contains("front.pad.spring_free_length = 100.0 mm") && e.contains("131.2 mm"),
        "names the field, the free length and the compression: {e}"
    );
}
