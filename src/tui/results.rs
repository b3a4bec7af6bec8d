//! The Setup tab's live results: the quantities an engineer watches while
//! tuning, recomputed on every edit from the same library calls the CLI
//! prints them from (`ride::ride_report` through `ride::quantities` as in
//! `setupbench ride`, `dynamics::scenario::spectral_run` as in `setupbench
//! response`, `kinematics::resolve` as in `setupbench kinematics`), with
//! their change from the baseline. The panel follows the cursor: a damper
//! field adds the damping ratios, a hardpoint the kinematic values it
//! moves, a spring or mass field the rates and loads it changes.
//!
//! Ride heights and cross weight come from the car on the pad
//! (`statics::Pad`, as `setupbench adjust` prints them).

use crate::dynamics::ModelKind;
use crate::dynamics::metrics::RideMetrics;
use crate::dynamics::scenario::{RunGrid, SPECTRAL_POINTS};
use crate::dynamics::scenario_file::own_scenario;
use crate::handling::{LoadedTyres, tyre_rate_warnings};
use crate::kinematics::{KinematicAxle, Resolved};
use crate::ride::RideReport;
use crate::ride::quantities::{BandStatus, axle_quantities, car_quantities, label_with_unit};
use crate::setup::Setup;
use crate::units::Dimension;

/// The road the panel's comfort and grip are computed on: the car's own
/// scenario (`dynamics::scenario_file::own_scenario`: the setup's
/// `[scenario]`, else class C at 60 km/h), sampled once on the full car's
/// spectral grid and sampled again only when the setup's road changes.
#[derive(Debug, Clone)]
pub struct PanelScenario {
    /// Title of the scenario rows (`class C 60 km/h, full car`).
    pub title: String,
    /// The road on the grid.
    pub grid: RunGrid,
}

impl PanelScenario {
    /// The panel's scenario for `setup`, or why its road cannot be sampled.
    pub fn of(setup: &Setup) -> Result<PanelScenario, String> {
        let own = own_scenario(setup).map_err(|e| e.to_string())?;
        let grid = RunGrid::new(setup, ModelKind::Full, &own.run, SPECTRAL_POINTS).map_err(|e| e.to_string())?;
        Ok(PanelScenario { title: format!("{}, full car", own.name), grid })
    }

    /// This scenario, or `setup`'s own when the setup names another road.
    pub fn refreshed(current: Option<Result<PanelScenario, String>>, setup: &Setup) -> Result<PanelScenario, String> {
        let own = own_scenario(setup).map_err(|e| e.to_string())?;
        match current {
            Some(Ok(s)) if *s.grid.run() == own.run => Ok(s),
            _ => PanelScenario::of(setup),
        }
    }
}

/// Everything the panel shows for one setup.
#[derive(Debug, Clone)]
pub struct Results {
    /// The setup's ride report (as `setupbench ride`), or why not.
    pub ride: Result<RideReport, String>,
    /// Title of the scenario rows ([`PanelScenario::title`]).
    pub scenario_title: String,
    /// Spectral ride metrics on the [`PanelScenario`] (as `setupbench
    /// response` on that road), or why not.
    pub scenario: Result<RideMetrics, String>,
    /// Static kinematic values of the axles with hardpoints, or why not.
    pub kinematics: Result<[Option<KinematicAxle>; 2], String>,
    /// The car on the pad (as `setupbench adjust`), or why not.
    pub pad: Result<crate::statics::Equilibrium, String>,
    /// Targets of the setup (for the band marks).
    pub targets: crate::setup::Targets,
}

impl Results {
    /// Nothing computed yet.
    pub fn empty() -> Results {
        let none = || "not computed".to_string();
        Results {
            ride: Err(none()),
            scenario_title: "scenario".into(),
            scenario: Err(none()),
            kinematics: Err(none()),
            pad: Err(none()),
            targets: Default::default(),
        }
    }

