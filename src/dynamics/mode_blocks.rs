//! Left-right symmetry of the full-car model, used to split its modal
//! problems into a symmetric and an antisymmetric block.
//!
//! A setup describes one front and one rear axle, so the full car is
//! symmetric about its centre plane: the reflection P (heave, pitch kept;
//! roll negated; left and right wheels swapped) leaves M, C and K unchanged
//! (P^T A P = A), and every mode is either symmetric (P x = x) or
//! antisymmetric (P x = -x). In the orthonormal bases
//!
//!   symmetric:     heave, pitch, (fl + fr)/sqrt 2, (rl + rr)/sqrt 2
//!   antisymmetric: roll, (fl - fr)/sqrt 2, (rl - rr)/sqrt 2
//!
//! the matrices are block-diagonal, T^T A T = diag(A_s, A_a), and each block
//! is solved on its own. That is exact, and it fixes which modes are wheel
//! hop and which tramp independently of round-off, also where a hop and a
//! tramp frequency coincide (a degenerate pair, whose eigenvectors a solver
//! of the whole 7x7 problem may mix arbitrarily). A model that is not
//! symmetric (or not a full car) is one block with the identity basis.

use nalgebra::DMatrix;

use super::model::RideModel;

/// Left-right character of the modes of a block.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Parity {
    /// P x = x: heave, pitch, wheel hop.
    Symmetric,
    /// P x = -x: roll, wheel tramp.
    Antisymmetric,
    /// The model is not split (not a full car, or not symmetric).
    Unknown,
}

/// One block: DOF-space basis (n x n_b, orthonormal columns) and its parity.
#[derive(Debug, Clone)]
pub(crate) struct Block {
    /// Columns: the block's coordinates in the model's DOFs.
    pub basis: DMatrix<f64>,
    /// Parity of every mode of the block.
    pub parity: Parity,
}

impl Block {
    /// T^T A T.
    pub fn project(&self, a: &DMatrix<f64>) -> DMatrix<f64> {
        self.basis.transpose() * a * &self.basis
    }
}

const FULL_DOFS: [&str; 7] = ["heave", "pitch", "roll", "wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"];

/// The reflection P of the full car's DOFs.
fn reflection() -> DMatrix<f64> {
    let mut p = DMatrix::zeros(7, 7);
    p[(0, 0)] = 1.0;
    p[(1, 1)] = 1.0;
    p[(2, 2)] = -1.0;
    for (a, b) in [(3, 4), (5, 6)] {
        p[(a, b)] = 1.0;
        p[(b, a)] = 1.0;
    }
    p
}

/// Whether P^T A P = A to round-off (relative 1e-12 of the largest entry:
/// the matrices are assembled from the same per-axle numbers left and
/// right, so a symmetric car agrees to a few ulps).
fn invariant(p: &DMatrix<f64>, a: &DMatrix<f64>) -> bool {
    (p.transpose() * a * p - a).amax() <= 1e-12 * a.amax()
}

/// The blocks of `model`'s modal problems.
pub(crate) fn blocks(model: &RideModel) -> Vec<Block> {
    let n = model.n();
    let p = reflection();
    let symmetric = model.dofs == FULL_DOFS
        && invariant(&p, &model.mass)
        && invariant(&p, &model.damping)
        && invariant(&p, &model.stiffness);
    if !symmetric {
        return vec![Block { basis: DMatrix::identity(n, n), parity: Parity::Unknown }];
    }
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let mut s = DMatrix::zeros(7, 4);
    s[(0, 0)] = 1.0;
    s[(1, 1)] = 1.0;
    let mut a = DMatrix::zeros(7, 3);
    a[(2, 0)] = 1.0;
    for (col, (l, r)) in [(3, 4), (5, 6)].into_iter().enumerate() {
        s[(l, col + 2)] = h;
        s[(r, col + 2)] = h;
        a[(l, col + 1)] = h;
        a[(r, col + 1)] = -h;
    }
    vec![Block { basis: s, parity: Parity::Symmetric }, Block { basis: a, parity: Parity::Antisymmetric }]
}
