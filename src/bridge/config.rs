//! A vehicle–bridge run described in TOML (`setups/vbi_table_2_3.toml`):
//! `[bridge]`, `[run]`, `[road]` and one table per vehicle under
//! `[vehicles]`. Serde with `deny_unknown_fields`; every dimensional value
//! is a bare SI number or a string with a unit ([`crate::units::Quantity`]),
//! and every error names the file, line, field, value and what is allowed
//! (lines from [`crate::setup::source::SourceMap`]).

use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::BridgeError;
use super::beam::Beam;
use super::coupled::Crossing;
use super::road_path::RoadPath;
use super::structure::{Bridge, BridgeDamping};
use super::vehicles::{OneWheel, TwoWheel, Vehicle, VehicleKind};
use crate::road::RoadClass;
use crate::setup::source::SourceMap;
use crate::units::{
    Damping, FlexuralRigidity, Force, Fraction, Inertia, Length, Mass, MassPerLength, Stiffness, Time, Velocity,
};

/// `[bridge]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BridgeConfig {
    /// Span of the simply supported deck between its supports [m].
    pub length: Length,
    /// Flexural rigidity E I of the deck section [N m^2].
    pub flexural_rigidity: FlexuralRigidity,
    /// Mass per unit length of the deck [kg/m].
    pub mass_per_length: MassPerLength,
    /// Number of Hermite beam elements along the span [-].
    pub elements: usize,
    /// Damping ratio at both matched modes [-].
    pub damping_ratio: f64,
    /// The two modes (1-based) whose damping ratio is `damping_ratio`, for Rayleigh damping (eqs. 2.84-2.89); default `[1, 2]`.
    #[serde(default = "default_modes")]
    pub damping_modes: [usize; 2],
    /// Include the deck's self-weight (with `run.gravity`; default true).
    #[serde(default = "yes")]
    pub self_weight: bool,
}

fn default_modes() -> [usize; 2] {
    [1, 2]
}

fn yes() -> bool {
    true
}

/// `[run]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunConfig {
    /// The vehicle to run: the table of `[vehicles]` with this name.
    pub vehicle: VehicleKind,
    /// Constant vehicle speed [m/s].
    pub speed: Velocity,
    /// Apply gravity: the vehicle's static loads and the deck's self-weight (default true).
    #[serde(default = "yes")]
    pub gravity: bool,
    /// Rigid road from the front contact's start to the deck [m].
    pub approach: Length,
    /// Rigid road after the deck that the last contact runs on before the run ends [m].
    pub exit: Length,
    /// Distance over which the road profile fades in from zero with a raised cosine [m].
    pub lead_in: Length,
    /// Time step [s]; absent picks 1/20 of the period of the highest of the vehicle's modes, the deck's third mode and the road's shortest wave at speed.
    #[serde(default)]
    pub time_step: Option<Time>,
}

/// `[road]`: `class` is a letter A–H or `none`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoadConfig {
    /// ISO 8608 class of the single run: a letter A-H, or `none` for a smooth road.
    pub class: String,
    /// Classes run by `--compare classes` (letters A-H or `none`); may be empty.
    #[serde(default)]
    pub classes: Vec<String>,
    /// Seed of the road synthesis (ChaCha), so a run is repeatable.
    pub seed: u64,
}

/// `[vehicles.force]`: a constant moving force.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForceConfig {
    /// The moving force, downwards [N].
    pub force: Force,
}

/// `[vehicles.sprung_mass]`: one mass on a spring and damper on the deck.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SprungMassConfig {
    /// Moving mass [kg].
    pub mass: Mass,
    /// Suspension stiffness between mass and contact [N/m].
    pub stiffness: Stiffness,
    /// Suspension damping (default 0) [N s/m].
    #[serde(default = "zero_damping")]
    pub damping: Damping,
}

fn zero_damping() -> Damping {
    Damping::new(0.0)
}

