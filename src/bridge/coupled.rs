//! The coupled vehicle–bridge system and its monolithic Newmark solution
//! (thesis sections 2.4, 2.6, 2.7; eqs. 2.103–2.105, 2.112–2.122 as
//! corrected in `docs/thesis-corrections.md`).
//!
//! Unknowns q = [q_v; q_b]: the vehicle DOFs (about static equilibrium on a
//! rigid road) and the bridge's free DOFs (from the unloaded beam), all
//! upward positive. Contact i moves along the path at
//! s_i(t) = V t - b_i (b_i behind the front contact); the deck spans
//! s in [s_0, s_0 + L], approach and exit are rigid. On the deck the deflection
//! under the contact is the Hermite interpolation w_i = N_i^T q_b (not
//! linear, unlike the thesis's text in 2.4) and its total rate
//! dw_i/dt = N_i^T q_b' + V (dN_i/dx)^T q_b. The tyre of contact i joins wheel
//! DOF j to the contact elevation w_i + r_i (thesis corrections, 2.102: bridge deflection
//! plus road profile). With g_i = e_j - [0; N_i] the tyre compression is
//! Delta_i = r_i - g_i^T q and its load (compression positive)
//!
//! ```text
//! F_i = gamma_g F0_i + k_i Delta_i + c_i dDelta_i/dt,   dDelta_i/dt = r_i' - g_i^T q' + V s_i^T q,  s_i = [0; dN_i/dx]
//! ```
//!
//! (F0: static load; gamma_g = 1 with gravity, 0 without). Its generalised
//! force is F_i g_i minus the static share on the vehicle, so
//!
//! ```text
//! M q'' + C(t) q' + K(t) q = f(t)
//! C(t) = C0 + sum_i c_i g_i g_i^T,   K(t) = K0 + sum_i (k_i g_i g_i^T - c_i V g_i s_i^T)
//! f(t) = f_sw + sum_i [g_i (k_i r_i + c_i r_i') - gamma_g F0_i [0; N_i]]
//! ```
//!
//! with M, C0, K0 block diagonal (vehicle suspension; bridge consistent
//! mass, Rayleigh damping, stiffness) and f_sw the bridge's self-weight. A
//! moving force P adds -P [0; N_i] to f.
//!
//! Solution: Newmark average acceleration (gamma 1/2, beta 1/4) on the whole
//! system at once, **monolithic**: each step solves
//! A(t_{n+1}) q_{n+1} = B_n (eqs. 2.120–2.122 corrected) with the coupling
//! terms inside A, so vehicle and bridge are exactly in step (no staggering,
//! no iteration needed because the system is linear). A = A0 + U W^T where
//! A0 = M/(beta dt^2) + gamma C0/(beta dt) + K0 is constant (factored once)
//! and the contacts add one rank each (u_i = g_i,
//! w_i = (k_i + gamma c_i/(beta dt)) g_i - c_i V s_i); the step is solved exactly
//! by the Sherman–Morrison–Woodbury identity
//! A^-1 B = y - Z (I + W^T Z)^-1 W^T y with y = A0^-1 B, Z = A0^-1 U.
//!
//! The tyres are assumed to stay in contact (as the thesis's); a contact
//! force below zero is reported (`contact_lost`), not clipped.

use crate::work_bounds;
use nalgebra::{DMatrix, DVector};

use super::BridgeError;
use super::beam::PointShape;
use super::road_path::RoadPath;
use super::structure::Bridge;
use super::vehicles::Vehicle;
use crate::units::STANDARD_GRAVITY;

const GAMMA: f64 = 0.5;
const BETA: f64 = 0.25;

/// How the vehicle crosses.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Crossing {
    /// Constant speed V [m/s].
    pub speed: f64,
    /// Rigid road from the front contact's start to the deck [m].
    pub approach: f64,
    /// Rigid road after the deck the last contact runs on before the run ends [m].
    pub exit: f64,
    /// Apply gravity: the vehicle's static loads and the bridge's self-weight.
    pub gravity: bool,
    /// Include the bridge's self-weight (with gravity).
    pub self_weight: bool,
    /// Time step [s]; None picks 1/20 of the period of the highest of: the
    /// vehicle's modes, the bridge's third mode and the road's shortest wave at speed.
    pub time_step: Option<f64>,
}

