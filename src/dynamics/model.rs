//! Linear ride models assembled from a setup: quarter car (2 DOF), half car
//! (4 DOF: heave, pitch, front and rear wheel) and full car (7 DOF: heave,
//! pitch, roll, four wheels).
//!
//! Equations of motion about static equilibrium (thesis ch. 2.3; the
//! half-car matrices as corrected in `docs/thesis-corrections.md`, eqs. 2.95-2.101):
//!
//!   M x'' + C x' + K x = K_r r + C_r r'
//!
//! with r the road elevations under the tyres. Every matrix is assembled
//! from energies, so M, C, K are symmetric by construction:
//!
//! - body point above corner i: z_b = z - x_i theta + y_i phi (x_i ahead of
//!   the sprung CG, y_i left, pitch positive nose down and roll positive
//!   left side up, ISO 8855);
//! - suspension compression s_i = z_u,i - z_b,i; an axle's springs store
//!   (1/2) s^T K_w s with K_w the 2x2 wheel matrix of
//!   [`crate::ride::installation`] (so decoupled heave/roll springs couple
//!   the axle's two wheels and a bar acts only in roll), dampers likewise
//!   with C_w;
//! - tyre: (1/2) k_t (z_u - r)^2 and c_t on the rates. The tyre cannot pull:
//!   the time-domain integrator treats it as a nonlinear element; the linear
//!   model assumes contact.
//!
//! The full car's body rolls about the roll axis, the line through the
//! front and rear (kinematic, when the setup has hardpoints) roll centres:
//! the links hold the body laterally at the roll centres, so a roll angle
//! phi moves the sprung CG sideways by d phi, d = h_s - h_ra its height
//! above the axis, and the roll inertia is taken about the axis,
//! I_x + m_s d^2 (parallel axes; the same body as the roll frequency of
//! `ride::load_transfer`). Vertical travel at the corners is y_i phi about
//! any horizontal axis through the centre line, so K and C are unchanged;
//! the gravity moment m_s g d phi of the raised CG is left out, as in the
//! static roll gradient (eqs. 3.32-3.34).
//!
//! Half and quarter cars lump both wheels of an axle: the half car carries
//! the axle heave rates (2 WR_heave, 2 c_heave, 2 k_t), the quarter car one
//! corner of an axle in heave.

use nalgebra::{DMatrix, DVector, Matrix2};

use crate::damper::{DamperCurve, DamperError, DamperSite, damper_sites};
use crate::ride::installation::{AxleInstallation, heave_rate};
use crate::ride::{MassBreakdown, axle::tyre_damping, mass_breakdown};
use crate::setup::{Axle, Setup};

/// Which ride model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ModelKind {
    /// One corner: sprung and unsprung mass, 2 DOF.
    Quarter,
    /// Half car in pitch: heave, pitch and two wheels, 4 DOF.
    Half,
    /// Full car: heave, pitch, roll and four wheels, 7 DOF.
    Full,
}

/// Which side of the car a tyre runs on (which road track it sees).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Track {
    /// The left track.
    Left,
    /// The right track.
    Right,
    /// Quarter and half car: one track for both sides.
    Centre,
}

/// One corner (or lumped axle) of a model: where its tyre is and which DOFs
/// and parameters belong to it.
#[derive(Debug, Clone, PartialEq)]
pub struct Corner {
    /// `fl`, `fr`, `rl`, `rr`, or `front`/`rear` for lumped axles.
    pub name: &'static str,
    /// Distance of the contact point behind the front axle [m] (sets the
    /// road delay x / V).
    pub behind_front_axle: f64,
    /// Which road track the tyre sees.
    pub track: Track,
    /// Index of the wheel DOF.
    pub wheel_dof: usize,
    /// Suspension compression per unit DOF displacement: s = travel . x [-].
    pub travel: Vec<f64>,
    /// Tyre vertical stiffness [N/m] (lumped: both tyres).
    pub tyre_rate: f64,
    /// Tyre damping [N s/m] (lumped: both tyres).
    pub tyre_damping: f64,
    /// Static tyre load [N] (lumped: both tyres).
    pub static_load: f64,
    /// Bump stop: suspension compression from static to contact [m] and rate at the wheel [N/m].
    pub bump_stop: Option<(f64, f64)>,
}

