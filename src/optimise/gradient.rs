//! Central finite differences of a vector function (objective and
//! constraints together, since one evaluation gives both).
//!
//! df/dx_i = (f(x + h e_i) - f(x - h e_i)) / (2 h), truncation error
//! h^2 f''' / 6 and round-off ~ eps |f| / h; with the variables scaled to
//! O(1) and h = 1e-5 both stay below 1e-9 relative. Checked in the tests
//! against the analytic derivatives of the quarter car's closed-form
//! variances.

use super::OptimiseError;

/// A vector function of the variables (objective and constraints together).
pub type VectorFunction<'a> = dyn Fn(&[f64]) -> Result<Vec<f64>, OptimiseError> + 'a;

/// Values at x and the Jacobian: `jacobian[k][i]` = d f_k / d x_i.
#[derive(Debug, Clone, PartialEq)]
pub struct Linearisation {
    pub values: Vec<f64>,
    pub jacobian: Vec<Vec<f64>>,
}

/// Central-difference Jacobian of `f` at `x` with step `h` (in x's units);
/// `values` are f(x) (given, to save an evaluation).
pub fn central_jacobian(
    f: &VectorFunction,
    x: &[f64],
    values: Vec<f64>,
    h: f64,
) -> Result<Linearisation, OptimiseError> {
    let mut jacobian = vec![vec![0.0; x.len()]; values.len()];
    let mut probe = x.to_vec();
    for i in 0..x.len() {
        probe[i] = x[i] + h;
        let plus = f(&probe)?;
        probe[i] = x[i] - h;
        let minus = f(&probe)?;
        probe[i] = x[i];
        for (row, (p, m)) in jacobian.iter_mut().zip(plus.iter().zip(&minus)) {
            row[i] = (p - m) / (2.0 * h);
        }
    }
    Ok(Linearisation { values, jacobian })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optimise::quarter_car_variance::QuarterCarMasses;

    /// The quarter car's closed-form variances (docs/optimise.md) have
    /// analytic derivatives; the central differences must match them:
    ///   d sigma_a^2 / dk = q (M + m) k / (M^2 c),
    ///   d sigma_a^2 / dc = q / (2 M^2) (k_t - (M + m) k^2 / c^2),
    ///   d sigma_s^2 / dc = -q (M + m) / (2 c^2),
    ///   d sigma_F^2 / dk = q / (2 M^2) 2 (M + m)^3 (k - k_0) / c.
    #[test]
    fn central_differences_match_the_analytic_derivatives_of_the_quarter_car() {
        let p = QuarterCarMasses { sprung_mass: 82.0, unsprung_mass: 11.0, tyre_rate: 100e3 };
        let q = 0.02;
        let (k_ref, c_ref) = (20e3, 900.0);
        // Scaled variables x = (k / k_ref, c / c_ref).
        let f = |x: &[f64]| -> Result<Vec<f64>, OptimiseError> {
            let v = p.variances(x[0] * k_ref, x[1] * c_ref, q);
            Ok(vec![v.body_accel, v.travel, v.tyre_load])
        };
        let x = [1.1, 0.9];
        let lin = central_jacobian(&f, &x, f(&x).unwrap(), 1e-5).unwrap();
        let (big_m, m, kt) = (p.sprung_mass, p.unsprung_mass, p.tyre_rate);
        let (k, c, total) = (x[0] * k_ref, x[1] * c_ref, big_m + m);
        let k0 = big_m * m * kt / total.powi(2);
        let s = q / (2.0 * big_m * big_m);
        let exact = [
            [s * 2.0 * total * k / c * k_ref, s * (kt - total * k * k / (c * c)) * c_ref],
            [0.0, -q * total / (2.0 * c * c) * c_ref],
            [
                s * 2.0 * total.powi(3) * (k - k0) / c * k_ref,
                s * (kt * total * total - p.tyre_load_numerator(k) / (c * c)) * c_ref,
            ],
        ];
        for (row, want) in lin.jacobian.iter().zip(exact) {
            for (got, want) in row.iter().zip(want) {
                let scale = want.abs().max(1e-12 * row.iter().fold(0.0_f64, |a, v| a.max(v.abs())));
                assert!((got - want).abs() <= 1e-7 * scale.max(1e-30), "{got} vs {want}");
            }
        }
    }
}
