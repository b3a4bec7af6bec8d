//! Everything the kinematics reports at one axle position, computed from
//! the solved corners and their implicit-function velocities.
//!
//! Conventions (ISO 8855 body axes, left wheel reported; see
//! `docs/kinematics.md`):
//! - camber: negative top-in; from the outboard spin axis s,
//!   gamma = -atan2(s_z, hypot(s_x, s_y)); relative to the body, except in
//!   the roll sweep where it is relative to the ground line through both
//!   contact patches;
//! - toe: positive toe-in, tau = atan2(s_x, |s_y|);
//! - kingpin axis k = upper - lower ball joint: caster = atan2(-k_x, k_z)
//!   (top rearward positive), KPI = atan2(-side k_y, k_z) (top inboard
//!   positive);
//! - scrub radius: side (CP_y - G_y) with G the kingpin axis at ground
//!   height (positive when the axis meets the ground inboard of the contact
//!   patch); mechanical trail: G_x - CP_x (positive when G is ahead);
//! - instant centres from the upright's screw (v_c, omega): the point of the
//!   contact patch's transverse (front view) or longitudinal (side view)
//!   plane whose in-plane velocity vanishes;
//! - roll centre: intersection of the two lines through each contact patch
//!   normal to that patch's front-view velocity (through the front-view IC;
//!   valid also with the IC at infinity), height above the ground line and
//!   lateral position from its midpoint (positive left);
//! - anti-geometry (Milliken & Milliken, RCVD ch. 17): tan(theta) is the
//!   side-view path slope of the contact patch (outboard brakes) or wheel
//!   centre (inboard drive), d x / d z, signed towards the car's centre;
//!   anti = tan(theta) L / h x the axle's share of braking or drive.
//! - motion ratio: wheel travel per unit element compression in the
//!   sweep's mode m = (dz_L, dz_R)/dvar: MR = m_L / (g . m) with g the
//!   element's installation vector (`axle.rs`).

use nalgebra::Vector2;

use super::axle::{AxleKinematics, AxlePosition, Layout};
use super::derivatives::Velocity;
use super::geometry::V3;

/// What the outputs need beyond the linkage.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxleContext {
    /// Front axle (anti-dive direction and the side-view sign).
    pub front: bool,
    /// Wheelbase [m].
    pub wheelbase: f64,
    /// CG height [m].
    pub cg_height: f64,
    /// This axle's share of braking [fraction].
    pub brake_share: f64,
    /// This axle's share of drive [fraction].
    pub drive_share: f64,
}

/// The sweep's direction at a position: per unit sweep variable, the two
/// corners' (travel, rack) rates, and whether angles are relative to the
/// ground line (roll).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Direction {
    /// [corner][0 travel, 1 rack] per unit sweep variable.
    pub rates: [[f64; 2]; 2],
    /// Report camber and toe relative to the ground line through both patches.
    pub ground_frame: bool,
}

/// Outputs at one position; SI, radians; left wheel unless said otherwise.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct AxleOutputs {
    /// The sweep variable: wheel travel [m], roll angle [rad] or rack travel [m].
    pub travel: f64,
    /// Camber, negative top-in [rad].
    pub camber: f64,
    /// Toe, positive toe-in [rad].
    pub toe: f64,
    /// Caster, kingpin top rearward positive [rad].
    pub caster: f64,
    /// Kingpin inclination, top inboard positive [rad].
    pub kpi: f64,
    /// Scrub radius, kingpin ground point inboard of the patch positive [m].
    pub scrub: f64,
    /// Mechanical trail, kingpin ground point ahead of the patch positive [m].
    pub trail: f64,
    /// Change of the distance between the contact patches [m].
    pub track_change: f64,
    /// Change of the wheelbase from this axle's left patch, longer positive [m].
    pub wheelbase_change: f64,
    /// Heave element (decoupled) or left corner spring length [m].
    pub spring_length: f64,
    /// Wheel travel per unit element compression in the sweep's mode [-]
    /// (roll sweep of a decoupled axle: the roll element).
    pub motion_ratio: f64,
    /// Roll centre height above the ground line [m].
    pub rc_height: f64,
    /// Roll centre lateral position from the patches' midpoint, left positive [m].
    pub rc_lateral: f64,
    /// Anti-dive (front) or anti-lift (rear) in braking [fraction].
    pub anti_dive: f64,
    /// Anti-lift (front) or anti-squat (rear) under drive [fraction].
    pub anti_squat: f64,
    /// Heave-mode motion ratio of the heave element or corner spring [-].
    pub heave_motion_ratio: f64,
    /// Roll-mode motion ratio of the roll element (decoupled) or corner spring [-].
    pub roll_motion_ratio: f64,
    /// Bar (or roll element) motion ratio, single wheel: wheel travel per drop-link-end travel [-].
    pub bar_motion_ratio: Option<f64>,
    /// Camber change per unit sweep variable [rad/m or rad/rad].
    pub camber_gain: f64,
    /// Toe change per unit sweep variable [rad/m or rad/rad].
    pub bump_steer: f64,
    /// Front-view instant centre (y, z), left corner [m]; none at infinity.
    pub fvic: Option<[f64; 2]>,
    /// Side-view instant centre (x, z), left corner [m]; none at infinity.
    pub svic: Option<[f64; 2]>,
    /// Wheel-centre travels, left and right [m].
    pub wheel_travel: [f64; 2],
}

