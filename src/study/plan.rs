//! A study as posed: the base setup, the varied parameters and their
//! design, the scenarios, the metrics and the domain. Everything a row
//! depends on is here, and so in the study's hash.

use super::design::{Design, Range, check_points, grid_point, grid_size, latin_hypercube, parse_range, split_vary};
use super::metric::{Domain, Metric, select};
use super::parameter::{Parameter, setup_tree};
use super::scenario::StudyScenario;
use super::{StudyError, hash};
use crate::dynamics::ModelKind;
use crate::dynamics::scenario::{RunGrid, SPECTRAL_POINTS};
use crate::kinematics::Resolved;
use crate::ride::ride_report;
use crate::setup::Setup;

/// A posed study.
#[derive(Debug, Clone)]
pub struct Study {
    /// The setup every point starts from.
    pub base: Setup,
    pub(crate) tree: toml::Value,
    /// `base` through the resolution stage, once: each point is an edit of
    /// it (`Resolved::edited`), which solves the linkage again only when the
    /// point moves what the kinematics depend on.
    pub(crate) start: Resolved,
    /// The varied parameters, in column order.
    pub parameters: Vec<Parameter>,
    /// Their ranges [SI].
    pub ranges: Vec<Range>,
    /// Grid or Latin hypercube.
    pub design: Design,
    /// Latin-hypercube points [SI] (empty for a grid, whose points are computed on demand).
    lhs: Vec<Vec<f64>>,
    /// The scenarios every point is crossed with.
    pub scenarios: Vec<StudyScenario>,
    /// The metrics, in column order.
    pub metrics: Vec<Metric>,
    /// Spectral or time domain.
    pub domain: Domain,
    /// Each scenario's road sampled on the spectral grid once, for `base`'s
    /// mean track (`None` where the road cannot be sampled: its points then
    /// report the road's error).
    pub(crate) grids: Vec<Option<RunGrid>>,
}

impl Study {
    /// Pose a study of `base`: `vary` items `NAME=LO..HI:N` (ranges in the
    /// parameter's units; with a Latin hypercube `:N` may be left out),
    /// `metrics` keys (empty: the defaults; `all`), at least one scenario.
    pub fn new(
        base: Setup,
        vary: &[String],
        design: Design,
        scenarios: Vec<StudyScenario>,
        metrics: &[String],
        domain: Domain,
    ) -> Result<Study, StudyError> {
        let tree = setup_tree(&base)?;
        if vary.is_empty() {
            return Err(StudyError::BadOption {
                name: "--vary".into(),
                value: String::new(),
                reason: "give at least one NAME=LO..HI:N".into(),
            });
        }
        let grid = design == Design::Grid;
        let mut parameters = Vec::new();
        let mut ranges = Vec::new();
        for item in vary {
            let (name, range) = split_vary(item);
            let p = Parameter::new(name, &base, &tree)?;
            if parameters.iter().any(|q: &Parameter| q.name == p.name) {
                return Err(StudyError::BadRange { text: item.clone(), reason: "parameter given twice".into() });
            }
            let range = range.ok_or_else(|| StudyError::BadRange {
                text: item.clone(),
                reason: "give NAME=LO..HI:N (values with units of the parameter)".into(),
            })?;
            ranges.push(parse_range(range, p.dimension, item, grid)?);
            parameters.push(p);
        }
        Self::with_ranges(base, tree, parameters, ranges, design, scenarios, metrics, domain)
    }

