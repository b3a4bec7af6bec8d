//! Ride dynamics on generated roads against independent results.

use setupbench::dynamics::lyapunov::{road_velocity_psd, white_noise_response};
use setupbench::dynamics::road_input::ProfileRoad;
use setupbench::dynamics::time_domain::{TimeOptions, metrics, simulate};
use setupbench::dynamics::{ModelKind, build_model};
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
    let model = build_model(&setup, ModelKind::Quarter, true).unwrap();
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
        assert!(body < 0.02 && travel < 0.02 && tyre < 0.02, "seed {seed}: body {body:.4}, travel {travel:.4}, tyre {tyre:.4}");
    }
}
