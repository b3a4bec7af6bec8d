//! The car as the handling models see it: masses and CG from
//! `ride::mass_breakdown`, lateral load transfer coefficients and roll
//! gradient from `ride::ride_report` (thesis section 3.5 as implemented in
//! `ride::load_transfer`), wheel positions about the CG, alignment,
//! steering, aero, anti-geometry and the tyres, all resolved to SI once so
//! that a steady-state solve allocates nothing.
//!
//! Wheel positions (ISO 8855, from the CG): front x = a, rear x = -b, left
//! y = +t/2, right y = -t/2, with a the CG's distance behind the front axle
//! and b = L - a (the rear arm l_r of `docs/thesis-corrections.md`, Appendix A).

use super::HandlingError;
use super::tyres::{AxleTyre, load_axle_tyre};
use crate::kinematics::Resolved;
use crate::ride::{AxleTransfer, mass_breakdown, ride_report};

use crate::setup::{Setup, SetupOrigin};

/// Front-left, front-right, rear-left, rear-right: the order of every
/// per-wheel array.
pub const WHEEL_NAMES: [&str; 4] = ["front_left", "front_right", "rear_left", "rear_right"];

/// One wheel's fixed data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wheel {
    /// Distance ahead of the CG [m].
    pub x: f64,
    /// Distance to the left of the CG [m].
    pub y: f64,
    /// 0 front, 1 rear.
    pub axle: usize,
    /// Left side.
    pub left: bool,
}

/// Alignment of one axle in SI.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct AxleAlignment {
    /// Static camber, negative top-in [rad].
    pub static_camber: f64,
    /// Camber change per unit body roll towards the wheel [rad/rad].
    pub camber_gain_roll: f64,
    /// Camber change per unit road-wheel steer, leaning into the turn [rad/rad].
    pub camber_gain_steer: f64,
    /// Static toe, positive toe-in [rad].
    pub toe: f64,
}

/// Aero in SI.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct AeroSi {
    /// Lift coefficient times area, downforce positive [m^2].
    pub cla: f64,
    /// Front share of the downforce [fraction].
    pub front_balance: f64,
    /// Air density [kg/m^3].
    pub air_density: f64,
}

/// Anti-geometry in SI.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct AntiSi {
    /// Slope of the front contact-patch-to-instant-centre line, h_ic / l_ic [-].
    pub front_slope: f64,
    /// Slope of the rear line [-].
    pub rear_slope: f64,
    /// Front share of braking [fraction].
    pub brake_front_share: f64,
    /// Front share of drive [fraction].
    pub drive_front_share: f64,
}

/// What the pitch model needs per axle (from the ride report).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PitchCompliance {
    /// Longitudinal transfer through the sprung mass per unit a_x, m_s h_s / L [kg].
    pub sprung_transfer_per_ax: f64,
    /// Whole longitudinal transfer per unit a_x, m h / L [kg].
    pub total_transfer_per_ax: f64,
    /// Heave wheel rate per wheel, front and rear [N/m].
    pub wheel_rate: [f64; 2],
    /// Tyre vertical rate per wheel, front and rear [N/m].
    pub tyre_rate: [f64; 2],
}

/// The resolved car.
#[derive(Debug, Clone)]
pub struct HandlingCar {
    /// Name of the car.
    pub name: String,
    /// Total mass with driver [kg].
    pub mass: f64,
    /// CG behind the front axle [m].
    pub a: f64,
    /// CG ahead of the rear axle [m].
    pub b: f64,
    /// Wheelbase [m].
    pub wheelbase: f64,
    /// CG height [m].
    pub cg_height: f64,
    /// Tracks, front and rear [m].
    pub track: [f64; 2],
    /// The four wheels, order [`WHEEL_NAMES`].
    pub wheels: [Wheel; 4],
    /// Static load of one wheel on each axle [N].
    pub static_wheel_load: [f64; 2],
    /// Lateral load transfer per g of each axle, by path (ride module) [N/g].
    pub lateral_transfer_per_g: [AxleTransfer; 2],
    /// Body roll per unit lateral acceleration [rad/(m/s^2)].
    pub roll_gradient: f64,
    /// Pitch stiffness and geometry per axle, from the ride report.
    pub pitch: PitchCompliance,
    /// Alignment, front and rear.
    pub alignment: [AxleAlignment; 2],
    /// Steering-wheel angle per road-wheel angle [-].
    pub steering_ratio: f64,
    /// Ackermann share [fraction]: 0 parallel, 1 full geometric Ackermann.
    pub ackermann: f64,
    /// Aerodynamic loads; None when the setup has no `[aero]` section.
    pub aero: Option<AeroSi>,
    /// Anti-dive/anti-squat geometry; None when the setup has none.
    pub anti: Option<AntiSi>,
    /// Tyres, front and rear, when the setup names them.
    pub tyres: [Option<AxleTyre>; 2],
    /// Things the user should know about the tyres (e.g. tyre_rate differs
    /// from the tyre file's); the resolution's warnings are on the `Resolved`.
    pub warnings: Vec<String>,
}

/// Relative difference between `tyre_rate` and the file's VERTICAL_STIFFNESS
/// above which a warning is given.
const TYRE_RATE_WARNING: f64 = 0.10;

impl HandlingCar {
    /// Build from a validated setup, reading its tyre files relative to
    /// `origin`. Axles without `tyre_file` have no tyre (load transfer still
    /// works; the yaw moment diagram needs both).
    pub fn from_setup(setup: &Resolved, origin: &SetupOrigin) -> Result<Self, HandlingError> {
        let front = load_axle_tyre(&setup.front, "front", origin)?;
        let rear = load_axle_tyre(&setup.rear, "rear", origin)?;
        Self::with_tyres(setup, [front, rear])
    }

