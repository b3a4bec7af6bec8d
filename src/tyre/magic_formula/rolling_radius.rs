//! Effective rolling radius and wheel spin (Pacejka 2012 section 4.3.2 and
//! Besselink et al. 2010 eqs. 1, 5, 7):
//!
//! R_omega = R0 (Q_RE0 + Q_V1 (omega R0 / V0)^2)
//! Re = R_omega - (Fz0 / Cz) (DREFF atan(BREFF Fz/Fz0) + FREFF Fz/Fz0), Cz = Cz0 (1 + PFZ1 dpi)
//! omega = Vx (1 + kappa) / Re   (free rolling relation, book eq. 2.5)
//!
//! The pair is solved by fixed-point iteration from Re = R0 (one step when
//! Q_V1 = 0), as mfeval does, to |dRe| < 1e-12 m.

use crate::tyre::Coefficients;

/// Rolling radius result.
#[derive(Debug, Clone, Copy)]
pub(crate) struct RollingRadius {
    /// Effective rolling radius [m].
    pub re: f64,
    /// Wheel spin velocity [rad/s].
    pub omega: f64,
    pub converged: bool,
}

const MAX_ITERATIONS: usize = 100;
/// Far below the 1e-6 relative agreement asked of Re and omega.
const TOLERANCE: f64 = 1e-12;

/// Re and omega at load `fz` [N], slip `kappa` [-], speed `vx` [m/s], pressure increment `dpi` [-].
pub(crate) fn effective(c: &Coefficients, fz: f64, kappa: f64, vx: f64, dpi: f64) -> RollingRadius {
    let r0 = c.unloaded_radius;
    let cz = c.vertical_stiffness * (1.0 + c.pfz1 * dpi);
    let load = fz / c.fnomin;
    let deflection = (c.fnomin / cz) * (c.dreff * (c.breff * load).atan() + c.freff * load);
    let mut re = r0;
    for _ in 0..MAX_ITERATIONS {
        let omega = vx * (1.0 + kappa) / re;
        let r_omega = r0 * (c.q_re0 + c.q_v1 * (omega * r0 / c.longvl).powi(2));
        let next = r_omega - deflection;
        let change = (next - re).abs();
        re = next;
        if change < TOLERANCE {
            return RollingRadius { re, omega: vx * (1.0 + kappa) / re, converged: true };
        }
    }
    RollingRadius { re, omega: vx * (1.0 + kappa) / re, converged: false }
}
