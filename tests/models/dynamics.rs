//! Invariants of the ride models over many random valid setups, and limit
//! cases with a closed answer.

use nalgebra::{Complex, DMatrix, SymmetricEigen};
use proptest::prelude::*;
use setupbench::dynamics::{ModelKind, Output, build_model, displacement_response, output_response};
use setupbench::setup::{Setup, Suspension, parse_setup};
use setupbench::units::{Mass, Ratio, Stiffness};

fn shipped(name: &str) -> Setup {
    let path = format!("setups/{name}.toml");
    parse_setup(&std::fs::read_to_string(&path).unwrap(), &path).unwrap()
}

fn symmetric_and_psd(a: &DMatrix<f64>) -> bool {
    let scale = a.amax().max(1e-300);
    if (a - a.transpose()).amax() > 1e-12 * scale {
        return false;
    }
    SymmetricEigen::new(a.clone()).eigenvalues.iter().all(|&l| l >= -1e-9 * scale)
}

/// Scale a setup's rates, masses and motion ratios by the given factors.
fn perturbed(base: &Setup, f: &[f64; 6]) -> Setup {
    let mut s = base.clone();
    s.mass.pitch_inertia = setupbench::units::Inertia::new(s.mass.pitch_inertia.si() * f[0]);
    s.mass.roll_inertia = setupbench::units::Inertia::new(s.mass.roll_inertia.si() * f[1]);
    for axle in [&mut s.front, &mut s.rear] {
        axle.tyre_rate = Stiffness::new(axle.tyre_rate.si() * f[2]);
        match &mut axle.suspension {
            Suspension::Decoupled(d) => {
                d.heave_spring = Stiffness::new(d.heave_spring.si() * f[3]);
                d.roll_spring = Stiffness::new(d.roll_spring.si() * f[4]);
                d.heave_motion_ratio = Ratio::new(d.heave_motion_ratio.si() * f[5]);
            }
            Suspension::Corner(c) => {
                c.spring = Stiffness::new(c.spring.si() * f[3]);
                c.bar_rate = c.bar_rate.map(|b| Stiffness::new(b.si() * f[4]));
                c.motion_ratio = Ratio::new(c.motion_ratio.si() * f[5]);
            }
        }
    }
    s
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, rng_algorithm: proptest::test_runner::RngAlgorithm::ChaCha, ..ProptestConfig::default() })]

    /// M, C, K are symmetric and positive (semi)definite for every model of
    /// every valid variation of the shipped setups.
    #[test]
    fn mass_damping_stiffness_symmetric_and_psd(
        which in 0usize..3,
        f in proptest::array::uniform6(0.5f64..2.0),
    ) {
        let base = shipped(["fsae_2022", "road_car_hatchback", "club_single_seater"][which]);
        let setup = perturbed(&base, &f);
        for kind in [ModelKind::Quarter, ModelKind::Half, ModelKind::Full] {
            let m = build_model(&setupbench::kinematics::resolve(&setup).unwrap(), kind, true).unwrap();
            prop_assert!(symmetric_and_psd(&m.mass), "{kind:?} M");
            prop_assert!(symmetric_and_psd(&m.damping), "{kind:?} C");
            prop_assert!(symmetric_and_psd(&m.stiffness), "{kind:?} K");
        }
    }
}

/// A car symmetric front to rear (same axles, CG at mid-wheelbase, 50 %
/// distributions) excited by all four wheels in phase (no wheelbase delay)
/// does not pitch, and identical tracks do not roll it.
#[test]
fn symmetric_car_in_phase_input_neither_pitches_nor_rolls() {
    let mut setup = shipped("fsae_2022");
    setup.rear = setup.front.clone();
    setup.mass.front_distribution = setupbench::units::Fraction::new(0.5);
    setup.mass.unsprung = setupbench::setup::UnsprungMass {
        front: Some(Mass::new(22.0)),
        rear: Some(Mass::new(22.0)),
        ..Default::default()
    };
    setup.driver = None;
    let model = build_model(&setupbench::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true).unwrap();
    for f in [0.5, 2.0, 4.6, 10.0, 18.0] {
        let x = displacement_response(&model, f).unwrap();
        let total = |o: Output| -> Complex<f64> { output_response(&model, o, f, &x).iter().sum() };
        let heave = total(Output::BodyAcceleration).norm();
        assert!(heave > 0.0);
        // Round-off of a complex solve: 1e-9 of the heave response.
        assert!(total(Output::PitchAcceleration).norm() < 1e-9 * heave, "pitch at {f} Hz");
        assert!(total(Output::RollAcceleration).norm() < 1e-9 * heave, "roll at {f} Hz");
    }
}
