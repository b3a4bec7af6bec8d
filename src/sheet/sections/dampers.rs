//! Dampers: each damper's curve summary (slopes, linear coefficient,
//! critical damping at the damper), the adjuster clicks the setup states,
//! and the effective damping ratios per mode (`damper::readout`).

use std::collections::BTreeSet;

use crate::setup::Setup;
use crate::sheet::analyses::{Analyses, DAMPER_VMAX};
use crate::sheet::model::{Cell, Row, RowUnit, Section};
use crate::units::Dimension;

/// The LS/HS bump/rebound adjusters every sheet lists (a dash when the
/// setup gives no click for them); other adjuster names follow.
const ADJUSTERS: [&str; 4] = ["ls_bump", "hs_bump", "ls_rebound", "hs_rebound"];

/// The `dampers` (one column per damper) and `damping_ratios` (one per mode) sections.
pub fn dampers(setup: &Setup, a: &Analyses) -> Vec<Section> {
    let names: Vec<&str> = a.sites.iter().map(|s| s.name.as_str()).collect();
    let mut s = Section::new("dampers", "Dampers (at the damper)", &names);
    let slopes: Vec<_> = a.curves.iter().map(|c| c.slopes(DAMPER_VMAX)).collect();
    let dim = RowUnit::Dimension;
    let per = |key: &str, label: &str, unit: RowUnit, f: &dyn Fn(usize) -> Cell| {
        Row::new(key, label, unit, (0..a.sites.len()).map(f).collect())
    };
    s.push(per("motion_ratio", "motion ratio", dim(Dimension::Ratio), &|i| Cell::number(a.sites[i].motion_ratio)));
    s.push(per("linear_coefficient", "linear coefficient", dim(Dimension::Damping), &|i| {
        Cell::number(a.curves[i].linear_coefficient())
    }));
    s.push(per("slope_ls_bump", "slope LS bump", dim(Dimension::Damping), &|i| Cell::number(slopes[i].ls_bump)));
    s.push(per("slope_hs_bump", "slope HS bump", dim(Dimension::Damping), &|i| Cell::number(slopes[i].hs_bump)));
    s.push(per("slope_ls_rebound", "slope LS rebound", dim(Dimension::Damping), &|i| {
        Cell::number(slopes[i].ls_rebound)
    }));
    s.push(per("slope_hs_rebound", "slope HS rebound", dim(Dimension::Damping), &|i| {
        Cell::number(slopes[i].hs_rebound)
    }));
    s.push(per("force_at_vmax_bump", "force at +0.3 m/s", dim(Dimension::Force), &|i| {
        Cell::number(a.curves[i].force(DAMPER_VMAX))
    }));
    s.push(per("force_at_vmax_rebound", "force at -0.3 m/s", dim(Dimension::Force), &|i| {
        Cell::number(a.curves[i].force(-DAMPER_VMAX))
    }));
    s.push(per("critical_damping", "critical damping", dim(Dimension::Damping), &|i| {
        Cell::number(a.sites[i].critical_damping)
    }));
    let clicks: Vec<_> = a.sites.iter().map(|site| site.spec(setup).and_then(|sp| sp.clicks.clone())).collect();
    let mut adjusters: Vec<String> = ADJUSTERS.iter().map(|s| s.to_string()).collect();
    let others: BTreeSet<String> = clicks.iter().flatten().flat_map(|c| c.keys().cloned()).collect();
    adjusters.extend(others.into_iter().filter(|k| !ADJUSTERS.contains(&k.as_str())));
    for adjuster in adjusters {
        let cells = clicks
            .iter()
            .map(|c| Cell::optional(c.as_ref().and_then(|c| c.get(&adjuster)).map(|v| *v as f64)))
            .collect();
        let label = format!("clicks {}", adjuster.replace("ls_", "LS ").replace("hs_", "HS ").replace('_', " "));
        s.push(Row::new(format!("clicks_{adjuster}"), label, RowUnit::Fixed("click"), cells));
    }
    s.note = Some(format!(
        "slopes of the setup's curve (linear coefficient when it gives none); table curves read at {DAMPER_VMAX} m/s"
    ));

    let modes: Vec<&str> = a.readouts.iter().map(|r| r.mode.as_str()).collect();
    let mut z = Section::new("damping_ratios", "Effective damping ratios (1 DOF per mode, as ride)", &modes);
    let ratio = |key: &str, label: &str, f: &dyn Fn(&crate::damper::ModeRatios) -> f64| {
        Row::new(key, label, dim(Dimension::Ratio), a.readouts.iter().map(|r| Cell::number(f(r))).collect())
    };
    z.push(ratio("ls_bump", "LS bump", &|r| r.ls_bump));
    z.push(ratio("hs_bump", "HS bump", &|r| r.hs_bump));
    z.push(ratio("ls_rebound", "LS rebound", &|r| r.ls_rebound));
    z.push(ratio("hs_rebound", "HS rebound", &|r| r.hs_rebound));
    z.note = Some("slope over critical damping of the mode; pitch: bump = nose down".into());
    vec![s, z]
}
