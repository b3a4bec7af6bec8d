//! The car standing on a flat pad: body heave, pitch and roll and each
//! wheel's travel such that springs, bar, bump stops and tyres carry the
//! weight, four corners on springs with the warp they carry
//! (`docs/statics.md`, "Equilibrium").
//!
//! Unknowns x = (h, theta, phi, z_fl, z_fr, z_rl, z_rr): the body's rise
//! [m], pitch (rear up positive) [rad] and roll (left up positive, ISO
//! roll) [rad] from the design position, and each wheel's travel from
//! design relative to the body, bump positive [m]. Small body rotations:
//! the body rises by u_k = h + theta s_k + phi y_k at corner k (s_k behind
//! the front axle, y_k = +-track/2), and the wheel centre by u_k + z_k.
//!
//! Potential: V = V_springs(z) + sum_k V_tyre,k + m_s g Z_s + sum_k m_u,k g
//! (u_k + z_k), with the tyre a vertical spring of the axle's `tyre_rate`
//! that lifts off: T_k = k_t max(0, d_k - u_k - z_k), where d_k = F_k / k_t
//! is its deflection at the design position under the nominal corner load
//! F_k (half the axle's weight: the hardpoints' wheel centre height is the
//! loaded radius at that load). The equilibrium grad V = 0 reads
//! - heave: sum_k T_k = m g (the corner weights sum to the weight exactly),
//! - pitch: sum_k (T_k - m_u,k g) s_k = m_s g s_s,
//! - roll:  sum_k (T_k - m_u,k g) y_k = 0,
//! - wheel: T_k = m_u,k g + S_k(z) (the suspension force of `axle_springs`),
//!
//! solved by Newton's method with the Hessian sum_k k_t a_k a_k^T +
//! diag(0, K_front, K_rear) (a_k = d(u_k + z_k)/dx, K the elastic tangent),
//! to a force residual of 1e-9 m g.

use nalgebra::{SMatrix, SVector};
use serde::Serialize;

use super::adjuster::CORNER_NAMES;
use super::axle_springs::{AxleForces, AxleSprings, Unposable};
use crate::kinematics::{CornerState, Resolved};
use crate::ride::{MassBreakdown, critical_damping, mass_breakdown, natural_frequency, series};
use crate::setup::{Axle, Setup};
use crate::units::STANDARD_GRAVITY as G;

type State = SVector<f64, 7>;

/// Newton's force tolerance as a share of the weight [-].
const TOLERANCE: f64 = 1e-9;
const MAX_ITERATIONS: usize = 60;
/// Largest Newton step of a wheel travel or the body rise [m].
const MAX_STEP: f64 = 0.01;
/// Step of the central differences of the tangent rates [m].
const RATE_STEP: f64 = 1e-5;

/// Why the pad has no equilibrium to show.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StaticsError {
    /// The setup's masses cannot be split (validation reports why).
    #[error("the mass breakdown cannot be computed (see `check`)")]
    Mass,
    /// The linkage cannot reach a position the solve needs.
    #[error(transparent)]
    Linkage(#[from] Unposable),
    /// Newton did not converge or the car has no stiffness somewhere.
    #[error("no static equilibrium found: {0}")]
    NoEquilibrium(String),
    /// A spring's free length is less than its compression at the static
    /// position: its length there, free length less compression, would be
    /// negative (a coil is solid long before).
    #[error(
        "{axle}.pad.spring_free_length = {:.1} mm is less than the spring's compression at the static position, \
         {:.1} mm: the spring would be shorter than nothing; give its real free length (or less preload)",
        free * 1e3,
        compression * 1e3
    )]
    SpringTooShort {
        /// `front` or `rear`.
        axle: &'static str,
        /// The free length [m].
        free: f64,
        /// The compression at the static position [m].
        compression: f64,
    },
}

