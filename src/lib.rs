//! setupbench: a suspension design and tuning workbench.
//!
//! The library is pure: it takes typed inputs and returns results; only the
//! command line (`cli`, feature `cli`) and the workbench (`tui`, feature
//! `tui`) print or draw. A setup is loaded ([`setup::load_setup`]), resolved
//! once ([`kinematics::resolve`]) and the resolved setup is what every
//! analysis takes.
//!
//! Dependencies point one way (`a <- b`: `b` uses `a`):
//! `units <- tyre, road <- setup <- kinematics <- ride <- statics, damper <-
//! dynamics, handling <- optimise, bridge, sheet <- study <- cli, tui`.
//! See `docs/architecture.md`.

pub mod atomic_write;
pub mod bridge;
#[cfg(feature = "cli")]
pub mod cli;
pub mod csv_header;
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
pub mod statics;
pub mod study;
pub mod text_output;
#[cfg(feature = "tui")]
pub mod tui;
pub mod tyre;
pub mod units;
pub mod work_bounds;
