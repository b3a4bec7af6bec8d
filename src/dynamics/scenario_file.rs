//! Scenario files: named roads at speeds with weights, e.g. the thesis's
//! chapter 3 runs (`setups/scenarios/thesis_chapter3.toml`). Used by
//! `simulate --scenario` and by the optimiser.
//!
//! ```toml
//! speed = "60 km/h"          # default for every road
//! [[road]]
//! name = "Table 3.2 A"
//! gd_omega0 = 5.3e-6         # or gd_n0 = 32e-6, or class = "B"
//! w = 2.4
//! weight = 1.0
//! ```

use serde::Deserialize;

use super::scenario::RoadRun;
use crate::road::{ClassLevel, FrequencyBand, RoadClass, RoadPsd};
use crate::setup::source::SourceMap;
use crate::units::{Length, Velocity};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ScenarioFile {
    speed: Option<Velocity>,
    length: Option<Length>,
    road: Vec<RoadEntry>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RoadEntry {
    name: String,
    class: Option<String>,
    gd_n0: Option<f64>,
    gd_omega0: Option<f64>,
    w: Option<f64>,
    speed: Option<Velocity>,
    weight: Option<f64>,
}

/// One named, weighted run of a scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct NamedRun {
    pub name: String,
    /// Weight of this run in a combined objective [-].
    pub weight: f64,
    pub run: RoadRun,
}

/// Why a scenario file could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}:{line}: {reason}")]
pub struct ScenarioError {
    pub file: String,
    pub line: usize,
    pub reason: String,
}

/// Parse a scenario file's `text`; `file` names it in errors.
pub fn parse_scenario(text: &str, file: &str) -> Result<Vec<NamedRun>, ScenarioError> {
    let map = SourceMap::new(text);
    let fail = |line: usize, reason: String| ScenarioError { file: file.to_string(), line, reason };
    let parsed: ScenarioFile = toml::from_str(text).map_err(|e| {
        let line = e.span().map_or(1, |s| map.line_of(s.start));
        fail(line, e.message().lines().next().unwrap_or("").to_string())
    })?;
    if parsed.road.is_empty() {
        return Err(fail(1, "a scenario needs at least one [[road]]".into()));
    }
    let default_speed = parsed.speed.map(|v| v.si());
    let length = parsed.length.map_or(500.0, |l| l.si());
    parsed
        .road
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let line = map.line_of_path(&format!("road[{i}].name")).unwrap_or(1);
            let w = r.w.unwrap_or(2.0);
            let psd = match (&r.class, r.gd_n0, r.gd_omega0) {
                (Some(c), None, None) => {
                    let class = c.chars().next().filter(|_| c.len() == 1).and_then(RoadClass::from_letter);
                    let class =
                        class.ok_or_else(|| fail(line, format!("road {:?}: class {c:?} is not A..H", r.name)))?;
                    RoadPsd::from_class(class, ClassLevel::GeometricMean, w)
                }
                (None, Some(g), None) => RoadPsd::new(g, w),
                (None, None, Some(g)) => RoadPsd::from_omega_form(g, w),
                _ => return Err(fail(line, format!("road {:?}: give exactly one of class, gd_n0, gd_omega0", r.name))),
            }
            .map_err(|e| fail(line, format!("road {:?}: {e}", r.name)))?;
            let speed = r.speed.map(|v| v.si()).or(default_speed).filter(|v| *v > 0.0);
            let speed = speed
                .ok_or_else(|| fail(line, format!("road {:?}: needs a positive speed (here or at the top)", r.name)))?;
            let weight = r.weight.unwrap_or(1.0);
            if !(weight >= 0.0 && weight.is_finite()) {
                return Err(fail(line, format!("road {:?}: weight {weight} must be non-negative", r.name)));
            }
            Ok(NamedRun {
                name: r.name.clone(),
                weight,
                run: RoadRun { psd, band: FrequencyBand::ISO, speed, length, dx: 0.05, seed: 1 + i as u64 },
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_shipped_thesis_scenario() {
        let text = include_str!("../../setups/scenarios/thesis_chapter3.toml");
        let runs = parse_scenario(text, "thesis_chapter3.toml").unwrap();
        assert_eq!(runs.len(), 3);
        assert!((runs[0].run.speed - 60.0 / 3.6).abs() < 1e-12);
        // Table 3.2 "A": Gd(Omega0) = 5.3e-6 m^3 at w = 2.4.
        assert!((runs[0].run.psd.gd_omega0() - 5.3e-6).abs() < 1e-15);
        assert_eq!(runs[0].run.psd.w, 2.4);
    }

    #[test]
    fn bad_entries_name_their_line() {
        let err = parse_scenario("speed = \"60 km/h\"\n[[road]]\nname = \"x\"\nclass = \"Z\"\n", "s.toml").unwrap_err();
        assert_eq!(err.line, 3);
        assert!(err.reason.contains("not A..H"));
        let err = parse_scenario("[[road]]\nname = \"x\"\nclass = \"B\"\nspeed = \"60 kg\"\n", "s.toml").unwrap_err();
        assert_eq!(err.line, 4, "{err}");
    }
}
