//! Discrete catalogues: springs come in steps and damper clicks are
//! discrete. Each stepped variable has a [`Step`]: multiples of a catalogue
//! step (springs: 25 lbf/in where nothing else is given), geometric steps
//! about the baseline (dampers: 2 %), or a list of values (a setup's spring
//! catalogue, a damper's click map; see `posing::default_step`). The continuous optimum is rounded to
//! the nearest catalogue value of each stepped variable, except that a
//! variable within half a step of its baseline keeps the baseline exactly
//! (it did not move: the file keeps what it had); catalogue values carry at
//! most 4 significant digits, so the point evaluated is the point written.
//! If that point violates a constraint (or a bound), every combination of
//! the neighbouring values below and above (2^k points for k stepped
//! variables, the baseline among them where it lies between) is evaluated
//! and the feasible one of least objective kept; if none is feasible the box
//! widens by a step each side (up to 3 steps and 1000 points in all). If
//! still none is (`full_car`): the springs are rounded and held, the other
//! variables solved again and rounded to their steps.
//! Variables without a step keep their continuous value.

use super::OptimiseError;
use crate::units::round_significant;

/// Widest search: catalogue values up to this many steps beyond floor/ceil [-].
const MAX_REACH: i64 = 3;
/// Most points the neighbour search evaluates [-].
const MAX_POINTS: usize = 1000;
/// Significant digits of a catalogue value (what the setup file gets) [-].
pub const SIGNIFICANT_DIGITS: i32 = 4;

/// The catalogue of one variable.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "kind", content = "size", rename_all = "snake_case")]
pub enum Step {
    /// Multiples of a step [N/m or N s/m] (a spring catalogue).
    Multiple(f64),
    /// Geometric steps about the baseline, baseline (1 + r)^k, r given [-]
    /// (damper adjusters, whose clicks change the force by a ratio).
    Ratio(f64),
    /// The listed values only, increasing [N/m or N s/m] (a setup's spring
    /// `rates`, a damper's click map); build with [`Step::values`].
    Values(Vec<f64>),
}

impl Step {
    /// A catalogue of the listed values [SI], each to
    /// [`SIGNIFICANT_DIGITS`], sorted, duplicates dropped.
    pub fn values(list: Vec<f64>) -> Step {
        let mut v: Vec<f64> = list.into_iter().map(|x| round_significant(x, SIGNIFICANT_DIGITS)).collect();
        v.sort_by(f64::total_cmp);
        v.dedup();
        Step::Values(v)
    }

    /// Continuous grid index of `x` [-] (`base`: the baseline value). For
    /// listed values: linear between neighbours (value i at index i), and
    /// beyond the ends by the end spacing.
    fn index(&self, x: f64, base: f64) -> f64 {
        match self {
            Step::Multiple(s) => x / s,
            Step::Ratio(r) => (x / base).ln() / (1.0 + r).ln(),
            Step::Values(v) if v.len() < 2 => v.first().map_or(0.0, |v0| (x - v0) / v0),
            Step::Values(v) => {
                let i = v.partition_point(|&a| a <= x).clamp(1, v.len() - 1) - 1;
                i as f64 + (x - v[i]) / (v[i + 1] - v[i])
            }
        }
    }

    /// Catalogue value at grid index `k`, to [`SIGNIFICANT_DIGITS`] (listed
    /// values: the nearest end beyond the list).
    fn value(&self, k: f64, base: f64) -> f64 {
        let v = match self {
            Step::Multiple(s) => k * s,
            Step::Ratio(r) => base * (1.0 + r).powf(k),
            Step::Values(v) => {
                return v.get(k.clamp(0.0, v.len().saturating_sub(1) as f64) as usize).copied().unwrap_or(base);
            }
        };
        if k == 0.0 && matches!(self, Step::Ratio(_)) { base } else { round_significant(v, SIGNIFICANT_DIGITS) }
    }

