//! Damped and undamped modes against closed forms, limit cases and
//! invariants computed without the eigensolver.

use nalgebra::{Complex, DMatrix, DVector};
use setupbench::dynamics::{DampedMode, ModelKind, RideModel, build_model, damped_modes, modes};
use setupbench::ride::ride_report;
use setupbench::setup::{Setup, parse_setup};
use setupbench::units::Stiffness;

type C64 = Complex<f64>;

const SHIPPED: [&str; 3] = ["fsae_2022", "club_single_seater", "road_car_hatchback"];

fn shipped(name: &str) -> Setup {
    let path = format!("setups/{name}.toml");
    parse_setup(&std::fs::read_to_string(&path).unwrap(), &path).unwrap()
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

/// A 1-DOF model m x'' + c x' + k x = 0, built by hand.
fn oscillator(m: f64, c: f64, k: f64) -> RideModel {
    let one = |v: f64| DMatrix::from_element(1, 1, v);
    RideModel {
        kind: ModelKind::Quarter,
        dofs: vec!["heave"],
        mass: one(m),
        damping: one(c),
        dampers: Vec::new(),
        stiffness: one(k),
        corners: Vec::new(),
        wheelbase: 1.0,
    }
}

/// Every root of the model, conjugates included (2n of them).
fn all_roots(list: &[DampedMode]) -> Vec<C64> {
    list.iter()
        .flat_map(|m| if m.overdamped { vec![m.eigenvalue] } else { vec![m.eigenvalue, m.eigenvalue.conj()] })
        .collect()
}

/// The shape of a damped mode as a complex vector in DOF order.
fn shape(m: &DampedMode) -> DVector<C64> {
    DVector::from_iterator(m.shape.len(), m.shape.iter().map(|(_, e)| C64::from_polar(e.magnitude, e.phase)))
}

/// Roots of a polynomial (coefficients highest power first) by the
/// Durand-Kerner (Weierstrass) iteration: independent of any eigensolver.
fn polynomial_roots(coefficients: &[f64]) -> Vec<C64> {
    let n = coefficients.len() - 1;
    let lead = coefficients[0];
    let p = |z: C64| coefficients.iter().fold(C64::new(0.0, 0.0), |acc, c| acc * z + c / lead);
    let scale = coefficients.last().map_or(1.0, |c| (c / lead).abs().powf(1.0 / n as f64));
    let mut z: Vec<C64> =
        (0..n).map(|k| C64::from_polar(scale, 0.4 + 2.0 * std::f64::consts::PI * k as f64 / n as f64)).collect();
    for _ in 0..500 {
        for i in 0..n {
            let mut denominator = C64::new(1.0, 0.0);
            for j in 0..n {
                if i != j {
                    denominator *= z[i] - z[j];
                }
            }
            let step = p(z[i]) / denominator;
            z[i] -= step;
        }
    }
    z
}

/// Every root of `a` has a partner in `b` within `rel` of its magnitude.
fn same_roots(a: &[C64], b: &[C64], rel: f64) -> bool {
    a.len() == b.len() && a.iter().all(|x| b.iter().any(|y| (x - y).norm() <= rel * x.norm()))
}

/// m x'' + c x' + k x = 0: lambda = -zeta w +- i w sqrt(1 - zeta^2) below
/// critical damping, -w (zeta +- sqrt(zeta^2 - 1)) above.
#[test]
fn one_dof_roots_match_the_closed_form() {
    let (m, k) = (2.0_f64, 800.0_f64);
    let w = (k / m).sqrt();
    for zeta in [0.05, 0.5, 0.99] {
        let list = damped_modes(&oscillator(m, 2.0 * zeta * w * m, k));
        assert_eq!(list.len(), 1);
        let mode = &list[0];
        // 2x2 state matrix in double precision: 1e-12 relative.
        assert!(!mode.overdamped);
        assert!(close(mode.damping_ratio, zeta, 1e-12), "{} vs {zeta}", mode.damping_ratio);
        assert!(close(mode.undamped_natural_frequency, w / (2.0 * std::f64::consts::PI), 1e-12));
        let wd = w * (1.0 - zeta * zeta).sqrt() / (2.0 * std::f64::consts::PI);
        assert!(close(mode.frequency.unwrap(), wd, 1e-10));
        assert_eq!(mode.name, "heave");
    }
    let zeta = 1.5;
    let list = damped_modes(&oscillator(m, 2.0 * zeta * w * m, k));
    assert_eq!(list.len(), 2);
    let expected = [-w * (zeta - (zeta * zeta - 1.0).sqrt()), -w * (zeta + (zeta * zeta - 1.0).sqrt())];
    for (mode, root) in list.iter().zip(expected) {
        assert!(mode.overdamped && mode.frequency.is_none());
        assert!(mode.eigenvalue.im == 0.0 && close(mode.eigenvalue.re, root, 1e-12), "{} vs {root}", mode.eigenvalue);
        assert_eq!(mode.damping_ratio, 1.0);
    }
    assert_eq!([list[0].name.as_str(), list[1].name.as_str()], ["heave", "heave_2"]);
}

/// Quarter car: det(lambda^2 M + lambda C + K) is the quartic
/// (m_s l^2 + c_11 l + k_11)(m_u l^2 + c_22 l + k_22) - (c_12 l + k_12)^2;
/// its roots by Durand-Kerner must be the model's damped roots.
#[test]
fn quarter_car_roots_are_the_roots_of_the_characteristic_quartic() {
    for name in SHIPPED {
        for front in [true, false] {
            let model =
                build_model(&setupbench::kinematics::resolve(&shipped(name)).unwrap(), ModelKind::Quarter, front)
                    .unwrap();
            let (m, c, k) = (&model.mass, &model.damping, &model.stiffness);
            let (a, b) = ([m[(0, 0)], c[(0, 0)], k[(0, 0)]], [m[(1, 1)], c[(1, 1)], k[(1, 1)]]);
            let (c12, k12) = (c[(0, 1)], k[(0, 1)]);
            let quartic = [
                a[0] * b[0],
                a[0] * b[1] + a[1] * b[0],
                a[0] * b[2] + a[1] * b[1] + a[2] * b[0] - c12 * c12,
                a[1] * b[2] + a[2] * b[1] - 2.0 * c12 * k12,
                a[2] * b[2] - k12 * k12,
            ];
            let roots = all_roots(&damped_modes(&model));
            // Both methods reach ~1e-13 on a well separated quartic; 1e-9 leaves margin.
            assert!(same_roots(&roots, &polynomial_roots(&quartic), 1e-9), "{name} {front}: {roots:?}");
        }
    }
}

/// Full car: each (lambda, x) solves Q(lambda) x = 0 to round-off, and the
/// 2n roots satisfy the state matrix's invariants, computed from M, C, K
/// without an eigensolver: sum lambda = trace A = -tr(M^-1 C),
/// sum 1/lambda = tr A^-1 = -tr(K^-1 C), prod lambda = det A = det K / det M.
#[test]
fn full_car_damped_modes_are_eigenpairs_with_the_state_matrix_invariants() {
    for name in SHIPPED {
        let model =
            build_model(&setupbench::kinematics::resolve(&shipped(name)).unwrap(), ModelKind::Full, true).unwrap();
        let (m, c, k) = (&model.mass, &model.damping, &model.stiffness);
        let list = damped_modes(&model);
        for mode in &list {
            let l = mode.eigenvalue;
            let q = DMatrix::from_fn(7, 7, |i, j| l * l * m[(i, j)] + l * c[(i, j)] + k[(i, j)]);
            let x = shape(mode);
            // Backward error of a stable eigensolver: a few 1e-16 times the
            // condition; 1e-10 of ||Q|| ||x|| catches any wrong pair.
            let residual = (&q * &x).norm() / (q.norm() * x.norm());
            assert!(residual < 1e-10, "{name} {}: residual {residual}", mode.name);
        }
        let roots = all_roots(&list);
        assert_eq!(roots.len(), 14, "{name}");
        let m_inv = m.clone().try_inverse().unwrap();
        let k_inv = k.clone().try_inverse().unwrap();
        let sum: C64 = roots.iter().sum();
        let reciprocal: C64 = roots.iter().map(|r| 1.0 / *r).sum();
        let product: C64 = roots.iter().product();
        // Sums of 14 roots of magnitude up to ~200 s^-1 in double precision: 1e-9.
        assert!((sum.re + (&m_inv * c).trace()).abs() < 1e-9 * (&m_inv * c).trace() && sum.im.abs() < 1e-6, "{name}");
        assert!((reciprocal.re + (&k_inv * c).trace()).abs() < 1e-9 * (&k_inv * c).trace(), "{name}");
        let det = k.determinant() / m.determinant();
        assert!((product.re - det).abs() < 1e-8 * det && product.im.abs() < 1e-8 * det, "{name}");
    }
}

/// Proportional damping C = alpha M + beta K keeps the undamped modes, with
/// zeta_i = alpha / (2 w_i) + beta w_i / 2 (Rayleigh damping, closed form).
#[test]
fn proportional_damping_gives_the_undamped_modes_and_rayleigh_ratios() {
    let (alpha, beta) = (2.0, 1.0e-3);
    for name in SHIPPED {
        let mut model =
            build_model(&setupbench::kinematics::resolve(&shipped(name)).unwrap(), ModelKind::Full, true).unwrap();
        model.damping = &model.mass * alpha + &model.stiffness * beta;
        let undamped = modes(&model);
        let damped = damped_modes(&model);
        assert_eq!(damped.len(), undamped.len(), "{name}");
        for (d, u) in damped.iter().zip(&undamped) {
            let w = 2.0 * std::f64::consts::PI * u.frequency;
            let zeta = alpha / (2.0 * w) + beta * w / 2.0;
            // Two eigensolvers on the same well separated spectrum: 1e-9.
            assert!(close(d.undamped_natural_frequency, u.frequency, 1e-9), "{name} {}", d.name);
            assert!(close(d.damping_ratio, zeta, 1e-9), "{name} {}: {} vs {zeta}", d.name, d.damping_ratio);
            assert_eq!(d.name, u.name);
        }
    }
}

/// The body frequencies of the full car and of `ride` (heave and pitch of
/// the heave-pitch model on the ride rates, roll about the roll axis).
fn body_frequencies_match_ride(model: &RideModel, setup: &Setup, rel: f64) {
    let r = ride_report(&setupbench::kinematics::resolve(setup).unwrap()).unwrap();
    let list = modes(model);
    let f = |n: &str| list.iter().find(|m| m.name == n).unwrap().frequency;
    for (name, expected) in [("heave", r.heave_frequency), ("pitch", r.pitch_frequency), ("roll", r.roll_frequency)] {
        assert!(close(f(name), expected, rel), "{}: {name} {} vs ride {expected}", setup.car.name, f(name));
    }
}

/// Rigid tyres (1e12 N/m) lock the wheels: the body moves on the wheel
/// rates, which is what `ride` gives when the tyres are rigid.
#[test]
fn rigid_tyre_limit_gives_the_ride_body_frequencies() {
    for name in SHIPPED {
        let mut setup = shipped(name);
        setup.front.tyre_rate = Stiffness::new(1e12);
        setup.rear.tyre_rate = Stiffness::new(1e12);
        let model = build_model(&setupbench::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true).unwrap();
        // Wheel coupling of order k_wheel / k_t ~ 1e-7.
        body_frequencies_match_ride(&model, &setup, 1e-6);
    }
}

/// Massless wheels (1e-7 kg): each wheel is a spring in series with its
/// tyre, so the body moves on the ride rates, as `ride` assumes.
#[test]
fn massless_wheel_limit_gives_the_ride_body_frequencies() {
    for name in SHIPPED {
        let setup = shipped(name);
        let mut model = build_model(&setupbench::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true).unwrap();
        for i in 3..7 {
            model.mass[(i, i)] = 1e-7;
        }
        // Residual wheel inertia m_u w_body^2 / k_t ~ 1e-10.
        body_frequencies_match_ride(&model, &setup, 1e-6);
    }
}

fn names<T>(list: &[T], name: impl Fn(&T) -> &str) -> Vec<String> {
    list.iter().map(|m| name(m).to_string()).collect()
}

/// Exact names of the shipped cars' modes, unchanged when a tyre rate moves
/// by 1e-9 relative (round-off cannot flip a name).
#[test]
fn mode_names_are_exact_and_stable() {
    let expected_undamped = [
        (
            "fsae_2022",
            ["heave", "pitch", "roll", "front_wheel_tramp", "front_wheel_hop", "rear_wheel_tramp", "rear_wheel_hop"],
        ),
        (
            "club_single_seater",
            ["heave", "pitch", "roll", "front_wheel_hop", "rear_wheel_hop", "rear_wheel_tramp", "front_wheel_tramp"],
        ),
        (
            "road_car_hatchback",
            ["heave", "pitch", "roll", "front_wheel_hop", "front_wheel_tramp", "rear_wheel_hop", "rear_wheel_tramp"],
        ),
    ];
    let expected_damped: [(&str, &[&str]); 3] = [
        (
            "fsae_2022",
            &[
                "heave",
                "pitch",
                "roll",
                "roll_2",
                "front_wheel_hop",
                "coupled_wheel_tramp_out_of_phase",
                "rear_wheel_hop",
            ],
        ),
        (
            "club_single_seater",
            &[
                "heave",
                "pitch",
                "roll",
                "pitch_2",
                "roll_2",
                "coupled_wheel_hop_in_phase",
                "coupled_wheel_tramp_out_of_phase",
                "rear_wheel_hop",
                "rear_wheel_tramp",
            ],
        ),
        (
            "road_car_hatchback",
            &["heave", "roll", "pitch", "front_wheel_hop", "front_wheel_tramp", "rear_wheel_hop", "rear_wheel_tramp"],
        ),
    ];
    for ((name, undamped), (_, damped)) in expected_undamped.iter().zip(expected_damped) {
        let base = shipped(name);
        let mut nudged = base.clone();
        nudged.front.tyre_rate = Stiffness::new(base.front.tyre_rate.si() * (1.0 + 1e-9));
        for setup in [&base, &nudged] {
            let model = build_model(&setupbench::kinematics::resolve(setup).unwrap(), ModelKind::Full, true).unwrap();
            assert_eq!(names(&modes(&model), |m| m.name.as_str()), undamped.to_vec(), "{name}");
            assert_eq!(names(&damped_modes(&model), |m| m.name.as_str()), damped.to_vec(), "{name}");
        }
    }
    let half =
        build_model(&setupbench::kinematics::resolve(&shipped("fsae_2022")).unwrap(), ModelKind::Half, true).unwrap();
    assert_eq!(names(&modes(&half), |m| m.name.as_str()), ["heave", "pitch", "front_wheel_hop", "rear_wheel_hop"]);
}
