//! The tabs of the workbench and their registry.
//!
//! A tab is a view of the [`Model`] with its own view state (cursor,
//! scroll). To add one: write `tabs/NAME.rs` with a type implementing
//! [`Tab`], and add one line to [`registry`]. Long computations go to the
//! worker from [`Tab::setup_changed`] (`model.worker.submit(JobKey { tab:
//! self.title(), revision: model.revision }, job)`) and the view reads
//! `model.worker.result::<T>(self.title())`; the tab bar shows the
//! "computing" mark while a job of the tab is pending.

pub mod bridge;
pub mod cursor;
pub mod dampers;
pub mod handling;
pub mod kinematics;
pub mod optimise;
pub mod pad;
pub mod plot;
pub mod response;
pub mod ride;
pub mod ride_sim;
pub mod road;
pub mod run_params;
pub mod setup;
pub mod tyre;

use ratatui::Frame;
use ratatui::layout::Rect;

use super::action::Action;
use super::app::Model;

/// One tab of the workbench.
pub trait Tab {
    /// Title in the tab bar; also the tab's key for worker jobs and for
    /// selecting it by name.
    fn title(&self) -> &'static str;
    /// Handle an action the app did not handle itself (cursor moves,
    /// editing, nudging).
    fn update(&mut self, model: &mut Model, action: &Action);
    /// Draw the tab into `area`: a pure function of the model and the
    /// tab's view state.
    fn render(&self, model: &Model, frame: &mut Frame, area: Rect);
    /// Called after every change of the setup (and once at start), e.g. to
    /// submit a worker job for the new revision.
    fn setup_changed(&mut self, _model: &mut Model) {}
    /// A click at (`column`, `row`) inside the tab's `area` (the body of
    /// the screen, as passed to [`Tab::render`]); e.g. select the clicked row.
    fn click(&mut self, _model: &mut Model, _area: Rect, _column: u16, _row: u16) {}
    /// Select the setup field `id` (dotted path) if this tab shows it.
    fn select_field(&mut self, _model: &Model, _id: &str) -> bool {
        false
    }
}

/// Every tab, in tab-bar order.
pub fn registry() -> Vec<Box<dyn Tab>> {
    vec![
        Box::new(setup::SetupTab::default()),
        Box::new(ride::RideTab),
        Box::new(dampers::DampersTab::default()),
        Box::new(response::ResponseTab::default()),
        Box::new(ride_sim::RideSimTab::default()),
        Box::new(handling::HandlingTab::default()),
        Box::new(kinematics::KinematicsTab::default()),
        Box::new(optimise::OptimiseTab::default()),
        Box::new(tyre::TyreTab::default()),
        Box::new(road::RoadTab::default()),
        Box::new(bridge::BridgeTab::default()),
        Box::new(pad::PadTab::default()),
    ]
}