    /// The value `x` is rounded to: the baseline when within half a step of
    /// it, else the nearest catalogue value.
    pub fn nearest(&self, x: f64, base: f64) -> f64 {
        if (self.index(x, base) - self.index(base, base)).abs() < 0.5 {
            base
        } else {
            self.value(self.index(x, base).round(), base)
        }
    }

    /// Catalogue values from `reach - 1` steps below floor(x) to `reach - 1`
    /// above ceil(x), with the baseline where it lies in that range (each
    /// value once: a list's ends repeat beyond it).
    fn candidates(&self, x: f64, base: f64, reach: i64) -> Vec<f64> {
        let floor = self.index(x, base).floor();
        let mut out: Vec<f64> = Vec::new();
        for o in -reach + 1..=reach {
            let v = self.value(floor + o as f64, base);
            if !out.contains(&v) {
                out.push(v);
            }
        }
        let b = self.index(base, base);
        if b >= floor - (reach - 1) as f64 && b <= floor + reach as f64 && !out.contains(&base) {
            out.push(base);
        }
        out
    }

    /// Size of one step at `x`, in the variable's unit (listed values: the
    /// spacing of the two values about `x`).
    pub fn size_at(&self, x: f64) -> f64 {
        match self {
            Step::Multiple(s) => *s,
            Step::Ratio(r) => r * x,
            Step::Values(v) if v.len() < 2 => 0.0,
            Step::Values(v) => {
                let i = v.partition_point(|&a| a <= x).clamp(1, v.len() - 1) - 1;
                v[i + 1] - v[i]
            }
        }
    }
}

/// The outcome of rounding to the catalogue.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CatalogueOutcome {
    /// The nearest catalogue point is feasible.
    Nearest {
        /// Variable values [SI].
        values: Vec<f64>,
        /// Objective there [-].
        objective: f64,
    },
    /// The nearest was not; this neighbour is the best feasible one.
    Neighbour {
        /// Variable values [SI].
        values: Vec<f64>,
        /// Objective there [-].
        objective: f64,
        /// Points evaluated.
        checked: usize,
    },
    /// No neighbouring catalogue point is feasible.
    Infeasible {
        /// Points evaluated.
        checked: usize,
    },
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