/// `[vehicles.one_wheel]`: the thesis's Table 2.3 one-wheel vehicle (body over wheel over tyre).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OneWheelConfig {
    /// Body (sprung) mass [kg].
    pub body_mass: Mass,
    /// Suspension stiffness between body and wheel [N/m].
    pub suspension_stiffness: Stiffness,
    /// Suspension damping between body and wheel [N s/m].
    pub suspension_damping: Damping,
    /// Wheel (unsprung) mass [kg].
    pub wheel_mass: Mass,
    /// Tyre stiffness between wheel and deck [N/m].
    pub tyre_stiffness: Stiffness,
    /// Tyre damping between wheel and deck [N s/m].
    pub tyre_damping: Damping,
}

/// `[vehicles.two_wheel]`: the thesis's Table 2.3 two-wheel vehicle (a half car with body bounce and pitch).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TwoWheelConfig {
    /// Body (sprung) mass [kg].
    pub body_mass: Mass,
    /// Body pitch moment of inertia about its centre of gravity [kg m^2].
    pub pitch_inertia: Inertia,
    /// Front suspension stiffness [N/m].
    pub front_suspension_stiffness: Stiffness,
    /// Rear suspension stiffness [N/m].
    pub rear_suspension_stiffness: Stiffness,
    /// Front suspension damping [N s/m].
    pub front_suspension_damping: Damping,
    /// Rear suspension damping [N s/m].
    pub rear_suspension_damping: Damping,
    /// Mass of each wheel [kg].
    pub wheel_mass: Mass,
    /// Tyre stiffness of each wheel [N/m].
    pub tyre_stiffness: Stiffness,
    /// Tyre damping of each wheel [N s/m].
    pub tyre_damping: Damping,
    /// Distance between the front and rear contacts [m].
    pub wheelbase: Length,
    /// Share of the body's weight on the front wheel [-]; the centre of gravity sits (1 - share) times the wheelbase behind the front axle.
    pub front_weight_fraction: Fraction,
}

/// `[vehicles.setup]`: the half car of a setup file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetupVehicleConfig {
    /// Setup file, relative to the config file.
    pub file: PathBuf,
}

/// `[vehicles]`: each table optional; the one `run.vehicle` names must be present.
#[derive(Debug, Clone, PartialEq, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct VehiclesConfig {
    /// `[vehicles.force]`, if given.
    pub force: Option<ForceConfig>,
    /// `[vehicles.sprung_mass]`, if given.
    pub sprung_mass: Option<SprungMassConfig>,
    /// `[vehicles.one_wheel]`, if given.
    pub one_wheel: Option<OneWheelConfig>,
    /// `[vehicles.two_wheel]`, if given.
    pub two_wheel: Option<TwoWheelConfig>,
    /// `[vehicles.setup]`, if given.
    pub setup: Option<SetupVehicleConfig>,
}

/// A whole run file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VbiConfig {
    /// `[bridge]`: the deck.
    pub bridge: BridgeConfig,
    /// `[run]`: vehicle, speed and road extent.
    pub run: RunConfig,
    /// `[road]`: the road profile.
    pub road: RoadConfig,
    /// `[vehicles]`: the vehicles the run can choose from.
    #[serde(default)]
    pub vehicles: VehiclesConfig,
}

/// A config with where it came from, so later errors can name their line.
#[derive(Debug, Clone)]
pub struct LoadedConfig {
    /// The parsed file.
    pub config: VbiConfig,
    /// File name as given.
    pub file: String,
    /// Folder of the file (setup paths are relative to it).
    pub folder: PathBuf,
    source: SourceMap,
    /// Fields set from outside the file (CLI flags), by dotted path, with the flag's name.
    overridden: Vec<(String, String)>,
}

/// Everything a crossing needs, built from a config.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The assembled, damped deck.
    pub bridge: Bridge,
    /// The vehicle `run.vehicle` names.
    pub vehicle: Vehicle,
    /// The road along the path, faded in over the lead-in.
    pub road: RoadPath,
    /// Speed, extent and time step of the crossing.
    pub crossing: Crossing,
}

fn field_error(file: &str, line: usize, field: &str, value: &str, reason: &str) -> BridgeError {
    BridgeError::ConfigField {
        file: file.to_string(),
        line,
        field: field.to_string(),
        value: value.to_string(),
        reason: reason.to_string(),
    }
}

fn between<'a>(text: &'a str, start: &str, end: &str) -> Option<&'a str> {
    let rest = &text[text.find(start)? + start.len()..];
    Some(&rest[..rest.find(end)?])
}

