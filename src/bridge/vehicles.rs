//! The vehicles that cross the bridge (thesis section 2.3, Table 2.3).
//!
//! Every vehicle with DOFs is a [`RideModel`] of the ride-dynamics module
//! (DOFs about static equilibrium on a rigid road, upward positive, pitch
//! positive nose down, the body point above a contact moving
//! z - x theta with x ahead of the CG), so the same model runs over the
//! bridge here and over a rigid road in [`crate::dynamics::time_domain`].
//! The model's "tyres" (its `corners`) are the contact springs to the deck.
//!
//! - moving force: a constant force P, no DOFs;
//! - sprung mass (Yang & Yau benchmark): a mass m on a spring k (and
//!   damper c) whose lower end follows the contact point: 1 DOF;
//! - one-wheel vehicle (eqs. 2.90–2.92): body m_c on k_c, c_c above a wheel
//!   m_w on the tyre k_w, c_w: 2 DOF;
//! - two-wheel vehicle (eqs. 2.93–2.102 as corrected in `docs/thesis-corrections.md`):
//!   a half car, heave u_c, pitch theta, wheels u_wf, u_wr, front contact at
//!   l_f ahead of the CG and rear at l_r behind; the matrices come from the
//!   suspension energies (1/2) k_s (u_w - u_c + x theta)^2, so the
//!   heave–pitch coupling is -(k_sf l_f - k_sr l_r) in this sign convention
//!   and all matrices are symmetric; C(3,3) = c_sf + c_wf;
//! - half car of any setup: [`crate::dynamics::build_model`] with
//!   `ModelKind::Half`.
//!
//! Table 2.3 (c_w in N s/m, thesis corrections): weight bias 40 % front is read as the
//! sprung CG at l_f = 0.6 l behind the front axle (the body's weight shares
//! 40/60 between the axles); the wheels are equal.

use nalgebra::{DMatrix, DVector};

use super::BridgeError;
use crate::dynamics::model::{Corner, ModelDamper, ModelKind, RideModel, Track, build_model};

use crate::units::STANDARD_GRAVITY;

/// A vehicle that crosses the bridge.
#[derive(Debug, Clone, PartialEq)]
pub enum Vehicle {
    /// A constant vertical force moving at the speed, no DOFs.
    Force {
        /// Downward force [N].
        force: f64,
    },
    /// A model with DOFs; its corners are the contacts.
    Model {
        /// `sprung_mass`, `one_wheel`, `two_wheel` or `setup:<car name>`.
        name: String,
        /// Boxed: a ride model is much larger than a force.
        model: Box<RideModel>,
    },
}

/// Which vehicle of a config to run.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VehicleKind {
    /// A constant moving force (`[vehicles.force]`).
    Force,
    /// One mass on a spring and damper (`[vehicles.sprung_mass]`).
    SprungMass,
    /// The Table 2.3 one-wheel vehicle (`[vehicles.one_wheel]`).
    OneWheel,
    /// The Table 2.3 two-wheel vehicle (`[vehicles.two_wheel]`).
    TwoWheel,
    /// The half car of the config's setup file.
    Setup,
}

/// One-wheel vehicle of Table 2.3.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct OneWheel {
    /// Body mass m_c [kg].
    pub body_mass: f64,
    /// Suspension stiffness k_c [N/m].
    pub suspension_stiffness: f64,
    /// Suspension damping c_c [N s/m].
    pub suspension_damping: f64,
    /// Wheel mass m_w [kg].
    pub wheel_mass: f64,
    /// Tyre stiffness k_w [N/m].
    pub tyre_stiffness: f64,
    /// Tyre damping c_w [N s/m].
    pub tyre_damping: f64,
}

/// Two-wheel (half car) vehicle of Table 2.3.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TwoWheel {
    /// Body mass m_c [kg].
    pub body_mass: f64,
    /// Body pitch inertia I_c [kg m^2].
    pub pitch_inertia: f64,
    /// Front suspension stiffness k_sf [N/m].
    pub front_suspension_stiffness: f64,
    /// Rear suspension stiffness k_sr [N/m].
    pub rear_suspension_stiffness: f64,
    /// Front suspension damping c_sf [N s/m].
    pub front_suspension_damping: f64,
    /// Rear suspension damping c_sr [N s/m].
    pub rear_suspension_damping: f64,
    /// Mass of each wheel m_w [kg].
    pub wheel_mass: f64,
    /// Stiffness of each tyre k_w [N/m].
    pub tyre_stiffness: f64,
    /// Damping of each tyre c_w [N s/m].
    pub tyre_damping: f64,
    /// Wheelbase l [m].
    pub wheelbase: f64,
    /// Share of the body's weight on the front axle [-].
    pub front_weight_fraction: f64,
}

