//! Heave and pitch of the sprung body on its ride rates: the coupled 2-DOF
//! eigenproblem K x = omega^2 M x with x = (z, theta) at the sprung CG.
//!
//! With k_f, k_r the axle ride rates (two wheels, eq. 3.4) at a ahead of and
//! b behind the sprung CG, and pitch theta positive nose down (ISO 8855),
//! the front deflects z - a theta and the rear z + b theta, so
//!
//!   M = diag(m_s, I_y),
//!   K = [[k_f + k_r, -k_f a + k_r b], [-k_f a + k_r b, k_f a^2 + k_r b^2]].
//!
//! Solved as the symmetric problem M^-1/2 K M^-1/2 (nalgebra). The unsprung
//! masses are left out, as in the usual "ride frequency" (Milliken, RCVD
//! ch. 16). The mode with the larger mass-normalised heave participation
//! |z| / (r_y |theta|), r_y = sqrt(I_y / m_s), is called heave.

use std::f64::consts::PI;

use nalgebra::{Matrix2, SymmetricEigen};
use serde::Serialize;

/// One body mode of the heave-pitch model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BodyMode {
    /// Natural frequency [Hz].
    pub frequency: f64,
    /// Node of the mode (pitch centre): distance ahead of the sprung CG [m];
    /// infinite for pure heave.
    pub node_ahead_of_cg: f64,
}

/// The two body modes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HeavePitch {
    pub heave: BodyMode,
    pub pitch: BodyMode,
}

/// Heave and pitch modes of a body of mass `m` [kg] and pitch inertia `i_y`
/// [kg m^2] on axle ride rates `k_f`, `k_r` [N/m] at `a` ahead of and `b`
/// behind its CG [m].
pub fn heave_pitch(m: f64, i_y: f64, k_f: f64, k_r: f64, a: f64, b: f64) -> HeavePitch {
    let k = Matrix2::new(k_f + k_r, -k_f * a + k_r * b, -k_f * a + k_r * b, k_f * a * a + k_r * b * b);
    let scale = Matrix2::new(1.0 / m.sqrt(), 0.0, 0.0, 1.0 / i_y.sqrt());
    let eigen = SymmetricEigen::new(scale * k * scale);
    let radius = (i_y / m).sqrt();
    let mut modes: Vec<(f64, f64, f64)> = (0..2)
        .map(|i| {
            let shape = scale * eigen.eigenvectors.column(i);
            let (z, theta) = (shape[0], shape[1]);
            let omega = eigen.eigenvalues[i].max(0.0).sqrt();
            let node = if theta == 0.0 { f64::INFINITY } else { z / theta };
            let participation = z.abs() / (radius * theta.abs()).max(f64::MIN_POSITIVE);
            (omega / (2.0 * PI), node, participation)
        })
        .collect();
    modes.sort_by(|x, y| y.2.total_cmp(&x.2));
    let mode = |(f, node, _): (f64, f64, f64)| BodyMode { frequency: f, node_ahead_of_cg: node };
    HeavePitch { heave: mode(modes[0]), pitch: mode(modes[1]) }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closed form: m I w^4 - (k11 I + k22 m) w^2 + (k11 k22 - k12^2) = 0.
    fn closed_form(m: f64, i: f64, kf: f64, kr: f64, a: f64, b: f64) -> (f64, f64) {
        let (k11, k12, k22) = (kf + kr, -kf * a + kr * b, kf * a * a + kr * b * b);
        let p = k11 * i + k22 * m;
        let disc = (p * p - 4.0 * m * i * (k11 * k22 - k12 * k12)).sqrt();
        let lo = ((p - disc) / (2.0 * m * i)).sqrt() / (2.0 * PI);
        let hi = ((p + disc) / (2.0 * m * i)).sqrt() / (2.0 * PI);
        (lo, hi)
    }

    #[test]
    fn coupled_frequencies_match_the_closed_form() {
        let (m, i, kf, kr, a, b) = (164.85, 44.6, 57_142.9, 82_352.9, 0.8721, 0.6579);
        let hp = heave_pitch(m, i, kf, kr, a, b);
        let (lo, hi) = closed_form(m, i, kf, kr, a, b);
        let mut got = [hp.heave.frequency, hp.pitch.frequency];
        got.sort_by(f64::total_cmp);
        assert!((got[0] - lo).abs() < 1e-9 * lo);
        assert!((got[1] - hi).abs() < 1e-9 * hi);
    }

    /// When k_f a = k_r b the modes uncouple: pure heave at sqrt((k_f+k_r)/m)
    /// and pure pitch about the CG at sqrt((k_f a^2 + k_r b^2)/I).
    #[test]
    fn uncoupled_limit() {
        let (m, i, a, b) = (200.0, 60.0, 0.8, 0.7);
        let kf = 50_000.0;
        let kr = kf * a / b;
        let hp = heave_pitch(m, i, kf, kr, a, b);
        assert!((hp.heave.frequency - ((kf + kr) / m).sqrt() / (2.0 * PI)).abs() < 1e-9);
        assert!((hp.pitch.frequency - ((kf * a * a + kr * b * b) / i).sqrt() / (2.0 * PI)).abs() < 1e-9);
        assert!(hp.pitch.node_ahead_of_cg.abs() < 1e-9);
        assert!(hp.heave.node_ahead_of_cg.abs() > 1e6);
    }
}
