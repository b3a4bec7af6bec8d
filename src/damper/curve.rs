//! Damper force–velocity curves, at the damper.
//!
//! Sign convention: damper velocity v > 0 in bump (compression), and the
//! damper force F is positive when it resists bump, so F(v) is
//! non-decreasing and F(v) v >= 0 apart from the gas force.
//!
//! Two forms:
//!
//! - [`PiecewiseCurve`]: per direction a low-speed slope c_ls up to the knee
//!   velocity v_k and a high-speed slope c_hs above it, continuous at the
//!   knee (thesis Figs. 3.7-3.8):
//!   F(v) = c_ls v for |v| <= v_k, F(v) = c_ls v_k + c_hs (|v| - v_k) beyond,
//!   with the rebound branch mirrored (F < 0 for v < 0), plus an optional
//!   constant gas force F_gas (the gas spring pushes the rod out, so it
//!   resists bump: F_gas >= 0 shifts the whole curve up).
//! - [`TableCurve`]: a measured monotone table (v_i, F_i), linear between
//!   points and extended beyond the ends with the end segments' slopes.
//!
//! Both give [`DamperCurve::force`] for time-domain use and
//! [`DamperCurve::linear_coefficient`] for frequency-domain use. The linear
//! coefficient is the mean of the bump and rebound slopes at zero velocity,
//! c_lin = (c_ls,bump + c_ls,rebound) / 2: for harmonic motion of amplitude
//! below the knee, a bilinear damper dissipates E = pi omega X^2 (c_b + c_r) / 2
//! per cycle (half the cycle in each direction), the energy of a linear damper
//! with exactly this coefficient (equivalent linearisation by energy).

use serde::Serialize;

use super::DamperError;

/// One direction of a piecewise-linear curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Branch {
    /// Low-speed slope, below the knee [N s/m].
    pub low_speed_slope: f64,
    /// High-speed slope, above the knee [N s/m].
    pub high_speed_slope: f64,
    /// Knee velocity between low and high speed [m/s].
    pub knee_velocity: f64,
}

impl Branch {
    /// Force magnitude at speed `speed` >= 0 [m/s] in this direction [N].
    pub fn force_magnitude(&self, speed: f64) -> f64 {
        if speed <= self.knee_velocity {
            self.low_speed_slope * speed
        } else {
            self.low_speed_slope * self.knee_velocity + self.high_speed_slope * (speed - self.knee_velocity)
        }
    }

    /// Slope dF/dv at speed `speed` >= 0 [N s/m] (the low-speed slope at the knee itself).
    pub fn slope(&self, speed: f64) -> f64 {
        if speed <= self.knee_velocity { self.low_speed_slope } else { self.high_speed_slope }
    }

    fn check(&self, direction: &'static str) -> Result<(), DamperError> {
        let bad = |what: &'static str, value: f64, allowed: &'static str| DamperError::InvalidCurve {
            what: format!("{direction} {what}"),
            value,
            allowed,
        };
        for (what, value) in [("low-speed slope", self.low_speed_slope), ("high-speed slope", self.high_speed_slope)] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(bad(what, value, "a finite slope >= 0 N s/m"));
            }
        }
        if !(self.knee_velocity.is_finite() && self.knee_velocity > 0.0) {
            return Err(bad("knee velocity", self.knee_velocity, "a finite velocity > 0 m/s"));
        }
        Ok(())
    }
}

/// Piecewise-linear bump/rebound curve with low/high-speed slopes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PiecewiseCurve {
    /// Compression (bump) branch, force against positive velocity.
    pub bump: Branch,
    /// Extension (rebound) branch.
    pub rebound: Branch,
    /// Constant gas force, resisting bump [N].
    pub gas_force: f64,
}

