//! A ride run as an engineer poses it: a setup, a model, an ISO 8608 road
//! and a speed, in the frequency domain (spectral RMS) or the time domain
//! (a generated road, simulated). The CLI and the TUI call these.

use super::metrics::RideMetrics;
use super::model::{ModelError, ModelKind, RideModel, build_model};
use super::road_input::{ProfileRoad, PsdRoad};
use super::run_metrics::MetricsObserver;
use super::spectral::{SpectralOptions, spectral_response_on, spectral_responses_on};
use super::spectral_grid::SpectralGrid;
use super::time_domain::{RunSummary, SimulationError, StepObserver, TimeHistory, TimeOptions, simulate_observed};
use crate::kinematics::Resolved;
use crate::road::{FrequencyBand, IsotropicCoherence, Method, Profile, RoadError, RoadPsd, RoadSpec, Tracks, generate};
use crate::setup::Setup;

/// Why a run could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RunError {
    /// The ride model cannot be built from the setup.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The road cannot be sampled or generated.
    #[error(transparent)]
    Road(#[from] RoadError),
    /// The time integration failed.
    #[error(transparent)]
    Simulation(#[from] SimulationError),
}

/// The road and speed of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadRun {
    /// ISO 8608 displacement PSD of the road.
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
    RunGrid::new(setup, kind, run, points)?.spectral_run(setup, front_axle)
}

/// A run's road sampled on its frequency grid ([`SpectralGrid`]), kept to
/// evaluate many setups on the same road and speed: a study's points, the
/// optimiser's iterates, the TUI's edits. The grid depends on the car only
/// through the mean track (the coherence between the wheel paths of the
/// full car), so a setup with another mean track gets a freshly sampled
/// grid, never a stale one.
#[derive(Debug, Clone)]
pub struct RunGrid {
    kind: ModelKind,
    run: RoadRun,
    options: SpectralOptions,
    /// Mean track the coherence was sampled for [m] (full car only).
    track: Option<f64>,
    grid: SpectralGrid,
}

impl RunGrid {
    /// The grid of `run` on `points` frequencies for `setup`'s mean track.
    pub fn new(setup: &Setup, kind: ModelKind, run: &RoadRun, points: usize) -> Result<RunGrid, RoadError> {
        let options = SpectralOptions { speed: run.speed, band: (run.band.n_min, run.band.n_max), points };
        let track = (kind == ModelKind::Full).then(|| mean_track(setup));
        let grid = SpectralGrid::new(&spectrum(setup, kind, run.psd)?, &options);
        Ok(RunGrid { kind, run: *run, options, track, grid })
    }

    /// The run sampled (its road, band and speed; length, spacing and seed
    /// play no part in the spectral grid).
    pub fn run(&self) -> &RoadRun {
        &self.run
    }

    /// The sampled grid.
    pub fn grid(&self) -> &SpectralGrid {
        &self.grid
    }

    /// The grid for `setup`: this one when its mean track is the one sampled
    /// for, else a fresh one.
    pub fn for_setup(&self, setup: &Setup) -> Result<std::borrow::Cow<'_, SpectralGrid>, RoadError> {
        let track = (self.kind == ModelKind::Full).then(|| mean_track(setup));
        if track == self.track {
            return Ok(std::borrow::Cow::Borrowed(&self.grid));
        }
        Ok(std::borrow::Cow::Owned(SpectralGrid::new(&spectrum(setup, self.kind, self.run.psd)?, &self.options)))
    }

    /// Spectral RMS estimates of `setup` on this run (the model of the
    /// grid's kind).
    pub fn spectral_run(&self, setup: &Resolved, front_axle: bool) -> Result<(RideModel, RideMetrics), RunError> {
        let model = build_model(setup, self.kind, front_axle)?;
        let metrics = spectral_response_on(&model, self.for_setup(setup)?.as_ref());
        Ok((model, metrics))
    }
}

