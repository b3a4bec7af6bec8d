//! Frequency response of a ride model to road input, and the thesis's
//! transmissibility ratio (eq. 3.13).
//!
//! For road input r_j = R e^{i omega t} under tyre j, the steady response is
//! X(omega) = (K - omega^2 M + i omega C)^-1 (K_r + i omega C_r) e_j (complex
//! LU, nalgebra). Outputs per unit road elevation: body vertical, pitch and
//! roll acceleration (-omega^2 X), suspension travel per corner (travel . X)
//! and dynamic tyre load (k_t + i omega c_t)(r - z_u).

use nalgebra::{Complex, DMatrix};

use super::model::RideModel;

/// A response quantity of a model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Output {
    /// Body vertical acceleration at the sprung CG [m/s^2 per m].
    BodyAcceleration,
    /// Pitch acceleration [rad/s^2 per m] (full and half car).
    PitchAcceleration,
    /// Roll acceleration [rad/s^2 per m] (full car).
    RollAcceleration,
    /// Suspension compression at corner i [m per m].
    Travel(usize),
    /// Dynamic tyre load at corner i [N per m].
    TyreLoad(usize),
}

impl Output {
    /// Whether the model has this output.
    pub fn exists_in(self, model: &RideModel) -> bool {
        match self {
            Output::BodyAcceleration => true,
            Output::PitchAcceleration => model.dofs.contains(&"pitch"),
            Output::RollAcceleration => model.dofs.contains(&"roll"),
            Output::Travel(i) | Output::TyreLoad(i) => i < model.corners.len(),
        }
    }
}

/// Displacement response matrix X (n x inputs) at `frequency` [Hz]; `None`
/// if the dynamic stiffness is singular (an undamped resonance hit exactly).
pub fn displacement_response(model: &RideModel, frequency: f64) -> Option<DMatrix<Complex<f64>>> {
    let w = 2.0 * std::f64::consts::PI * frequency;
    let dynamic = dynamic_stiffness(&model.mass, &model.damping, &model.stiffness, w);
    dynamic.lu().solve(&input_forcing(&model.input_stiffness(), &model.input_damping(), w))
}

/// Dynamic stiffness A = K - omega^2 M + i omega C at `w` [rad/s] (also of
/// matrix derivatives: A is linear in M, C, K).
pub fn dynamic_stiffness(
    mass: &DMatrix<f64>,
    damping: &DMatrix<f64>,
    stiffness: &DMatrix<f64>,
    w: f64,
) -> DMatrix<Complex<f64>> {
    DMatrix::from_fn(mass.nrows(), mass.ncols(), |i, j| {
        Complex::new(stiffness[(i, j)] - w * w * mass[(i, j)], w * damping[(i, j)])
    })
}

/// Road forcing B = K_r + i omega C_r at `w` [rad/s] (n x inputs).
pub fn input_forcing(kr: &DMatrix<f64>, cr: &DMatrix<f64>, w: f64) -> DMatrix<Complex<f64>> {
    DMatrix::from_fn(kr.nrows(), kr.ncols(), |i, j| Complex::new(kr[(i, j)], w * cr[(i, j)]))
}

/// The FRF row of `output` over the road inputs at `frequency` [Hz]
/// (zeros for an output the model does not have).
pub fn output_response(
    model: &RideModel,
    output: Output,
    frequency: f64,
    x: &DMatrix<Complex<f64>>,
) -> Vec<Complex<f64>> {
    let mut row = vec![Complex::new(0.0, 0.0); model.corners.len()];
    if let Some(map) = OutputMap::of(model, output) {
        map.row_into(2.0 * std::f64::consts::PI * frequency, x, &mut row);
    }
    row
}

/// How an output's FRF scales with frequency (see [`OutputMap`]).
#[derive(Debug, Clone, Copy, PartialEq)]
enum OutputScale {
    /// Displacement to acceleration: -omega^2.
    Acceleration,
    /// A displacement itself: 1.
    Unit,
    /// Tyre load: k_t + i omega c_t [N/m].
    Tyre { rate: f64, damping: f64 },
}

