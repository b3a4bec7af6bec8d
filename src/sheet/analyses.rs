//! The analyses a sheet reports, each computed once by the module that owns
//! it, so the sheet never re-derives a number:
//!
//! - static ride: [`crate::ride::ride_report`];
//! - dampers: [`crate::damper::damper_sites`], their curves and the
//!   effective damping ratios of [`crate::damper::damping_readouts`];
//! - the car on the setup pad: [`crate::statics::Pad`]'s equilibrium (ride
//!   heights, corner weights, cross weight, rake, camber and toe), or why
//!   it has none;
//! - caster per axle: the kinematics at the design position
//!   ([`crate::kinematics::Resolved::kinematics`]) with hardpoints, else
//!   the sheet's `caster`;
//! - ride on roads: [`crate::dynamics::scenario::spectral_run`] (half car,
//!   spectral RMS) on the car's own road
//!   ([`crate::dynamics::scenario_file::own_scenario`]: the setup's
//!   `[scenario]`, else ISO 8608 class C at 60 km/h);
//! - transmissibility: the quarter car's body-over-road displacement gain,
//!   |z_s / z_r| = |a_s / z_r| / (2 pi f)^2 from [`crate::dynamics::frf::road_gain_curves`];
//! - handling: [`crate::handling::yaw_moment_diagram`] at 15 m/s over
//!   beta -8..8 deg, delta -12..12 deg (the `ymd` command's default grid),
//!   when both axles name a tyre file.

use crate::damper::{DamperCurve, DamperSite, ModeRatios, damper_sites, damping_readouts};
use crate::dynamics::ModelKind;
use crate::dynamics::frf::road_gain_curves;
use crate::dynamics::metrics::RideMetrics;
use crate::dynamics::model::build_model;
use crate::dynamics::scenario::spectral_run;
use crate::dynamics::scenario_file::{NamedRun, own_scenario};
use crate::handling::tyres::AxleTyre;
use crate::handling::{HandlingCar, HandlingError, Ymd, YmdMode, YmdRequest, yaw_moment_diagram};
use crate::ride::{MassBreakdown, RideReport, mass_breakdown, ride_report};
use crate::setup::SetupOrigin;
use crate::statics::{Equilibrium, Pad};

use super::SheetError;

/// Speed of the sheet's yaw moment diagram [m/s].
pub const YMD_SPEED: f64 = 15.0;
/// Velocity range of the damper curves and where table curves are read
/// for their high-speed slope [m/s] (the `damper` command's default).
pub const DAMPER_VMAX: f64 = 0.3;
/// Knee velocity of a linear damper drawn as a curve [m/s] (it has no knee;
/// any value gives the same straight line).
pub const LINEAR_KNEE: f64 = 0.05;

/// One road of the scenario with its spectral ride metrics.
#[derive(Debug, Clone, PartialEq)]
pub struct RoadResult {
    /// The road and speed of the run.
    pub run: NamedRun,
    /// Spectral RMS metrics of the full car on that road.
    pub metrics: RideMetrics,
}

/// A quarter car's transmissibility over frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct Transmissibility {
    /// `front` or `rear`.
    pub axle: &'static str,
    /// Frequencies [Hz].
    pub frequency: Vec<f64>,
    /// Body displacement over road displacement amplitude [-].
    pub gain: Vec<f64>,
}

/// The yaw moment diagram, or why the sheet has none.
#[derive(Debug, Clone, PartialEq)]
pub enum Handling {
    /// The diagram of the setup at the sheet's speed.
    Diagram(Box<Ymd>),
    /// The setup names no tyre file on an axle (the reason, for the note).
    NotAvailable(String),
}

/// Figures of an axle's `.tir` file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TyreFigures {
    /// VERTICAL_STIFFNESS [N/m].
    pub vertical_stiffness: f64,
    /// FNOMIN [N].
    pub nominal_load: f64,
}

/// Where an axle's caster on the sheet comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Caster {
    /// The kinematics of the axle's hardpoints at the design position [rad].
    Kinematics(f64),
    /// The sheet's typed `caster` (an axle without hardpoints) [rad].
    Sheet(f64),
    /// Neither: no hardpoints and no `sheet.caster`.
    Absent,
}

