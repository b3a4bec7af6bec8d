//! From targets to adjuster changes: the ride heights, cross weight,
//! cambers... an engineer wants, and the adjuster positions that give them
//! (`docs/statics.md`, "Inverse").
//!
//! Each target t has a scale s_t (1 mm, 0.1 %, 0.01 deg, 1 N, 1 N/mm,
//! 0.01 Hz) and each adjuster v its unit u_v (a turn, 1 mm, a position).
//! With y_v = x_v / u_v and the sensitivities J_tv = dq_t/dy_v / s_t, each
//! step solves the bounded least squares
//!
//!   min 1/2 |J dy - r|^2 + 1/2 lambda |dy|^2,  lo_v <= y_v + dy_v <= hi_v,
//!
//! (r the scaled misses, lambda = 1e-6 so that an underdetermined set of
//! targets takes the smallest change) with Clarabel, then solves the full
//! equilibrium again, until the misses are below 1e-3 of their scales or
//! the steps stop. Adjusters with discrete positions (bar positions, whole
//! turns) are solved continuous first (a bar between positions
//! interpolates its rates), then rounded to the nearest position and held
//! while the others are solved again. What is left is reported as the
//! miss of each target, with the adjusters that ran to a limit.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus};
use serde::Serialize;

use super::adjuster::{AXLE_NAMES, AdjustError, Adjuster, Kind, Place, adjusters_of};
use super::equilibrium::{Equilibrium, Pad, StaticsError};
use super::sensitivity::{pad_quantities, sensitivity_of};
use crate::kinematics::Resolved;
use crate::setup::Setup;
use crate::units::Dimension;

/// Tikhonov weight of the adjusters' change, in their units [-].
const LAMBDA: f64 = 1e-6;
/// Misses below this share of their scale count as met [-].
const MET: f64 = 1e-3;
const MAX_STEPS: usize = 12;

/// One target: a pad quantity and the value wanted [SI].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Target {
    /// The quantity's name (`front_ride_height`, `cross_weight`, `fl_camber`).
    pub quantity: String,
    /// The value wanted [SI].
    pub value: f64,
}

/// Each quantity's scale for the least squares [SI].
fn scale(dimension: Dimension) -> f64 {
    match dimension {
        Dimension::Length => 1e-3,
        Dimension::Fraction => 1e-3,
        Dimension::Angle => 0.01_f64.to_radians(),
        Dimension::Stiffness => 1e3,
        Dimension::Frequency => 0.01,
        _ => 1.0,
    }
}

/// Parse `name=value,...` targets against the quantities of `eq` (values
/// with their unit; fractions bare or in %). A ride-height target needs the
/// axle's design ride height.
pub fn parse_targets(text: &str, eq: &Equilibrium, setup: &Setup) -> Result<Vec<Target>, AdjustError> {
    let known = pad_quantities(eq);
    text.split(',')
        .filter(|p| !p.trim().is_empty())
        .map(|part| {
            let (name, value) = part.split_once('=').ok_or_else(|| {
                AdjustError(format!("{part:?}: give name=value (front_ride_height=30mm, cross_weight=50%)"))
            })?;
            let name = name.trim();
            let q = known.iter().find(|q| q.name == name).ok_or_else(|| {
                let names: Vec<&str> = known.iter().map(|q| q.name.as_str()).collect();
                AdjustError(format!("{name:?}: unknown quantity; known: {}", names.join(", ")))
            })?;
            if name.contains("ride_height") {
                let axle = if name.starts_with('f') { &setup.front } else { &setup.rear };
                if axle.pad.as_ref().and_then(|p| p.design_ride_height).is_none() {
                    let which = if name.starts_with('f') { "front" } else { "rear" };
                    return Err(AdjustError(format!(
                        "{name}: needs {which}.pad.design_ride_height (the ride height at the hardpoints' position)"
                    )));
                }
            }
            let value = crate::units::parse(value.trim(), q.dimension)
                .map_err(|e| AdjustError(format!("{name} = {:?}: {e}", value.trim())))?;
            check_target(name, q.dimension, value)?;
            Ok(Target { quantity: name.to_string(), value })
        })
        .collect()
}

