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
use crate::dynamics::frequency_solver::FrequencySolver;
use crate::dynamics::frf::Output;
use crate::dynamics::model::{ModelKind, RideModel, build_model};
use crate::dynamics::spectral_grid::{InputSpectrum, SpectralGrid};
use crate::kinematics::Resolved;

/// Derivatives of a model's matrices with respect to one parameter [SI per
/// unit parameter], kept as their nonzero entries: a spring or damper
/// touches a few entries of K or C, and the gradient's right-hand side
/// dB/dp - (dA/dp) X costs one product per nonzero, not per entry.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ModelDerivative {
    /// (row i, column l, dK, dM, dC) of each entry where any is nonzero, by
    /// row then column.
    dynamic: Vec<(usize, usize, f64, f64, f64)>,
    /// (row i, input j, dK_r, dC_r) of each nonzero input entry.
    input: Vec<(usize, usize, f64, f64)>,
}

impl ModelDerivative {
    fn new(
        mass: &DMatrix<f64>,
        damping: &DMatrix<f64>,
        stiffness: &DMatrix<f64>,
        input_stiffness: &DMatrix<f64>,
        input_damping: &DMatrix<f64>,
    ) -> ModelDerivative {
        let n = mass.nrows();
        let dynamic = (0..n)
            .flat_map(|i| (0..n).map(move |l| (i, l)))
            .map(|(i, l)| (i, l, stiffness[(i, l)], mass[(i, l)], damping[(i, l)]))
            .filter(|&(_, _, k, m, c)| k != 0.0 || m != 0.0 || c != 0.0)
            .collect();
        let input = (0..n)
            .flat_map(|i| (0..input_stiffness.ncols()).map(move |j| (i, j)))
            .map(|(i, j)| (i, j, input_stiffness[(i, j)], input_damping[(i, j)]))
            .filter(|&(_, _, k, c)| k != 0.0 || c != 0.0)
            .collect();
        ModelDerivative { dynamic, input }
    }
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
        derivatives.push(ModelDerivative::new(
            &d(&plus.mass, &minus.mass),
            &d(&plus.damping, &minus.damping),
            &d(&plus.stiffness, &minus.stiffness),
            &d(&plus.input_stiffness(), &minus.input_stiffness()),
            &d(&plus.input_damping(), &minus.input_damping()),
        ));
    }
    Ok((model, derivatives))
}

/// The objective's mean squares of `model` on the road sampled on `grid`
/// and their derivatives with respect to each parameter of `derivatives`
/// (same grid, quadrature and outputs as `dynamics::spectral::mean_squares`).
pub(crate) fn mean_squares_with_gradient(
    model: &RideModel,
    derivatives: &[ModelDerivative],
    grid: &SpectralGrid,
) -> (MeanSquares, Vec<MeanSquares>) {
    let nc = model.corners.len();
    let mut outputs = vec![Output::BodyAcceleration];
    outputs.extend((0..nc).map(Output::Travel));
    outputs.extend((0..nc).map(Output::TyreLoad));
    let mut solver = FrequencySolver::new(model, &outputs);
    let mut spectrum = InputSpectrum::new(model, grid.speed);
    // sums[o] and dsums[p][o]: quadrature of output o's PSD (Wk-weighted for o = 0).
    let mut sums = vec![0.0; outputs.len()];
    let mut dsums = vec![vec![0.0; outputs.len()]; derivatives.len()];
    let n = model.n();
    // dX/dp for each parameter at the current frequency, and whether it solved.
    let mut dxs = vec![DMatrix::<Complex<f64>>::zeros(n, nc); derivatives.len()];
    let mut solved = vec![false; derivatives.len()];
    let mut drow = vec![Complex::new(0.0, 0.0); nc];
    for (k, &f) in grid.frequencies.iter().enumerate() {
        if !solver.solve(f) {
            continue;
        }
        spectrum.set_frequency(grid, k);
        let w = solver.angular_frequency();
        let x = solver.displacement();
        for ((d, dx), ok) in derivatives.iter().zip(dxs.iter_mut()).zip(solved.iter_mut()) {
            // dB/dp - (dA/dp) X over the nonzero entries (for each (i, j) the
            // terms in increasing l, as the dense product), then dX = A^-1
            // of it with the same factors.
            dx.fill(Complex::new(0.0, 0.0));
            for &(i, j, kr, cr) in &d.input {
                dx[(i, j)] = Complex::new(kr, w * cr);
            }
            for &(i, l, dk, dm, dc) in &d.dynamic {
                let da = Complex::new(dk - w * w * dm, w * dc);
                for j in 0..nc {
                    dx[(i, j)] -= da * x[(l, j)];
                }
            }
            *ok = solver.solve_more(dx);
        }
        let weight = grid.weights[k];
        for o in 0..outputs.len() {
            let scale = weight * if o == 0 { grid.wk_squared[k] } else { 1.0 };
            sums[o] += scale * spectrum.psd(solver.row(o));
            for ((dx, ok), dsum) in dxs.iter().zip(&solved).zip(dsums.iter_mut()) {
                if *ok {
                    solver.linear_row_into(o, dx, &mut drow);
                    dsum[o] += scale * spectrum.psd_derivative(&drow);
                }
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
