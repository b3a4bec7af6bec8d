//! How an axle's springs, bars and dampers are driven by its two wheels, and
//! the wheel rates that follow by energy balance.
//!
//! Each element i (spring, bar, damper) deflects linearly with the wheel
//! travels z = (z_left, z_right): delta_i = g_i . z, where g_i is its
//! installation vector (element travel per unit wheel travel). Its energy
//! (1/2) k_i delta_i^2 = (1/2) z^T (k_i g_i g_i^T) z, so the axle's wheel
//! stiffness matrix is K_w = sum_i k_i g_i g_i^T (and likewise the damping
//! matrix C_w from the dampers). The mode rates per wheel follow:
//!
//! - heave (both wheels z): WR_heave = (1,1) K_w (1,1)^T / 2
//! - roll (z and -z):       WR_roll  = (1,-1) K_w (1,-1)^T / 2
//! - single-wheel bump:     WR_bump  = K_w[0][0]
//!
//! Motion ratios (thesis eq. 3.1) are wheel travel per unit element travel
//! in the element's mode. Installation vectors:
//!
//! - decoupled heave element, mode motion ratio MR_h: g = (1, 1) / (2 MR_h),
//!   so WR_heave = k_h / (2 MR_h^2). For the thesis's layout (each rocker
//!   moves the element's end by z / MR_rocker, MR_h = MR_rocker / 2) this is
//!   k_h = WR MR_rocker^2 / 2, the thesis's eq. 3.30.
//! - decoupled roll element, MR_r: g = (1, -1) / (2 MR_r), WR_roll = k_r / (2
//!   MR_r^2). The thesis's eq. 3.39 (k_r = WR MR^2) drops this sharing factor
//!   (`docs/thesis-corrections.md`, eqs. 3.25-3.30, 3.39).
//! - corner spring, MR: g = (1, 0) / MR and (0, 1) / MR: WR = k / MR^2 (eq. 3.3).
//! - anti-roll bar, rate k_b per drop link with the other end held, MR_b:
//!   g = (1, -1) / MR_b, adding 2 k_b / MR_b^2 to the roll rate, k_b / MR_b^2
//!   to single-wheel bump and nothing to heave.

use nalgebra::{Matrix2, Vector2};

use crate::setup::{Axle, Suspension};

/// One linear element of an axle: its rate and installation vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Element {
    /// Rate [N/m] for a spring or bar, [N s/m] for a damper.
    pub rate: f64,
    /// Element travel per unit (left, right) wheel travel [-].
    pub installation: Vector2<f64>,
}

impl Element {
    /// The element's contribution k g g^T to the wheel matrix.
    fn wheel_matrix(&self) -> Matrix2<f64> {
        self.installation * self.installation.transpose() * self.rate
    }
}

/// The springs and dampers of one axle as installation elements.
#[derive(Debug, Clone, PartialEq)]
pub struct AxleInstallation {
    pub springs: Vec<Element>,
    pub dampers: Vec<Element>,
}

const HEAVE: Vector2<f64> = Vector2::new(1.0, 1.0);
const ROLL: Vector2<f64> = Vector2::new(1.0, -1.0);

/// Installation vector of a decoupled heave element with mode ratio `mr`.
pub fn heave_element(mr: f64) -> Vector2<f64> {
    HEAVE / (2.0 * mr)
}

/// Installation vector of a decoupled roll element with mode ratio `mr`.
pub fn roll_element(mr: f64) -> Vector2<f64> {
    ROLL / (2.0 * mr)
}

impl AxleInstallation {
    /// The elements of a setup axle.
    pub fn of(axle: &Axle) -> Self {
        match &axle.suspension {
            Suspension::Decoupled(d) => AxleInstallation {
                springs: vec![
                    Element { rate: d.heave_spring.si(), installation: heave_element(d.heave_motion_ratio.si()) },
                    Element { rate: d.roll_spring.si(), installation: roll_element(d.roll_motion_ratio.si()) },
                ],
                dampers: vec![
                    Element { rate: d.heave_damper.si(), installation: heave_element(d.heave_motion_ratio.si()) },
                    Element { rate: d.roll_damper.si(), installation: roll_element(d.roll_motion_ratio.si()) },
                ],
            },
            Suspension::Corner(c) => {
                let mr = c.motion_ratio.si();
                let dmr = c.damper_motion_ratio();
                let mut springs = vec![
                    Element { rate: c.spring.si(), installation: Vector2::new(1.0 / mr, 0.0) },
                    Element { rate: c.spring.si(), installation: Vector2::new(0.0, 1.0 / mr) },
                ];
                if let (Some(rate), Some(bar_mr)) = (c.bar_rate, c.bar_motion_ratio) {
                    springs.push(Element { rate: rate.si(), installation: ROLL / bar_mr.si() });
                }
                let dampers = vec![
                    Element { rate: c.damper.si(), installation: Vector2::new(1.0 / dmr, 0.0) },
                    Element { rate: c.damper.si(), installation: Vector2::new(0.0, 1.0 / dmr) },
                ];
                AxleInstallation { springs, dampers }
            }
        }
    }

