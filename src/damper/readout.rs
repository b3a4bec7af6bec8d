//! Effective damping ratios per mode at low and high speed, in bump and
//! rebound: zeta = slope / c_crit at the damper (eq. 3.15 referred to the
//! damper, see [`super::site`]).
//!
//! - heave and roll (per axle): zeta_dir,speed = c_dir,speed / c_crit,mode; for
//!   roll, where one side bumps while the other rebounds, each field is the
//!   ratio the mode would have if all its dampers had that slope.
//! - pitch (whole car, uncoupled about the sprung CG): K_theta = 2 K_R,f a^2 +
//!   2 K_R,r b^2 [N m/rad], c_crit,theta = 2 sqrt(K_theta I_y), c_theta = 2 c_w,f
//!   a^2 + 2 c_w,r b^2 with c_w the heave (or corner) damper slope at the wheel.
//!   In pitch the axles move opposite: the `bump` fields are nose down (front
//!   dampers in bump, rear in rebound), the `rebound` fields nose up.

use serde::Serialize;

use super::DamperError;
use super::curve::{DamperCurve, Slopes};
use super::site::{DamperMode, DamperSite};
use crate::ride::axle::axle_ride;
use crate::ride::mass_breakdown;

/// Effective damping ratios of one mode [-].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeRatios {
    /// `front_heave`, `front_roll`, `rear_heave`, `rear_roll` or `pitch`.
    pub mode: String,
    /// Critical damping: at the damper [N s/m], or about the sprung CG for
    /// pitch [N m s/rad].
    pub critical_damping: f64,
    /// Low-speed bump (pitch: nose down) [-].
    pub ls_bump: f64,
    /// High-speed bump (pitch: nose down) [-].
    pub hs_bump: f64,
    /// Low-speed rebound (pitch: nose up) [-].
    pub ls_rebound: f64,
    /// High-speed rebound (pitch: nose up) [-].
    pub hs_rebound: f64,
}

fn ratios(mode: String, critical: f64, s: Slopes) -> ModeRatios {
    ModeRatios {
        mode,
        critical_damping: critical,
        ls_bump: s.ls_bump / critical,
        hs_bump: s.hs_bump / critical,
        ls_rebound: s.ls_rebound / critical,
        hs_rebound: s.hs_rebound / critical,
    }
}

/// Pitch damping ratio of a body with axle ride rates per wheel `k_f`,
/// `k_r` [N/m], wheel damping per wheel `c_f`, `c_r` [N s/m], axles at `a`
/// ahead of and `b` behind the sprung CG [m], pitch inertia `i_y` [kg m^2] [-].
pub fn pitch_ratio(k_f: f64, k_r: f64, c_f: f64, c_r: f64, a: f64, b: f64, i_y: f64) -> f64 {
    let k_theta = 2.0 * k_f * a * a + 2.0 * k_r * b * b;
    let c_theta = 2.0 * c_f * a * a + 2.0 * c_r * b * b;
    c_theta / (2.0 * (k_theta * i_y).sqrt())
}

