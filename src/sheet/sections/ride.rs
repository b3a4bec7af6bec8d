//! Static ride: the rows of `ride::quantities`, unchanged (per axle and
//! whole car), so the sheet prints exactly what `setupbench ride` prints.

use crate::ride::RideReport;
use crate::ride::quantities::{axle_quantities, car_quantities};
use crate::setup::Setup;
use crate::sheet::model::{Cell, Row, RowUnit, Section};

/// The `ride_axle` (front, rear) and `ride_car` sections.
pub fn ride(setup: &Setup, report: &RideReport) -> Vec<Section> {
    let mut axle = Section::new("ride_axle", "Ride, per wheel / per axle", &["front", "rear"]);
    for q in axle_quantities(report, &setup.targets) {
        let cells =
            vec![Cell::Number { si: q.front, status: q.status[0] }, Cell::Number { si: q.rear, status: q.status[1] }];
        axle.push(Row::new(q.key, q.label, RowUnit::Dimension(q.dimension), cells));
    }
    axle.note = Some("! = outside the setup's target band".into());
    let mut car = Section::new("ride_car", "Ride, whole car", &["value"]);
    for q in car_quantities(report, &setup.targets) {
        // Keys ending in _deg_per_g already hold deg/g (ride::quantities).
        let unit =
            if q.key.ends_with("_deg_per_g") { RowUnit::Fixed("deg/g") } else { RowUnit::Dimension(q.dimension) };
        let label = q.label.split(" [").next().unwrap_or(q.label);
        car.push(Row::new(q.key, label, unit, vec![Cell::Number { si: q.value, status: q.status }]));
    }
    vec![axle, car]
}
