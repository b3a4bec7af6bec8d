//! Choosing clicks: the adjuster positions whose click-map curve is closest
//! to a target curve over |v| <= v_max, as bounded least squares solved as a
//! QP with Clarabel, then rounded to whole clicks.
//!
//! With the click map F(v_i, p) = F_0,i + S_i p on the grid points v_i with
//! |v_i| <= v_max, and target T_i, the problem is
//!
//!   min_p (1/N) sum_i (F_0,i + S_i p - T_i)^2   s.t.  p_min <= p <= p_max,
//!
//! i.e. Clarabel's standard form min (1/2) p^T P p + q^T p, A p + s = b,
//! s in the nonnegative cone, with P = (2/N) S^T S, q = (2/N) S^T (F_0 - T),
//! A = [I; -I], b = [p_max; -p_min]. The continuous optimum is then rounded:
//! every combination of whole clicks within one click of floor/ceil of each
//! adjuster is evaluated and the best kept, and its error reported. A fit is
//! only reported when Clarabel's status is `Solved`; the status is always
//! returned. An adjuster with no effect over the velocity range makes the
//! problem degenerate (any click is as good) and is refused with the reason.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus};
use serde::Serialize;

use super::DamperError;
use super::click_map::ClickMap;
use super::curve::DamperCurve;

/// The chosen click of one adjuster.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AdjusterClick {
    /// Adjuster name, as in the click map.
    pub name: String,
    /// Continuous optimum [clicks].
    pub continuous: f64,
    /// Recommended whole click [clicks].
    pub click: i64,
    /// Lowest valid click [clicks].
    pub min: i64,
    /// Highest valid click [clicks].
    pub max: i64,
}

/// A solved fit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClickFit {
    /// The chosen click of each adjuster, in click-map order.
    pub adjusters: Vec<AdjusterClick>,
    /// RMS force error of the continuous optimum over the fit range [N].
    pub rms_error_continuous: f64,
    /// RMS force error after rounding to whole clicks [N].
    pub rms_error_rounded: f64,
    /// Largest force error after rounding [N].
    pub max_error_rounded: f64,
    /// Fit velocities [m/s].
    pub velocity: Vec<f64>,
    /// Target force at the fit velocities [N].
    pub target: Vec<f64>,
    /// Click-map force at the recommended clicks [N].
    pub fitted: Vec<f64>,
}

/// Solver status and, only when it is `Solved`, the fit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FitOutcome {
    /// Clarabel's status, e.g. `Solved`, `MaxIterations`.
    pub status: String,
    /// The fit; None unless `status` is `Solved`.
    pub fit: Option<ClickFit>,
}

/// Grid indices with |v| <= vmax and the target there.
fn fit_points(map: &ClickMap, target: &DamperCurve, vmax: f64) -> Result<(Vec<usize>, Vec<f64>), DamperError> {
    if !(vmax.is_finite() && vmax > 0.0) {
        return Err(DamperError::InvalidFit { reason: format!("velocity range {vmax} m/s must be > 0") });
    }
    // Grid spacing tolerance: the map's grid ends at its vmax up to rounding.
    if vmax > map.vmax() * (1.0 + 1e-9) {
        return Err(DamperError::InvalidFit {
            reason: format!("the dyno data covers |v| <= {:.4} m/s, less than the fit range {vmax} m/s", map.vmax()),
        });
    }
    let idx: Vec<usize> = (0..map.velocity.len()).filter(|&i| map.velocity[i].abs() <= vmax * (1.0 + 1e-9)).collect();
    let t = idx.iter().map(|&i| target.force(map.velocity[i])).collect();
    Ok((idx, t))
}