/// Parse config `text`; `file` names it in errors, `folder` resolves setup paths.
pub fn parse_config(text: &str, file: &str, folder: &Path) -> Result<LoadedConfig, BridgeError> {
    let source = SourceMap::new(text);
    let config: VbiConfig = toml::from_str(text).map_err(|e| {
        let message = e.message().lines().next().unwrap_or("").trim().to_string();
        let span = e.span().unwrap_or(0..0);
        let line = source.line_of(span.start);
        let at = source.path_at(&span).unwrap_or_default();
        if let Some(name) = between(&message, "missing field `", "`") {
            let field = if at.is_empty() { name.to_string() } else { format!("{at}.{name}") };
            return field_error(file, line, &field, "(missing)", "required");
        }
        if let Some(name) = between(&message, "unknown field `", "`") {
            let allowed = message.split_once(", expected ").map_or(String::new(), |(_, r)| r.to_string());
            return field_error(file, line, &at, name, &format!("unknown key; allowed: {allowed}"));
        }
        let value = source.raw_value(&at).unwrap_or("").to_string();
        let reason = message.strip_prefix(&format!("{value}: ")).unwrap_or(&message).to_string();
        field_error(file, line, &at, &value, &reason)
    })?;
    Ok(LoadedConfig { config, file: file.to_string(), folder: folder.to_path_buf(), source, overridden: Vec::new() })
}

/// Read and parse the config file at `path`.
pub fn load_config(path: &Path) -> Result<LoadedConfig, BridgeError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| BridgeError::ConfigRead { file: file.clone(), reason: e.to_string() })?;
    parse_config(&text, &file, path.parent().unwrap_or(Path::new(".")))
}

/// Parse a road class: a letter A–H, or `none` for a smooth road.
pub fn parse_road_class(text: &str) -> Result<Option<RoadClass>, String> {
    let t = text.trim();
    if t.eq_ignore_ascii_case("none") {
        return Ok(None);
    }
    let mut chars = t.chars();
    match (chars.next(), chars.next()) {
        (Some(c), None) => RoadClass::from_letter(c).map(Some),
        _ => None,
    }
    .ok_or_else(|| "an ISO 8608 class letter A (smoothest) to H (roughest), or \"none\"".to_string())
}

impl LoadedConfig {
    /// Record that `field` (dotted path) was set by `flag`, so its errors name the flag, not the file.
    pub fn mark_overridden(&mut self, field: &str, flag: &str) {
        self.overridden.push((field.to_string(), flag.to_string()));
    }

    /// Locate a library error on its field: the file line, or the flag that set it.
    pub fn locate(&self, error: BridgeError) -> BridgeError {
        let BridgeError::InvalidParameter { name, value, allowed } = &error else { return error };
        if let Some((_, flag)) = self.overridden.iter().find(|(f, _)| f == name) {
            return BridgeError::Flag {
                flag: flag.clone(),
                value: crate::units::short_number(*value),
                reason: allowed.clone(),
            };
        }
        match self.source.line_of_path(name) {
            Some(line) => {
                let raw =
                    self.source.raw_value(name).map_or_else(|| crate::units::short_number(*value), str::to_string);
                field_error(&self.file, line, name, &raw, allowed)
            }
            None => error,
        }
    }

    fn missing_vehicle(&self, table: &str) -> BridgeError {
        let line = self.source.line_of_path("run.vehicle").unwrap_or(1);
        let value = self.source.raw_value("run.vehicle").unwrap_or("").to_string();
        field_error(&self.file, line, "run.vehicle", &value, &format!("needs a [vehicles.{table}] table"))
    }

    /// The road class of a single run.
    pub fn road_class(&self) -> Result<Option<RoadClass>, BridgeError> {
        let raw = &self.config.road.class;
        parse_road_class(raw).map_err(|allowed| {
            if let Some((_, flag)) = self.overridden.iter().find(|(f, _)| f == "road.class") {
                return BridgeError::Flag { flag: flag.clone(), value: raw.clone(), reason: allowed };
            }
            field_error(&self.file, self.source.line_of_path("road.class").unwrap_or(1), "road.class", raw, &allowed)
        })
    }

