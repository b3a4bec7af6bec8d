//! The models against independent results: closed forms, limit cases, reference data.
//! One test binary per area keeps linking cheap (docs/architecture.md, Tests).

mod allocations;
mod bridge;
mod dynamics;
mod dynamics_road;
mod handling;
mod modes;
mod optimise_time_domain;
mod optimise_verify;
mod road_psd;
mod study;
mod time_domain_fast;
mod tyre_columns;
mod tyre_previous;
mod tyre_properties;
mod tyre_reference;
