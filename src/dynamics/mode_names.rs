//! Names of ride modes, by a rule whose decisions sit far from the values
//! real cars produce, so round-off cannot flip a name.
//!
//! With e_i = M_ii |x_i|^2 the kinetic-energy weight of DOF i in shape x
//! (complex for damped modes):
//!
//! 1. body modes: when the body DOFs (heave, pitch, roll) hold at least half
//!    of the energy, the mode is named after the body DOF holding most;
//! 2. wheel modes: `hop` for symmetric modes (left and right wheels in
//!    phase), `tramp` for antisymmetric ones (the parity of the block of
//!    [`super::mode_blocks`]; without blocks, whichever of the axles'
//!    in- and out-of-phase parts holds more energy); with f the front
//!    wheels' share of the wheel energy, `front_wheel_*` for f >= 2/3,
//!    `rear_wheel_*` for f <= 1/3, and otherwise, front and rear wheels
//!    moving together, `coupled_wheel_*_in_phase` or `_out_of_phase` by
//!    the sign of Re(conj(a_f) a_r) of the axles' hop (or tramp) amplitudes.
//!    The quarter car's wheel mode is `wheel_hop`.
//!
//! Modes of one frequency band that land on the same name are numbered in
//! frequency order: `roll`, `roll_2`.

use nalgebra::Complex;

use super::mode_blocks::Parity;
use super::model::RideModel;

/// Body DOFs of the ride models.
const BODY: [&str; 3] = ["heave", "pitch", "roll"];

/// Amplitude of an axle's wheels in hop (left + right) / 2 or tramp
/// (left - right) / 2; a lumped wheel is its own hop amplitude.
fn axle_amplitude(model: &RideModel, x: &[Complex<f64>], front: bool, tramp: bool) -> Complex<f64> {
    let at = |name: &str| model.dofs.iter().position(|d| *d == name).map(|i| x[i]);
    let (lumped, left, right) =
        if front { ("wheel_front", "wheel_fl", "wheel_fr") } else { ("wheel_rear", "wheel_rl", "wheel_rr") };
    if let Some(v) = at(lumped) {
        return if tramp { Complex::new(0.0, 0.0) } else { v };
    }
    match (at(left), at(right)) {
        (Some(l), Some(r)) => (if tramp { l - r } else { l + r }) / 2.0,
        _ => Complex::new(0.0, 0.0),
    }
}

/// Kinetic-energy weight of the wheel DOFs of one axle.
fn axle_energy(model: &RideModel, energy: &[f64], front: bool) -> f64 {
    let names: &[&str] =
        if front { &["wheel_front", "wheel_fl", "wheel_fr"] } else { &["wheel_rear", "wheel_rl", "wheel_rr"] };
    model.dofs.iter().zip(energy).filter(|(d, _)| names.contains(d)).map(|(_, e)| e).sum()
}

/// The name of a mode of `model` with shape `x` (model DOFs) from a block
/// of `parity`.
pub(crate) fn mode_name(model: &RideModel, x: &[Complex<f64>], parity: Parity) -> String {
    let energy: Vec<f64> = (0..model.n()).map(|i| model.mass[(i, i)] * x[i].norm_sqr()).collect();
    let total: f64 = energy.iter().sum();
    // Body DOFs: heave, pitch, roll, and any DOF that is not a wheel.
    let body: Vec<(usize, f64)> = (0..model.n())
        .filter(|&i| BODY.contains(&model.dofs[i]) || !model.dofs[i].starts_with("wheel"))
        .map(|i| (i, energy[i]))
        .collect();
    let body_energy: f64 = body.iter().map(|(_, e)| e).sum();
    if body_energy >= 0.5 * total
        && let Some(&(i, _)) = body.iter().max_by(|a, b| a.1.total_cmp(&b.1))
    {
        return model.dofs[i].to_string();
    }
    if model.dofs.contains(&"wheel") {
        return "wheel_hop".to_string();
    }
    let tramp = match parity {
        Parity::Symmetric => false,
        Parity::Antisymmetric => true,
        Parity::Unknown => {
            let part = |t: bool| [true, false].iter().map(|&f| axle_amplitude(model, x, f, t).norm_sqr()).sum::<f64>();
            part(true) > part(false)
        }
    };
    let kind = if tramp { "tramp" } else { "hop" };
    let (front, rear) = (axle_energy(model, &energy, true), axle_energy(model, &energy, false));
    let share = front / (front + rear);
    if share >= 2.0 / 3.0 {
        format!("front_wheel_{kind}")
    } else if share <= 1.0 / 3.0 {
        format!("rear_wheel_{kind}")
    } else {
        let (a_f, a_r) = (axle_amplitude(model, x, true, tramp), axle_amplitude(model, x, false, tramp));
        let phase = if (a_f.conj() * a_r).re >= 0.0 { "in_phase" } else { "out_of_phase" };
        format!("coupled_wheel_{kind}_{phase}")
    }
}

/// Number repeated names in list order: the second `roll` becomes `roll_2`.
pub(crate) fn number_repeats<'a>(names: impl Iterator<Item = &'a mut String>) {
    let mut names: Vec<&mut String> = names.collect();
    let original: Vec<String> = names.iter().map(|n| n.to_string()).collect();
    for (i, name) in names.iter_mut().enumerate() {
        let earlier = original[..i].iter().filter(|n| **n == original[i]).count();
        if earlier > 0 {
            **name = format!("{}_{}", original[i], earlier + 1);
        }
    }
}
