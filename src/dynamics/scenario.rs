//! A ride run as an engineer poses it: a setup, a model, an ISO 8608 road
//! and a speed, in the frequency domain (spectral RMS) or the time domain
//! (a generated road, simulated). The CLI and the TUI call these.

use super::metrics::RideMetrics;
use super::model::{ModelError, ModelKind, RideModel, build_model};
use super::road_input::{ProfileRoad, PsdRoad};
use super::spectral::{SpectralOptions, spectral_response};
use super::time_domain::{SimulationError, TimeHistory, TimeOptions, metrics, simulate};
use crate::kinematics::Resolved;
use crate::road::{FrequencyBand, IsotropicCoherence, Method, Profile, RoadError, RoadPsd, RoadSpec, Tracks, generate};
use crate::setup::Setup;

/// Why a run could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RunError {
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error(transparent)]
    Road(#[from] RoadError),
    #[error(transparent)]
    Simulation(#[from] SimulationError),
}

/// The road and speed of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadRun {
    pub psd: RoadPsd,
    /// Spatial band [cycles/m].
    pub band: FrequencyBand,
    /// Forward speed [m/s].
    pub speed: f64,
    /// Road length for the time domain [m].
    pub length: f64,
    /// Road sample spacing [m].
    pub dx: f64,
    /// Seed of the road phases.
    pub seed: u64,
}

/// Mean track width of the car [m] (the two-track road's path spacing).
pub fn mean_track(setup: &Setup) -> f64 {
    (setup.front.track.si() + setup.rear.track.si()) / 2.0
}

/// The two-track road spectrum of a run: isotropic coherence between the
/// tracks for the full car, none for the one-track models.
pub fn spectrum(setup: &Setup, kind: ModelKind, psd: RoadPsd) -> Result<PsdRoad, RoadError> {
    let coherence = match kind {
        ModelKind::Full => Some(IsotropicCoherence::new(mean_track(setup), psd.w)?),
        _ => None,
    };
    Ok(PsdRoad { psd, coherence })
}

/// Spectral RMS estimates of a run.
pub fn spectral_run(
    setup: &Resolved,
    kind: ModelKind,
    front_axle: bool,
    run: &RoadRun,
) -> Result<(RideModel, RideMetrics), RunError> {
    spectral_run_with_points(setup, kind, front_axle, run, SPECTRAL_POINTS)
}

/// Frequencies of [`spectral_run`]'s logarithmic grid.
pub const SPECTRAL_POINTS: usize = 1200;

/// [`spectral_run`] on a grid of `points` frequencies (the optimiser's
/// inner loop uses fewer; see `docs/optimise.md` for the accuracy).
pub fn spectral_run_with_points(
    setup: &Resolved,
    kind: ModelKind,
    front_axle: bool,
    run: &RoadRun,
    points: usize,
) -> Result<(RideModel, RideMetrics), RunError> {
    let model = build_model(setup, kind, front_axle)?;
    let road = spectrum(setup, kind, run.psd)?;
    let options = SpectralOptions { speed: run.speed, band: (run.band.n_min, run.band.n_max), points };
    let metrics = spectral_response(&model, &road, &options);
    Ok((model, metrics))
}

/// The generated road of a run (two tracks for the full car).
pub fn road_profile(setup: &Setup, kind: ModelKind, run: &RoadRun) -> Result<Profile, RoadError> {
    let tracks = match kind {
        ModelKind::Full => Tracks::Two { track_width: mean_track(setup) },
        _ => Tracks::Single,
    };
    let spec = RoadSpec { psd: run.psd, band: run.band, length: run.length, dx: run.dx, seed: run.seed, tracks };
    generate(&spec, Method::Ifft)
}

/// Time-domain run on a generated road; the first second is start-up and
/// left out of the metrics.
pub fn time_run(
    setup: &Resolved,
    kind: ModelKind,
    front_axle: bool,
    run: &RoadRun,
) -> Result<(RideModel, TimeHistory, RideMetrics), RunError> {
    let profile = road_profile(setup, kind, run)?;
    time_run_on_profile(setup, kind, front_axle, &profile, run.speed)
}

/// Time-domain run on any profile (generated, or measured and read from
/// CSV) at `speed` [m/s]; a one-track profile feeds both sides of a full
/// car. The first second (at most a fifth of the run) is start-up and left
/// out of the metrics.
pub fn time_run_on_profile(
    setup: &Resolved,
    kind: ModelKind,
    front_axle: bool,
    profile: &Profile,
    speed: f64,
) -> Result<(RideModel, TimeHistory, RideMetrics), RunError> {
    let model = build_model(setup, kind, front_axle)?;
    let road = ProfileRoad::new(profile, speed, model.wheelbase);
    let warmup = 1.0_f64.min(0.2 * road.duration());
    let options = TimeOptions { duration: road.duration(), max_step: profile.dx() / speed, warmup };
    let history = simulate(&model, &road, &options)?;
    let m = metrics(&model, &history, warmup);
    Ok((model, history, m))
}
