//! Command-line contract: the real binary (assert_cmd) and the library functions behind each subcommand.
//! One test binary per area keeps linking cheap (docs/architecture.md, Tests).

#[path = "../support/binary.rs"]
mod binary;
#[path = "../support/tools.rs"]
mod tools;

mod adjust;
mod check;
mod damper;
mod dynamics;
mod files;
mod finite_outputs;
mod fuzz;
mod handling;
mod kinematics;
mod optimise;
mod ride;
mod road;
mod sheet;
mod sheet_plots;
mod sheet_render;
mod streaming;
mod study;
mod tyre;
mod units;
mod vbi;
mod work_bounds;