/// An output as an affine map of the displacement response X (n x inputs):
///
///   h_j = s(omega) (c . X[:, j] + [j = direct]),
///
/// the form every [`Output`] has: an acceleration is c = e_dof,
/// s = -omega^2; a travel is c = the corner's travel row, s = 1; a dynamic
/// tyre load (k_t + i omega c_t)(r_i - z_u) is c = -e_wheel, direct = the
/// corner's own input, s = k_t + i omega c_t. Its linear part (without the
/// direct term) maps a derivative dX to dh.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct OutputMap {
    /// Nonzero entries of c: (DOF index, coefficient) [output unit per DOF unit].
    terms: Vec<(usize, f64)>,
    /// The input that reaches the output directly (tyre load), if any.
    direct: Option<usize>,
    scale: OutputScale,
}

impl OutputMap {
    /// The map of `output`, or `None` if `model` has no such output.
    pub(crate) fn of(model: &RideModel, output: Output) -> Option<OutputMap> {
        if !output.exists_in(model) {
            return None;
        }
        let dof = |name: &str| model.dofs.iter().position(|d| *d == name);
        let map = match output {
            Output::BodyAcceleration | Output::PitchAcceleration | Output::RollAcceleration => {
                let name = match output {
                    Output::BodyAcceleration => "heave",
                    Output::PitchAcceleration => "pitch",
                    _ => "roll",
                };
                OutputMap { terms: vec![(dof(name)?, 1.0)], direct: None, scale: OutputScale::Acceleration }
            }
            Output::Travel(c) => OutputMap {
                terms: model.corners[c].travel.iter().copied().enumerate().filter(|(_, t)| *t != 0.0).collect(),
                direct: None,
                scale: OutputScale::Unit,
            },
            Output::TyreLoad(c) => {
                let corner = &model.corners[c];
                OutputMap {
                    terms: vec![(corner.wheel_dof, -1.0)],
                    direct: Some(c),
                    scale: OutputScale::Tyre { rate: corner.tyre_rate, damping: corner.tyre_damping },
                }
            }
        };
        Some(map)
    }

    /// h = s (c . X + direct) into `row` (one entry per input) at `w` [rad/s].
    pub(crate) fn row_into(&self, w: f64, x: &DMatrix<Complex<f64>>, row: &mut [Complex<f64>]) {
        self.apply(w, x, self.direct, row);
    }

    /// The linear part dh = s (c . dX) into `row`, at `w` [rad/s].
    pub(crate) fn linear_row_into(&self, w: f64, dx: &DMatrix<Complex<f64>>, row: &mut [Complex<f64>]) {
        self.apply(w, dx, None, row);
    }

    fn apply(&self, w: f64, x: &DMatrix<Complex<f64>>, direct: Option<usize>, row: &mut [Complex<f64>]) {
        let n = x.nrows();
        for (h, column) in row.iter_mut().zip(x.as_slice().chunks_exact(n)) {
            *h = self.terms.iter().map(|&(i, c)| column[i] * c).sum();
        }
        if let Some(j) = direct {
            row[j] += Complex::new(1.0, 0.0);
        }
        match self.scale {
            OutputScale::Acceleration => row.iter_mut().for_each(|h| *h *= -w * w),
            OutputScale::Unit => {}
            OutputScale::Tyre { rate, damping } => {
                let s = Complex::new(rate, w * damping);
                row.iter_mut().for_each(|h| *h *= s);
            }
        }
    }
}

/// One FRF curve: the gain from a single-profile road (both tracks equal,
/// rear delayed by wheelbase / speed) to an output.
pub struct FrfCurve {
    pub name: String,
    pub magnitude: Vec<f64>,
}