/// Positions of the displacement and acceleration probes as fractions of the span.
pub const PROBES: [f64; 3] = [0.25, 0.5, 0.75];

/// Time histories of a crossing, one sample per step.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CrossingHistory {
    /// Time step [s].
    pub dt: f64,
    /// Time [s].
    pub time: Vec<f64>,
    /// Position of the front contact from the left support [m] (negative before the deck).
    pub front_position: Vec<f64>,
    /// Bridge displacement at L/4, L/2, 3L/4 caused by the vehicle (self-weight removed), upward positive [m].
    pub displacement: [Vec<f64>; 3],
    /// Bridge acceleration at L/4, L/2, 3L/4, upward positive [m/s^2].
    pub acceleration: [Vec<f64>; 3],
    /// Vehicle body vertical displacement from static equilibrium, upward positive [m] (empty for a moving force).
    pub body_displacement: Vec<f64>,
    /// Vehicle body vertical acceleration, upward positive [m/s^2] (empty for a moving force).
    pub body_accel: Vec<f64>,
    /// Vehicle pitch acceleration, nose down positive [rad/s^2] (empty without pitch).
    pub pitch_accel: Vec<f64>,
    /// Contact force per contact, compression positive [N].
    pub contact_force: Vec<Vec<f64>>,
    /// Contact names (`contact`, `wheel`, `front`, `rear`, `force`).
    pub contact_names: Vec<String>,
    /// True when the front contact is on the deck or any contact is [-] per sample.
    pub on_bridge: Vec<bool>,
    /// Bridge displacement at midspan under self-weight alone [m] (0 without it).
    pub self_weight_midspan: f64,
}

/// One contact: a spring to a DOF or a prescribed force.
#[derive(Debug, Clone, Copy)]
struct Contact {
    behind: f64,
    /// Wheel DOF, stiffness [N/m], damping [N s/m]; None for a prescribed force.
    spring: Option<(usize, f64, f64)>,
    /// Static (or prescribed) load, compression positive [N].
    load: f64,
}

/// The contact's state at one instant.
struct Placed {
    shape: Option<PointShape>,
    road: f64,
    road_rate: f64,
}

fn contacts(vehicle: &Vehicle) -> (Vec<Contact>, Vec<String>) {
    match vehicle {
        Vehicle::Force { force } => (vec![Contact { behind: 0.0, spring: None, load: *force }], vec!["force".into()]),
        Vehicle::Model { model, .. } => (
            model
                .corners
                .iter()
                .map(|c| Contact {
                    behind: c.behind_front_axle,
                    spring: Some((c.wheel_dof, c.tyre_rate, c.tyre_damping)),
                    load: c.static_load,
                })
                .collect(),
            model.corners.iter().map(|c| c.name.to_string()).collect(),
        ),
    }
}

/// The assembled coupled system and its geometry.
struct System<'a> {
    bridge: &'a Bridge,
    road: &'a RoadPath,
    crossing: Crossing,
    contacts: Vec<Contact>,
    n_v: usize,
    mass: DMatrix<f64>,
    damping: DMatrix<f64>,
    stiffness: DMatrix<f64>,
    self_weight: DVector<f64>,
}

