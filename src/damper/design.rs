//! Damper design from a target damping ratio (thesis section 3.2.4).
//!
//! Baseline (eqs. 3.15-3.18): c_crit = 2 sqrt(K_R m_s) = 4 pi f_s m_s at the
//! wheel, referred to the damper through the installation (eq. 3.17, with
//! the decoupled element's sharing factor: c_crit,damper = c_crit,wheel 2
//! MR^2, see [`super::site`]); the linear baseline is F0 = zeta c_crit v.
//!
//! Shaping (eqs. 3.19-3.24): the thesis scales F0 by a ratio in each speed
//! range: heave LS bump 2/3, HS bump 1/3, LS rebound 3/2, HS rebound 3/4;
//! roll LS 1, HS 1/2 in both directions. Interpretation used here (the
//! thesis does not say how a "force ratio" applies above the knee): each
//! ratio scales the *slope* of F0 in its speed range, and the curve is
//! continuous at the knee velocity v_k:
//!
//!   c_ls = r_ls zeta c_crit,  c_hs = r_hs zeta c_crit,
//!   F(v) = c_ls v (v <= v_k),  F(v) = c_ls v_k + c_hs (v - v_k) (v > v_k).
//!
//! Scaling the force F0(v) itself in the high-speed range (F = r_hs F0(v))
//! would make the curve jump down at the knee (r_hs < r_ls), which no
//! damper does; scaling the slope is the reading that keeps it continuous
//! and monotone. Corner dampers are designed on heave with the heave
//! shaping. The knee velocity is not in the thesis: it is a parameter
//! (`docs/thesis-corrections.md`, "What the thesis leaves open").

use serde::Serialize;

use super::DamperError;
use super::curve::{Branch, PiecewiseCurve};
use super::site::{DamperMode, DamperSite};

/// The four ratios applied to the baseline slope zeta c_crit [-].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Shaping {
    /// Low-speed bump ratio [-].
    pub ls_bump: f64,
    /// High-speed bump ratio [-].
    pub hs_bump: f64,
    /// Low-speed rebound ratio [-].
    pub ls_rebound: f64,
    /// High-speed rebound ratio [-].
    pub hs_rebound: f64,
}

impl Shaping {
    /// Thesis heave shaping, eqs. 3.19-3.22.
    pub const HEAVE: Shaping = Shaping { ls_bump: 2.0 / 3.0, hs_bump: 1.0 / 3.0, ls_rebound: 1.5, hs_rebound: 0.75 };
    /// Thesis roll shaping, eqs. 3.23-3.24.
    pub const ROLL: Shaping = Shaping { ls_bump: 1.0, hs_bump: 0.5, ls_rebound: 1.0, hs_rebound: 0.5 };
}

/// Design parameters.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignOptions {
    /// Knee velocity at the damper [m/s].
    pub knee_velocity: f64,
    /// Shaping of heave and corner dampers.
    pub heave_shaping: Shaping,
    /// Shaping of roll dampers.
    pub roll_shaping: Shaping,
}

impl Default for DesignOptions {
    /// Thesis shaping with a 0.05 m/s knee (a common low/high-speed split
    /// for Formula Student dampers; the thesis gives none).
    fn default() -> Self {
        DesignOptions { knee_velocity: 0.05, heave_shaping: Shaping::HEAVE, roll_shaping: Shaping::ROLL }
    }
}

impl DesignOptions {
    /// Shaping used for a damper of `mode`.
    pub fn shaping(&self, mode: DamperMode) -> Shaping {
        match mode {
            DamperMode::Roll => self.roll_shaping,
            DamperMode::Heave | DamperMode::Corner => self.heave_shaping,
        }
    }
}

/// The largest design damping ratio [-]: 5, five times critical. A passive
/// damper's useful range is about 0.2 to 2 (the thesis designs 0.5 to 1.0);
/// past a few times critical the wheel no longer moves on its spring and
/// the curve's forces exceed any dyno's range, so the click fit has
/// nothing to fit (`--zeta 1e300` made its solver fail).
pub const MAX_DESIGN_DAMPING_RATIO: f64 = 5.0;