/// The car on the pad, ready to solve: built once per setup (or edit).
#[derive(Debug, Clone)]
pub struct Pad {
    axles: [AxleSprings; 2],
    mass: MassBreakdown,
    /// y of each corner's contact patch, fl fr rl rr [m].
    lateral: [f64; 4],
    /// s of each corner behind the front axle [m].
    longitudinal: [f64; 4],
    tyre_rate: [f64; 2],
    unsprung: [f64; 4],
    nominal: [f64; 4],
    design_ride_height: [Option<f64>; 2],
    free_length: [Option<f64>; 2],
    /// Typed static camber, toe and camber gain in roll, per axle (without hardpoints).
    alignment: [(f64, f64, f64); 2],
    /// Damping at the wheel per wheel in heave and in roll, per axle [N s/m]
    /// (`ride`'s, at the design position: the dampers are linear).
    wheel_damping: [(f64, f64); 2],
    measured: Measured,
}

/// Damping at the wheel, per wheel, in heave and roll [N s/m]: what `ride`
/// refers the axle's linear dampers to the wheel with (`docs/ride.md`).
fn wheel_damping(axle: &Axle) -> (f64, f64) {
    use crate::ride::installation::{AxleInstallation, heave_rate, roll_rate};
    let c = AxleInstallation::of(axle).damping_matrix();
    (heave_rate(&c), roll_rate(&c))
}

/// Measured values from the setup sheet, fl fr rl rr.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Measured {
    load: [Option<f64>; 4],
    ride_height: [Option<f64>; 4],
}

/// One corner standing on the pad (SI: N, m, rad).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CornerStatic {
    /// Wheel load on the pad, the corner weight as a force [N].
    pub load: f64,
    /// Ride height at the corner: the design ride height plus the body's rise
    /// there [m]; none without `pad.design_ride_height`.
    pub ride_height: Option<f64>,
    /// The body's rise at the corner from the design position [m].
    pub ride_height_change: f64,
    /// Spring force (decoupled: the axle's heave spring) [N].
    pub spring_force: f64,
    /// Spring compression from free (decoupled: the heave spring) [m].
    pub spring_compression: f64,
    /// Spring length: the free length less the compression [m]; none without
    /// `pad.spring_free_length`.
    pub spring_length: Option<f64>,
    /// Bump-stop force at the wheel [N].
    pub bump_stop_force: f64,
    /// Wheel travel from the design position, bump positive [m].
    pub travel: f64,
    /// Camber to the pad, negative top-in [rad].
    pub camber: f64,
    /// Toe to the car's centreline, positive toe-in [rad].
    pub toe: f64,
    /// Corner weight from the scales (`sheet.corner_weight`) as a force [N].
    pub measured_load: Option<f64>,
    /// Ride height as measured (`sheet.ride_height`) [m].
    pub measured_ride_height: Option<f64>,
}

/// The four corners by name.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Corners {
    /// Front left.
    pub fl: CornerStatic,
    /// Front right.
    pub fr: CornerStatic,
    /// Rear left.
    pub rl: CornerStatic,
    /// Rear right.
    pub rr: CornerStatic,
}

impl Corners {
    /// fl, fr, rl, rr.
    pub fn all(&self) -> [&CornerStatic; 4] {
        [&self.fl, &self.fr, &self.rl, &self.rr]
    }
}

/// One axle's rates at the equilibrium.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AxleStatic {
    /// Mean ride height of the two corners [m]; none without a design ride height.
    pub ride_height: Option<f64>,
    /// Tangent wheel rate per wheel in heave at the equilibrium [N/m].
    pub heave_wheel_rate: f64,
    /// Tangent wheel rate per wheel in roll at the equilibrium [N/m].
    pub roll_wheel_rate: f64,
    /// Heave ride frequency of the corner: the heave wheel rate in series
    /// with the tyre, on the corner's sprung mass [Hz].
    pub ride_frequency: f64,
    /// Quarter-car damping ratio in heave: the wheel damping over the
    /// critical damping 2 sqrt(k m) of the heave ride rate (the tangent
    /// wheel rate in series with the tyre) on the corner's sprung mass [-].
    pub heave_damping_ratio: f64,
    /// The same in roll, with the roll wheel rate and roll wheel damping [-].
    pub roll_damping_ratio: f64,
}

