//! The displacement response of one model frequency by frequency, with its
//! buffers reused: the inner loop of the spectral RMS
//! (`dynamics::spectral`) and of its analytic gradient
//! (`optimise::spectral_gradient`).
//!
//! At angular frequency omega the dynamic stiffness A = K - omega^2 M +
//! i omega C is factorised once, X = A^-1 B with B = K_r + i omega C_r
//! (`dynamics::frf`), and every output's FRF row h = s(omega) (c . X +
//! direct) is formed from its [`OutputMap`]. The same factors solve further
//! right-hand sides (the gradient's A dX/dp = dB/dp - (dA/dp) X).
//!
//! The factorisation is Gaussian elimination with partial pivoting, PA = LU
//! (Golub & Van Loan, "Matrix Computations", 4th ed., algorithms 3.4.1 and
//! 3.1.1-2, the unblocked LAPACK getrf/getrs), pivoting on the largest
//! |Re| + |Im| as BLAS izamax does. It is written out here, in place in a
//! buffer kept from frequency to frequency, because a ride model is 2 to 7
//! DOFs and a study runs it at 1,200 frequencies per point: nalgebra's
//! general LU spends more on its generic set-up and its allocation per call
//! than on the arithmetic at this size.

use nalgebra::{Complex, DMatrix};

use super::frf::{Output, OutputMap};
use super::model::RideModel;

/// Per-frequency solves of one model for a fixed list of outputs.
pub(crate) struct FrequencySolver<'m> {
    model: &'m RideModel,
    /// Road-input stiffness and damping K_r, C_r (n x inputs).
    input_stiffness: DMatrix<f64>,
    input_damping: DMatrix<f64>,
    /// The outputs' maps; `None` for an output the model does not have.
    maps: Vec<Option<OutputMap>>,
    /// Dynamic stiffness at the current frequency, factorised in place:
    /// L below the diagonal (unit diagonal implied), U on and above it,
    /// column-major (n x n).
    lu: Vec<Complex<f64>>,
    /// Row interchanged with row k at step k of the elimination.
    pivots: Vec<usize>,
    /// 1 / U_kk.
    inverse_diagonal: Vec<Complex<f64>>,
    /// Whether `lu` holds the factors of a non-singular A.
    factorised: bool,
    /// X at the current frequency (n x inputs).
    x: DMatrix<Complex<f64>>,
    /// FRF rows, output-major (outputs x inputs).
    rows: Vec<Complex<f64>>,
    /// Angular frequency of the current solve [rad/s].
    w: f64,
}

