//! The roads and speeds a study crosses its points with: ISO 8608 classes
//! at speeds given inline (`C@60km/h`, `C@40km/h,80km/h`) or every road of
//! a scenario file (`setups/scenarios/*.toml`, as `simulate --scenario`
//! reads them).

use super::StudyError;
use crate::dynamics::scenario::RoadRun;
use crate::dynamics::scenario_file::parse_scenario;
use crate::road::{FrequencyBand, RoadClass, RoadPsd};
use crate::units::{self, Dimension};

/// One road at one speed, as a study row names it.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyScenario {
    /// Name in the `scenario` column (`class C 60 km/h`, or the file's road name).
    pub name: String,
    /// Road, band and speed; length, spacing and seed serve the time domain.
    pub run: RoadRun,
}

/// Road length and sample spacing of inline scenarios in the time domain
/// [m]: `simulate`'s defaults, so a study row and `simulate` agree.
const LENGTH: f64 = 500.0;
const DX: f64 = 0.05;

/// `CLASS@SPEED[,SPEED...]`: an ISO class at its geometric mean (w = 2) at
/// each speed (bare numbers m/s); the time domain's first seed is 1, as
/// `simulate`'s default.
pub fn parse_inline(spec: &str) -> Result<Vec<StudyScenario>, StudyError> {
    let bad = |reason: String| StudyError::BadScenario { text: spec.to_string(), reason };
    let (class, speeds) = spec
        .split_once('@')
        .ok_or_else(|| bad("give CLASS@SPEED[,SPEED...] (for example C@60km/h) or a scenario file (.toml)".into()))?;
    let letter = class.trim().chars().next().filter(|_| class.trim().len() == 1);
    let class = letter
        .and_then(|c| RoadClass::from_letter(c.to_ascii_uppercase()))
        .ok_or_else(|| bad(format!("road class `{class}`: give one letter A to H")))?;
    let psd = RoadPsd::iso_class(class);
    speeds
        .split(',')
        .map(|s| {
            let v = units::parse(s, Dimension::Velocity).map_err(|e| bad(format!("speed `{s}`: {e}")))?;
            if v.is_nan() || v <= 0.0 {
                return Err(bad(format!("speed `{s}` must be positive")));
            }
            let run = RoadRun { psd, band: FrequencyBand::ISO, speed: v, length: LENGTH, dx: DX, seed: 1 };
            Ok(StudyScenario { name: format!("class {} {:.0} km/h", class.letter(), v * 3.6), run })
        })
        .collect()
}

/// Every road of a scenario file's `text` (`file` names it in errors).
pub fn from_file(text: &str, file: &str) -> Result<Vec<StudyScenario>, StudyError> {
    let runs = parse_scenario(text, file)
        .map_err(|e| StudyError::BadScenario { text: file.to_string(), reason: e.to_string() })?;
    Ok(runs.into_iter().map(|r| StudyScenario { name: r.name, run: r.run }).collect())
}

/// The scenario when none is given: class B at 60 km/h, the defaults of
/// `response` and `simulate`.
pub fn default_scenarios() -> Vec<StudyScenario> {
    parse_inline("B@60km/h").unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inline_scenarios_cross_a_class_with_speeds() {
        let s = parse_inline("c@40km/h,80 km/h").unwrap();
        assert_eq!(s.len(), 2);
        assert_eq!(s[0].name, "class C 40 km/h");
        assert!((s[1].run.speed - 80.0 / 3.6).abs() < 1e-12);
        // ISO 8608 class C geometric mean: Gd(n0) = 256e-6 m^3.
        assert!((s[0].run.psd.gd_n0 - 256e-6).abs() < 1e-12);
        assert!(parse_inline("Z@60km/h").is_err());
        assert!(parse_inline("C@60mm").unwrap_err().to_string().contains("velocity"));
        assert_eq!(default_scenarios()[0].name, "class B 60 km/h");
    }
}