/// The two axles by name.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Axles {
    /// Front axle.
    pub front: AxleStatic,
    /// Rear axle.
    pub rear: AxleStatic,
}

/// The car's static equilibrium on the pad.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Equilibrium {
    /// Each corner.
    pub corners: Corners,
    /// Each axle's ride height and rates.
    pub axles: Axles,
    /// (FR + RL) / total load [fraction].
    pub cross_weight: f64,
    /// (FL + FR) / total load [fraction].
    pub front_weight: f64,
    /// atan((rear - front ride height) / wheelbase), nose down positive
    /// [rad]; none without both design ride heights.
    pub rake: Option<f64>,
    /// Body rise at the origin (front axle, centreline) from design [m].
    pub heave: f64,
    /// Body pitch from design, rear up positive [rad].
    pub pitch: f64,
    /// Body roll from design, left up positive [rad].
    pub roll: f64,
    /// Sum of the corner loads: the car's weight [N].
    pub total_load: f64,
    /// Cross weight of the measured corner weights, when all four are given [fraction].
    pub measured_cross_weight: Option<f64>,
    /// Newton iterations taken [-].
    pub iterations: usize,
}

fn axle(setup: &Setup, a: usize) -> &Axle {
    if a == 0 { &setup.front } else { &setup.rear }
}

impl Pad {
    /// The pad model of a resolved setup (kinematic values in, adjusters
    /// applied).
    pub fn new(resolved: &Resolved) -> Result<Pad, StaticsError> {
        let setup: &Setup = resolved;
        let mass = mass_breakdown(setup).ok_or(StaticsError::Mass)?;
        let wheelbase = setup.geometry.wheelbase.si();
        let half = [setup.front.track.si() / 2.0, setup.rear.track.si() / 2.0];
        let lateral = [half[0], -half[0], half[1], -half[1]];
        let longitudinal = [0.0, 0.0, wheelbase, wheelbase];
        let unsprung = [0, 0, 1, 1].map(|a| mass.unsprung_corner(a == 0));
        let nominal = [0, 0, 1, 1].map(|a| mass.axle_total(a == 0) / 2.0 * G);
        let mut axles = Vec::with_capacity(2);
        for a in 0..2 {
            let sprung_corner = mass.sprung_corner(a == 0) * G;
            axles.push(AxleSprings::new(axle(setup, a), a, |s| implied_preload(s, sprung_corner))?);
        }
        let mut measured = Measured::default();
        for a in 0..2 {
            if let Some(sheet) = &axle(setup, a).sheet {
                for s in 0..2 {
                    let pick = |left: f64, right: f64| if s == 0 { left } else { right };
                    measured.load[2 * a + s] = sheet.corner_weight.map(|w| pick(w.left.si(), w.right.si()) * G);
                    measured.ride_height[2 * a + s] = sheet.ride_height.map(|h| pick(h.left.si(), h.right.si()));
                }
            }
        }
        let alignment = [0, 1].map(|a| {
            let al = axle(setup, a).alignment.as_ref();
            al.map_or((0.0, 0.0, 1.0), |al| (al.static_camber.si(), al.toe.si(), al.camber_gain_roll.si()))
        });
        let pad_of = |a: usize| axle(setup, a).pad.as_ref();
        let [front, rear]: [AxleSprings; 2] = axles.try_into().expect("two axles");
        Ok(Pad {
            axles: [front, rear],
            mass,
            lateral,
            longitudinal,
            tyre_rate: [setup.front.tyre_rate.si(), setup.rear.tyre_rate.si()],
            unsprung,
            nominal,
            design_ride_height: [0, 1].map(|a| pad_of(a).and_then(|p| p.design_ride_height).map(|h| h.si())),
            free_length: [0, 1].map(|a| pad_of(a).and_then(|p| p.spring_free_length).map(|l| l.si())),
            alignment,
            wheel_damping: [wheel_damping(&setup.front), wheel_damping(&setup.rear)],
            measured,
        })
    }

