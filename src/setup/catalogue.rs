//! What a team can fit: an axle's spring catalogue and a damper adjuster's
//! click map. Both are data about the parts, used by no ride computation;
//! the optimiser rounds to them (`optimise::posing::default_step`), a
//! click setting can be read back from a coefficient ([`ClickMapSpec::nearest_click`]),
//! and a click map makes the damper's clicks a pad adjuster (`docs/statics.md`).
//!
//! ```toml
//! [front.spring_catalogue]            # the rates on the shelf...
//! rates = ["50 N/mm", "55 N/mm", "60 N/mm", "65 N/mm"]
//! # ...or every multiple of a step:    step = "25 lbf/in"
//!
//! [front.dampers.heave.click_map]     # the linear coefficient at each click...
//! adjuster = "ls"
//! coefficients = ["300 N s/m", "330 N s/m", "365 N s/m"]
//! # ...or click 0 and a ratio per click up to the last click:
//! # click_0 = "300 N s/m", ratio = 0.08, last_click = 12
//! ```
//!
//! A click map's coefficient is the damper's linear coefficient (the mean
//! low-speed bump/rebound slope, the one the linear models use: see
//! `dynamics::model`) at each click of one adjuster, the others held; a
//! ratio map is c_k = c_0 (1 + r)^k, k = 0..=last_click (clicks change the
//! force by a ratio: `damper::click_map` fits the same from dyno runs).

use serde::{Deserialize, Serialize};

use crate::units::{Damping, Ratio, Stiffness};

/// Most clicks a ratio click map may have (a generous adjuster) [-].
pub const MAX_CLICKS: i64 = 100;

/// The spring rates a team can fit to an axle (each of its springs: corner
/// springs, or the decoupled heave and roll springs): a list of `rates`, or
/// every multiple of a `step`. Exactly one must be given.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpringCatalogue {
    /// The rates available, strictly increasing [N/m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rates: Option<Vec<Stiffness>>,
    /// Every multiple of this rate is available [N/m] (e.g. `"25 lbf/in"`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step: Option<Stiffness>,
}

/// One adjuster's click map: the damper's linear coefficient at each click,
/// as a list (`coefficients`, click 0 first), or as the coefficient at click
/// 0 with a ratio per click up to `last_click`. Exactly one form.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClickMapSpec {
    /// The adjuster the clicks count, as named in the damper's `clicks`
    /// (where `clicks` gives its position, the click must lie in the map).
    pub adjuster: String,
    /// Linear coefficient at click 0, 1, 2, ... [N s/m]: positive and
    /// strictly monotonic (clicks may count from open or from closed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coefficients: Option<Vec<Damping>>,
    /// Linear coefficient at click 0 [N s/m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub click_0: Option<Damping>,
    /// Change of the coefficient per click, c_(k+1) / c_k - 1 [-] (negative
    /// when the clicks count from closed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ratio: Option<Ratio>,
    /// The last click of the adjuster (clicks 0..=last_click) [-].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub last_click: Option<i64>,
}

impl ClickMapSpec {
    /// The coefficient at every click, click 0 first [N s/m]; empty when
    /// the map is ill-formed (validation says why).
    pub fn coefficients(&self) -> Vec<f64> {
        match (&self.coefficients, self.click_0, self.ratio, self.last_click) {
            (Some(list), None, None, None) => list.iter().map(|c| c.si()).collect(),
            (None, Some(c0), Some(r), Some(last)) if (0..=MAX_CLICKS).contains(&last) => {
                (0..=last).map(|k| c0.si() * (1.0 + r.si()).powi(k as i32)).collect()
            }
            _ => Vec::new(),
        }
    }

    /// The click whose coefficient is nearest `coefficient` [N s/m] (nearest
    /// in ratio, as clicks are), or `None` for an empty map.
    pub fn nearest_click(&self, coefficient: f64) -> Option<i64> {
        let c = self.coefficients();
        let distance = |x: f64| (x / coefficient).ln().abs();
        (0..c.len()).min_by(|&a, &b| distance(c[a]).total_cmp(&distance(c[b]))).map(|k| k as i64)
    }