/// `zeta` when it is a design damping ratio: above 0, at most
/// [`MAX_DESIGN_DAMPING_RATIO`].
pub fn check_damping_ratio(zeta: f64) -> Result<f64, DamperError> {
    if zeta > 0.0 && zeta <= MAX_DESIGN_DAMPING_RATIO {
        Ok(zeta)
    } else {
        Err(DamperError::InvalidCurve {
            what: "damping ratio".into(),
            value: zeta,
            allowed: "above 0 and at most 5 (five times critical damping)",
        })
    }
}

/// The designed curve of damper `site` for damping ratio `zeta` [-]
/// (checked by [`check_damping_ratio`]).
pub fn design_curve(site: &DamperSite, zeta: f64, options: &DesignOptions) -> Result<PiecewiseCurve, DamperError> {
    check_damping_ratio(zeta)?;
    let s = options.shaping(site.mode);
    let c0 = zeta * site.critical_damping;
    let branch = |ls: f64, hs: f64| Branch {
        low_speed_slope: ls * c0,
        high_speed_slope: hs * c0,
        knee_velocity: options.knee_velocity,
    };
    PiecewiseCurve::new(branch(s.ls_bump, s.hs_bump), branch(s.ls_rebound, s.hs_rebound), 0.0)
}

/// One designed curve of a family.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignedCurve {
    /// Target damping ratio [-].
    pub zeta: f64,
    /// The curve with that damping ratio in the design mode.
    pub curve: PiecewiseCurve,
}

