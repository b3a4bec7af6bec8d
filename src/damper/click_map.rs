//! Click map: damper force as a function of velocity and adjuster
//! positions, built from dyno runs.
//!
//! Model (linear in the clicks at each velocity):
//!
//!   F(v, p) = F_0(v) + sum_j S_j(v) p_j,
//!
//! with p_j the click position of adjuster j and S_j(v) its force per click
//! [N/click]. Every run is resampled on a common velocity grid (the range
//! all runs cover, linear interpolation of each run's table); at each grid
//! velocity F_0 and S_j are the least-squares solution over the runs, so
//! positions between measured clicks are interpolated linearly. The map's
//! RMS residual on the data is kept so a user sees how well the linear click
//! model fits (a piecewise damper whose slopes move linearly with clicks is
//! represented exactly). Data that cannot identify every S_j (an adjuster
//! never moved, or moved only together with another) is refused.

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use super::DamperError;
use super::curve::symmetric_grid;
use super::dyno::DynoData;

/// Grid velocities of a click map.
const GRID_POINTS: usize = 61;

/// The click map of one damper.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClickMap {
    /// Adjuster names.
    pub adjusters: Vec<String>,
    /// Lowest click of each adjuster in the data [clicks].
    pub min_click: Vec<i64>,
    /// Highest click of each adjuster in the data [clicks].
    pub max_click: Vec<i64>,
    /// Grid velocities, symmetric about zero [m/s].
    pub velocity: Vec<f64>,
    /// F_0 at each grid velocity [N].
    pub base: Vec<f64>,
    /// S_j at each grid velocity, per adjuster [N/click].
    pub sensitivity: Vec<Vec<f64>>,
    /// RMS difference between the map and the runs on the grid [N].
    pub rms_residual: f64,
}

impl ClickMap {
    /// Build the map from dyno data.
    pub fn from_dyno(data: &DynoData) -> Result<ClickMap, DamperError> {
        let n = data.adjusters.len();
        let degenerate = |reason: String| DamperError::DegenerateMap { reason: format!("{}: {reason}", data.file) };
        let mut min_click = vec![i64::MAX; n];
        let mut max_click = vec![i64::MIN; n];
        for run in &data.runs {
            for j in 0..n {
                min_click[j] = min_click[j].min(run.positions[j]);
                max_click[j] = max_click[j].max(run.positions[j]);
            }
        }
        for j in 0..n {
            if min_click[j] == max_click[j] {
                return Err(degenerate(format!(
                    "adjuster `{}` is at click {} in every run, so its effect cannot be known; add runs that move it",
                    data.adjusters[j], min_click[j]
                )));
            }
        }
        if data.runs.len() < n + 1 {
            return Err(degenerate(format!(
                "{} runs cannot identify {} adjusters and the base curve; at least {} are needed",
                data.runs.len(),
                n,
                n + 1
            )));
        }
        let vmax = data
            .runs
            .iter()
            .map(|r| {
                let v = r.curve.velocities();
                (-v[0]).min(v[v.len() - 1])
            })
            .fold(f64::INFINITY, f64::min);
        if vmax <= 0.0 {
            return Err(degenerate("the runs do not all cover both bump and rebound velocities".into()));
        }
        let velocity = symmetric_grid(vmax, GRID_POINTS);
        let x =
            DMatrix::from_fn(
                data.runs.len(),
                n + 1,
                |i, j| {
                    if j == 0 { 1.0 } else { data.runs[i].positions[j - 1] as f64 }
                },
            );
        let normal = x.transpose() * &x;
        let cholesky = normal.clone().cholesky().ok_or_else(|| {
            degenerate("the adjuster positions of the runs are linearly dependent (adjusters always moved together); vary them independently".into())
        })?;
        // Condition check: a nearly singular design gives meaningless sensitivities.
        let eig = normal.symmetric_eigenvalues();
        let (lo, hi) = (eig.min(), eig.max());
        if lo <= hi * 1e-12 {
            return Err(degenerate("the adjuster positions of the runs are nearly linearly dependent".into()));
        }
        let mut base = Vec::with_capacity(velocity.len());
        let mut sensitivity = vec![Vec::with_capacity(velocity.len()); n];
        let mut residual2 = 0.0;
        for &v in &velocity {
            let y = DVector::from_iterator(data.runs.len(), data.runs.iter().map(|r| r.curve.force(v)));
            let beta = cholesky.solve(&(x.transpose() * &y));
            residual2 += (&x * &beta - &y).norm_squared();
            base.push(beta[0]);
            for j in 0..n {
                sensitivity[j].push(beta[j + 1]);
            }
        }
        let rms_residual = (residual2 / (velocity.len() * data.runs.len()) as f64).sqrt();
        Ok(ClickMap {
            adjusters: data.adjusters.clone(),
            min_click,
            max_click,
            velocity,
            base,
            sensitivity,
            rms_residual,
        })
    }

