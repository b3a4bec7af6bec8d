//! Adjusters by name: `<where>_<kind>` (`fl_pushrod`, `rear_bar`), their
//! positions in a setup, changes given as text (`+1turn`, `3`, `-0.5mm`),
//! and setting a position with its range, its whole turns and the fields
//! it drives (`docs/statics.md`, "Adjusters").
//!
//! `where` is a corner (`fl`, `fr`, `rl`, `rr`) for the adjusters each
//! corner has (perch of a corner spring, pushrod, toe link, camber shim,
//! packer) and an axle (`front`, `rear`) for an axle's one element (the
//! perch of a decoupled heave spring, the anti-roll bar).
//!
//! Positions are SI lengths [m], except the bar's, a position number
//! (1 for its first rate). A change with an explicit sign is relative to
//! the position now (`+1turn`, `-2mm`, `+1`); without a sign it is the
//! new position (`3`, `2mm`). Lengths take any length unit, and `turn` /
//! `turns` where the adjuster has a pitch.

use std::fmt;

use crate::setup::{Axle, LengthAdjuster, Setup, Suspension};
use crate::units::{Dimension, format_display};

/// An axle index: 0 front, 1 rear.
pub type AxleIndex = usize;

/// What an adjuster changes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Kind {
    /// Spring preload from contact at the design position, + compresses [m].
    Perch,
    /// Pushrod length from the hardpoints', + lengthens [m].
    Pushrod,
    /// Tie-rod (toe link) length from the hardpoints', + lengthens [m].
    ToeLink,
    /// Camber shim thickness at the shimmed upright point [m].
    CamberShim,
    /// Bump-stop packer thickness [m].
    Packer,
    /// Anti-roll-bar position [-].
    Bar,
}

impl Kind {
    /// Every kind, in the order tables list them.
    pub const ALL: [Kind; 6] = [Kind::Perch, Kind::Pushrod, Kind::ToeLink, Kind::CamberShim, Kind::Packer, Kind::Bar];

    /// The kind's name in adjuster names and setup keys.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Perch => "perch",
            Kind::Pushrod => "pushrod",
            Kind::ToeLink => "toe_link",
            Kind::CamberShim => "camber_shim",
            Kind::Packer => "packer",
            Kind::Bar => "bar",
        }
    }
}

/// Where an adjuster acts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Place {
    /// One corner: axle and side (0 left, 1 right).
    Corner(AxleIndex, usize),
    /// An axle's one element.
    Axle(AxleIndex),
}

/// Corner names, [axle][side].
pub const CORNER_NAMES: [[&str; 2]; 2] = [["fl", "fr"], ["rl", "rr"]];
/// Axle names.
pub const AXLE_NAMES: [&str; 2] = ["front", "rear"];

impl Place {
    /// The axle the place is on.
    pub fn axle(self) -> AxleIndex {
        match self {
            Place::Corner(a, _) | Place::Axle(a) => a,
        }
    }
}

impl fmt::Display for Place {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Place::Corner(a, s) => f.write_str(CORNER_NAMES[a][s]),
            Place::Axle(a) => f.write_str(AXLE_NAMES[a]),
        }
    }
}

/// One adjuster of a car.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Adjuster {
    /// Where it acts.
    pub place: Place,
    /// What it changes.
    pub kind: Kind,
}

impl fmt::Display for Adjuster {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}_{}", self.place, self.kind.name())
    }
}

/// A bad adjuster name, change or position (exit 2 at the command line).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct AdjustError(pub String);

fn bad(message: impl Into<String>) -> AdjustError {
    AdjustError(message.into())
}

/// A change of one adjuster: by an amount or to a position (SI lengths [m]
/// or bar positions).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Change {
    /// Add this to the position now.
    By(f64),
    /// Make this the position.
    To(f64),
}

/// Whether the kind acts per corner on an axle of `axle`'s layout.
fn per_corner(kind: Kind, axle: &Axle) -> bool {
    match kind {
        Kind::Bar => false,
        Kind::Perch => matches!(axle.suspension, Suspension::Corner(_)),
        _ => true,
    }
}

fn axle_of(setup: &Setup, a: AxleIndex) -> &Axle {
    if a == 0 { &setup.front } else { &setup.rear }
}