    /// The classes of `road.classes` (for `--compare classes`).
    pub fn road_classes(&self) -> Result<Vec<Option<RoadClass>>, BridgeError> {
        self.config
            .road
            .classes
            .iter()
            .map(|c| {
                parse_road_class(c).map_err(|allowed| {
                    let line = self.source.line_of_path("road.classes").unwrap_or(1);
                    field_error(&self.file, line, "road.classes", c, &allowed)
                })
            })
            .collect()
    }

    /// The vehicle `kind` of this config.
    pub fn vehicle(&self, kind: &VehicleKind) -> Result<Vehicle, BridgeError> {
        let v = &self.config.vehicles;
        let built = match kind {
            VehicleKind::Force => {
                let f = v.force.as_ref().ok_or_else(|| self.missing_vehicle("force"))?;
                Vehicle::force(f.force.si())
            }
            VehicleKind::SprungMass => {
                let s = v.sprung_mass.as_ref().ok_or_else(|| self.missing_vehicle("sprung_mass"))?;
                Vehicle::sprung_mass(s.mass.si(), s.stiffness.si(), s.damping.si())
            }
            VehicleKind::OneWheel => {
                let o = v.one_wheel.as_ref().ok_or_else(|| self.missing_vehicle("one_wheel"))?;
                Vehicle::one_wheel(&OneWheel {
                    body_mass: o.body_mass.si(),
                    suspension_stiffness: o.suspension_stiffness.si(),
                    suspension_damping: o.suspension_damping.si(),
                    wheel_mass: o.wheel_mass.si(),
                    tyre_stiffness: o.tyre_stiffness.si(),
                    tyre_damping: o.tyre_damping.si(),
                })
            }
            VehicleKind::TwoWheel => {
                let t = v.two_wheel.as_ref().ok_or_else(|| self.missing_vehicle("two_wheel"))?;
                Vehicle::two_wheel(&TwoWheel {
                    body_mass: t.body_mass.si(),
                    pitch_inertia: t.pitch_inertia.si(),
                    front_suspension_stiffness: t.front_suspension_stiffness.si(),
                    rear_suspension_stiffness: t.rear_suspension_stiffness.si(),
                    front_suspension_damping: t.front_suspension_damping.si(),
                    rear_suspension_damping: t.rear_suspension_damping.si(),
                    wheel_mass: t.wheel_mass.si(),
                    tyre_stiffness: t.tyre_stiffness.si(),
                    tyre_damping: t.tyre_damping.si(),
                    wheelbase: t.wheelbase.si(),
                    front_weight_fraction: t.front_weight_fraction.si(),
                })
            }
            VehicleKind::Setup => {
                let s = v.setup.as_ref().ok_or_else(|| self.missing_vehicle("setup"))?;
                let path = self.folder.join(&s.file);
                let setup = crate::setup::load_setup(&path).map_err(|e| BridgeError::Setup(e.to_string()))?;
                let resolved = crate::kinematics::resolve(&setup).map_err(crate::dynamics::model::ModelError::from)?;
                Vehicle::from_setup(&resolved)
            }
        };
        built.map_err(|e| self.locate(e))
    }

    /// Build the run of `vehicle` on the road `class`.
    pub fn scenario_with(&self, vehicle: Vehicle, class: Option<RoadClass>) -> Result<Scenario, BridgeError> {
        let c = &self.config;
        let beam = Beam::new(
            c.bridge.length.si(),
            c.bridge.flexural_rigidity.si(),
            c.bridge.mass_per_length.si(),
            c.bridge.elements,
        )
        .map_err(|e| self.locate(e))?;
        let [m1, m2] = c.bridge.damping_modes;
        let damping =
            BridgeDamping { ratio_1: c.bridge.damping_ratio, ratio_2: c.bridge.damping_ratio, modes: [m1, m2] };
        let bridge = Bridge::new(beam, damping).map_err(|e| self.locate(e))?;
        let crossing = Crossing {
            speed: c.run.speed.si(),
            approach: c.run.approach.si(),
            exit: c.run.exit.si(),
            gravity: c.run.gravity,
            self_weight: c.bridge.self_weight,
            time_step: c.run.time_step.map(|t| t.si()),
        };
        let length = crossing.approach + beam.length + crossing.exit + vehicle.length() + 1.0;
        let road = match class {
            Some(class) => RoadPath::iso(class, c.road.seed, length, c.run.lead_in.si()).map_err(|e| self.locate(e))?,
            None => RoadPath::smooth(),
        };
        Ok(Scenario { bridge, vehicle, road, crossing })
    }

