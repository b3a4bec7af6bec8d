//! Designs of experiments over the varied parameters: a full-factorial
//! grid (every combination of evenly spaced levels) or a Latin hypercube
//! (each parameter's range cut into `n` equal strata, every stratum used
//! once, strata paired at random; McKay, Beckman and Conover 1979) drawn
//! from a seeded ChaCha8 generator, so a seed always gives the same points.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::StudyError;
use crate::units::{self, Dimension};

/// The range of one parameter [SI] and its number of grid levels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Lowest value [SI].
    pub lo: f64,
    /// Highest value [SI].
    pub hi: f64,
    /// Grid levels (1: `lo` only); unused by the Latin hypercube.
    pub levels: usize,
}

impl Range {
    /// Level `j` of `levels` evenly spaced from `lo` to `hi` [SI].
    pub fn level(&self, j: usize) -> f64 {
        if self.levels <= 1 { self.lo } else { self.lo + (self.hi - self.lo) * j as f64 / (self.levels - 1) as f64 }
    }
}

/// One `--vary` item split: `NAME=LO..HI:N` -> (`NAME`, `Some("LO..HI:N")`);
/// a bare `NAME` (for `--sensitivity`) -> (`NAME`, `None`).
pub fn split_vary(item: &str) -> (&str, Option<&str>) {
    match item.split_once('=') {
        Some((name, range)) => (name.trim(), Some(range.trim())),
        None => (item.trim(), None),
    }
}

/// Parse `LO..HI:N` (or `LO..HI` when `levels_required` is false) with
/// units of `dimension` (`80N/mm..160N/mm:5`; bare numbers SI); `text`
/// names the item in errors.
pub fn parse_range(range: &str, dimension: Dimension, text: &str, levels_required: bool) -> Result<Range, StudyError> {
    let bad = |reason: String| StudyError::BadRange { text: text.to_string(), reason };
    let (span, levels) = match range.rsplit_once(':') {
        Some((span, n)) => {
            let n: usize = n.trim().parse().map_err(|_| {
                bad(format!("levels `{n}` must be a whole number from 1 to {}", crate::work_bounds::RANGE_POINTS))
            })?;
            if n == 0 {
                return Err(bad("levels must be at least 1".into()));
            }
            let bound = crate::work_bounds::RANGE_POINTS;
            if n > bound {
                return Err(bad(format!("{n} levels; at most {bound} a parameter")));
            }
            (span, n)
        }
        None if levels_required => return Err(bad("give LO..HI:N, N the number of grid levels".into())),
        None => (range, 1),
    };
    let (lo, hi) = span.split_once("..").ok_or_else(|| bad("give LO..HI:N (two values joined by ..)".into()))?;
    let value = |t: &str| units::parse(t, dimension).map_err(|e| bad(format!("{e}")));
    let (lo, hi) = (value(lo)?, value(hi)?);
    if hi < lo {
        return Err(bad(format!("LO {lo} exceeds HI {hi} (SI)")));
    }
    Ok(Range { lo, hi, levels })
}

/// How the points are chosen.
#[derive(Debug, Clone, PartialEq)]
pub enum Design {
    /// Every combination of the ranges' levels; the first parameter varies slowest.
    Grid,
    /// A Latin hypercube of `samples` points from `seed`.
    Lhs {
        /// Number of points.
        samples: usize,
        /// Seed of the ChaCha8 generator.
        seed: u64,
    },
}

/// Number of grid points: the product of the levels (checked against
/// `work_bounds::STUDY_POINTS` when the study is posed, so it fits).
pub fn grid_size(ranges: &[Range]) -> usize {
    ranges.iter().map(|r| r.levels.max(1)).product()
}

/// The number of points `design` gives over `ranges`, refused past
/// `work_bounds::STUDY_POINTS` before anything is allocated (the grid's
/// product of levels is counted in f64, so it cannot overflow).
pub fn check_points(ranges: &[Range], design: &Design) -> Result<usize, crate::work_bounds::TooMuchWork> {
    use crate::work_bounds::{STUDY_POINTS, check};
    match design {
        Design::Grid => {
            let size = ranges.iter().map(|r| r.levels.max(1) as f64).product();
            check("study points (the product of the --vary levels)", size, STUDY_POINTS, "use fewer levels, or --lhs")
        }
        Design::Lhs { samples, .. } => {
            check("study points (--lhs samples)", *samples as f64, STUDY_POINTS, "use fewer samples")
        }
    }
}