impl PiecewiseCurve {
    /// A checked curve: slopes >= 0, knees > 0, gas force >= 0.
    pub fn new(bump: Branch, rebound: Branch, gas_force: f64) -> Result<Self, DamperError> {
        bump.check("bump")?;
        rebound.check("rebound")?;
        if !(gas_force.is_finite() && gas_force >= 0.0) {
            return Err(DamperError::InvalidCurve {
                what: "gas force".into(),
                value: gas_force,
                allowed: "a finite force >= 0 N",
            });
        }
        Ok(PiecewiseCurve { bump, rebound, gas_force })
    }

    /// Damper force at damper velocity `v` (bump positive) [N].
    pub fn force(&self, v: f64) -> f64 {
        let damping = if v >= 0.0 { self.bump.force_magnitude(v) } else { -self.rebound.force_magnitude(-v) };
        damping + self.gas_force
    }
}

/// A measured monotone curve: velocities strictly increasing [m/s], forces
/// non-decreasing [N].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TableCurve {
    velocity: Vec<f64>,
    force: Vec<f64>,
}

impl TableCurve {
    /// A checked table: at least two points, finite, velocity strictly
    /// increasing, force non-decreasing.
    pub fn new(velocity: Vec<f64>, force: Vec<f64>) -> Result<Self, DamperError> {
        if velocity.len() != force.len() || velocity.len() < 2 {
            return Err(DamperError::InvalidTable {
                index: 0,
                reason: format!(
                    "needs at least two points and as many forces as velocities (got {} velocities, {} forces)",
                    velocity.len(),
                    force.len()
                ),
            });
        }
        for i in 0..velocity.len() {
            if !velocity[i].is_finite() || !force[i].is_finite() {
                return Err(DamperError::InvalidTable { index: i, reason: "values must be finite".into() });
            }
            if i > 0 && velocity[i] <= velocity[i - 1] {
                return Err(DamperError::InvalidTable {
                    index: i,
                    reason: format!(
                        "velocity {} m/s does not exceed the previous {} m/s (must strictly increase)",
                        velocity[i],
                        velocity[i - 1]
                    ),
                });
            }
            if i > 0 && force[i] < force[i - 1] {
                return Err(DamperError::InvalidTable {
                    index: i,
                    reason: format!(
                        "force {} N is below the previous {} N (a damper curve must not decrease)",
                        force[i],
                        force[i - 1]
                    ),
                });
            }
        }
        Ok(TableCurve { velocity, force })
    }

    /// Velocities of the table [m/s].
    pub fn velocities(&self) -> &[f64] {
        &self.velocity
    }

    /// Forces of the table [N].
    pub fn forces(&self) -> &[f64] {
        &self.force
    }

    /// Index i of the segment [v_i, v_i+1] used at `v` (end segments extend).
    fn segment(&self, v: f64) -> usize {
        let n = self.velocity.len();
        self.velocity.partition_point(|&x| x <= v).clamp(1, n - 1) - 1
    }

    fn slope(&self, i: usize) -> f64 {
        (self.force[i + 1] - self.force[i]) / (self.velocity[i + 1] - self.velocity[i])
    }

    /// Force at damper velocity `v` [N], linear between points and beyond.
    pub fn force(&self, v: f64) -> f64 {
        let i = self.segment(v);
        self.force[i] + self.slope(i) * (v - self.velocity[i])
    }

    /// Slopes just above and just below zero velocity [N s/m].
    fn slopes_at_zero(&self) -> (f64, f64) {
        let above = self.slope(self.segment(0.0));
        let below_index = self.velocity.partition_point(|&x| x < 0.0).clamp(1, self.velocity.len() - 1) - 1;
        (above, self.slope(below_index))
    }
}

/// Low/high-speed slopes of a curve in bump and rebound [N s/m].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Slopes {
    /// Low-speed bump slope [N s/m].
    pub ls_bump: f64,
    /// High-speed bump slope [N s/m].
    pub hs_bump: f64,
    /// Low-speed rebound slope [N s/m].
    pub ls_rebound: f64,
    /// High-speed rebound slope [N s/m].
    pub hs_rebound: f64,
}