impl TwoWheel {
    /// The two-axle lorry of the thesis's Table 2.3 (17,735 kg body on a
    /// 3.3 m wheelbase), the vehicle its bridge examples run.
    pub const TABLE_2_3: TwoWheel = TwoWheel {
        body_mass: 17735.0,
        pitch_inertia: 1.47e5,
        front_suspension_stiffness: 2.47e6,
        rear_suspension_stiffness: 4.23e6,
        front_suspension_damping: 3e4,
        rear_suspension_damping: 4e4,
        wheel_mass: 1500.0,
        tyre_stiffness: 4e6,
        tyre_damping: 4e3,
        wheelbase: 3.3,
        front_weight_fraction: 0.4,
    };
}

fn contact(name: &'static str, behind: f64, dof: usize, n: usize, k: f64, c: f64, load: f64) -> Corner {
    let mut travel = vec![0.0; n];
    travel[dof] = 1.0;
    Corner {
        name,
        behind_front_axle: behind,
        track: Track::Centre,
        wheel_dof: dof,
        travel,
        tyre_rate: k,
        tyre_damping: c,
        static_load: load,
        bump_stop: None,
    }
}

fn positive(name: &'static str, value: f64, unit: &str) -> Result<(), BridgeError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(BridgeError::InvalidParameter { name, value, allowed: format!("a positive number of {unit}") })
    }
}

fn non_negative(name: &'static str, value: f64, unit: &str) -> Result<(), BridgeError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(BridgeError::InvalidParameter { name, value, allowed: format!("zero or a positive number of {unit}") })
    }
}

impl Vehicle {
    /// A moving constant force `force` [N], downward positive.
    pub fn force(force: f64) -> Result<Vehicle, BridgeError> {
        if !force.is_finite() {
            return Err(BridgeError::InvalidParameter {
                name: "vehicles.force.force",
                value: force,
                allowed: "a finite force in N".into(),
            });
        }
        Ok(Vehicle::Force { force })
    }

    /// A sprung mass `mass` [kg] on a spring `stiffness` [N/m] and damper `damping` [N s/m].
    pub fn sprung_mass(mass: f64, stiffness: f64, damping: f64) -> Result<Vehicle, BridgeError> {
        positive("vehicles.sprung_mass.mass", mass, "kg")?;
        positive("vehicles.sprung_mass.stiffness", stiffness, "N/m")?;
        non_negative("vehicles.sprung_mass.damping", damping, "N s/m")?;
        let model = RideModel {
            kind: ModelKind::Quarter,
            dofs: vec!["heave"],
            mass: DMatrix::from_element(1, 1, mass),
            damping: DMatrix::from_element(1, 1, damping),
            // The spring and damper act at the contact (its "tyre").
            dampers: Vec::new(),
            stiffness: DMatrix::from_element(1, 1, stiffness),
            corners: vec![contact("contact", 0.0, 0, 1, stiffness, damping, mass * STANDARD_GRAVITY)],
            wheelbase: 0.0,
        };
        Ok(Vehicle::Model { name: "sprung_mass".into(), model: Box::new(model) })
    }

    /// The one-wheel (2-DOF) vehicle (eq. 2.92).
    pub fn one_wheel(p: &OneWheel) -> Result<Vehicle, BridgeError> {
        positive("vehicles.one_wheel.body_mass", p.body_mass, "kg")?;
        positive("vehicles.one_wheel.suspension_stiffness", p.suspension_stiffness, "N/m")?;
        non_negative("vehicles.one_wheel.suspension_damping", p.suspension_damping, "N s/m")?;
        positive("vehicles.one_wheel.wheel_mass", p.wheel_mass, "kg")?;
        positive("vehicles.one_wheel.tyre_stiffness", p.tyre_stiffness, "N/m")?;
        non_negative("vehicles.one_wheel.tyre_damping", p.tyre_damping, "N s/m")?;
        let (kc, cc, kw, cw) = (p.suspension_stiffness, p.suspension_damping, p.tyre_stiffness, p.tyre_damping);
        let load = (p.body_mass + p.wheel_mass) * STANDARD_GRAVITY;
        let mut wheel = contact("wheel", 0.0, 1, 2, kw, cw, load);
        wheel.travel = vec![-1.0, 1.0];
        let model = RideModel {
            kind: ModelKind::Quarter,
            dofs: vec!["heave", "wheel"],
            mass: DMatrix::from_row_slice(2, 2, &[p.body_mass, 0.0, 0.0, p.wheel_mass]),
            damping: DMatrix::from_row_slice(2, 2, &[cc, -cc, -cc, cc + cw]),
            dampers: vec![ModelDamper::linear("suspension", vec![-1.0, 1.0], cc)?],
            stiffness: DMatrix::from_row_slice(2, 2, &[kc, -kc, -kc, kc + kw]),
            corners: vec![wheel],
            wheelbase: 0.0,
        };
        Ok(Vehicle::Model { name: "one_wheel".into(), model: Box::new(model) })
    }

