//! The yaw moment diagram against independent results: the linear bicycle
//! model (derivatives and hand-solved steady states), left-right symmetry
//! of a symmetric car with Magic Formula tyres, and the effect of front
//! roll stiffness on balance.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use setupbench::handling::{AxleTyre, HandlingCar, Solver, SolverSettings, YmdMode, YmdRequest, yaw_moment_diagram};
use setupbench::setup::{EMBEDDED_DEFAULT, Setup, SetupOrigin, Suspension, load_setup, parse_setup};
use setupbench::units::Stiffness;

/// Cornering stiffness of one tyre, front and rear [N/rad].
const C_F: f64 = 30_000.0;
const C_R: f64 = 36_000.0;

fn fsae() -> Setup {
    parse_setup(EMBEDDED_DEFAULT, "t").unwrap()
}

/// The Table 3.1 car on linear tyres, parallel steer, no alignment.
fn linear_car() -> HandlingCar {
    let mut setup = fsae();
    setup.front.alignment = None;
    setup.rear.alignment = None;
    setup.steering = None;
    let tyres =
        [Some(AxleTyre::Linear { cornering_stiffness: C_F }), Some(AxleTyre::Linear { cornering_stiffness: C_R })];
    HandlingCar::with_tyres(&setupbench::kinematics::resolve(&setup).unwrap(), tyres).unwrap()
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// With linear tyres the derivatives at the origin are the bicycle model's,
/// with axle stiffnesses 2 C: N_beta = b C_r - a C_f and N_delta = a C_f.
/// The slopes of the diagram's lines (a_y re-solved) are the bicycle
/// model's total derivatives N_beta + N_r Y_beta / (m V - Y_r), with
/// N_r = -(a^2 C_f + b^2 C_r) / V and Y_r = (b C_r - a C_f) / V.
#[test]
fn derivatives_at_origin_equal_the_bicycle_model() {
    let car = linear_car();
    let (a, b, m) = (car.a, car.b, car.mass);
    let (cf, cr) = (2.0 * C_F, 2.0 * C_R);
    for speed in [10.0, 15.0, 30.0] {
        let solver = Solver::new(&car, YmdMode::ConstantSpeed { speed }, SolverSettings::default()).unwrap();
        let origin = solver.solve(0.0, 0.0, 0.0);
        assert!(origin.converged && origin.ay == 0.0 && origin.n == 0.0);
        let d = solver.derivatives(&origin);
        let n_beta = b * cr - a * cf;
        let n_delta = a * cf;
        // 1e-6 relative (the figure); achieved about 1e-10.
        assert!(relative(d.stability, n_beta) < 1e-6, "{} vs {n_beta}", d.stability);
        assert!(relative(d.control, n_delta) < 1e-6, "{} vs {n_delta}", d.control);

        let (y_beta, y_delta) = (-(cf + cr), cf);
        let y_r = (b * cr - a * cf) / speed;
        let n_r = -(a * a * cf + b * b * cr) / speed;
        let beta_total = n_beta + n_r * y_beta / (m * speed - y_r);
        let delta_total = n_delta + n_r * y_delta / (m * speed - y_r);
        assert!(relative(d.stability_along_line, beta_total) < 1e-6, "{} vs {beta_total}", d.stability_along_line);
        assert!(relative(d.control_along_line, delta_total) < 1e-6, "{} vs {delta_total}", d.control_along_line);
    }
}

/// A point solved by hand with the linear bicycle model at small angles
/// (1e-3 rad): constant speed, r from m V r = Y with
/// Y = C_f (delta - beta - a r / V) + C_r (-beta + b r / V). The diagram's
/// exact kinematics (atan, wheel offsets, cos delta) differ from the
/// linearisation by terms of relative order angle^2 = 1e-6: tolerance 1e-5.
#[test]
fn point_matches_hand_solved_steady_state() {
    let car = linear_car();
    let (a, b, m) = (car.a, car.b, car.mass);
    let (cf, cr) = (2.0 * C_F, 2.0 * C_R);
    let (beta, delta, v) = (1e-3, 1e-3, 15.0);
    let r = (cf * (delta - beta) - cr * beta) / (m * v + (a * cf - b * cr) / v);
    let alpha_f = delta - beta - a * r / v;
    let alpha_r = -beta + b * r / v;
    let ay = (cf * alpha_f + cr * alpha_r) / m;
    let n = a * cf * alpha_f - b * cr * alpha_r;
    let solver = Solver::new(&car, YmdMode::ConstantSpeed { speed: v }, SolverSettings::default()).unwrap();
    let s = solver.solve(beta, delta, 0.0);
    assert!(s.converged);
    assert!(relative(s.ay, ay) < 1e-5, "{} vs {ay}", s.ay);
    assert!(relative(s.n, n) < 1e-5, "{} vs {n}", s.n);
    assert!(relative(s.yaw_rate, s.ay / v) < 1e-12, "r = a_y / V");

    // Constant radius R: the slip angles are geometric, alpha_f = delta -
    // beta - a / R, alpha_r = -beta + b / R, whatever the speed.
    let radius = 1000.0;
    let solver = Solver::new(&car, YmdMode::ConstantRadius { radius }, SolverSettings::default()).unwrap();
    let (beta, delta) = (-1e-3, 2e-3);
    let alpha_f = delta - beta - a / radius;
    let alpha_r = -beta + b / radius;
    let ay = (cf * alpha_f + cr * alpha_r) / m;
    let n = a * cf * alpha_f - b * cr * alpha_r;
    let s = solver.solve(beta, delta, 0.0);
    assert!(s.converged);
    assert!(relative(s.ay, ay) < 1e-5, "{} vs {ay}", s.ay);
    assert!(relative(s.n, n) < 1e-5, "{} vs {n}", s.n);
    assert!(relative(s.speed, (s.ay * radius).sqrt()) < 1e-12, "V = sqrt(a_y R)");
}

/// On a left-hand circle a point whose forces point out of the turn has no
/// steady state: it is reported as not converged, kept in its line and left
/// out of the line's segments and of the maximum.
#[test]
fn points_without_steady_state_are_flagged_not_plotted() {
    let car = linear_car();
    let request = YmdRequest::new(YmdMode::ConstantRadius { radius: 20.0 }, vec![0.0, 0.01, 0.05], vec![-0.1, 0.03]);
    let ymd = yaw_moment_diagram(&car, &request).unwrap();
    let bad = ymd.point(2, 0);
    assert!(!bad.converged, "{bad:?}");
    assert!(ymd.point(0, 1).converged);
    let line = &ymd.lines_constant_delta()[0];
    let plotted: usize = line.segments().iter().map(Vec::len).sum();
    assert_eq!(plotted, line.points.iter().filter(|p| p.converged).count());
    assert!(ymd.summary.converged_fraction < 1.0);
}

/// Left-right symmetry of the Table 3.1 car on its MF tyres (the right
/// tyre the mirror of the left, with camber, gains, toe and Ackermann):
/// N(-beta, -delta) = -N(beta, delta) and a_y likewise. Both points are
/// solved independently to |residual| <= 1e-9 m/s^2, so a_y agrees to
/// about 2e-9 m/s^2 and N to that times dN/da_y (below 1e3 N m per m/s^2):
/// tolerances 1e-8 m/s^2 and 1e-5 N m. Seeded (ChaCha, fixed seed).
#[test]
fn symmetric_car_gives_an_antisymmetric_diagram() {
    let car =
        HandlingCar::from_setup(&setupbench::kinematics::resolve(&fsae()).unwrap(), &SetupOrigin::Embedded).unwrap();
    let config = Config { cases: 200, failure_persistence: None, ..Config::default() };
    let mut runner = TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &[11u8; 32]));
    // Constant radius holds a left turn only (its mirror is another
    // circle), so symmetry is a constant-speed property.
    let strategy = (-0.15f64..0.15, -0.2f64..0.2, 5.0f64..30.0);
    runner
        .run(&strategy, |(beta, delta, speed)| {
            let mode = YmdMode::ConstantSpeed { speed };
            let solver = Solver::new(&car, mode, SolverSettings::default()).unwrap();
            let p = solver.solve(beta, delta, 0.0);
            let q = solver.solve(-beta, -delta, 0.0);
            // Past the rollover limit the iteration still converges; the
            // state is flagged on both sides.
            prop_assert!(p.residual <= 1e-9 && q.residual <= 1e-9);
            prop_assert_eq!((p.converged, p.rollover), (q.converged, q.rollover));
            prop_assert!((p.ay + q.ay).abs() < 1e-8, "a_y {} {}", p.ay, q.ay);
            prop_assert!((p.n + q.n).abs() < 1e-5, "N {} {}", p.n, q.n);
            Ok(())
        })
        .unwrap();
}

