//! A road at a speed, in the vocabulary of the scenario files
//! (`dynamics::scenario_file`, `setups/scenarios/*.toml`): one `[[road]]`
//! entry of such a file, and a setup's own road (`[scenario]`, the
//! optimiser's default road; `dynamics::scenario_file::own_scenario`).
//!
//! The road is an ISO 8608 displacement PSD Gd(n) = Gd(n0) (n / n0)^-w,
//! n0 = 0.1 cycles/m (ISO 8608:2016, eq. 1), given by exactly one of
//!
//! - `class = "A".."H"`: the class's geometric-mean Gd(n0) (ISO 8608 table 1);
//! - `gd_n0` [m^3]: Gd at n0 = 0.1 cycles/m;
//! - `gd_omega0` [m^3]: Gd at Omega0 = 1 rad/m (the thesis's Table 3.2 form),
//!
//! with waviness `w` [-] (2 when absent) and a `speed` [m/s, or a unit such
//! as `"60 km/h"`]. `weight` [-] weighs the road in a multi-road objective
//! (1 when absent). The checks live here, once, for both the file reader and
//! the setup's validation; `road` depends on nothing but itself, so the setup
//! can use its classes and PSDs (see `docs/architecture.md`).
//!
//! ```toml
//! [scenario]
//! name = "B-road, ISO class C"
//! class = "C"
//! speed = "60 km/h"
//! ```

use serde::{Deserialize, Serialize};

use crate::road::{ClassLevel, RoadClass, RoadError, RoadPsd};
use crate::units::Velocity;

/// One named road at a speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoadEntry {
    /// Name of the run in reports (JSON `scenarios[].name`).
    pub name: String,
    /// ISO 8608 class letter, A..H (geometric mean of the class).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub class: Option<String>,
    /// Gd(n0) at n0 = 0.1 cycles/m [m^3].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gd_n0: Option<f64>,
    /// Gd(Omega0) at Omega0 = 1 rad/m [m^3].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gd_omega0: Option<f64>,
    /// Waviness [-]; 2 (ISO 8608) when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub w: Option<f64>,
    /// Forward speed [m/s]; a scenario file may give it once at its top.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<Velocity>,
    /// Weight in a combined objective [-]; 1 when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weight: Option<f64>,
}

/// What is wrong with a road entry: the key, its value as read and what
/// is allowed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{key} = {value}: {reason}")]
pub struct RoadEntryError {
    /// The entry's key (`class`, `gd_n0`, `speed`, ...).
    pub key: &'static str,
    /// Its value as read (`(missing)` when absent).
    pub value: String,
    /// What is allowed.
    pub reason: String,
}

impl RoadEntry {
    /// The road's PSD: from exactly one of `class`, `gd_n0`, `gd_omega0`,
    /// with `w` (2 when absent).
    pub fn psd(&self) -> Result<RoadPsd, RoadEntryError> {
        let w = self.w.unwrap_or(2.0);
        let fail = |key, value: String, reason: String| RoadEntryError { key, value, reason };
        let result = match (&self.class, self.gd_n0, self.gd_omega0) {
            (Some(c), None, None) => {
                let class = c.chars().next().filter(|_| c.len() == 1).and_then(RoadClass::from_letter);
                let class = class
                    .ok_or_else(|| fail("class", format!("{c:?}"), "is not A..H (the ISO 8608 classes)".to_string()))?;
                RoadPsd::from_class(class, ClassLevel::GeometricMean, w)
            }
            (None, Some(g), None) => RoadPsd::new(g, w),
            (None, None, Some(g)) => RoadPsd::from_omega_form(g, w),
            (None, None, None) => {
                return Err(fail("class", "(missing)".into(), "give one of class, gd_n0, gd_omega0".into()));
            }
            _ => {
                return Err(fail(
                    "class",
                    "(with gd_n0 or gd_omega0)".into(),
                    "give exactly one of class, gd_n0, gd_omega0".into(),
                ));
            }
        };
        // RoadPsd names the parameter it refused (gd_n0, gd_omega0 or w).
        result.map_err(|e| match e {
            RoadError::InvalidParameter { name, value, allowed } => fail(name, value.to_string(), allowed),
            other => fail("class", String::new(), other.to_string()),
        })
    }

    /// The road's speed [m/s]: its own, else `default` (a scenario file's
    /// top-level speed); it must be positive.
    pub fn speed_or(&self, default: Option<f64>) -> Result<f64, RoadEntryError> {
        let speed = self.speed.map(|v| v.si()).or(default);
        speed.filter(|v| crate::road::check_speed(*v).is_ok()).ok_or_else(|| RoadEntryError {
            key: "speed",
            value: speed.map_or_else(|| "(missing)".to_string(), |v| format!("{} m/s", crate::units::short_number(v))),
            reason: "needs a speed above 0 and at most 540 km/h (e.g. \"60 km/h\")".into(),
        })
    }

    /// The road's weight [-]: 1 when absent; finite and non-negative.
    pub fn weight(&self) -> Result<f64, RoadEntryError> {
        let weight = self.weight.unwrap_or(1.0);
        if weight >= 0.0 && weight.is_finite() {
            Ok(weight)
        } else {
            Err(RoadEntryError { key: "weight", value: weight.to_string(), reason: "must be non-negative".into() })
        }
    }

    /// Every check of the entry (PSD, speed with `default`, weight).
    pub fn check(&self, default_speed: Option<f64>) -> Vec<RoadEntryError> {
        [self.psd().err(), self.speed_or(default_speed).err(), self.weight().err()].into_iter().flatten().collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entry(text: &str) -> RoadEntry {
        toml::from_str(&format!("name = \"r\"\n{text}")).unwrap()
    }

    /// ISO 8608 table 1: class B geometric mean Gd(n0) = 64e-6 m^3, class C
    /// 256e-6 m^3 (each class four times the one before).
    #[test]
    fn a_class_is_its_geometric_mean_and_w_defaults_to_two() {
        let psd = entry("class = \"B\"").psd().unwrap();
        assert!((psd.gd_n0 - 64e-6).abs() < 1e-15 && psd.w == 2.0);
        let psd = entry("class = \"C\"\nw = 2.5").psd().unwrap();
        assert!((psd.gd_n0 - 256e-6).abs() < 1e-15 && psd.w == 2.5);
    }

    #[test]
    fn each_bad_key_is_named_with_its_value() {
        let e = entry("class = \"Z\"").psd().unwrap_err();
        assert_eq!((e.key, e.value.as_str()), ("class", "\"Z\""));
        let e = entry("gd_n0 = -1.0").psd().unwrap_err();
        assert_eq!((e.key, e.value.as_str()), ("gd_n0", "-1"));
        let e = entry("class = \"B\"\ngd_n0 = 1e-6").psd().unwrap_err();
        assert!(e.reason.contains("exactly one"), "{e}");
        let e = entry("class = \"B\"\nw = 0.0").psd().unwrap_err();
        assert_eq!(e.key, "w");
        let e = entry("class = \"B\"").speed_or(None).unwrap_err();
        assert_eq!((e.key, e.value.as_str()), ("speed", "(missing)"));
        assert!((entry("class = \"B\"").speed_or(Some(10.0)).unwrap() - 10.0).abs() < 1e-15);
        assert_eq!(entry("class = \"B\"\nweight = -1.0").weight().unwrap_err().key, "weight");
    }
}
