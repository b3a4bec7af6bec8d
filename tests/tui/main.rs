//! The workbench: headless scripts, TestBackend snapshots, the worker, and a real terminal under tmux.
//! One test binary per area keeps linking cheap (docs/architecture.md, Tests).

#[path = "../support/binary.rs"]
mod binary;
#[path = "../support/tools.rs"]
mod tools;

mod cli;
mod export;
mod handling;
mod kinematics;
mod optimise;
mod pad;
mod panic;
mod screens;
mod tabs;
mod tabs_cli;
mod tmux;
mod tuning;
mod update;