/// Round `optimum` [SI] to the catalogues `steps` (None: continuous) about
/// the baseline `base` [SI] within `bounds`; `evaluate` gives (objective,
/// feasible) at a point.
pub fn round_to_catalogue(
    optimum: &[f64],
    base: &[f64],
    steps: &[Option<Step>],
    bounds: &[(f64, f64)],
    evaluate: &CheckPoint,
) -> Result<CatalogueOutcome, OptimiseError> {
    let in_bounds =
        |v: &[f64]| v.iter().zip(bounds).all(|(x, (lo, hi))| *x >= lo * (1.0 - 1e-12) && *x <= hi * (1.0 + 1e-12));
    let nearest: Vec<f64> =
        optimum.iter().zip(steps).zip(base).map(|((x, s), b)| s.as_ref().map_or(*x, |s| s.nearest(*x, *b))).collect();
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
        let lists: Vec<Vec<f64>> = stepped
            .iter()
            .map(|&i| steps[i].as_ref().map_or_else(Vec::new, |s| s.candidates(optimum[i], base[i], reach)))
            .collect();
        let points = lists.iter().try_fold(1usize, |a, l| a.checked_mul(l.len())).filter(|p| checked + p <= MAX_POINTS);
        let Some(points) = points else { break };
        for index in 0..points {
            let mut point = optimum.to_vec();
            let mut rest = index;
            for (&i, list) in stepped.iter().zip(&lists) {
                point[i] = list[rest % list.len()];
                rest /= list.len();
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
        let (base, step) = ([5.0, 5.0], Some(Step::Multiple(0.1)));
        let out =
            round_to_catalogue(&[1.26, 2.74], &base, &[step.clone(), step.clone()], &[(0.0, 10.0), (0.0, 10.0)], &eval)
                .unwrap();
        let CatalogueOutcome::Neighbour { values, checked, .. } = out else { panic!("{out:?}") };
        assert!((values[0] - 1.3).abs() < 1e-12 && (values[1] - 2.8).abs() < 1e-12, "{values:?}");
        assert_eq!(checked, 3);
        let ok = round_to_catalogue(&[1.26, 2.94], &base, &[step, None], &[(0.0, 10.0), (0.0, 10.0)], &eval).unwrap();
        let (values, _) = ok.chosen().unwrap();
        assert!((values[0] - 1.3).abs() < 1e-12 && values[1] == 2.94, "{values:?}");
    }

    /// A variable within half a step of its baseline keeps the baseline
    /// (multiples: 20 N/mm baseline, 4.378 N/mm steps, optimum 21.5 N/mm is
    /// 0.34 steps away); beyond half a step it goes to the nearest multiple
    /// (23 N/mm -> 5 x 4.378 = 21.89 N/mm, 4 digits). Ratio steps of 2 %
    /// from 500: 511 is 1.10 steps -> 500 x 1.02 = 510.
    #[test]
    fn unmoved_variables_keep_their_baseline_and_values_have_four_digits() {
        // Decimal rounding by a power of ten is exact to one ulp.
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
        let spring = Step::Multiple(4378.2);
        assert_eq!(spring.nearest(21.5e3, 20e3), 20e3);
        assert!(close(spring.nearest(23e3, 20e3), 21890.0));
        let damper = Step::Ratio(0.02);
        assert_eq!(damper.nearest(504.0, 500.0), 500.0);
        assert!(close(damper.nearest(511.0, 500.0), 510.0));
        assert!(close(damper.nearest(489.9, 500.0), 490.2));
    }

    /// Listed values (a spring shelf 15, 17.5, 20, 22.5, 25, 30 N/mm; the
    /// baseline 20 N/mm is on it): 21 N/mm is 0.4 of the 2.5 N/mm gap above
    /// it and keeps the baseline; 21.5 N/mm (0.6) goes to 22.5; 28 N/mm is
    /// 0.6 of the 5 N/mm gap from 25 and goes to 30; beyond the list the end
    /// is the nearest value. A baseline off the list (21 N/mm) stays within
    /// half a gap of itself.
    #[test]
    fn listed_values_round_to_the_list_and_keep_an_unmoved_baseline() {
        let shelf = Step::values(vec![30e3, 15e3, 17.5e3, 20e3, 22.5e3, 25e3, 25e3]);
        assert_eq!(shelf, Step::Values(vec![15e3, 17.5e3, 20e3, 22.5e3, 25e3, 30e3]), "sorted, once each");
        assert_eq!(shelf.nearest(21e3, 20e3), 20e3);
        assert_eq!(shelf.nearest(21.5e3, 20e3), 22.5e3);
        assert_eq!(shelf.nearest(28e3, 20e3), 30e3);
        assert_eq!(shelf.nearest(80e3, 20e3), 30e3);
        assert_eq!(shelf.nearest(1e3, 20e3), 15e3);
        assert_eq!(shelf.nearest(21.3e3, 21e3), 21e3);
        assert_eq!(shelf.nearest(22.4e3, 21e3), 22.5e3);
        assert_eq!(shelf.size_at(26e3), 5e3);
        // Every candidate is on the list or the baseline, each once.
        let c = shelf.candidates(29e3, 20e3, 3);
        assert!(c.iter().all(|v| [15e3, 17.5e3, 20e3, 22.5e3, 25e3, 30e3].contains(v)), "{c:?}");
        assert_eq!(c.len(), c.iter().filter(|v| c.iter().filter(|w| w == v).count() == 1).count());
        // Values carry 4 significant digits: 25 lbf/in = 4378.17 N/m -> 4378.
        assert_eq!(Step::values(vec![4378.17]), Step::Values(vec![4378.0]));
    }
}
