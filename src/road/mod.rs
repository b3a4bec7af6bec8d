//! Roads: ISO 8608 random profiles, two wheel paths, and analysis of
//! measured or generated roads.
//!
//! - [`iso8608`]: the displacement PSD `Gd(n) = Gd(n0) (n/n0)^-w`, its n and
//!   Omega forms, classes A–H and the 0.011–2.83 cycles/m band.
//! - [`synthesis`]: seeded profiles by the thesis's sum of cosines (eq.
//!   2.111 as corrected in `docs/thesis-corrections.md`) or by inverse FFT.
//! - [`two_track`]: isotropic-surface coherence of left and right paths
//!   (Kamash & Robson).
//! - [`welch`], [`analysis`]: Welch PSD and coherence, fitted Gd(n0) and w,
//!   class, RMS, octave-band levels.
//! - [`csv_import`]: measured profiles from CSV.
//! - [`temporal`]: the road as a time signal at a given speed.
//!
//! All quantities are SI: distances in m, spatial frequency in cycles/m,
//! PSD in m^3 (m^2 per cycle/m), temporal PSD in m^2/Hz.

pub(crate) mod analysis;
pub(crate) mod csv_import;
mod error;
pub(crate) mod iso8608;
pub(crate) mod profile;
mod special;
pub(crate) mod synthesis;
pub(crate) mod temporal;
pub(crate) mod two_track;
pub(crate) mod welch;

pub use analysis::{
    AnalysisOptions, OctaveBand, PsdFit, RoadAnalysis, TrackAnalysis, analyze, fit_power_law, octave_band_levels,
    target_line,
};
pub use csv_import::{parse_profile_csv, read_profile_csv};
pub use error::RoadError;
pub use iso8608::{ClassBand, ClassLevel, FrequencyBand, N0, RoadClass, RoadPsd, class_bands};
pub use profile::{Profile, TrackHeights};
pub use synthesis::{Grid, Method, RoadSpec, Tracks, generate};
pub use temporal::{MAX_SPEED, TimeSeries, check_speed, temporal_band};
pub use two_track::IsotropicCoherence;
pub use welch::{Coherence, CrossSpectrum, Spectrum, welch_cross, welch_psd};
