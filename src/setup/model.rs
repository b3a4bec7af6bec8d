//! The serde model of a setup file (`setups/*.toml`).
//!
//! Every quantity is a [`Quantity`](crate::units::Quantity): SI inside, read
//! from a bare SI number or a string with a unit, written back in engineering
//! units. Unknown keys are refused (`deny_unknown_fields`). Physical checks
//! that serde cannot express live in [`super::validate`].
//!
//! Conventions: ISO 8855 vehicle axes (x forward, y left, z up). Masses per
//! axle are axle totals (both wheels); rates, dampers and tyres are per
//! element or per wheel as documented on each field.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use std::collections::BTreeMap;

pub use super::adjusters::{Adjusters, BarAdjuster, CamberShim, LengthAdjuster, Pad, ShimPoint};
pub use super::catalogue::{ClickMapSpec, SpringCatalogue};
pub use super::handling::{Aero, Alignment, AntiGeometry, Steering};
pub use super::hardpoints::{Hardpoints, Point};
pub use super::scenario::RoadEntry;
pub use super::sheet_info::{AxleSheet, PerSide, SheetInfo};
use crate::units::{Damping, Dim, Force, Fraction, Inertia, Length, Mass, Quantity, Ratio, Stiffness, Velocity, dim};

/// A whole setup: the car as data.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Setup {
    /// `[car]`: the car's name and description.
    pub car: CarInfo,
    /// `[mass]`: the car's mass and inertia without driver.
    pub mass: MassProperties,
    /// Driver (or ballast) carried by the sprung mass; absent means none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub driver: Option<Driver>,
    /// `[fuel]`: the fuel load carried by the sprung mass, as the driver
    /// (a [`CarriedMass`]); absent means none (a dry car).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fuel: Option<CarriedMass>,
    /// `[geometry]`: wheelbase and CG position.
    pub geometry: Geometry,
    /// `[front]`: the front axle.
    pub front: Axle,
    /// `[rear]`: the rear axle.
    pub rear: Axle,
    /// Design bands the derived values are checked and coloured against.
    #[serde(default)]
    pub targets: Targets,
    /// Steering ratio and Ackermann (handling); absent means ratio 1, parallel steer.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steering: Option<Steering>,
    /// Aerodynamic downforce (handling); absent means none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aero: Option<Aero>,
    /// Side-view anti-dive/anti-squat geometry (handling); absent means none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub anti_geometry: Option<AntiGeometry>,
    /// Setup-sheet header and whole-car settings (event, driver, brake
    /// bias...); printed on the sheet, used by no computation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sheet: Option<SheetInfo>,
    /// The car's own road at its speed (one entry in the scenario-file
    /// vocabulary, [`RoadEntry`]): the optimiser's default road and the road
    /// others evaluate the car on (`dynamics::scenario_file::own_scenario`);
    /// absent means ISO 8608 class C at 60 km/h.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scenario: Option<RoadEntry>,
}

/// Which car this is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CarInfo {
    /// The car's name, as sheets and the TUI title show it.
    pub name: String,
    /// Free text about the car or the setup.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
}

/// Mass properties of the car without driver.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassProperties {
    /// Total mass of the car without driver [kg].
    pub total: Mass,
    /// Share of the total weight on the front axle [fraction].
    pub front_distribution: Fraction,
    /// Unsprung mass, in one of two forms (see [`UnsprungMass`]).
    pub unsprung: UnsprungMass,
    /// Height of the total centre of gravity above ground [m].
    pub cg_height: Length,
    /// Pitch moment of inertia of the sprung mass about its CG [kg m^2].
    pub pitch_inertia: Inertia,
    /// Roll moment of inertia of the sprung mass about its CG [kg m^2].
    pub roll_inertia: Inertia,
    /// Yaw moment of inertia of the whole car about its CG [kg m^2].
    pub yaw_inertia: Inertia,
}

/// Unsprung mass: either per axle (`front`, `rear`), or as a total with the
/// sprung mass distribution (`total`, `sprung_front_distribution`), from
/// which the axle split follows: `m_uf = m front_distribution - m_s
/// sprung_front_distribution`. Exactly one form must be given.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UnsprungMass {
    /// Unsprung mass of the front axle, both wheels [kg].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub front: Option<Mass>,
    /// Unsprung mass of the rear axle, both wheels [kg].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rear: Option<Mass>,
    /// Total unsprung mass, all four wheels [kg].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub total: Option<Mass>,
    /// Share of the sprung weight on the front axle [fraction].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sprung_front_distribution: Option<Fraction>,
}

