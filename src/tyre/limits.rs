//! Operating-point preparation: the file's input limits and the low-speed
//! reduction below `VXLOW`, as mfeval applies them when its limit check is on
//! (mfeval `Solver.parseInputs`, use mode 1xx).
//!
//! With limits on:
//! - kappa, alpha, gamma and the pressure are clipped to
//!   `[KPUMIN, KPUMAX]`, `[ALPMIN, ALPMAX]`, `[CAMMIN, CAMMAX]`,
//!   `[PRESMIN, PRESMAX]`; the load to `[0, FZMAX]` for the forces and to
//!   `[FZMIN, FZMAX]` for the aligning moment (zero when the load is zero);
//!   Mx and My scale the load below FZMIN by (Fz/FZMIN)^2 and (Fz/FZMIN).
//! - Below `VXLOW` (|Vx| <= VXLOW): kappa is scaled by |Vx|/VXLOW; the
//!   shifts SHx, SVx, SHy, SVy, SVyk and the aligning t and Mzr by the smooth
//!   factor 1 - 0.5 (1 + cos(pi Vx / VXLOW)); alpha by (|Vx| + |Vsy|)/VXLOW
//!   when that sum is below VXLOW, with Vsy = tan(alpha) Vx.
//!
//! - Turn slip (mfeval): phit is scaled by |Vx|/VXLOW below VXLOW, negated
//!   for Vx < 0 and multiplied by cos(alpha) (after the low-speed alpha
//!   reduction, before clipping).
//!
//! With limits off the inputs are used as given (a negative load is still
//! taken as zero: a tyre cannot pull on the road).
//!
//! [`LimitedInputs`] records which inputs a range changed, so that a caller
//! can say so rather than print a clipped value as if it were the input.

use super::coefficients::Coefficients;
use super::magic_formula::TyreInput;

/// Which inputs of one point the file's ranges changed (limits on only).
/// The low-speed reductions below VXLOW are part of the model, not limits,
/// and are not flagged.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
pub struct LimitedInputs {
    /// Load above FZMAX (forces at FZMAX) or below FZMIN (aligning moment at FZMIN).
    pub fz: bool,
    /// Slip ratio outside [KPUMIN, KPUMAX].
    pub kappa: bool,
    /// Slip angle outside [ALPMIN, ALPMAX].
    pub alpha: bool,
    /// Inclination outside [CAMMIN, CAMMAX].
    pub gamma: bool,
    /// Pressure outside [PRESMIN, PRESMAX].
    pub pressure: bool,
}

impl LimitedInputs {
    /// Whether any input was limited.
    pub fn any(&self) -> bool {
        self.fz || self.kappa || self.alpha || self.gamma || self.pressure
    }

    /// Each input's flag and name (`Fz`, `kappa`, `alpha`, `gamma`, `p`), in that order.
    fn flags(&self) -> [(bool, &'static str); 5] {
        [(self.fz, "Fz"), (self.kappa, "kappa"), (self.alpha, "alpha"), (self.gamma, "gamma"), (self.pressure, "p")]
    }

    /// The limited inputs' names, in the order of [`Self::flags`].
    pub fn list(&self) -> Vec<&'static str> {
        self.flags().iter().filter(|(on, _)| *on).map(|(_, name)| *name).collect()
    }

    /// The limited inputs' names joined by `;` (`Fz;alpha`), empty if none:
    /// the `limited` column of the CLI's CSV.
    pub fn names(&self) -> String {
        self.list().join(";")
    }

    /// [`Self::names`] appended to `out` (a streaming writer's reused buffer).
    pub fn push_names(&self, out: &mut Vec<u8>) {
        let mut first = true;
        for (_, name) in self.flags().iter().filter(|(on, _)| *on) {
            if !first {
                out.push(b';');
            }
            out.extend_from_slice(name.as_bytes());
            first = false;
        }
    }
}

/// The input ranges of a property file, SI (+/- infinity where absent).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct InputLimits {
    /// Load range [N].
    pub fz: (f64, f64),
    /// Longitudinal slip range [-].
    pub kappa: (f64, f64),
    /// Slip angle range [rad].
    pub alpha: (f64, f64),
    /// Inclination angle range [rad].
    pub gamma: (f64, f64),
    /// Inflation pressure range [Pa].
    pub pressure: (f64, f64),
}