impl Caster {
    /// The caster angle, where known [rad].
    pub fn angle(self) -> Option<f64> {
        match self {
            Caster::Kinematics(c) | Caster::Sheet(c) => Some(c),
            Caster::Absent => None,
        }
    }
}

/// Every analysis of one setup.
#[derive(Debug, Clone, PartialEq)]
pub struct Analyses {
    /// The car on the setup pad, or why the statics found no equilibrium
    /// (the sheet prints the reason instead of failing).
    pub pad: Result<Equilibrium, String>,
    /// Caster of the front and rear axle.
    pub caster: [Caster; 2],
    /// Masses with driver and fuel (`ride::mass_breakdown`); none when the
    /// unsprung split cannot be had (validation reports it).
    pub mass: Option<MassBreakdown>,
    /// The ride report.
    pub ride: RideReport,
    /// Every damper site of the setup.
    pub sites: Vec<DamperSite>,
    /// The setup's own curve of each site, same order.
    pub curves: Vec<DamperCurve>,
    /// Effective damping ratios of each body mode from the setup's own curves (`damper::damping_readouts`).
    pub readouts: Vec<ModeRatios>,
    /// Spectral metrics on the car's own road (one run).
    pub roads: Vec<RoadResult>,
    /// Front and rear quarter-car transmissibility.
    pub transmissibility: Vec<Transmissibility>,
    /// The yaw moment diagram, or why there is none.
    pub handling: Handling,
    /// The `.tir` figures of the front and rear tyre files, where given.
    pub tyre_files: [Option<TyreFigures>; 2],
}

/// Log-spaced frequencies from 0.5 to 30 Hz [Hz].
fn frequencies() -> Vec<f64> {
    let (lo, hi, n) = (0.5_f64, 30.0_f64, 120);
    (0..n).map(|i| lo * (hi / lo).powf(i as f64 / (n - 1) as f64)).collect()
}

/// Compute every analysis of a validated `setup` read from `origin`.
pub fn analyse(setup: &crate::kinematics::Resolved, origin: &SetupOrigin) -> Result<Analyses, SheetError> {
    let ride = ride_report(setup)?;
    let sites = damper_sites(setup)?;
    let curves = sites.iter().map(|s| s.curve(LINEAR_KNEE)).collect::<Result<Vec<_>, _>>()?;
    let readouts = damping_readouts(setup, &sites, &curves, DAMPER_VMAX)?;
    // The loader checks `[scenario]` with the same conversion, so a failure
    // here is a bug, not bad input.
    let run = own_scenario(setup).map_err(|e| SheetError::Internal(format!("scenario: {e}")))?;
    let (_, metrics) = spectral_run(setup, ModelKind::Half, true, &run.run)?;
    let roads = vec![RoadResult { run, metrics }];
    let freqs = frequencies();
    let mut transmissibility = Vec::new();
    for (axle, front) in [("front", true), ("rear", false)] {
        let model = build_model(setup, ModelKind::Quarter, front).map_err(crate::dynamics::scenario::RunError::from)?;
        // Speed only delays the road between corners; a quarter car has one.
        let curves = road_gain_curves(&model, 1.0, &freqs);
        let accel = curves.iter().find(|c| c.name == "body_accel").map(|c| c.magnitude.clone()).unwrap_or_default();
        let gain = accel.iter().zip(&freqs).map(|(a, f)| a / (2.0 * std::f64::consts::PI * f).powi(2)).collect();
        transmissibility.push(Transmissibility { axle, frequency: freqs.clone(), gain });
    }
    let (handling, tyre_files) = handling(setup, origin)?;
    let pad = Pad::new(setup).and_then(|p| p.solve()).map_err(|e| e.to_string());
    let caster = [0, 1].map(|a| caster(setup, a));
    let mass = mass_breakdown(setup);
    Ok(Analyses { pad, caster, mass, ride, sites, curves, readouts, roads, transmissibility, handling, tyre_files })
}

/// Caster of axle `a` (0 front): the hardpoints' kingpin axis at the design
/// position, else the sheet's typed value.
fn caster(setup: &crate::kinematics::Resolved, a: usize) -> Caster {
    let axle = if a == 0 { &setup.front } else { &setup.rear };
    match (setup.kinematics(a), axle.sheet.as_ref().and_then(|s| s.caster)) {
        (Some(k), _) => Caster::Kinematics(k.heave.caster),
        (None, Some(c)) => Caster::Sheet(c.si()),
        (None, None) => Caster::Absent,
    }
}

