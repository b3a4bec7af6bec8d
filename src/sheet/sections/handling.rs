//! Handling: the key figures of the yaw moment diagram (`handling::ymd`).
//! Stability and control derivatives are N m/rad in CSV/JSON and N m/deg
//! on paper, as in the `ymd` table and the TUI.

use crate::sheet::analyses::{Handling, YMD_SPEED};
use crate::sheet::model::{Cell, Row, RowUnit, Section};
use crate::units::Dimension;

/// The `handling` section (one column); dashes and a note without a diagram.
pub fn handling(h: &Handling) -> Section {
    let mut s = Section::new("handling", "Handling (yaw moment diagram)", &["value"]);
    let summary = match h {
        Handling::Diagram(ymd) => Some(&ymd.summary),
        Handling::NotAvailable(_) => None,
    };
    let one = |key: &str, label: &str, unit: RowUnit, f: &dyn Fn(&crate::handling::YmdSummary) -> Option<f64>| {
        Row::new(key, label, unit, vec![Cell::optional(summary.and_then(f))])
    };
    let dim = RowUnit::Dimension;
    s.push(one("max_ay", "max lateral acceleration", dim(Dimension::Acceleration), &|s| s.max_ay));
    s.push(one("balance_at_max_ay", "yaw moment at max a_y (< 0 understeer)", RowUnit::Fixed("N m"), &|s| {
        s.balance_at_max_ay
    }));
    s.push(one("trim_ay", "trim lateral acceleration", dim(Dimension::Acceleration), &|s| s.trim_ay));
    s.push(one("stability_origin", "stability dN/dbeta at origin", dim(Dimension::AngularStiffness), &|s| {
        s.stability.origin
    }));
    s.push(one("control_origin", "control dN/ddelta at origin", dim(Dimension::AngularStiffness), &|s| {
        s.control.origin
    }));
    s.push(one("stability_trim", "stability dN/dbeta at trim", dim(Dimension::AngularStiffness), &|s| {
        s.stability.trim
    }));
    s.push(one("control_trim", "control dN/ddelta at trim", dim(Dimension::AngularStiffness), &|s| s.control.trim));
    s.push(one("converged_fraction", "converged points", dim(Dimension::Fraction), &|s| Some(s.converged_fraction)));
    s.note = Some(match h {
        Handling::Diagram(_) => {
            format!("constant speed {YMD_SPEED} m/s, beta -8..8 deg, delta -12..12 deg, the axles' .tir tyres")
        }
        Handling::NotAvailable(why) => why.clone(),
    });
    s
}