/// Roads sampled on their grids, kept for reuse across many evaluations
/// (the optimiser's iterates): a lookup matches the run, the model kind and
/// the number of frequencies, and the grid found resamples itself for a
/// setup with another mean track ([`RunGrid::for_setup`]), so a memo is
/// never stale. Clones share the memo.
#[derive(Debug, Clone, Default)]
pub struct GridMemo(std::sync::Arc<std::sync::Mutex<Vec<std::sync::Arc<RunGrid>>>>);

impl GridMemo {
    /// The grid of `run` on `points` frequencies for a `kind` model,
    /// sampled for `setup` on first use.
    pub fn get(
        &self,
        setup: &Setup,
        kind: ModelKind,
        run: &RoadRun,
        points: usize,
    ) -> Result<std::sync::Arc<RunGrid>, RoadError> {
        let matches = |g: &RunGrid| g.kind == kind && g.run == *run && g.options.points == points;
        if let Ok(grids) = self.0.lock()
            && let Some(found) = grids.iter().find(|g| matches(g))
        {
            return Ok(found.clone());
        }
        let grid = std::sync::Arc::new(RunGrid::new(setup, kind, run, points)?);
        if let Ok(mut grids) = self.0.lock() {
            grids.push(grid.clone());
        }
        Ok(grid)
    }
}

