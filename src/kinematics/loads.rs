//! Member loads by statics through the same Jacobian as the position
//! analysis (principle of virtual work).
//!
//! A contact-patch force F acts on the upright; its generalised force is
//! Q = [F; (CP - c) x F; 0; 0] (work conjugate to the Newton increments
//! (dc, dw, dphi, dpsi)). The links and a lock of the rocker (the spring
//! elements' reaction, taken as a torque about the rocker axis) make the
//! structure statically determinate: with A the matrix of the link rows of
//! G_q plus the lock row dphi, equilibrium is Q + A^T lambda = 0. A link in
//! tension f pulls its ends together, which is the generalised force
//! -f grad g_i, so f_i = -lambda_i; the lock's multiplier is the torque the
//! springs put on the rocker. The lever turns freely (its drop link carries
//! no load from one corner alone: the bar's share depends on the other
//! wheel).
//!
//! Jacking force: the vertical force on the body not carried by the spring
//! path, F_jack = F_z - W with W = -T dphi/dz the rocker torque referred to
//! the wheel (virtual work). For a lateral force it is the familiar
//! F_y tan(angle of the patch-to-IC line).

use nalgebra::{DMatrix, DVector};

use super::axle::AxlePosition;
use super::constraints::Constraints;
use super::geometry::V3;

/// Axial force of one member.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MemberLoad {
    /// Member name, as in `Link::name`.
    pub member: &'static str,
    /// Axial force, tension positive [N].
    pub force: f64,
}

/// Statics of one corner under a contact-patch force.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CornerLoads {
    /// Contact-patch force (F_x, F_y, F_z), body axes [N].
    pub patch_force: [f64; 3],
    /// Axial force of each link, in the corner's link order.
    pub members: Vec<MemberLoad>,
    /// Torque the spring elements put on the rocker, about its axis [N m].
    pub rocker_torque: f64,
    /// Corner spring force, compression positive [N] (corner layout).
    pub spring_force: Option<f64>,
    /// Vertical force on the body not carried by the springs, up positive [N].
    pub jacking_force: f64,
}

/// Why the statics cannot be solved.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("the linkage is singular at this position: member loads are unbounded (a toggle)")]
pub struct SingularStatics;

/// Loads of corner `i` of `p` for a contact-patch force `f` [N].
pub fn corner_loads(c: &Constraints, p: &AxlePosition, i: usize, f: V3) -> Result<CornerLoads, SingularStatics> {
    let cp = p.corners[i].contact_patch(&c.geometry);
    loads_at(c, p, i, f, cp)
}

/// Loads of corner `i` for a force `f` [N] applied at the upright point now at `at` [m].
pub fn loads_at(c: &Constraints, p: &AxlePosition, i: usize, f: V3, at: V3) -> Result<CornerLoads, SingularStatics> {
    let q = &p.corners[i];
    let u = p.inputs[i];
    let g = &c.geometry;
    let n = c.unknowns;
    let cp = at;
    let mut generalised = DVector::zeros(n);
    generalised.fixed_rows_mut::<3>(0).copy_from(&f);
    generalised.fixed_rows_mut::<3>(3).copy_from(&(cp - q.wheel_centre).cross(&f));
    let mut a = DMatrix::zeros(n, n);
    let links = c.link_jacobian(q, u);
    a.rows_mut(0, c.links.len()).copy_from(&links);
    a[(c.links.len(), 6)] = 1.0;
    let lambda = a.transpose().lu().solve(&(-generalised)).ok_or(SingularStatics)?;
    let members: Vec<MemberLoad> =
        c.links.iter().enumerate().map(|(k, l)| MemberLoad { member: l.name, force: -lambda[k] }).collect();
    let torque = lambda[c.links.len()];
    let rate = p.velocities[i][0].rocker;
    let jacking_force = f.z + torque * rate;
    let spring_force = g.spring_chassis.map(|chassis| {
        let s = q.rocker(g, g.spring_rocker);
        let e = (s - chassis).normalize();
        torque / e.dot(&g.rocker_axis.cross(&(s - g.rocker_pivot)))
    });
    Ok(CornerLoads { patch_force: [f.x, f.y, f.z], members, rocker_torque: torque, spring_force, jacking_force })
}