/// A target a car on a pad can have: fractions (cross and front weight)
/// strictly between 0 and 1, a bare number being a fraction (50.5 is
/// 5050 %, so the refusal suggests `"50.5 %"`); ride heights from 0 to
/// 500 mm (the range of `pad.design_ride_height`); angles (camber, toe,
/// rake) within 20 deg, past anything a wheel or a body sits at on a pad;
/// rates and frequencies above 0; loads and spring forces not negative.
/// Refused before any solve, naming the target, its value and the range.
/// (Messages name the target alone; `adjust` adds its flag, the Pad tab
/// its prompt.)
fn check_target(name: &str, dimension: Dimension, value: f64) -> Result<(), AdjustError> {
    let shown = crate::units::format_display(value, dimension);
    let fail = |allowed: String| AdjustError(format!("{name} = {shown}: {allowed}"));
    let within = |low: f64, high: f64, open: bool| {
        let inside = if open { value > low && value < high } else { value >= low && value <= high };
        if inside {
            Ok(())
        } else {
            let (a, b) = (crate::units::format_display(low, dimension), crate::units::format_display(high, dimension));
            Err(fail(format!("must lie between {a} and {b}")))
        }
    };
    match dimension {
        Dimension::Fraction => within(0.0, 1.0, true).map_err(|e| {
            if value > 1.0 && value < 100.0 {
                AdjustError(format!(
                    "{}; a bare number is a fraction: for {} percent write \"{} %\"",
                    e.0,
                    crate::units::short_number(value),
                    crate::units::short_number(value)
                ))
            } else {
                e
            }
        }),
        Dimension::Length => within(0.0, 0.5, false),
        Dimension::Angle => within(-20f64.to_radians(), 20f64.to_radians(), false),
        Dimension::Force if !(value >= 0.0 && value.is_finite()) => Err(fail("must not be negative".into())),
        Dimension::Stiffness | Dimension::Frequency if !(value > 0.0 && value.is_finite()) => {
            Err(fail("must be above 0".into()))
        }
        _ => Ok(()),
    }
}

/// One adjuster's change.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AdjusterChange {
    /// The adjuster (`fl_pushrod`).
    pub adjuster: String,
    /// Position before [m, or bar position].
    pub from: f64,
    /// Position after [m, or bar position].
    pub to: f64,
    /// `"min"` or `"max"` when it ended at a limit of its range.
    pub at_limit: Option<&'static str>,
}

/// How near each target came.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TargetMiss {
    /// The quantity.
    pub quantity: String,
    /// The value wanted [SI].
    pub target: f64,
    /// The value reached [SI].
    pub achieved: f64,
    /// achieved - target [SI].
    pub miss: f64,
    /// Whether the miss is within 1e-3 of the quantity's scale.
    pub met: bool,
}

/// The adjuster changes for the targets, and what they give.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TargetSolution {
    /// Every adjuster that moved.
    pub changes: Vec<AdjusterChange>,
    /// Each target's miss.
    pub misses: Vec<TargetMiss>,
    /// What the solve noticed, plainly (underdetermined, infeasible, limits).
    pub notes: Vec<String>,
    /// The equilibrium with the changes.
    pub equilibrium: Equilibrium,
    /// The setup with the changes.
    #[serde(skip)]
    pub setup: Setup,
}

