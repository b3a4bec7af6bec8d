//! Self-aligning moment: pure slip Mz0 (Pacejka 2012, 4.E31-4.E49) and
//! combined slip Mz with pneumatic trail t and residual torque Mzr
//! (4.E71-4.E78), with mfeval's choices (Besselink et al. 2010 A54-A60).
//!
//! at = alpha* + SHt, SHt = QHZ1 + QHZ2 dfz + (QHZ3 + QHZ4 dfz) g*
//! ar = alpha* + SHf, SHf = SHy + SVy / Kya'   (Kya' = Kya + eps sgn Kya)
//! Bt = (QBZ1 + QBZ2 dfz + QBZ3 dfz^2)(1 + QBZ4 gamma + QBZ5 |gamma|) LKY / LMUY*
//! Ct = QCZ1; Dt = (QDZ1 + QDZ2 dfz)(1 - PPZ1 dpi)(1 + QDZ3 gamma + QDZ4 gamma^2) Fz R0 / Fz0' LTR
//! Et = (QEZ1 + QEZ2 dfz + QEZ3 dfz^2)(1 + (QEZ4 + QEZ5 g*) (2/pi) atan(Bt Ct at)) <= 1
//! Br = QBZ9 LKY / LMUY* + QBZ10 By Cy; Cr = 1
//! Dr = Fz R0 ((QDZ6 + QDZ7 dfz) LRES + ((QDZ8 + QDZ9 dfz)(1 + PPZ2 dpi) + (QDZ10 + QDZ11 dfz)|g*|) g* LKZC) LMUY* sgn(Vx) cos(alpha*)
//! pure:     t0 = Dt cos(Ct atan(Bt at - Et (Bt at - atan(Bt at)))) cos a'; Mzr0 = Dr cos(Cr atan(Br ar)) cos a'
//!           Mz0 = -t0 Fy0' + Mzr0, Fy0' = Fy0 at gamma = 0 (MF 6.x) or Fy0 (MF 5.2)
//! combined: a_eq = atan(sqrt(tan^2 a + (Kxk/Kya')^2 kappa^2)) sgn a for at and ar (A54, A55),
//!           sgn 0 = 0 as in mfeval (a zero angle stays zero under longitudinal slip)
//!           t = LFZO Dt cos(Ct atan(Bt at_eq - Et(...))) cos a'; Mzr = Dr cos(Cr atan(Br ar_eq))
//!           s = R0 (SSZ1 + SSZ2 Fy / Fz0 + (SSZ3 + SSZ4 dfz) gamma) LS   (A56, Fz0 = FNOMIN)
//!           MF 6.x: Mz = -t Fy' + Mzr + s Fx, Fy' = Gyk Fy0 (4.E71, 4.E74) with Fy0 at gamma = 0
//!           but Gyk at the actual camber (mfeval, matching TNO)
//!           MF 5.2: Mz = -t (Fy - SVyk) + Mzr + s Fx
//! The load is the aligning-moment load of [`crate::tyre::limits`] (not below FZMIN);
//! t and Mzr are scaled by the low-speed factor.

use super::lateral::{self, PureLateral};
use super::{EPSILON, EvalOptions, Shared, cos_atan, dfz, sign, sign_or_zero};
use crate::tyre::Coefficients;
use crate::tyre::limits::OperatingPoint;
use crate::tyre::model::MfVersion;

/// The forces the aligning moment depends on.
pub(crate) struct Forces<'a> {
    /// Combined longitudinal force [N].
    pub fx: f64,
    /// Combined lateral force [N].
    pub fy: f64,
    /// Kappa-induced side force [N].
    pub svyk: f64,
    /// Longitudinal slip stiffness [N].
    pub kxk: f64,
    /// Combined-slip weight Gyk of the lateral force [-].
    pub gyk: f64,
    /// Pure lateral slip results at the actual camber.
    pub fy_pure: &'a PureLateral,
}

/// Aligning moment results.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Aligning {
    /// Combined-slip aligning moment [N m].
    pub mz: f64,
    /// Pure-slip aligning moment [N m].
    pub mz0: f64,
    /// Pneumatic trail [m].
    pub trail: f64,
    /// Residual torque [N m].
    pub mzr: f64,
}

