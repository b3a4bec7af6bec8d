//! Vertical stiffness and damping of a tyre from its property file, for the
//! ride models (a setup may take its tyre rate from a `.tir` file).
//!
//! MF-Tyre 6.1 vertical model (Besselink et al. 2010 eqs. 4-5), free rolling
//! with no horizontal force and no speed effect:
//! Fz = (1 + PFZ1 dpi) (Q_FZ1 rho/R0 + Q_FZ2 (rho/R0)^2) Fz0, with
//! Q_FZ1 = sqrt((Cz0 R0 / Fz0)^2 - 4 Q_FZ2) so that dFz/drho at Fz0 is Cz0.
//! The rate at a load is dFz/drho there. MF 5.2 files without Q_FZ2 give
//! the linear spring Cz0.

use super::TyreModel;

/// Vertical spring and damper of a tyre.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct VerticalStiffness {
    /// VERTICAL_STIFFNESS, the rate at the nominal load and pressure [N/m].
    pub nominal_rate: f64,
    /// VERTICAL_DAMPING [N s/m].
    pub damping: f64,
    /// FNOMIN [N].
    pub nominal_load: f64,
    /// UNLOADED_RADIUS [m].
    pub unloaded_radius: f64,
    /// Q_FZ2, quadratic load-deflection term [-].
    pub q_fz2: f64,
    /// PFZ1, pressure effect on stiffness [-].
    pub pfz1: f64,
    /// NOMPRES [Pa] (0 in MF 5.2 files).
    pub nominal_pressure: f64,
}

impl VerticalStiffness {
    /// Linear coefficient Q_FZ1 of the load-deflection curve [-].
    fn q_fz1(&self) -> f64 {
        ((self.nominal_rate * self.unloaded_radius / self.nominal_load).powi(2) - 4.0 * self.q_fz2).max(0.0).sqrt()
    }

    fn pressure_factor(&self, pressure: f64) -> f64 {
        if self.nominal_pressure > 0.0 {
            1.0 + self.pfz1 * (pressure - self.nominal_pressure) / self.nominal_pressure
        } else {
            1.0
        }
    }

    /// Deflection [m] at load `fz` [N] and inflation pressure `pressure` [Pa].
    pub fn deflection(&self, fz: f64, pressure: f64) -> f64 {
        let (a, b) = (self.q_fz2, self.q_fz1());
        let n = fz.max(0.0) / (self.nominal_load * self.pressure_factor(pressure));
        let x = if a.abs() < 1e-12 { n / b } else { (-b + (b * b + 4.0 * a * n).sqrt()) / (2.0 * a) };
        x * self.unloaded_radius
    }

    /// Rate dFz/drho [N/m] at load `fz` [N] and pressure `pressure` [Pa].
    pub fn rate_at(&self, fz: f64, pressure: f64) -> f64 {
        let x = self.deflection(fz, pressure) / self.unloaded_radius;
        self.pressure_factor(pressure) * (self.q_fz1() + 2.0 * self.q_fz2 * x) * self.nominal_load
            / self.unloaded_radius
    }
}

impl TyreModel {
    /// The file's vertical stiffness and damping.
    pub fn vertical_stiffness(&self) -> VerticalStiffness {
        let c = &self.coefficients;
        VerticalStiffness {
            nominal_rate: c.vertical_stiffness,
            damping: c.vertical_damping,
            nominal_load: c.fnomin,
            unloaded_radius: c.unloaded_radius,
            q_fz2: c.q_fz2,
            pfz1: c.pfz1,
            nominal_pressure: c.nompres,
        }
    }
}
