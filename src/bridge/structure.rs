//! The bridge as a structure ready to integrate: the assembled beam
//! ([`super::beam`]), its modes ([`super::modal`]) and Rayleigh damping
//! matched at two of them ([`super::rayleigh`], eqs. 2.84–2.89).

use nalgebra::DMatrix;

use super::BridgeError;
use super::beam::{Beam, BeamMatrices};
use super::modal::beam_modes;
use super::rayleigh::Rayleigh;

/// Damping of the bridge: ratios at two modes.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BridgeDamping {
    /// Damping ratio at the first matched mode [-].
    pub ratio_1: f64,
    /// Damping ratio at the second matched mode [-].
    pub ratio_2: f64,
    /// Numbers (1-based) of the two matched modes [-].
    pub modes: [usize; 2],
}

impl BridgeDamping {
    /// The same ratio `ratio` [-] at modes 1 and 2.
    pub fn uniform(ratio: f64) -> BridgeDamping {
        BridgeDamping { ratio_1: ratio, ratio_2: ratio, modes: [1, 2] }
    }
}

/// The assembled, damped bridge.
#[derive(Debug, Clone, PartialEq)]
pub struct Bridge {
    /// Mass and stiffness on the free DOFs.
    pub matrices: BeamMatrices,
    /// Rayleigh damping matrix on the free DOFs [N s/m, ...].
    pub damping: DMatrix<f64>,
    /// Rayleigh coefficients that give `damping`.
    pub rayleigh: Rayleigh,
    /// FE natural frequencies, lowest first [Hz].
    pub frequencies: Vec<f64>,
}

impl Bridge {
    /// Assemble `beam`, find its modes and build the Rayleigh damping of `damping`.
    pub fn new(beam: Beam, damping: BridgeDamping) -> Result<Bridge, BridgeError> {
        let matrices = beam.assemble();
        let frequencies: Vec<f64> = beam_modes(&matrices)?.iter().map(|m| m.frequency).collect();
        let [a, b] = damping.modes;
        if !(a >= 1 && b > a && b <= frequencies.len()) {
            return Err(BridgeError::InvalidParameter {
                name: "bridge.damping_modes",
                value: b as f64,
                allowed: format!("two increasing mode numbers from 1 to {}", frequencies.len()),
            });
        }
        let rayleigh = if damping.ratio_1 == 0.0 && damping.ratio_2 == 0.0 {
            Rayleigh { alpha: 0.0, beta: 0.0 }
        } else {
            Rayleigh::from_two_modes(frequencies[a - 1], damping.ratio_1, frequencies[b - 1], damping.ratio_2)?
        };
        let damping = rayleigh.matrix(&matrices.mass, &matrices.stiffness);
        Ok(Bridge { matrices, damping, rayleigh, frequencies })
    }

    /// The beam.
    pub fn beam(&self) -> &Beam {
        &self.matrices.beam
    }

    /// Static midspan displacement under a downward point force `weight` [N] at midspan [m] (negative: sag).
    pub fn static_midspan_displacement(&self, weight: f64) -> Result<f64, BridgeError> {
        let beam = self.beam();
        let u = self
            .matrices
            .static_response(&self.matrices.point_load(beam.length / 2.0, -weight))
            .ok_or(BridgeError::Singular { what: "bridge stiffness matrix" })?;
        Ok(beam.point(beam.length / 2.0).map_or(0.0, |p| p.value(u.as_slice())))
    }
}