/// One damper of a model: its velocity is `direction . x'` and it acts on
/// the DOFs along `direction` with `share` of its force (1/2 for a quarter
/// car, which carries half of an axle's element).
#[derive(Debug, Clone, PartialEq)]
pub struct ModelDamper {
    /// Setup name of the damper (`front_heave`, `fl`, ...).
    pub name: String,
    /// Damper velocity per unit DOF velocity [-].
    pub direction: Vec<f64>,
    /// Share of the damper's force this model carries [-].
    pub share: f64,
    /// Force-velocity curve at the damper; the linear models use its
    /// linear coefficient (mean of the low-speed bump and rebound slopes).
    pub curve: DamperCurve,
}

impl ModelDamper {
    /// A linear damper of `coefficient` [N s/m] along `direction`, for
    /// models built by hand (e.g. the thesis's bridge vehicles).
    pub fn linear(name: &str, direction: Vec<f64>, coefficient: f64) -> Result<ModelDamper, ModelError> {
        let branch =
            crate::damper::Branch { low_speed_slope: coefficient, high_speed_slope: coefficient, knee_velocity: 1.0 };
        let curve = DamperCurve::Piecewise(crate::damper::PiecewiseCurve::new(branch, branch, 0.0)?);
        Ok(ModelDamper { name: name.to_string(), direction, share: 1.0, curve })
    }

    fn add_linear(&self, c: &mut DMatrix<f64>) {
        let k = self.share * self.curve.linear_coefficient();
        let n = self.direction.len();
        for i in 0..n {
            for j in 0..n {
                c[(i, j)] += k * self.direction[i] * self.direction[j];
            }
        }
    }
}

/// A linear ride model; matrices in SI, DOFs in `dofs` order.
#[derive(Debug, Clone, PartialEq)]
pub struct RideModel {
    /// Quarter, half or full car.
    pub kind: ModelKind,
    /// DOF names, e.g. `heave`, `pitch`, `roll`, `wheel_fl`.
    pub dofs: Vec<&'static str>,
    /// Mass matrix [kg, kg m^2].
    pub mass: DMatrix<f64>,
    /// Damping matrix: dampers linearised, plus tyres [N s/m, ...].
    pub damping: DMatrix<f64>,
    /// The dampers with their curves (the time domain uses the curves).
    pub dampers: Vec<ModelDamper>,
    /// Stiffness matrix including tyres [N/m, ...].
    pub stiffness: DMatrix<f64>,
    /// Contacts, one per road input, in input order.
    pub corners: Vec<Corner>,
    /// Wheelbase [m].
    pub wheelbase: f64,
}

impl RideModel {
    /// Number of DOFs.
    pub fn n(&self) -> usize {
        self.dofs.len()
    }

    /// Road-input stiffness K_r (n x inputs): tyre force k_t r on the wheel DOF.
    pub fn input_stiffness(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.n(), self.corners.len(), |i, j| {
            if self.corners[j].wheel_dof == i { self.corners[j].tyre_rate } else { 0.0 }
        })
    }

    /// Road-input damping C_r (n x inputs).
    pub fn input_damping(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.n(), self.corners.len(), |i, j| {
            if self.corners[j].wheel_dof == i { self.corners[j].tyre_damping } else { 0.0 }
        })
    }
}

/// Add (1/2) q^T A q with q = T x to a matrix: M += T^T A T.
fn add_quadratic(target: &mut DMatrix<f64>, rows: &[Vec<f64>], a: &Matrix2<f64>) {
    let n = target.nrows();
    for i in 0..n {
        for j in 0..n {
            let mut v = 0.0;
            for (p, rp) in rows.iter().enumerate() {
                for (q, rq) in rows.iter().enumerate() {
                    v += rp[i] * a[(p, q)] * rq[j];
                }
            }
            target[(i, j)] += v;
        }
    }
}

fn axle_of(setup: &Setup, front: bool) -> &Axle {
    if front { &setup.front } else { &setup.rear }
}

