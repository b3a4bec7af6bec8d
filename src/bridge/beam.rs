//! Euler–Bernoulli beam by Hermite cubic finite elements, simply supported
//! (thesis section 2.2.2, eqs. 2.66–2.83 as corrected in `docs/thesis-corrections.md`).
//!
//! Element of length h, local coordinate xi in [-1, 1] with
//! x = x_A + (h/2)(1 + xi) (eq. 2.66), DOFs [u_A, theta_A, u_B, theta_B]
//! (eq. 2.69) and the Hermite shape functions (eqs. 2.72–2.75, the rotation
//! ones with the h/8 factor the thesis drops, thesis-corrections 2.73/2.75):
//!
//! ```text
//! N1 = (2 - 3 xi + xi^3) / 4          N2 = (h/8)(1 - xi - xi^2 + xi^3)
//! N3 = (2 + 3 xi - xi^3) / 4          N4 = (h/8)(-1 - xi + xi^2 + xi^3)
//! ```
//!
//! Consistent mass and stiffness (eqs. 2.78–2.81; the mass carries m h / 420,
//! thesis-corrections 2.80), m = rho A:
//!
//! ```text
//! M_e = (m h / 420) [156 22h 54 -13h; 22h 4h^2 13h -3h^2; 54 13h 156 -22h; -13h -3h^2 -22h 4h^2]
//! K_e = (EI / h^3)  [12 6h -12 6h; 6h 4h^2 -6h 2h^2; -12 -6h 12 -6h; 6h 2h^2 -6h 4h^2]
//! ```
//!
//! A point load Q at xi_a loads the element by Q N(xi_a) (eq. 2.83); a
//! uniform load q by the consistent vector q [h/2, h^2/12, h/2, -h^2/12].
//! Simple supports: the translations of the first and last node are
//! removed (u = 0); rotations are free (zero moment is the natural
//! boundary condition of eq. 2.55). Free DOFs keep the global order
//! u_0.. with the two support translations skipped. Vertical displacement
//! is positive upward.

use nalgebra::{DMatrix, DVector, Matrix4};

use super::BridgeError;
use crate::units::short_number;

/// A uniform simply supported beam and its mesh.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Beam {
    /// Span between the supports [m].
    pub length: f64,
    /// Flexural rigidity EI [N m^2].
    pub flexural_rigidity: f64,
    /// Mass per unit length rho A [kg/m].
    pub mass_per_length: f64,
    /// Number of equal elements [-].
    pub elements: usize,
}

/// Hermite shape functions N1..N4 at `xi` in [-1, 1] for element length `h` [m].
pub fn shape_functions(xi: f64, h: f64) -> [f64; 4] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    [
        (2.0 - 3.0 * xi + x3) / 4.0,
        h / 8.0 * (1.0 - xi - x2 + x3),
        (2.0 + 3.0 * xi - x3) / 4.0,
        h / 8.0 * (-1.0 - xi + x2 + x3),
    ]
}

/// Slopes dN/dx of the shape functions at `xi` (dx = (h/2) dxi) [1/m, -].
pub fn shape_slopes(xi: f64, h: f64) -> [f64; 4] {
    let x2 = xi * xi;
    let d = [
        (-3.0 + 3.0 * x2) / 4.0,
        h / 8.0 * (-1.0 - 2.0 * xi + 3.0 * x2),
        (3.0 - 3.0 * x2) / 4.0,
        h / 8.0 * (-1.0 + 2.0 * xi + 3.0 * x2),
    ];
    d.map(|v| v * 2.0 / h)
}

/// Consistent element mass matrix (thesis corrections, eq. 2.80) [kg, kg m, kg m^2].
pub fn element_mass(mass_per_length: f64, h: f64) -> Matrix4<f64> {
    let (h2, s) = (h * h, mass_per_length * h / 420.0);
    Matrix4::new(
        156.0,
        22.0 * h,
        54.0,
        -13.0 * h, //
        22.0 * h,
        4.0 * h2,
        13.0 * h,
        -3.0 * h2, //
        54.0,
        13.0 * h,
        156.0,
        -22.0 * h, //
        -13.0 * h,
        -3.0 * h2,
        -22.0 * h,
        4.0 * h2,
    ) * s
}

/// Element stiffness matrix (eq. 2.81) [N/m, N, N m].
pub fn element_stiffness(flexural_rigidity: f64, h: f64) -> Matrix4<f64> {
    let (h2, s) = (h * h, flexural_rigidity / (h * h * h));
    Matrix4::new(
        12.0,
        6.0 * h,
        -12.0,
        6.0 * h, //
        6.0 * h,
        4.0 * h2,
        -6.0 * h,
        2.0 * h2, //
        -12.0,
        -6.0 * h,
        12.0,
        -6.0 * h, //
        6.0 * h,
        2.0 * h2,
        -6.0 * h,
        4.0 * h2,
    ) * s
}

