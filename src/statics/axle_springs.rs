//! How one axle's springs, bar (or roll element) and bump stops push its
//! two wheels at given wheel travels, with the adjusters applied.
//!
//! Every element e has a compression c_e(z) and an installation vector
//! g_e = dc_e/dz (compression per unit (left, right) wheel travel, bump
//! positive, as `ride::installation`). Its force is F_e = k_e c_e, or
//! k_e max(c_e, 0) for the one-sided ones (coil springs go loose, bump stops
//! only push), and by virtual work the suspension pushes wheel i down (and
//! the body up) with S_i = sum_e F_e g_e,i. The elastic tangent is
//! K = sum_e k_e g_e g_e^T over the elements that carry load
//! (`docs/statics.md`, "Equilibrium").
//!
//! Compressions:
//! - a coil spring (corner spring, decoupled heave spring): its perch
//!   preload p plus how much shorter the element is than at the hardpoints'
//!   design position, c = p + L_design - L(z);
//! - the bar or roll element: its travel (zero at the design position);
//! - a bump stop: c = z_i - gap (`bump_stop.gap`, the packers' included).
//!
//! With hardpoints the lengths and travels come from the kinematic solve of
//! the adjusted linkage (pushrod and toe-link lengths, camber shims); without
//! them from the typed motion ratios, linearly (c = p + g . z with the
//! installation vectors of `ride::installation`).

use nalgebra::{Matrix2, Vector2};

use super::adjuster::AXLE_NAMES;
use crate::kinematics::{AxleKinematics, AxlePosition, CornerState, End};
use crate::ride::{heave_element, roll_element};
use crate::setup::{Axle, ShimPoint, Suspension};

type V3 = nalgebra::Vector3<f64>;

/// One element's compression and installation at a position.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Element {
    rate: f64,
    compression: f64,
    installation: Vector2<f64>,
    one_sided: bool,
}

impl Element {
    fn force(&self) -> f64 {
        let c = if self.one_sided { self.compression.max(0.0) } else { self.compression };
        self.rate * c
    }

    fn carries_load(&self) -> bool {
        !self.one_sided || self.compression > 0.0
    }
}

/// The axle's forces at one pair of wheel travels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxleForces {
    /// Suspension force on each wheel, downward (on the body, upward) [N].
    pub wheel_force: [f64; 2],
    /// Elastic tangent dS/dz [N/m].
    pub stiffness: Matrix2<f64>,
    /// Force of each corner's spring (decoupled: the heave spring's, on both) [N].
    pub spring_force: [f64; 2],
    /// Compression of each corner's spring from free (decoupled: the heave spring's) [m].
    pub spring_compression: [f64; 2],
    /// Force of each bump stop at its wheel [N].
    pub bump_stop_force: [f64; 2],
    /// Each wheel's outboard spin axis in body axes, with hardpoints [-].
    pub spin_axis: Option<[V3; 2]>,
}

/// Where the geometry comes from.
#[derive(Debug, Clone)]
enum Geometry {
    /// The adjusted linkage, and each coil element's length at the
    /// hardpoints' design position [m] (corner springs left and right, or
    /// the heave element in both).
    Kinematic { axle: Box<AxleKinematics>, design_length: [f64; 2] },
    /// Typed motion ratios: coil and lever installation vectors.
    Linear { coil: [Vector2<f64>; 2], lever: Option<Vector2<f64>> },
}

/// One axle's suspension as the pad sees it.
#[derive(Debug, Clone)]
pub struct AxleSprings {
    index: usize,
    geometry: Geometry,
    decoupled: bool,
    coil_rate: f64,
    lever_rate: f64,
    /// Perch preload of each coil element (decoupled: the heave spring in both) [m].
    preload: [f64; 2],
    bump_stop: Option<(f64, f64)>,
}

/// Why an axle cannot be posed at some wheel travels.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{axle}: the linkage does not reach wheel travels {:.2} mm left, {:.2} mm right: {why}", travel[0] * 1e3, travel[1] * 1e3)]
pub struct Unposable {
    /// The axle (`front`, `rear`).
    pub axle: &'static str,
    /// The wheel travels asked for, left and right [m].
    pub travel: [f64; 2],
    /// What the kinematics found.
    pub why: crate::kinematics::Unreachable,
}