impl InputLimits {
    /// The ranges given by a file's `FZMIN`...`PRESMAX`.
    pub fn of(c: &Coefficients) -> Self {
        InputLimits {
            fz: (c.fzmin, c.fzmax),
            kappa: (c.kpumin, c.kpumax),
            alpha: (c.alpmin, c.alpmax),
            gamma: (c.cammin, c.cammax),
            pressure: (c.presmin, c.presmax),
        }
    }
}

/// The operating point after limits and low-speed handling.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct OperatingPoint {
    /// Load used by the forces [N].
    pub fz: f64,
    /// Load as given, not below zero [N] (rolling radius, My).
    pub fz_unclipped: f64,
    /// Load used by the aligning moment [N].
    pub fz_mz: f64,
    /// Load factor of Mx below FZMIN [N].
    pub fz_mx: f64,
    /// Load factor of My below FZMIN [N].
    pub fz_my: f64,
    /// Longitudinal slip used by the forces [-].
    pub kappa: f64,
    /// Longitudinal slip as given [-] (omega, My).
    pub kappa_unclipped: f64,
    /// Slip angle used by the forces [rad].
    pub alpha: f64,
    /// tan(alpha) of the slip angle used by the forces [-] (computed once per point).
    pub tan_alpha: f64,
    /// Inclination angle [rad].
    pub gamma: f64,
    /// Forward speed of the wheel centre [m/s].
    pub vx: f64,
    /// Inflation pressure [Pa].
    pub pressure: f64,
    /// Smooth low-speed factor on shifts and aligning moment [-] (1 above VXLOW).
    pub reduction_smooth: f64,
    /// Turn slip after the low-speed and cos(alpha) modifications [1/m].
    pub phit: f64,
    /// Which inputs the ranges changed.
    pub limited: LimitedInputs,
}

/// Prepare an operating point from `input`; `pressure` is the inflation
/// pressure [Pa] (the input's, or the file's INFLPRES).
pub(crate) fn prepare(c: &Coefficients, apply_limits: bool, input: &TyreInput, pressure: f64) -> OperatingPoint {
    let TyreInput { fz, kappa, alpha, gamma, vx, phit, .. } = *input;
    let fz_unclipped = fz.max(0.0);
    let tan_alpha = alpha.tan();
    let mut op = OperatingPoint {
        fz: fz_unclipped,
        fz_unclipped,
        fz_mz: fz_unclipped,
        fz_mx: fz_unclipped,
        fz_my: fz_unclipped,
        kappa,
        kappa_unclipped: kappa,
        alpha,
        tan_alpha,
        gamma,
        vx,
        pressure,
        reduction_smooth: 1.0,
        phit,
        limited: LimitedInputs::default(),
    };
    if !apply_limits {
        return op;
    }
    let vxlow = c.vxlow;
    if vx.abs() <= vxlow {
        let linear = (vx / vxlow).abs();
        op.reduction_smooth = 1.0 - 0.5 * (1.0 + (std::f64::consts::PI * vx / vxlow).cos());
        op.kappa *= linear;
        op.phit *= linear;
    }
    if vx < 0.0 {
        op.phit = -op.phit;
    }
    let speed_sum = vx.abs() + (tan_alpha * vx).abs();
    if speed_sum < vxlow {
        op.alpha *= speed_sum / vxlow;
    }
    // (Skipped without turn slip input: zero either way.)
    if op.phit != 0.0 {
        op.phit *= op.alpha.cos();
    }
    let clip = |value: f64, low: f64, high: f64| (value.clamp(low, high), !(low..=high).contains(&value));
    let (alpha, alpha_limited) = clip(op.alpha, c.alpmin, c.alpmax);
    let (gamma, gamma_limited) = clip(gamma, c.cammin, c.cammax);
    let (kappa, kappa_limited) = clip(op.kappa, c.kpumin, c.kpumax);
    let (pressure, pressure_limited) = clip(pressure, c.presmin, c.presmax);
    // The low-speed reduction or the range changed alpha: its tangent too.
    if alpha.to_bits() != input.alpha.to_bits() {
        op.tan_alpha = alpha.tan();
    }
    (op.alpha, op.gamma, op.kappa, op.pressure) = (alpha, gamma, kappa, pressure);
    op.limited = LimitedInputs {
        fz: fz_unclipped > c.fzmax || (fz_unclipped > 0.0 && fz_unclipped < c.fzmin),
        kappa: kappa_limited,
        alpha: alpha_limited,
        gamma: gamma_limited,
        pressure: pressure_limited,
    };
    op.fz = fz_unclipped.min(c.fzmax);
    op.fz_mz = if fz_unclipped <= 0.0 { 0.0 } else { op.fz.max(c.fzmin) };
    op.fz_mx = if op.fz < c.fzmin { op.fz * (op.fz / c.fzmin).powi(2) } else { op.fz };
    op.fz_my = if fz_unclipped < c.fzmin { fz_unclipped * (fz_unclipped / c.fzmin) } else { fz_unclipped };
    op
}

