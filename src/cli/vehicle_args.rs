//! Arguments shared by the ride-dynamics subcommands (`simulate`,
//! `response`, `modes`): the model, the road and the speed.

use serde_json::{Value, json};

use super::CliError;
use super::quantity_arg::{self, parse_flag};
use super::road::parse_class;
use crate::dynamics::metrics::RideMetrics;
use crate::dynamics::{ModelKind, RideModel};
use crate::road::{ClassLevel, RoadClass, RoadPsd};
use crate::units::Dimension;

/// Which ride model (CLI form).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum ModelArg {
    Quarter,
    Half,
    #[default]
    Full,
}

impl From<ModelArg> for ModelKind {
    fn from(m: ModelArg) -> Self {
        match m {
            ModelArg::Quarter => ModelKind::Quarter,
            ModelArg::Half => ModelKind::Half,
            ModelArg::Full => ModelKind::Full,
        }
    }
}

/// Axle of the quarter car (CLI form).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum AxleArg {
    #[default]
    Front,
    Rear,
}

/// The road: an ISO class at its geometric mean, or a custom PSD.
#[derive(Debug, Clone, clap::Args)]
pub struct RoadChoice {
    /// ISO 8608 class A (smoothest) to H (roughest), at the class's geometric mean.
    #[arg(long = "road-class", value_parser = parse_class, conflicts_with_all = ["gd0", "gd0_omega"])]
    pub road_class: Option<RoadClass>,
    /// Custom Gd(n0) [m^3] at n0 = 0.1 cycles/m.
    #[arg(long, conflicts_with = "gd0_omega")]
    pub gd0: Option<f64>,
    /// Custom Gd(Omega0) [m^3] at Omega0 = 1 rad/m (the thesis's Table 3.2 form).
    #[arg(long = "gd0-omega")]
    pub gd0_omega: Option<f64>,
    /// Waviness w of the PSD.
    #[arg(long, default_value_t = 2.0)]
    pub w: f64,
}

impl RoadChoice {
    /// The road PSD; class B when nothing is given.
    pub fn psd(&self) -> Result<RoadPsd, CliError> {
        Ok(match (self.road_class, self.gd0, self.gd0_omega) {
            (Some(class), _, _) => RoadPsd::from_class(class, ClassLevel::GeometricMean, self.w)?,
            (None, Some(g), _) => RoadPsd::new(g, self.w)?,
            (None, None, Some(g)) => RoadPsd::from_omega_form(g, self.w)?,
            (None, None, None) => RoadPsd::from_class(RoadClass::B, ClassLevel::GeometricMean, self.w)?,
        })
    }
}

/// Parse a speed flag (`60km/h`, `16.7m/s`; a bare number is refused,
/// suggesting km/h).
pub fn speed(text: &str) -> Result<f64, CliError> {
    let v = parse_flag("speed", text, Dimension::Velocity, quantity_arg::SPEED)?;
    crate::road::check_speed(v)
        .map_err(|_| CliError::bad(format!("--speed {text}: must be above 0 and at most 540 km/h")))?;
    Ok(v)
}

/// Metrics as the JSON contract has them: top-level body values and one
/// object per corner keyed by its name.
pub fn metrics_json(metrics: &RideMetrics) -> serde_json::Map<String, Value> {
    let mut map = serde_json::Map::new();
    map.insert("body_accel_rms".into(), json!(metrics.body_accel_rms));
    map.insert("body_accel_peak".into(), json!(metrics.body_accel_peak));
    map.insert("body_accel_weighted_rms".into(), json!(metrics.body_accel_weighted_rms));
    map.insert("pitch_accel_rms".into(), json!(metrics.pitch_accel_rms));
    map.insert("roll_accel_rms".into(), json!(metrics.roll_accel_rms));
    for c in &metrics.corners {
        map.insert(
            c.name.clone(),
            json!({
                "travel_rms": c.travel_rms,
                "travel_max": c.travel_max,
                "tyre_load_rms": c.tyre_load_rms,
                "tyre_load_rms_ratio": c.tyre_load_rms_ratio,
                "lift_off_fraction": c.lift_off_fraction,
            }),
        );
    }
    map
}

/// The parameters a quarter car used, for the JSON `quarter_car` object.
pub fn quarter_car_json(model: &RideModel) -> Value {
    let k = model.stiffness[(0, 0)];
    let c = model.damping[(0, 0)];
    json!({
        "sprung_mass": model.mass[(0, 0)],
        "unsprung_mass": model.mass[(1, 1)],
        "spring_rate": k,
        "damping": c,
        "tyre_rate": model.corners[0].tyre_rate,
        "tyre_damping": model.corners[0].tyre_damping,
    })
}