impl UnsprungMass {
    /// Front and rear axle unsprung masses [kg] for a car of `total` mass
    /// [kg] with `front_distribution` of its weight on the front axle, or why
    /// they cannot be had.
    pub fn per_axle(&self, total: f64, front_distribution: f64) -> Result<(f64, f64), &'static str> {
        match (self.front, self.rear, self.total, self.sprung_front_distribution) {
            (Some(f), Some(r), None, None) => Ok((f.si(), r.si())),
            (None, None, Some(u), Some(sd)) => {
                let sprung = total - u.si();
                let front = total * front_distribution - sprung * sd.si();
                Ok((front, u.si() - front))
            }
            _ => Err("give either `front` and `rear`, or `total` and `sprung_front_distribution`"),
        }
    }
}

/// A mass the sprung body carries on the car's centreline: the driver (or
/// ballast, `[driver]`) or the fuel load (`[fuel]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CarriedMass {
    /// Mass [kg].
    pub mass: Mass,
    /// Distance of its CG behind the front axle [m].
    pub x_from_front_axle: Length,
    /// Height of its CG above ground [m].
    pub cg_height: Length,
}

/// A driver or ballast carried by the sprung mass (`[driver]`).
pub type Driver = CarriedMass;

impl Setup {
    /// The masses the sprung body carries, with their setup keys: the
    /// driver, then the fuel, each where given. `ride::mass_breakdown` adds
    /// every one to the sprung mass the same way.
    pub fn carried_masses(&self) -> Vec<(&'static str, &CarriedMass)> {
        [("driver", self.driver.as_ref()), ("fuel", self.fuel.as_ref())]
            .into_iter()
            .filter_map(|(key, m)| m.map(|m| (key, m)))
            .collect()
    }
}

/// Whole-car geometry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    /// Distance between front and rear axles [m].
    pub wheelbase: Length,
}

/// One axle: track, roll centre, tyres, springs and dampers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axle {
    /// Distance between the tyre contact patch centres [m].
    pub track: Length,
    /// Roll centre height above ground [m] (static).
    pub roll_centre_height: Length,
    /// Height of the unsprung mass CG above ground, about the wheel centre [m].
    pub unsprung_cg_height: Length,
    /// Vertical stiffness of one tyre [N/m]. When the file leaves it out,
    /// the loader fills it from `tyre_file`'s `VERTICAL_STIFFNESS` (the rate
    /// at the file's nominal load and pressure) and `tyre_rate_source` says so.
    #[serde(default = "unresolved_tyre_rate")]
    pub tyre_rate: Stiffness,
    /// Where `tyre_rate` came from (not a file key).
    #[serde(skip)]
    pub tyre_rate_source: TyreRateSource,
    /// Tyre damping as a ratio of `2 sqrt(k_t m_u)` for one corner's
    /// unsprung mass; give this or `tyre_damping`, or neither for none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tyre_damping_ratio: Option<Ratio>,
    /// Tyre damping coefficient of one tyre [N s/m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tyre_damping: Option<Damping>,
    /// Springs and dampers in one of the two layouts.
    pub suspension: Suspension,
    /// The spring rates the team can fit to this axle's springs (a list, or
    /// multiples of a step); the optimiser rounds springs to it. Absent:
    /// multiples of 25 lbf/in (race springs).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spring_catalogue: Option<SpringCatalogue>,
    /// Bump stop, if fitted.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bump_stop: Option<BumpStop>,
    /// Suspension travel available in bump from static ride height, at the
    /// wheel [m]: what the optimiser's n-sigma travel must fit (the bump-stop
    /// gap when absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub available_travel: Option<Length>,
    /// Tyre property file (`.tir`) of the axle's tyres, relative to the
    /// setup file's folder: the handling tyre, and the ride's tyre rate when
    /// `tyre_rate` is not given (a given `tyre_rate` wins).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tyre_file: Option<String>,
    /// Why a typed `tyre_rate` differs from `tyre_file`'s
    /// `VERTICAL_STIFFNESS` (`"Table 3.1 of the thesis"`): the setup states
    /// the choice, so the difference is not warned about.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tyre_rate_reason: Option<String>,
    /// Multipliers of `tyre_file`'s Magic Formula scaling factors, keyed by
    /// the factor's name in lower case (`lmux = 0.6`, `lmuy = 0.6`, any
    /// `L*` factor the evaluator knows, `tyre::Coefficients::scaling_keys`):
    /// the evaluator uses the file's factor times this one, wherever the
    /// axle's tyre is used (handling, YMD, sheet, Tyre tab) [-].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tyre_scaling: Option<BTreeMap<String, Ratio>>,
    /// Static camber, camber gains and toe (handling); absent means zero.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alignment: Option<Alignment>,
    /// Nonlinear damper curves and click settings (optional). The linear
    /// `heave_damper`/`roll_damper`/`damper` fields keep their meaning; these
    /// curves are what the damper module and time-domain models use.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dampers: Option<AxleDampers>,
    /// Suspension hardpoints of the left corner (the right mirrors them);
    /// when given, motion ratios, roll centre and camber gains come from the
    /// kinematics (`src/kinematics/`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hardpoints: Option<Hardpoints>,
    /// Setup-sheet settings of the axle (tyre compound, pressures, ride
    /// heights, corner weights...); printed on the sheet; the measured ride
    /// heights and corner weights are shown beside the static equilibrium's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sheet: Option<AxleSheet>,
    /// Pad data: the design ride height and the springs' free length
    /// (`src/statics/`); absent means ride heights are shown as changes only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pad: Option<Pad>,
    /// The adjusters on this axle and their positions (`src/statics/`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub adjusters: Option<Adjusters>,
}

