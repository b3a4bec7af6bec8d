//! setupbench: a suspension design and tuning workbench.
//!
//! The library is pure: it takes typed inputs and returns results; only
//! [`cli`] (and the TUI) print. Dependencies point one way:
//! units -> tyre -> setup -> kinematics -> ride, road -> damper -> dynamics,
//! handling -> optimise, bridge, sheet -> cli, tui.
//! See `docs/architecture.md`.

pub mod atomic_write;
pub mod bridge;
#[cfg(feature = "cli")]
pub mod cli;
pub mod damper;
pub mod dynamics;
pub mod handling;
pub mod kinematics;
pub mod number_text;
pub mod optimise;
pub mod ride;
pub mod road;
pub mod setup;
pub mod sheet;
pub mod text_output;
#[cfg(feature = "tui")]
pub mod tui;
pub mod tyre;
pub mod units;