impl AxleSprings {
    /// The axle `index` (0 front) of a resolved setup with its adjusters.
    /// A coil's compression at the design position is its perch (or
    /// `sheet.spring_preload`) plus what `pad.droop` to design compresses
    /// it; without a droop, plus `implied_preload` (what makes the design
    /// position static), so perch 0 is the car standing at its hardpoints.
    pub fn new(
        axle: &Axle,
        index: usize,
        implied_preload: impl FnOnce(&AxleSprings) -> [f64; 2],
    ) -> Result<Self, Unposable> {
        let (decoupled, coil_rate, lever_rate) = match &axle.suspension {
            Suspension::Decoupled(d) => (true, d.heave_spring.si(), d.roll_spring.si()),
            Suspension::Corner(c) => (false, c.spring.si(), c.bar_rate.map_or(0.0, |r| r.si())),
        };
        let droop = axle.pad.as_ref().and_then(|p| p.droop).map(|d| d.si());
        // The geometry, and how much the coils shorten from full droop to the
        // design position (the hardpoints' linkage: droop is where the
        // dampers top out, whatever the adjusters).
        let (geometry, droop_offset) = match &axle.hardpoints {
            Some(h) => {
                let plain = AxleKinematics::new(h, &axle.suspension);
                let lengths = |z: f64| {
                    let inputs = [crate::kinematics::Inputs { travel: z, rack: 0.0 }; 2];
                    let p = plain.solve(&plain.design(), inputs).map_err(|why| Unposable {
                        axle: AXLE_NAMES[index],
                        travel: [z; 2],
                        why,
                    })?;
                    Ok(if decoupled {
                        [plain.spring_length(&p); 2]
                    } else {
                        [plain.corner_spring_length(&p, 0), plain.corner_spring_length(&p, 1)]
                    })
                };
                let design_length = lengths(0.0)?;
                let offset = match droop {
                    Some(d) => {
                        let at = lengths(-d)?;
                        Some([at[0] - design_length[0], at[1] - design_length[1]])
                    }
                    None => None,
                };
                (Geometry::Kinematic { axle: Box::new(adjusted(plain, axle)), design_length }, offset)
            }
            None => {
                let coil = match &axle.suspension {
                    Suspension::Decoupled(d) => [heave_element(d.heave_motion_ratio.si()); 2],
                    Suspension::Corner(c) => {
                        let mr = c.motion_ratio.si();
                        [Vector2::new(1.0 / mr, 0.0), Vector2::new(0.0, 1.0 / mr)]
                    }
                };
                let lever = match &axle.suspension {
                    Suspension::Decoupled(d) => Some(roll_element(d.roll_motion_ratio.si())),
                    Suspension::Corner(c) => c.bar_motion_ratio.map(|mr| Vector2::new(1.0, -1.0) / mr.si()),
                };
                let offset = droop.map(|d| coil.map(|g| g.dot(&Vector2::new(d, d))));
                (Geometry::Linear { coil, lever }, offset)
            }
        };
        let mut springs = AxleSprings {
            index,
            geometry,
            decoupled,
            coil_rate,
            lever_rate,
            preload: [0.0; 2],
            bump_stop: axle.bump_stop.as_ref().map(|b| (b.gap.si(), b.rate.si())),
        };
        let perch = axle.adjusters.as_ref().and_then(|a| a.perch.as_ref()).map(|p| p.position);
        let perch = perch
            .or(axle.sheet.as_ref().and_then(|s| s.spring_preload))
            .map_or([0.0; 2], |p| [p.left.si(), p.right.si()]);
        // The coils' compression at the design position with the perch at 0:
        // what full droop to design compresses them, or the static preload.
        let base = droop_offset.unwrap_or_else(|| implied_preload(&springs));
        springs.preload = [base[0] + perch[0], base[1] + perch[1]];
        Ok(springs)
    }

    /// Whether the coil element is one heave spring shared by both wheels.
    pub fn decoupled(&self) -> bool {
        self.decoupled
    }

    /// Coil rate: each corner spring, or the heave spring [N/m].
    pub fn coil_rate(&self) -> f64 {
        self.coil_rate
    }

    /// The coils' installation vectors at the design position without
    /// adjusters' effect on it (for the implied preload) [-].
    pub fn coil_installation_at_design(
        &self,
        start: &mut Option<[CornerState; 2]>,
    ) -> Result<[Vector2<f64>; 2], Unposable> {
        let elements = self.elements([0.0, 0.0], start)?.0;
        Ok([elements[0].installation, elements[if self.decoupled { 0 } else { 1 }].installation])
    }

