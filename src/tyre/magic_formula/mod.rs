//! Steady-state Magic Formula, MF 5.2 and MF 6.1/6.2, in the ISO-W axis
//! system (x forward, y left, z up; positive alpha gives negative Fy).
//!
//! Sources: Pacejka, *Tyre and Vehicle Dynamics*, 3rd ed. (2012), equations
//! (4.E1)-(4.E78) (MF 6.1); the TNO MF-Tyre 5.2 equation manual for the
//! MF 5.2 differences; Besselink, Schmeitz and Pacejka, "An improved Magic
//! Formula/Swift tyre model that can handle inflation pressure changes"
//! (VSD 2010), eqs. (A48)-(A60); the thesis uses the same formula (its
//! section 3.4, eq. 3.41: y = D sin[C arctan{Bx - E(Bx - arctan Bx)}] + Sv).
//! The formulation reproduces mfeval (M. Furlan Tassara, validated against
//! TNO MF-Tyre), including where it departs from the book:
//!
//! - Bt, Dt use gamma (not gamma*) and signed gamma in the QDZ3 term (A58, A60);
//! - the Fx moment arm s uses FNOMIN, not FNOMIN*LFZO (A56);
//! - the pneumatic trail of the combined moment is multiplied by LFZO;
//! - the combined residual torque Mzr has no cos(alpha') factor;
//! - My follows (A48) for MF 6.x and the MF 5.2 manual for MF 5.2;
//! - low-speed and limit handling as in [`super::limits`].
//!
//! Turn slip (phi) enters through the zeta factors of [`turn_slip`] when
//! [`EvalOptions::turn_slip`] is on (mfeval mode 1x2); otherwise every zeta
//! is 1 (mode 1x1). Every division that can meet a zero uses the book's
//! epsilon = 1e-6 guard (4.E6a).
//!
//! Module map: [`longitudinal`] Fx0, Gxa; [`lateral`] Fy0, Gyk, SVyk;
//! [`aligning`] Mz0, Mz, t, Mzr; [`moments`] Mx, My; [`rolling_radius`] Re, omega;
//! [`turn_slip`] the zeta factors.

#![allow(non_snake_case)]

pub mod aligning;
pub mod lateral;
pub mod longitudinal;
pub mod moments;
pub mod rolling_radius;
pub mod turn_slip;

use super::limits::{LimitedInputs, OperatingPoint, prepare};
use super::model::{MfVersion, TyreModel};
use super::{Coefficients, TyreError};

/// Guard against division by zero (Pacejka 2012, 4.E6a).
pub(crate) const EPSILON: f64 = 1e-6;

/// One operating point, ISO-W axes.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TyreInput {
    /// Vertical load, positive in compression [N].
    pub fz: f64,
    /// Longitudinal slip ratio, positive when driving [-].
    pub kappa: f64,
    /// Slip angle [rad].
    pub alpha: f64,
    /// Inclination (camber) angle [rad].
    pub gamma: f64,
    /// Forward speed of the wheel centre [m/s].
    pub vx: f64,
    /// Inflation pressure [Pa]; `None` uses the file's INFLPRES.
    pub pressure: Option<f64>,
    /// Turn slip phi_t = -psi_dot / Vc [1/m] (1/R on a path of radius R;
    /// positive turning left in ISO-W, as mfeval's phit); used only with
    /// [`EvalOptions::turn_slip`].
    #[serde(default)]
    pub phit: f64,
}

impl TyreInput {
    /// A point without turn slip and at the file's inflation pressure:
    /// load [N], slip ratio [-], slip angle [rad], inclination [rad], speed [m/s].
    pub fn new(fz: f64, kappa: f64, alpha: f64, gamma: f64, vx: f64) -> Self {
        TyreInput { fz, kappa, alpha, gamma, vx, pressure: None, phit: 0.0 }
    }