    /// The two-wheel (4-DOF half car) vehicle (thesis corrections, eqs. 2.95–2.101).
    pub fn two_wheel(p: &TwoWheel) -> Result<Vehicle, BridgeError> {
        positive("vehicles.two_wheel.body_mass", p.body_mass, "kg")?;
        positive("vehicles.two_wheel.pitch_inertia", p.pitch_inertia, "kg m^2")?;
        positive("vehicles.two_wheel.front_suspension_stiffness", p.front_suspension_stiffness, "N/m")?;
        positive("vehicles.two_wheel.rear_suspension_stiffness", p.rear_suspension_stiffness, "N/m")?;
        non_negative("vehicles.two_wheel.front_suspension_damping", p.front_suspension_damping, "N s/m")?;
        non_negative("vehicles.two_wheel.rear_suspension_damping", p.rear_suspension_damping, "N s/m")?;
        positive("vehicles.two_wheel.wheel_mass", p.wheel_mass, "kg")?;
        positive("vehicles.two_wheel.tyre_stiffness", p.tyre_stiffness, "N/m")?;
        non_negative("vehicles.two_wheel.tyre_damping", p.tyre_damping, "N s/m")?;
        positive("vehicles.two_wheel.wheelbase", p.wheelbase, "m")?;
        if !(p.front_weight_fraction > 0.0 && p.front_weight_fraction < 1.0) {
            return Err(BridgeError::InvalidParameter {
                name: "vehicles.two_wheel.front_weight_fraction",
                value: p.front_weight_fraction,
                allowed: "a share strictly between 0 and 1 (e.g. \"40 %\")".into(),
            });
        }
        let l_f = (1.0 - p.front_weight_fraction) * p.wheelbase;
        let l_r = p.wheelbase - l_f;
        let n = 4;
        let mass =
            DMatrix::from_diagonal(&DVector::from_vec(vec![p.body_mass, p.pitch_inertia, p.wheel_mass, p.wheel_mass]));
        let (mut k, mut c) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
        let mut corners = Vec::new();
        let mut dampers = Vec::new();
        let body_weight = p.body_mass * STANDARD_GRAVITY;
        let axles = [
            ("front", 2, l_f, 0.0, p.front_suspension_stiffness, p.front_suspension_damping, p.front_weight_fraction),
            (
                "rear",
                3,
                -l_r,
                p.wheelbase,
                p.rear_suspension_stiffness,
                p.rear_suspension_damping,
                1.0 - p.front_weight_fraction,
            ),
        ];
        for (name, wheel, x, behind, ks, cs, share) in axles {
            // Suspension compression s = u_w - (u_c - x theta).
            let mut travel = vec![0.0; n];
            travel[0] = -1.0;
            travel[1] = x;
            travel[wheel] = 1.0;
            for i in 0..n {
                for j in 0..n {
                    k[(i, j)] += ks * travel[i] * travel[j];
                    c[(i, j)] += cs * travel[i] * travel[j];
                }
            }
            k[(wheel, wheel)] += p.tyre_stiffness;
            c[(wheel, wheel)] += p.tyre_damping;
            let load = share * body_weight + p.wheel_mass * STANDARD_GRAVITY;
            dampers.push(ModelDamper::linear(name, travel.clone(), cs)?);
            let mut corner = contact(name, behind, wheel, n, p.tyre_stiffness, p.tyre_damping, load);
            corner.travel = travel;
            corners.push(corner);
        }
        let model = RideModel {
            kind: ModelKind::Half,
            dofs: vec!["heave", "pitch", "wheel_front", "wheel_rear"],
            mass,
            damping: c,
            dampers,
            stiffness: k,
            corners,
            wheelbase: p.wheelbase,
        };
        Ok(Vehicle::Model { name: "two_wheel".into(), model: Box::new(model) })
    }

