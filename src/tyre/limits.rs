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
//! With limits off the inputs are used as given (a negative load is still
//! taken as zero: a tyre cannot pull on the road).

use super::coefficients::Coefficients;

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
    /// Inclination angle [rad].
    pub gamma: f64,
    /// Forward speed of the wheel centre [m/s].
    pub vx: f64,
    /// Inflation pressure [Pa].
    pub pressure: f64,
    /// Smooth low-speed factor on shifts and aligning moment [-] (1 above VXLOW).
    pub reduction_smooth: f64,
}

/// Prepare an operating point. `pressure` is the inflation pressure [Pa].
#[allow(clippy::too_many_arguments)]
pub(crate) fn prepare(
    c: &Coefficients,
    apply_limits: bool,
    fz: f64,
    kappa: f64,
    alpha: f64,
    gamma: f64,
    vx: f64,
    pressure: f64,
) -> OperatingPoint {
    let fz_unclipped = fz.max(0.0);
    let mut op = OperatingPoint {
        fz: fz_unclipped,
        fz_unclipped,
        fz_mz: fz_unclipped,
        fz_mx: fz_unclipped,
        fz_my: fz_unclipped,
        kappa,
        kappa_unclipped: kappa,
        alpha,
        gamma,
        vx,
        pressure,
        reduction_smooth: 1.0,
    };
    if !apply_limits {
        return op;
    }
    let vxlow = c.vxlow;
    if vx.abs() <= vxlow {
        let linear = (vx / vxlow).abs();
        op.reduction_smooth = 1.0 - 0.5 * (1.0 + (std::f64::consts::PI * vx / vxlow).cos());
        op.kappa *= linear;
    }
    let speed_sum = vx.abs() + (alpha.tan() * vx).abs();
    if speed_sum < vxlow {
        op.alpha *= speed_sum / vxlow;
    }
    op.alpha = op.alpha.clamp(c.alpmin, c.alpmax);
    op.gamma = gamma.clamp(c.cammin, c.cammax);
    op.kappa = op.kappa.clamp(c.kpumin, c.kpumax);
    op.pressure = pressure.clamp(c.presmin, c.presmax);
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
        let op = prepare(&coefficients(), true, 3000.0, 2.0, -0.9, 0.3, 20.0, 2e5);
        assert_eq!((op.fz, op.kappa, op.alpha, op.gamma, op.pressure), (2000.0, 1.0, -0.5, 0.1, 1.5e5));
        assert_eq!(op.fz_unclipped, 3000.0);
        assert_eq!(op.kappa_unclipped, 2.0);
    }

    #[test]
    fn limits_off_leaves_inputs_alone() {
        let op = prepare(&coefficients(), false, 3000.0, 2.0, -0.9, 0.3, 0.2, 2e5);
        assert_eq!((op.fz, op.kappa, op.alpha, op.gamma, op.pressure), (3000.0, 2.0, -0.9, 0.3, 2e5));
        assert_eq!(op.reduction_smooth, 1.0);
    }

    #[test]
    fn low_load_uses_fzmin_for_the_aligning_moment() {
        let op = prepare(&coefficients(), true, 50.0, 0.0, 0.0, 0.0, 20.0, 1e5);
        assert_eq!(op.fz, 50.0);
        assert_eq!(op.fz_mz, 100.0);
        // (50/100)^2 and (50/100) scalings.
        assert_eq!(op.fz_mx, 12.5);
        assert_eq!(op.fz_my, 25.0);
    }

    #[test]
    fn low_speed_factors_are_zero_at_standstill_and_one_at_vxlow() {
        let c = coefficients();
        let stand = prepare(&c, true, 1000.0, 0.1, 0.1, 0.0, 0.0, 1e5);
        assert_eq!(stand.reduction_smooth, 0.0);
        assert_eq!(stand.kappa, 0.0);
        assert_eq!(stand.alpha, 0.0);
        let at = prepare(&c, true, 1000.0, 0.1, 0.1, 0.0, 1.0, 1e5);
        assert!((at.reduction_smooth - 1.0).abs() < 1e-15);
        assert_eq!(at.kappa, 0.1);
        let half = prepare(&c, true, 1000.0, 0.1, 0.0, 0.0, 0.5, 1e5);
        // 1 - 0.5 (1 + cos(pi/2)) = 0.5 exactly up to cos rounding.
        assert!((half.reduction_smooth - 0.5).abs() < 1e-15);
        assert_eq!(half.kappa, 0.05);
    }
}