fn rms_and_max(map: &ClickMap, idx: &[usize], target: &[f64], p: &[f64]) -> (f64, f64) {
    let errors: Vec<f64> = idx.iter().zip(target).map(|(&i, t)| map.force_at(i, p) - t).collect();
    let rms = (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt();
    (rms, errors.iter().fold(0.0, |m, e| m.max(e.abs())))
}

/// Fit clicks of `map` to `target` over |v| <= `vmax` [m/s].
pub fn fit_clicks(map: &ClickMap, target: &DamperCurve, vmax: f64) -> Result<FitOutcome, DamperError> {
    let (idx, t) = fit_points(map, target, vmax)?;
    let n = map.adjusters.len();
    let scale = 1.0 / idx.len() as f64;
    let column_norm: Vec<f64> =
        (0..n).map(|j| idx.iter().map(|&i| map.sensitivity[j][i].powi(2)).sum::<f64>().sqrt()).collect();
    let largest = column_norm.iter().copied().fold(0.0, f64::max);
    for (j, norm) in column_norm.iter().enumerate() {
        // relative 1e-9: below this the adjuster's effect is numerical noise of the map
        if *norm <= largest * 1e-9 {
            return Err(DamperError::DegenerateMap {
                reason: format!(
                    "adjuster `{}` has no effect on the force for |v| <= {vmax} m/s, so any click fits equally; widen the velocity range",
                    map.adjusters[j]
                ),
            });
        }
    }
    let mut p_dense = vec![vec![0.0; n]; n];
    let mut q = vec![0.0; n];
    for (k, &i) in idx.iter().enumerate() {
        let r0 = map.base[i] - t[k];
        for (a, row) in p_dense.iter_mut().enumerate() {
            let s_a = map.sensitivity[a][i];
            q[a] += 2.0 * scale * s_a * r0;
            for (b, entry) in row.iter_mut().enumerate().skip(a) {
                *entry += 2.0 * scale * s_a * map.sensitivity[b][i];
            }
        }
    }
    let (mut rows, mut cols, mut vals) = (Vec::new(), Vec::new(), Vec::new());
    for (a, row) in p_dense.iter().enumerate() {
        for (b, &v) in row.iter().enumerate().skip(a) {
            rows.push(a);
            cols.push(b);
            vals.push(v);
        }
    }
    let p_matrix = CscMatrix::new_from_triplets(n, n, rows, cols, vals);
    let (mut rows, mut cols, mut vals) = (Vec::new(), Vec::new(), Vec::new());
    let mut b = Vec::with_capacity(2 * n);
    for j in 0..n {
        rows.push(j);
        cols.push(j);
        vals.push(1.0);
        rows.push(n + j);
        cols.push(j);
        vals.push(-1.0);
    }
    b.extend(map.max_click.iter().map(|&m| m as f64));
    b.extend(map.min_click.iter().map(|&m| -(m as f64)));
    let a_matrix = CscMatrix::new_from_triplets(2 * n, n, rows, cols, vals);
    let cones = [NonnegativeConeT(2 * n)];
    // Tight gaps: when the optimum sits exactly on a bound (a target made at
    // the end click) the multiplier is zero too and the interior point
    // approaches the bound only as sqrt(gap); 1e-12 puts that near 1e-6 click.
    let settings =
        DefaultSettings { verbose: false, tol_gap_abs: 1e-12, tol_gap_rel: 1e-12, ..DefaultSettings::default() };
    let mut solver = DefaultSolver::new(&p_matrix, &q, &a_matrix, &b, &cones, settings)
        .map_err(|e| DamperError::InvalidFit { reason: format!("Clarabel refused the problem: {e}") })?;
    solver.solve();
    let status = solver.solution.status;
    if status != SolverStatus::Solved {
        return Ok(FitOutcome { status: format!("{status:?}"), fit: None });
    }
    let continuous: Vec<f64> = solver
        .solution
        .x
        .iter()
        .enumerate()
        .map(|(j, x)| x.clamp(map.min_click[j] as f64, map.max_click[j] as f64))
        .collect();
    let rounded = round_clicks(map, &idx, &t, &continuous);
    let rounded_f: Vec<f64> = rounded.iter().map(|&k| k as f64).collect();
    let (rms_c, _) = rms_and_max(map, &idx, &t, &continuous);
    let (rms_r, max_r) = rms_and_max(map, &idx, &t, &rounded_f);
    Ok(FitOutcome {
        status: format!("{status:?}"),
        fit: Some(ClickFit {
            adjusters: (0..n)
                .map(|j| AdjusterClick {
                    name: map.adjusters[j].clone(),
                    continuous: continuous[j],
                    click: rounded[j],
                    min: map.min_click[j],
                    max: map.max_click[j],
                })
                .collect(),
            rms_error_continuous: rms_c,
            rms_error_rounded: rms_r,
            max_error_rounded: max_r,
            velocity: idx.iter().map(|&i| map.velocity[i]).collect(),
            target: t,
            fitted: idx.iter().map(|&i| map.force_at(i, &rounded_f)).collect(),
        }),
    })
}

/// Best whole clicks within one click of floor/ceil of `continuous`.
fn round_clicks(map: &ClickMap, idx: &[usize], target: &[f64], continuous: &[f64]) -> Vec<i64> {
    let candidates: Vec<Vec<i64>> = continuous
        .iter()
        .enumerate()
        .map(|(j, &x)| {
            let lo = (x.floor() as i64 - 1).max(map.min_click[j]);
            let hi = (x.ceil() as i64 + 1).min(map.max_click[j]);
            (lo..=hi).collect()
        })
        .collect();
    best_of(map, idx, target, &candidates)
}

/// The combination of `candidates` (one list per adjuster) with the least error.
fn best_of(map: &ClickMap, idx: &[usize], target: &[f64], candidates: &[Vec<i64>]) -> Vec<i64> {
    let mut choice = vec![0usize; candidates.len()];
    let mut best = (f64::INFINITY, Vec::new());
    loop {
        let p: Vec<f64> = choice.iter().zip(candidates).map(|(&c, list)| list[c] as f64).collect();
        let (rms, _) = rms_and_max(map, idx, target, &p);
        if rms < best.0 {
            best = (rms, p.iter().map(|&x| x as i64).collect());
        }
        let mut j = 0;
        loop {
            if j == choice.len() {
                return best.1;
            }
            choice[j] += 1;
            if choice[j] < candidates[j].len() {
                break;
            }
            choice[j] = 0;
            j += 1;
        }
    }
}

/// Exhaustive search over every whole-click combination (for checking the
/// fit; cost grows as the product of the click ranges): (clicks, RMS error [N]).
pub fn brute_force_clicks(map: &ClickMap, target: &DamperCurve, vmax: f64) -> Result<(Vec<i64>, f64), DamperError> {
    let (idx, t) = fit_points(map, target, vmax)?;
    let candidates: Vec<Vec<i64>> =
        (0..map.adjusters.len()).map(|j| (map.min_click[j]..=map.max_click[j]).collect()).collect();
    let best = best_of(map, &idx, &t, &candidates);
    let p: Vec<f64> = best.iter().map(|&k| k as f64).collect();
    Ok((best.clone(), rms_and_max(map, &idx, &t, &p).0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::damper::curve::TableCurve;
    use crate::damper::dyno::parse_dyno;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn example_map() -> ClickMap {
        let text = std::fs::read_to_string("setups/dyno/example_damper.csv").unwrap();
        ClickMap::from_dyno(&parse_dyno(&text, "example").unwrap()).unwrap()
    }

    fn map_curve(map: &ClickMap, p: &[f64]) -> DamperCurve {
        let (v, f) = map.curve(p);
        DamperCurve::Table(TableCurve::new(v, f).unwrap())
    }

    /// Curves synthesised from the map at known whole clicks are recovered:
    /// continuous optimum within 1e-4 click (interior-point accuracy: about
    /// sqrt(1e-12 gap) = 1e-6 at a bound where the multiplier also vanishes,
    /// with margin for the problem's scaling), rounded
    /// clicks exact, rounded error at rounding level; brute force agrees.
    #[test]
    fn fit_recovers_known_clicks_and_agrees_with_brute_force() {
        let map = example_map();
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for _ in 0..8 {
            let truth: Vec<i64> = (0..4).map(|_| rng.random_range(0..=10)).collect();
            let p: Vec<f64> = truth.iter().map(|&k| k as f64).collect();
            let target = map_curve(&map, &p);
            let out = fit_clicks(&map, &target, 0.3).unwrap();
            assert_eq!(out.status, "Solved");
            let fit = out.fit.unwrap();
            for (a, &k) in fit.adjusters.iter().zip(&truth) {
                assert!((a.continuous - k as f64).abs() < 1e-4, "{} {} vs {k}", a.name, a.continuous);
                assert_eq!(a.click, k);
            }
            assert!(fit.rms_error_rounded < 1e-9); // the same map evaluated at the same clicks
            let (brute, _) = brute_force_clicks(&map, &target, 0.3).unwrap();
            assert_eq!(brute, truth);
        }
    }

    /// Targets between clicks (fractional positions) and outside the range:
    /// the rounded fit is the brute-force optimum, and the continuous error
    /// is a lower bound of it (the QP relaxes the integer problem).
    #[test]
    fn rounded_fit_matches_brute_force_between_clicks() {
        let map = example_map();
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        for _ in 0..10 {
            let p: Vec<f64> = (0..4).map(|_| rng.random_range(-2.0..12.0)).collect();
            let target = map_curve(&map, &p);
            let fit = fit_clicks(&map, &target, 0.3).unwrap().fit.unwrap();
            let (brute, brute_rms) = brute_force_clicks(&map, &target, 0.3).unwrap();
            let clicks: Vec<i64> = fit.adjusters.iter().map(|a| a.click).collect();
            assert_eq!(clicks, brute, "target at {p:?}");
            assert!((fit.rms_error_rounded - brute_rms).abs() < 1e-12);
            // relaxation lower bound, up to the solver's tolerance
            assert!(fit.rms_error_continuous <= brute_rms + 1e-6);
            // a target inside the click box is representable: the QP finds it
            let inside = p.iter().all(|pj| (0.0..=10.0).contains(pj));
            for (a, pj) in fit.adjusters.iter().zip(&p) {
                assert!(a.continuous >= a.min as f64 && a.continuous <= a.max as f64);
                if inside {
                    assert!((a.continuous - pj).abs() < 1e-4);
                }
            }
        }
    }

    #[test]
    fn range_beyond_the_data_and_ineffective_adjusters_are_refused() {
        let map = example_map();
        let target = map_curve(&map, &[5.0; 4]);
        assert!(matches!(fit_clicks(&map, &target, 0.5), Err(DamperError::InvalidFit { .. })));
        // below the 0.05 m/s knee the high-speed adjusters do nothing
        let e = fit_clicks(&map, &target, 0.04).unwrap_err().to_string();
        assert!(e.contains("hs_bump") && e.contains("no effect"), "{e}");
    }
}