/// Spectral RMS estimates of `setup` on each of `runs`, all of one model
/// kind: one model, and one solve of it per frequency for the runs that
/// share their frequencies (several road classes at one speed); each
/// result equals that run's [`RunGrid::spectral_run`].
pub fn spectral_runs(runs: &[&RunGrid], setup: &Resolved, front_axle: bool) -> Result<Vec<RideMetrics>, RunError> {
    let Some(first) = runs.first() else { return Ok(Vec::new()) };
    debug_assert!(runs.iter().all(|r| r.kind == first.kind), "spectral_runs takes runs of one model kind");
    let model = build_model(setup, first.kind, front_axle)?;
    let grids = runs.iter().map(|r| r.for_setup(setup)).collect::<Result<Vec<_>, _>>()?;
    let grids: Vec<&SpectralGrid> = grids.iter().map(|g| g.as_ref()).collect();
    Ok(spectral_responses_on(&model, &grids))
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

/// Time-domain run on a generated road, the whole run kept (the TUI plots
/// it); the first second is start-up and left out of the metrics.
pub fn time_run(
    setup: &Resolved,
    kind: ModelKind,
    front_axle: bool,
    run: &RoadRun,
) -> Result<(RideModel, TimeHistory, RideMetrics), RunError> {
    let profile = road_profile(setup, kind, run)?;
    time_run_on_profile(setup, kind, front_axle, &profile, run.speed)
}

/// The metrics of a time-domain run on a generated road, without keeping
/// the run (studies and the optimiser's verification need only these).
pub fn time_metrics(
    setup: &Resolved,
    kind: ModelKind,
    front_axle: bool,
    run: &RoadRun,
) -> Result<(RunSummary, RideMetrics), RunError> {
    let profile = road_profile(setup, kind, run)?;
    let (_, summary, m) = time_run_observed(setup, kind, front_axle, &profile, run.speed, &mut ())?;
    Ok((summary, m))
}

/// [`time_run_observed`] keeping the whole run.
pub fn time_run_on_profile(
    setup: &Resolved,
    kind: ModelKind,
    front_axle: bool,
    profile: &Profile,
    speed: f64,
) -> Result<(RideModel, TimeHistory, RideMetrics), RunError> {
    let mut history = TimeHistory::default();
    let (model, _, m) = time_run_observed(setup, kind, front_axle, profile, speed, &mut history)?;
    Ok((model, history, m))
}

/// Time-domain run on any profile (generated, or measured and read from
/// CSV) at `speed` [m/s], each step handed to `observer` as it is made;
/// a one-track profile feeds both sides of a full car. The first second
/// (at most a fifth of the run) is start-up and left out of the metrics.
pub fn time_run_observed(
    setup: &Resolved,
    kind: ModelKind,
    front_axle: bool,
    profile: &Profile,
    speed: f64,
    observer: &mut dyn StepObserver,
) -> Result<(RideModel, RunSummary, RideMetrics), RunError> {
    let model = build_model(setup, kind, front_axle)?;
    let road = ProfileRoad::new(profile, speed, model.wheelbase);
    let warmup = 1.0_f64.min(0.2 * road.duration());
    let options = TimeOptions { duration: road.duration(), max_step: profile.dx() / speed, warmup };
    let mut metrics = MetricsObserver::new(warmup);
    let summary = simulate_observed(&model, &road, &options, &mut [&mut metrics, observer])?;
    Ok((model, summary, metrics.finish()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::RoadClass;
    use crate::setup::{EMBEDDED_DEFAULT, parse_setup};
    use crate::units::Length;

    fn run() -> RoadRun {
        RoadRun {
            psd: RoadPsd::iso_class(RoadClass::C),
            band: FrequencyBand { n_min: 0.011, n_max: 2.83 },
            speed: 60.0 / 3.6,
            length: 100.0,
            dx: 0.05,
            seed: 1,
        }
    }

    /// A grid sampled for one car never serves a car with another mean
    /// track stale: the wider car's roll response on it equals a fresh run
    /// of the wider car, and differs from the narrow car's (the coherence
    /// between wheel paths falls with their spacing, so roll grows).
    #[test]
    fn a_grid_resamples_for_another_track() {
        let narrow = crate::kinematics::resolve(&parse_setup(EMBEDDED_DEFAULT, "t").unwrap()).unwrap();
        let wide = narrow
            .edited(|s| {
                s.front.track = Length::new(s.front.track.si() + 0.3);
                s.rear.track = Length::new(s.rear.track.si() + 0.3);
            })
            .unwrap();
        let grid = RunGrid::new(&narrow, ModelKind::Full, &run(), 300).unwrap();
        let on_grid = grid.spectral_run(&wide, true).unwrap().1;
        let fresh = spectral_run_with_points(&wide, ModelKind::Full, true, &run(), 300).unwrap().1;
        assert_eq!(on_grid, fresh);
        let narrow_roll = grid.spectral_run(&narrow, true).unwrap().1.roll_accel_rms;
        assert!(on_grid.roll_accel_rms != narrow_roll);
    }

    /// Runs that share their frequencies (classes B and D at one speed)
    /// share the car's solves and give exactly the separate runs' numbers;
    /// a run at another speed (its own frequencies) too. Class D is 16
    /// times class B's PSD (ISO 8608: a factor 4 per class), so each RMS is
    /// 4 times B's up to round-off.
    #[test]
    fn shared_frequencies_give_the_separate_runs() {
        let setup = crate::kinematics::resolve(&parse_setup(EMBEDDED_DEFAULT, "t").unwrap()).unwrap();
        let class = |c| RoadRun { psd: RoadPsd::iso_class(c), ..run() };
        let runs = [class(RoadClass::B), class(RoadClass::D), RoadRun { speed: 25.0, ..class(RoadClass::B) }];
        let grids: Vec<RunGrid> = runs.iter().map(|r| RunGrid::new(&setup, ModelKind::Full, r, 300).unwrap()).collect();
        let shared = spectral_runs(&grids.iter().collect::<Vec<_>>(), &setup, true).unwrap();
        for (grid, metrics) in grids.iter().zip(&shared) {
            assert_eq!(&grid.spectral_run(&setup, true).unwrap().1, metrics);
        }
        let ratio = shared[1].body_accel_weighted_rms / shared[0].body_accel_weighted_rms;
        assert!((ratio - 4.0).abs() < 1e-12, "{ratio}");
    }
}