impl System<'_> {
    fn n(&self) -> usize {
        self.mass.nrows()
    }

    fn place(&self, contact: &Contact, t: f64) -> Placed {
        let s = self.crossing.speed * t - contact.behind;
        let (road, slope) = self.road.at(s);
        let x = s - self.crossing.approach;
        Placed { shape: self.bridge.beam().point(x), road, road_rate: self.crossing.speed * slope }
    }

    /// Dense g = e_j - [0; N] (or -[0; N] for a force) and s = [0; dN/dx].
    fn vectors(&self, contact: &Contact, placed: &Placed) -> (DVector<f64>, DVector<f64>) {
        let n = self.n();
        let (mut g, mut s) = (DVector::zeros(n), DVector::zeros(n));
        if let Some((dof, _, _)) = contact.spring {
            g[dof] = 1.0;
        }
        if let Some(p) = &placed.shape {
            for k in 0..4 {
                if let Some(i) = p.dofs[k] {
                    g[self.n_v + i] -= p.n[k];
                    s[self.n_v + i] += p.slope[k];
                }
            }
        }
        (g, s)
    }

    fn gravity(&self) -> f64 {
        if self.crossing.gravity { 1.0 } else { 0.0 }
    }

    /// Load f(t), the contacts' rank-one terms (g, c, k, s) and their placements at `t`.
    fn at(&self, t: f64) -> (DVector<f64>, Vec<Coupling>) {
        let mut f = self.self_weight.clone();
        let mut couplings = Vec::with_capacity(self.contacts.len());
        for contact in &self.contacts {
            let placed = self.place(contact, t);
            let (g, s) = self.vectors(contact, &placed);
            // The bridge part of g is -N: the static or prescribed load pushes the deck down.
            let bridge_part = {
                let mut b = g.clone();
                for i in 0..self.n_v {
                    b[i] = 0.0;
                }
                b
            };
            match contact.spring {
                Some((_, k, c)) => {
                    f += &g * (k * placed.road + c * placed.road_rate);
                    f += &bridge_part * (self.gravity() * contact.load);
                    couplings.push(Coupling { g, s, k, c, road: placed.road, road_rate: placed.road_rate });
                }
                None => f += &bridge_part * contact.load,
            }
        }
        (f, couplings)
    }
}

/// A spring contact's terms at one instant.
struct Coupling {
    g: DVector<f64>,
    s: DVector<f64>,
    k: f64,
    c: f64,
    road: f64,
    road_rate: f64,
}

fn build<'a>(bridge: &'a Bridge, vehicle: &Vehicle, road: &'a RoadPath, crossing: Crossing) -> System<'a> {
    let (contacts, _) = contacts(vehicle);
    let n_b = bridge.beam().free_dofs();
    let (mv, cv, kv) = match vehicle.model() {
        Some(model) => {
            let (mut k, mut c) = (model.stiffness.clone(), model.damping.clone());
            for corner in &model.corners {
                k[(corner.wheel_dof, corner.wheel_dof)] -= corner.tyre_rate;
                c[(corner.wheel_dof, corner.wheel_dof)] -= corner.tyre_damping;
            }
            (model.mass.clone(), c, k)
        }
        None => (DMatrix::zeros(0, 0), DMatrix::zeros(0, 0), DMatrix::zeros(0, 0)),
    };
    let n_v = mv.nrows();
    let n = n_v + n_b;
    let block = |a: &DMatrix<f64>, b: &DMatrix<f64>| {
        let mut m = DMatrix::zeros(n, n);
        m.view_mut((0, 0), (n_v, n_v)).copy_from(a);
        m.view_mut((n_v, n_v), (n_b, n_b)).copy_from(b);
        m
    };
    let mut self_weight = DVector::zeros(n);
    if crossing.gravity && crossing.self_weight {
        let q = -bridge.beam().mass_per_length * STANDARD_GRAVITY;
        self_weight.rows_mut(n_v, n_b).copy_from(&bridge.matrices.uniform_load(q));
    }
    System {
        bridge,
        road,
        crossing,
        contacts,
        n_v,
        mass: block(&mv, &bridge.matrices.mass),
        damping: block(&cv, &bridge.damping),
        stiffness: block(&kv, &bridge.matrices.stiffness),
        self_weight,
    }
}

/// Time step a crossing uses [s].
pub fn time_step(bridge: &Bridge, vehicle: &Vehicle, road: &RoadPath, crossing: &Crossing) -> f64 {
    if let Some(dt) = crossing.time_step {
        return dt;
    }
    let vehicle_max = vehicle
        .model()
        .map_or(0.0, |m| crate::dynamics::modal::modes(m).iter().map(|m| m.frequency).fold(0.0, f64::max));
    let bridge_third = bridge.frequencies.get(2).or(bridge.frequencies.last()).copied().unwrap_or(0.0);
    let road_max = if road.profile.is_some() { crate::road::FrequencyBand::ISO.n_max * crossing.speed } else { 0.0 };
    1.0 / (20.0 * vehicle_max.max(bridge_third).max(road_max))
}