/// Any damper curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum DamperCurve {
    /// Bump/rebound branches with low- and high-speed slopes.
    Piecewise(PiecewiseCurve),
    /// Measured or tabulated force-velocity points.
    Table(TableCurve),
}

impl DamperCurve {
    /// Damper force at damper velocity `v` (bump positive) [N].
    pub fn force(&self, v: f64) -> f64 {
        match self {
            DamperCurve::Piecewise(c) => c.force(v),
            DamperCurve::Table(t) => t.force(v),
        }
    }

    /// Slope dF/dv at damper velocity `v` [N s/m], the tangent the time
    /// integrator's Newton iteration uses.
    pub fn slope_at(&self, v: f64) -> f64 {
        match self {
            DamperCurve::Piecewise(c) => {
                if v >= 0.0 {
                    c.bump.slope(v)
                } else {
                    c.rebound.slope(-v)
                }
            }
            DamperCurve::Table(t) => t.slope(t.segment(v)),
        }
    }

    /// Index of the linear piece of the curve at damper velocity `v`: the
    /// force is affine in `v` and [`DamperCurve::slope_at`] constant while
    /// the index stays the same (piecewise: 0 rebound above the knee, 1
    /// rebound below it, 2 bump below the knee, 3 bump above it; table: the
    /// segment). The time integrator keys its factorisations on it.
    pub fn piece(&self, v: f64) -> usize {
        match self {
            DamperCurve::Piecewise(c) => match v >= 0.0 {
                true if v <= c.bump.knee_velocity => 2,
                true => 3,
                false if -v <= c.rebound.knee_velocity => 1,
                false => 0,
            },
            DamperCurve::Table(t) => t.segment(v),
        }
    }

    /// Linearised coefficient around zero velocity: the mean of the bump and
    /// rebound low-speed slopes (equal dissipation per cycle, see the module
    /// doc) [N s/m].
    pub fn linear_coefficient(&self) -> f64 {
        match self {
            DamperCurve::Piecewise(c) => 0.5 * (c.bump.low_speed_slope + c.rebound.low_speed_slope),
            DamperCurve::Table(t) => {
                let (above, below) = t.slopes_at_zero();
                0.5 * (above + below)
            }
        }
    }

    /// The four slopes [N s/m]: exact for a piecewise curve; for a table,
    /// the segment slopes just either side of zero (low speed) and at
    /// +/-`high_speed_velocity` [m/s] (high speed).
    pub fn slopes(&self, high_speed_velocity: f64) -> Slopes {
        match self {
            DamperCurve::Piecewise(c) => Slopes {
                ls_bump: c.bump.low_speed_slope,
                hs_bump: c.bump.high_speed_slope,
                ls_rebound: c.rebound.low_speed_slope,
                hs_rebound: c.rebound.high_speed_slope,
            },
            DamperCurve::Table(t) => {
                let (above, below) = t.slopes_at_zero();
                let at = |v: f64| t.slope(t.segment(v));
                Slopes {
                    ls_bump: above,
                    hs_bump: at(high_speed_velocity),
                    ls_rebound: below,
                    hs_rebound: at(-high_speed_velocity),
                }
            }
        }
    }

    /// The curve sampled at `n` >= 2 velocities evenly from -`vmax` to
    /// `vmax` [m/s]: (velocities [m/s], forces [N]).
    pub fn sample(&self, vmax: f64, n: usize) -> (Vec<f64>, Vec<f64>) {
        let velocity = symmetric_grid(vmax, n);
        let force = velocity.iter().map(|&v| self.force(v)).collect();
        (velocity, force)
    }
}

