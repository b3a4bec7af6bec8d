//! Lateral force: pure slip Fy0 (Pacejka 2012, 4.E19-4.E30; MF 5.2 manual for
//! its camber terms) and the combined-slip weighting Gyk with the
//! kappa-induced side force SVyk (4.E58-4.E67).
//!
//! With turn slip ([`super::turn_slip`]) Dy, SVy, SVyg carry zeta2, Kya zeta3, and
//! the camber term of SHy (MF 6.x) becomes zeta4 - 1.
//!
//! Fy0 = Dy sin(Cy atan(By ay - Ey (By ay - atan(By ay)))) + SVy, ay = alpha* + SHy
//! Kya = PKY1 Fz0' (1 + PPY1 dpi)(1 - PKY3 |g*|) sin(PKY4 atan(Fz/Fz0' / ((PKY2 + PKY5 g*^2)(1 + PPY2 dpi)))) LKY
//! muy = (PDY1 + PDY2 dfz)(1 + PPY3 dpi + PPY4 dpi^2)(1 - PDY3 g*^2) LMUY*; Dy = muy Fz; Cy = PCY1 LCY
//! Ey = (PEY1 + PEY2 dfz)(1 + PEY5 g*^2 - (PEY3 + PEY4 g*) sgn ay) LEY <= 1; By = Kya / (Cy Dy + eps)
//! SVyg = Fz (PVY3 + PVY4 dfz) g* LKYC LMUY'; SVy = Fz (PVY1 + PVY2 dfz) LVY LMUY' + SVyg
//! MF 6.1: Kyg0 = Fz (PKY6 + PKY7 dfz)(1 + PPY5 dpi) LKYC; SHy = (PHY1 + PHY2 dfz) LHY + (Kyg0 g* - SVyg)/(Kya + eps)
//! MF 5.2: SHy = (PHY1 + PHY2 dfz) LHY + PHY3 g* LKYC
//! Gyk = cos(Cyk atan(Byk ks - Eyk(...))) / cos(Cyk atan(Byk SHyk - Eyk(...))), ks = kappa + SHyk
//! Byk = (RBY1 + RBY4 g*^2) cos(atan(RBY2 (alpha* - RBY3))) LYKA; Cyk = RCY1; Eyk = REY1 + REY2 dfz <= 1
//! SHyk = RHY1 + RHY2 dfz; SVyk = muy Fz (RVY1 + RVY2 dfz + RVY3 g*) cos(atan(RVY4 alpha*)) sin(RVY5 atan(RVY6 kappa)) LVYKA

use super::{EPSILON, Shared, cos_atan, magic_cosine, magic_sine, sign};
use crate::tyre::Coefficients;
use crate::tyre::model::MfVersion;

/// Pure lateral slip results and the factors the aligning moment reuses.
#[derive(Debug, Clone, Copy)]
pub struct PureLateral {
    /// Pure-slip lateral force [N].
    pub fy0: f64,
    /// Lateral friction coefficient [-].
    pub muy: f64,
    /// Cornering stiffness [N/rad].
    pub kya: f64,
    /// Horizontal shift [rad].
    pub shy: f64,
    /// Vertical shift [N].
    pub svy: f64,
    /// Stiffness factor [1/rad].
    pub by: f64,
    /// Shape factor [-].
    pub cy: f64,
    /// Turn-slip peak reduction zeta2 [-] (1 without turn slip), also on SVyk.
    pub zeta2: f64,
}

impl PureLateral {
    /// With alpha* the force changes sign when rolling backwards (mfeval).
    pub(crate) fn flipped_backwards(mut self, alpha_star: bool, vx: f64) -> Self {
        if alpha_star && vx < 0.0 {
            self.fy0 = -self.fy0;
        }
        self
    }
}