    /// Why the map is ill-formed: (key, value, what is allowed), each found.
    pub fn problems(&self) -> Vec<(String, String, String)> {
        let mut out = Vec::new();
        if self.adjuster.trim().is_empty() {
            out.push((
                "adjuster".into(),
                format!("{:?}", self.adjuster),
                "must name the adjuster (e.g. \"ls\")".into(),
            ));
        }
        let ratio_form = [self.click_0.is_some(), self.ratio.is_some(), self.last_click.is_some()];
        match (&self.coefficients, ratio_form) {
            (Some(list), [false, false, false]) => {
                if list.len() < 2 {
                    out.push((
                        "coefficients".into(),
                        format!("{} entries", list.len()),
                        "needs at least two clicks".into(),
                    ));
                }
                for (k, c) in list.iter().enumerate() {
                    if !(c.si().is_finite() && c.si() > 0.0) {
                        out.push((format!("coefficients[{k}]"), c.to_string(), format!("click {k} must be positive")));
                    }
                }
                let s: Vec<f64> = list.iter().map(|c| c.si()).collect();
                let up = s.windows(2).all(|w| w[1] > w[0]);
                let down = s.windows(2).all(|w| w[1] < w[0]);
                if s.len() >= 2 && !up && !down {
                    let k = (1..s.len()).find(|&k| (s[k] - s[k - 1]) * (s[1] - s[0]) <= 0.0).unwrap_or(1);
                    out.push((
                        format!("coefficients[{k}]"),
                        list[k].to_string(),
                        format!(
                            "click {k} breaks the order: the coefficients must strictly increase or strictly \
                             decrease with the clicks"
                        ),
                    ));
                }
            }
            (None, [true, true, true]) => {
                if let Some(c0) = self.click_0.filter(|c| !(c.si().is_finite() && c.si() > 0.0)) {
                    out.push(("click_0".into(), c0.to_string(), "must be positive".into()));
                }
                if let Some(r) = self.ratio.filter(|r| !(r.si().is_finite() && r.si() > -1.0 && r.si() != 0.0)) {
                    out.push((
                        "ratio".into(),
                        r.to_string(),
                        "must lie above -1 and not be 0 (e.g. 0.08: 8 % per click)".into(),
                    ));
                }
                if let Some(last) = self.last_click.filter(|l| !(1..=MAX_CLICKS).contains(l)) {
                    out.push(("last_click".into(), last.to_string(), format!("must lie between 1 and {MAX_CLICKS}")));
                }
            }
            (None, [false, false, false]) => out.push((
                "coefficients".into(),
                "(missing)".into(),
                "give coefficients, or click_0, ratio and last_click".into(),
            )),
            (Some(_), _) => out.push((
                "coefficients".into(),
                String::new(),
                "give coefficients, or click_0, ratio and last_click, not both".into(),
            )),
            (None, given) => {
                for (key, present) in ["click_0", "ratio", "last_click"].into_iter().zip(given) {
                    if !present {
                        out.push((key.into(), "(missing)".into(), "required with the other ratio-map keys".into()));
                    }
                }
            }
        }
        out
    }
}

impl SpringCatalogue {
    /// Why the catalogue is ill-formed: (key, value, what is allowed), each found.
    pub fn problems(&self) -> Vec<(String, String, String)> {
        let mut out = Vec::new();
        match (&self.rates, self.step) {
            (Some(rates), None) => {
                if rates.is_empty() {
                    out.push(("rates".into(), "[]".into(), "needs at least one rate".into()));
                }
                for (i, r) in rates.iter().enumerate() {
                    if !(r.si().is_finite() && r.si() > 0.0) {
                        out.push((format!("rates[{i}]"), r.to_string(), "must be positive".into()));
                    } else if i > 0 && r.si() <= rates[i - 1].si() {
                        out.push((
                            format!("rates[{i}]"),
                            r.to_string(),
                            format!(
                                "must exceed the rate before it, {} (list the rates in increasing order)",
                                rates[i - 1]
                            ),
                        ));
                    }
                }
            }
            (None, Some(step)) => {
                if !(step.si().is_finite() && step.si() > 0.0) {
                    out.push(("step".into(), step.to_string(), "must be positive".into()));
                }
            }
            (None, None) => out.push(("rates".into(), "(missing)".into(), "give rates (a list) or step".into())),
            (Some(_), Some(_)) => out.push(("step".into(), String::new(), "give rates or step, not both".into())),
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(text: &str) -> ClickMapSpec {
        toml::from_str(&format!("adjuster = \"ls\"\n{text}")).unwrap()
    }

    /// A ratio map c_k = 300 (1.1)^k by hand: 300, 330, 363, 399.3.
    #[test]
    fn a_ratio_map_gives_each_click_and_the_nearest_click_reads_back() {
        let m = map("click_0 = \"300 N s/m\"\nratio = 0.1\nlast_click = 3");
        let c = m.coefficients();
        assert_eq!(c.len(), 4);
        for (got, want) in c.iter().zip([300.0, 330.0, 363.0, 399.3]) {
            assert!((got - want).abs() < 1e-9, "{got} vs {want}");
        }
        assert!(m.problems().is_empty());
        // 350 is 6.1 % above 330 and 3.6 % below 363 (in ratio): click 2.
        assert_eq!(m.nearest_click(350.0), Some(2));
        assert_eq!(m.nearest_click(10.0), Some(0));
    }

    #[test]
    fn ill_formed_maps_and_catalogues_name_their_key_and_value() {
        let p = map("coefficients = [\"300 N s/m\", \"350 N s/m\", \"340 N s/m\"]").problems();
        assert_eq!(p.len(), 1);
        assert_eq!((p[0].0.as_str(), p[0].1.as_str()), ("coefficients[2]", "340 N s/m"));
        // Counting from closed (decreasing) is allowed.
        assert!(map("coefficients = [\"400 N s/m\", \"350 N s/m\"]").problems().is_empty());
        let p = map("click_0 = \"300 N s/m\"\nratio = 0.1").problems();
        assert_eq!((p[0].0.as_str(), p[0].1.as_str()), ("last_click", "(missing)"));
        let p = map("click_0 = \"300 N s/m\"\nratio = 0.0\nlast_click = 500").problems();
        assert_eq!(p.iter().map(|p| p.0.as_str()).collect::<Vec<_>>(), ["ratio", "last_click"]);
        let cat: SpringCatalogue = toml::from_str("rates = [\"20 N/mm\", \"20 N/mm\"]").unwrap();
        let p = cat.problems();
        assert_eq!((p[0].0.as_str(), p[0].1.as_str()), ("rates[1]", "20 N/mm"));
        let cat: SpringCatalogue = toml::from_str("rates = [\"20 N/mm\"]\nstep = \"1 N/mm\"").unwrap();
        assert!(cat.problems()[0].2.contains("not both"));
    }
}