/// Readouts for every mode of a setup whose damper `i` has curve `curves[i]`
/// (same order as `sites`); `high_speed_velocity` [m/s] is where table
/// curves are read for their high-speed slope.
pub fn damping_readouts(
    setup: &crate::kinematics::Resolved,
    sites: &[DamperSite],
    curves: &[DamperCurve],
    high_speed_velocity: f64,
) -> Result<Vec<ModeRatios>, DamperError> {
    let m = mass_breakdown(setup).ok_or(DamperError::UnresolvedMass)?;
    let mut out = Vec::new();
    let mut wheel = [None, None]; // heave-carrying damper slopes at the wheel, per axle
    for (site, curve) in sites.iter().zip(curves) {
        let s = curve.slopes(high_speed_velocity);
        let axle = if site.front { "front" } else { "rear" };
        match site.mode {
            DamperMode::Heave | DamperMode::Roll => out.push(ratios(site.name.clone(), site.critical_damping, s)),
            DamperMode::Corner => {
                if site.name.ends_with('r') {
                    continue; // left and right corners are alike
                }
                out.push(ratios(format!("{axle}_heave"), site.critical_damping, s));
                let roll = site.critical_damping_roll.unwrap_or(site.critical_damping);
                out.push(ratios(format!("{axle}_roll"), roll, s));
            }
        }
        if site.mode != DamperMode::Roll {
            let k = site.damper_to_wheel;
            let at_wheel = Slopes {
                ls_bump: s.ls_bump * k,
                hs_bump: s.hs_bump * k,
                ls_rebound: s.ls_rebound * k,
                hs_rebound: s.hs_rebound * k,
            };
            wheel[usize::from(!site.front)].get_or_insert(at_wheel);
        }
    }
    if let [Some(f), Some(r)] = wheel {
        let kf = axle_ride(&setup.front, true, &m).ride_rate;
        let kr = axle_ride(&setup.rear, false, &m).ride_rate;
        let (a, b, i) = (m.sprung_cg_x, m.wheelbase - m.sprung_cg_x, m.pitch_inertia);
        let k_theta = 2.0 * kf * a * a + 2.0 * kr * b * b;
        let p = |cf: f64, cr: f64| pitch_ratio(kf, kr, cf, cr, a, b, i);
        out.push(ModeRatios {
            mode: "pitch".into(),
            critical_damping: 2.0 * (k_theta * i).sqrt(),
            ls_bump: p(f.ls_bump, r.ls_rebound),
            hs_bump: p(f.hs_bump, r.hs_rebound),
            ls_rebound: p(f.ls_rebound, r.ls_bump),
            hs_rebound: p(f.hs_rebound, r.hs_bump),
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::damper::design::{DesignOptions, design_curve};
    use crate::damper::site::damper_sites;
    use crate::setup::{EMBEDDED_DEFAULT, parse_setup};

    /// Limit case: both axles at the same frequency (K_i = omega^2 m_i), the
    /// same heave ratio zeta, and a dumbbell inertia I = 2 m_f a^2 + 2 m_r b^2:
    /// c_theta = 2 zeta omega I and c_crit = 2 omega I, so pitch zeta = zeta.
    #[test]
    fn pitch_ratio_equals_heave_ratio_in_the_dumbbell_limit() {
        let (mf, mr, a, b, omega, zeta): (f64, f64, f64, f64, f64, f64) = (35.0, 47.0, 0.87, 0.66, 28.0, 0.6);
        let (kf, kr) = (omega * omega * mf, omega * omega * mr);
        let (cf, cr) = (zeta * 2.0 * (kf * mf).sqrt(), zeta * 2.0 * (kr * mr).sqrt());
        let i = 2.0 * mf * a * a + 2.0 * mr * b * b;
        // closed form, rounding only
        assert!((pitch_ratio(kf, kr, cf, cr, a, b, i) - zeta).abs() < 1e-12);
    }

    /// A design at zeta reads back as shaping x zeta in each mode; the
    /// file's linear dampers read back as their ride-report ratio (0.5).
    #[test]
    fn readouts_return_the_design_ratios() {
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let sites = damper_sites(&crate::kinematics::resolve(&setup).unwrap()).unwrap();
        let opts = DesignOptions::default();
        let curves: Vec<DamperCurve> =
            sites.iter().map(|s| DamperCurve::Piecewise(design_curve(s, 0.7, &opts).unwrap())).collect();
        let r = damping_readouts(&crate::kinematics::resolve(&setup).unwrap(), &sites, &curves, 0.2).unwrap();
        let tol = 1e-12; // one multiply and divide
        assert!((r[0].ls_bump - 0.7 * 2.0 / 3.0).abs() < tol);
        assert!((r[0].hs_rebound - 0.7 * 0.75).abs() < tol);
        assert!((r[1].ls_rebound - 0.7).abs() < tol);
        assert!((r[3].hs_bump - 0.35).abs() < tol);
        assert_eq!(r[4].mode, "pitch");
        let linear: Vec<DamperCurve> = sites.iter().map(|s| s.curve(0.05).unwrap()).collect();
        let r = damping_readouts(&crate::kinematics::resolve(&setup).unwrap(), &sites, &linear, 0.2).unwrap();
        let report = crate::ride::ride_report(&crate::kinematics::resolve(&setup).unwrap()).unwrap();
        assert!((r[0].ls_bump - report.front.damping_ratio).abs() < 1e-12);
        assert!((r[3].hs_rebound - report.rear.damping_ratio_roll).abs() < 1e-12);
    }
}
