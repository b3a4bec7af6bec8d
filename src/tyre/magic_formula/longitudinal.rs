//! Longitudinal force: pure slip Fx0 (Pacejka 2012, 4.E9-4.E18) and the
//! combined-slip weighting Gxa (4.E50-4.E57).
//!
//! Fx0 = Dx sin(Cx atan(Bx kx - Ex (Bx kx - atan(Bx kx)))) + SVx, kx = kappa + SHx
//! Cx = PCX1 LCX; mux = (PDX1 + PDX2 dfz)(1 + PPX3 dpi + PPX4 dpi^2)(1 - PDX3 gamma^2) LMUX*
//! (gamma, not gamma*, as mfeval), Dx = mux Fz zeta1; Kxk = Fz (PKX1 + PKX2 dfz) exp(PKX3 dfz)(1 + PPX1 dpi + PPX2 dpi^2) LKX
//! Bx = Kxk / (Cx Dx + eps); Ex = (PEX1 + PEX2 dfz + PEX3 dfz^2)(1 - PEX4 sgn kx) LEX <= 1
//! SHx = (PHX1 + PHX2 dfz) LHX; SVx = Fz (PVX1 + PVX2 dfz) LVX LMUX' zeta1
//! (zeta1 the turn-slip factor of [`super::turn_slip`], 1 without turn slip)
//! Gxa = cos(Cxa atan(Bxa as - Exa(...))) / cos(Cxa atan(Bxa SHxa - Exa(...))), as = alpha* + SHxa
//! Bxa = (RBX1 + RBX3 gamma*^2) cos(atan(RBX2 kappa)) LXAL; Cxa = RCX1; Exa = REX1 + REX2 dfz <= 1; SHxa = RHX1
//! MF 5.2 is the same with its absent coefficients (PDX3 aside, PPX*, RBX3) zero.

use super::{EPSILON, Shared, cos_atan, magic_cosine, magic_sine, sign};
use crate::tyre::Coefficients;
use crate::tyre::limits::OperatingPoint;

/// Pure longitudinal slip results.
#[derive(Debug, Clone, Copy)]
pub struct PureLongitudinal {
    /// Pure-slip longitudinal force [N].
    pub fx0: f64,
    /// Longitudinal friction coefficient [-].
    pub mux: f64,
    /// Slip stiffness [N].
    pub kxk: f64,
}

/// Pure-slip Fx0 at the prepared operating point.
pub(crate) fn pure(c: &Coefficients, op: &OperatingPoint, s: &Shared, dfz: f64) -> PureLongitudinal {
    let fz = op.fz;
    // mfeval takes gamma, not gamma*, in the camber term of mux (mode 121).
    let gamma = op.gamma;
    let zeta1 = s.spin.map_or(1.0, |spin| spin.zeta1(c, op.kappa, dfz));
    let dpi = s.dpi;
    let cx = c.pcx1 * c.lcx;
    let mux = if fz == 0.0 {
        0.0
    } else {
        (c.pdx1 + c.pdx2 * dfz)
            * (1.0 + c.ppx3 * dpi + c.ppx4 * dpi * dpi)
            * (1.0 - c.pdx3 * gamma * gamma)
            * s.lmux_star
    };
    let dx = mux * fz * zeta1;
    let kxk = fz * (c.pkx1 + c.pkx2 * dfz) * (c.pkx3 * dfz).exp() * (1.0 + c.ppx1 * dpi + c.ppx2 * dpi * dpi) * c.lkx;
    let bx = kxk / (cx * dx + EPSILON * sign(dx));
    let shx = (c.phx1 + c.phx2 * dfz) * c.lhx * op.reduction_smooth;
    let svx = fz * (c.pvx1 + c.pvx2 * dfz) * c.lvx * s.lmux_prime * zeta1 * op.reduction_smooth;
    let kappa_x = op.kappa + shx;
    let ex = ((c.pex1 + c.pex2 * dfz + c.pex3 * dfz * dfz) * (1.0 - c.pex4 * sign(kappa_x)) * c.lex).min(1.0);
    let mut fx0 = magic_sine(bx, cx, dx, ex, kappa_x) + svx;
    if op.vx < 0.0 {
        fx0 = -fx0;
    }
    PureLongitudinal { fx0, mux, kxk }
}

/// Combined-slip weighting Gxa of Fx0 by the slip angle (4.E51).
pub(crate) fn combined_weight(c: &Coefficients, kappa: f64, alpha_star: f64, gamma_star: f64, dfz: f64) -> f64 {
    let cxa = c.rcx1;
    let exa = (c.rex1 + c.rex2 * dfz).min(1.0);
    let shxa = c.rhx1;
    let bxa = (c.rbx1 + c.rbx3 * gamma_star * gamma_star) * cos_atan(c.rbx2 * kappa) * c.lxal;
    magic_cosine(bxa, cxa, exa, alpha_star + shxa) / magic_cosine(bxa, cxa, exa, shxa)
}