    /// Force at grid point `i` for (possibly fractional) positions `p` [N].
    pub fn force_at(&self, i: usize, p: &[f64]) -> f64 {
        self.base[i] + self.sensitivity.iter().zip(p).map(|(s, pj)| s[i] * pj).sum::<f64>()
    }

    /// The map's curve at positions `p` on its grid: (velocity [m/s], force [N]).
    pub fn curve(&self, p: &[f64]) -> (Vec<f64>, Vec<f64>) {
        (self.velocity.clone(), (0..self.velocity.len()).map(|i| self.force_at(i, p)).collect())
    }

    /// Highest grid velocity [m/s].
    pub fn vmax(&self) -> f64 {
        self.velocity[self.velocity.len() - 1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::damper::dyno::parse_dyno;

    /// The shipped example is synthesised from slopes linear in clicks, so
    /// the map reproduces the stated click model: at v = 0.03 m/s (below the
    /// 0.05 m/s knee) bump force per ls_bump click = 40 N s/m x 0.03 m/s = 1.2
    /// N; hs_bump has no effect there; at v = -0.3 m/s the hs_rebound click
    /// moves the force by -60 x 0.25 = -15 N (see the file's header).
    #[test]
    fn example_map_recovers_its_click_model() {
        let text = std::fs::read_to_string("setups/dyno/example_damper.csv").unwrap();
        let map = ClickMap::from_dyno(&parse_dyno(&text, "example").unwrap()).unwrap();
        assert_eq!(map.adjusters, ["ls_bump", "hs_bump", "ls_rebound", "hs_rebound"]);
        // file values are printed to 0.01 N: residual of that order
        assert!(map.rms_residual < 0.01, "{}", map.rms_residual);
        let at = |v: f64| map.velocity.iter().position(|x| (x - v).abs() < 1e-9).unwrap();
        // 0.01 N printing / ~5 clicks of lever: 0.01 N/click
        assert!((map.sensitivity[0][at(0.03)] - 1.2).abs() < 0.01);
        assert!(map.sensitivity[1][at(0.03)].abs() < 0.01);
        assert!((map.sensitivity[3][at(-0.3)] - (-15.0)).abs() < 0.01);
    }

    #[test]
    fn degenerate_data_is_refused_with_the_reason() {
        let text = "velocity,force,a,b\n-0.1,-10,1,1\n0.1,10,1,1\n-0.1,-20,2,1\n0.1,20,2,1\n-0.1,-30,3,1\n0.1,30,3,1\n";
        let e = ClickMap::from_dyno(&parse_dyno(text, "d.csv").unwrap()).unwrap_err().to_string();
        assert!(e.contains("`b`") && e.contains("every run"), "{e}");
        let text = "velocity,force,a,b\n-0.1,-10,1,1\n0.1,10,1,1\n-0.1,-20,2,2\n0.1,20,2,2\n-0.1,-30,3,3\n0.1,30,3,3\n";
        let e = ClickMap::from_dyno(&parse_dyno(text, "d.csv").unwrap()).unwrap_err().to_string();
        assert!(e.contains("linearly dependent"), "{e}");
    }
}
