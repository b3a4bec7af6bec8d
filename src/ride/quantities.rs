//! The ride report as a flat list of named quantities with their
//! dimension and target band, so the CLI table, CSV, the TUI's Ride tab and
//! the setup sheet all show the same rows from one place.

use super::report::RideReport;
use crate::setup::Targets;
use crate::units::{DEG_PER_RAD, Dimension, STANDARD_GRAVITY};

/// Where a value stands against the setup's target band.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BandStatus {
    /// No target band for this quantity.
    NoTarget,
    /// Inside the band.
    Inside,
    /// Outside the band.
    Outside,
}

/// A per-axle quantity: front and rear values in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxleQuantity {
    /// snake_case key, as in the JSON output.
    pub key: &'static str,
    /// Human label without unit.
    pub label: &'static str,
    /// Dimension of the value (sets the display unit).
    pub dimension: Dimension,
    /// Front value [SI].
    pub front: f64,
    /// Rear value [SI].
    pub rear: f64,
    /// Target status of the front and rear values.
    pub status: [BandStatus; 2],
}

/// A whole-car quantity in SI (or in the unit its key names).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CarQuantity {
    /// snake_case key, as in the JSON output.
    pub key: &'static str,
    /// Human label without unit.
    pub label: &'static str,
    /// Dimension of the value (sets the display unit).
    pub dimension: Dimension,
    /// Value [SI, or the unit in the key's suffix].
    pub value: f64,
    /// Target status of the value.
    pub status: BandStatus,
}

fn status(value: f64, band: Option<(f64, f64)>) -> BandStatus {
    match band {
        None => BandStatus::NoTarget,
        Some((lo, hi)) if value >= lo && value <= hi => BandStatus::Inside,
        Some(_) => BandStatus::Outside,
    }
}

/// Per-axle rows of the report, in display order.
pub fn axle_quantities(r: &RideReport, targets: &Targets) -> Vec<AxleQuantity> {
    use Dimension::*;
    let freq_band = [
        targets.ride_frequency_front.map(|b| (b.min.si(), b.max.si())),
        targets.ride_frequency_rear.map(|b| (b.min.si(), b.max.si())),
    ];
    let zeta_band = targets.damping_ratio.map(|b| (b.min.si(), b.max.si()));
    let row = |key, label, dimension, get: fn(&super::AxleRide) -> f64, bands: [Option<(f64, f64)>; 2]| {
        let (front, rear) = (get(&r.front), get(&r.rear));
        AxleQuantity { key, label, dimension, front, rear, status: [status(front, bands[0]), status(rear, bands[1])] }
    };
    let none = [None, None];
    let mut rows = vec![
        row("sprung_mass", "axle sprung mass", Mass, |a| a.sprung_mass, none),
        row("unsprung_mass", "unsprung mass", Mass, |a| a.unsprung_mass, none),
        row("motion_ratio_heave", "motion ratio heave", Ratio, |a| a.motion_ratio_heave, none),
        row("motion_ratio_roll", "motion ratio roll", Ratio, |a| a.motion_ratio_roll, none),
        row("wheel_rate_heave", "wheel rate heave", Stiffness, |a| a.wheel_rate_heave, none),
        row("wheel_rate_roll", "wheel rate roll", Stiffness, |a| a.wheel_rate_roll, none),
        row("wheel_rate_bump", "wheel rate one-wheel bump", Stiffness, |a| a.wheel_rate_bump, none),
        row("tyre_rate", "tyre rate", Stiffness, |a| a.tyre_rate, none),
        row("ride_rate", "ride rate", Stiffness, |a| a.ride_rate, none),
        row("sprung_frequency", "sprung frequency", Frequency, |a| a.sprung_frequency, freq_band),
        row("unsprung_frequency", "unsprung frequency", Frequency, |a| a.unsprung_frequency, none),
        row("critical_damping", "critical damping at wheel", Damping, |a| a.critical_damping, none),
        row(
            "critical_damping_at_damper",
            "critical damping at damper",
            Damping,
            |a| a.critical_damping_at_damper,
            none,
        ),
        row(
            "quarter_car_damping_ratio",
            "quarter-car damping ratio heave",
            Ratio,
            |a| a.damping_ratio,
            [zeta_band, zeta_band],
        ),
        row("quarter_car_damping_ratio_roll", "quarter-car damping ratio roll", Ratio, |a| a.damping_ratio_roll, none),
        row("roll_stiffness", "roll stiffness", AngularStiffness, |a| a.roll_stiffness, none),
        row("corner_load", "static corner load", Force, |a| a.corner_load, none),
        row("spring_sag", "static spring sag at wheel", Length, |a| a.spring_sag, none),
        row("tyre_deflection", "static tyre deflection", Length, |a| a.tyre_deflection, none),
    ];
    let lt = &r.load_transfer;
    let transfer = |key, label, get: fn(&super::AxleTransfer) -> f64| AxleQuantity {
        key,
        label,
        dimension: Force,
        front: get(&lt.front),
        rear: get(&lt.rear),
        status: [BandStatus::NoTarget; 2],
    };
    rows.push(transfer("transfer_unsprung", "lateral transfer unsprung at 1 g", |t| t.unsprung));
    rows.push(transfer("transfer_geometric", "lateral transfer geometric at 1 g", |t| t.geometric));
    rows.push(transfer("transfer_elastic", "lateral transfer elastic at 1 g", |t| t.elastic));
    rows.push(transfer("transfer_total", "lateral transfer total at 1 g", |t| t.total));
    rows
}