    /// Check every input lies in its physical range ([`INPUT_RANGES`]; the
    /// pressure, if given, above 0 and at most [`MAX_PRESSURE`]). Past
    /// these the formula's terms overflow: a 1e301 m/s speed or a slip
    /// ratio of 1e300 printed NaN forces, even with the file's limits on.
    pub fn validate(&self) -> Result<(), TyreError> {
        let fields = [self.fz, self.kappa, self.alpha, self.gamma, self.vx, self.phit];
        for ((field, bound, allowed), value) in INPUT_RANGES.iter().zip(fields) {
            if value.is_nan() || value.abs() > *bound {
                return Err(TyreError::BadInput { field: (*field).into(), value, allowed: (*allowed).into() });
            }
        }
        match self.pressure {
            Some(p) if !(p > 0.0 && p <= MAX_PRESSURE) => Err(TyreError::BadInput {
                field: "p".into(),
                value: p,
                allowed: "must be a positive pressure of at most 5e6 Pa (50 bar, past any tyre)".into(),
            }),
            _ => Ok(()),
        }
    }
}

/// The physical range of each input, as (name, largest magnitude [SI],
/// what is allowed): a load of 1 MN (a mining truck's tyre carries about
/// that), a slip ratio of 10 (the wheel spinning eleven times faster than
/// it rolls), slip and inclination angles of 90 deg, 150 m/s (540 km/h,
/// past any tyre's rating) and a turn slip of 1000 1/m (a 1 mm radius).
pub const INPUT_RANGES: [(&str, f64, &str); 6] = [
    ("Fz", 1e6, "must be a load of at most 1e6 N either way"),
    ("kappa", 10.0, "must be a slip ratio from -10 to 10"),
    ("alpha", std::f64::consts::FRAC_PI_2, "must be a slip angle of at most 90 deg (pi/2 rad) either way"),
    ("gamma", std::f64::consts::FRAC_PI_2, "must be an inclination of at most 90 deg (pi/2 rad) either way"),
    ("Vx", 150.0, "must be a speed of at most 150 m/s (540 km/h) either way"),
    ("phit", 1e3, "must be a turn slip of at most 1000 1/m either way"),
];

/// The largest inflation pressure [Pa]: 5e6 (50 bar; aircraft tyres run about 15 bar).
pub const MAX_PRESSURE: f64 = 5e6;

/// How to evaluate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct EvalOptions {
    /// Clip inputs to the file's ranges and reduce below VXLOW (default on).
    pub apply_limits: bool,
    /// Use alpha* = tan(alpha) sign(Vx) and gamma* = sin(gamma) (the book's
    /// form, 4.E3-4.E4) instead of alpha and gamma (TNO/mfeval, default off).
    pub alpha_star: bool,
    /// Include turn slip (mfeval use mode 1x2; Pacejka 2012 section 4.3.3):
    /// the input's `phit` and the camber spin reduce the forces through
    /// zeta0..zeta8 ([`turn_slip`]). Off by default (mode 1x1, phit ignored).
    pub turn_slip: bool,
}

impl Default for EvalOptions {
    fn default() -> Self {
        EvalOptions { apply_limits: true, alpha_star: false, turn_slip: false }
    }
}

/// Forces, moments and characteristics at one operating point, ISO-W, SI.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TyreOutput {
    /// Longitudinal force, combined slip [N].
    pub fx: f64,
    /// Lateral force, combined slip [N].
    pub fy: f64,
    /// Self-aligning moment, combined slip [N m].
    pub mz: f64,
    /// Overturning moment [N m].
    pub mx: f64,
    /// Rolling resistance moment [N m].
    pub my: f64,
    /// Pneumatic trail [m].
    pub trail: f64,
    /// Residual aligning torque [N m].
    pub mzr: f64,
    /// Longitudinal friction coefficient [-].
    pub mux: f64,
    /// Lateral friction coefficient [-].
    pub muy: f64,
    /// Cornering stiffness dFy0/dalpha at zero slip [N/rad].
    pub kya: f64,
    /// Longitudinal slip stiffness dFx0/dkappa at zero slip [N].
    pub kxk: f64,
    /// Effective rolling radius [m].
    pub re: f64,
    /// Wheel spin velocity Vx (1 + kappa) / Re [rad/s].
    pub omega: f64,
    /// Whether the rolling-radius iteration converged (always when Q_V1 = 0).
    pub re_converged: bool,
    /// Pure-slip longitudinal force Fx0 [N].
    pub fx0: f64,
    /// Pure-slip lateral force Fy0 [N].
    pub fy0: f64,
    /// Pure-slip aligning moment Mz0 [N m].
    pub mz0: f64,
    /// Which inputs the file's ranges clipped (all false with limits off).
    pub limited: LimitedInputs,
}