fn axle_of_mut(setup: &mut Setup, a: AxleIndex) -> &mut Axle {
    if a == 0 { &mut setup.front } else { &mut setup.rear }
}

/// The length adjuster of `kind` on `axle`, if the setup has it (camber
/// shims are one too, without pitch).
fn length_adjuster(axle: &Axle, kind: Kind) -> Option<LengthAdjuster> {
    let a = axle.adjusters.as_ref()?;
    match kind {
        Kind::Perch => a.perch.clone(),
        Kind::Pushrod => a.pushrod.clone(),
        Kind::ToeLink => a.toe_link.clone(),
        Kind::Packer => a.packer.clone(),
        Kind::CamberShim => a.camber_shim.as_ref().map(|s| LengthAdjuster {
            position: s.position,
            range: s.range,
            pitch: None,
            whole_turns: false,
        }),
        Kind::Bar => None,
    }
}

fn has(axle: &Axle, kind: Kind) -> bool {
    match kind {
        Kind::Bar => axle.adjusters.as_ref().is_some_and(|a| a.bar.is_some()),
        _ => length_adjuster(axle, kind).is_some(),
    }
}

/// The bar's position now: the 1-based index of `bar_rate` in its table,
/// fractional between two positions (rates interpolated), clamped to the
/// table's ends.
fn bar_position(axle: &Axle) -> f64 {
    let (Some(bar), Suspension::Corner(c)) = (axle.adjusters.as_ref().and_then(|a| a.bar.as_ref()), &axle.suspension)
    else {
        return 0.0;
    };
    let Some(rate) = c.bar_rate.map(|r| r.si()) else { return 0.0 };
    let rates: Vec<f64> = bar.rates.iter().map(|r| r.si()).collect();
    if let Some(i) = rates.iter().position(|r| (r - rate).abs() <= 1e-9 * r.abs()) {
        return (i + 1) as f64;
    }
    for (i, w) in rates.windows(2).enumerate() {
        let t = (rate - w[0]) / (w[1] - w[0]);
        if (0.0..=1.0).contains(&t) {
            return (i + 1) as f64 + t;
        }
    }
    let rising = rates.last() >= rates.first();
    if (rate > rates[0]) == rising { rates.len() as f64 } else { 1.0 }
}

/// Every adjuster `setup` defines, front before rear, corners left before
/// right, kinds in [`Kind::ALL`] order.
pub fn adjusters_of(setup: &Setup) -> Vec<Adjuster> {
    let mut all = Vec::new();
    for a in 0..2 {
        let axle = axle_of(setup, a);
        for kind in Kind::ALL.into_iter().filter(|&k| has(axle, k)) {
            if per_corner(kind, axle) {
                all.extend((0..2).map(|s| Adjuster { place: Place::Corner(a, s), kind }));
            } else {
                all.push(Adjuster { place: Place::Axle(a), kind });
            }
        }
    }
    all
}

impl Adjuster {
    /// The adjuster `name` of `setup`, or why there is none.
    pub fn parse(name: &str, setup: &Setup) -> Result<Adjuster, AdjustError> {
        let known = || adjusters_of(setup).iter().map(ToString::to_string).collect::<Vec<_>>().join(", ");
        let (place_name, kind_name) = name.split_once('_').ok_or_else(|| {
            bad(format!(
                "adjuster {name:?}: names are <where>_<kind> (fl_pushrod, front_bar); this setup has: {}",
                known()
            ))
        })?;
        let kind = Kind::ALL.into_iter().find(|k| k.name() == kind_name).ok_or_else(|| {
            let kinds: Vec<&str> = Kind::ALL.iter().map(|k| k.name()).collect();
            bad(format!("adjuster {name:?}: unknown kind {kind_name:?}; kinds: {}", kinds.join(", ")))
        })?;
        let corner = (0..2).flat_map(|a| (0..2).map(move |s| (a, s))).find(|&(a, s)| CORNER_NAMES[a][s] == place_name);
        let axle_index = AXLE_NAMES.iter().position(|&n| n == place_name);
        let place = match (corner, axle_index) {
            (Some((a, s)), _) => Place::Corner(a, s),
            (None, Some(a)) => Place::Axle(a),
            _ => {
                return Err(bad(format!(
                    "adjuster {name:?}: unknown place {place_name:?}; a corner (fl, fr, rl, rr) or an axle (front, rear)"
                )));
            }
        };
        let axle = axle_of(setup, place.axle());
        let axle_name = AXLE_NAMES[place.axle()];
        if !has(axle, kind) {
            return Err(bad(format!(
                "adjuster {name:?}: the setup has no [{axle_name}.adjusters.{}]; it has: {}",
                kind.name(),
                known()
            )));
        }
        match (per_corner(kind, axle), place) {
            (true, Place::Axle(a)) => Err(bad(format!(
                "adjuster {name:?}: {} is set per corner here: {}_{k} or {}_{k}",
                kind.name(),
                CORNER_NAMES[a][0],
                CORNER_NAMES[a][1],
                k = kind.name()
            ))),
            (false, Place::Corner(a, _)) => Err(bad(format!(
                "adjuster {name:?}: {} is one element of the axle here: {}_{}",
                kind.name(),
                AXLE_NAMES[a],
                kind.name()
            ))),
            _ => Ok(Adjuster { place, kind }),
        }
    }

