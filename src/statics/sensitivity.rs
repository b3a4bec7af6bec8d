//! What the pad shows as named quantities, and what one unit of each
//! adjuster changes in them: the sensitivity table an engineer keeps on the
//! garage wall (`docs/statics.md`, "Sensitivity").
//!
//! A continuous adjuster's row is the central difference of the
//! equilibrium over +-1 % of its unit, scaled to one unit (a turn where it
//! has a pitch, else 1 mm): the tangent at the setup as it is. A bar's or
//! damper's row is the change to the next position or click (the previous
//! one, sign reversed, at the last). Each solve starts from the setup's own
//! equilibrium.

use serde::Serialize;

use super::adjuster::{AXLE_NAMES, Adjuster, adjusters_of};
use super::equilibrium::{Equilibrium, Pad, StaticsError, corner_names};
use crate::kinematics::Resolved;
use crate::units::Dimension;

/// One quantity of the pad.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PadQuantity {
    /// Name (`fl_load`, `cross_weight`).
    pub name: String,
    /// Value [SI of `dimension`].
    pub value: f64,
    /// Its dimension.
    #[serde(skip)]
    pub dimension: Dimension,
}

/// The quantities of an equilibrium, corners first: load, ride height
/// (the change from design without a design ride height), spring force,
/// camber and toe of each corner; then each axle's ride height, heave and
/// roll wheel rates, ride frequency and heave and roll damping ratios; then
/// cross weight, front weight and rake (the body's pitch without design
/// ride heights).
pub fn pad_quantities(eq: &Equilibrium) -> Vec<PadQuantity> {
    let q = |name: String, value: f64, dimension: Dimension| PadQuantity { name, value, dimension };
    let mut all = Vec::with_capacity(39);
    for (name, c) in corner_names().into_iter().zip(eq.corners.all()) {
        all.push(q(format!("{name}_load"), c.load, Dimension::Force));
        all.push(q(format!("{name}_ride_height"), c.ride_height.unwrap_or(c.ride_height_change), Dimension::Length));
        all.push(q(format!("{name}_spring_force"), c.spring_force, Dimension::Force));
        all.push(q(format!("{name}_camber"), c.camber, Dimension::Angle));
        all.push(q(format!("{name}_toe"), c.toe, Dimension::Angle));
    }
    for (name, a) in AXLE_NAMES.into_iter().zip([&eq.axles.front, &eq.axles.rear]) {
        let c = if name == "front" { [&eq.corners.fl, &eq.corners.fr] } else { [&eq.corners.rl, &eq.corners.rr] };
        let change = (c[0].ride_height_change + c[1].ride_height_change) / 2.0;
        all.push(q(format!("{name}_ride_height"), a.ride_height.unwrap_or(change), Dimension::Length));
        all.push(q(format!("{name}_heave_wheel_rate"), a.heave_wheel_rate, Dimension::Stiffness));
        all.push(q(format!("{name}_roll_wheel_rate"), a.roll_wheel_rate, Dimension::Stiffness));
        all.push(q(format!("{name}_ride_frequency"), a.ride_frequency, Dimension::Frequency));
        all.push(q(format!("{name}_heave_damping_ratio"), a.heave_damping_ratio, Dimension::Ratio));
        all.push(q(format!("{name}_roll_damping_ratio"), a.roll_damping_ratio, Dimension::Ratio));
    }
    all.push(q("cross_weight".into(), eq.cross_weight, Dimension::Fraction));
    all.push(q("front_weight".into(), eq.front_weight, Dimension::Fraction));
    all.push(q("rake".into(), eq.rake.unwrap_or(eq.pitch), Dimension::Angle));
    all
}

/// One adjuster's row: the change of each quantity per unit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SensitivityRow {
    /// The adjuster (`fl_pushrod`).
    pub adjuster: String,
    /// The unit the row is per (`turn`, `mm`, `position`).
    pub unit: &'static str,
    /// Change of each quantity per unit, in [`pad_quantities`] order [SI per unit].
    pub change: Vec<f64>,
}

/// The equilibrium of `resolved` with `adjuster` written at `position`
/// (outside its range if need be: the tangent's small steps), solved from
/// `near`'s state.
pub fn solve_with(
    resolved: &Resolved,
    adjuster: Adjuster,
    position: f64,
    near: &Equilibrium,
) -> Result<Equilibrium, StaticsError> {
    solve_moved(&Pad::new(resolved)?, resolved, adjuster, position, near)
}

/// [`solve_with`] from `pad` (the pad of `resolved`): only the adjuster's
/// axle is rebuilt (an adjuster changes nothing of the car but its axle's
/// springs and linkage).
fn solve_moved(
    pad: &Pad,
    resolved: &Resolved,
    adjuster: Adjuster,
    position: f64,
    near: &Equilibrium,
) -> Result<Equilibrium, StaticsError> {
    let mut setup = resolved.analysed().clone();
    adjuster.write(&mut setup, position);
    pad.with_axle_of(&setup, adjuster.place.axle())?.solve_near(near)
}

/// The sensitivity of every adjuster of `resolved`, around its equilibrium `base`.
pub fn sensitivity(resolved: &Resolved, base: &Equilibrium) -> Result<Vec<SensitivityRow>, StaticsError> {
    sensitivity_of(resolved, base, &adjusters_of(resolved))
}

/// The sensitivity rows of `adjusters` (in their order), around `base`;
/// the rows are independent and computed on every core.
pub fn sensitivity_of(
    resolved: &Resolved,
    base: &Equilibrium,
    adjusters: &[Adjuster],
) -> Result<Vec<SensitivityRow>, StaticsError> {
    use rayon::prelude::*;
    let at = pad_quantities(base);
    let pad = Pad::new(resolved)?;
    adjusters
        .par_iter()
        .map(|&adjuster| {
            let (unit, unit_name) = adjuster.unit(resolved);
            let now = adjuster.position(resolved);
            let solve = |to: f64| solve_moved(&pad, resolved, adjuster, to, base).map(|e| pad_quantities(&e));
            let change = if adjuster.kind.is_table() {
                let (first, last) = adjuster.range(resolved);
                let (to, sign) = if now < last { (now.floor() + 1.0, 1.0) } else { (now.ceil() - 1.0, -1.0) };
                if to < first {
                    vec![0.0; at.len()]
                } else {
                    let moved = solve(to)?;
                    moved.iter().zip(&at).map(|(m, a)| sign * (m.value - a.value)).collect()
                }
            } else {
                let h = 0.01 * unit;
                let (up, down) = (solve(now + h)?, solve(now - h)?);
                up.iter().zip(&down).map(|(u, d)| (u.value - d.value) / (2.0 * h) * unit).collect()
            };
            Ok(SensitivityRow { adjuster: adjuster.to_string(), unit: unit_name, change })
        })
        .collect()
}
