//! Turn slip: the zeta factors by which spin (path curvature and camber)
//! reduces the steady-state forces, Pacejka, *Tyre and Vehicle Dynamics*
//! (2012) section 4.3.3, eqs. (4.75)-(4.106), as mfeval evaluates them in its
//! use mode 1x2.
//!
//! Spin (4.76), with the turn slip phit = -psi_dot / Vc given per point:
//!   phi = -phit - (1 - eps_g) omega sin(gamma) / Vc',  eps_g = PECP1 (1 + PECP2 dfz)   (4.90)
//!   Vc' = sqrt(Vx^2 + Vsy^2), or VXLOW sgn(Vx) when |Vx| < VXLOW (mfeval's guard)
//! Longitudinal (4.105-4.106):
//!   zeta1 = cos(atan(Bxp R0 phi)),  Bxp = PDXP1 (1 + PDXP2 dfz) cos(atan(PDXP3 kappa))
//!   on Dx and SVx.
//! Lateral (4.77-4.89):
//!   zeta2 = cos(atan(Byp (R0 |phi| + PDYP4 sqrt(R0 |phi|)))),  Byp = PDYP1 (1 + PDYP2 dfz) cos(atan(PDYP3 tan alpha))
//!   on Dy, SVy, SVyg and DVyk;  zeta3 = cos(atan(PKYP1 R0^2 phi^2)) on Kya;
//!   zeta0 = 0 drops the camber term of SHy, which turn slip replaces by
//!   zeta4 = 1 + SHyp - SVyg / Kya',
//!   SHyp = DHyp sin(CHyp atan(BHyp R0 phi - EHyp (BHyp R0 phi - atan(BHyp R0 phi)))) sgn(Vx),
//!   CHyp = PHYP1, DHyp = (PHYP2 + PHYP3 dfz) sgn(Vx), EHyp = PHYP4 <= 1,
//!   BHyp = KyRp0 / (CHyp DHyp Kya0'), KyRp0 = Kyg0 / (1 - eps_g)   (4.89)
//! Aligning moment (4.91-4.104; not checked against a reference, see `docs/tyre.md`):
//!   zeta5 = cos(atan(QDTP1 R0 phi)) on Dt; zeta6 = cos(atan(QBRP1 R0 phi)) on Br;
//!   Cr = zeta7 = (2/pi) acos(Mzp90 / |Drp|), Dr + zeta8 - 1 with zeta8 = 1 + Drp,
//!   Drp = DDrp sin(CDrp atan(BDrp R0 phi)), DDrp = Mzp_inf / sin(pi/2 CDrp),
//!   BDrp = Kzgr0 / (CDrp DDrp (1 - eps_g)), Kzgr0 = Fz R0 (QDZ8 + QDZ9 dfz) LKZC (4.99, the book's sum),
//!   Mzp_inf = QCRP1 |muy| R0 Fz sqrt(Fz/Fz0') LMP > 0, CDrp = QDRP1,
//!   Mzp90 = Mzp_inf (2/pi) atan(QCRP2 R0 |phit|) Gyk.
//!   At phi = 0 (Drp = 0) zeta7 is taken as 1, the no-spin value.

use super::{EPSILON, cos_atan, sign};
use crate::tyre::Coefficients;
use crate::tyre::limits::OperatingPoint;

/// The spin of one operating point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Spin {
    /// Spin phi [1/m] (4.76).
    pub phi: f64,
    /// Turn slip as prepared (low-speed, cos(alpha)) [1/m].
    pub phit: f64,
    /// Camber reduction factor eps_gamma [-] (4.90).
    pub eps_gamma: f64,
    /// Slip angle as prepared [rad] (in Byp).
    pub alpha: f64,
    /// Forward speed [m/s] (its sign in SHyp).
    pub vx: f64,
}

/// Spin at the prepared point; `omega` is the wheel speed [rad/s], `dfz` the load increment [-].
pub(crate) fn spin(c: &Coefficients, op: &OperatingPoint, omega: f64, dfz: f64) -> Spin {
    let eps_gamma = c.pecp1 * (1.0 + c.pecp2 * dfz);
    let vsy = -op.tan_alpha * op.vx.abs();
    let vc = op.vx.hypot(vsy);
    let vc_prime = if op.vx.abs() < c.vxlow { c.vxlow * sign(op.vx) } else { vc };
    let psi_dot = -op.phit * vc_prime;
    let phi = (psi_dot - (1.0 - eps_gamma) * omega * op.gamma.sin()) / vc_prime;
    Spin { phi, phit: op.phit, eps_gamma, alpha: op.alpha, vx: op.vx }
}