    fn side(self) -> usize {
        match self.place {
            Place::Corner(_, s) => s,
            Place::Axle(_) => 0,
        }
    }

    /// The position now: a length [m], or the bar's position number.
    pub fn position(self, setup: &Setup) -> f64 {
        self.position_of(axle_of(setup, self.place.axle()))
    }

    /// Smallest and largest position [m, or bar positions].
    pub fn range(self, setup: &Setup) -> (f64, f64) {
        let axle = axle_of(setup, self.place.axle());
        match self.kind {
            Kind::Bar => {
                (1.0, axle.adjusters.as_ref().and_then(|a| a.bar.as_ref()).map_or(1, |b| b.rates.len()) as f64)
            }
            kind => length_adjuster(axle, kind).map_or((0.0, 0.0), |l| (l.range[0].si(), l.range[1].si())),
        }
    }

    /// The adjuster's step, when it has discrete positions: one bar
    /// position, or one turn of a whole-turn adjuster [m].
    pub fn step(self, setup: &Setup) -> Option<f64> {
        match self.kind {
            Kind::Bar => Some(1.0),
            kind => length_adjuster(axle_of(setup, self.place.axle()), kind)
                .filter(|l| l.whole_turns)
                .and_then(|l| l.pitch.map(|p| p.si())),
        }
    }

    /// One unit of the adjuster, in its own terms: a turn where it has a
    /// pitch, else 1 mm, or one bar position; with the unit's name.
    pub fn unit(self, setup: &Setup) -> (f64, &'static str) {
        match self.kind {
            Kind::Bar => (1.0, "position"),
            kind => match length_adjuster(axle_of(setup, self.place.axle()), kind).and_then(|l| l.pitch) {
                Some(p) => (p.si(), "turn"),
                None => (1e-3, "mm"),
            },
        }
    }

    /// The position as text in the adjuster's terms, to 0.01 of a turn or
    /// mm (`"1.74 turns (2.61 mm)"`, `"3"`): what a setup sheet shows.
    pub fn show(self, setup: &Setup, position: f64) -> String {
        let short = |x: f64| {
            let text = format!("{x:.2}");
            let text = text.trim_end_matches('0').trim_end_matches('.');
            if text == "-0" { "0".to_string() } else { text.to_string() }
        };
        let bar_rate = |p: f64| {
            let mut s = setup.clone();
            self.write(&mut s, p);
            match &axle_of(&s, self.place.axle()).suspension {
                Suspension::Corner(c) => c.bar_rate.map_or(String::new(), |r| format!(" ({r})")),
                Suspension::Decoupled(_) => String::new(),
            }
        };
        match self.unit(setup) {
            (_, "position") if position.fract() == 0.0 => format!("{position}{}", bar_rate(position)),
            (_, "position") => {
                format!("between {} and {}{}", position.floor(), position.ceil(), bar_rate(position))
            }
            (pitch, "turn") => format!("{} turns ({} mm)", short(position / pitch), short(position * 1e3)),
            _ => format!("{} mm", short(position * 1e3)),
        }
    }