/// Road-to-output gains of `model` at `speed` [m/s] over `freqs` [Hz].
pub fn road_gain_curves(model: &RideModel, speed: f64, freqs: &[f64]) -> Vec<FrfCurve> {
    let mut outputs = vec![("body_accel".to_string(), Output::BodyAcceleration)];
    if Output::PitchAcceleration.exists_in(model) {
        outputs.push(("pitch_accel".to_string(), Output::PitchAcceleration));
    }
    for (i, c) in model.corners.iter().enumerate() {
        outputs.push((format!("travel_{}", c.name), Output::Travel(i)));
        outputs.push((format!("tyre_load_{}", c.name), Output::TyreLoad(i)));
    }
    let mut curves: Vec<FrfCurve> =
        outputs.iter().map(|(n, _)| FrfCurve { name: n.clone(), magnitude: Vec::new() }).collect();
    for &f in freqs {
        let x = displacement_response(model, f);
        for (curve, (_, o)) in curves.iter_mut().zip(&outputs) {
            let gain = x.as_ref().map_or(f64::INFINITY, |x| {
                let row = output_response(model, *o, f, x);
                let w = 2.0 * std::f64::consts::PI * f;
                let total: Complex<f64> = row
                    .iter()
                    .zip(&model.corners)
                    .map(|(h, c)| h * Complex::from_polar(1.0, -w * c.behind_front_axle / speed))
                    .sum();
                total.norm()
            });
            curve.magnitude.push(gain);
        }
    }
    curves
}

/// The thesis's transmissibility ratio X_R(eta, zeta) of a base-excited
/// single-DOF oscillator (eq. 3.13): output over input displacement
/// amplitude, eta = Omega / omega_0.
#[cfg(test)]
pub fn transmissibility(eta: f64, zeta: f64) -> f64 {
    let two_zeta_eta = 2.0 * zeta * eta;
    ((1.0 + two_zeta_eta.powi(2)) / ((1.0 - eta * eta).powi(2) + two_zeta_eta.powi(2))).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::model::{Corner, ModelKind, RideModel, Track};

    /// A base-excited SDOF as a degenerate "quarter car": a massless wheel
    /// is not allowed, so use a very stiff tyre and a light wheel; the body
    /// response then follows eq. 3.13.
    fn sdof(m: f64, k: f64, c: f64) -> RideModel {
        let (mu, kt) = (1e-3, 1e12);
        RideModel {
            kind: ModelKind::Quarter,
            dofs: vec!["heave", "wheel"],
            mass: DMatrix::from_row_slice(2, 2, &[m, 0.0, 0.0, mu]),
            damping: DMatrix::from_row_slice(2, 2, &[c, -c, -c, c]),
            dampers: Vec::new(),
            stiffness: DMatrix::from_row_slice(2, 2, &[k, -k, -k, k + kt]),
            corners: vec![Corner {
                name: "front",
                behind_front_axle: 0.0,
                track: Track::Centre,
                wheel_dof: 1,
                travel: vec![-1.0, 1.0],
                tyre_rate: kt,
                tyre_damping: 0.0,
                static_load: m * 9.81,
                bump_stop: None,
            }],
            wheelbase: 1.0,
        }
    }

    #[test]
    fn body_response_of_a_base_excited_oscillator_is_eq_3_13() {
        let (m, k, zeta): (f64, f64, f64) = (100.0, 40_000.0, 0.3);
        let c = zeta * 2.0 * (k * m).sqrt();
        let model = sdof(m, k, c);
        let f0 = (k / m).sqrt() / (2.0 * std::f64::consts::PI);
        for eta in [0.2, 0.9, 1.0, 1.414, 3.0] {
            let x = displacement_response(&model, eta * f0).unwrap();
            // The stiff tyre lets the wheel lag the road by about k / k_t = 4e-8
            // relative, so the body follows eq. 3.13 to that order; 1e-6 bounds it.
            let err = (x[(0, 0)].norm() - transmissibility(eta, zeta)).abs();
            assert!(err < 1e-6, "eta {eta}: {err}");
        }
        // Crossover at sqrt(2) for every damping ratio (thesis Fig. 3.6).
        for zeta in [0.1, 0.5, 1.0] {
            assert!((transmissibility(2f64.sqrt(), zeta) - 1.0).abs() < 1e-12);
        }
    }
}
