//! The pad against hand statics and the kinematics.

use super::*;
use crate::kinematics::{Resolved, resolve};
use crate::setup::{LengthAdjuster, Setup, Suspension, parse_setup};
use crate::units::STANDARD_GRAVITY as G;

fn shipped(name: &str) -> Setup {
    let path = format!("{}/setups/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    crate::setup::load_setup(std::path::Path::new(&path)).unwrap()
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
        let mut setup = shipped(name);
        for axle in [&mut setup.front, &mut setup.rear] {
            axle.adjusters = None;
            axle.sheet = None;
            axle.pad = None;
        }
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
    let mut setup = shipped("club_single_seater");
    for axle in [&mut setup.front, &mut setup.rear] {
        axle.adjusters = None;
        axle.sheet = None;
        axle.pad = None;
    }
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
/// about the lower joint by t / h (h the joints' height apart), within 5 %
/// (the wishbone arcs and the wheel centre held at its height).
#[test]
fn camber_shim_turns_the_upright_as_the_kinematics_give() {
    let mut setup = shipped("club_single_seater");
    for axle in [&mut setup.front, &mut setup.rear] {
        axle.adjusters = None;
        axle.sheet = None;
        axle.pad = None;
    }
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

    let height = h.upper_outer[2].si() - h.lower_outer[2].si();
    let gain = moved.corners.fl.camber - base.corners.fl.camber;
    assert!((gain - t / height).abs() < 0.05 * t / height, "camber gained {gain} rad, t/h = {}", t / height);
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
