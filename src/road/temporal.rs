//! A road driven at constant speed: the time signal the wheels see.
//!
//! At speed V the wheel is at `x = x0 + V t`, so a spatial frequency n
//! [cycles/m] appears as a temporal frequency `f = n V` [Hz]. The variance
//! in corresponding intervals is the same, `G(f) df = Gd(n) dn`, hence
//!
//! ```text
//! G(f) = Gd(n = f / V) / V      [m^2/Hz]
//! ```
//!
//! (ISO 8608 §5.2; Wong, *Theory of Ground Vehicles*, §7.1.) Heights between
//! samples are interpolated linearly; the height rate is the slope of the
//! interpolating segment times V.

use super::RoadError;
use super::iso8608::FrequencyBand;
#[cfg(test)]
use super::iso8608::RoadPsd;
use super::profile::{Profile, TrackHeights};
#[cfg(test)]
use super::welch::Spectrum;

/// The fastest a vehicle may drive a road [m/s]: 150 (540 km/h, past any
/// car or train). The one bound of every road speed (`simulate`,
/// `response`, scenario files and a setup's `[scenario]`, `vbi`): a speed
/// of 1e302 km/h gave NaN accelerations (the road's temporal frequencies
/// overflow).
pub const MAX_SPEED: f64 = 150.0;

/// `speed` [m/s] when it is above 0 and at most [`MAX_SPEED`].
pub fn check_speed(speed: f64) -> Result<(), RoadError> {
    if speed > 0.0 && speed <= MAX_SPEED {
        Ok(())
    } else {
        Err(RoadError::InvalidParameter {
            name: "speed",
            value: speed,
            allowed: "speed must be above 0 and at most 150 m/s (540 km/h)".into(),
        })
    }
}

/// Temporal PSD of height G(f) [m^2/Hz] at frequency `f` [Hz] for a road
/// `psd` driven at `speed` [m/s].
#[cfg(test)]
pub fn temporal_psd(psd: &RoadPsd, speed: f64, f: f64) -> Result<f64, RoadError> {
    check_speed(speed)?;
    Ok(psd.gd(f / speed) / speed)
}

/// The temporal frequency band [Hz] of a spatial `band` at `speed` [m/s]: (f_min, f_max).
pub fn temporal_band(band: &FrequencyBand, speed: f64) -> Result<(f64, f64), RoadError> {
    check_speed(speed)?;
    Ok((band.n_min * speed, band.n_max * speed))
}

/// A temporal PSD estimate.
#[cfg(test)]
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct TemporalSpectrum {
    /// Frequency of each bin [Hz].
    pub f: Vec<f64>,
    /// Height PSD of each bin [m^2/Hz].
    pub g: Vec<f64>,
}

/// A spatial Welch spectrum seen at `speed` [m/s].
#[cfg(test)]
pub fn temporal_spectrum(spectrum: &Spectrum, speed: f64) -> Result<TemporalSpectrum, RoadError> {
    check_speed(speed)?;
    Ok(TemporalSpectrum {
        f: spectrum.n.iter().map(|n| n * speed).collect(),
        g: spectrum.g.iter().map(|g| g / speed).collect(),
    })
}

/// Heights of the wheel paths sampled in time.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct TimeSeries {
    /// Time of each sample from the start of the profile [s].
    pub t: Vec<f64>,
    /// Left (or only) wheel path height [m].
    pub z_left: Vec<f64>,
    /// Right wheel path height [m], for a two-track road.
    pub z_right: Option<Vec<f64>>,
}

impl Profile {
    /// Heights under a wheel that started at the profile's first sample and
    /// drives at `speed` [m/s], at time `t` [s].
    pub fn heights_at_time(&self, t: f64, speed: f64) -> Result<TrackHeights, RoadError> {
        check_speed(speed)?;
        self.heights_at(self.x[0] + speed * t)
    }

    /// Height rates dz/dt [m/s] at time `t` [s] and `speed` [m/s]: the slope
    /// of the interpolating segment times the speed.
    pub fn height_rates_at_time(&self, t: f64, speed: f64) -> Result<TrackHeights, RoadError> {
        check_speed(speed)?;
        let x = self.x[0] + speed * t;
        self.heights_at(x)?;
        let dx = self.dx();
        let i = (((x - self.x[0]) / dx).floor() as usize).min(self.len() - 2);
        let rate = |z: &[f64]| (z[i + 1] - z[i]) / dx * speed;
        Ok(TrackHeights { left: rate(&self.z_left), right: self.z_right.as_deref().map(rate) })
    }