    /// Compute the results of the resolved `setup` (or why it does not
    /// resolve), reusing its already computed `ride` report, on `scenario`
    /// (the setup's [`PanelScenario`], or why it has none).
    pub fn compute(
        setup: &Result<Resolved, String>,
        ride: Result<RideReport, String>,
        scenario: &Result<PanelScenario, String>,
    ) -> Results {
        let scenario_title = scenario.as_ref().map_or_else(|_| "scenario".to_string(), |s| s.title.clone());
        let Ok(setup) = setup else {
            return Results {
                ride,
                scenario_title,
                scenario: Err(setup_error(setup)),
                kinematics: Err(setup_error(setup)),
                pad: Err(setup_error(setup)),
                targets: Default::default(),
            };
        };
        let metrics = match scenario {
            Ok(s) => s.grid.spectral_run(setup, true).map(|(_, m)| m).map_err(|e| e.to_string()),
            Err(e) => Err(e.clone()),
        };
        let kinematics = Ok([setup.kinematics(0).cloned(), setup.kinematics(1).cloned()]);
        let pad = crate::statics::Pad::new(setup).and_then(|p| p.solve()).map_err(|e| e.to_string());
        Results { ride, scenario_title, scenario: metrics, kinematics, pad, targets: setup.targets.clone() }
    }
}

/// The warnings of a setup, in full: the kinematics' differences from typed
/// values and the tyre rates far from their tyre files'
/// (`handling::tyre_rate_warnings`, as `setupbench ride` and `setupbench
/// ymd` print them), or why a tyre file cannot be read; `tyres` are the
/// setup's loaded tyres.
pub fn warnings(setup: &Result<Resolved, String>, tyres: Option<&LoadedTyres>) -> Vec<String> {
    let Ok(setup) = setup else { return Vec::new() };
    let tyre_warnings = match tyres.map(LoadedTyres::tyres) {
        Some(Ok(tyres)) => tyre_rate_warnings(setup, tyres),
        // The Tyre and Handling tabs will refuse the setup for this.
        Some(Err(e)) => vec![e.to_string()],
        None => Vec::new(),
    };
    let implausible = crate::setup::plausibility::implausible_values(setup.source()).into_iter().map(|w| w.to_string());
    let adjusters = crate::setup::adjuster_warnings(setup.source());
    setup.warnings().iter().cloned().chain(tyre_warnings).chain(implausible).chain(adjusters).collect()
}

/// Why a setup did not resolve.
fn setup_error(setup: &Result<Resolved, String>) -> String {
    setup.as_ref().err().cloned().unwrap_or_default()
}

/// Which fields the cursor is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Focus {
    /// A damper field: damping ratios and critical damping.
    Dampers,
    /// A hardpoint: the kinematic values at the static position.
    Hardpoints,
    /// A spring, bar, motion ratio or tyre rate: rates and roll stiffness.
    Springs,
    /// A mass or geometry field: loads and masses.
    Mass,
    /// Anything else: the watched quantities only.
    Other,
}

impl Focus {
    /// The focus of the Setup row at dotted `path`.
    pub fn of(path: &str) -> Focus {
        if path.contains("hardpoints") {
            Focus::Hardpoints
        } else if path.contains("damper") {
            Focus::Dampers
        } else if path.contains("suspension") || path.contains("tyre_rate") || path.contains("bump_stop") {
            Focus::Springs
        } else if path.starts_with("mass") || path.starts_with("geometry") || path.starts_with("driver") {
            Focus::Mass
        } else {
            Focus::Other
        }
    }

    /// Heading of the focus block.
    fn heading(self) -> &'static str {
        match self {
            Focus::Dampers => "dampers",
            Focus::Hardpoints => "kinematics at static",
            Focus::Springs => "springs",
            Focus::Mass => "mass and loads",
            Focus::Other => "",
        }
    }
}