/// The kinds of adjuster an engineer turns for a target: perches and
/// pushrods for ride heights, loads, cross weight and rake; camber shims
/// for camber; toe links for toe; bar positions for rates and frequencies;
/// damper clicks for damping ratios.
fn kinds_for(target: &str) -> &'static [Kind] {
    if target.ends_with("_damping_ratio") {
        &[Kind::BumpClicks, Kind::ReboundClicks, Kind::Clicks]
    } else if target.ends_with("_camber") {
        &[Kind::CamberShim]
    } else if target.ends_with("_toe") {
        &[Kind::ToeLink]
    } else if target.ends_with("_wheel_rate") || target.ends_with("_ride_frequency") {
        &[Kind::Bar]
    } else {
        &[Kind::Perch, Kind::Pushrod]
    }
}

/// The adjusters the targets use by default: every adjuster of the setup
/// of a kind one of the targets calls for ([`kinds_for`]; a corner's camber
/// or toe by that corner's shims or toe link only), so a ride-height target
/// leaves the toe links and camber shims where they are.
pub fn adjusters_for(setup: &Setup, targets: &[Target]) -> Vec<Adjuster> {
    let serves = |a: &Adjuster, t: &Target| {
        let own_corner = matches!(a.kind, Kind::CamberShim | Kind::ToeLink);
        let own_place = t.quantity.starts_with(&format!("{}_", a.place));
        // A damping ratio by its axle's dampers: a decoupled axle's heave
        // damper for heave, its roll damper for roll, corner dampers for both.
        let own_damper = match a.place {
            Place::Damper(axle, e) => t.quantity == format!("{}_{}_damping_ratio", AXLE_NAMES[axle], e.name()),
            place => t.quantity.starts_with(&format!("{}_", AXLE_NAMES[place.axle()])),
        };
        kinds_for(&t.quantity).contains(&a.kind) && (!own_corner || own_place) && (!a.kind.is_clicks() || own_damper)
    };
    adjusters_of(setup).into_iter().filter(|a| targets.iter().any(|t| serves(a, t))).collect()
}

/// Solve for `targets` from `resolved` as it is, moving `vars` only.
pub fn solve_targets(
    resolved: &Resolved,
    targets: &[Target],
    vars: &[Adjuster],
) -> Result<TargetSolution, StaticsError> {
    if vars.is_empty() {
        return Err(StaticsError::NoEquilibrium(
            "no adjuster of the setup moves these targets (perch or pushrod for ride heights and weights, \
             camber_shim for camber, toe_link for toe, bar for rates, clicks for damping ratios); name others with --using"
                .into(),
        ));
    }
    let vars = vars.to_vec();
    let start: Vec<f64> = vars.iter().map(|v| v.position(resolved)).collect();
    let mut x = start.clone();
    let mut held = vec![false; vars.len()];
    let mut current = refine(resolved, &vars, &mut x, &held, targets)?;
    // What the adjusters can reach, all of them free (before rounding holds
    // the discrete ones).
    let rank = current.2;
    // Round the discrete adjusters, hold them, solve the others again.
    let mut rounded = Vec::new();
    for (i, v) in vars.iter().enumerate() {
        if let Some(step) = v.step(resolved) {
            let (lo, hi) = v.range(resolved);
            let continuous = x[i];
            x[i] = ((x[i] / step).round() * step).clamp((lo / step).ceil() * step, (hi / step).floor() * step);
            held[i] = true;
            if (continuous - x[i]).abs() > 1e-6 * step {
                rounded.push(format!(
                    "{v} rounded from {} to {}",
                    v.show(resolved, continuous),
                    v.show(resolved, x[i])
                ));
            }
        }
    }
    if held.iter().any(|&h| h) {
        current = refine(resolved, &vars, &mut x, &held, targets)?;
    }
    let (setup, eq, _) = current;
    let quantities = pad_quantities(&eq);
    let misses: Vec<TargetMiss> = targets
        .iter()
        .map(|t| {
            let q = quantities.iter().find(|q| q.name == t.quantity).expect("parsed against these");
            let miss = q.value - t.value;
            TargetMiss {
                quantity: t.quantity.clone(),
                target: t.value,
                achieved: q.value,
                miss,
                met: miss.abs() <= MET * scale(q.dimension),
            }
        })
        .collect();
    let mut changes = Vec::new();
    for (i, v) in vars.iter().enumerate() {
        // Below a nanometre (or 1e-9 position) is the solver's noise, not a change.
        if (x[i] - start[i]).abs() > 1e-9 {
            let (lo, hi) = v.range(resolved);
            let at_limit = if (x[i] - lo).abs() < 1e-9 {
                Some("min")
            } else if (x[i] - hi).abs() < 1e-9 {
                Some("max")
            } else {
                None
            };
            changes.push(AdjusterChange { adjuster: v.to_string(), from: start[i], to: x[i], at_limit });
        }
    }
    let mut notes = Vec::new();
    let free = held.iter().filter(|h| !**h).count().max(rank.1);
    if rank.0 < targets.len() {
        notes.push(format!(
            "the adjusters can move only {} independent combination(s) of the {} targets: not all can be met together",
            rank.0,
            targets.len()
        ));
    } else if free > targets.len() {
        notes.push(format!(
            "{} adjusters for {} targets: of the many solutions, the smallest change (in turns, mm and positions) is chosen",
            free,
            targets.len()
        ));
    }
    if !rounded.is_empty() {
        notes.push(format!("whole turns, positions and clicks only: {}", rounded.join(", ")));
    }
    for m in misses.iter().filter(|m| !m.met) {
        let limited: Vec<String> = changes
            .iter()
            .filter(|c| c.at_limit.is_some())
            .map(|c| format!("{} at its {}", c.adjuster, c.at_limit.unwrap_or("")))
            .collect();
        let why = if limited.is_empty() { String::new() } else { format!(" ({})", limited.join(", ")) };
        let dimension = quantities.iter().find(|q| q.name == m.quantity).map_or(Dimension::Ratio, |q| q.dimension);
        notes.push(format!("{} missed by {}{why}", m.quantity, crate::units::format_display(m.miss, dimension)));
    }
    Ok(TargetSolution { changes, misses, notes, equilibrium: eq, setup })
}