/// Where a point of the span sits in the mesh: the free-DOF index of each
/// of its element's four DOFs (None for a support translation) and the
/// shape functions and their slopes there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointShape {
    /// Free-DOF index of [u_A, theta_A, u_B, theta_B] (None: constrained).
    pub dofs: [Option<usize>; 4],
    /// N1..N4 at the point [-, m, -, m].
    pub n: [f64; 4],
    /// dN/dx at the point [1/m, -, 1/m, -].
    pub slope: [f64; 4],
}

impl PointShape {
    /// N^T q: displacement [m] (or velocity, acceleration) at the point from free-DOF values `q`.
    pub fn value(&self, q: &[f64]) -> f64 {
        self.dofs.iter().zip(&self.n).filter_map(|(d, n)| d.map(|i| n * q[i])).sum()
    }

    /// (dN/dx)^T q: slope [-] at the point from free-DOF values `q`.
    pub fn slope_value(&self, q: &[f64]) -> f64 {
        self.dofs.iter().zip(&self.slope).filter_map(|(d, s)| d.map(|i| s * q[i])).sum()
    }
}

/// The assembled beam: mass and stiffness on the free DOFs.
#[derive(Debug, Clone, PartialEq)]
pub struct BeamMatrices {
    /// The beam the matrices were assembled from.
    pub beam: Beam,
    /// Mass matrix on the free DOFs [kg, kg m, kg m^2].
    pub mass: DMatrix<f64>,
    /// Stiffness matrix on the free DOFs [N/m, N, N m].
    pub stiffness: DMatrix<f64>,
}

/// The allowed span [m]: 1 m (a culvert deck) to 10 km, five times the
/// longest bridge span built (Akashi Kaikyo, 1991 m). Outside it the mesh's
/// h^2 and h^3 terms under- or overflow and the matrices turn singular.
pub const LENGTH_RANGE: (f64, f64) = (1.0, 1e4);
/// The allowed flexural rigidity [N m^2]: 1e3 (a timber plank) to 1e21, a
/// hundred million times a large box girder's 1e13, so that the rigid-deck
/// limit (1e20, `tests/models/bridge.rs`) stays allowed.
pub const FLEXURAL_RIGIDITY_RANGE: (f64, f64) = (1e3, 1e21);
/// The allowed mass per length [kg/m]: 1 (a light footbridge plank) to 1e6,
/// twenty times the heaviest concrete decks' 5e4.
pub const MASS_PER_LENGTH_RANGE: (f64, f64) = (1.0, 1e6);

impl Beam {
    /// A checked beam: span, EI and mass within [`LENGTH_RANGE`],
    /// [`FLEXURAL_RIGIDITY_RANGE`] and [`MASS_PER_LENGTH_RANGE`], 2 to 2000 elements.
    pub fn new(
        length: f64,
        flexural_rigidity: f64,
        mass_per_length: f64,
        elements: usize,
    ) -> Result<Beam, BridgeError> {
        for (name, value, unit, (low, high)) in [
            ("bridge.length", length, "m", LENGTH_RANGE),
            ("bridge.flexural_rigidity", flexural_rigidity, "N m^2", FLEXURAL_RIGIDITY_RANGE),
            ("bridge.mass_per_length", mass_per_length, "kg/m", MASS_PER_LENGTH_RANGE),
        ] {
            if !(value >= low && value <= high) {
                let (low, high) = (short_number(low), short_number(high));
                return Err(BridgeError::InvalidParameter {
                    name,
                    value,
                    allowed: format!("allowed {low} {unit} to {high} {unit} (a real bridge deck)"),
                });
            }
        }
        if !(2..=2000).contains(&elements) {
            return Err(BridgeError::InvalidParameter {
                name: "bridge.elements",
                value: elements as f64,
                allowed: "2 to 2000 elements".into(),
            });
        }
        Ok(Beam { length, flexural_rigidity, mass_per_length, elements })
    }

    /// Element length h [m].
    pub fn element_length(&self) -> f64 {
        self.length / self.elements as f64
    }

    /// Number of free DOFs: 2 (N + 1) - 2.
    pub fn free_dofs(&self) -> usize {
        2 * self.elements
    }

    /// Free-DOF index of global DOF `g` (0 = u_0, 1 = theta_0, ...), None for a support translation.
    fn free_index(&self, g: usize) -> Option<usize> {
        let last = 2 * self.elements;
        if g == 0 || g == last {
            None
        } else if g < last {
            Some(g - 1)
        } else {
            Some(g - 2)
        }
    }