pub(crate) fn evaluate(
    c: &Coefficients,
    version: MfVersion,
    op: &OperatingPoint,
    s: &Shared,
    f: &Forces<'_>,
    options: &EvalOptions,
) -> Aligning {
    let fz = op.fz_mz;
    let dfz_mz = dfz(fz, s.fz0_prime);
    let (a, g, gamma) = (s.alpha_star, s.gamma_star, op.gamma);
    let py = f.fy_pure;
    // Turn slip (zeta0 = 0 on the camber term of Dr, zeta2, zeta5..zeta8; all 1 without).
    let (zeta0, zeta5, zeta6) = s.spin.map_or((1.0, 1.0, 1.0), |spin| (0.0, spin.zeta5(c), spin.zeta6(c)));
    let (zeta7, zeta8) =
        s.spin.map_or((1.0, 1.0), |spin| spin.zeta7_zeta8(c, fz, s.fz0_prime, dfz(op.fz, s.fz0_prime), py.muy, f.gyk));
    let kya_prime = py.kya + EPSILON * sign(py.kya);
    // cos(alpha*) of Dr; for the plain slip angle within +-pi/2 from its tangent.
    let cos_a =
        if !options.alpha_star && a.abs() < std::f64::consts::FRAC_PI_2 { cos_atan(op.tan_alpha) } else { a.cos() };
    let alpha_r = a + py.shy + py.svy / kya_prime;
    let alpha_t = a + c.qhz1 + c.qhz2 * dfz_mz + (c.qhz3 + c.qhz4 * dfz_mz) * g;

    let bt =
        (c.qbz1 + c.qbz2 * dfz_mz + c.qbz3 * dfz_mz * dfz_mz) * (1.0 + c.qbz4 * gamma + c.qbz5 * gamma.abs()) * c.lky
            / s.lmuy_star;
    let ct = c.qcz1;
    let dt = (c.qdz1 + c.qdz2 * dfz_mz)
        * (1.0 - c.ppz1 * s.dpi)
        * (1.0 + c.qdz3 * gamma + c.qdz4 * gamma * gamma)
        * fz
        * (c.unloaded_radius / s.fz0_prime)
        * c.ltr
        * zeta5;
    let et = ((c.qez1 + c.qez2 * dfz_mz + c.qez3 * dfz_mz * dfz_mz)
        * (1.0 + (c.qez4 + c.qez5 * g) * std::f64::consts::FRAC_2_PI * (bt * ct * alpha_t).atan()))
    .min(1.0);
    let br = (c.qbz9 * c.lky / s.lmuy_star + c.qbz10 * py.by * py.cy) * zeta6;
    let cr = zeta7;
    let dr = fz
        * c.unloaded_radius
        * ((c.qdz6 + c.qdz7 * dfz_mz) * c.lres * py.zeta2
            + ((c.qdz8 + c.qdz9 * dfz_mz) * (1.0 + c.ppz2 * s.dpi) + (c.qdz10 + c.qdz11 * dfz_mz) * g.abs())
                * g
                * c.lkzc
                * zeta0)
        * s.lmuy_star
        * sign_or_zero(op.vx)
        * cos_a
        + zeta8
        - 1.0;
    let trail_at = |x: f64| dt * (ct * (bt * x - et * (bt * x - (bt * x).atan())).atan()).cos() * s.cos_alpha_prime;
    // cos(Cr atan(y)); Cr = zeta7 is 1 without turn slip, and then cos(atan(y)).
    let residual_shape = |y: f64| if cr == 1.0 { cos_atan(y) } else { (cr * y.atan()).cos() };

    // Fy0 at zero camber, same load and slip (Fy0' of 4.E32 and 4.E74).
    let fy0_no_camber = match version {
        MfVersion::Mf52 => *py,
        // At gamma* = +0 without turn slip, the call below has the arguments `py` was computed with.
        MfVersion::Mf61 | MfVersion::Mf62 if g.to_bits() == 0 && s.spin.is_none() => *py,
        MfVersion::Mf61 | MfVersion::Mf62 => {
            let dfz_f = dfz(op.fz, s.fz0_prime);
            // Without turn slip, as mfeval evaluates Fy0 at zero camber.
            let no_spin = Shared { spin: None, ..*s };
            lateral::pure(c, version, op.fz, dfz_f, a, 0.0, op.reduction_smooth, &no_spin)
                .flipped_backwards(options.alpha_star, op.vx)
        }
    };
    let t0 = trail_at(alpha_t);
    let mzr0 = dr * residual_shape(br * alpha_r) * s.cos_alpha_prime;
    let mz0 = -t0 * fy0_no_camber.fy0 + mzr0;

    let slip_term = (f.kxk / kya_prime).powi(2) * op.kappa * op.kappa;
    let equivalent = |x: f64| (x.tan().powi(2) + slip_term).sqrt().atan() * sign_or_zero(x);
    let trail = trail_at(equivalent(alpha_t)) * c.lfzo * op.reduction_smooth;
    let mzr = dr * residual_shape(br * equivalent(alpha_r)) * op.reduction_smooth;
    let arm = c.unloaded_radius * (c.ssz1 + c.ssz2 * (f.fy / c.fnomin) + (c.ssz3 + c.ssz4 * dfz_mz) * gamma) * c.ls;
    let mz = match version {
        MfVersion::Mf52 => -trail * (f.fy - f.svyk) + mzr + arm * f.fx,
        MfVersion::Mf61 | MfVersion::Mf62 => -trail * f.gyk * fy0_no_camber.fy0 + mzr + arm * f.fx,
    };
    Aligning { mz, mz0, trail, mzr }
}
