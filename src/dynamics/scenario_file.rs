//! Scenario files: named roads at speeds with weights, e.g. the thesis's
//! chapter 3 runs (`setups/scenarios/thesis_chapter3.toml`). Used by
//! `simulate --scenario` and by the optimiser. Each `[[road]]` is a
//! [`RoadEntry`] (`setup::scenario`: keys and checks), the vocabulary a
//! setup's own `[scenario]` uses too ([`own_scenario`]).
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
use crate::road::{FrequencyBand, RoadClass, RoadPsd};
use crate::setup::Setup;
use crate::setup::scenario::{RoadEntry, RoadEntryError};
use crate::setup::source::SourceMap;
use crate::units::{Length, Velocity};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ScenarioFile {
    speed: Option<Velocity>,
    length: Option<Length>,
    road: Vec<RoadEntry>,
}

/// One named, weighted run of a scenario (the optimiser's `Scenario`).
#[derive(Debug, Clone, PartialEq)]
pub struct NamedRun {
    /// Scenario name (`class C 60 km/h`, a file's road name).
    pub name: String,
    /// Weight of this run in a combined objective [-] (normalised by the sum of weights).
    pub weight: f64,
    /// The road, band and speed (length, dx and seed serve the time domain).
    pub run: RoadRun,
}

/// Why a scenario file could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}:{line}: {reason}")]
pub struct ScenarioError {
    /// File name as given.
    pub file: String,
    /// 1-based line of the offending entry.
    pub line: usize,
    /// What is wrong and what is allowed.
    pub reason: String,
}

/// Road length of a run when none is given (the time-domain check's) [m].
pub const DEFAULT_LENGTH: f64 = 500.0;

/// A road `psd` at `speed` [m/s] with `weight` [-], as the `index`-th run of
/// a scenario (its seed is `1 + index`; road length [`DEFAULT_LENGTH`], 5 cm
/// samples). `label` names it; `None`: `class C 60 km/h` (from `class`) or
/// `Gd 3.200e-5 m^3 w 2 60 km/h`.
pub fn road_run(
    psd: RoadPsd,
    class: Option<RoadClass>,
    speed: f64,
    weight: f64,
    label: Option<String>,
    index: usize,
) -> NamedRun {
    let name = label.unwrap_or_else(|| {
        let road =
            class.map_or_else(|| format!("Gd {:.3e} m^3 w {}", psd.gd_n0, psd.w), |c| format!("class {}", c.letter()));
        format!("{road} {:.0} km/h", speed * 3.6)
    });
    let run =
        RoadRun { psd, band: FrequencyBand::ISO, speed, length: DEFAULT_LENGTH, dx: 0.05, seed: 1 + index as u64 };
    NamedRun { name, weight, run }
}

/// The run of one road entry: its PSD, its speed (else `default_speed`
/// [m/s]), its weight, `length` [m]; the `index`-th run (seed `1 + index`).
pub fn entry_run(
    entry: &RoadEntry,
    default_speed: Option<f64>,
    length: f64,
    index: usize,
) -> Result<NamedRun, RoadEntryError> {
    let (psd, speed, weight) = (entry.psd()?, entry.speed_or(default_speed)?, entry.weight()?);
    let run = RoadRun { psd, band: FrequencyBand::ISO, speed, length, dx: 0.05, seed: 1 + index as u64 };
    Ok(NamedRun { name: entry.name.clone(), weight, run })
}

/// Class C (geometric mean, w = 2) at 60 km/h: the road of a setup that
/// names none.
pub fn default_run() -> NamedRun {
    road_run(RoadPsd::iso_class(RoadClass::C), Some(RoadClass::C), 60.0 / 3.6, 1.0, None, 0)
}

/// The car's own road: the setup's `[scenario]` (weight 1 unless given),
/// else [`default_run`] (class C at 60 km/h). The optimiser's default road;
/// the one function others (sheets, the TUI) read it through. The loader
/// validates `[scenario]` with the same checks, so a loaded setup's road
/// always converts.
pub fn own_scenario(setup: &Setup) -> Result<NamedRun, RoadEntryError> {
    match &setup.scenario {
        Some(entry) => entry_run(entry, None, DEFAULT_LENGTH, 0),
        None => Ok(default_run()),
    }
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
    let length = parsed.length.map_or(DEFAULT_LENGTH, |l| l.si());
    parsed
        .road
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let line = map.line_of_path(&format!("road[{i}].name")).unwrap_or(1);
            entry_run(r, default_speed, length, i).map_err(|e| fail(line, format!("road {:?}: {e}", r.name)))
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
        let err = parse_scenario("[[road]]\nname = \"x\"\nclass = \"B\"\n", "s.toml").unwrap_err();
        assert!(err.reason.contains("speed = (missing)"), "{err}");
        let err = parse_scenario("[[road]]\nname = \"x\"\nclass = \"B\"\nspeed = \"60 kg\"\n", "s.toml").unwrap_err();
        assert_eq!(err.line, 4, "{err}");
    }
}