impl Spin {
    /// Peak Fx reduction zeta1 [-] (4.105) at slip `kappa` [-].
    pub fn zeta1(&self, c: &Coefficients, kappa: f64, dfz: f64) -> f64 {
        let bxp = c.pdxp1 * (1.0 + c.pdxp2 * dfz) * cos_atan(c.pdxp3 * kappa);
        cos_atan(bxp * c.unloaded_radius * self.phi)
    }

    /// Peak Fy reduction zeta2 [-] (4.77).
    pub fn zeta2(&self, c: &Coefficients, dfz: f64) -> f64 {
        let byp = c.pdyp1 * (1.0 + c.pdyp2 * dfz) * cos_atan(c.pdyp3 * self.alpha.tan());
        let r0_phi = c.unloaded_radius * self.phi.abs();
        cos_atan(byp * (r0_phi + c.pdyp4 * r0_phi.sqrt()))
    }

    /// Cornering stiffness reduction zeta3 [-] (4.79).
    pub fn zeta3(&self, c: &Coefficients) -> f64 {
        cos_atan(c.pkyp1 * c.unloaded_radius.powi(2) * self.phi * self.phi)
    }

    /// The spin part of the Fy horizontal shift, zeta4 - 1 [rad] (4.84):
    /// `kyg0` camber stiffness [N/rad], `kya` and `kya0` the cornering
    /// stiffness at the camber and at zero camber [N/rad], `svyg` [N].
    pub fn zeta4_minus_one(&self, c: &Coefficients, dfz: f64, kyg0: f64, kya: f64, kya0: f64, svyg: f64) -> f64 {
        let vx = self.vx;
        let kya_prime = kya + EPSILON * sign(kya);
        let kya0_prime = kya0 + EPSILON * sign(kya0);
        let ky_r_phi0 = kyg0 / (1.0 - self.eps_gamma);
        let chyp = c.phyp1;
        let dhyp = (c.phyp2 + c.phyp3 * dfz) * sign(vx);
        let ehyp = c.phyp4.min(1.0);
        let bhyp = ky_r_phi0 / (chyp * dhyp * kya0_prime);
        let x = bhyp * c.unloaded_radius * self.phi;
        let shyp = dhyp * (chyp * (x - ehyp * (x - x.atan())).atan()).sin() * sign(vx);
        shyp - svyg / kya_prime
    }

    /// Pneumatic trail reduction zeta5 [-] (4.91).
    pub fn zeta5(&self, c: &Coefficients) -> f64 {
        cos_atan(c.qdtp1 * c.unloaded_radius * self.phi)
    }

    /// Residual torque reduction zeta6 [-] (4.102).
    pub fn zeta6(&self, c: &Coefficients) -> f64 {
        cos_atan(c.qbrp1 * c.unloaded_radius * self.phi)
    }

    /// Residual torque shape zeta7 and offset zeta8 [-] (4.93-4.104) at load
    /// `fz` [N] with friction `muy` [-] and the combined weight `gyk` [-].
    pub fn zeta7_zeta8(&self, c: &Coefficients, fz: f64, fz0_prime: f64, dfz: f64, muy: f64, gyk: f64) -> (f64, f64) {
        let r0 = c.unloaded_radius;
        let mzp_inf = (c.qcrp1 * muy.abs() * r0 * fz * (fz / fz0_prime).sqrt() * c.lmp).max(EPSILON);
        let cdrp = c.qdrp1;
        let ddrp = mzp_inf / (std::f64::consts::FRAC_PI_2 * cdrp).sin();
        let kzgr0 = fz * r0 * (c.qdz8 + c.qdz9 * dfz) * c.lkzc;
        let bdrp = kzgr0 / (cdrp * ddrp * (1.0 - self.eps_gamma));
        let drp = ddrp * (cdrp * (bdrp * r0 * self.phi).atan()).sin();
        let mzp90 = mzp_inf * std::f64::consts::FRAC_2_PI * (c.qcrp2 * r0 * self.phit.abs()).atan() * gyk;
        if drp == 0.0 || !drp.is_finite() {
            return (1.0, 1.0);
        }
        let zeta7 = std::f64::consts::FRAC_2_PI * (mzp90 / drp.abs()).clamp(-1.0, 1.0).acos();
        (zeta7, 1.0 + drp)
    }
}