    /// The profile sampled every `dt` [s] at `speed` [m/s], from t = 0 to the
    /// last time inside the profile.
    pub fn time_series(&self, speed: f64, dt: f64) -> Result<TimeSeries, RoadError> {
        check_speed(speed)?;
        if !(dt.is_finite() && dt > 0.0) {
            return Err(RoadError::InvalidParameter {
                name: "dt",
                value: dt,
                allowed: "time step must be a positive number of s".into(),
            });
        }
        let duration = self.length() / speed;
        // A tiny allowance so that a duration that is a whole number of steps keeps its last sample.
        let steps = (duration / dt * (1.0 + 1e-12)).floor() as usize;
        let mut series = TimeSeries {
            t: Vec::with_capacity(steps + 1),
            z_left: Vec::with_capacity(steps + 1),
            z_right: self.z_right.as_ref().map(|_| Vec::with_capacity(steps + 1)),
        };
        for k in 0..=steps {
            let t = (k as f64 * dt).min(duration);
            let h = self.heights_at_time(t, speed)?;
            series.t.push(k as f64 * dt);
            series.z_left.push(h.left);
            if let (Some(z), Some(r)) = (&mut series.z_right, h.right) {
                z.push(r);
            }
        }
        Ok(series)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn temporal_psd_conserves_variance() {
        // Variance over f in [n_min V, n_max V] of G(f) equals the spatial band variance.
        let psd = RoadPsd::new(256e-6, 2.0).unwrap();
        let speed = 16.6;
        let band = FrequencyBand::ISO;
        let (f0, f1) = temporal_band(&band, speed).unwrap();
        // Trapezoid in log f with 20000 steps: error ~1e-9 relative.
        let steps = 20_000;
        let (l0, l1) = (f0.ln(), f1.ln());
        let h = (l1 - l0) / steps as f64;
        let integrand = |u: f64| temporal_psd(&psd, speed, u.exp()).unwrap() * u.exp();
        let mut sum = 0.5 * (integrand(l0) + integrand(l1));
        for k in 1..steps {
            sum += integrand(l0 + k as f64 * h);
        }
        let spatial = psd.variance_between(band.n_min, band.n_max);
        assert!((sum * h / spatial - 1.0).abs() < 1e-6, "{} vs {spatial}", sum * h);
        // w = 2 by hand: G(f) = Gd(n0) n0^2 V / f^2.
        let g = temporal_psd(&psd, speed, 5.0).unwrap();
        assert!((g - 256e-6 * 0.01 * speed / 25.0).abs() < 1e-15);
        assert!(temporal_psd(&psd, 0.0, 1.0).is_err());
    }

    #[test]
    fn time_signal_follows_the_profile_at_speed() {
        // z = 0.01 sin(2 pi x / 4): at V = 8 m/s the wheel sees 2 Hz.
        let x: Vec<f64> = (0..=400).map(|i| i as f64 * 0.01).collect();
        let z: Vec<f64> = x.iter().map(|x| 0.01 * (2.0 * std::f64::consts::PI * x / 4.0).sin()).collect();
        let p = Profile::new(x, z.clone(), Some(z)).unwrap();
        let series = p.time_series(8.0, 0.005).unwrap();
        assert_eq!(series.t.len(), 101); // 4 m / 8 m/s = 0.5 s in 0.005 s steps
        for (t, zl) in series.t.iter().zip(&series.z_left) {
            let exact = 0.01 * (2.0 * std::f64::consts::PI * 2.0 * t).sin();
            // Linear interpolation on 1 cm of a 4 m wave: error <= A (pi dx / lambda)^2 / 2 ~ 3e-8 m.
            assert!((zl - exact).abs() < 5e-8, "t={t}");
        }
        let rate = p.height_rates_at_time(0.0, 8.0).unwrap();
        // dz/dt at t = 0: A 2 pi f = 0.01 * 4 pi; the chord slope is short by ~(pi dx/lambda)^2/6.
        assert!((rate.left / (0.04 * std::f64::consts::PI) - 1.0).abs() < 1e-4);
        assert!(p.heights_at_time(0.6, 8.0).is_err());
        assert!(p.time_series(8.0, 0.0).is_err());
    }

    #[test]
    fn temporal_spectrum_scales_axes() {
        let s = Spectrum { n: vec![0.1, 0.2], g: vec![1e-5, 2e-6], dn: 0.1, segment_len: 20, segments: 1 };
        let t = temporal_spectrum(&s, 20.0).unwrap();
        assert_eq!(t.f, vec![2.0, 4.0]);
        // Division by 20 rounds: compare to 1 ulp-scale tolerance.
        assert!((t.g[0] - 5e-7).abs() < 1e-21 && (t.g[1] - 1e-7).abs() < 1e-21);
    }
}