    /// Build the config's run: `run.vehicle` on `road.class`.
    pub fn scenario(&self) -> Result<Scenario, BridgeError> {
        let vehicle = self.vehicle(&self.config.run.vehicle)?;
        self.scenario_with(vehicle, self.road_class()?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SHIPPED: &str = include_str!("../../setups/vbi_table_2_3.toml");

    fn shipped() -> LoadedConfig {
        parse_config(SHIPPED, "vbi.toml", Path::new("setups")).unwrap()
    }

    /// The shipped config is Table 2.3 exactly (c_w in N s/m).
    #[test]
    fn shipped_config_is_table_2_3() {
        let c = shipped();
        let b = &c.config.bridge;
        assert_eq!((b.length.si(), b.flexural_rigidity.si(), b.mass_per_length.si()), (30.0, 2.5e12, 5000.0));
        let o = c.config.vehicles.one_wheel.as_ref().unwrap();
        assert_eq!((o.body_mass.si(), o.suspension_stiffness.si(), o.suspension_damping.si()), (17735.0, 6e6, 7e4));
        assert_eq!((o.wheel_mass.si(), o.tyre_stiffness.si(), o.tyre_damping.si()), (3000.0, 8e6, 8e3));
        let t = c.config.vehicles.two_wheel.as_ref().unwrap();
        assert_eq!((t.body_mass.si(), t.pitch_inertia.si()), (17735.0, 1.47e5));
        assert_eq!((t.front_suspension_stiffness.si(), t.rear_suspension_stiffness.si()), (2.47e6, 4.23e6));
        assert_eq!((t.front_suspension_damping.si(), t.rear_suspension_damping.si()), (3e4, 4e4));
        assert_eq!((t.wheel_mass.si(), t.tyre_stiffness.si(), t.tyre_damping.si()), (1500.0, 4e6, 4e3));
        assert_eq!((t.wheelbase.si(), t.front_weight_fraction.si()), (3.3, 0.4));
        assert!((c.config.run.speed.si() - 100.0 / 3.6).abs() < 1e-12);
        assert_eq!(c.road_classes().unwrap(), vec![Some(RoadClass::A), Some(RoadClass::B), Some(RoadClass::C)]);
        assert!(c.scenario().is_ok());
    }

    #[test]
    fn errors_name_file_line_field_and_value() {
        let line = SHIPPED.lines().position(|l| l.starts_with("length =")).unwrap() + 1;
        let text = SHIPPED.replacen("length = \"30 m\"", "length = \"30 kg\"", 1);
        let e = parse_config(&text, "x.toml", Path::new(".")).unwrap_err().to_string();
        assert!(
            e.starts_with(&format!("x.toml:{line}: bridge.length = \"30 kg\": ")) && e.contains("mass unit"),
            "{e}"
        );
        let text = SHIPPED.replacen("elements = 40", "elements = 40\nelemnts = 3", 1);
        let e = parse_config(&text, "x.toml", Path::new(".")).unwrap_err().to_string();
        assert!(e.contains("x.toml:") && e.contains("elemnts") && e.contains("unknown key"), "{e}");
        let text = SHIPPED.replacen("length = \"30 m\"", "length = \"-30 m\"", 1);
        let e = parse_config(&text, "x.toml", Path::new(".")).unwrap().scenario().unwrap_err().to_string();
        assert!(e.starts_with(&format!("x.toml:{line}: bridge.length = \"-30 m\": allowed 1 m to 10000 m")), "{e}");
        let text = SHIPPED.replacen("class = \"A\"", "class = \"Q\"", 1);
        let e = parse_config(&text, "x.toml", Path::new(".")).unwrap().scenario().unwrap_err().to_string();
        assert!(e.contains("road.class = Q") && e.contains("A (smoothest)"), "{e}");
    }
}
