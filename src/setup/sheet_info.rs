//! Optional setup-sheet fields: what an engineer writes on the sheet kept
//! with the car, beside the physics the other sections describe.
//!
//! - `[sheet]` (whole car): event, session, run, date, driver, engineer,
//!   track, weather (text), track temperature, brake bias, notes;
//! - `[front.sheet]`, `[rear.sheet]` (per axle): tyre compound and set,
//!   spring part number, caster, wing and bar settings (text), and per side
//!   `[left, right]` (or one value for both sides) cold and hot pressure,
//!   ride height, corner weight and spring preload (perch offset).
//!
//! Every field is optional and changes no computation: the setup sheet
//! (`src/sheet/`) prints it, and a dash where it is absent. Cross weight is
//! not a field: the sheet derives it from the four corner weights.

use std::fmt;
use std::marker::PhantomData;

use serde::de::{self, Deserializer, IntoDeserializer, SeqAccess, Visitor};
use serde::{Deserialize, Serialize, Serializer};

use crate::units::{Angle, Dim, Fraction, Quantity, Temperature, dim};

/// The sheet header and whole-car settings (`[sheet]`).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SheetInfo {
    /// Event, e.g. `"FS East 2026"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub event: Option<String>,
    /// Session, e.g. `"Endurance"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub session: Option<String>,
    /// Run within the session, e.g. `"3"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub run: Option<String>,
    /// Date as written, e.g. `"2026-08-14"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub date: Option<String>,
    /// Driver's name.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub driver: Option<String>,
    /// Engineer's name.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub engineer: Option<String>,
    /// Track.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub track: Option<String>,
    /// Weather as written, e.g. `"dry, 24 degC air"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weather: Option<String>,
    /// Track surface temperature [K] (`"32 degC"` accepted).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub track_temperature: Option<Temperature>,
    /// Brake bias: share of the brake force on the front axle [fraction].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub brake_bias: Option<Fraction>,
    /// Free-text notes for the sheet's notes box (driver feedback, what to
    /// try next); the box is left empty to write in when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub notes: Option<String>,
}

/// Per-axle sheet settings (`[front.sheet]`, `[rear.sheet]`).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxleSheet {
    /// Tyre compound, e.g. `"R25B"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tyre_compound: Option<String>,
    /// Tyre set, e.g. `"set 4"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tyre_set: Option<String>,
    /// Cold tyre pressure, gauge [Pa], left and right.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cold_pressure: Option<PerSide<dim::Pressure>>,
    /// Hot tyre pressure, gauge, as read off the car after a run [Pa], left
    /// and right.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hot_pressure: Option<PerSide<dim::Pressure>>,
    /// Static ride height at the axle's measuring point [m], left and right.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ride_height: Option<PerSide<dim::Length>>,
    /// Corner weight from the scales, as a mass [kg], left and right.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub corner_weight: Option<PerSide<dim::Mass>>,
    /// Spring preload as perch offset from spring contact [m], left and right.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spring_preload: Option<PerSide<dim::Length>>,
    /// Spring part number as written on the spring (the axle's corner
    /// springs, or its heave spring), e.g. `"Eibach 0700.250.0800"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spring_part: Option<String>,
    /// Caster angle, positive with the steering axis leaning rearwards at the top [rad].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub caster: Option<Angle>,
    /// Wing setting as written, e.g. `"flap 12 deg, hole 3"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wing: Option<String>,
    /// Anti-roll bar setting as written (blade position, hole), beside the
    /// bar rate the ride uses.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bar_setting: Option<String>,
}

/// A quantity per side of an axle: `[left, right]`, or one value for both.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PerSide<D: Dim> {
    /// The left side's value [SI of `D`].
    pub left: Quantity<D>,
    /// The right side's value [SI of `D`].
    pub right: Quantity<D>,
}

/// Corner weights of an axle [kg], left and right.
pub type PerSideMass = PerSide<dim::Mass>;

impl<D: Dim> Serialize for PerSide<D> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        [self.left, self.right].serialize(serializer)
    }
}

impl<'de, D: Dim> Deserialize<'de> for PerSide<D> {
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        struct SidesVisitor<D>(PhantomData<D>);
        impl<D: Dim> SidesVisitor<D> {
            fn both<E: de::Error>(q: Quantity<D>) -> Result<PerSide<D>, E> {
                Ok(PerSide { left: q, right: q })
            }
        }
        impl<'de, D: Dim> Visitor<'de> for SidesVisitor<D> {
            type Value = PerSide<D>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                write!(f, "a {} for both sides, or [left, right]", D::DIMENSION.name())
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
                let left = seq.next_element()?.ok_or_else(|| de::Error::invalid_length(0, &self))?;
                let right = seq.next_element()?.ok_or_else(|| de::Error::invalid_length(1, &self))?;
                if seq.next_element::<Quantity<D>>()?.is_some() {
                    return Err(de::Error::invalid_length(3, &self));
                }
                Ok(PerSide { left, right })
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
                Self::both(Quantity::deserialize(v.into_deserializer())?)
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Self::Value, E> {
                Self::both(Quantity::deserialize(v.into_deserializer())?)
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Self::Value, E> {
                Self::both(Quantity::deserialize(v.into_deserializer())?)
            }
        }
        deserializer.deserialize_any(SidesVisitor(PhantomData))
    }
}

/// Cross weight: the share of the total corner weight on the front-right
/// and rear-left wheels, (W_FR + W_RL) / (W_FL + W_FR + W_RL + W_RR)
/// [fraction]; 50 % is a car whose diagonals carry equal weight. Masses in
/// any one unit (kg).
pub fn cross_weight(front: &PerSideMass, rear: &PerSideMass) -> f64 {
    let total = front.left.si() + front.right.si() + rear.left.si() + rear.right.si();
    (front.right.si() + rear.left.si()) / total
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Deserialize)]
    struct Probe {
        p: PerSide<dim::Pressure>,
    }

    #[test]
    fn one_value_or_left_and_right() {
        let both: Probe = toml::from_str(r#"p = "80 kPa""#).unwrap();
        assert_eq!((both.p.left.si(), both.p.right.si()), (80_000.0, 80_000.0));
        let sides: Probe = toml::from_str(r#"p = ["12 psi", "0.85 bar"]"#).unwrap();
        // 12 psi = 12 x 4.4482216 N / (0.0254 m)^2 (exact definitions)
        assert!((sides.p.left.si() - 12.0 * 4.448_221_615_260_5 / 0.0254_f64.powi(2)).abs() < 1e-6);
        assert_eq!(sides.p.right.si(), 85_000.0);
        let err = toml::from_str::<Probe>(r#"p = "80 kg""#).unwrap_err().to_string();
        assert!(err.contains("pressure"), "{err}");
        assert!(toml::from_str::<Probe>(r#"p = ["1 bar", "1 bar", "1 bar"]"#).is_err());
    }

    /// Hand case: 60 + 70 on the FR/RL diagonal of 250 kg is 52 %.
    #[test]
    fn cross_weight_by_hand() {
        let m = |l, r| PerSide { left: crate::units::Mass::new(l), right: crate::units::Mass::new(r) };
        assert!((cross_weight(&m(55.0, 60.0), &m(70.0, 65.0)) - 130.0 / 250.0).abs() < 1e-15);
        assert_eq!(cross_weight(&m(50.0, 50.0), &m(60.0, 60.0)), 0.5);
    }
}