/// Quantities shared by all force and moment equations (4.E1-4.E8).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Shared {
    /// Scaled nominal load FNOMIN*LFZO [N] (4.E1).
    pub fz0_prime: f64,
    /// Normalised pressure increment (4.E2b); 0 for MF 5.2.
    pub dpi: f64,
    /// Slip angle as used by the formula: alpha or alpha* [rad].
    pub alpha_star: f64,
    /// Inclination as used by the formula: gamma or gamma* [rad].
    pub gamma_star: f64,
    /// Friction scale factors with slip-speed decay (4.E7) [-].
    pub lmux_star: f64,
    pub lmuy_star: f64,
    /// Digressive friction factors (4.E8, A_mu = 10) [-].
    pub lmux_prime: f64,
    pub lmuy_prime: f64,
    /// cos(alpha'), alpha' = acos(Vx / Vc') (4.E6) [-].
    pub cos_alpha_prime: f64,
    /// Spin with turn slip on; `None` makes every zeta 1.
    pub spin: Option<turn_slip::Spin>,
}

/// Normalised load increment dfz (4.E2a) [-].
pub(crate) fn dfz(fz: f64, fz0_prime: f64) -> f64 {
    (fz - fz0_prime) / fz0_prime
}

/// Sign with sign(0) = +1, as the epsilon guards need.
pub(crate) fn sign(x: f64) -> f64 {
    if x >= 0.0 { 1.0 } else { -1.0 }
}