impl Axle {
    /// `[tyre_scaling]` as text, `LMUX x0.6, LMUY x0.6` (key order), or
    /// `None` when the axle scales nothing: for the sheet and the Tyre tab.
    pub fn tyre_scaling_text(&self) -> Option<String> {
        let scaling = self.tyre_scaling.as_ref().filter(|m| !m.is_empty())?;
        let parts: Vec<String> =
            scaling.iter().map(|(k, v)| format!("{} x{}", k.to_ascii_uppercase(), v.si())).collect();
        Some(parts.join(", "))
    }
}

/// Where an axle's tyre rate came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub enum TyreRateSource {
    /// Written in the setup as `tyre_rate`.
    #[default]
    Setup,
    /// `VERTICAL_STIFFNESS` of the axle's `tyre_file`.
    TyreFile,
}

/// Placeholder until the loader resolves an absent `tyre_rate` (see
/// `setup::load`); a loaded setup never keeps it.
fn unresolved_tyre_rate() -> Stiffness {
    Stiffness::new(0.0)
}

/// The damper curves of an axle: `heave` and `roll` for the decoupled
/// layout, `corner` (left and right alike) for the corner layout.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxleDampers {
    /// The heave damper's curve (decoupled layout).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heave: Option<DamperSpec>,
    /// The roll damper's curve (decoupled layout).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub roll: Option<DamperSpec>,
    /// Each corner damper's curve, left and right alike (corner layout).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub corner: Option<DamperSpec>,
}

/// One damper's force-velocity curve at the damper (bump positive): either
/// the four slopes with a knee velocity, or a measured `table`; optional gas
/// force, click settings and click map (a click map may stand alone, without
/// a curve).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DamperSpec {
    /// Low-speed bump slope [N s/m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ls_bump: Option<Damping>,
    /// High-speed bump slope, above the knee [N s/m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hs_bump: Option<Damping>,
    /// Low-speed rebound slope [N s/m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ls_rebound: Option<Damping>,
    /// High-speed rebound slope, above the knee [N s/m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hs_rebound: Option<Damping>,
    /// Knee velocity between low and high speed, bump (and rebound unless
    /// `rebound_knee_velocity` is given) [m/s].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub knee_velocity: Option<Velocity>,
    /// Knee velocity in rebound [m/s]; `knee_velocity` if absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rebound_knee_velocity: Option<Velocity>,
    /// Constant gas force resisting bump [N]; none if absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gas_force: Option<Force>,
    /// A measured curve instead of the slopes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub table: Option<DamperTableSpec>,
    /// Adjuster positions the curve was set at, adjuster name -> click.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clicks: Option<BTreeMap<String, i64>>,
    /// The linear coefficient at each click of one adjuster; the optimiser
    /// rounds the damper's linear coefficient to these. A spec may give a
    /// click map alone (no slopes, no table): the damper is then the axle's
    /// linear coefficient, and the map says which values its clicks give.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub click_map: Option<ClickMapSpec>,
}

impl DamperSpec {
    /// Whether the spec gives a force-velocity curve (slopes or a table);
    /// one with only `clicks`/`click_map` leaves the damper linear.
    pub fn has_curve(&self) -> bool {
        self.table.is_some()
            || [self.ls_bump, self.hs_bump, self.ls_rebound, self.hs_rebound].iter().any(Option::is_some)
            || self.knee_velocity.is_some()
    }
}