    /// Build from a resolved setup with the given tyres. Axles with
    /// hardpoints use their kinematic roll centres and camber gains (the
    /// resolution's own warnings stay on `setup`; `warnings` holds the tyre's).
    pub fn with_tyres(setup: &Resolved, tyres: [Option<AxleTyre>; 2]) -> Result<Self, HandlingError> {
        let m = mass_breakdown(setup).ok_or(HandlingError::UnresolvedMass)?;
        let ride = ride_report(setup)?;
        let l = m.wheelbase;
        let a = m.cg_x;
        let b = l - a;
        let track = [setup.front.track.si(), setup.rear.track.si()];
        let wheels = [
            Wheel { x: a, y: track[0] / 2.0, axle: 0, left: true },
            Wheel { x: a, y: -track[0] / 2.0, axle: 0, left: false },
            Wheel { x: -b, y: track[1] / 2.0, axle: 1, left: true },
            Wheel { x: -b, y: -track[1] / 2.0, axle: 1, left: false },
        ];
        let alignment = [&setup.front, &setup.rear].map(|axle| {
            axle.alignment.map_or_else(AxleAlignment::default, |al| AxleAlignment {
                static_camber: al.static_camber.si(),
                camber_gain_roll: al.camber_gain_roll.si(),
                camber_gain_steer: al.camber_gain_steer.si(),
                toe: al.toe.si(),
            })
        });
        let warnings = tyre_rate_warnings(setup, &tyres);
        let anti = setup.anti_geometry.map(|g| AntiSi {
            front_slope: g.front_ic_height.si() / g.front_ic_length.si(),
            rear_slope: g.rear_ic_height.si() / g.rear_ic_length.si(),
            brake_front_share: g.brake_front_share.si(),
            drive_front_share: g.drive_front_share.si(),
        });
        Ok(HandlingCar {
            name: setup.car.name.clone(),
            mass: m.total,
            a,
            b,
            wheelbase: l,
            cg_height: m.cg_height,
            track,
            wheels,
            static_wheel_load: [ride.front.corner_load, ride.rear.corner_load],
            lateral_transfer_per_g: [ride.load_transfer.front, ride.load_transfer.rear],
            roll_gradient: ride.load_transfer.roll_gradient,
            pitch: PitchCompliance {
                sprung_transfer_per_ax: m.sprung * m.sprung_cg_height / l,
                total_transfer_per_ax: m.total * m.cg_height / l,
                wheel_rate: [ride.front.wheel_rate_heave, ride.rear.wheel_rate_heave],
                tyre_rate: [ride.front.tyre_rate, ride.rear.tyre_rate],
            },
            alignment,
            steering_ratio: setup.steering.map_or(1.0, |s| s.ratio.si()),
            ackermann: setup.steering.map_or(0.0, |s| s.ackermann.si()),
            aero: setup.aero.map(|ae| AeroSi {
                cla: ae.cla.si(),
                front_balance: ae.front_balance.si(),
                air_density: ae.density(),
            }),
            anti,
            tyres,
            warnings,
        })
    }

    /// The same car on linear tyres: each axle's tyre replaced by its
    /// cornering stiffness at the static wheel load (zero camber).
    pub fn linearised(&self) -> Result<Self, HandlingError> {
        let mut car = self.clone();
        for i in 0..2 {
            let tyre = self.tyre(i)?;
            car.tyres[i] = Some(tyre.linearised(self.static_wheel_load[i]));
        }
        Ok(car)
    }

    /// The tyre of axle `i` (0 front), or why there is none.
    pub fn tyre(&self, i: usize) -> Result<&AxleTyre, HandlingError> {
        self.tyres[i].as_ref().ok_or_else(|| HandlingError::MissingTyre {
            field: format!("{}.tyre_file", ["front", "rear"][i]),
            reason: "the yaw moment diagram needs a tyre property file (.tir) on both axles".into(),
        })
    }
}

/// The warnings a setup's typed tyre rates earn against its tyre files: an
/// axle whose `tyre_rate` differs from its `.tir`'s `VERTICAL_STIFFNESS` by
/// more than 10 % (`TYRE_RATE_WARNING`) is named with both rates, unless
/// the axle states why (`tyre_rate_reason`).
pub fn tyre_rate_warnings(setup: &Setup, tyres: &[Option<AxleTyre>; 2]) -> Vec<String> {
    let mut warnings = Vec::new();
    for (i, (name, axle)) in [("front", &setup.front), ("rear", &setup.rear)].into_iter().enumerate() {
        if let Some(file_rate) = tyres[i].as_ref().and_then(AxleTyre::vertical_rate) {
            let rate = axle.tyre_rate.si();
            let stated = axle.tyre_rate_reason.as_deref().is_some_and(|r| !r.trim().is_empty());
            if !stated && ((rate - file_rate) / file_rate).abs() > TYRE_RATE_WARNING {
                warnings.push(format!(
                    "{name}.tyre_rate = {:.1} N/mm differs from the tyre file's VERTICAL_STIFFNESS {:.1} N/mm \
                     by {:.0} %: ride and load transfer use tyre_rate",
                    rate / 1e3,
                    file_rate / 1e3,
                    100.0 * (rate - file_rate) / file_rate
                ));
            }
        }
    }
    warnings
}