    /// The half car of a setup (`dynamics::build_model(setup, ModelKind::Half, ..)`).
    pub fn from_setup(setup: &crate::kinematics::Resolved) -> Result<Vehicle, BridgeError> {
        let model = build_model(setup, ModelKind::Half, true)?;
        Ok(Vehicle::Model { name: format!("setup:{}", setup.car.name), model: Box::new(model) })
    }

    /// Name for reports.
    pub fn name(&self) -> &str {
        match self {
            Vehicle::Force { .. } => "force",
            Vehicle::Model { name, .. } => name,
        }
    }

    /// Total static weight on the deck [N] (the force itself for a moving force).
    pub fn weight(&self) -> f64 {
        match self {
            Vehicle::Force { force } => *force,
            Vehicle::Model { model, .. } => model.corners.iter().map(|c| c.static_load).sum(),
        }
    }

    /// Largest distance of a contact behind the front one [m].
    pub fn length(&self) -> f64 {
        match self {
            Vehicle::Force { .. } => 0.0,
            Vehicle::Model { model, .. } => model.corners.iter().map(|c| c.behind_front_axle).fold(0.0, f64::max),
        }
    }

    /// The ride model, if the vehicle has DOFs.
    pub fn model(&self) -> Option<&RideModel> {
        match self {
            Vehicle::Force { .. } => None,
            Vehicle::Model { model, .. } => Some(model),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn symmetric(a: &DMatrix<f64>) -> bool {
        (a - a.transpose()).amax() <= 1e-12 * a.amax()
    }

    /// Errata 2.95–2.101: symmetric matrices with heave–pitch coupling
    /// -(k_sf l_f - k_sr l_r) (pitch nose down positive), C(3,3) = c_sf + c_wf,
    /// and static sag under gravity that matches hand statics: each tyre
    /// deflects by its axle load / k_w, the body over each axle by that plus
    /// its share of the body weight / k_s.
    #[test]
    fn two_wheel_matrices_are_symmetric_and_give_the_hand_statics() {
        let p = TwoWheel::TABLE_2_3;
        let Vehicle::Model { model, .. } = Vehicle::two_wheel(&p).unwrap() else { unreachable!() };
        assert!(symmetric(&model.mass) && symmetric(&model.stiffness) && symmetric(&model.damping));
        let (l_f, l_r) = (0.6 * 3.3, 0.4 * 3.3);
        let coupling = -(p.front_suspension_stiffness * l_f - p.rear_suspension_stiffness * l_r);
        assert!((model.stiffness[(0, 1)] - coupling).abs() < 1e-6 * coupling.abs());
        assert!((model.damping[(2, 2)] - (p.front_suspension_damping + p.tyre_damping)).abs() < 1e-9);
        let g = STANDARD_GRAVITY;
        let f = nalgebra::DVector::from_vec(vec![-p.body_mass * g, 0.0, -p.wheel_mass * g, -p.wheel_mass * g]);
        let x = model.stiffness.clone().lu().solve(&f).unwrap();
        let (front_body, rear_body) = (0.4 * p.body_mass * g, 0.6 * p.body_mass * g);
        let tyre_f = (front_body + p.wheel_mass * g) / p.tyre_stiffness;
        let tyre_r = (rear_body + p.wheel_mass * g) / p.tyre_stiffness;
        assert!((x[2] + tyre_f).abs() < 1e-12 && (x[3] + tyre_r).abs() < 1e-12);
        let body_front = x[0] - l_f * x[1];
        let body_rear = x[0] + l_r * x[1];
        assert!((body_front + tyre_f + front_body / p.front_suspension_stiffness).abs() < 1e-12);
        assert!((body_rear + tyre_r + rear_body / p.rear_suspension_stiffness).abs() < 1e-12);
        // Static loads add up to the weight.
        let total: f64 = model.corners.iter().map(|c| c.static_load).sum();
        assert!((total - (p.body_mass + 2.0 * p.wheel_mass) * g).abs() < 1e-6);
    }

    #[test]
    fn rejects_bad_parameters() {
        let mut p = TwoWheel::TABLE_2_3;
        p.front_weight_fraction = 1.2;
        assert!(Vehicle::two_wheel(&p).is_err());
        assert!(Vehicle::sprung_mass(-1.0, 1.0, 0.0).is_err());
        assert!(Vehicle::force(f64::NAN).is_err());
    }
}