    /// Assemble the global mass and stiffness matrices on the free DOFs.
    pub fn assemble(&self) -> BeamMatrices {
        let n = self.free_dofs();
        let h = self.element_length();
        let (me, ke) = (element_mass(self.mass_per_length, h), element_stiffness(self.flexural_rigidity, h));
        let mut mass = DMatrix::zeros(n, n);
        let mut stiffness = DMatrix::zeros(n, n);
        for e in 0..self.elements {
            let dofs: [Option<usize>; 4] = std::array::from_fn(|k| self.free_index(2 * e + k));
            for (a, da) in dofs.iter().enumerate() {
                for (b, db) in dofs.iter().enumerate() {
                    if let (Some(i), Some(j)) = (da, db) {
                        mass[(*i, *j)] += me[(a, b)];
                        stiffness[(*i, *j)] += ke[(a, b)];
                    }
                }
            }
        }
        BeamMatrices { beam: *self, mass, stiffness }
    }

    /// Shape of the point at `x` [m] from the left support; None off the span.
    pub fn point(&self, x: f64) -> Option<PointShape> {
        if !(0.0..=self.length).contains(&x) {
            return None;
        }
        let h = self.element_length();
        let e = ((x / h).floor() as usize).min(self.elements - 1);
        let xi = ((x - e as f64 * h) * 2.0 / h - 1.0).clamp(-1.0, 1.0);
        Some(PointShape {
            dofs: std::array::from_fn(|k| self.free_index(2 * e + k)),
            n: shape_functions(xi, h),
            slope: shape_slopes(xi, h),
        })
    }
}

impl BeamMatrices {
    /// Consistent load vector of a uniform load `q` [N/m] (positive upward) [N, N m].
    pub fn uniform_load(&self, q: f64) -> DVector<f64> {
        let beam = &self.beam;
        let h = beam.element_length();
        let fe = [q * h / 2.0, q * h * h / 12.0, q * h / 2.0, -q * h * h / 12.0];
        let mut f = DVector::zeros(beam.free_dofs());
        for e in 0..beam.elements {
            for (k, v) in fe.iter().enumerate() {
                if let Some(i) = beam.free_index(2 * e + k) {
                    f[i] += v;
                }
            }
        }
        f
    }

    /// Load vector of a point force `force` [N] (positive upward) at `x` [m] (eq. 2.83).
    pub fn point_load(&self, x: f64, force: f64) -> DVector<f64> {
        let mut f = DVector::zeros(self.beam.free_dofs());
        if let Some(p) = self.beam.point(x) {
            for (d, n) in p.dofs.iter().zip(&p.n) {
                if let Some(i) = d {
                    f[*i] += force * n;
                }
            }
        }
        f
    }