/// One line of the panel.
#[derive(Debug, Clone, PartialEq)]
pub enum PanelRow {
    /// A heading.
    Heading(String),
    /// A quantity: label with unit, front (or car) and rear values [SI].
    Value {
        /// Label with unit, `"sprung frequency [Hz]"`.
        label: String,
        /// Dimension of the values.
        dimension: Dimension,
        /// Front value, or the car's [SI].
        front: f64,
        /// Rear value; `None` for a car quantity [SI].
        rear: Option<f64>,
        /// Target status of front and rear.
        status: [BandStatus; 2],
    },
    /// A quantity that cannot be shown, with the reason.
    Missing(String),
}

impl PanelRow {
    /// The label a row is matched by against the baseline.
    #[cfg(test)]
    pub fn label(&self) -> &str {
        match self {
            PanelRow::Heading(t) | PanelRow::Missing(t) => t,
            PanelRow::Value { label, .. } => label,
        }
    }
}

const WATCHED_AXLE: [&str; 4] =
    ["sprung_frequency", "wheel_rate_heave", "wheel_rate_roll", "quarter_car_damping_ratio"];
const WATCHED_CAR: [&str; 3] = ["roll_frequency", "roll_gradient_deg_per_g", "lltd_front"];

fn focus_keys(focus: Focus) -> (&'static [&'static str], &'static [&'static str]) {
    match focus {
        Focus::Dampers => (
            &["quarter_car_damping_ratio_roll", "critical_damping", "critical_damping_at_damper"],
            &["roll_axis_damping_ratio"],
        ),
        Focus::Springs => (
            &[
                "motion_ratio_heave",
                "motion_ratio_roll",
                "wheel_rate_bump",
                "ride_rate",
                "roll_stiffness",
                "spring_sag",
            ],
            &["heave_frequency", "pitch_frequency", "frequency_ratio", "roll_stiffness"],
        ),
        Focus::Mass => (
            &["sprung_mass", "corner_load", "spring_sag", "tyre_deflection"],
            &["sprung_mass", "heave_frequency", "pitch_frequency", "pitch_gradient_deg_per_g"],
        ),
        Focus::Hardpoints => (&["motion_ratio_heave", "motion_ratio_roll"], &[]),
        Focus::Other => (&[], &[]),
    }
}

fn ride_rows(r: &RideReport, targets: &crate::setup::Targets, axle: &[&str], car: &[&str], out: &mut Vec<PanelRow>) {
    let axles = axle_quantities(r, targets);
    for key in axle {
        if let Some(q) = axles.iter().find(|q| q.key == *key) {
            out.push(PanelRow::Value {
                label: label_with_unit(q.label, q.dimension),
                dimension: q.dimension,
                front: q.front,
                rear: Some(q.rear),
                status: q.status,
            });
        }
    }
    let cars = car_quantities(r, targets);
    for key in car {
        if let Some(q) = cars.iter().find(|q| q.key == *key) {
            out.push(PanelRow::Value {
                label: label_with_unit(q.label, q.dimension),
                dimension: q.dimension,
                front: q.value,
                rear: None,
                status: [q.status, BandStatus::NoTarget],
            });
        }
    }
}

/// A value row without a target band: front and, where the axles differ,
/// rear [SI of `dimension`].
fn untargeted_row(label: &str, dimension: Dimension, front: f64, rear: Option<f64>) -> PanelRow {
    PanelRow::Value {
        label: label_with_unit(label, dimension),
        dimension,
        front,
        rear,
        status: [BandStatus::NoTarget; 2],
    }
}