/// Sign with sign(0) = 0 (MATLAB's `sign`, as mfeval uses outside the
/// epsilon guards): a zero slip angle has a zero equivalent slip angle.
pub(crate) fn sign_or_zero(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// The Magic Formula sine curve D sin(C atan(B x - E (B x - atan(B x)))) (4.E9).
pub(crate) fn magic_sine(b: f64, c: f64, d: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    d * (c * (bx - e * (bx - bx.atan())).atan()).sin()
}

/// cos(atan(x)) = 1 / sqrt(1 + x^2): one square root instead of an atan
/// and a cos (the libm calls are most of an evaluation). It differs from
/// the composition by a few ulp, and is the more accurate of the two for
/// large |x|, where atan's rounding to pi/2 is 1e-16 absolute; 0 for |x|
/// above 1e154, where the exact value is below 1e-154.
pub(crate) fn cos_atan(x: f64) -> f64 {
    1.0 / (1.0 + x * x).sqrt()
}

/// The combined-slip weighting cos(C atan(B x - E (B x - atan(B x)))) (4.E51).
pub(crate) fn magic_cosine(b: f64, c: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    (c * (bx - e * (bx - bx.atan())).atan()).cos()
}

fn shared(c: &Coefficients, version: MfVersion, op: &OperatingPoint, options: &EvalOptions) -> Shared {
    let fz0_prime = c.fnomin * c.lfzo;
    let dpi = if version.is_mf6() { (op.pressure - c.nompres) / c.nompres } else { 0.0 };
    let (alpha_star, gamma_star) =
        if options.alpha_star { (op.tan_alpha * sign(op.vx), op.gamma.sin()) } else { (op.alpha, op.gamma) };
    // Slip velocities (4.E5, 2.12): Vsx = -kappa |Vx|, Vsy = tan(alpha) |Vx|; Vcy = Vsy.
    let vsx = -op.kappa * op.vx.abs();
    let vsy = op.tan_alpha * op.vx.abs();
    let vc = op.vx.hypot(vsy);
    let vc_prime = vc + EPSILON * sign(vc);
    let cos_alpha_prime = (op.vx / vc_prime).clamp(-1.0, 1.0);
    // With LMUV = 0 (mfeval's default) the decay is exactly 1 for any finite
    // slip speed, so |Vs| is not needed (|Vsx|, |Vsy| <= 1e300 keeps it finite).
    let decay = if c.lmuv == 0.0 && vsx.abs() <= 1e300 && vsy.abs() <= 1e300 {
        1.0
    } else {
        1.0 + c.lmuv * vsx.hypot(vsy) / c.longvl
    };
    let lmux_star = c.lmux / decay;
    let lmuy_star = c.lmuy / decay;
    // (4.E8) with A_mu = 10 gives lambda' = 10 l / (1 + 9 l); mfeval takes A_mu = 1
    // ("perfect match with TNO"), i.e. lambda' = lambda*.
    Shared {
        fz0_prime,
        dpi,
        alpha_star,
        gamma_star,
        lmux_star,
        lmuy_star,
        lmux_prime: lmux_star,
        lmuy_prime: lmuy_star,
        cos_alpha_prime,
        spin: None,
    }
}

impl TyreModel {
    /// Evaluate the steady-state Magic Formula at one operating point
    /// (ISO-W). Non-finite inputs give non-finite outputs; check them with
    /// [`TyreInput::validate`] where they come from a user.
    pub fn evaluate(&self, input: &TyreInput, options: &EvalOptions) -> TyreOutput {
        let c = &self.coefficients;
        let pressure = input.pressure.unwrap_or(c.inflpres);
        let op = prepare(c, options.apply_limits, input, pressure);
        let mut s = shared(c, self.version, &op, options);
        let dfz = dfz(op.fz, s.fz0_prime);
        let radius = rolling_radius::effective(c, op.fz_unclipped, op.kappa_unclipped, op.vx, s.dpi);
        if options.turn_slip {
            s.spin = Some(turn_slip::spin(c, &op, radius.omega, dfz));
        }

        let fx_pure = longitudinal::pure(c, &op, &s, dfz);
        let fy_pure = lateral::pure(c, self.version, op.fz, dfz, s.alpha_star, s.gamma_star, op.reduction_smooth, &s);
        let fy_pure = fy_pure.flipped_backwards(options.alpha_star, op.vx);

        let fx = longitudinal::combined_weight(c, op.kappa, s.alpha_star, s.gamma_star, dfz) * fx_pure.fx0;
        let gyk = lateral::combined_weight(c, op.kappa, s.alpha_star, s.gamma_star, dfz);
        let svyk = lateral::kappa_induced_shift(c, fy_pure.muy, op.fz, dfz, op.kappa, s.alpha_star, s.gamma_star)
            * fy_pure.zeta2
            * op.reduction_smooth;
        let fy = gyk * fy_pure.fy0 + svyk;

        let mx = moments::overturning(c, &op, s.dpi, fy);
        let my = moments::rolling_resistance(c, self.version, &op, fx);
        let mz = aligning::evaluate(
            c,
            self.version,
            &op,
            &s,
            &aligning::Forces { fx, fy, svyk, kxk: fx_pure.kxk, gyk, fy_pure: &fy_pure },
            options,
        );
        TyreOutput {
            fx,
            fy,
            mz: mz.mz,
            mx,
            my,
            trail: mz.trail,
            mzr: mz.mzr,
            mux: fx_pure.mux,
            muy: fy_pure.muy,
            kya: fy_pure.kya,
            kxk: fx_pure.kxk,
            re: radius.re,
            omega: radius.omega,
            re_converged: radius.converged,
            fx0: fx_pure.fx0,
            fy0: fy_pure.fy0,
            mz0: mz.mz0,
            limited: op.limited,
        }
    }
}