/// A measured damper curve: damper velocities (bump positive, strictly
/// increasing) [m/s] and forces (non-decreasing) [N].
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DamperTableSpec {
    /// Damper velocities, bump positive, strictly increasing [m/s].
    pub velocity: Vec<Velocity>,
    /// The force at each velocity, non-decreasing [N].
    pub force: Vec<Force>,
}

/// The spring and damper layout of an axle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Suspension {
    /// Decoupled heave and roll elements shared by the two wheels (the
    /// thesis's Formula Student car, section 3.3.2).
    Decoupled(DecoupledSuspension),
    /// One spring and damper per corner plus an optional anti-roll bar.
    Corner(CornerSuspension),
}

/// Decoupled layout: one heave element and one roll element per axle, each
/// a coaxial spring and damper driven by both rockers.
///
/// Motion ratios are per mode: wheel travel per unit element travel with
/// both wheels moving together (heave) or opposite (roll). For the thesis's
/// layout, where each rocker moves its end of the element by `z / MR_rocker`,
/// the mode motion ratio is `MR_rocker / 2`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DecoupledSuspension {
    /// Heave spring rate [N/m].
    pub heave_spring: Stiffness,
    /// Roll spring rate [N/m].
    pub roll_spring: Stiffness,
    /// Wheel travel per unit heave-element travel, wheels together [-].
    pub heave_motion_ratio: Ratio,
    /// Wheel travel (each wheel) per unit roll-element travel, wheels opposite [-].
    pub roll_motion_ratio: Ratio,
    /// Heave damper coefficient at the damper [N s/m] (linear).
    pub heave_damper: Damping,
    /// Roll damper coefficient at the damper [N s/m] (linear).
    pub roll_damper: Damping,
}

/// Conventional layout: a spring and damper per corner, anti-roll bar.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CornerSuspension {
    /// Corner spring rate [N/m].
    pub spring: Stiffness,
    /// Wheel travel per unit spring travel [-] (thesis eq. 3.1).
    pub motion_ratio: Ratio,
    /// Corner damper coefficient at the damper [N s/m] (linear).
    pub damper: Damping,
    /// Wheel travel per unit damper travel [-]; the spring's if absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damper_motion_ratio: Option<Ratio>,
    /// Anti-roll bar rate: force at one drop link per unit deflection of
    /// that end with the other end held [N/m]; no bar if absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bar_rate: Option<Stiffness>,
    /// Wheel travel per unit drop-link travel [-]; required with a bar.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bar_motion_ratio: Option<Ratio>,
}

impl CornerSuspension {
    /// Motion ratio of the damper [-].
    pub fn damper_motion_ratio(&self) -> f64 {
        self.damper_motion_ratio.unwrap_or(self.motion_ratio).si()
    }
}

/// A bump stop, acting at the wheel.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BumpStop {
    /// Wheel travel in bump from static ride height to contact [m].
    pub gap: Length,
    /// Rate of the stop referred to the wheel [N/m].
    pub rate: Stiffness,
}

/// Design bands; each optional.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Targets {
    /// Front heave ride frequency band [Hz].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ride_frequency_front: Option<Band<dim::Frequency>>,
    /// Rear heave ride frequency band [Hz].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ride_frequency_rear: Option<Band<dim::Frequency>>,
    /// Front/rear ride frequency ratio band [-].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frequency_ratio: Option<Band<dim::Ratio>>,
    /// Heave damping ratio band, both axles [-].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<Band<dim::Ratio>>,
    /// Roll gradient band [rad/(m/s^2)].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub roll_gradient: Option<Band<dim::RollGradient>>,
    /// Front lateral load transfer distribution band [fraction].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lltd_front: Option<Band<dim::Fraction>>,
}

/// A closed band `[min, max]` of a quantity, written as a two-element array.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band<D: Dim> {
    /// Lower end [SI of `D`].
    pub min: Quantity<D>,
    /// Upper end [SI of `D`].
    pub max: Quantity<D>,
}

impl<D: Dim> Band<D> {
    /// Whether `si` lies in the band.
    pub fn contains(&self, si: f64) -> bool {
        si >= self.min.si() && si <= self.max.si()
    }
}

impl<D: Dim> Serialize for Band<D> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        [self.min, self.max].serialize(serializer)
    }
}

impl<'de, D: Dim> Deserialize<'de> for Band<D> {
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        let [min, max] = <[Quantity<D>; 2]>::deserialize(deserializer)?;
        Ok(Band { min, max })
    }
}