/// Gauss-Newton steps on the free adjusters (positions `x`, updated) with
/// the held ones fixed; the setup, its equilibrium, and (rank of the
/// sensitivities to the targets, free adjusters).
fn refine(
    resolved: &Resolved,
    vars: &[Adjuster],
    x: &mut [f64],
    held: &[bool],
    targets: &[Target],
) -> Result<(Setup, Equilibrium, (usize, usize)), StaticsError> {
    let units: Vec<f64> = vars.iter().map(|v| v.unit(resolved).0).collect();
    let mut rank = (0, 0);
    for _ in 0..MAX_STEPS {
        let edited = at_positions(resolved, vars, x)?;
        let eq = Pad::new(&edited)?.solve()?;
        let quantities = pad_quantities(&eq);
        let picked: Vec<(f64, f64)> = targets
            .iter()
            .map(|t| {
                let q = quantities.iter().position(|q| q.name == t.quantity).expect("parsed");
                (quantities[q].value, scale(quantities[q].dimension))
            })
            .collect();
        let r: Vec<f64> = targets.iter().zip(&picked).map(|(t, (v, s))| (t.value - v) / s).collect();
        let rows = sensitivity_of(&edited, &eq, vars)?;
        let index: Vec<usize> =
            targets.iter().map(|t| quantities.iter().position(|q| q.name == t.quantity).expect("parsed")).collect();
        let free: Vec<usize> = (0..vars.len()).filter(|&i| !held[i]).collect();
        // J[t][j] per unit of adjuster free[j], scaled by the target's scale.
        let j: Vec<Vec<f64>> = (0..targets.len())
            .map(|t| free.iter().map(|&i| rows[i].change[index[t]] / picked[t].1).collect())
            .collect();
        rank = (numeric_rank(&j), free.len());
        if r.iter().all(|m| m.abs() <= MET) || free.is_empty() {
            return Ok((edited.source().clone(), eq, rank));
        }
        let bounds: Vec<(f64, f64)> = free
            .iter()
            .map(|&i| {
                let (lo, hi) = vars[i].range(resolved);
                ((lo - x[i]) / units[i], (hi - x[i]) / units[i])
            })
            .collect();
        let dy = bounded_least_squares(&j, &r, &bounds)?;
        let size = dy.iter().fold(0.0_f64, |m, d| m.max(d.abs()));
        for (k, &i) in free.iter().enumerate() {
            let (lo, hi) = vars[i].range(resolved);
            x[i] = (x[i] + dy[k] * units[i]).clamp(lo, hi);
        }
        if size < 1e-9 {
            break;
        }
    }
    let edited = at_positions(resolved, vars, x)?;
    let eq = Pad::new(&edited)?.solve()?;
    Ok((edited.source().clone(), eq, rank))
}

