//! The road as the ride models see it: a sampled profile driven at constant
//! speed (time domain) or an ISO 8608 spectrum with its two-track coherence
//! (frequency domain).

use super::model::{Corner, Track};
use super::spectral::TwoTrackSpectrum;
use super::time_domain::RoadInputs;
use crate::road::{IsotropicCoherence, Profile, RoadPsd};

/// A profile driven at `speed`; the front axle starts `wheelbase` into the
/// road so every tyre is on the profile from t = 0.
#[derive(Debug, Clone)]
pub struct ProfileRoad<'a> {
    /// The road profile (one or two tracks).
    pub profile: &'a Profile,
    /// Forward speed [m/s].
    pub speed: f64,
    /// Distance of the front axle from the profile's start at t = 0 [m].
    pub start: f64,
    /// The profile's sample spacing [m], [`Profile::dx`] kept (it divides).
    dx: f64,
}

impl<'a> ProfileRoad<'a> {
    /// Drive `profile` at `speed` [m/s] with a car of `wheelbase` [m].
    pub fn new(profile: &'a Profile, speed: f64, wheelbase: f64) -> Self {
        ProfileRoad { profile, speed, start: profile.x[0] + wheelbase, dx: profile.dx() }
    }

    /// Time until the front axle reaches the end of the profile [s].
    pub fn duration(&self) -> f64 {
        (self.profile.x[self.profile.x.len() - 1] - self.start) / self.speed
    }
}

impl RoadInputs for ProfileRoad<'_> {
    fn at(&self, corner: &Corner, t: f64) -> (f64, f64) {
        let p = self.profile;
        let z = match (corner.track, &p.z_right) {
            (Track::Right, Some(right)) => right.as_slice(),
            _ => p.z_left.as_slice(),
        };
        let (x0, dx, last) = (p.x[0], self.dx, p.x.len() - 1);
        let x = (self.start + self.speed * t - corner.behind_front_axle).clamp(x0, p.x[last]);
        let position = (x - x0) / dx;
        let i = (position.floor() as usize).min(last - 1);
        let fraction = position - i as f64;
        let slope = (z[i + 1] - z[i]) / dx;
        (z[i] + fraction * (z[i + 1] - z[i]), slope * self.speed)
    }
}

/// An ISO 8608 road spectrum on both tracks with the isotropic-surface
/// coherence between tracks `track_width` apart (or fully coherent).
#[derive(Debug, Clone, Copy)]
pub struct PsdRoad {
    pub psd: RoadPsd,
    pub coherence: Option<IsotropicCoherence>,
}

impl TwoTrackSpectrum for PsdRoad {
    fn elevation_psd(&self, n: f64) -> f64 {
        self.psd.gd(n)
    }
    fn coherence(&self, n: f64) -> f64 {
        self.coherence.map_or(1.0, |c| c.gamma2(n))
    }
}
