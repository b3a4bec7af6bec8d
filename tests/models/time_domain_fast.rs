//! The cached-factorisation time stepper against full Newton: the same
//! histories on the shipped setups. Runs through lift-off and bump-stop
//! contact are compared step by step instead (`dynamics::time_domain`'s
//! unit tests): a landing is a grazing event, so rounding-level differences
//! can grow along such a run and only the one-step agreement is a sound check.

use std::path::Path;

use setupbench::dynamics::{
    ModelKind, ProfileRoad, RideModel, TimeHistory, TimeOptions, build_model, simulate, simulate_newton,
};
use setupbench::road::{FrequencyBand, Method, RoadClass, RoadPsd, RoadSpec, Tracks, generate};
use setupbench::setup::load_setup;

fn shipped(name: &str) -> setupbench::setup::Setup {
    load_setup(&Path::new(env!("CARGO_MANIFEST_DIR")).join("setups").join(name)).unwrap()
}

fn road(class: RoadClass, length: f64, track_width: f64) -> setupbench::road::Profile {
    let spec = RoadSpec {
        psd: RoadPsd::iso_class(class),
        band: FrequencyBand::ISO,
        length,
        dx: 0.05,
        seed: 5,
        tracks: Tracks::Two { track_width },
    };
    generate(&spec, Method::Ifft).unwrap()
}

/// Both steppers solve the same discrete equations; each stops when its
/// update is below the Newton tolerance (1e-12 m), the cached one when the
/// residual is zero to rounding. Average acceleration does not amplify a
/// perturbation of the state (its step is a contraction in the energy norm
/// for a damped system), so after N steps the histories differ by at most
/// N x 1e-12 m in displacement; accelerations are 4 / dt^2 times a
/// displacement difference, tyre loads k_t + 2 c_t / dt times it.
fn assert_same(model: &RideModel, fast: &TimeHistory, newton: &TimeHistory) {
    assert_eq!(fast.time.len(), newton.time.len());
    assert_eq!(fast.unconverged_steps, 0);
    assert_eq!(newton.unconverged_steps, 0);
    let steps = fast.time.len() as f64;
    let dx = steps * 1e-12;
    let accel = 4.0 / (fast.dt * fast.dt) * dx;
    let diff = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(diff(&fast.body_accel, &newton.body_accel) <= accel, "body {}", diff(&fast.body_accel, &newton.body_accel));
    assert!(diff(&fast.pitch_accel, &newton.pitch_accel) <= accel);
    assert!(diff(&fast.roll_accel, &newton.roll_accel) <= accel);
    for (i, c) in model.corners.iter().enumerate() {
        let d = diff(&fast.travel[i], &newton.travel[i]);
        assert!(d <= dx, "{} travel differs by {d} m (budget {dx})", c.name);
        let load = (c.tyre_rate + 2.0 * c.tyre_damping / fast.dt) * dx;
        let d = diff(&fast.tyre_load[i], &newton.tyre_load[i]);
        assert!(d <= load, "{} tyre load differs by {d} N (budget {load})", c.name);
    }
}

fn compare(model: &RideModel, profile: &setupbench::road::Profile, speed: f64, seconds: f64) -> TimeHistory {
    let road = ProfileRoad::new(profile, speed, model.wheelbase);
    let options = TimeOptions { duration: seconds.min(road.duration()), max_step: profile.dx() / speed, warmup: 0.5 };
    let fast = simulate(model, &road, &options).unwrap();
    let newton = simulate_newton(model, &road, &options).unwrap();
    assert_same(model, &fast, &newton);
    fast
}

#[test]
fn cached_steps_match_newton_on_the_shipped_setups() {
    for name in ["club_single_seater.toml", "fsae_2022.toml", "road_car_hatchback.toml"] {
        let setup = shipped(name);
        for kind in [ModelKind::Full, ModelKind::Half, ModelKind::Quarter] {
            let model = build_model(&setupbench::kinematics::resolve(&setup).unwrap(), kind, true).unwrap();
            compare(&model, &road(RoadClass::C, 300.0, 1.5), 60.0 / 3.6, 8.0);
        }
    }
}
