//! setupbench: a suspension design and tuning workbench.
//!
//! The library is pure: it takes typed inputs and returns results; only
//! [`cli`] (and the TUI) print. Dependencies point one way:
//! units -> tire -> setup -> kinematics -> ride, road -> damper -> dynamics,
//! handling -> optimize, bridge, sheet -> cli, tui.
//! See `docs/architecture.md`.

pub mod atomic_write;
pub mod bridge;
pub mod cli;
pub mod damper;
pub mod dynamics;
pub mod handling;
pub mod kinematics;
pub mod optimize;
pub mod ride;
pub mod road;
pub mod setup;
pub mod sheet;
pub mod text_output;
pub mod tire;
pub mod tui;
pub mod units;