/// Camber of an outboard spin axis [rad].
pub fn camber(s: V3) -> f64 {
    -s.z.atan2(s.x.hypot(s.y))
}

/// d camber for a change ds of the spin axis.
fn camber_rate(s: V3, ds: V3) -> f64 {
    let h = s.x.hypot(s.y);
    let dh = (s.x * ds.x + s.y * ds.y) / h;
    -(h * ds.z - s.z * dh) / (h * h + s.z * s.z)
}

/// Toe of an outboard spin axis, toe-in positive [rad].
pub fn toe(s: V3) -> f64 {
    s.x.atan2(s.y.abs())
}

fn toe_rate(s: V3, ds: V3) -> f64 {
    let ay = s.y.abs();
    let day = s.y.signum() * ds.y;
    (ay * ds.x - s.x * day) / (s.x * s.x + ay * ay)
}

/// Intersection of 2-D lines p1 + a d1 and p2 + b d2, if not parallel.
fn intersect(p1: Vector2<f64>, d1: Vector2<f64>, p2: Vector2<f64>, d2: Vector2<f64>) -> Option<Vector2<f64>> {
    let det = d1.x * (-d2.y) - d1.y * (-d2.x);
    if det.abs() < 1e-14 * d1.norm() * d2.norm() {
        return None;
    }
    let rhs = p2 - p1;
    let a = (rhs.x * (-d2.y) - rhs.y * (-d2.x)) / det;
    Some(p1 + d1 * a)
}

/// Motion ratio of an element with installation `g` in mode `m` [-].
pub fn mode_ratio(g: Vector2<f64>, m: Vector2<f64>) -> f64 {
    m.x / g.dot(&m)
}