/// `n` >= 2 velocities evenly from -`vmax` to `vmax` [m/s].
pub fn symmetric_grid(vmax: f64, n: usize) -> Vec<f64> {
    let n = n.max(2);
    (0..n).map(|i| -vmax + 2.0 * vmax * i as f64 / (n - 1) as f64).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn branch(ls: f64, hs: f64, knee: f64) -> Branch {
        Branch { low_speed_slope: ls, high_speed_slope: hs, knee_velocity: knee }
    }

    /// By hand: bump 1000/400 N s/m, knee 0.05 m/s: F(0.03) = 30 N,
    /// F(0.2) = 50 + 400 x 0.15 = 110 N; rebound 2000/800, knee 0.1:
    /// F(-0.3) = -(200 + 800 x 0.2) = -360 N; gas 20 N shifts all.
    #[test]
    fn piecewise_by_hand() {
        let c = PiecewiseCurve::new(branch(1000.0, 400.0, 0.05), branch(2000.0, 800.0, 0.1), 20.0).unwrap();
        let tol = 1e-9; // exact arithmetic on short decimals
        assert!((c.force(0.03) - 50.0).abs() < tol);
        assert!((c.force(0.2) - 130.0).abs() < tol);
        assert!((c.force(-0.3) - (-340.0)).abs() < tol);
        assert!((c.force(0.0) - 20.0).abs() < tol);
        let curve = DamperCurve::Piecewise(c);
        assert!((curve.linear_coefficient() - 1500.0).abs() < tol);
    }

    /// Energy check of the linearisation, independent of the formula: the
    /// dissipated energy of x = X sin(w t) through a bilinear damper (below
    /// the knee), integrated numerically over one period, equals that of a
    /// linear damper of the linear coefficient, pi c w X^2.
    #[test]
    fn linear_coefficient_dissipates_the_same_energy_per_cycle() {
        let c = DamperCurve::Piecewise(
            PiecewiseCurve::new(branch(800.0, 300.0, 0.1), branch(2400.0, 900.0, 0.1), 0.0).unwrap(),
        );
        let (amp, w) = (0.002, 20.0); // peak velocity 0.04 m/s < knee
        let n = 200_000;
        let dt = 2.0 * std::f64::consts::PI / w / n as f64;
        let energy: f64 = (0..n)
            .map(|i| {
                let v = amp * w * (w * (i as f64 + 0.5) * dt).cos();
                c.force(v) * v * dt
            })
            .sum();
        let linear = std::f64::consts::PI * c.linear_coefficient() * w * amp * amp;
        // midpoint rule on a smooth periodic integrand: error far below 1e-9 relative
        assert!(((energy - linear) / linear).abs() < 1e-9, "{energy} vs {linear}");
    }

    #[test]
    fn table_interpolates_extrapolates_and_linearises() {
        let t = TableCurve::new(vec![-0.2, -0.1, 0.0, 0.1, 0.3], vec![-300.0, -200.0, 0.0, 80.0, 120.0]).unwrap();
        let tol = 1e-9; // exact arithmetic
        assert!((t.force(0.05) - 40.0).abs() < tol);
        assert!((t.force(0.5) - 160.0).abs() < tol); // end slope 200 N s/m
        assert!((t.force(-0.3) - (-400.0)).abs() < tol); // end slope 1000 N s/m
        let c = DamperCurve::Table(t);
        assert!((c.linear_coefficient() - 0.5 * (800.0 + 2000.0)).abs() < tol);
    }

    #[test]
    fn bad_tables_and_curves_are_refused() {
        assert!(matches!(
            TableCurve::new(vec![0.0, 0.1, 0.1], vec![0.0, 1.0, 2.0]),
            Err(DamperError::InvalidTable { index: 2, .. })
        ));
        assert!(matches!(
            TableCurve::new(vec![0.0, 0.1, 0.2], vec![0.0, 5.0, 2.0]),
            Err(DamperError::InvalidTable { index: 2, .. })
        ));
        assert!(TableCurve::new(vec![0.0], vec![0.0]).is_err());
        assert!(PiecewiseCurve::new(branch(-1.0, 1.0, 0.1), branch(1.0, 1.0, 0.1), 0.0).is_err());
        assert!(PiecewiseCurve::new(branch(1.0, 1.0, 0.0), branch(1.0, 1.0, 0.1), 0.0).is_err());
    }

    fn piecewise_strategy() -> impl Strategy<Value = PiecewiseCurve> {
        (0.0..5e4, 0.0..5e4, 1e-3..0.5, 0.0..5e4, 0.0..5e4, 1e-3..0.5, 0.0..500.0)
            .prop_map(|(a, b, k1, c, d, k2, gas)| PiecewiseCurve::new(branch(a, b, k1), branch(c, d, k2), gas).unwrap())
    }

    proptest! {
        /// Every piecewise curve is monotone and continuous (at the knees
        /// and at zero): forces either side of any point meet as the gap
        /// closes, bounded by the steepest slope times the gap.
        #[test]
        fn piecewise_curves_are_monotone_and_continuous(c in piecewise_strategy(), v in -1.0..1.0f64, dv in 1e-9..1e-3f64) {
            prop_assert!(c.force(v + dv) >= c.force(v));
            let max_slope = [c.bump.low_speed_slope, c.bump.high_speed_slope, c.rebound.low_speed_slope, c.rebound.high_speed_slope]
                .into_iter().fold(0.0, f64::max);
            // Lipschitz bound: a jump anywhere would exceed slope x gap; 1e-9 N covers rounding.
            prop_assert!((c.force(v + dv) - c.force(v)).abs() <= max_slope * dv + 1e-9);
            for knee in [c.bump.knee_velocity, -c.rebound.knee_velocity] {
                prop_assert!((c.force(knee + 1e-12) - c.force(knee - 1e-12)).abs() <= max_slope * 2e-12 + 1e-9);
            }
        }

        /// Table curves built from sorted monotone data are monotone and
        /// continuous, and pass through their points.
        #[test]
        fn table_curves_are_monotone_and_continuous(
            steps in proptest::collection::vec((1e-3..0.2f64, 0.0..500.0f64), 2..12),
            v in -2.0..2.0f64, dv in 1e-9..1e-3f64,
        ) {
            let mut velocity = vec![-1.0];
            let mut force = vec![-1000.0];
            for (dvel, df) in &steps {
                velocity.push(velocity.last().unwrap() + dvel);
                force.push(force.last().unwrap() + df);
            }
            let t = TableCurve::new(velocity.clone(), force.clone()).unwrap();
            prop_assert!(t.force(v + dv) >= t.force(v) - 1e-9);
            let max_slope = (0..velocity.len() - 1).map(|i| t.slope(i)).fold(0.0, f64::max);
            prop_assert!((t.force(v + dv) - t.force(v)).abs() <= max_slope * dv + 1e-9);
            for (vi, fi) in velocity.iter().zip(&force) {
                // interpolation at a node returns the node's force up to rounding of the sums above
                prop_assert!((t.force(*vi) - fi).abs() < 1e-9 * (1.0 + fi.abs()));
            }
        }

        /// Within one piece the curve is a straight line: the force changes
        /// by exactly slope x dv (to rounding of forces of order 1e3 N), which
        /// is what lets the integrator reuse one factorisation per piece.
        #[test]
        fn a_piece_is_affine(c in piecewise_strategy(), v in -1.0..1.0f64, dv in -1e-3..1e-3f64) {
            let curve = DamperCurve::Piecewise(c);
            if curve.piece(v) == curve.piece(v + dv) {
                let predicted = curve.force(v) + curve.slope_at(v) * dv;
                prop_assert!((curve.force(v + dv) - predicted).abs() < 1e-9 * (1.0 + curve.force(v).abs()));
                prop_assert_eq!(curve.slope_at(v), curve.slope_at(v + dv));
            }
        }
    }
}