/// Curves of `site` for each damping ratio in `zetas` (thesis Figs. 3.9-3.12).
pub fn design_family(
    site: &DamperSite,
    zetas: &[f64],
    options: &DesignOptions,
) -> Result<Vec<DesignedCurve>, DamperError> {
    zetas.iter().map(|&zeta| Ok(DesignedCurve { zeta, curve: design_curve(site, zeta, options)? })).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::damper::site::damper_sites;
    use crate::setup::{EMBEDDED_DEFAULT, parse_setup};
    use std::f64::consts::PI;

    /// Table 3.1 car by hand (setups/fsae_2022.toml: mode motion ratios 0.5,
    /// sprung corner masses 35.44275 kg front, 46.98225 kg rear, tyre 100 N/mm):
    ///
    /// front heave: WR = 20 / (2 x 0.5^2) = 40 N/mm, K_R = 40 x 100 / 140 =
    ///   28.5714 N/mm, f_s = sqrt(28571.43 / 35.44275) / 2 pi = 4.51879 Hz,
    ///   c_crit = 4 pi f_s m_s = 2012.610 N s/m (eq. 3.16), at the damper
    ///   (eq. 3.17 with sharing, x MR^2 x 2) 1006.305 N s/m;
    ///   zeta 0.5: F0 slope 503.153 N s/m (eq. 3.18);
    ///   LS bump 2/3 -> 335.435, HS bump 1/3 -> 167.718, LS rebound 3/2 ->
    ///   754.729, HS rebound 3/4 -> 377.364 N s/m (eqs. 3.19-3.22);
    ///   knee 0.05 m/s: F(0.05) = 16.7718 N, F(0.3) = 16.7718 + 167.718 x
    ///   0.25 = 58.7011 N; F(-0.3) = -(37.7364 + 377.364 x 0.25) = -132.0775 N.
    /// front roll: WR = 30 N/mm, K_R = 23.0769 N/mm, f_s = 4.06112 Hz,
    ///   c_crit = 1808.767, at damper 904.384; zeta 0.5: 452.192 N s/m;
    ///   LS 1 -> 452.192, HS 1/2 -> 226.096 N s/m (eqs. 3.23-3.24).
    /// rear heave: WR = 70 N/mm, K_R = 41.1765 N/mm, f_s = 4.71170 Hz,
    ///   c_crit = 2781.772, at damper 1390.886; F0 slope 695.443 N s/m.
    /// rear roll: WR = 50 N/mm, K_R = 33.3333 N/mm, f_s = 4.23928 Hz,
    ///   c_crit = 2502.858, at damper 1251.429; F0 slope 625.715 N s/m.
    /// These equal the file's linear zeta-0.5 dampers (503.2, 452.2, 695.5,
    /// 625.8 N s/m) to their four printed digits.
    #[test]
    fn table_3_1_design_by_hand() {
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let sites = damper_sites(&crate::kinematics::resolve(&setup).unwrap()).unwrap();
        let opts = DesignOptions::default();
        // Independent path: eq. 3.16 from f_s and m_s, then eq. 3.17 with the sharing factor.
        let hand = |ms: f64, wr: f64| {
            let kr = wr * 100e3 / (wr + 100e3);
            let fs = (kr / ms).sqrt() / (2.0 * PI);
            4.0 * PI * fs * ms * 0.5 * 0.5 * 2.0
        };
        let expected = [
            (hand(35.44275, 40e3), 1006.305, Shaping::HEAVE),
            (hand(35.44275, 30e3), 904.384, Shaping::ROLL),
            (hand(46.98225, 70e3), 1390.886, Shaping::HEAVE),
            (hand(46.98225, 50e3), 1251.429, Shaping::ROLL),
        ];
        for (site, (c_hand, c_printed, shaping)) in sites.iter().zip(expected) {
            // same arithmetic by another route: agreement to 1e-9 relative
            assert!(((site.critical_damping - c_hand) / c_hand).abs() < 1e-9, "{}", site.name);
            // printed to 3 decimals: half a unit in the last place
            assert!((site.critical_damping - c_printed).abs() < 5e-4, "{}: {}", site.name, site.critical_damping);
            let c = design_curve(site, 0.5, &opts).unwrap();
            let c0 = 0.5 * c_hand;
            for (got, ratio) in [
                (c.bump.low_speed_slope, shaping.ls_bump),
                (c.bump.high_speed_slope, shaping.hs_bump),
                (c.rebound.low_speed_slope, shaping.ls_rebound),
                (c.rebound.high_speed_slope, shaping.hs_rebound),
            ] {
                assert!((got - ratio * c0).abs() < 1e-9 * c0);
            }
        }
        let fh = design_curve(&sites[0], 0.5, &opts).unwrap();
        // printed hand values to 4 decimals: half a unit in the last place
        assert!((fh.bump.low_speed_slope - 335.435).abs() < 5e-4);
        assert!((fh.rebound.high_speed_slope - 377.364).abs() < 5e-4);
        assert!((fh.force(0.05) - 16.7718).abs() < 5e-5);
        assert!((fh.force(0.3) - 58.7011).abs() < 5e-5);
        assert!((fh.force(-0.3) - (-132.0775)).abs() < 5e-5);
        let fr = design_curve(&sites[1], 0.5, &opts).unwrap();
        assert!((fr.bump.low_speed_slope - 452.192).abs() < 5e-4);
        assert!((fr.rebound.high_speed_slope - 226.096).abs() < 5e-4);
    }

    /// The family scales linearly with zeta (F0 = zeta c_crit v): the 1.0
    /// curve is twice the 0.5 curve at every velocity.
    #[test]
    fn family_scales_with_zeta() {
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let site = &damper_sites(&crate::kinematics::resolve(&setup).unwrap()).unwrap()[2];
        let zetas = [0.5, 0.6, 0.7, 0.8, 0.9, 1.0];
        let family = design_family(site, &zetas, &DesignOptions::default()).unwrap();
        assert_eq!(family.len(), 6);
        for v in [-0.3, -0.04, 0.02, 0.2] {
            let (a, b) = (family[0].curve.force(v), family[5].curve.force(v));
            assert!((b - 2.0 * a).abs() < 1e-9 * b.abs());
        }
        assert!(design_curve(site, 0.0, &DesignOptions::default()).is_err());
        assert!(design_curve(site, MAX_DESIGN_DAMPING_RATIO, &DesignOptions::default()).is_ok());
        for zeta in [5.000001, 1e300, f64::INFINITY, f64::NAN, -1.0] {
            assert!(design_curve(site, zeta, &DesignOptions::default()).is_err(), "{zeta}");
        }
    }
}