fn scenario_rows(m: &RideMetrics, out: &mut Vec<PanelRow>) {
    let value = untargeted_row;
    out.push(value("comfort: Wk body accel RMS", Dimension::Acceleration, m.body_accel_weighted_rms, None));
    // Front-left and rear-left corners (the full car's `fl`, `rl`).
    let corner = |prefix: char| m.corners.iter().find(|c| c.name.starts_with(prefix));
    if let (Some(f), Some(r)) = (corner('f'), corner('r')) {
        out.push(value(
            "grip: tyre load RMS/static",
            Dimension::Fraction,
            f.tyre_load_rms_ratio,
            Some(r.tyre_load_rms_ratio),
        ));
        out.push(value("travel RMS", Dimension::Length, f.travel_rms, Some(r.travel_rms)));
    }
}

fn kinematic_rows(axles: &[Option<KinematicAxle>; 2], out: &mut Vec<PanelRow>) {
    let [Some(f), Some(r)] = axles else {
        let one = |k: &Option<KinematicAxle>| k.as_ref().map(|_| ());
        if one(&axles[0]).is_none() && one(&axles[1]).is_none() {
            out.push(PanelRow::Missing("no hardpoints in this setup".into()));
            return;
        }
        // One axle with hardpoints: show it with the other as NaN ("-").
        let nan = |k: &Option<KinematicAxle>, get: fn(&KinematicAxle) -> f64| k.as_ref().map_or(f64::NAN, get);
        kinematic_values(|get| (nan(&axles[0], get), nan(&axles[1], get)), out);
        return;
    };
    kinematic_values(|get| (get(f), get(r)), out);
}