/// All outputs at position `p` of axle `k`, moving along direction `dir`.
pub fn axle_outputs(
    k: &AxleKinematics,
    p: &AxlePosition,
    dir: &Direction,
    ctx: &AxleContext,
    travel: f64,
) -> AxleOutputs {
    let [cl, cr] = k.corners();
    let (gl, gr) = (&cl.geometry, &cr.geometry);
    let (ql, qr) = (&p.corners[0], &p.corners[1]);
    let cp = [ql.contact_patch(gl), qr.contact_patch(gr)];
    let spin = [ql.spin_axis(gl), qr.spin_axis(gr)];
    // Velocities of each corner per unit sweep variable, and per unit own travel.
    let along =
        |i: usize| Velocity::combine(&p.velocities[i][0], dir.rates[i][0], &p.velocities[i][1], dir.rates[i][1]);
    let sweep_v = [along(0), along(1)];
    // Velocity of the upright's material point at the patch: the tyre force
    // acts on the upright there (braked wheel); laterally and vertically it
    // equals the patch's own motion.
    let centre = [ql.wheel_centre, qr.wheel_centre];
    let cp_rate = |i: usize, v: &Velocity| v.of_upright_point(centre[i], cp[i]);
    let cp_sweep = [cp_rate(0, &sweep_v[0]), cp_rate(1, &sweep_v[1])];

    // Ground line through both patches (front view) and its rate.
    let dy = cp[0].y - cp[1].y;
    let dz = cp[0].z - cp[1].z;
    let beta = dz.atan2(dy);
    let dbeta = (dy * (cp_sweep[0].z - cp_sweep[1].z) - dz * (cp_sweep[0].y - cp_sweep[1].y)) / (dy * dy + dz * dz);
    let (s, omega) = if dir.ground_frame {
        let rot = nalgebra::Rotation3::from_axis_angle(&V3::x_axis(), -beta);
        (rot * spin[0], rot * sweep_v[0].omega - V3::x() * dbeta)
    } else {
        (spin[0], sweep_v[0].omega)
    };
    let ds = omega.cross(&s);

    let side = gl.side.sign();
    let upper = ql.upright(gl, gl.upper_outer);
    let lower = ql.upright(gl, gl.lower_outer);
    let kp = (upper - lower).normalize();
    let ground = lower + kp * ((cp[0].z - lower.z) / kp.z);

    // Roll centre from each patch's own-travel front-view velocity.
    let normal_line = |i: usize| {
        let v = cp_rate(i, &p.velocities[i][0]);
        (Vector2::new(cp[i].y, cp[i].z), Vector2::new(-v.z, v.y))
    };
    let ((p1, d1), (p2, d2)) = (normal_line(0), normal_line(1));
    let mid = Vector2::new(cp[0].y + cp[1].y, cp[0].z + cp[1].z) / 2.0;
    let along_ground = Vector2::new(dy, dz).normalize();
    let up_ground = Vector2::new(-along_ground.y, along_ground.x);
    let (rc_height, rc_lateral) = match intersect(p1, d1, p2, d2) {
        Some(rc) => (up_ground.dot(&(rc - mid)), along_ground.dot(&(rc - mid))),
        None => (f64::NAN, f64::NAN),
    };

    // Instant centres of the left upright (own travel).
    let v = &p.velocities[0][0];
    let c = ql.wheel_centre;
    let fvic = (v.omega.x.abs() > 1e-12).then(|| {
        let rx = cp[0].x - c.x;
        let rz = (v.wheel_centre.y + v.omega.z * rx) / v.omega.x;
        let ry = (v.omega.y * rx - v.wheel_centre.z) / v.omega.x;
        [c.y + ry, c.z + rz]
    });
    let svic = (v.omega.y.abs() > 1e-12).then(|| {
        let ry = cp[0].y - c.y;
        [c.x + (v.wheel_centre.z + v.omega.x * ry) / v.omega.y, c.z + (v.omega.z * ry - v.wheel_centre.x) / v.omega.y]
    });
    let toward_centre = if ctx.front { 1.0 } else { -1.0 };
    let cp_own = cp_rate(0, v);
    let tan_brake = toward_centre * cp_own.x / cp_own.z;
    let tan_drive = toward_centre * v.wheel_centre.x / v.wheel_centre.z;
    let lh = ctx.wheelbase / ctx.cg_height;

    // Elements.
    let g_spring = k.spring_installation(p);
    let g_lever = k.lever_installation(p);
    let mut mode = Vector2::new(dir.rates[0][0], dir.rates[1][0]);
    if mode.norm() == 0.0 {
        mode = Vector2::new(1.0, 1.0);
    }
    let heave = Vector2::new(1.0, 1.0);
    let roll = Vector2::new(1.0, -1.0);
    let roll_sweep = mode.x * mode.y < 0.0;
    let (motion_ratio, heave_mr, roll_mr, bar_mr) = match k.layout {
        Layout::Decoupled => {
            let element = if roll_sweep { g_lever } else { g_spring };
            (mode_ratio(element, mode), mode_ratio(g_spring, heave), mode_ratio(g_lever, roll), Some(1.0 / g_lever.x))
        }
        Layout::Corner { bar } => {
            (mode_ratio(g_spring, mode), 1.0 / g_spring.x, 1.0 / g_spring.x, bar.then(|| 1.0 / g_lever.x))
        }
    };
    let static_cp = [gl.contact_patch(), gr.contact_patch()];
    let static_track = static_cp[0].y - static_cp[1].y;
    AxleOutputs {
        travel,
        camber: camber(s),
        toe: toe(s),
        caster: (-kp.x).atan2(kp.z),
        kpi: (-side * kp.y).atan2(kp.z),
        scrub: side * (cp[0].y - ground.y),
        trail: ground.x - cp[0].x,
        track_change: (cp[0].y - cp[1].y) - static_track,
        wheelbase_change: toward_centre * (cp[0].x - static_cp[0].x),
        spring_length: k.spring_length(p),
        motion_ratio,
        rc_height,
        rc_lateral,
        anti_dive: tan_brake * lh * ctx.brake_share,
        anti_squat: tan_drive * lh * ctx.drive_share,
        heave_motion_ratio: heave_mr,
        roll_motion_ratio: roll_mr,
        bar_motion_ratio: bar_mr,
        camber_gain: camber_rate(s, ds),
        bump_steer: toe_rate(s, ds),
        fvic,
        svic,
        wheel_travel: [ql.wheel_centre.z - gl.wheel_centre.z, qr.wheel_centre.z - gr.wheel_centre.z],
    }
}
