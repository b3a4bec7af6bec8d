//! Overturning moment Mx and rolling resistance moment My.
//!
//! Mx (TNO MF-Tyre 6.1 equation manual; Besselink et al. 2010 eq. 49; MF 5.2
//! is the case QSX4..QSX14 = 0):
//! Mx = R0 Fz LMX (QSX1 LVMX - QSX2 gamma (1 + PPMX1 dpi) + QSX3 Fy/Fz0
//!      + QSX4 cos(QSX5 atan((QSX6 Fz/Fz0)^2)) sin(QSX7 gamma + QSX8 atan(QSX9 Fy/Fz0))
//!      + QSX10 atan(QSX11 Fz/Fz0) gamma) + R0 LMX (Fy (QSX13 + QSX14 |gamma|) - Fz QSX12 gamma |gamma|)
//!
//! My, MF 6.x (Besselink et al. 2010 eq. A48; the book's 4.E70 has the sign
//! and an Fz/Fz0 slip, as mfeval notes):
//! My = -R0 Fz0 LMY (QSY1 + QSY2 Fx/Fz0 + QSY3 |Vx/V0| + QSY4 (Vx/V0)^4 + (QSY5 + QSY6 Fz/Fz0) gamma^2)
//!      (Fz/Fz0)^QSY7 (p/p0)^QSY8
//! My, MF 5.2: My = -R0 Fz LMY (QSY1 + QSY2 Fx/Fz0 + QSY3 |Vx/V0| + QSY4 (Vx/V0)^4)
//! then, as mfeval: zero at Vx = 0, sign flipped for Vx < 0, and near
//! kappa = -1 (wheel locked or spinning backwards relative to VXLOW) scaled
//! by sin(pi/2 (kappa + 1)/(k_hi + 1)) for kappa in [k_lo, k_hi] with
//! k_hi = VXLOW/|Vx| - 1, k_lo = -1 - VXLOW - k_hi, and flipped below k_lo.

use crate::tyre::Coefficients;
use crate::tyre::limits::OperatingPoint;
use crate::tyre::model::MfVersion;

/// Overturning moment Mx [N m] for combined lateral force `fy` [N].
pub(crate) fn overturning(c: &Coefficients, op: &OperatingPoint, dpi: f64, fy: f64) -> f64 {
    let fz = op.fz_mx;
    let gamma = op.gamma;
    let r0 = c.unloaded_radius;
    let fz0 = c.fnomin;
    r0 * fz
        * c.lmx
        * (c.qsx1 * c.lvmx - c.qsx2 * gamma * (1.0 + c.ppmx1 * dpi)
            + c.qsx3 * fy / fz0
            + c.qsx4
                * (c.qsx5 * (c.qsx6 * fz / fz0).powi(2).atan()).cos()
                * (c.qsx7 * gamma + c.qsx8 * (c.qsx9 * fy / fz0).atan()).sin()
            + c.qsx10 * (c.qsx11 * fz / fz0).atan() * gamma)
        + r0 * c.lmx * (fy * (c.qsx13 + c.qsx14 * gamma.abs()) - fz * c.qsx12 * gamma * gamma.abs())
}

/// Rolling resistance moment My [N m] for combined longitudinal force `fx` [N].
pub(crate) fn rolling_resistance(c: &Coefficients, version: MfVersion, op: &OperatingPoint, fx: f64) -> f64 {
    let vx = op.vx;
    if vx == 0.0 {
        return 0.0;
    }
    let fz = op.fz_my;
    let r0 = c.unloaded_radius;
    let fz0 = c.fnomin;
    let v = vx / c.longvl;
    let speed_terms = c.qsy1 + c.qsy2 * fx / fz0 + c.qsy3 * v.abs() + c.qsy4 * v.powi(4);
    let mut my = match version {
        MfVersion::Mf52 => -r0 * fz * c.lmy * speed_terms,
        MfVersion::Mf61 | MfVersion::Mf62 => {
            -r0 * fz0
                * c.lmy
                * (speed_terms + (c.qsy5 + c.qsy6 * fz / fz0) * op.gamma * op.gamma)
                * ((fz / fz0).powf(c.qsy7) * (op.pressure / c.nompres).powf(c.qsy8))
        }
    };
    if vx < 0.0 {
        my = -my;
    }
    let kappa = op.kappa_unclipped;
    let high = c.vxlow / vx.abs() - 1.0;
    let low = -1.0 - c.vxlow - high;
    if (low..=high).contains(&kappa) {
        my *= (std::f64::consts::FRAC_PI_2 * (kappa + 1.0) / (high + 1.0)).sin();
    } else if kappa < low {
        my = -my;
    }
    my
}