#[cfg(test)]
mod tests {
    use super::*;

    fn coefficients() -> Coefficients {
        Coefficients {
            fzmin: 100.0,
            fzmax: 2000.0,
            kpumin: -1.0,
            kpumax: 1.0,
            alpmin: -0.5,
            alpmax: 0.5,
            cammin: -0.1,
            cammax: 0.1,
            presmin: 5e4,
            presmax: 1.5e5,
            vxlow: 1.0,
            ..Coefficients::default()
        }
    }

    #[test]
    fn inputs_outside_the_ranges_are_clipped() {
        let op = prepare(&coefficients(), true, &TyreInput::new(3000.0, 2.0, -0.9, 0.3, 20.0), 2e5);
        assert_eq!((op.fz, op.kappa, op.alpha, op.gamma, op.pressure), (2000.0, 1.0, -0.5, 0.1, 1.5e5));
        assert_eq!(op.fz_unclipped, 3000.0);
        assert_eq!(op.kappa_unclipped, 2.0);
        let all = LimitedInputs { fz: true, kappa: true, alpha: true, gamma: true, pressure: true };
        assert_eq!(op.limited, all);
        assert_eq!(op.limited.names(), "Fz;kappa;alpha;gamma;p");
        let inside = prepare(&coefficients(), true, &TyreInput::new(1000.0, 0.1, 0.1, 0.0, 20.0), 1e5);
        assert!(!inside.limited.any());
        assert_eq!(inside.limited.names(), "");
        for limited in [op.limited, inside.limited] {
            let mut pushed = Vec::new();
            limited.push_names(&mut pushed);
            assert_eq!(String::from_utf8(pushed).unwrap(), limited.names());
        }
    }

    #[test]
    fn limits_off_leaves_inputs_alone() {
        let op = prepare(&coefficients(), false, &TyreInput::new(3000.0, 2.0, -0.9, 0.3, 0.2), 2e5);
        assert_eq!((op.fz, op.kappa, op.alpha, op.gamma, op.pressure), (3000.0, 2.0, -0.9, 0.3, 2e5));
        assert_eq!(op.reduction_smooth, 1.0);
    }

    #[test]
    fn low_load_uses_fzmin_for_the_aligning_moment() {
        let op = prepare(&coefficients(), true, &TyreInput::new(50.0, 0.0, 0.0, 0.0, 20.0), 1e5);
        assert_eq!(op.fz, 50.0);
        assert_eq!(op.fz_mz, 100.0);
        // (50/100)^2 and (50/100) scalings.
        assert_eq!(op.fz_mx, 12.5);
        assert_eq!(op.fz_my, 25.0);
    }

    #[test]
    fn low_speed_factors_are_zero_at_standstill_and_one_at_vxlow() {
        let c = coefficients();
        let stand = prepare(&c, true, &TyreInput::new(1000.0, 0.1, 0.1, 0.0, 0.0), 1e5);
        assert_eq!(stand.reduction_smooth, 0.0);
        assert_eq!(stand.kappa, 0.0);
        assert_eq!(stand.alpha, 0.0);
        let at = prepare(&c, true, &TyreInput::new(1000.0, 0.1, 0.1, 0.0, 1.0), 1e5);
        assert!((at.reduction_smooth - 1.0).abs() < 1e-15);
        assert_eq!(at.kappa, 0.1);
        let half = prepare(&c, true, &TyreInput::new(1000.0, 0.1, 0.0, 0.0, 0.5), 1e5);
        // 1 - 0.5 (1 + cos(pi/2)) = 0.5 exactly up to cos rounding.
        assert!((half.reduction_smooth - 0.5).abs() < 1e-15);
        assert_eq!(half.kappa, 0.05);
    }
}