/// Stiffer front roll springs (here the front anti-roll bar of the
/// shipped club single-seater, corner springs plus bars, on the Pacejka
/// book's MF 6.1 tyre) move lateral load transfer forward; with load
/// sensitive tyres the front axle loses grip and the balance at maximum
/// a_y moves towards understeer: N there decreases. (The shipped FSAE car
/// is rollover limited with its mu 3 tyre file, see docs/handling.md.)
#[test]
fn stiffer_front_roll_springs_move_balance_towards_understeer() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("setups/club_single_seater.toml");
    let base = load_setup(&path).unwrap();
    let origin = SetupOrigin::File(path);
    let deg = std::f64::consts::PI / 180.0;
    let grid = |n: usize, max: f64| (0..n).map(|i| (-max + 2.0 * max * i as f64 / (n - 1) as f64) * deg).collect();
    let request = YmdRequest::new(YmdMode::ConstantSpeed { speed: 20.0 }, grid(17, 8.0), grid(25, 12.0));
    let mut balances = Vec::new();
    let mut lltd = Vec::new();
    for factor in [1.0, 2.0, 4.0] {
        let mut setup = base.clone();
        let Suspension::Corner(front) = &mut setup.front.suspension else { panic!("corner layout expected") };
        front.bar_rate = front.bar_rate.map(|k| Stiffness::new(k.si() * factor));
        lltd.push(setupbench::ride::ride_report(&setupbench::kinematics::resolve(&setup).unwrap()).unwrap().lltd_front);
        let car = HandlingCar::from_setup(&setupbench::kinematics::resolve(&setup).unwrap(), &origin).unwrap();
        let ymd = yaw_moment_diagram(&car, &request).unwrap();
        assert_eq!(ymd.summary.converged_fraction, 1.0);
        balances.push(ymd.summary.balance_at_max_ay.unwrap());
    }
    assert!(lltd[1] > lltd[0] && lltd[2] > lltd[1], "{lltd:?}");
    assert!(balances[1] < balances[0] && balances[2] < balances[1], "{balances:?}");
}