/// A kinematic panel row: label, dimension, and the value of an axle.
type KinematicRow = (&'static str, Dimension, fn(&KinematicAxle) -> f64);

fn kinematic_values(pair: impl Fn(fn(&KinematicAxle) -> f64) -> (f64, f64), out: &mut Vec<PanelRow>) {
    let rows: [KinematicRow; 8] = [
        ("roll centre height", Dimension::Length, |k| k.heave.rc_height),
        ("camber gain in roll [deg/deg]", Dimension::Ratio, |k| k.camber_gain_roll),
        ("motion ratio heave (kinematic)", Dimension::Ratio, |k| k.heave.motion_ratio),
        ("anti-dive / anti-lift braking", Dimension::Fraction, |k| k.heave.anti_dive),
        ("anti-lift / anti-squat drive", Dimension::Fraction, |k| k.heave.anti_squat),
        ("caster", Dimension::Angle, |k| k.heave.caster),
        ("kingpin inclination", Dimension::Angle, |k| k.heave.kpi),
        ("scrub radius", Dimension::Length, |k| k.heave.scrub),
    ];
    for (label, dimension, get) in rows {
        let (front, rear) = pair(get);
        out.push(PanelRow::Value {
            label: label_with_unit(label, dimension),
            dimension,
            front,
            rear: Some(rear),
            status: [BandStatus::NoTarget; 2],
        });
    }
}

/// The pad's rows: each axle's ride height (its rise from design without a
/// design ride height) and the cross weight.
fn pad_rows(eq: &crate::statics::Equilibrium, out: &mut Vec<PanelRow>) {
    let rise = |a: [&crate::statics::CornerStatic; 2]| (a[0].ride_height_change + a[1].ride_height_change) / 2.0;
    let (front, rear) = match (eq.axles.front.ride_height, eq.axles.rear.ride_height) {
        (Some(f), Some(r)) => (("ride height", f), r),
        _ => (("ride height change", rise([&eq.corners.fl, &eq.corners.fr])), rise([&eq.corners.rl, &eq.corners.rr])),
    };
    let row = untargeted_row;
    out.push(row(front.0, Dimension::Length, front.1, Some(rear)));
    out.push(row("cross weight", Dimension::Fraction, eq.cross_weight, None));
}

/// The panel's lines for `results` with the cursor on `focus`: the
/// watched quantities, the scenario's comfort and grip, the pad's ride
/// heights and cross weight, then the focus block.
pub fn panel_rows(results: &Results, focus: Focus) -> Vec<PanelRow> {
    let mut out = vec![PanelRow::Heading("watched".into())];
    match &results.ride {
        Ok(r) => ride_rows(r, &results.targets, &WATCHED_AXLE, &WATCHED_CAR, &mut out),
        Err(e) => out.push(PanelRow::Missing(format!("ride: {e}"))),
    }
    out.push(PanelRow::Heading(results.scenario_title.clone()));
    match &results.scenario {
        Ok(m) => scenario_rows(m, &mut out),
        Err(e) => out.push(PanelRow::Missing(format!("scenario: {e}"))),
    }
    out.push(PanelRow::Heading("on the pad".into()));
    match &results.pad {
        Ok(eq) => pad_rows(eq, &mut out),
        Err(e) => out.push(PanelRow::Missing(format!("pad: {e}"))),
    }
    if focus == Focus::Other {
        return out;
    }
    out.push(PanelRow::Heading(focus.heading().into()));
    let (axle, car) = focus_keys(focus);
    if let Ok(r) = &results.ride {
        ride_rows(r, &results.targets, axle, car, &mut out);
    }
    if focus == Focus::Hardpoints {
        match &results.kinematics {
            Ok(k) => kinematic_rows(k, &mut out),
            Err(e) => out.push(PanelRow::Missing(e.clone())),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ride::ride_report;
    use crate::setup::parse_embedded_default;

    #[test]
    fn focus_follows_the_field_path() {
        assert_eq!(Focus::of("front.dampers.heave.ls_bump"), Focus::Dampers);
        assert_eq!(Focus::of("front.hardpoints.upper_front"), Focus::Hardpoints);
        assert_eq!(Focus::of("front.suspension.decoupled.heave_spring"), Focus::Springs);
        assert_eq!(Focus::of("mass.front_distribution"), Focus::Mass);
        assert_eq!(Focus::of("car.name"), Focus::Other);
    }

    /// The embedded FSAE car: the panel's front sprung frequency is the
    /// quarter car's by hand, and the damper focus adds the roll damping.
    #[test]
    fn panel_rows_carry_the_ride_report_values() {
        let setup = parse_embedded_default().unwrap();
        let resolved = crate::kinematics::resolve(&setup).map_err(|e| e.to_string());
        let results = Results::compute(
            &resolved,
            ride_report(resolved.as_ref().unwrap()).map_err(|e| e.to_string()),
            &PanelScenario::of(resolved.as_ref().unwrap()),
        );
        let rows = panel_rows(&results, Focus::Dampers);
        let front = |label: &str| {
            rows.iter()
                .find_map(|r| match r {
                    PanelRow::Value { label: l, front, .. } if l == label => Some(*front),
                    _ => None,
                })
                .unwrap_or_else(|| panic!("no row {label}: {rows:?}"))
        };
        // WR = 20 N/mm / (2 * 0.5^2) = 40 N/mm in series with the 100 N/mm
        // tyre, on (208 - 43.15) kg * 43 % / 2 (docs/ride.md); the
        // formula is exact, so only rounding of the inputs (1e-9) remains.
        let rr: f64 = 40_000.0 * 100_000.0 / 140_000.0;
        let f = (rr / ((208.0 - 43.15) * 0.43 / 2.0)).sqrt() / (2.0 * std::f64::consts::PI);
        assert!((front("sprung frequency [Hz]") - f).abs() < 1e-9, "{}", front("sprung frequency [Hz]"));
        assert!(rows.iter().any(|r| r.label() == "quarter-car damping ratio roll"));
        // The pad's cross weight: a symmetric car without pad data stands at 50 %.
        assert_eq!(front("cross weight [%]"), results.pad.as_ref().unwrap().cross_weight);
        assert!((front("cross weight [%]") - 0.5).abs() < 1e-9);
        // The comfort value is the full car's Wk RMS: positive and finite on class B.
        let comfort = front("comfort: Wk body accel RMS [g]");
        assert!(comfort.is_finite() && comfort > 0.0, "{comfort}");
    }
}