    /// Parse a change (`+1turn`, `-2 mm`, `3`): see the module doc.
    pub fn parse_change(self, setup: &Setup, text: &str) -> Result<Change, AdjustError> {
        let t = text.trim();
        // "+1turn" and "-2mm" are changes ("-2mm" parses as minus two), "3" a position.
        let (relative, body) = match t.strip_prefix('+') {
            Some(rest) => (true, rest.trim_start()),
            None => (t.starts_with('-'), t),
        };
        let value = self.parse_amount(setup, body, text)?;
        Ok(if relative { Change::By(value) } else { Change::To(value) })
    }

    fn parse_amount(self, setup: &Setup, body: &str, text: &str) -> Result<f64, AdjustError> {
        let problem = |why: String| bad(format!("{self} = {text:?}: {why}"));
        let (number, unit) = crate::units::split_number(body).map_err(|e| problem(e.to_string()))?;
        let unit = unit.trim();
        match (self.kind, self.unit(setup)) {
            (Kind::Bar, _) if unit.is_empty() => Ok(number),
            (Kind::Bar, _) => Err(problem("a bar position is a plain number (3, +1)".into())),
            (_, (pitch, "turn")) if matches!(unit, "turn" | "turns") => Ok(number * pitch),
            (_, (_, own)) => {
                if unit.is_empty() {
                    let turns = if own == "turn" { ", turn" } else { "" };
                    return Err(problem(format!("needs a unit: {}{turns}", Dimension::Length.accepted_units())));
                }
                Dimension::Length.to_si(number, unit).ok_or_else(|| {
                    let turns = if own == "turn" { " or turn" } else { "" };
                    problem(format!("unknown unit {unit:?}; a length ({}){turns}", Dimension::Length.accepted_units()))
                })
            }
        }
    }

    /// The position after `change` [m, or bar position]; a bar between two
    /// positions steps to the next one in the change's direction.
    pub fn apply(self, setup: &Setup, change: Change) -> f64 {
        let now = self.position(setup);
        match change {
            Change::By(d) if self.kind == Kind::Bar && now.fract() != 0.0 => {
                if d > 0.0 {
                    now.floor() + d
                } else {
                    now.ceil() + d
                }
            }
            Change::By(d) => now + d,
            Change::To(x) => x,
        }
    }

    /// Set the adjuster to `position`, and the fields it drives (the bar's
    /// `bar_rate`, the packers' `bump_stop.gap`); refused outside its range,
    /// off its whole turns or bar positions, naming the adjuster, the value
    /// and what is allowed.
    pub fn set(self, setup: &mut Setup, position: f64) -> Result<(), AdjustError> {
        let (min, max) = self.range(setup);
        let shown = |x: f64| self.show(setup, x);
        if !position.is_finite() || position < min - 1e-12 || position > max + 1e-12 {
            return Err(bad(format!(
                "{self} = {}: runs out of its range [{}, {}] (position now {})",
                shown(position),
                shown(min),
                shown(max),
                shown(self.position(setup))
            )));
        }
        if let Some(step) = self.step(setup) {
            let steps = position / step;
            if (steps - steps.round()).abs() > 1e-6 {
                let what = if self.kind == Kind::Bar { "whole positions" } else { "whole turns" };
                return Err(bad(format!("{self} = {}: this adjuster has {what} only", shown(position))));
            }
        }
        if self.kind == Kind::Packer && axle_of(setup, self.place.axle()).bump_stop.is_none() {
            let axle = AXLE_NAMES[self.place.axle()];
            return Err(bad(format!("{self}: packers act on a bump stop; the setup has no [{axle}.bump_stop]")));
        }
        if self.kind == Kind::Packer
            && let Some(stop) = &axle_of(setup, self.place.axle()).bump_stop
            && stop.gap.si() - (position - self.position(setup)) < 0.0
        {
            return Err(bad(format!(
                "{self} = {}: the packers would close the bump-stop gap ({} less {} of packer)",
                format_display(position, Dimension::Length),
                stop.gap,
                format_display(position - self.position(setup), Dimension::Length)
            )));
        }
        self.write(setup, position);
        Ok(())
    }