    /// This pad with axle `a`'s springs rebuilt from `setup` (an adjuster
    /// of that axle moved: nothing else of the car changes), at a fraction
    /// of [`Pad::new`]'s cost.
    pub fn with_axle_of(&self, setup: &Setup, a: usize) -> Result<Pad, StaticsError> {
        let sprung_corner = self.mass.sprung_corner(a == 0) * G;
        let mut pad = self.clone();
        pad.axles[a] = AxleSprings::new(axle(setup, a), a, |s| implied_preload(s, sprung_corner))?;
        pad.wheel_damping[a] = wheel_damping(axle(setup, a));
        Ok(pad)
    }

    /// The car's weight [N].
    pub fn weight(&self) -> f64 {
        self.mass.total * G
    }

    /// Solve the equilibrium from the design position.
    pub fn solve(&self) -> Result<Equilibrium, StaticsError> {
        self.solve_from(State::zeros())
    }

    /// Solve from a nearby equilibrium's state (an adjuster moved a little).
    pub fn solve_near(&self, near: &Equilibrium) -> Result<Equilibrium, StaticsError> {
        let c = near.corners.all();
        self.solve_from(State::from([
            near.heave,
            near.pitch,
            near.roll,
            c[0].travel,
            c[1].travel,
            c[2].travel,
            c[3].travel,
        ]))
    }

    /// Solve from a start state (a nearby equilibrium's unknowns).
    fn solve_from(&self, mut x: State) -> Result<Equilibrium, StaticsError> {
        let mut starts: [Option<[CornerState; 2]>; 2] = [None, None];
        let scale = [1.0, self.mass.wheelbase, self.lateral[0].max(self.lateral[2]) * 2.0, 1.0, 1.0, 1.0, 1.0];
        for iteration in 1..=MAX_ITERATIONS {
            let forces = self.forces(&x, &mut starts)?;
            let (gradient, hessian) = self.gradient(&x, &forces);
            let worst = (0..7).map(|i| (gradient[i] / scale[i]).abs()).fold(0.0, f64::max);
            if !worst.is_finite() {
                return Err(StaticsError::NoEquilibrium("a force is not finite".into()));
            }
            if worst <= TOLERANCE * self.weight() {
                return self.report(&x, &forces, iteration, &mut starts);
            }
            let Some(mut step) = hessian.lu().solve(&gradient) else {
                return Err(StaticsError::NoEquilibrium(
                    "the car has no stiffness in some direction (a wheel off the pad with its spring loose?)".into(),
                ));
            };
            let big = [0, 3, 4, 5, 6].iter().map(|&i| step[i].abs()).fold(0.0, f64::max);
            if big > MAX_STEP {
                step *= MAX_STEP / big;
            }
            x -= step;
        }
        Err(StaticsError::NoEquilibrium(format!("Newton did not converge in {MAX_ITERATIONS} iterations")))
    }

    /// Both axles' forces at the wheel travels of `x`.
    fn forces(&self, x: &State, starts: &mut [Option<[CornerState; 2]>; 2]) -> Result<[AxleForces; 2], StaticsError> {
        let f = self.axles[0].forces([x[3], x[4]], &mut starts[0])?;
        let r = self.axles[1].forces([x[5], x[6]], &mut starts[1])?;
        Ok([f, r])
    }

    /// d(u_k + z_k)/dx for corner k.
    fn contact_row(&self, k: usize) -> State {
        let mut a = State::zeros();
        a[0] = 1.0;
        a[1] = self.longitudinal[k];
        a[2] = self.lateral[k];
        a[3 + k] = 1.0;
        a
    }

