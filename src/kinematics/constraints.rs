//! The constraint equations of one corner and their analytic Jacobians.
//!
//! Each link i (wishbone leg, tie rod, pushrod, drop link) keeps its static
//! length: g_i(q, u) = |A_i - B_i| - l_i = 0, with A_i, B_i points on two
//! bodies (chassis, upright, rocker, lever, steering rack). A driver fixes
//! the wheel travel: g_d = c_z - c0_z - z = 0. Inputs u = (z, s): wheel
//! travel at the wheel centre [m] and rack travel [m] (rack moving +y).
//!
//! Derivatives: with e_i = (A_i - B_i) / |A_i - B_i|,
//! dg_i = e_i . (dA_i - dB_i), where a point moves as (see `state.rs`)
//! - upright: dP = dc + dw x (P - c) = dc - [P - c]x dw,
//! - rocker:  dX = a x (X - p) dphi,
//! - lever:   dY = y x (Y - p_l) dpsi,
//! - rack:    dT = y ds.
//!
//! The Jacobian G_q (n x n, n = 7 or 8 with a lever) drives Newton and the
//! implicit-function derivatives; its transpose carries the link forces in
//! `loads.rs`.

use nalgebra::{DMatrix, DVector, Matrix3xX};

use super::geometry::{CornerGeometry, V3};
use super::state::CornerState;

/// A body a link end sits on, with the end's static position [m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum End {
    /// On the chassis (fixed).
    Chassis(V3),
    /// On the upright.
    Upright(V3),
    /// On the rocker.
    Rocker(V3),
    /// On the lever (roll element or anti-roll bar arm).
    Lever(V3),
    /// On the steering rack (moves with the rack travel in y).
    Rack(V3),
}

/// A link of constant length between two ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Link {
    /// Name used in member-load reports.
    pub name: &'static str,
    /// One end of the link.
    pub a: End,
    /// The other end of the link.
    pub b: End,
    /// Static length [m].
    pub length: f64,
}

/// The inputs of a corner position: wheel travel and rack travel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inputs {
    /// Wheel-centre vertical travel from static, bump positive [m].
    pub travel: f64,
    /// Steering-rack travel, +y [m].
    pub rack: f64,
}

/// A corner's links and unknown count.
#[derive(Debug, Clone, PartialEq)]
pub struct Constraints {
    /// The corner's static hardpoints.
    pub geometry: CornerGeometry,
    /// The constant-length links, in Jacobian row order.
    pub links: Vec<Link>,
    /// Number of unknowns (7, or 8 with a lever).
    pub unknowns: usize,
}

impl Constraints {
    /// The links of a corner at its static lengths.
    pub fn of(g: &CornerGeometry) -> Self {
        let mut ends = vec![
            ("lower_front_leg", End::Upright(g.lower_outer), End::Chassis(g.lower_front)),
            ("lower_rear_leg", End::Upright(g.lower_outer), End::Chassis(g.lower_rear)),
            ("upper_front_leg", End::Upright(g.upper_outer), End::Chassis(g.upper_front)),
            ("upper_rear_leg", End::Upright(g.upper_outer), End::Chassis(g.upper_rear)),
            ("tie_rod", End::Upright(g.tie_rod_outer), End::Rack(g.tie_rod_inner)),
            ("pushrod", End::Upright(g.pushrod_outer), End::Rocker(g.pushrod_inner)),
        ];
        if let Some(l) = &g.lever {
            ends.push(("drop_link", End::Rocker(l.drop_link_rocker), End::Lever(l.arm)));
        }
        let design = CornerState::design(g);
        let inputs = Inputs::default();
        let links = ends
            .into_iter()
            .map(|(name, a, b)| {
                let length = (position(g, &design, inputs, a) - position(g, &design, inputs, b)).norm();
                Link { name, a, b, length }
            })
            .collect::<Vec<_>>();
        let unknowns = if g.lever.is_some() { 8 } else { 7 };
        Constraints { geometry: *g, links, unknowns }
    }