/// Pure-slip Fy0 at load `fz` [N], slip angle `alpha_star` [rad], camber
/// `gamma_star` [rad]; shifts scaled by the low-speed factor `reduction` [-].
#[allow(clippy::too_many_arguments)]
pub(crate) fn pure(
    c: &Coefficients,
    version: MfVersion,
    fz: f64,
    dfz: f64,
    alpha_star: f64,
    gamma_star: f64,
    reduction: f64,
    s: &Shared,
) -> PureLateral {
    let dpi = s.dpi;
    let g = gamma_star;
    let fz0p = s.fz0_prime;
    let (zeta2, zeta3) = s.spin.map_or((1.0, 1.0), |spin| (spin.zeta2(c, dfz), spin.zeta3(c)));
    let stiffness = |g: f64| {
        c.pky1
            * fz0p
            * (1.0 + c.ppy1 * dpi)
            * (1.0 - c.pky3 * g.abs())
            * (c.pky4 * ((fz / fz0p) / ((c.pky2 + c.pky5 * g * g) * (1.0 + c.ppy2 * dpi))).atan()).sin()
            * zeta3
            * c.lky
    };
    let kya = stiffness(g);
    let svyg = fz * (c.pvy3 + c.pvy4 * dfz) * g * c.lkyc * s.lmuy_prime * zeta2;
    let shy = match version {
        MfVersion::Mf52 => (c.phy1 + c.phy2 * dfz) * c.lhy + c.phy3 * g * c.lkyc,
        MfVersion::Mf61 | MfVersion::Mf62 => {
            let kyg0 = fz * (c.pky6 + c.pky7 * dfz) * (1.0 + c.ppy5 * dpi) * c.lkyc;
            let camber = (kyg0 * g - svyg) / (kya + EPSILON * sign(kya));
            // Turn slip: zeta0 = 0 drops the camber term, zeta4 - 1 replaces it (4.E27).
            let spin = s.spin.map(|spin| spin.zeta4_minus_one(c, dfz, kyg0, kya, stiffness(0.0), svyg));
            (c.phy1 + c.phy2 * dfz) * c.lhy + spin.unwrap_or(camber)
        }
    } * reduction;
    let svy = (fz * (c.pvy1 + c.pvy2 * dfz) * c.lvy * s.lmuy_prime * zeta2 + svyg) * reduction;
    let alpha_y = alpha_star + shy;
    let cy = c.pcy1 * c.lcy;
    let muy = if fz == 0.0 {
        0.0
    } else {
        (c.pdy1 + c.pdy2 * dfz) * (1.0 + c.ppy3 * dpi + c.ppy4 * dpi * dpi) * (1.0 - c.pdy3 * g * g) * s.lmuy_star
    };
    let dy = muy * fz * zeta2;
    let ey =
        ((c.pey1 + c.pey2 * dfz) * (1.0 + c.pey5 * g * g - (c.pey3 + c.pey4 * g) * sign(alpha_y)) * c.ley).min(1.0);
    let by = kya / (cy * dy + EPSILON * sign(dy));
    let fy0 = magic_sine(by, cy, dy, ey, alpha_y) + svy;
    PureLateral { fy0, muy, kya, shy, svy, by, cy, zeta2 }
}

/// Combined-slip weighting Gyk of Fy0 by the longitudinal slip (4.E59).
pub(crate) fn combined_weight(c: &Coefficients, kappa: f64, alpha_star: f64, gamma_star: f64, dfz: f64) -> f64 {
    let cyk = c.rcy1;
    let eyk = (c.rey1 + c.rey2 * dfz).min(1.0);
    let shyk = c.rhy1 + c.rhy2 * dfz;
    let byk = (c.rby1 + c.rby4 * gamma_star * gamma_star) * cos_atan(c.rby2 * (alpha_star - c.rby3)) * c.lyka;
    magic_cosine(byk, cyk, eyk, kappa + shyk) / magic_cosine(byk, cyk, eyk, shyk)
}

/// Kappa-induced side force SVyk [N] (4.E66-4.E67).
pub(crate) fn kappa_induced_shift(
    c: &Coefficients,
    muy: f64,
    fz: f64,
    dfz: f64,
    kappa: f64,
    alpha_star: f64,
    gamma_star: f64,
) -> f64 {
    let dvyk = muy * fz * (c.rvy1 + c.rvy2 * dfz + c.rvy3 * gamma_star) * cos_atan(c.rvy4 * alpha_star);
    dvyk * (c.rvy5 * (c.rvy6 * kappa).atan()).sin() * c.lvyka
}