    /// Tyre load of corner k at `x` [N], and whether it touches the pad.
    fn tyre(&self, x: &State, k: usize) -> (f64, bool) {
        let kt = self.tyre_rate[k / 2];
        let deflection = self.nominal[k] / kt - self.contact_row(k).dot(x);
        (kt * deflection.max(0.0), deflection > 0.0)
    }

    /// grad V and its Hessian (elastic suspension tangent) at `x`.
    fn gradient(&self, x: &State, forces: &[AxleForces; 2]) -> (State, SMatrix<f64, 7, 7>) {
        let mut gradient = State::zeros();
        let mut hessian = SMatrix::<f64, 7, 7>::zeros();
        gradient[0] = self.mass.sprung * G;
        gradient[1] = self.mass.sprung * G * self.mass.sprung_cg_x;
        for k in 0..4 {
            let (load, touching) = self.tyre(x, k);
            let a = self.contact_row(k);
            gradient += a * (self.unsprung[k] * G - load);
            gradient[3 + k] += forces[k / 2].wheel_force[k % 2];
            if touching {
                hessian += a * a.transpose() * self.tyre_rate[k / 2];
            }
        }
        for (a, f) in forces.iter().enumerate() {
            let mut block = hessian.fixed_view_mut::<2, 2>(3 + 2 * a, 3 + 2 * a);
            block += f.stiffness;
        }
        (gradient, hessian)
    }

    /// The report at the solution `x`.
    fn report(
        &self,
        x: &State,
        forces: &[AxleForces; 2],
        iterations: usize,
        starts: &mut [Option<[CornerState; 2]>; 2],
    ) -> Result<Equilibrium, StaticsError> {
        let (pitch, roll) = (x[1], x[2]);
        let body = nalgebra::Rotation3::from_axis_angle(&nalgebra::Vector3::y_axis(), pitch)
            * nalgebra::Rotation3::from_axis_angle(&nalgebra::Vector3::x_axis(), roll);
        let corner = |k: usize| {
            let (a, s) = (k / 2, k % 2);
            let f = &forces[a];
            let rise = x[0] + pitch * self.longitudinal[k] + roll * self.lateral[k];
            let (camber, toe) = match f.spin_axis {
                Some(axes) => (crate::kinematics::camber(body * axes[s]), crate::kinematics::toe(axes[s])),
                None => {
                    let (camber, toe, gain) = self.alignment[a];
                    let side = if s == 0 { 1.0 } else { -1.0 };
                    (camber - side * gain * roll, toe)
                }
            };
            CornerStatic {
                load: self.tyre(x, k).0,
                ride_height: self.design_ride_height[a].map(|h| h + rise),
                ride_height_change: rise,
                spring_force: f.spring_force[s],
                spring_compression: f.spring_compression[s],
                spring_length: self.free_length[a].map(|l| l - f.spring_compression[s]),
                bump_stop_force: f.bump_stop_force[s],
                travel: x[3 + k],
                camber,
                toe,
                measured_load: self.measured.load[k],
                measured_ride_height: self.measured.ride_height[k],
            }
        };
        let c = [0, 1, 2, 3].map(corner);
        for (k, corner) in c.iter().enumerate() {
            if let (Some(free), Some(length)) = (self.free_length[k / 2], corner.spring_length)
                && length <= 0.0
            {
                let axle = ["front", "rear"][k / 2];
                return Err(StaticsError::SpringTooShort { axle, free, compression: corner.spring_compression });
            }
        }
        let total: f64 = c.iter().map(|c| c.load).sum();
        let mut axles = Vec::with_capacity(2);
        for (a, start) in starts.iter_mut().enumerate() {
            axles.push(self.axle_rates(x, a, &c, start)?);
        }
        let rake = match (axles[0].ride_height, axles[1].ride_height) {
            (Some(f), Some(r)) => Some(((r - f) / self.mass.wheelbase).atan()),
            _ => None,
        };
        let measured_cross_weight = match self.measured.load {
            [Some(fl), Some(fr), Some(rl), Some(rr)] => Some((fr + rl) / (fl + fr + rl + rr)),
            _ => None,
        };
        Ok(Equilibrium {
            corners: Corners { fl: c[0], fr: c[1], rl: c[2], rr: c[3] },
            axles: Axles { front: axles[0], rear: axles[1] },
            cross_weight: (c[1].load + c[2].load) / total,
            front_weight: (c[0].load + c[1].load) / total,
            rake,
            heave: x[0],
            pitch,
            roll,
            total_load: total,
            measured_cross_weight,
            iterations,
        })
    }