impl<'m> FrequencySolver<'m> {
    /// A solver of `model` for `outputs`.
    pub(crate) fn new(model: &'m RideModel, outputs: &[Output]) -> FrequencySolver<'m> {
        let (n, m) = (model.n(), model.corners.len());
        FrequencySolver {
            model,
            input_stiffness: model.input_stiffness(),
            input_damping: model.input_damping(),
            maps: outputs.iter().map(|&o| OutputMap::of(model, o)).collect(),
            lu: vec![Complex::new(0.0, 0.0); n * n],
            pivots: vec![0; n],
            inverse_diagonal: vec![Complex::new(0.0, 0.0); n],
            factorised: false,
            x: DMatrix::zeros(n, m),
            rows: vec![Complex::new(0.0, 0.0); outputs.len() * m],
            w: 0.0,
        }
    }

    /// Solve at `frequency` [Hz]: factorise A, form X and every output row.
    /// `false` if A is singular there (an undamped resonance hit exactly).
    pub(crate) fn solve(&mut self, frequency: f64) -> bool {
        let w = 2.0 * std::f64::consts::PI * frequency;
        self.w = w;
        let model = self.model;
        for (a, ((k, m), c)) in
            self.lu.iter_mut().zip(model.stiffness.iter().zip(model.mass.iter()).zip(model.damping.iter()))
        {
            *a = Complex::new(k - w * w * m, w * c);
        }
        for (x, (k, c)) in self.x.iter_mut().zip(self.input_stiffness.iter().zip(self.input_damping.iter())) {
            *x = Complex::new(*k, w * c);
        }
        self.factorised = self.factorise();
        if !self.factorised {
            return false;
        }
        let n = model.n();
        let mut x = std::mem::take(&mut self.x);
        for column in x.as_mut_slice().chunks_mut(n) {
            self.substitute(column);
        }
        self.x = x;
        let inputs = model.corners.len();
        for (map, row) in self.maps.iter().zip(self.rows.chunks_mut(inputs)) {
            match map {
                Some(map) => map.row_into(w, &self.x, row),
                None => row.fill(Complex::new(0.0, 0.0)),
            }
        }
        true
    }

    /// FRF row of output `o` (index into the solver's outputs) at the
    /// current frequency, one entry per input.
    pub(crate) fn row(&self, o: usize) -> &[Complex<f64>] {
        let m = self.model.corners.len();
        &self.rows[o * m..(o + 1) * m]
    }

    /// Whether output `o` exists in the model.
    pub(crate) fn has_output(&self, o: usize) -> bool {
        self.maps[o].is_some()
    }

    /// X at the current frequency (n x inputs).
    pub(crate) fn displacement(&self) -> &DMatrix<Complex<f64>> {
        &self.x
    }

    /// Angular frequency of the current solve [rad/s].
    pub(crate) fn angular_frequency(&self) -> f64 {
        self.w
    }

    /// Overwrite `rhs` with A^-1 rhs using the current factors; `false`
    /// without a successful [`FrequencySolver::solve`].
    pub(crate) fn solve_more(&self, rhs: &mut DMatrix<Complex<f64>>) -> bool {
        if !self.factorised {
            return false;
        }
        for column in rhs.as_mut_slice().chunks_mut(self.model.n()) {
            self.substitute(column);
        }
        true
    }

    /// PA = LU in place in `lu`; `false` if a pivot column is exactly zero
    /// (A singular).
    fn factorise(&mut self) -> bool {
        let n = self.model.n();
        let a = &mut self.lu;
        let magnitude = |z: Complex<f64>| z.re.abs() + z.im.abs();
        for k in 0..n {
            let (mut p, mut largest) = (k, magnitude(a[k + k * n]));
            for i in k + 1..n {
                let v = magnitude(a[i + k * n]);
                if v > largest {
                    (p, largest) = (i, v);
                }
            }
            if largest == 0.0 || !largest.is_finite() {
                return false;
            }
            self.pivots[k] = p;
            if p != k {
                for j in 0..n {
                    a.swap(k + j * n, p + j * n);
                }
            }
            let inverse = Complex::new(1.0, 0.0) / a[k + k * n];
            self.inverse_diagonal[k] = inverse;
            // Column k below the diagonal becomes L's multipliers; each
            // later column j loses multiplier x its row-k entry (slices, so
            // the inner loops run without bounds checks).
            let (done, rest) = a.split_at_mut((k + 1) * n);
            let multipliers = &mut done[k * n + k + 1..];
            for l in multipliers.iter_mut() {
                *l *= inverse;
            }
            for column in rest.chunks_exact_mut(n) {
                let akj = column[k];
                if akj.re == 0.0 && akj.im == 0.0 {
                    continue;
                }
                for (aij, lik) in column[k + 1..].iter_mut().zip(multipliers.iter()) {
                    *aij -= lik * akj;
                }
            }
        }
        true
    }

    /// b := A^-1 b for one column `b` with the factors: the row
    /// interchanges, then L y = P b forward and U x = y backward.
    fn substitute(&self, b: &mut [Complex<f64>]) {
        let n = b.len();
        let a = &self.lu;
        for (k, &p) in self.pivots.iter().enumerate() {
            b.swap(k, p);
        }
        for (k, column) in a.chunks_exact(n).enumerate() {
            let bk = b[k];
            if bk.re == 0.0 && bk.im == 0.0 {
                continue;
            }
            for (bi, lik) in b[k + 1..].iter_mut().zip(&column[k + 1..]) {
                *bi -= lik * bk;
            }
        }
        for (k, column) in a.chunks_exact(n).enumerate().rev() {
            b[k] *= self.inverse_diagonal[k];
            let bk = b[k];
            for (bi, uik) in b[..k].iter_mut().zip(&column[..k]) {
                *bi -= uik * bk;
            }
        }
    }

    /// The linear part of output `o`'s map applied to `dx` into `row`
    /// (dh for a derivative dX); zeros for an output the model lacks.
    pub(crate) fn linear_row_into(&self, o: usize, dx: &DMatrix<Complex<f64>>, row: &mut [Complex<f64>]) {
        match &self.maps[o] {
            Some(map) => map.linear_row_into(self.w, dx, row),
            None => row.fill(Complex::new(0.0, 0.0)),
        }
    }
}