/// The shipped FSAE setup with its road-realistic tyre scaling (0.6 of the
/// belt friction of FSAE_Defaults.tir, `setups/fsae_2022.toml`) on the CLI's
/// default grid (15 m/s, beta -8..8 deg, delta -12..12 deg by 1 deg): the
/// diagram converges at 95 % of its points or more and its maximum lateral
/// acceleration is a Formula Student figure, 1.3 to 2.0 g (the acceptance
/// band of the issue: FS cars without aero corner at about 1.4-1.8 g).
#[test]
fn fsae_setup_with_road_scaling_gives_a_plausible_diagram() {
    let car =
        HandlingCar::from_setup(&setupbench::kinematics::resolve(&fsae()).unwrap(), &SetupOrigin::Embedded).unwrap();
    let degrees = |from: i32, to: i32| (from..=to).map(|d| (d as f64).to_radians()).collect::<Vec<_>>();
    let request = YmdRequest::new(YmdMode::ConstantSpeed { speed: 15.0 }, degrees(-8, 8), degrees(-12, 12));
    let ymd = yaw_moment_diagram(&car, &request).unwrap();
    let g = setupbench::units::STANDARD_GRAVITY;
    let max_ay = ymd.summary.max_ay.unwrap() / g;
    eprintln!("FSAE YMD: converged {:.3}, max a_y {max_ay:.3} g", ymd.summary.converged_fraction);
    assert!(ymd.summary.converged_fraction >= 0.95, "{}", ymd.summary.converged_fraction);
    assert!((1.3..=2.0).contains(&max_ay), "{max_ay} g");
}

/// Turn slip in a constant-radius diagram: on a 15 m circle the wheels'
/// spin (1/15 1/m) reduces the tyres' peak forces (zeta2 < 1), so the
/// maximum lateral acceleration with turn slip does not exceed the one
/// without, and at small slip the forces hardly change (zeta factors near 1).
#[test]
fn turn_slip_on_a_circle_does_not_raise_the_limit() {
    let car =
        HandlingCar::from_setup(&setupbench::kinematics::resolve(&fsae()).unwrap(), &SetupOrigin::Embedded).unwrap();
    let degrees = |from: i32, to: i32| (from..=to).map(|d| (d as f64).to_radians()).collect::<Vec<_>>();
    let mut request = YmdRequest::new(YmdMode::ConstantRadius { radius: 15.0 }, degrees(-6, 6), degrees(-8, 12));
    let plain = yaw_moment_diagram(&car, &request).unwrap();
    request.settings.turn_slip = true;
    let spun = yaw_moment_diagram(&car, &request).unwrap();
    let (a, b) = (plain.summary.max_ay.unwrap(), spun.summary.max_ay.unwrap());
    eprintln!("constant radius 15 m: max a_y {a:.3} without, {b:.3} m/s^2 with turn slip");
    assert!(b <= a * (1.0 + 1e-9), "{b} > {a}");
    assert!(b > 0.8 * a, "turn slip of 1/15 1/m is a small effect: {b} {a}");
}