    /// Residual g(q, u): link length errors [m], then the driver [m].
    pub fn residual(&self, q: &CornerState, u: Inputs) -> DVector<f64> {
        let g = &self.geometry;
        let mut r = DVector::zeros(self.unknowns);
        for (i, link) in self.links.iter().enumerate() {
            r[i] = (position(g, q, u, link.a) - position(g, q, u, link.b)).norm() - link.length;
        }
        r[self.unknowns - 1] = q.wheel_centre.z - g.wheel_centre.z - u.travel;
        r
    }

    /// Unit vector from end b to end a of each link [-].
    pub fn directions(&self, q: &CornerState, u: Inputs) -> Vec<V3> {
        let g = &self.geometry;
        self.links.iter().map(|l| (position(g, q, u, l.a) - position(g, q, u, l.b)).normalize()).collect()
    }

    /// The link rows of G_q: e_i . (dA - dB) / dq, one per link (n columns).
    pub fn link_jacobian(&self, q: &CornerState, u: Inputs) -> DMatrix<f64> {
        let g = &self.geometry;
        let n = self.unknowns;
        let mut j = DMatrix::zeros(self.links.len(), n);
        for (i, (link, e)) in self.links.iter().zip(self.directions(q, u)).enumerate() {
            let d = point_jacobian(g, q, link.a, n) - point_jacobian(g, q, link.b, n);
            let row = e.transpose() * d;
            j.row_mut(i).copy_from(&row);
        }
        j
    }

    /// G_q: the link rows and the driver row (d c_z) [n x n].
    pub fn jacobian(&self, q: &CornerState, u: Inputs) -> DMatrix<f64> {
        let n = self.unknowns;
        let mut j = DMatrix::zeros(n, n);
        j.rows_mut(0, self.links.len()).copy_from(&self.link_jacobian(q, u));
        j[(n - 1, 2)] = 1.0;
        j
    }

    /// G_u: derivatives of the residual with respect to (travel, rack) [n x 2].
    pub fn input_jacobian(&self, q: &CornerState, u: Inputs) -> DMatrix<f64> {
        let n = self.unknowns;
        let mut j = DMatrix::zeros(n, 2);
        for (i, (link, e)) in self.links.iter().zip(self.directions(q, u)).enumerate() {
            let rack = |end: End| if matches!(end, End::Rack(_)) { e.y } else { 0.0 };
            j[(i, 1)] = rack(link.a) - rack(link.b);
        }
        j[(n - 1, 0)] = -1.0;
        j
    }
}

/// Where a link end is now [m].
pub fn position(g: &CornerGeometry, q: &CornerState, u: Inputs, end: End) -> V3 {
    match end {
        End::Chassis(p) => p,
        End::Upright(p) => q.upright(g, p),
        End::Rocker(p) => q.rocker(g, p),
        End::Lever(p) => q.lever(lever_axis(g), p),
        End::Rack(p) => p + V3::y() * u.rack,
    }
}

fn lever_axis(g: &CornerGeometry) -> V3 {
    g.lever.map_or(V3::zeros(), |l| l.axis_point)
}

/// d(end position)/dq [3 x n].
pub fn point_jacobian(g: &CornerGeometry, q: &CornerState, end: End, n: usize) -> Matrix3xX<f64> {
    let mut j = Matrix3xX::zeros(n);
    match end {
        End::Chassis(_) | End::Rack(_) => {}
        End::Upright(p) => {
            let r = q.upright(g, p) - q.wheel_centre;
            j.fixed_columns_mut::<3>(0).copy_from(&nalgebra::Matrix3::identity());
            j.fixed_columns_mut::<3>(3).copy_from(&(-r.cross_matrix()));
        }
        End::Rocker(p) => {
            let x = q.rocker(g, p);
            j.column_mut(6).copy_from(&g.rocker_axis.cross(&(x - g.rocker_pivot)));
        }
        End::Lever(p) => {
            let axis = lever_axis(g);
            let y = q.lever(axis, p);
            j.column_mut(7).copy_from(&V3::y().cross(&(y - axis)));
        }
    }
    j
}