    /// Axle `a`'s ride height and tangent rates (central differences of the
    /// suspension forces, so the linkage's geometric stiffness is in).
    fn axle_rates(
        &self,
        x: &State,
        a: usize,
        corners: &[CornerStatic; 4],
        start: &mut Option<[CornerState; 2]>,
    ) -> Result<AxleStatic, StaticsError> {
        let z = [x[3 + 2 * a], x[4 + 2 * a]];
        let mut k = nalgebra::Matrix2::zeros();
        for j in 0..2 {
            let mut up = z;
            let mut down = z;
            up[j] += RATE_STEP;
            down[j] -= RATE_STEP;
            let (fu, fd) = (self.axles[a].forces(up, start)?, self.axles[a].forces(down, start)?);
            for i in 0..2 {
                k[(i, j)] = (fu.wheel_force[i] - fd.wheel_force[i]) / (2.0 * RATE_STEP);
            }
        }
        let heave = (k[(0, 0)] + k[(0, 1)] + k[(1, 0)] + k[(1, 1)]) / 2.0;
        let roll = (k[(0, 0)] - k[(0, 1)] - k[(1, 0)] + k[(1, 1)]) / 2.0;
        let ride_height = match (corners[2 * a].ride_height, corners[2 * a + 1].ride_height) {
            (Some(l), Some(r)) => Some((l + r) / 2.0),
            _ => None,
        };
        let sprung_corner = self.mass.sprung_corner(a == 0);
        let (ride_heave, ride_roll) = (series(heave, self.tyre_rate[a]), series(roll, self.tyre_rate[a]));
        let (c_heave, c_roll) = self.wheel_damping[a];
        Ok(AxleStatic {
            ride_height,
            heave_wheel_rate: heave,
            roll_wheel_rate: roll,
            ride_frequency: natural_frequency(ride_heave, sprung_corner),
            heave_damping_ratio: c_heave / critical_damping(ride_heave, sprung_corner),
            roll_damping_ratio: c_roll / critical_damping(ride_roll, sprung_corner),
        })
    }
}

/// The coils' preload that makes the design position static under the
/// nominal sprung corner load `sprung_corner` [N]: each corner spring F =
/// W / g_i, the heave spring F = 2 W / (g_L + g_R); preload = F / k [m].
fn implied_preload(springs: &AxleSprings, sprung_corner: f64) -> [f64; 2] {
    let Ok(g) = springs.coil_installation_at_design(&mut None) else { return [0.0; 2] };
    let k = springs.coil_rate();
    if springs.decoupled() {
        let force = 2.0 * sprung_corner / (g[0][0] + g[0][1]);
        [force / k; 2]
    } else {
        [sprung_corner / g[0][0] / k, sprung_corner / g[1][1] / k]
    }
}

/// Names of the corners in report order (fl, fr, rl, rr).
pub fn corner_names() -> [&'static str; 4] {
    [CORNER_NAMES[0][0], CORNER_NAMES[0][1], CORNER_NAMES[1][0], CORNER_NAMES[1][1]]
}
