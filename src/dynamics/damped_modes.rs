//! Damped modes of a linear ride model: the quadratic eigenproblem
//!
//!   (lambda^2 M + lambda C + K) x = 0,
//!
//! the free motions x e^{lambda t} of M q'' + C q' + K q = 0 with the
//! damping as assembled (dampers linearised, tyres), which is not
//! proportional to M or K, so the undamped modes do not diagonalise it.
//!
//! Eigenvalues: the 2n eigenvalues of the state matrix
//! A = [[0, I], [-M^-1 K, -M^-1 C]] (state (q, q')), from its real Schur
//! form (nalgebra `Schur::complex_eigenvalues`), with time scaled by
//! omega_0 = sqrt(max K_ii / M_ii) so the blocks of A are of order one.
//! Eigenvectors: for each eigenvalue, the right singular vector of the
//! smallest singular value of Q(lambda) = lambda^2 M + lambda C + K (complex
//! SVD), refined once by the quadratic Rayleigh quotient (the root of
//! (x^H M x) lambda^2 + (x^H C x) lambda + x^H K x = 0 nearest lambda) and a
//! second SVD. Solved per block of [`super::mode_blocks`].
//!
//! For a root lambda = -zeta omega_n +- i omega_d (Meirovitch, *Fundamentals
//! of Vibrations*, ch. 7; Tisseur & Meerbergen, SIAM Review 43 (2001)):
//!
//! - undamped natural frequency omega_n = |lambda|,
//! - damping ratio zeta = -Re(lambda) / |lambda|,
//! - damped natural frequency omega_d = |Im(lambda)| = omega_n sqrt(1 - zeta^2).
//!
//! A complex pair is one mode (the root with Im > 0 is kept). A real root
//! is an overdamped motion: it is reported on its own, with no damped
//! frequency, zeta = 1 by the definition above, and |lambda| / 2 pi its
//! decay rate in Hz. Names follow [`super::mode_names`].

use nalgebra::{Complex, DMatrix, DVector};
use serde::Serialize;

use super::mode_blocks::{Block, blocks};
use super::mode_names::{mode_name, number_repeats};
use super::model::RideModel;

type C64 = Complex<f64>;

/// One DOF's entry of a complex mode shape.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ShapeEntry {
    /// Amplitude relative to the largest entry of the shape [-].
    pub magnitude: f64,
    /// Phase relative to the largest entry [rad], in (-pi, pi].
    pub phase: f64,
}

/// One damped mode (a complex pair or one real root) of the model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DampedMode {
    /// Name, e.g. `heave`, `roll`, `front_wheel_hop`.
    pub name: String,
    /// Damped natural frequency |Im lambda| / 2 pi [Hz]; `None` when overdamped.
    pub frequency: Option<f64>,
    /// Undamped natural frequency |lambda| / 2 pi [Hz] (for a real root its decay rate).
    pub undamped_natural_frequency: f64,
    /// Damping ratio -Re(lambda) / |lambda| [-] (1 for a real root).
    pub damping_ratio: f64,
    /// Whether the root is real (no oscillation).
    pub overdamped: bool,
    /// The eigenvalue lambda [1/s] (the one with Im >= 0).
    #[serde(skip)]
    pub eigenvalue: C64,
    /// Shape by DOF name: magnitude and phase relative to the largest entry.
    pub shape: Vec<(String, ShapeEntry)>,
}

/// Q(lambda) = lambda^2 M + lambda C + K.
fn pencil(m: &DMatrix<f64>, c: &DMatrix<f64>, k: &DMatrix<f64>, lambda: C64) -> DMatrix<C64> {
    DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| lambda * lambda * m[(i, j)] + lambda * c[(i, j)] + k[(i, j)])
}

/// The right singular vector of Q's smallest singular value.
fn null_vector(q: DMatrix<C64>) -> DVector<C64> {
    let n = q.ncols();
    let svd = q.svd(false, true);
    let smallest = (0..n).min_by(|&a, &b| svd.singular_values[a].total_cmp(&svd.singular_values[b])).unwrap_or(0);
    let v_t = svd.v_t.unwrap_or_else(|| DMatrix::identity(n, n));
    DVector::from_fn(n, |i, _| v_t[(smallest, i)].conj())
}

