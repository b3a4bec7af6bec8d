//! Sensitivities at the setup: the elasticity of each metric to each
//! parameter, e = (dm/m) / (dp/p), by central differences with a relative
//! step h: e = (m(p (1 + h)) - m(p (1 - h))) / (2 h m(p)). Its truncation
//! error is O(h^2) (the third derivative's term); the default h = 1e-3
//! keeps it near 1e-6 relative for the smooth ride quantities while the
//! round-off, about 1e-16 / h, stays far below. Within each metric (and
//! scenario) the parameters are ranked by |e|, largest first.
//!
//! Static metrics do not depend on the scenario and are listed once, with
//! scenario `-`. The 2 P + 1 evaluations run in parallel.

use rayon::prelude::*;

use super::StudyError;
use super::design::{Design, Range};
use super::evaluate::{Row, Status, evaluate_values};
use super::metric::Domain;
use super::parameter::{Parameter, setup_tree};
use super::plan::Study;
use super::run::pool;
use super::scenario::StudyScenario;
use crate::optimise::posing::layout_variables;
use crate::setup::Setup;

/// Default relative step of the central differences [-].
pub const DEFAULT_STEP: f64 = 1e-3;

/// One metric's elasticity to one parameter.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Elasticity {
    /// Metric key.
    pub metric: String,
    /// Scenario name (`-` for a static metric).
    pub scenario: String,
    /// Rank of the parameter for this metric (1: largest |elasticity|).
    pub rank: usize,
    /// Parameter name.
    pub parameter: String,
    /// Parameter value at the setup [SI].
    pub parameter_value: f64,
    /// Metric value at the setup [SI].
    pub metric_value: Option<f64>,
    /// Elasticity [-] (percent change of the metric per percent change of
    /// the parameter); `None` when a neighbour is infeasible or the metric is zero.
    pub elasticity: Option<f64>,
    /// Relative step of the central difference [-].
    pub step: f64,
}

/// A sensitivity table.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Sensitivities {
    /// Hash of the study posed at the setup (with the step).
    pub study: String,
    /// Relative step [-].
    pub step: f64,
    /// Rows, ranked within each metric and scenario.
    pub rows: Vec<Elasticity>,
}

/// The parameters of a sensitivity study: `names` (empty: every design
/// variable the layout offers) at their setup values, as a posed study.
pub fn sensitivity_study(
    base: Setup,
    names: &[String],
    scenarios: Vec<StudyScenario>,
    metrics: &[String],
    domain: Domain,
) -> Result<Study, StudyError> {
    let tree = setup_tree(&base)?;
    let names: Vec<String> = if names.is_empty() { layout_variables(&base) } else { names.to_vec() };
    let mut parameters = Vec::new();
    let mut ranges = Vec::new();
    for name in &names {
        let p = Parameter::new(name, &base, &tree)?;
        let x = p.get(&base, &tree).unwrap_or(f64::NAN);
        if !(x.is_finite() && x != 0.0) {
            return Err(StudyError::BadOption {
                name: name.clone(),
                value: format!("{x}"),
                reason: "an elasticity needs a finite, non-zero value at the setup".into(),
            });
        }
        ranges.push(Range { lo: x, hi: x, levels: 1 });
        parameters.push(p);
    }
    Study::with_ranges(base, tree, parameters, ranges, Design::Grid, scenarios, metrics, domain)
}

/// Elasticities of `study`'s metrics to its parameters at their setup
/// values, relative step `step`, on `threads` threads (0: every core).
pub fn sensitivities(study: &Study, step: f64, threads: usize) -> Result<Sensitivities, StudyError> {
    if !(step.is_finite() && step > 0.0 && step < 0.5) {
        return Err(StudyError::BadOption {
            name: "--step".into(),
            value: format!("{step}"),
            reason: "a relative step between 0 and 0.5 (for example 1e-3)".into(),
        });
    }
    let base = study.point(0);
    let p = base.len();
    let mut points = vec![base.clone()];
    for k in 0..p {
        for sign in [1.0, -1.0] {
            let mut x = base.clone();
            x[k] *= 1.0 + sign * step;
            points.push(x);
        }
    }
    let scenarios: Vec<usize> = (0..study.scenarios.len()).collect();
    let evaluated: Vec<Vec<Row>> = pool(threads)?.install(|| {
        points.into_par_iter().enumerate().map(|(i, x)| evaluate_values(study, i, x, &scenarios)).collect()
    });
    let columns = study.metric_columns();
    let mut rows = Vec::new();
    for (mi, metric) in study.metrics.iter().enumerate() {
        let column = columns.iter().position(|c| *c == metric.key).unwrap_or(mi);
        let scenario_list: Vec<usize> = if metric.is_dynamic() { scenarios.clone() } else { vec![0] };
        for s in scenario_list {
            let value = |i: usize| -> Option<f64> {
                let row = &evaluated[i][s];
                if row.status == Status::Ok { row.metrics[column] } else { None }
            };
            let m0 = value(0);
            let mut group: Vec<Elasticity> = study
                .parameters
                .iter()
                .enumerate()
                .map(|(k, par)| {
                    let e = match (m0, value(1 + 2 * k), value(2 + 2 * k)) {
                        (Some(m0), Some(up), Some(down)) if m0 != 0.0 => Some((up - down) / (2.0 * step * m0)),
                        _ => None,
                    };
                    Elasticity {
                        metric: metric.key.clone(),
                        scenario: if metric.is_dynamic() { study.scenarios[s].name.clone() } else { "-".into() },
                        rank: 0,
                        parameter: par.name.clone(),
                        parameter_value: base[k],
                        metric_value: m0,
                        elasticity: e,
                        step,
                    }
                })
                .collect();
            let magnitude = |e: &Elasticity| e.elasticity.map_or(-1.0, f64::abs);
            group.sort_by(|a, b| magnitude(b).total_cmp(&magnitude(a)));
            for (r, e) in group.iter_mut().enumerate() {
                e.rank = r + 1;
            }
            rows.extend(group);
        }
    }
    let hash = super::hash::fnv1a_hex(format!("{}\nsensitivity step {step:e}", study.canonical()).as_bytes());
    Ok(Sensitivities { study: hash, step, rows })
}