/// Values of grid point `index` [SI] (mixed radix, the last parameter fastest).
pub fn grid_point(ranges: &[Range], index: usize) -> Vec<f64> {
    let mut rest = index;
    let mut values = vec![0.0; ranges.len()];
    for (k, r) in ranges.iter().enumerate().rev() {
        let n = r.levels.max(1);
        values[k] = r.level(rest % n);
        rest /= n;
    }
    values
}

/// A Latin hypercube of `samples` points over `ranges` [SI]: for each
/// parameter a random permutation of the strata (Fisher-Yates) and a
/// uniform position inside each stratum.
pub fn latin_hypercube(ranges: &[Range], samples: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut points = vec![vec![0.0; ranges.len()]; samples];
    for (k, r) in ranges.iter().enumerate() {
        let mut strata: Vec<usize> = (0..samples).collect();
        for i in (1..samples).rev() {
            strata.swap(i, rng.random_range(0..=i));
        }
        for (point, stratum) in points.iter_mut().zip(strata) {
            let u: f64 = rng.random_range(0.0..1.0);
            point[k] = r.lo + (r.hi - r.lo) * (stratum as f64 + u) / samples as f64;
        }
    }
    points
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_levels_span_the_range_and_the_last_parameter_runs_fastest() {
        let r = [Range { lo: 1.0, hi: 3.0, levels: 3 }, Range { lo: 10.0, hi: 20.0, levels: 2 }];
        assert_eq!(grid_size(&r), 6);
        let all: Vec<_> = (0..6).map(|i| grid_point(&r, i)).collect();
        assert_eq!(all[0], vec![1.0, 10.0]);
        assert_eq!(all[1], vec![1.0, 20.0]);
        assert_eq!(all[5], vec![3.0, 20.0]);
    }

    /// Each stratum of each parameter holds exactly one point, and a seed
    /// repeats its points.
    #[test]
    fn latin_hypercube_fills_every_stratum_once() {
        let r = [Range { lo: 0.0, hi: 1.0, levels: 1 }, Range { lo: -5.0, hi: 5.0, levels: 1 }];
        let n = 17;
        let points = latin_hypercube(&r, n, 42);
        for (k, range) in r.iter().enumerate() {
            let mut seen = vec![false; n];
            for p in &points {
                let s = ((p[k] - range.lo) / (range.hi - range.lo) * n as f64).floor() as usize;
                assert!(!seen[s], "stratum {s} twice");
                seen[s] = true;
            }
        }
        assert_eq!(points, latin_hypercube(&r, n, 42));
        assert_ne!(points, latin_hypercube(&r, n, 43));
    }

    #[test]
    fn ranges_read_units_and_refuse_other_dimensions() {
        let r = parse_range("80N/mm..160 N/mm:5", Dimension::Stiffness, "x", true).unwrap();
        assert_eq!((r.lo, r.hi, r.levels), (80_000.0, 160_000.0, 5));
        let e = parse_range("80mm..160mm:5", Dimension::Stiffness, "x", true).unwrap_err().to_string();
        assert!(e.contains("length") && e.contains("stiffness"), "{e}");
        assert!(parse_range("1..2", Dimension::Ratio, "x", true).is_err());
        assert!(parse_range("2..1:3", Dimension::Ratio, "x", true).is_err());
        assert!(parse_range("1..2:0", Dimension::Ratio, "x", true).is_err());
    }

    /// One range of more levels than a range may have, or a grid or
    /// hypercube of more points than a study may have, is refused, and a
    /// grid whose product of levels overflows usize is counted, not wrapped.
    #[test]
    fn levels_and_points_are_bounded() {
        let e = parse_range("1..2:10001", Dimension::Ratio, "x=1..2:10001", true).unwrap_err();
        assert!(e.to_string().contains("10001 levels; at most 10000"), "{e}");
        assert_eq!(parse_range("1..2:10000", Dimension::Ratio, "x", true).unwrap().levels, 10_000);
        let r = |levels| Range { lo: 0.0, hi: 1.0, levels };
        assert_eq!(check_points(&[r(1000), r(1000)], &Design::Grid), Ok(1_000_000));
        let e = check_points(&[r(1000), r(1001)], &Design::Grid).unwrap_err();
        assert!(e.to_string().contains("would be 1001000, more than the 1000000 allowed"), "{e}");
        assert!(check_points(&[r(10_000); 8], &Design::Grid).is_err());
        assert!(check_points(&[r(1)], &Design::Lhs { samples: 1_000_001, seed: 1 }).is_err());
    }
}