    /// Static displacement K^-1 f [m, rad].
    pub fn static_response(&self, load: &DVector<f64>) -> Option<DVector<f64>> {
        self.stiffness.clone().cholesky().map(|c| c.solve(load))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn beam() -> Beam {
        Beam::new(30.0, 2.5e12, 5000.0, 20).unwrap()
    }

    /// Errata 2.73/2.75: at the nodes N1, N3 are 1/0 and the slope of the
    /// rotation functions is 1 (so theta is really dw/dx).
    #[test]
    fn shape_functions_interpolate_nodal_values_and_slopes() {
        let h = 0.7;
        let a = shape_functions(-1.0, h);
        let b = shape_functions(1.0, h);
        assert_eq!((a[0], a[2], b[0], b[2]), (1.0, 0.0, 0.0, 1.0));
        assert!(a[1].abs() < 1e-15 && a[3].abs() < 1e-15 && b[1].abs() < 1e-15 && b[3].abs() < 1e-15);
        let (sa, sb) = (shape_slopes(-1.0, h), shape_slopes(1.0, h));
        assert!((sa[1] - 1.0).abs() < 1e-14 && (sb[3] - 1.0).abs() < 1e-14);
        assert!(sa[3].abs() < 1e-14 && sb[1].abs() < 1e-14 && sa[0].abs() < 1e-14 && sb[2].abs() < 1e-14);
        // Slopes are the derivative of the functions: central difference.
        let (xi, d) = (0.3, 1e-6);
        let (p, m, s) = (shape_functions(xi + d, h), shape_functions(xi - d, h), shape_slopes(xi, h));
        for k in 0..4 {
            assert!(((p[k] - m[k]) / (2.0 * d) * 2.0 / h - s[k]).abs() < 1e-8);
        }
    }

    /// Errata 2.80: the element mass of a rigid translation is m h; the
    /// element mass equals the Gauss quadrature of m N^T N (h/2) (eq. 2.78)
    /// and the stiffness that of EI N''^T N'' (h/2) (eq. 2.79).
    #[test]
    fn element_matrices_equal_their_integrals() {
        let (m, ei, h) = (5000.0, 2.5e12, 0.8);
        let me = element_mass(m, h);
        let t = nalgebra::Vector4::new(1.0, 0.0, 1.0, 0.0);
        assert!(((t.transpose() * me * t)[0] - m * h).abs() < 1e-9 * m * h);
        // 4-point Gauss–Legendre is exact for degree 7 (N N is degree 6).
        let g =
            [(-0.861_136_311_594_052_6, 0.347_854_845_137_453_9), (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1)];
        let points = [g[0], g[1], (-g[1].0, g[1].1), (-g[0].0, g[0].1)];
        let mut mq = Matrix4::zeros();
        let mut kq = Matrix4::zeros();
        for (xi, w) in points {
            let n = nalgebra::Vector4::from(shape_functions(xi, h));
            // N'' = d2N/dxi2 (2/h)^2.
            let dd =
                nalgebra::Vector4::new(1.5 * xi, h / 8.0 * (-2.0 + 6.0 * xi), -1.5 * xi, h / 8.0 * (2.0 + 6.0 * xi))
                    * (4.0 / (h * h));
            mq += n * n.transpose() * (m * h / 2.0 * w);
            kq += dd * dd.transpose() * (ei * h / 2.0 * w);
        }
        assert!((mq - me).amax() < 1e-10 * me.amax());
        let ke = element_stiffness(ei, h);
        assert!((kq - ke).amax() < 1e-10 * ke.amax());
    }

    /// Static midspan deflection under a midspan point load: P L^3 / (48 EI).
    /// Hermite cubics are exact for a point load at a node (the exact
    /// deflection is cubic between loads), so only round-off remains.
    #[test]
    fn static_midspan_deflection_is_pl3_over_48ei() {
        let b = beam();
        let m = b.assemble();
        let p = -100e3;
        let u = m.static_response(&m.point_load(15.0, p)).unwrap();
        let mid = b.point(15.0).unwrap().value(u.as_slice());
        let exact = p * 30f64.powi(3) / (48.0 * 2.5e12);
        assert!((mid - exact).abs() < 1e-9 * exact.abs(), "{mid} vs {exact}");
        // Uniform load: 5 q L^4 / (384 EI), also exact at the nodes.
        let q = -5000.0 * 9.80665;
        let u = m.static_response(&m.uniform_load(q)).unwrap();
        let mid = b.point(15.0).unwrap().value(u.as_slice());
        let exact = 5.0 * q * 30f64.powi(4) / (384.0 * 2.5e12);
        assert!((mid - exact).abs() < 1e-9 * exact.abs(), "{mid} vs {exact}");
    }

    /// Errata 2.83: a point load at a node loads only that node's translation.
    #[test]
    fn nodal_point_load_loads_only_the_node() {
        let b = beam();
        let f = b.assemble().point_load(3.0 * b.element_length(), 1.0);
        let node_u = b.free_index(6).unwrap();
        for i in 0..f.len() {
            let expected = if i == node_u { 1.0 } else { 0.0 };
            assert!((f[i] - expected).abs() < 1e-14, "dof {i}: {}", f[i]);
        }
        assert!(b.point(-0.1).is_none() && b.point(30.1).is_none());
    }

    #[test]
    fn matrices_are_symmetric_and_rejects_bad_beams() {
        let m = beam().assemble();
        assert!((&m.mass - m.mass.transpose()).amax() == 0.0);
        assert!((&m.stiffness - m.stiffness.transpose()).amax() == 0.0);
        assert!(Beam::new(-1.0, 1.0, 1.0, 10).is_err());
        assert!(Beam::new(1.0, f64::NAN, 1.0, 10).is_err());
        assert!(Beam::new(1.0, 1e3, 1.0, 1).is_err());
        // The ends of each range are allowed, just past them is refused.
        assert!(Beam::new(1.0, 1e3, 1.0, 2).is_ok() && Beam::new(1e4, 1e21, 1e6, 2000).is_ok());
        assert!(Beam::new(0.99, 1e12, 5e3, 10).is_err() && Beam::new(1.01e4, 1e12, 5e3, 10).is_err());
        assert!(Beam::new(30.0, 9e2, 5e3, 10).is_err() && Beam::new(30.0, 1.1e21, 5e3, 10).is_err());
        assert!(Beam::new(30.0, 1e12, 0.9, 10).is_err() && Beam::new(30.0, 1e12, 1.1e6, 10).is_err());
    }
}