fn figures(tyre: &Option<AxleTyre>) -> Option<TyreFigures> {
    match tyre {
        Some(AxleTyre::MagicFormula { model, .. }) => Some(TyreFigures {
            vertical_stiffness: model.coefficients.vertical_stiffness,
            nominal_load: model.coefficients.fnomin,
        }),
        _ => None,
    }
}

fn handling(
    setup: &crate::kinematics::Resolved,
    origin: &SetupOrigin,
) -> Result<(Handling, [Option<TyreFigures>; 2]), SheetError> {
    if setup.front.tyre_file.is_none() && setup.rear.tyre_file.is_none() {
        return Ok((Handling::NotAvailable("no tyre_file given: no yaw moment diagram".into()), [None, None]));
    }
    let car = HandlingCar::from_setup(setup, origin)?;
    let tyre_files = [figures(&car.tyres[0]), figures(&car.tyres[1])];
    for (name, axle) in [("front", &setup.front), ("rear", &setup.rear)] {
        if axle.tyre_file.is_none() {
            let why = format!("{name}.tyre_file is not given: no yaw moment diagram");
            return Ok((Handling::NotAvailable(why), tyre_files));
        }
    }
    let deg = std::f64::consts::PI / 180.0;
    let betas = (-8..=8).map(|b| b as f64 * deg).collect();
    let deltas = (-12..=12).map(|d| d as f64 * deg).collect();
    let request = YmdRequest::new(YmdMode::ConstantSpeed { speed: YMD_SPEED }, betas, deltas);
    let handling = match yaw_moment_diagram(&car, &request) {
        Ok(ymd) => Handling::Diagram(Box::new(ymd)),
        Err(e @ HandlingError::MissingTyre { .. }) => Handling::NotAvailable(e.to_string()),
        Err(e) => return Err(e.into()),
    };
    Ok((handling, tyre_files))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::parse_embedded_default;
    use nalgebra::Complex;

    /// The two-mass quarter car solved by hand from the ride report's
    /// corner values: body m_s = sprung/2, wheel m_u = unsprung/2, wheel rate
    /// k_s and wheel damping c_s = zeta c_crit, tyre k_t and c_t = zeta_t 2
    /// sqrt(k_t m_u) (Table 3.1: zeta_t = 0.027). With D_s = k_s + i w c_s
    /// and D_t = k_t + i w c_t,
    /// z_s / z_r = D_s D_t / ((D_s - w^2 m_s)(D_s + D_t - w^2 m_u) - D_s^2);
    /// its magnitude is the sheet's transmissibility, and it tends to 1 as f -> 0.
    #[test]
    fn transmissibility_is_the_hand_solved_quarter_car() {
        let setup = parse_embedded_default().unwrap();
        let a = analyse(&crate::kinematics::resolve(&setup).unwrap(), &SetupOrigin::Embedded).unwrap();
        for (t, axle) in a.transmissibility.iter().zip([&a.ride.front, &a.ride.rear]) {
            let (ms, mu) = (axle.sprung_mass / 2.0, axle.unsprung_mass / 2.0);
            let (ks, cs) = (axle.wheel_rate_heave, axle.damping_ratio * axle.critical_damping);
            let (kt, ct) = (axle.tyre_rate, 0.027 * 2.0 * (axle.tyre_rate * mu).sqrt());
            for (f, g) in t.frequency.iter().zip(&t.gain) {
                let w = 2.0 * std::f64::consts::PI * f;
                let ds = Complex::new(ks, w * cs);
                let dt = Complex::new(kt, w * ct);
                let h = ds * dt / ((ds - w * w * ms) * (ds + dt - w * w * mu) - ds * ds);
                assert!((g / h.norm() - 1.0).abs() < 1e-6, "{} at {f} Hz: {g} vs {}", t.axle, h.norm());
            }
            assert!((t.gain[0] - 1.0).abs() < 0.03, "{}: {} at {} Hz", t.axle, t.gain[0], t.frequency[0]);
        }
        assert!(matches!(a.handling, Handling::Diagram(_)), "the embedded setup's tyres resolve");
        assert_eq!(a.roads.len(), 1, "the car's own road only");
    }
}
