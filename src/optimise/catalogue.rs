//! Discrete catalogues: springs come in steps and damper clicks are
//! discrete. The continuous optimum is rounded to the nearest catalogue
//! value of each stepped variable; if that point violates a constraint (or a
//! bound), every combination of the neighbouring values below and above
//! (2^k points for k stepped variables) is evaluated and the feasible one of
//! least objective kept; if none is feasible the box widens by a step each
//! side ((2r)^k points at reach r, up to r = 3 and 1000 points in all).
//! Variables without a step keep their continuous value.

use super::OptimiseError;

/// Widest search: catalogue values up to this many steps beyond floor/ceil [-].
const MAX_REACH: i64 = 3;
/// Most points the neighbour search evaluates [-].
const MAX_POINTS: usize = 1000;

/// The outcome of rounding to the catalogue.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CatalogueOutcome {
    /// The nearest catalogue point is feasible.
    Nearest { values: Vec<f64>, objective: f64 },
    /// The nearest was not; this neighbour is the best feasible one.
    Neighbour { values: Vec<f64>, objective: f64, checked: usize },
    /// No neighbouring catalogue point is feasible.
    Infeasible { checked: usize },
}

impl CatalogueOutcome {
    /// The chosen values and objective, if any.
    pub fn chosen(&self) -> Option<(&[f64], f64)> {
        match self {
            CatalogueOutcome::Nearest { values, objective } | CatalogueOutcome::Neighbour { values, objective, .. } => {
                Some((values, *objective))
            }
            CatalogueOutcome::Infeasible { .. } => None,
        }
    }
}

/// Objective and feasibility of a candidate point.
pub type CheckPoint<'a> = dyn Fn(&[f64]) -> Result<(f64, bool), OptimiseError> + 'a;

/// Round `optimum` [SI] to multiples of `steps` (None: continuous) within
/// `bounds`; `evaluate` gives (objective, feasible) at a point.
pub fn round_to_catalogue(
    optimum: &[f64],
    steps: &[Option<f64>],
    bounds: &[(f64, f64)],
    evaluate: &CheckPoint,
) -> Result<CatalogueOutcome, OptimiseError> {
    let in_bounds =
        |v: &[f64]| v.iter().zip(bounds).all(|(x, (lo, hi))| *x >= lo * (1.0 - 1e-12) && *x <= hi * (1.0 + 1e-12));
    let nearest: Vec<f64> = optimum.iter().zip(steps).map(|(x, s)| s.map_or(*x, |s| (x / s).round() * s)).collect();
    if in_bounds(&nearest) {
        let (objective, feasible) = evaluate(&nearest)?;
        if feasible {
            return Ok(CatalogueOutcome::Nearest { values: nearest, objective });
        }
    }
    let stepped: Vec<usize> = (0..optimum.len()).filter(|&i| steps[i].is_some()).collect();
    let mut best: Option<(Vec<f64>, f64)> = None;
    let mut checked = 0;
    let mut seen = vec![nearest.clone()];
    for reach in 1..=MAX_REACH {
        let width = 2 * reach as usize;
        let points = width.checked_pow(stepped.len() as u32).filter(|p| checked + p <= MAX_POINTS);
        let Some(points) = points else { break };
        for index in 0..points {
            let mut point = optimum.to_vec();
            let mut rest = index;
            for &i in &stepped {
                let s = steps[i].unwrap_or(1.0);
                let offset = (rest % width) as i64 - reach + 1;
                rest /= width;
                point[i] = ((optimum[i] / s).floor() + offset as f64) * s;
            }
            if !in_bounds(&point) || seen.contains(&point) {
                continue;
            }
            seen.push(point.clone());
            checked += 1;
            let (objective, feasible) = evaluate(&point)?;
            if feasible && best.as_ref().is_none_or(|(_, b)| objective < *b) {
                best = Some((point, objective));
            }
        }
        if best.is_some() {
            break;
        }
    }
    Ok(match best {
        Some((values, objective)) => CatalogueOutcome::Neighbour { values, objective, checked },
        None => CatalogueOutcome::Infeasible { checked },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A bowl centred at (1.26, 2.74) with the constraint x + y >= 4.1: the
    /// nearest grid point (1.3, 2.7) on a 0.1 grid sums to 4.0 and fails;
    /// of the neighbours (1.2|1.3, 2.7|2.8) the feasible ones are (1.3, 2.8)
    /// (sum 4.1) only; it is chosen.
    #[test]
    fn an_infeasible_nearest_point_falls_back_to_the_best_feasible_neighbour() {
        let eval = |v: &[f64]| -> Result<(f64, bool), OptimiseError> {
            let f = (v[0] - 1.26).powi(2) + (v[1] - 2.74).powi(2);
            Ok((f, v[0] + v[1] >= 4.1 - 1e-12))
        };
        let out =
            round_to_catalogue(&[1.26, 2.74], &[Some(0.1), Some(0.1)], &[(0.0, 10.0), (0.0, 10.0)], &eval).unwrap();
        let CatalogueOutcome::Neighbour { values, checked, .. } = out else { panic!("{out:?}") };
        assert!((values[0] - 1.3).abs() < 1e-12 && (values[1] - 2.8).abs() < 1e-12, "{values:?}");
        assert_eq!(checked, 3);
        let ok = round_to_catalogue(&[1.26, 2.94], &[Some(0.1), None], &[(0.0, 10.0), (0.0, 10.0)], &eval).unwrap();
        let (values, _) = ok.chosen().unwrap();
        assert!((values[0] - 1.3).abs() < 1e-12 && values[1] == 2.94, "{values:?}");
    }
}