fn check(crossing: &Crossing) -> Result<(), BridgeError> {
    let checks: [(&'static str, f64, bool, &str); 3] = [
        (
            "run.speed",
            crossing.speed,
            crossing.speed > 0.0 && crossing.speed <= crate::road::MAX_SPEED,
            "a speed above 0 and at most 150 m/s (540 km/h)",
        ),
        ("run.approach", crossing.approach, crossing.approach >= 0.0, "zero or a positive length"),
        ("run.exit", crossing.exit, crossing.exit >= 0.0, "zero or a positive length"),
    ];
    for (name, value, ok, allowed) in checks {
        if !(value.is_finite() && ok) {
            return Err(BridgeError::InvalidParameter { name, value, allowed: allowed.into() });
        }
    }
    if let Some(dt) = crossing.time_step
        && !(dt.is_finite() && dt > 0.0)
    {
        return Err(BridgeError::InvalidParameter {
            name: "run.time_step",
            value: dt,
            allowed: "a positive time in s".into(),
        });
    }
    Ok(())
}

/// Simulate `vehicle` crossing `bridge` over `road` as `crossing` says.
pub fn simulate(
    bridge: &Bridge,
    vehicle: &Vehicle,
    road: &RoadPath,
    crossing: &Crossing,
) -> Result<CrossingHistory, BridgeError> {
    check(crossing)?;
    let dt = time_step(bridge, vehicle, road, crossing);
    let duration = (crossing.approach + bridge.beam().length + crossing.exit + vehicle.length()) / crossing.speed;
    let steps = work_bounds::check(
        "the crossing's time steps (duration / run.time_step)",
        (duration / dt).ceil(),
        work_bounds::TIME_STEPS,
        &format!("the crossing lasts {duration:.4e} s at a step of {dt:.3e} s: raise the speed or run.time_step"),
    )
    .map_err(|e| BridgeError::InvalidParameter { name: "run.time_step", value: dt, allowed: e.to_string() })?;
    let system = build(bridge, vehicle, road, *crossing);
    let n = system.n();
    let n_v = system.n_v;
    let (a0, a1, a2, a3, a4, a5) = (
        1.0 / (BETA * dt * dt),
        GAMMA / (BETA * dt),
        1.0 / (BETA * dt),
        1.0 / (2.0 * BETA) - 1.0,
        GAMMA / BETA - 1.0,
        dt * (GAMMA / (2.0 * BETA) - 1.0),
    );
    let a_const = &system.mass * a0 + &system.damping * a1 + &system.stiffness;
    let lu = a_const.lu();
    let mass_lu = system.mass.clone().lu();
    let speed = crossing.speed;

    let damping_times = |couplings: &[Coupling], z: &DVector<f64>| -> DVector<f64> {
        let mut out = &system.damping * z;
        for c in couplings {
            out += &c.g * (c.c * c.g.dot(z));
        }
        out
    };
    let stiffness_times = |couplings: &[Coupling], z: &DVector<f64>| -> DVector<f64> {
        let mut out = &system.stiffness * z;
        for c in couplings {
            out += &c.g * (c.k * c.g.dot(z) - c.c * speed * c.s.dot(z));
        }
        out
    };

    // Initial state: static equilibrium at t = 0 (no convective term), at rest.
    let (f0, couplings0) = system.at(0.0);
    let mut k_static = system.stiffness.clone();
    for c in &couplings0 {
        k_static += &c.g * c.g.transpose() * c.k;
    }
    let mut x = k_static.lu().solve(&f0).ok_or(BridgeError::Singular { what: "coupled stiffness matrix" })?;
    let mut v = DVector::zeros(n);
    let residual = &f0 - stiffness_times(&couplings0, &x);
    let mut a = mass_lu.solve(&residual).ok_or(BridgeError::Singular { what: "coupled mass matrix" })?;

    let sw_midspan = {
        let f = system.self_weight.rows(n_v, n - n_v).into_owned();
        bridge.matrices.static_response(&f).ok_or(BridgeError::Singular { what: "bridge stiffness" })?
    };
    let probes: Vec<PointShape> = PROBES.iter().filter_map(|p| bridge.beam().point(p * bridge.beam().length)).collect();
    let sw_at: Vec<f64> = probes.iter().map(|p| p.value(sw_midspan.as_slice())).collect();
    let (heave, pitch) = match vehicle.model() {
        Some(m) => (m.dofs.iter().position(|d| *d == "heave"), m.dofs.iter().position(|d| *d == "pitch")),
        None => (None, None),
    };
    let (contact_list, contact_names) = contacts(vehicle);
    let mut history = CrossingHistory {
        dt,
        time: Vec::with_capacity(steps + 1),
        front_position: Vec::with_capacity(steps + 1),
        displacement: Default::default(),
        acceleration: Default::default(),
        body_displacement: Vec::new(),
        body_accel: Vec::new(),
        pitch_accel: Vec::new(),
        contact_force: vec![Vec::with_capacity(steps + 1); contact_list.len()],
        contact_names,
        on_bridge: Vec::with_capacity(steps + 1),
        self_weight_midspan: sw_at[1],
    };
    let length = bridge.beam().length;
    let mut record = |t: f64, x: &DVector<f64>, v: &DVector<f64>, a: &DVector<f64>, couplings: &[Coupling]| {
        history.time.push(t);
        let front = speed * t - crossing.approach;
        history.front_position.push(front);
        let rear = front - vehicle.length();
        history.on_bridge.push(front >= 0.0 && rear <= length);
        let (qb, ab) = (&x.as_slice()[n_v..], &a.as_slice()[n_v..]);
        for (k, p) in probes.iter().enumerate() {
            history.displacement[k].push(p.value(qb) - sw_at[k]);
            history.acceleration[k].push(p.value(ab));
        }
        if let Some(h) = heave {
            history.body_displacement.push(x[h]);
            history.body_accel.push(a[h]);
        }
        if let Some(p) = pitch {
            history.pitch_accel.push(a[p]);
        }
        let mut spring = couplings.iter();
        for (i, contact) in contact_list.iter().enumerate() {
            let force = match contact.spring {
                Some(_) => {
                    let c = spring.next().expect("one coupling per spring contact");
                    let delta = c.road - c.g.dot(x);
                    let rate = c.road_rate - c.g.dot(v) + speed * c.s.dot(x);
                    system.gravity() * contact.load + c.k * delta + c.c * rate
                }
                None => contact.load,
            };
            history.contact_force[i].push(force);
        }
    };
    record(0.0, &x, &v, &a, &couplings0);

    for step in 1..=steps {
        let t = step as f64 * dt;
        let (f, couplings) = system.at(t);
        let mass_part = &x * a0 + &v * a2 + &a * a3;
        let damping_part = &x * a1 + &v * a4 + &a * a5;
        let b = f + &system.mass * mass_part + damping_times(&couplings, &damping_part);
        let y = lu.solve(&b).ok_or(BridgeError::Singular { what: "Newmark effective stiffness" })?;
        let x_new = if couplings.is_empty() {
            y
        } else {
            let m = couplings.len();
            let mut z = DMatrix::zeros(n, m);
            let mut w = DMatrix::zeros(n, m);
            for (j, c) in couplings.iter().enumerate() {
                let zj = lu.solve(&c.g).ok_or(BridgeError::Singular { what: "Newmark effective stiffness" })?;
                z.set_column(j, &zj);
                w.set_column(j, &(&c.g * (c.k + a1 * c.c) - &c.s * (c.c * speed)));
            }
            let capacitance = DMatrix::identity(m, m) + w.transpose() * &z;
            let correction = capacitance
                .lu()
                .solve(&(w.transpose() * &y))
                .ok_or(BridgeError::Singular { what: "contact coupling" })?;
            &y - &z * correction
        };
        let a_new = (&x_new - &x) * a0 - &v * a2 - &a * a3;
        let v_new = &v + (&a * (1.0 - GAMMA) + &a_new * GAMMA) * dt;
        x = x_new;
        v = v_new;
        a = a_new;
        record(t, &x, &v, &a, &couplings);
    }
    Ok(history)
}
