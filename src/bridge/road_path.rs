//! The road under the wheels along the vehicle's path: an ISO 8608 profile
//! from [`crate::road::generate`] (the deck and the rigid approach and exit
//! share one continuous road), faded in from zero over a lead-in so the
//! vehicle starts at rest in static equilibrium:
//!
//! ```text
//! r(s) = w(s) z(s),   w = 0 for s < 0,  (1 - cos(pi s / s_lead)) / 2 on [0, s_lead],  1 beyond
//! ```
//!
//! z between samples is the road module's linear interpolation, so its
//! slope dz/ds is the slope of the sample segment; the rate a wheel sees at
//! speed V is V dr/ds.

use super::BridgeError;
use crate::road::iso8608::{FrequencyBand, RoadClass, RoadPsd};
use crate::road::{Method, Profile, RoadSpec, Tracks, generate};

/// Sample spacing of generated roads [m]: 1/7 of the shortest ISO band wavelength (0.35 m).
pub const ROAD_DX: f64 = 0.05;

/// The road along the path; `s` is the distance from where the front contact starts [m].
#[derive(Debug, Clone, PartialEq)]
pub struct RoadPath {
    /// The profile, None for a perfectly smooth road.
    pub profile: Option<Profile>,
    /// Fade-in length s_lead [m].
    pub lead_in: f64,
    /// Road class, for reports.
    pub class: Option<RoadClass>,
}

impl RoadPath {
    /// A smooth road.
    pub fn smooth() -> RoadPath {
        RoadPath { profile: None, lead_in: 0.0, class: None }
    }

    /// An ISO 8608 road of `class` (geometric mean of the class, w = 2, the ISO band) at `seed`, at least
    /// `length` [m] long, faded in over `lead_in` [m].
    pub fn iso(class: RoadClass, seed: u64, length: f64, lead_in: f64) -> Result<RoadPath, BridgeError> {
        if !(lead_in.is_finite() && lead_in >= 0.0) {
            return Err(BridgeError::InvalidParameter {
                name: "run.lead_in",
                value: lead_in,
                allowed: "zero or a positive length in m".into(),
            });
        }
        let band = FrequencyBand::ISO;
        let length = length.max(band.longest_wavelength() * 1.001);
        let spec = RoadSpec {
            psd: RoadPsd::iso_class(class),
            band,
            length: (length / ROAD_DX).ceil() * ROAD_DX,
            dx: ROAD_DX,
            seed,
            tracks: Tracks::Single,
        };
        Ok(RoadPath { profile: Some(generate(&spec, Method::Ifft)?), lead_in, class: Some(class) })
    }

    /// Road height [m] and slope dr/ds [-] at `s` [m].
    pub fn at(&self, s: f64) -> (f64, f64) {
        let Some(p) = &self.profile else { return (0.0, 0.0) };
        if s <= 0.0 {
            return (0.0, 0.0);
        }
        let dx = p.dx();
        let last = p.len() - 2;
        let position = (s - p.x[0]) / dx;
        let i = (position.floor().max(0.0) as usize).min(last);
        let fraction = (position - i as f64).clamp(0.0, 1.0);
        let (z0, z1) = (p.z_left[i], p.z_left[i + 1]);
        let (z, dz) = (z0 + fraction * (z1 - z0), (z1 - z0) / dx);
        if s >= self.lead_in {
            return (z, dz);
        }
        let phase = std::f64::consts::PI * s / self.lead_in;
        let (w, dw) = ((1.0 - phase.cos()) / 2.0, std::f64::consts::PI * phase.sin() / (2.0 * self.lead_in));
        (w * z, dw * z + w * dz)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The faded road is continuous with a continuous slope into the full
    /// road, zero before the start, and the slope is the derivative of the height.
    #[test]
    fn fade_in_is_smooth_and_slope_is_the_derivative() {
        let road = RoadPath::iso(RoadClass::C, 3, 100.0, 5.02).unwrap();
        assert_eq!(road.at(-1.0), (0.0, 0.0));
        let d = 1e-4;
        for s in [0.52, 2.51, 4.03, 7.33, 60.01] {
            let numeric = (road.at(s + d).0 - road.at(s - d).0) / (2.0 * d);
            // Inside one 5 cm segment the central difference is exact up to the
            // fade's curvature: (pi/5)^2 z d^2 ~ 1e-10.
            assert!((numeric - road.at(s).1).abs() < 1e-6, "s {s}: {numeric} vs {}", road.at(s).1);
        }
        // The lead-in ends inside a road segment, where the road slope is continuous.
        let (a, b) = (road.at(5.02 - 1e-9), road.at(5.02 + 1e-9));
        assert!((a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-6);
    }
}
