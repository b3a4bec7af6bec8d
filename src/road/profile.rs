//! A road profile: heights of one or two wheel paths on an equally spaced
//! grid of distance, with linear interpolation between samples.

use super::RoadError;

/// Heights of a road along its length, one or two wheel paths.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Profile {
    /// Distance along the road of each sample, equally spaced and increasing [m].
    pub x: Vec<f64>,
    /// Height of the left wheel path (the only path of a one-track road) [m].
    pub z_left: Vec<f64>,
    /// Height of the right wheel path, for a two-track road [m].
    pub z_right: Option<Vec<f64>>,
}

/// Heights of the wheel paths at one position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackHeights {
    /// Left (or only) wheel path height [m].
    pub left: f64,
    /// Right wheel path height [m], for a two-track road.
    pub right: Option<f64>,
}

/// Spacing tolerance for "equally spaced": 1 % of dx, enough for positions
/// printed with a few decimals, tight enough that the PSD's frequency axis
/// is right to 1 %.
const SPACING_TOLERANCE: f64 = 0.01;

impl Profile {
    /// A checked profile: at least two samples, equal lengths, x equally spaced and increasing.
    pub fn new(x: Vec<f64>, z_left: Vec<f64>, z_right: Option<Vec<f64>>) -> Result<Profile, RoadError> {
        if x.len() != z_left.len() {
            return Err(RoadError::LengthMismatch { what: "x and z_left", a: x.len(), b: z_left.len() });
        }
        if let Some(right) = &z_right
            && right.len() != z_left.len()
        {
            return Err(RoadError::LengthMismatch { what: "z_left and z_right", a: z_left.len(), b: right.len() });
        }
        if x.len() < 2 {
            return Err(RoadError::ProfileTooShort {
                samples: x.len(),
                needed: "a profile needs at least 2 samples".into(),
            });
        }
        let dx = x[1] - x[0];
        let start = x[0];
        for (i, &xi) in x.iter().enumerate() {
            let expected = start + i as f64 * dx;
            let on_grid = dx > 0.0 && (xi - expected).abs() <= SPACING_TOLERANCE * dx;
            if !on_grid {
                return Err(RoadError::NonUniformSpacing { index: i, x: xi, dx });
            }
        }
        Ok(Profile { x, z_left, z_right })
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// True when the profile has no samples (never for a checked profile).
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Sample spacing [m], from the first and last sample.
    pub fn dx(&self) -> f64 {
        (self.x[self.x.len() - 1] - self.x[0]) / (self.x.len() - 1) as f64
    }

    /// Distance from the first to the last sample [m].
    pub fn length(&self) -> f64 {
        self.x[self.x.len() - 1] - self.x[0]
    }

    /// True for a two-track (left and right) profile.
    pub fn is_two_track(&self) -> bool {
        self.z_right.is_some()
    }

    /// Heights at distance `x` [m], linearly interpolated between samples.
    pub fn heights_at(&self, x: f64) -> Result<TrackHeights, RoadError> {
        let start = self.x[0];
        let end = self.x[self.x.len() - 1];
        if !(x >= start && x <= end) {
            return Err(RoadError::OutOfRange { x, start, end });
        }
        let position = (x - start) / self.dx();
        let i = (position.floor() as usize).min(self.x.len() - 2);
        let fraction = position - i as f64;
        let lerp = |z: &[f64]| z[i] + fraction * (z[i + 1] - z[i]);
        Ok(TrackHeights { left: lerp(&self.z_left), right: self.z_right.as_deref().map(lerp) })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_linearly_and_hits_samples() {
        let x: Vec<f64> = (0..5).map(|i| i as f64 * 0.5).collect();
        let left: Vec<f64> = x.iter().map(|x| 2.0 * x + 1.0).collect();
        let right: Vec<f64> = x.iter().map(|x| -x).collect();
        let p = Profile::new(x, left, Some(right)).unwrap();
        // A straight line is reproduced exactly by linear interpolation.
        let h = p.heights_at(1.3).unwrap();
        assert!((h.left - 3.6).abs() < 1e-12 && (h.right.unwrap() + 1.3).abs() < 1e-12);
        assert_eq!(p.heights_at(2.0).unwrap().left, 5.0);
        assert_eq!(p.heights_at(0.0).unwrap().left, 1.0);
        assert!(matches!(p.heights_at(2.01), Err(RoadError::OutOfRange { .. })));
        assert!(matches!(p.heights_at(f64::NAN), Err(RoadError::OutOfRange { .. })));
        assert_eq!(p.length(), 2.0);
        assert_eq!(p.dx(), 0.5);
    }

    #[test]
    fn rejects_bad_grids() {
        assert!(matches!(
            Profile::new(vec![0.0, 1.0, 2.5], vec![0.0; 3], None),
            Err(RoadError::NonUniformSpacing { index: 2, .. })
        ));
        assert!(matches!(Profile::new(vec![1.0, 0.0], vec![0.0; 2], None), Err(RoadError::NonUniformSpacing { .. })));
        assert!(matches!(Profile::new(vec![0.0], vec![0.0], None), Err(RoadError::ProfileTooShort { .. })));
        assert!(matches!(
            Profile::new(vec![0.0, 1.0], vec![0.0; 2], Some(vec![0.0])),
            Err(RoadError::LengthMismatch { .. })
        ));
    }
}