    /// Wheel stiffness matrix K_w = sum k g g^T [N/m], (left, right).
    pub fn stiffness_matrix(&self) -> Matrix2<f64> {
        self.springs.iter().map(Element::wheel_matrix).sum()
    }

    /// Wheel damping matrix C_w = sum c g g^T [N s/m], (left, right).
    pub fn damping_matrix(&self) -> Matrix2<f64> {
        self.dampers.iter().map(Element::wheel_matrix).sum()
    }
}

/// Per-wheel rate of a wheel matrix in heave [same unit as the matrix].
pub fn heave_rate(matrix: &Matrix2<f64>) -> f64 {
    (HEAVE.transpose() * matrix * HEAVE)[0] / 2.0
}

/// Per-wheel rate of a wheel matrix in roll.
pub fn roll_rate(matrix: &Matrix2<f64>) -> f64 {
    (ROLL.transpose() * matrix * ROLL)[0] / 2.0
}

/// Rate of a wheel matrix for one wheel moving, the other held.
pub fn bump_rate(matrix: &Matrix2<f64>) -> f64 {
    matrix[(0, 0)]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Energy check done independently of the matrix: move the wheels,
    /// compute each element's deflection by hand, sum (1/2) k delta^2, and
    /// compare with (1/2) WR z^2 per wheel.
    #[test]
    fn decoupled_rates_by_energy_balance() {
        let (kh, kr, mrh, mrr) = (20_000.0, 15_000.0, 0.5, 0.6);
        let inst = AxleInstallation {
            springs: vec![
                Element { rate: kh, installation: heave_element(mrh) },
                Element { rate: kr, installation: roll_element(mrr) },
            ],
            dampers: vec![],
        };
        let k = inst.stiffness_matrix();
        let z = 0.01;
        // Heave: heave element shortens z / MR_h, roll element does not move.
        let energy = 0.5 * kh * (z / mrh).powi(2);
        assert!((heave_rate(&k) - energy / (2.0 * 0.5 * z * z)).abs() < 1e-6);
        assert!((heave_rate(&k) - kh / (2.0 * mrh * mrh)).abs() < 1e-6);
        // Roll: roll element moves z / MR_r, heave element none.
        let energy = 0.5 * kr * (z / mrr).powi(2);
        assert!((roll_rate(&k) - energy / (2.0 * 0.5 * z * z)).abs() < 1e-6);
        // Single wheel: half heave plus half roll; each element moves z / (2 MR).
        let energy = 0.5 * kh * (z / (2.0 * mrh)).powi(2) + 0.5 * kr * (z / (2.0 * mrr)).powi(2);
        assert!((bump_rate(&k) - energy / (0.5 * z * z)).abs() < 1e-6);
    }

    /// Thesis eq. 3.30: SR_heave = WR MR^2 / 2 with MR the rocker ratio.
    /// With the rocker ratio 1.2 the mode ratio is 0.6; a wheel rate of
    /// 40 N/mm then needs SR = 40 x 1.44 / 2 = 28.8 N/mm.
    #[test]
    fn thesis_heave_relation_3_30_is_recovered() {
        let rocker = 1.2;
        let wr_target = 40_000.0;
        let sr_thesis = wr_target * rocker * rocker / 2.0;
        let inst = AxleInstallation {
            springs: vec![Element { rate: sr_thesis, installation: heave_element(rocker / 2.0) }],
            dampers: vec![],
        };
        assert!((heave_rate(&inst.stiffness_matrix()) - wr_target).abs() < 1e-9);
        assert!((sr_thesis - 28_800.0).abs() < 1e-9);
    }

    /// Corner springs + bar, by hand: k = 30 N/mm at MR 0.9 gives 37.037 N/mm
    /// at the wheel; a 10 N/mm bar at MR 1.25 adds 2 x 10 / 1.5625 = 12.8
    /// N/mm in roll, 6.4 N/mm in single-wheel bump and nothing in heave.
    #[test]
    fn corner_and_bar_by_hand() {
        let (k, mr, kb, mrb) = (30_000.0, 0.9, 10_000.0, 1.25);
        let inst = AxleInstallation {
            springs: vec![
                Element { rate: k, installation: Vector2::new(1.0 / mr, 0.0) },
                Element { rate: k, installation: Vector2::new(0.0, 1.0 / mr) },
                Element { rate: kb, installation: ROLL / mrb },
            ],
            dampers: vec![],
        };
        let m = inst.stiffness_matrix();
        let wheel = k / (mr * mr);
        assert!((heave_rate(&m) - wheel).abs() < 1e-9);
        assert!((roll_rate(&m) - (wheel + 12_800.0)).abs() < 1e-9);
        assert!((bump_rate(&m) - (wheel + 6_400.0)).abs() < 1e-9);
    }
}