/// `resolved` with each adjuster written at its position.
fn at_positions(resolved: &Resolved, vars: &[Adjuster], x: &[f64]) -> Result<Resolved, StaticsError> {
    resolved
        .edited(|s| {
            for (v, &p) in vars.iter().zip(x) {
                v.write(s, p);
            }
        })
        .map_err(|e| StaticsError::NoEquilibrium(e.to_string()))
}

/// Rank of a dense matrix (singular values above 1e-6 of the largest).
fn numeric_rank(j: &[Vec<f64>]) -> usize {
    if j.is_empty() || j[0].is_empty() {
        return 0;
    }
    let m = nalgebra::DMatrix::from_fn(j.len(), j[0].len(), |r, c| j[r][c]);
    let s = m.singular_values();
    let max = s.max();
    s.iter().filter(|&&v| v > 1e-6 * max && max > 0.0).count()
}

/// min 1/2 |J d - r|^2 + 1/2 lambda |d|^2 with lo <= d <= hi, by Clarabel.
fn bounded_least_squares(j: &[Vec<f64>], r: &[f64], bounds: &[(f64, f64)]) -> Result<Vec<f64>, StaticsError> {
    let n = bounds.len();
    let (mut rows, mut cols, mut vals) = (Vec::new(), Vec::new(), Vec::new());
    let mut q = vec![0.0; n];
    for a in 0..n {
        q[a] = -j.iter().zip(r).map(|(row, ri)| row[a] * ri).sum::<f64>();
        for b in a..n {
            let mut v: f64 = j.iter().map(|row| row[a] * row[b]).sum();
            if a == b {
                v += LAMBDA;
            }
            rows.push(a);
            cols.push(b);
            vals.push(v);
        }
    }
    let p = CscMatrix::new_from_triplets(n, n, rows, cols, vals);
    // d <= hi (rows 0..n) and -d <= -lo (rows n..2n): A d + s = b, s >= 0.
    let (mut rows, mut cols, mut vals) = (Vec::new(), Vec::new(), Vec::new());
    for i in 0..n {
        rows.extend([i, n + i]);
        cols.extend([i, i]);
        vals.extend([1.0, -1.0]);
    }
    let b: Vec<f64> = bounds.iter().map(|(_, hi)| *hi).chain(bounds.iter().map(|(lo, _)| -lo)).collect();
    let a = CscMatrix::new_from_triplets(2 * n, n, rows, cols, vals);
    let settings =
        DefaultSettings { verbose: false, tol_gap_abs: 1e-12, tol_gap_rel: 1e-12, ..DefaultSettings::default() };
    let cones = [NonnegativeConeT(2 * n)];
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings)
        .map_err(|e| StaticsError::NoEquilibrium(format!("the target solve was refused by Clarabel: {e}")))?;
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {
            Ok(solver.solution.x.iter().zip(bounds).map(|(d, (lo, hi))| d.clamp(*lo, *hi)).collect())
        }
        status => Err(StaticsError::NoEquilibrium(format!("the target solve ended {status:?}"))),
    }
}
