//! Ride dynamics on generated roads against independent results.

use setupbench::dynamics::{
    ModelKind, ProfileRoad, TimeOptions, build_model, metrics, road_velocity_psd, simulate, white_noise_response,
};
use setupbench::road::{FrequencyBand, Method, RoadPsd, RoadSpec, Tracks, generate};
use setupbench::setup::{EMBEDDED_DEFAULT, parse_setup};

/// Quarter car on a w = 2 road: time-domain RMS of body acceleration,
/// travel and tyre load within 2 % of the closed-form Lyapunov values, over
/// two seeds.
///
/// Why 2 % holds: the generated road's lines sit on the FFT grid of its
/// length with exact amplitudes (docs/road.md), so the mean square of the
/// linear response over the road is sum |H(f_i)|^2 A_i^2 / 2 with no
/// statistical scatter beyond the start-up window left out; the band
/// 0.005..20 cycles/m at 16.7 m/s (0.08..333 Hz) leaves outside it under
/// 0.1 % of the body and travel variances and about 0.6 % of the tyre-load
/// variance (an undamped tyre passes k_t r straight through above wheel hop:
/// tail k_t^2 G_v / (4 pi^2 f_max)); Newmark's phase error at the 18 Hz wheel
/// hop with dt = 0.75 ms is (2 pi 18 x 7.5e-4)^2 / 12 = 6e-4. The tyre is
/// undamped here so the exact tyre-load variance is finite, and the road is
/// smooth (Gd(n0) = 2e-6 m^3, below class A's 16e-6) so the tyre load never
/// drops near zero: the run stays linear, where the comparison is exact.
#[test]
fn quarter_car_time_domain_matches_lyapunov() {
    let mut setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
    setup.front.tyre_damping_ratio = None;
    let model = build_model(&setupbench::kinematics::resolve(&setup).unwrap(), ModelKind::Quarter, true).unwrap();
    let (gd_n0, speed) = (2e-6, 60.0 / 3.6);
    let exact = white_noise_response(&model, road_velocity_psd(gd_n0, 0.1, speed)).unwrap();
    for seed in [3, 11] {
        let spec = RoadSpec {
            psd: RoadPsd::new(gd_n0, 2.0).unwrap(),
            band: FrequencyBand::new(0.005, 20.0).unwrap(),
            length: 3000.0,
            dx: 0.0125,
            seed,
            tracks: Tracks::Single,
        };
        let profile = generate(&spec, Method::Ifft).unwrap();
        let road = ProfileRoad::new(&profile, speed, model.wheelbase);
        let options = TimeOptions { duration: road.duration(), max_step: 0.00075, warmup: 2.0 };
        let history = simulate(&model, &road, &options).unwrap();
        assert_eq!(history.unconverged_steps, 0);
        let m = metrics(&model, &history, options.warmup);
        assert_eq!(m.corners[0].lift_off_fraction, 0.0, "linear regime");
        let rel = |a: f64, b: f64| ((a - b) / b).abs();
        let body = rel(m.body_accel_rms, exact.body_accel_rms);
        let travel = rel(m.corners[0].travel_rms, exact.travel_rms[0]);
        let tyre = rel(m.corners[0].tyre_load_rms, exact.tyre_load_rms[0].unwrap());
        assert!(
            body < 0.02 && travel < 0.02 && tyre < 0.02,
            "seed {seed}: body {body:.4}, travel {travel:.4}, tyre {tyre:.4}"
        );
    }
}

/// A single smooth bump, 20 mm high and 0.6 m long, then flat road.
struct Bump {
    speed: f64,
}

impl setupbench::dynamics::RoadInputs for Bump {
    fn at(&self, corner: &setupbench::dynamics::Corner, t: f64) -> (f64, f64) {
        let (height, length, start) = (0.02, 0.6, 2.0);
        let x = self.speed * t - corner.behind_front_axle - start;
        if !(0.0..length).contains(&x) {
            return (0.0, 0.0);
        }
        let k = 2.0 * std::f64::consts::PI / length;
        (height / 2.0 * (1.0 - (k * x).cos()), height / 2.0 * k * self.speed * (k * x).sin())
    }
}

/// A rebound-stiff damper (rebound slope twice the bump slope) with the same
/// linearised coefficient as the linear one: the frequency-domain model is
/// identical, but over a bump the time simulation, which uses the curve,
/// extends the suspension more slowly (less rebound velocity), and compresses
/// it faster (the softer bump side).
#[test]
fn rebound_stiff_damper_slows_rebound_in_the_time_domain() {
    let linear = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
    let mut asymmetric = linear.clone();
    let c = 503.2; // the file's linear front heave damper [N s/m]
    let d = |v: f64| Some(setupbench::units::Damping::new(v));
    asymmetric.front.dampers = Some(setupbench::setup::AxleDampers {
        heave: Some(setupbench::setup::DamperSpec {
            ls_bump: d(2.0 / 3.0 * c),
            hs_bump: d(2.0 / 3.0 * c),
            ls_rebound: d(4.0 / 3.0 * c),
            hs_rebound: d(4.0 / 3.0 * c),
            knee_velocity: Some(setupbench::units::Velocity::new(0.05)),
            ..Default::default()
        }),
        ..Default::default()
    });
    let rates = |setup: &setupbench::setup::Setup| {
        let model = build_model(&setupbench::kinematics::resolve(setup).unwrap(), ModelKind::Quarter, true).unwrap();
        let options = TimeOptions { duration: 1.5, max_step: 2.5e-4, warmup: 0.0 };
        let h = simulate(&model, &Bump { speed: 10.0 }, &options).unwrap();
        let rate: Vec<f64> = h.travel[0].windows(2).map(|w| (w[1] - w[0]) / h.dt).collect();
        let compression = rate.iter().cloned().fold(0.0, f64::max);
        let rebound = -rate.iter().cloned().fold(0.0, f64::min);
        (model, compression, rebound)
    };
    let (linear_model, linear_bump, linear_rebound) = rates(&linear);
    let (asym_model, asym_bump, asym_rebound) = rates(&asymmetric);
    // Same linearisation: identical damping matrices in the frequency domain.
    assert!((&linear_model.damping - &asym_model.damping).amax() < 1e-9);
    assert!(asym_rebound < 0.95 * linear_rebound, "rebound {asym_rebound} vs {linear_rebound}");
    assert!(asym_bump > linear_bump, "bump {asym_bump} vs {linear_bump}");
}