/// Why a model cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// The setup's masses cannot be resolved (the setup was not validated).
    #[error("the setup's masses cannot be resolved (validate it first)")]
    UnresolvedMass,
    /// A damper curve or site that cannot be used.
    #[error(transparent)]
    Damper(#[from] DamperError),
    /// The hardpoints do not assemble.
    #[error(transparent)]
    Kinematics(#[from] crate::kinematics::resolve::KinematicsError),
}

/// The damper elements of one axle: each site with its installation vector
/// (damper travel per unit (left, right) wheel travel).
fn axle_dampers(
    axle: &Axle,
    sites: &[DamperSite],
    front: bool,
) -> Result<Vec<(String, nalgebra::Vector2<f64>, DamperCurve)>, ModelError> {
    let inst = AxleInstallation::of(axle);
    let axle_sites: Vec<&DamperSite> = sites.iter().filter(|s| s.front == front).collect();
    axle_sites
        .iter()
        .zip(&inst.dampers)
        .map(|(site, element)| Ok((site.name.clone(), element.installation, site.curve(0.05)?)))
        .collect()
}

/// Lumped dampers of an axle whose wheels move together along `travel`
/// (half and quarter cars); elements that do not move in heave (roll
/// dampers) drop out.
fn lumped_dampers(
    axle: &Axle,
    sites: &[DamperSite],
    front: bool,
    travel: &[f64],
    share: f64,
) -> Result<Vec<ModelDamper>, ModelError> {
    Ok(axle_dampers(axle, sites, front)?
        .into_iter()
        .filter_map(|(name, g, curve)| {
            let heave = g[0] + g[1];
            (heave.abs() > 1e-12).then(|| ModelDamper {
                name,
                direction: travel.iter().map(|t| t * heave).collect(),
                share,
                curve,
            })
        })
        .collect())
}

/// Build the ride model of `kind` from `setup`; `front_axle` picks the
/// quarter car's axle.
pub fn build_model(
    setup: &crate::kinematics::Resolved,
    kind: ModelKind,
    front_axle: bool,
) -> Result<RideModel, ModelError> {
    let m = mass_breakdown(setup).ok_or(ModelError::UnresolvedMass)?;
    let sites = damper_sites(setup)?;
    let mut model = match kind {
        ModelKind::Quarter => quarter(setup, &m, front_axle, &sites)?,
        ModelKind::Half => half(setup, &m, &sites)?,
        ModelKind::Full => full(setup, &m, &sites)?,
    };
    let dampers = std::mem::take(&mut model.dampers);
    for d in &dampers {
        d.add_linear(&mut model.damping);
    }
    model.dampers = dampers;
    Ok(model)
}

fn static_corner_load(m: &MassBreakdown, front: bool) -> f64 {
    m.axle_total(front) * crate::units::STANDARD_GRAVITY / 2.0
}

fn bump_stop(axle: &Axle) -> Option<(f64, f64)> {
    axle.bump_stop.as_ref().map(|b| (b.gap.si(), b.rate.si()))
}

fn quarter(setup: &Setup, m: &MassBreakdown, front: bool, sites: &[DamperSite]) -> Result<RideModel, ModelError> {
    let axle = axle_of(setup, front);
    let inst = AxleInstallation::of(axle);
    let k = heave_rate(&inst.stiffness_matrix());
    let (ms, mu) = (m.sprung_corner(front), m.unsprung_corner(front));
    let (kt, ct) = (axle.tyre_rate.si(), tyre_damping(axle, mu));
    let travel = vec![-1.0, 1.0];
    Ok(RideModel {
        kind: ModelKind::Quarter,
        dofs: vec!["heave", "wheel"],
        mass: DMatrix::from_row_slice(2, 2, &[ms, 0.0, 0.0, mu]),
        damping: DMatrix::from_row_slice(2, 2, &[0.0, 0.0, 0.0, ct]),
        dampers: lumped_dampers(axle, sites, front, &travel, 0.5)?,
        stiffness: DMatrix::from_row_slice(2, 2, &[k, -k, -k, k + kt]),
        corners: vec![Corner {
            name: if front { "front" } else { "rear" },
            behind_front_axle: 0.0,
            track: Track::Centre,
            wheel_dof: 1,
            travel,
            tyre_rate: kt,
            tyre_damping: ct,
            static_load: static_corner_load(m, front),
            bump_stop: bump_stop(axle),
        }],
        wheelbase: m.wheelbase,
    })
}

fn half(setup: &Setup, m: &MassBreakdown, sites: &[DamperSite]) -> Result<RideModel, ModelError> {
    let n = 4;
    let mass =
        DMatrix::from_diagonal(&DVector::from_vec(vec![m.sprung, m.pitch_inertia, m.unsprung_front, m.unsprung_rear]));
    let (mut k, mut c) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
    let mut corners = Vec::new();
    let mut dampers = Vec::new();
    for (front, wheel, name) in [(true, 2, "front"), (false, 3, "rear")] {
        let axle = axle_of(setup, front);
        let inst = AxleInstallation::of(axle);
        let x = if front { m.sprung_cg_x } else { m.sprung_cg_x - m.wheelbase };
        let mut travel = vec![0.0; n];
        travel[0] = -1.0;
        travel[1] = x;
        travel[wheel] = 1.0;
        let ks = 2.0 * heave_rate(&inst.stiffness_matrix());
        add_quadratic(&mut k, std::slice::from_ref(&travel), &Matrix2::new(ks, 0.0, 0.0, 0.0));
        dampers.extend(lumped_dampers(axle, sites, front, &travel, 1.0)?);
        let kt = 2.0 * axle.tyre_rate.si();
        let ct = 2.0 * tyre_damping(axle, m.unsprung_corner(front));
        k[(wheel, wheel)] += kt;
        c[(wheel, wheel)] += ct;
        corners.push(Corner {
            name,
            behind_front_axle: if front { 0.0 } else { m.wheelbase },
            track: Track::Centre,
            wheel_dof: wheel,
            travel,
            tyre_rate: kt,
            tyre_damping: ct,
            static_load: 2.0 * static_corner_load(m, front),
            bump_stop: bump_stop(axle).map(|(gap, rate)| (gap, 2.0 * rate)),
        });
    }
    Ok(RideModel {
        kind: ModelKind::Half,
        dofs: vec!["heave", "pitch", "wheel_front", "wheel_rear"],
        mass,
        damping: c,
        dampers,
        stiffness: k,
        corners,
        wheelbase: m.wheelbase,
    })
}

/// Sprung roll inertia about the roll axis, I_x + m_s d^2 with d the
/// sprung CG height above the axis under it [kg m^2].
fn roll_inertia_about_roll_axis(setup: &Setup, m: &MassBreakdown) -> f64 {
    let rc = [setup.front.roll_centre_height.si(), setup.rear.roll_centre_height.si()];
    let d = m.sprung_cg_height - crate::ride::load_transfer::roll_axis_height(m, rc);
    m.roll_inertia + m.sprung * d * d
}

fn full(setup: &Setup, m: &MassBreakdown, sites: &[DamperSite]) -> Result<RideModel, ModelError> {
    let n = 7;
    let mut mass = DMatrix::zeros(n, n);
    mass[(0, 0)] = m.sprung;
    mass[(1, 1)] = m.pitch_inertia;
    mass[(2, 2)] = roll_inertia_about_roll_axis(setup, m);
    for (i, front) in [(3, true), (4, true), (5, false), (6, false)] {
        mass[(i, i)] = m.unsprung_corner(front);
    }
    let (mut k, mut c) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
    let mut corners = Vec::new();
    let mut dampers = Vec::new();
    for (front, left_dof, names) in [(true, 3, ["fl", "fr"]), (false, 5, ["rl", "rr"])] {
        let axle = axle_of(setup, front);
        let inst = AxleInstallation::of(axle);
        let x = if front { m.sprung_cg_x } else { m.sprung_cg_x - m.wheelbase };
        let half_track = axle.track.si() / 2.0;
        let rows: Vec<Vec<f64>> = [(left_dof, half_track), (left_dof + 1, -half_track)]
            .into_iter()
            .map(|(wheel, y)| {
                let mut t = vec![0.0; n];
                t[0] = -1.0;
                t[1] = x;
                t[2] = -y;
                t[wheel] = 1.0;
                t
            })
            .collect();
        add_quadratic(&mut k, &rows, &inst.stiffness_matrix());
        for (name, g, curve) in axle_dampers(axle, sites, front)? {
            let direction = (0..n).map(|i| g[0] * rows[0][i] + g[1] * rows[1][i]).collect();
            dampers.push(ModelDamper { name, direction, share: 1.0, curve });
        }
        let kt = axle.tyre_rate.si();
        let ct = tyre_damping(axle, m.unsprung_corner(front));
        for (side, (track, name)) in [(Track::Left, names[0]), (Track::Right, names[1])].into_iter().enumerate() {
            let wheel = left_dof + side;
            k[(wheel, wheel)] += kt;
            c[(wheel, wheel)] += ct;
            corners.push(Corner {
                name,
                behind_front_axle: if front { 0.0 } else { m.wheelbase },
                track,
                wheel_dof: wheel,
                travel: rows[side].clone(),
                tyre_rate: kt,
                tyre_damping: ct,
                static_load: static_corner_load(m, front),
                bump_stop: bump_stop(axle),
            });
        }
    }
    Ok(RideModel {
        kind: ModelKind::Full,
        dofs: vec!["heave", "pitch", "roll", "wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"],
        mass,
        damping: c,
        dampers,
        stiffness: k,
        corners,
        wheelbase: m.wheelbase,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::{EMBEDDED_DEFAULT, parse_setup};
    use crate::units::STANDARD_GRAVITY;

    fn fsae() -> Setup {
        parse_setup(EMBEDDED_DEFAULT, "t").unwrap()
    }

    fn symmetric(a: &DMatrix<f64>) -> bool {
        (a - a.transpose()).amax() <= 1e-9 * a.amax()
    }

    /// With hardpoints the springs act through the kinematic motion ratios:
    /// a typed heave ratio that disagrees with the linkage (0.6 against its
    /// 0.5) leaves the full-car stiffness matrix that of the consistent file.
    #[test]
    fn springs_use_the_kinematic_motion_ratios() {
        let wrong = EMBEDDED_DEFAULT.replace("heave_motion_ratio = 0.5", "heave_motion_ratio = 0.6");
        assert_ne!(wrong, EMBEDDED_DEFAULT);
        let a = build_model(&crate::kinematics::resolve(&fsae()).unwrap(), ModelKind::Full, true).unwrap();
        let b = build_model(
            &crate::kinematics::resolve(&parse_setup(&wrong, "t").unwrap()).unwrap(),
            ModelKind::Full,
            true,
        )
        .unwrap();
        assert!((&a.stiffness - &b.stiffness).amax() <= 1e-9 * a.stiffness.amax());
    }

    #[test]
    fn matrices_are_symmetric_for_all_models() {
        for kind in [ModelKind::Quarter, ModelKind::Half, ModelKind::Full] {
            let model = build_model(&crate::kinematics::resolve(&fsae()).unwrap(), kind, true).unwrap();
            assert!(symmetric(&model.mass) && symmetric(&model.damping) && symmetric(&model.stiffness), "{kind:?}");
        }
    }

    /// Static sag under gravity: K x = M g (body and wheels) plus the tyre
    /// reactions must reproduce the hand statics of `ride::axle`: each
    /// wheel sinks by its load over the tyre rate, the body additionally by
    /// the spring sag.
    #[test]
    fn full_car_static_sag_matches_hand_statics() {
        let setup = fsae();
        let model = build_model(&crate::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true).unwrap();
        let m = mass_breakdown(&setup).unwrap();
        // Gravity force vector: weights on heave and wheel DOFs, pitch moment
        // of the sprung weight about the CG is zero by definition.
        let mut f = nalgebra::DVector::zeros(7);
        f[0] = -m.sprung * STANDARD_GRAVITY;
        for i in 3..7 {
            f[i] = -model.mass[(i, i)] * STANDARD_GRAVITY;
        }
        let x = model.stiffness.clone().lu().solve(&f).unwrap();
        let report = crate::ride::ride_report(&crate::kinematics::resolve(&setup).unwrap()).unwrap();
        // Front wheels sink by corner load / tyre rate.
        assert!((x[3] + report.front.tyre_deflection).abs() < 1e-9);
        assert!((x[5] + report.rear.tyre_deflection).abs() < 1e-9);
        // Body over the front axle sinks by tyre deflection + spring sag.
        let body_front = x[0] - m.sprung_cg_x * x[1];
        assert!((body_front + report.front.tyre_deflection + report.front.spring_sag).abs() < 1e-9);
        // Symmetric car: no static roll.
        assert!(x[2].abs() < 1e-12);
    }

    /// Decoupled layout: a pure roll displacement of the body with wheels
    /// held loads only the roll elements: the roll stiffness of the full
    /// car without tyres equals the axles' WR_roll t^2 / 2 sum.
    #[test]
    fn roll_stiffness_of_the_body_matches_the_wheel_rates() {
        let setup = fsae();
        let model = build_model(&crate::kinematics::resolve(&setup).unwrap(), ModelKind::Full, true).unwrap();
        let r = crate::ride::ride_report(&crate::kinematics::resolve(&setup).unwrap()).unwrap();
        let expected = r.front.wheel_rate_roll * 1.22f64.powi(2) / 2.0 + r.rear.wheel_rate_roll * 1.18f64.powi(2) / 2.0;
        assert!((model.stiffness[(2, 2)] - expected).abs() < 1e-6 * expected);
    }
}
