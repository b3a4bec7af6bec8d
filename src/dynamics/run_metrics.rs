//! The ride metrics of a time-domain run ([`super::metrics::RideMetrics`]),
//! accumulated step by step as the run is made, so that a run of any
//! length needs to keep only the body acceleration (its ISO 2631-1 Wk
//! weighting is applied over the whole record, [`super::wk`]).
//!
//! Each statistic is the same expression as over a stored series, taken
//! in the same order: RMS = sqrt(sum(v^2) / n) with the sum from the
//! first step after the warm-up on, the peak the running max of |v|, the
//! lift-off share the count of steps below 10 % of the static load over n.
//! [`super::time_domain::metrics`] replays a stored history through it.

use std::ops::ControlFlow;

use super::metrics::{CornerMetrics, RideMetrics};
use super::model::RideModel;
use super::time_domain::{Step, StepObserver};
use super::wk::weighted_rms;

/// Running sums of one corner after the warm-up.
#[derive(Debug, Clone)]
struct CornerSums {
    name: String,
    /// Static tyre load [N].
    static_load: f64,
    /// Sum of travel^2 [m^2].
    travel_squares: f64,
    /// Largest |travel| [m].
    travel_peak: f64,
    /// Sum of dynamic load^2 [N^2].
    load_squares: f64,
    /// Steps with the load below 10 % of static.
    low_steps: usize,
}

/// Accumulates the ride metrics of the steps at or after `warmup`. With
/// no such step every RMS and peak is 0 (and Wk of an empty series 0):
/// [`super::time_domain::metrics`] measures the whole run instead, and
/// the runs of [`super::scenario`] always have steps past their warm-up
/// (at most a fifth of the run).
#[derive(Debug, Clone)]
pub struct MetricsObserver {
    /// Start of the measured part of the run [s].
    warmup: f64,
    /// Time step [s].
    dt: f64,
    /// Measured steps.
    count: usize,
    /// Body vertical acceleration of each measured step [m/s^2] (for Wk).
    body: Vec<f64>,
    /// Sums of body^2 [m^2/s^4], pitch^2 and roll^2 [rad^2/s^4].
    body_squares: f64,
    pitch_squares: f64,
    roll_squares: f64,
    /// Largest |body acceleration| [m/s^2].
    body_peak: f64,
    corners: Vec<CornerSums>,
}

impl MetricsObserver {
    /// Metrics of the steps at `t >= warmup` [s].
    pub fn new(warmup: f64) -> Self {
        MetricsObserver {
            warmup,
            dt: 0.0,
            count: 0,
            body: Vec::new(),
            body_squares: 0.0,
            pitch_squares: 0.0,
            roll_squares: 0.0,
            body_peak: 0.0,
            corners: Vec::new(),
        }
    }

    /// The metrics of the steps seen.
    pub fn finish(self) -> RideMetrics {
        let n = self.count as f64;
        let rms = |squares: f64| if self.count == 0 { 0.0 } else { (squares / n).sqrt() };
        let corners = self
            .corners
            .iter()
            .map(|c| CornerMetrics {
                name: c.name.clone(),
                travel_rms: rms(c.travel_squares),
                travel_max: Some(c.travel_peak),
                tyre_load_rms: rms(c.load_squares),
                tyre_load_rms_ratio: rms(c.load_squares) / c.static_load,
                lift_off_fraction: c.low_steps as f64 / self.count.max(1) as f64,
            })
            .collect();
        RideMetrics {
            body_accel_rms: rms(self.body_squares),
            body_accel_peak: Some(self.body_peak),
            body_accel_weighted_rms: weighted_rms(&self.body, self.dt),
            pitch_accel_rms: rms(self.pitch_squares),
            roll_accel_rms: rms(self.roll_squares),
            corners,
        }
    }
}

impl StepObserver for MetricsObserver {
    fn start(&mut self, model: &RideModel, dt: f64, steps: usize) {
        self.dt = dt;
        // The measured steps, at most: the body series is the one kept.
        let measured = steps + 1 - ((self.warmup.max(0.0) / dt).floor() as usize).min(steps);
        self.body = Vec::with_capacity(measured);
        self.corners = model
            .corners
            .iter()
            .map(|c| CornerSums {
                name: c.name.to_string(),
                static_load: c.static_load,
                travel_squares: 0.0,
                travel_peak: 0.0,
                load_squares: 0.0,
                low_steps: 0,
            })
            .collect();
    }

    fn step(&mut self, step: &Step) -> ControlFlow<()> {
        if step.t < self.warmup {
            return ControlFlow::Continue(());
        }
        self.count += 1;
        self.body.push(step.body_accel);
        self.body_squares += step.body_accel * step.body_accel;
        self.pitch_squares += step.pitch_accel * step.pitch_accel;
        self.roll_squares += step.roll_accel * step.roll_accel;
        self.body_peak = self.body_peak.max(step.body_accel.abs());
        for (c, (travel, load)) in self.corners.iter_mut().zip(step.travel.iter().zip(step.tyre_load)) {
            c.travel_squares += travel * travel;
            c.travel_peak = c.travel_peak.max(travel.abs());
            c.load_squares += load * load;
            c.low_steps += usize::from(load + c.static_load < 0.1 * c.static_load);
        }
        ControlFlow::Continue(())
    }
}