/// Whole-car rows of the report, in display order.
pub fn car_quantities(r: &RideReport, targets: &Targets) -> Vec<CarQuantity> {
    use Dimension::*;
    let per_g = STANDARD_GRAVITY * DEG_PER_RAD;
    let ratio_band = targets.frequency_ratio.map(|b| (b.min.si(), b.max.si()));
    let rg_band = targets.roll_gradient.map(|b| (b.min.si() * per_g, b.max.si() * per_g));
    let lltd_band = targets.lltd_front.map(|b| (b.min.si(), b.max.si()));
    let row = |key, label, dimension, value: f64, band: Option<(f64, f64)>| CarQuantity {
        key,
        label,
        dimension,
        value,
        status: status(value, band),
    };
    let lt = &r.load_transfer;
    vec![
        row("sprung_mass", "total sprung mass", Mass, r.sprung_mass, None),
        row("heave_frequency", "body heave frequency", Frequency, r.heave_frequency, None),
        row("pitch_frequency", "body pitch frequency", Frequency, r.pitch_frequency, None),
        row("frequency_ratio", "front/rear frequency ratio", Ratio, r.frequency_ratio, ratio_band),
        row("roll_frequency", "body roll frequency", Frequency, r.roll_frequency, None),
        row("roll_axis_damping_ratio", "body roll damping ratio (1 DOF)", Ratio, r.roll_damping_ratio, None),
        row("roll_stiffness", "total roll stiffness", AngularStiffness, lt.roll_stiffness, None),
        row("roll_arm", "roll arm (CG above roll axis)", Length, lt.roll_arm, None),
        row("roll_gradient_deg_per_g", "roll gradient [deg/g]", Ratio, r.roll_gradient_deg_per_g, rg_band),
        row("lltd_front", "LLTD front", Fraction, r.lltd_front, lltd_band),
        row("pitch_gradient_deg_per_g", "pitch gradient braking [deg/g]", Ratio, r.pitch_gradient_deg_per_g, None),
        row("longitudinal_transfer", "longitudinal transfer at 1 g", Force, lt.longitudinal_transfer, None),
    ]
}

/// Header label with the display unit: `"wheel rate heave [N/mm]"`.
pub fn label_with_unit(label: &str, dimension: Dimension) -> String {
    let unit = dimension.display_unit();
    if unit.is_empty() || label.contains('[') { label.to_string() } else { format!("{label} [{unit}]") }
}

/// A value in display units with a target mark: `!` outside the band.
pub fn display_value(si: f64, dimension: Dimension, status: BandStatus) -> String {
    let v = dimension.to_display(si);
    let text = if !v.is_finite() {
        "-".to_string()
    } else if v.abs() >= 1000.0 {
        format!("{v:.0}")
    } else if v.abs() >= 10.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.3}")
    };
    if status == BandStatus::Outside { format!("{text} !") } else { text }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::{EMBEDDED_DEFAULT, parse_setup};

    /// One label, one quantity: no key or label appears twice in a table, and every
    /// damping ratio says which definition it is (quarter car or 1 DOF), so
    /// none reads like the modal ratio of `modes`.
    #[test]
    fn keys_and_labels_are_unique_and_damping_ratios_say_which() {
        let setup = parse_setup(EMBEDDED_DEFAULT, "t").unwrap();
        let r = crate::ride::ride_report(&crate::kinematics::resolve(&setup).unwrap()).unwrap();
        let axle = axle_quantities(&r, &setup.targets);
        let car = car_quantities(&r, &setup.targets);
        // Keys and labels are scoped by table (the CSV `section`): unique in each.
        let unique = |mut v: Vec<&str>| {
            let n = v.len();
            v.sort_unstable();
            v.dedup();
            v.len() == n
        };
        assert!(unique(axle.iter().map(|q| q.key).collect()) && unique(axle.iter().map(|q| q.label).collect()));
        assert!(unique(car.iter().map(|q| q.key).collect()) && unique(car.iter().map(|q| q.label).collect()));
        let labels: Vec<&str> = axle.iter().map(|q| q.label).chain(car.iter().map(|q| q.label)).collect();
        for label in labels.iter().filter(|l| l.contains("damping ratio")) {
            assert!(label.contains("quarter-car") || label.contains("1 DOF"), "{label}");
        }
    }
}