    /// Pose a study from parameters and ranges already read.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn with_ranges(
        base: Setup,
        tree: toml::Value,
        parameters: Vec<Parameter>,
        ranges: Vec<Range>,
        design: Design,
        scenarios: Vec<StudyScenario>,
        metrics: &[String],
        domain: Domain,
    ) -> Result<Study, StudyError> {
        if scenarios.is_empty() {
            return Err(StudyError::BadScenario { text: String::new(), reason: "give at least one scenario".into() });
        }
        check_points(&ranges, &design).map_err(|e| StudyError::BadOption {
            name: if design == Design::Grid { "--vary".into() } else { "--lhs".into() },
            value: crate::units::short_number(e.size),
            reason: e.to_string(),
        })?;
        if let Domain::Time { seeds: 0 } = domain {
            return Err(StudyError::BadOption {
                name: "--seeds".into(),
                value: "0".into(),
                reason: "give at least one road seed".into(),
            });
        }
        let start = crate::kinematics::resolve(&base).map_err(|e| StudyError::BadOption {
            name: "setup".into(),
            value: base.car.name.clone(),
            reason: e.to_string(),
        })?;
        let report = ride_report(&start).map_err(|e| StudyError::BadOption {
            name: "setup".into(),
            value: base.car.name.clone(),
            reason: e.to_string(),
        })?;
        let metrics = select(metrics, &report, &base.targets)?;
        let lhs = match design {
            Design::Grid => Vec::new(),
            Design::Lhs { samples, seed } => {
                if samples == 0 {
                    return Err(StudyError::BadOption {
                        name: "--lhs".into(),
                        value: "0".into(),
                        reason: "give at least one sample".into(),
                    });
                }
                latin_hypercube(&ranges, samples, seed)
            }
        };
        let grids =
            scenarios.iter().map(|s| RunGrid::new(&base, ModelKind::Full, &s.run, SPECTRAL_POINTS).ok()).collect();
        Ok(Study { base, tree, start, parameters, ranges, design, lhs, scenarios, metrics, domain, grids })
    }

    /// Number of points of the design.
    pub fn points(&self) -> usize {
        match self.design {
            Design::Grid => grid_size(&self.ranges),
            Design::Lhs { samples, .. } => samples,
        }
    }

    /// Parameter values of point `index` [SI].
    pub fn point(&self, index: usize) -> Vec<f64> {
        match self.design {
            Design::Grid => grid_point(&self.ranges, index),
            Design::Lhs { .. } => self.lhs[index].clone(),
        }
    }

    /// True when some metric needs a ride-dynamics run.
    pub fn has_dynamic_metrics(&self) -> bool {
        self.metrics.iter().any(Metric::is_dynamic)
    }

    /// Metric column names: each metric's key, and in the time domain
    /// each dynamic metric's `KEY_se` after it.
    pub fn metric_columns(&self) -> Vec<String> {
        let mut out = Vec::new();
        for m in &self.metrics {
            out.push(m.key.clone());
            if m.is_dynamic() && matches!(self.domain, Domain::Time { .. }) {
                out.push(format!("{}_se", m.key));
            }
        }
        out
    }

    /// Every output column: `point`, the parameters, `scenario`, the metric
    /// columns, `status`, `reason`.
    pub fn columns(&self) -> Vec<String> {
        let mut out = vec!["point".to_string()];
        out.extend(self.parameters.iter().map(|p| p.name.clone()));
        out.push("scenario".into());
        out.extend(self.metric_columns());
        out.push("status".into());
        out.push("reason".into());
        out
    }

    /// Everything a row depends on, as text: the program version, the
    /// setup (serialized), the parameters and design, the scenarios, the
    /// metrics and the domain.
    pub fn canonical(&self) -> String {
        let mut text = format!("setupbench {}\n", env!("CARGO_PKG_VERSION"));
        text.push_str(&serde_json::to_string(&self.base).unwrap_or_default());
        for (p, r) in self.parameters.iter().zip(&self.ranges) {
            text.push_str(&format!("\nparameter {} {:?} {:e} {:e} {}", p.name, p.dimension, r.lo, r.hi, r.levels));
        }
        text.push_str(&format!("\ndesign {:?}", self.design));
        for s in &self.scenarios {
            let r = &s.run;
            text.push_str(&format!(
                "\nscenario {} {:e} {:e} {:e} {:e} {:e} {:e} {:e} {}",
                s.name, r.psd.gd_n0, r.psd.w, r.band.n_min, r.band.n_max, r.speed, r.length, r.dx, r.seed
            ));
        }
        let keys: Vec<&str> = self.metrics.iter().map(|m| m.key.as_str()).collect();
        text.push_str(&format!("\nmetrics {}\ndomain {:?}\n", keys.join(","), self.domain));
        text
    }

    /// The study's hash: 16 hex digits of FNV-1a 64 over [`Study::canonical`].
    pub fn hash(&self) -> String {
        hash::fnv1a_hex(self.canonical().as_bytes())
    }
}