    /// The elements at wheel travels `z` [m] (coils first: one for a
    /// decoupled axle, two for corners; then the lever; then bump stops),
    /// and the wheels' spin axes; `start` is the linkage's last solution.
    fn elements(
        &self,
        z: [f64; 2],
        start: &mut Option<[CornerState; 2]>,
    ) -> Result<(Vec<Element>, Option<[V3; 2]>), Unposable> {
        let mut elements = Vec::with_capacity(5);
        let coil = |compression: f64, installation: Vector2<f64>| Element {
            rate: self.coil_rate,
            compression,
            installation,
            one_sided: true,
        };
        let spin = match &self.geometry {
            Geometry::Kinematic { axle, design_length } => {
                let p =
                    solve(axle, z, start).map_err(|why| Unposable { axle: AXLE_NAMES[self.index], travel: z, why })?;
                if self.decoupled {
                    let c = self.preload[0] + design_length[0] - axle.spring_length(&p);
                    elements.push(coil(c, axle.spring_installation(&p)));
                } else {
                    for i in 0..2 {
                        let c = self.preload[i] + design_length[i] - axle.corner_spring_length(&p, i);
                        let mut g = Vector2::zeros();
                        g[i] = axle.corner_spring_installation(&p, i);
                        elements.push(coil(c, g));
                    }
                }
                if axle.has_levers() {
                    elements.push(Element {
                        rate: self.lever_rate,
                        compression: axle.lever_travel(&p),
                        installation: axle.lever_installation(&p),
                        one_sided: false,
                    });
                }
                let corners = axle.corners();
                Some([0, 1].map(|i| p.corners[i].spin_axis(&corners[i].geometry)))
            }
            Geometry::Linear { coil: g, lever } => {
                let zv = Vector2::new(z[0], z[1]);
                let coils = if self.decoupled { 1 } else { 2 };
                for (i, gi) in g.iter().enumerate().take(coils) {
                    elements.push(coil(self.preload[i] + gi.dot(&zv), *gi));
                }
                if let Some(g) = lever {
                    elements.push(Element {
                        rate: self.lever_rate,
                        compression: g.dot(&zv),
                        installation: *g,
                        one_sided: false,
                    });
                }
                None
            }
        };
        if let Some((gap, rate)) = self.bump_stop {
            for (i, zi) in z.iter().enumerate() {
                let mut g = Vector2::zeros();
                g[i] = 1.0;
                elements.push(Element { rate, compression: zi - gap, installation: g, one_sided: true });
            }
        }
        Ok((elements, spin))
    }

    /// The forces at wheel travels `z` [m] from the design position;
    /// `start` is the linkage's last solution (updated).
    pub fn forces(&self, z: [f64; 2], start: &mut Option<[CornerState; 2]>) -> Result<AxleForces, Unposable> {
        let (elements, spin_axis) = self.elements(z, start)?;
        let mut wheel = Vector2::zeros();
        let mut stiffness = Matrix2::zeros();
        for e in &elements {
            wheel += e.installation * e.force();
            if e.carries_load() {
                stiffness += e.installation * e.installation.transpose() * e.rate;
            }
        }
        let coils = if self.decoupled { [0, 0] } else { [0, 1] };
        let stops = elements.len() - if self.bump_stop.is_some() { 2 } else { 0 };
        let stop_force =
            |i: usize| elements.get(stops + i).filter(|_| self.bump_stop.is_some()).map_or(0.0, Element::force);
        Ok(AxleForces {
            wheel_force: [wheel[0], wheel[1]],
            stiffness,
            spring_force: coils.map(|i| elements[i].force()),
            spring_compression: coils.map(|i| elements[i].compression),
            bump_stop_force: [stop_force(0), stop_force(1)],
            spin_axis,
        })
    }
}

/// Solve the adjusted linkage at wheel travels `z`, from `start` (or the
/// design position), keeping the solution as the next start.
fn solve(
    axle: &AxleKinematics,
    z: [f64; 2],
    start: &mut Option<[CornerState; 2]>,
) -> Result<AxlePosition, crate::kinematics::Unreachable> {
    let inputs = z.map(|travel| crate::kinematics::Inputs { travel, rack: 0.0 });
    let from = start.unwrap_or_else(|| axle.design());
    let p = axle.solve(&from, inputs).or_else(|_| axle.solve(&axle.design(), inputs))?;
    *start = Some(p.corners);
    Ok(p)
}

/// The linkage with the axle's pushrod and toe-link lengths and camber shims
/// applied to each corner: a link's length grows by its adjuster's position;
/// a shimmed upright point moves inboard on the upright by the shim (the
/// links to it keep their lengths, so the upright turns).
fn adjusted(mut kinematics: AxleKinematics, axle: &Axle) -> AxleKinematics {
    let Some(a) = &axle.adjusters else { return kinematics };
    for (side, corner) in [&mut kinematics.left, &mut kinematics.right].into_iter().enumerate() {
        let at =
            |p: crate::setup::PerSide<crate::units::dim::Length>| if side == 0 { p.left.si() } else { p.right.si() };
        for (name, adjuster) in [("pushrod", &a.pushrod), ("tie_rod", &a.toe_link)] {
            if let Some(adj) = adjuster
                && let Some(link) = corner.links.iter_mut().find(|l| l.name == name)
            {
                link.length += at(adj.position);
            }
        }
        if let Some(shim) = &a.camber_shim {
            let g = &corner.geometry;
            let point = match shim.point {
                ShimPoint::UpperOuter => g.upper_outer,
                ShimPoint::LowerOuter => g.lower_outer,
            };
            let inboard = V3::new(0.0, -g.side.sign(), 0.0) * at(shim.position);
            for link in &mut corner.links {
                for end in [&mut link.a, &mut link.b] {
                    if *end == End::Upright(point) {
                        *end = End::Upright(point + inboard);
                    }
                }
            }
        }
    }
    kinematics
}
