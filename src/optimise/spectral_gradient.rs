//! Analytic derivatives of the spectral mean squares the objective and the
//! travel constraints are made of (Wk-weighted body acceleration, and per
//! corner the dynamic tyre load over static and the suspension travel).
//!
//! At each frequency of the grid, with A = K - omega^2 M + i omega C and
//! B = K_r + i omega C_r, the displacement response is X = A^-1 B. For a
//! parameter p (a spring rate or damper coefficient of the setup),
//!
//!   dX/dp = A^-1 (dB/dp - (dA/dp) X)                (differentiating A X = B),
//!
//! solved with the LU factors of A that gave X, so the n derivatives cost n
//! back-substitutions, not n factorisations. Every output row h is affine in
//! X (`dynamics::frf::output_response`), so dh/dp is its linear part applied
//! to dX/dp, and the output PSD h S h^H (S Hermitian) has the derivative
//! 2 Re(dh S h^H). The trapezoid over the logarithmic grid is linear, so the
//! mean squares' derivatives are the same quadrature of the PSD derivatives.
//!
//! dM, dC, dK, dK_r, dC_r come from differencing the assembly
//! (`dynamics::build_model`) of the setup about the point: the code needs
//! only "setup -> model", not the form of the matrices. The assembly is
//! linear in the rates and coefficients, so the central difference with a
//! relative step of 1e-4 is exact to round-off (~1e-12 of the matrices;
//! a non-linear assembly would still be differenced to O(1e-8)). The
//! derivatives are checked against finite differences of the objective in
//! `full_car_tests` (Taylor test).

use nalgebra::{Complex, DMatrix};

use super::OptimiseError;
use super::objective::MeanSquares;
use crate::dynamics::frf::{Output, dynamic_stiffness, input_forcing, output_response};
use crate::dynamics::model::{ModelKind, RideModel, build_model};
use crate::dynamics::spectral::{SpectralOptions, TwoTrackSpectrum, input_cross_spectrum, log_grid, output_psd};
use crate::dynamics::wk::wk;
use crate::kinematics::Resolved;

/// Derivatives of a model's matrices with respect to one parameter [SI per unit parameter].
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ModelDerivative {
    mass: DMatrix<f64>,
    damping: DMatrix<f64>,
    stiffness: DMatrix<f64>,
    input_stiffness: DMatrix<f64>,
    input_damping: DMatrix<f64>,
}

/// Relative step of the assembly difference [-].
const ASSEMBLY_STEP: f64 = 1e-4;

/// The full-car model at `values` [SI] of the parameters that `set` writes
/// into `setup`, and its derivatives with respect to each value (central
/// differences of the assembly).
pub(crate) fn model_derivatives(
    setup_at: &dyn Fn(&[f64]) -> Result<Resolved, OptimiseError>,
    values: &[f64],
) -> Result<(RideModel, Vec<ModelDerivative>), OptimiseError> {
    let build =
        |v: &[f64]| -> Result<RideModel, OptimiseError> { Ok(build_model(&setup_at(v)?, ModelKind::Full, true)?) };
    let model = build(values)?;
    let mut derivatives = Vec::with_capacity(values.len());
    let mut probe = values.to_vec();
    for i in 0..values.len() {
        let h = ASSEMBLY_STEP * values[i].abs().max(1e-9);
        probe[i] = values[i] + h;
        let plus = build(&probe)?;
        probe[i] = values[i] - h;
        let minus = build(&probe)?;
        probe[i] = values[i];
        let d = |a: &DMatrix<f64>, b: &DMatrix<f64>| (a - b) / (2.0 * h);
        derivatives.push(ModelDerivative {
            mass: d(&plus.mass, &minus.mass),
            damping: d(&plus.damping, &minus.damping),
            stiffness: d(&plus.stiffness, &minus.stiffness),
            input_stiffness: d(&plus.input_stiffness(), &minus.input_stiffness()),
            input_damping: d(&plus.input_damping(), &minus.input_damping()),
        });
    }
    Ok((model, derivatives))
}

/// Trapezoid weights of a grid: sum_k w_k p_k = sum_k (p_k + p_k+1)/2 (f_k+1 - f_k).
fn trapezoid_weights(f: &[f64]) -> Vec<f64> {
    let n = f.len();
    (0..n)
        .map(|k| {
            let left = if k > 0 { f[k] - f[k - 1] } else { 0.0 };
            let right = if k + 1 < n { f[k + 1] - f[k] } else { 0.0 };
            0.5 * (left + right)
        })
        .collect()
}