    /// Write `position` and the fields it drives without the checks of
    /// [`Self::set`] (the sensitivities' small steps may pass the range; a
    /// bar position is clamped to its table).
    pub fn write(self, setup: &mut Setup, position: f64) {
        let side = self.side();
        let both = matches!(self.place, Place::Axle(_));
        let axle = axle_of_mut(setup, self.place.axle());
        let old = self.position_of(axle);
        let Some(adjusters) = axle.adjusters.as_mut() else { return };
        let put = |l: &mut crate::setup::PerSide<crate::units::dim::Length>| {
            let q = crate::units::Length::new(position);
            if both || side == 0 {
                l.left = q;
            }
            if both || side == 1 {
                l.right = q;
            }
        };
        match self.kind {
            Kind::Perch => adjusters.perch.as_mut().map(|a| put(&mut a.position)),
            Kind::Pushrod => adjusters.pushrod.as_mut().map(|a| put(&mut a.position)),
            Kind::ToeLink => adjusters.toe_link.as_mut().map(|a| put(&mut a.position)),
            Kind::CamberShim => adjusters.camber_shim.as_mut().map(|a| put(&mut a.position)),
            Kind::Packer => adjusters.packer.as_mut().map(|a| put(&mut a.position)),
            Kind::Bar => adjusters.bar.as_mut().map(|bar| {
                let last = bar.rates.len() as f64;
                let at = position.clamp(1.0, last);
                // Between positions (the inverse's relaxation) the rates interpolate.
                let below = (at.floor() as usize).clamp(1, bar.rates.len());
                let above = (below + 1).min(bar.rates.len());
                let w = at - below as f64;
                let rate = bar.rates[below - 1].si() * (1.0 - w) + bar.rates[above - 1].si() * w;
                if let Suspension::Corner(c) = &mut axle.suspension {
                    c.bar_rate = Some(crate::units::Stiffness::new(rate));
                }
            }),
        };
        if self.kind == Kind::Packer
            && let Some(stop) = axle.bump_stop.as_mut()
        {
            stop.gap = crate::units::Length::new(stop.gap.si() - (position - old));
        }
    }

    fn position_of(self, axle: &Axle) -> f64 {
        match self.kind {
            Kind::Bar => bar_position(axle),
            kind => length_adjuster(axle, kind)
                .map_or(0.0, |l| if self.side() == 0 { l.position.left.si() } else { l.position.right.si() }),
        }
    }

    /// The setup keys this adjuster writes and their values in `setup` (as
    /// `SetupDocument::set_all` takes them): its position, and the field it
    /// drives.
    pub fn keys(self, setup: &Setup) -> Vec<(String, toml_edit::Value)> {
        let a = self.place.axle();
        let name = AXLE_NAMES[a];
        let axle = axle_of(setup, a);
        let length = |si: f64| toml_edit::Value::from(format_display(si, Dimension::Length));
        let mut keys = Vec::new();
        match self.kind {
            Kind::Bar => {
                if let Suspension::Corner(c) = &axle.suspension
                    && let Some(rate) = c.bar_rate
                {
                    let text = format_display(rate.si(), Dimension::Stiffness);
                    keys.push((format!("{name}.suspension.corner.bar_rate"), toml_edit::Value::from(text)));
                }
            }
            kind => {
                let l = length_adjuster(axle, kind).expect("has");
                let value = if l.position.left.si() == l.position.right.si() && matches!(self.place, Place::Axle(_)) {
                    length(l.position.left.si())
                } else {
                    toml_edit::Value::Array(
                        [length(l.position.left.si()), length(l.position.right.si())].into_iter().collect(),
                    )
                };
                keys.push((format!("{name}.adjusters.{}.position", kind.name()), value.clone()));
                // The sheet's record of the same preload follows the perch.
                if kind == Kind::Perch && axle.sheet.as_ref().is_some_and(|s| s.spring_preload.is_some()) {
                    keys.push((format!("{name}.sheet.spring_preload"), value));
                }
                if kind == Kind::Packer
                    && let Some(stop) = &axle.bump_stop
                {
                    keys.push((format!("{name}.bump_stop.gap"), length(stop.gap.si())));
                }
            }
        }
        keys
    }
}
