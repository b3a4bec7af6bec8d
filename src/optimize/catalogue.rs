//! Discrete catalogues: springs come in steps and damper clicks are
//! discrete. The continuous optimum is rounded to the nearest catalogue
//! value of each stepped variable; if that point violates a constraint (or a
//! bound), every combination of the neighbouring values below and above
//! (2^k points for k stepped variables) is evaluated and the feasible one of
//! least objective kept. Variables without a step keep their continuous
//! value.

use super::OptimizeError;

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

/// Round `optimum` [SI] to multiples of `steps` (None: continuous) within
/// `bounds`; `evaluate` gives (objective, feasible) at a point.
pub fn round_to_catalogue(
    optimum: &[f64],
    steps: &[Option<f64>],
    bounds: &[(f64, f64)],
    evaluate: &dyn Fn(&[f64]) -> Result<(f64, bool), OptimizeError>,
) -> Result<CatalogueOutcome, OptimizeError> {
    let in_bounds = |v: &[f64]| v.iter().zip(bounds).all(|(x, (lo, hi))| *x >= lo * (1.0 - 1e-12) && *x <= hi * (1.0 + 1e-12));
    let nearest: Vec<f64> =
        optimum.iter().zip(steps).map(|(x, s)| s.map_or(*x, |s| (x / s).round() * s)).collect();
    if in_bounds(&nearest) {
        let (objective, feasible) = evaluate(&nearest)?;
        if feasible {
            return Ok(CatalogueOutcome::Nearest { values: nearest, objective });
        }
    }
    let stepped: Vec<usize> = (0..optimum.len()).filter(|&i| steps[i].is_some()).collect();
    let mut best: Option<(Vec<f64>, f64)> = None;
    let mut checked = 0;
    for mask in 0..(1usize << stepped.len()) {
        let mut point = optimum.to_vec();
        for (bit, &i) in stepped.iter().enumerate() {
            let s = steps[i].unwrap_or(1.0);
            point[i] = if mask >> bit & 1 == 1 { (optimum[i] / s).ceil() * s } else { (optimum[i] / s).floor() * s };
        }
        if !in_bounds(&point) || point == nearest {
            continue;
        }
        checked += 1;
        let (objective, feasible) = evaluate(&point)?;
        if feasible && best.as_ref().is_none_or(|(_, b)| objective < *b) {
            best = Some((point, objective));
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
        let eval = |v: &[f64]| -> Result<(f64, bool), OptimizeError> {
            let f = (v[0] - 1.26).powi(2) + (v[1] - 2.74).powi(2);
            Ok((f, v[0] + v[1] >= 4.1 - 1e-12))
        };
        let out = round_to_catalogue(&[1.26, 2.74], &[Some(0.1), Some(0.1)], &[(0.0, 10.0), (0.0, 10.0)], &eval)
            .unwrap();
        let CatalogueOutcome::Neighbour { values, checked, .. } = out else { panic!("{out:?}") };
        assert!((values[0] - 1.3).abs() < 1e-12 && (values[1] - 2.8).abs() < 1e-12, "{values:?}");
        assert_eq!(checked, 3);
        let ok = round_to_catalogue(&[1.26, 2.94], &[Some(0.1), None], &[(0.0, 10.0), (0.0, 10.0)], &eval).unwrap();
        let (values, _) = ok.chosen().unwrap();
        assert!((values[0] - 1.3).abs() < 1e-12 && values[1] == 2.94, "{values:?}");
    }
}