/// 2 Re(dh S h^H): derivative of the PSD h S h^H along dh.
fn psd_derivative(h: &[Complex<f64>], dh: &[Complex<f64>], s: &[Vec<Complex<f64>>]) -> f64 {
    let mut total = Complex::new(0.0, 0.0);
    for (i, di) in dh.iter().enumerate() {
        for (j, hj) in h.iter().enumerate() {
            total += di * s[i][j] * hj.conj();
        }
    }
    2.0 * total.re
}

/// The objective's mean squares of `model` on `road` and their derivatives
/// with respect to each parameter of `derivatives` (same grid and
/// quadrature as `dynamics::spectral::spectral_response`).
pub(crate) fn mean_squares_with_gradient(
    model: &RideModel,
    derivatives: &[ModelDerivative],
    road: &dyn TwoTrackSpectrum,
    options: &SpectralOptions,
) -> (MeanSquares, Vec<MeanSquares>) {
    let freqs = log_grid(options.band.0 * options.speed, options.band.1 * options.speed, options.points);
    let weights = trapezoid_weights(&freqs);
    let nc = model.corners.len();
    let mut outputs = vec![Output::BodyAcceleration];
    outputs.extend((0..nc).map(Output::Travel));
    outputs.extend((0..nc).map(Output::TyreLoad));
    let (kr, cr) = (model.input_stiffness(), model.input_damping());
    let zero = DMatrix::<Complex<f64>>::zeros(model.n(), nc);
    // sums[o] and dsums[p][o]: quadrature of output o's PSD (Wk-weighted for o = 0).
    let mut sums = vec![0.0; outputs.len()];
    let mut dsums = vec![vec![0.0; outputs.len()]; derivatives.len()];
    for (&f, &weight) in freqs.iter().zip(&weights) {
        let w = 2.0 * std::f64::consts::PI * f;
        let lu = dynamic_stiffness(&model.mass, &model.damping, &model.stiffness, w).lu();
        let Some(x) = lu.solve(&input_forcing(&kr, &cr, w)) else { continue };
        let s = input_cross_spectrum(model, road, options.speed, f);
        let wk2 = wk(f).norm_sqr();
        let rows: Vec<Vec<Complex<f64>>> = outputs.iter().map(|&o| output_response(model, o, f, &x)).collect();
        let offsets: Vec<Vec<Complex<f64>>> = outputs.iter().map(|&o| output_response(model, o, f, &zero)).collect();
        for (o, row) in rows.iter().enumerate() {
            let scale = if o == 0 { wk2 } else { 1.0 };
            sums[o] += weight * scale * output_psd(row, &s);
        }
        for (d, dsum) in derivatives.iter().zip(dsums.iter_mut()) {
            let da = dynamic_stiffness(&d.mass, &d.damping, &d.stiffness, w);
            let rhs = input_forcing(&d.input_stiffness, &d.input_damping, w) - da * &x;
            let Some(dx) = lu.solve(&rhs) else { continue };
            for (o, (row, offset)) in rows.iter().zip(&offsets).enumerate() {
                // The linear part of the affine output map applied to dX.
                let drow: Vec<Complex<f64>> =
                    output_response(model, outputs[o], f, &dx).iter().zip(offset).map(|(a, b)| a - b).collect();
                let scale = if o == 0 { wk2 } else { 1.0 };
                dsum[o] += weight * scale * psd_derivative(row, &drow, &s);
            }
        }
    }
    let statics: Vec<f64> = model.corners.iter().map(|c| c.static_load).collect();
    let fronts: Vec<bool> = model.corners.iter().map(|c| c.name.starts_with('f')).collect();
    let pack = |v: &[f64]| MeanSquares {
        weighted_accel: v[0],
        travel: v[1..1 + nc].to_vec(),
        tyre_load_ratio: v[1 + nc..].iter().zip(&statics).map(|(t, f0)| t / (f0 * f0)).collect(),
        fronts: fronts.clone(),
    };
    (pack(&sums), dsums.iter().map(|d| pack(d)).collect())
}