/// x^H A x for real symmetric A (real).
fn form(a: &DMatrix<f64>, x: &DVector<C64>) -> f64 {
    let mut s = C64::new(0.0, 0.0);
    for i in 0..x.len() {
        for j in 0..x.len() {
            s += x[i].conj() * a[(i, j)] * x[j];
        }
    }
    s.re
}

/// The root of a lambda^2 + b lambda + c = 0 nearest `near`.
fn nearest_root(a: f64, b: f64, c: f64, near: C64) -> C64 {
    let disc = C64::new(b * b - 4.0 * a * c, 0.0).sqrt();
    let r1 = (-b + disc) / (2.0 * a);
    let r2 = (-b - disc) / (2.0 * a);
    if (r1 - near).norm() <= (r2 - near).norm() { r1 } else { r2 }
}

/// Eigenpairs (lambda with Im >= 0, shape in model DOFs) of one block.
fn block_roots(model: &RideModel, block: &Block) -> Vec<(C64, DVector<C64>)> {
    let (m, c, k) = (block.project(&model.mass), block.project(&model.damping), block.project(&model.stiffness));
    let n = m.nrows();
    let Some(m_inv) = m.clone().cholesky().map(|ch| ch.inverse()) else { return Vec::new() };
    let omega0 = (0..n).map(|i| k[(i, i)] / m[(i, i)]).fold(0.0, f64::max).sqrt().max(1.0);
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    let stiff = -&m_inv * &k / (omega0 * omega0);
    let damp = -&m_inv * &c / omega0;
    for i in 0..n {
        a[(i, n + i)] = 1.0;
        for j in 0..n {
            a[(n + i, j)] = stiff[(i, j)];
            a[(n + i, n + j)] = damp[(i, j)];
        }
    }
    let basis: DMatrix<C64> = block.basis.map(|v| C64::new(v, 0.0));
    a.complex_eigenvalues()
        .iter()
        .map(|mu| *mu * omega0)
        .filter(|l| l.im >= -1e-9 * l.norm())
        .map(|mut lambda| {
            if lambda.im.abs() <= 1e-9 * lambda.norm() {
                lambda.im = 0.0;
            }
            let x = null_vector(pencil(&m, &c, &k, lambda));
            let refined = nearest_root(form(&m, &x), form(&c, &x), form(&k, &x), lambda);
            let mut lambda = if refined.is_finite() { refined } else { lambda };
            if lambda.im.abs() <= 1e-9 * lambda.norm() {
                lambda.im = 0.0;
            }
            lambda.im = lambda.im.abs();
            let x = null_vector(pencil(&m, &c, &k, lambda));
            (lambda, &basis * x)
        })
        .collect()
}

/// The damped modes of `model`, by increasing undamped natural frequency.
pub fn damped_modes(model: &RideModel) -> Vec<DampedMode> {
    let two_pi = 2.0 * std::f64::consts::PI;
    let mut out: Vec<DampedMode> = blocks(model)
        .iter()
        .flat_map(|block| {
            block_roots(model, block).into_iter().map(|(lambda, x)| {
                let top = (0..x.len()).max_by(|&a, &b| x[a].norm().total_cmp(&x[b].norm())).unwrap_or(0);
                let scaled: Vec<C64> = x.iter().map(|v| v / x[top]).collect();
                let overdamped = lambda.im == 0.0;
                DampedMode {
                    name: mode_name(model, &scaled, block.parity),
                    frequency: (!overdamped).then_some(lambda.im / two_pi),
                    undamped_natural_frequency: lambda.norm() / two_pi,
                    damping_ratio: -lambda.re / lambda.norm(),
                    overdamped,
                    eigenvalue: lambda,
                    shape: (0..model.n())
                        .map(|i| {
                            let v = scaled[i];
                            (model.dofs[i].to_string(), ShapeEntry { magnitude: v.norm(), phase: v.arg() })
                        })
                        .collect(),
                }
            })
        })
        .collect();
    out.sort_by(|a, b| a.undamped_natural_frequency.total_cmp(&b.undamped_natural_frequency));
    number_repeats(out.iter_mut().map(|m| &mut m.name));
    out
}
