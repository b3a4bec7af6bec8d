//! Adjusters by name: `<where>_<kind>` (`fl_pushrod`, `rear_bar`), their
//! positions in a setup, changes given as text (`+1turn`, `3`, `-0.5mm`),
//! and setting a position with its range, its whole turns and the fields
//! it drives (`docs/statics.md`, "Adjusters").
//!
//! `where` is a corner (`fl`, `fr`, `rl`, `rr`) for the adjusters each
//! corner has (perch of a corner spring, pushrod, toe link, camber shim,
//! packer) and an axle (`front`, `rear`) for an axle's one element (the
//! perch of a decoupled heave spring, the anti-roll bar, the clicks of the
//! corner dampers: the ride models give an axle one damper coefficient, so
//! both corners click together). A decoupled axle's dampers are
//! `front_heave`, `front_roll` (`front_heave_clicks`).
//!
//! Positions are SI lengths [m], except the bar's, a position number
//! (1 for its first rate), and a damper's, its click (0 for the map's
//! first). A change with an explicit sign is relative to the position now
//! (`+1turn`, `-2mm`, `+1`); without a sign it is the new position (`3`,
//! `2mm`). Lengths take any length unit, and `turn` / `turns` where the
//! adjuster has a pitch.

use std::fmt;

use crate::setup::{Axle, ClickDamper, LengthAdjuster, Setup, Suspension, click_dampers};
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
    /// Clicks of a damper's bump adjuster (its click map counts `bump`) [-].
    BumpClicks,
    /// Clicks of a damper's rebound adjuster (its click map counts `rebound`) [-].
    ReboundClicks,
    /// Clicks of a damper's one adjuster of another name (a single
    /// adjuster acting both ways, such as `ls`) [-].
    Clicks,
}

impl Kind {
    /// Every kind, in the order tables list them.
    pub const ALL: [Kind; 9] = [
        Kind::Perch,
        Kind::Pushrod,
        Kind::ToeLink,
        Kind::CamberShim,
        Kind::Packer,
        Kind::Bar,
        Kind::BumpClicks,
        Kind::ReboundClicks,
        Kind::Clicks,
    ];

    /// The kind's name in adjuster names and setup keys.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Perch => "perch",
            Kind::Pushrod => "pushrod",
            Kind::ToeLink => "toe_link",
            Kind::CamberShim => "camber_shim",
            Kind::Packer => "packer",
            Kind::Bar => "bar",
            Kind::BumpClicks => "bump_clicks",
            Kind::ReboundClicks => "rebound_clicks",
            Kind::Clicks => "clicks",
        }
    }

    /// The click kind of a click map that counts the adjuster `name`.
    fn of_click_adjuster(name: &str) -> Kind {
        match name {
            "bump" => Kind::BumpClicks,
            "rebound" => Kind::ReboundClicks,
            _ => Kind::Clicks,
        }
    }

    /// Whether the kind counts a damper's clicks.
    pub fn is_clicks(self) -> bool {
        matches!(self, Kind::BumpClicks | Kind::ReboundClicks | Kind::Clicks)
    }

    /// Whether the positions are the entries of a table (bar positions,
    /// damper clicks): whole steps, read from the rate or coefficient the
    /// setup gives.
    pub fn is_table(self) -> bool {
        self == Kind::Bar || self.is_clicks()
    }
}

/// A decoupled axle's damper.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum DamperElement {
    /// The heave damper.
    Heave,
    /// The roll damper.
    Roll,
}

impl DamperElement {
    /// The element's name in setup keys (`dampers.heave`) and adjuster names.
    pub fn name(self) -> &'static str {
        match self {
            DamperElement::Heave => "heave",
            DamperElement::Roll => "roll",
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
    /// One damper of a decoupled axle.
    Damper(AxleIndex, DamperElement),
}

/// Corner names, [axle][side].
pub const CORNER_NAMES: [[&str; 2]; 2] = [["fl", "fr"], ["rl", "rr"]];
/// Axle names.
pub const AXLE_NAMES: [&str; 2] = ["front", "rear"];

impl Place {
    /// The axle the place is on.
    pub fn axle(self) -> AxleIndex {
        match self {
            Place::Corner(a, _) | Place::Axle(a) | Place::Damper(a, _) => a,
        }
    }
}

impl fmt::Display for Place {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Place::Corner(a, s) => f.write_str(CORNER_NAMES[a][s]),
            Place::Axle(a) => f.write_str(AXLE_NAMES[a]),
            Place::Damper(a, e) => write!(f, "{}_{}", AXLE_NAMES[a], e.name()),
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

/// A change of one adjuster: by an amount or to a position (SI lengths [m],
/// bar positions or clicks).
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
        Kind::Bar | Kind::BumpClicks | Kind::ReboundClicks | Kind::Clicks => false,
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
        Kind::Bar | Kind::BumpClicks | Kind::ReboundClicks | Kind::Clicks => None,
    }
}

fn has(axle: &Axle, kind: Kind) -> bool {
    match kind {
        Kind::Bar => axle.adjusters.as_ref().is_some_and(|a| a.bar.is_some()),
        // Damper clicks are found by their places (`click_places`).
        _ => length_adjuster(axle, kind).is_some(),
    }
}

/// The 0-based position of `value` in the strictly monotonic `table`: its
/// index, fractional between two entries (linear), clamped to the ends.
fn table_position(table: &[f64], value: f64) -> f64 {
    if let Some(i) = table.iter().position(|t| (t - value).abs() <= 1e-9 * t.abs()) {
        return i as f64;
    }
    for (i, w) in table.windows(2).enumerate() {
        let t = (value - w[0]) / (w[1] - w[0]);
        if (0.0..=1.0).contains(&t) {
            return i as f64 + t;
        }
    }
    let rising = table.last() >= table.first();
    if (value > table[0]) == rising { (table.len() - 1) as f64 } else { 0.0 }
}

/// The value at 0-based `position` of `table`: linear between entries (the
/// inverse's relaxation passes between them), clamped to the ends.
fn table_value(table: &[f64], position: f64) -> f64 {
    let at = position.clamp(0.0, (table.len() - 1) as f64);
    let below = at.floor() as usize;
    let above = (below + 1).min(table.len() - 1);
    let w = at - below as f64;
    table[below] * (1.0 - w) + table[above] * w
}

/// The bar's rates [N/m], softest first as the setup lists them.
fn bar_rates(axle: &Axle) -> Option<Vec<f64>> {
    let bar = axle.adjusters.as_ref()?.bar.as_ref()?;
    Some(bar.rates.iter().map(|r| r.si()).collect())
}

/// The bar's position now: the 1-based index of `bar_rate` in its table,
/// fractional between two positions (rates interpolated), clamped to the
/// table's ends.
fn bar_position(axle: &Axle) -> f64 {
    let (Some(rates), Suspension::Corner(c)) = (bar_rates(axle), &axle.suspension) else {
        return 0.0;
    };
    let Some(rate) = c.bar_rate.map(|r| r.si()) else { return 0.0 };
    1.0 + table_position(&rates, rate)
}

/// The places of `axle`'s (index `a`) dampers whose clicks are adjusters
/// (`setup::click_dampers`): the corner dampers (one axle element) or a
/// decoupled axle's heave and roll dampers.
fn click_places(axle: &Axle, a: AxleIndex) -> Vec<Place> {
    click_dampers(axle)
        .iter()
        .map(|d| match d.element {
            "heave" => Place::Damper(a, DamperElement::Heave),
            "roll" => Place::Damper(a, DamperElement::Roll),
            _ => Place::Axle(a),
        })
        .collect()
}

/// The damper of a click place, when its clicks are an adjuster.
fn click_map(axle: &Axle, place: Place) -> Option<ClickDamper<'_>> {
    let element = match place {
        Place::Axle(_) => "corner",
        Place::Damper(_, e) => e.name(),
        Place::Corner(..) => return None,
    };
    click_dampers(axle).into_iter().find(|d| d.element == element)
}

/// The click kind at `place` (from the name of the adjuster its map counts).
fn click_kind(axle: &Axle, place: Place) -> Option<Kind> {
    click_map(axle, place)?.spec.click_map.as_ref().map(|m| Kind::of_click_adjuster(&m.adjuster))
}

/// Every adjuster `setup` defines, front before rear, corners left before
/// right, kinds in [`Kind::ALL`] order, an axle's damper clicks last.
pub fn adjusters_of(setup: &Setup) -> Vec<Adjuster> {
    let mut all = Vec::new();
    for a in 0..2 {
        let axle = axle_of(setup, a);
        for kind in Kind::ALL.into_iter().filter(|&k| !k.is_clicks() && has(axle, k)) {
            if per_corner(kind, axle) {
                all.extend((0..2).map(|s| Adjuster { place: Place::Corner(a, s), kind }));
            } else {
                all.push(Adjuster { place: Place::Axle(a), kind });
            }
        }
        for place in click_places(axle, a) {
            all.extend(click_kind(axle, place).map(|kind| Adjuster { place, kind }));
        }
    }
    all
}

impl Adjuster {
    /// The adjuster `name` of `setup`, or why there is none.
    pub fn parse(name: &str, setup: &Setup) -> Result<Adjuster, AdjustError> {
        if let Some(found) = adjusters_of(setup).into_iter().find(|a| a.to_string() == name) {
            return Ok(found);
        }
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
        if kind.is_clicks() {
            return Err(bad(format!(
                "adjuster {name:?}: no damper of the setup's {axle_name} axle has a click map counting this \
                 adjuster (a [{axle_name}.dampers.corner|heave|roll.click_map] without a force-velocity curve; \
                 its adjuster \"bump\" gives bump_clicks, \"rebound\" rebound_clicks, another name clicks); \
                 it has: {}",
                known()
            )));
        }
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
            Place::Axle(_) | Place::Damper(..) => 0,
        }
    }

    /// The table a bar or clicks adjuster's positions index (rates [N/m],
    /// coefficients [N s/m]) and the position of its first entry (1 for
    /// the bar, 0 for clicks).
    fn table(self, axle: &Axle) -> Option<(Vec<f64>, f64)> {
        match self.kind {
            Kind::Bar => bar_rates(axle).map(|r| (r, 1.0)),
            k if k.is_clicks() => click_map(axle, self.place).map(|d| (d.clicks, 0.0)),
            _ => None,
        }
    }

    /// The position now: a length [m], the bar's position number or a click.
    pub fn position(self, setup: &Setup) -> f64 {
        self.position_of(axle_of(setup, self.place.axle()))
    }

    /// Smallest and largest position [m, bar positions or clicks].
    pub fn range(self, setup: &Setup) -> (f64, f64) {
        let axle = axle_of(setup, self.place.axle());
        match (self.table(axle), self.kind) {
            (Some((table, first)), _) => (first, first + (table.len() - 1) as f64),
            (None, k) if k.is_table() => (0.0, 0.0),
            (None, kind) => length_adjuster(axle, kind).map_or((0.0, 0.0), |l| (l.range[0].si(), l.range[1].si())),
        }
    }

    /// The adjuster's step, when it has discrete positions: one bar
    /// position or click, or one turn of a whole-turn adjuster [m].
    pub fn step(self, setup: &Setup) -> Option<f64> {
        match self.kind {
            k if k.is_table() => Some(1.0),
            kind => length_adjuster(axle_of(setup, self.place.axle()), kind)
                .filter(|l| l.whole_turns)
                .and_then(|l| l.pitch.map(|p| p.si())),
        }
    }

    /// One unit of the adjuster, in its own terms: a turn where it has a
    /// pitch, else 1 mm, one bar position or one click; with the unit's name.
    pub fn unit(self, setup: &Setup) -> (f64, &'static str) {
        match self.kind {
            Kind::Bar => (1.0, "position"),
            k if k.is_clicks() => (1.0, "click"),
            kind => match length_adjuster(axle_of(setup, self.place.axle()), kind).and_then(|l| l.pitch) {
                Some(p) => (p.si(), "turn"),
                None => (1e-3, "mm"),
            },
        }
    }

    /// The position as text in the adjuster's terms, to 0.01 of a turn or
    /// mm (`"1.74 turns (2.61 mm)"`, `"3"`): what a setup sheet shows.
    pub fn show(self, setup: &Setup, position: f64) -> String {
        self.shown(setup, position, |below, above| format!("between {below} and {above}"))
    }

    /// [`Self::show`] in at most 20 characters for a list: a bar or
    /// damper between two positions as `"10-11 (503.2 N s/m)"`.
    pub fn show_short(self, setup: &Setup, position: f64) -> String {
        self.shown(setup, position, |below, above| format!("{below}-{above}"))
    }

    /// The position as text, `between(below, above)` naming a bar or damper
    /// position that lies between two.
    fn shown(self, setup: &Setup, position: f64, between: impl Fn(f64, f64) -> String) -> String {
        let short = |x: f64| {
            let text = format!("{x:.2}");
            let text = text.trim_end_matches('0').trim_end_matches('.');
            if text == "-0" { "0".to_string() } else { text.to_string() }
        };
        // The rate or coefficient of a table position, as the setup writes it.
        let value_at = |p: f64| {
            let dimension = if self.kind == Kind::Bar { Dimension::Stiffness } else { Dimension::Damping };
            self.table(axle_of(setup, self.place.axle())).map_or(String::new(), |(table, first)| {
                format!(" ({})", format_display(table_value(&table, p - first), dimension))
            })
        };
        match self.unit(setup) {
            (_, "position" | "click") if position.fract() == 0.0 => format!("{position}{}", value_at(position)),
            (_, "position" | "click") => {
                format!("{}{}", between(position.floor(), position.ceil()), value_at(position))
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
            (k, _) if k.is_table() && unit.is_empty() => Ok(number),
            (Kind::Bar, _) => Err(problem("a bar position is a plain number (3, +1)".into())),
            (k, _) if k.is_clicks() => Err(problem("clicks are a plain number (6, +2)".into())),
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

    /// The position after `change` [m, bar position or click]; a bar or
    /// damper between two positions steps to the next one in the change's
    /// direction.
    pub fn apply(self, setup: &Setup, change: Change) -> f64 {
        let now = self.position(setup);
        match change {
            Change::By(d) if self.kind.is_table() && now.fract() != 0.0 => {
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
    /// `bar_rate`, the packers' `bump_stop.gap`, the clicks' damper
    /// coefficient); refused outside its range, off its whole turns, bar
    /// positions or clicks, naming the adjuster, the value and what is
    /// allowed.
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
                let what = match self.kind {
                    Kind::Bar => "whole positions",
                    k if k.is_clicks() => "whole clicks",
                    _ => "whole turns",
                };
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
    /// bar position or click is clamped to its table).
    pub fn write(self, setup: &mut Setup, position: f64) {
        if self.kind.is_clicks() {
            self.write_clicks(axle_of_mut(setup, self.place.axle()), position);
            return;
        }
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
                let rates: Vec<f64> = bar.rates.iter().map(|r| r.si()).collect();
                let rate = table_value(&rates, position - 1.0);
                if let Suspension::Corner(c) = &mut axle.suspension {
                    c.bar_rate = Some(crate::units::Stiffness::new(rate));
                }
            }),
            Kind::BumpClicks | Kind::ReboundClicks | Kind::Clicks => None,
        };
        if self.kind == Kind::Packer
            && let Some(stop) = axle.bump_stop.as_mut()
        {
            stop.gap = crate::units::Length::new(stop.gap.si() - (position - old));
        }
    }

    /// Clicks at `position`: the damper coefficient the map gives there
    /// (interpolated between clicks, clamped to the map), and the damper's
    /// record of its clicks (`clicks.<adjuster>`) where it keeps one and
    /// the position is a whole click.
    fn write_clicks(self, axle: &mut Axle, position: f64) {
        let Some(table) = click_map(axle, self.place).map(|d| d.clicks) else { return };
        let coefficient = crate::units::Damping::new(table_value(&table, position));
        match (&mut axle.suspension, self.place) {
            (Suspension::Corner(c), _) => c.damper = coefficient,
            (Suspension::Decoupled(d), Place::Damper(_, DamperElement::Heave)) => d.heave_damper = coefficient,
            (Suspension::Decoupled(d), _) => d.roll_damper = coefficient,
        }
        let spec = match self.place {
            Place::Damper(_, DamperElement::Heave) => axle.dampers.as_mut().and_then(|d| d.heave.as_mut()),
            Place::Damper(_, DamperElement::Roll) => axle.dampers.as_mut().and_then(|d| d.roll.as_mut()),
            _ => axle.dampers.as_mut().and_then(|d| d.corner.as_mut()),
        };
        if let Some(spec) = spec
            && let Some(map) = &spec.click_map
            && let Some(click) = spec.clicks.as_mut().and_then(|c| c.get_mut(&map.adjuster))
            && position.fract() == 0.0
        {
            *click = position as i64;
        }
    }

    fn position_of(self, axle: &Axle) -> f64 {
        match self.kind {
            Kind::Bar => bar_position(axle),
            k if k.is_clicks() => click_map(axle, self.place).map_or(0.0, |d| table_position(&d.clicks, d.coefficient)),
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
            k if k.is_clicks() => {
                if let Some(d) = click_map(axle, self.place) {
                    let text = format_display(d.coefficient, Dimension::Damping);
                    keys.push((format!("{name}.suspension.{}", d.coefficient_key), toml_edit::Value::from(text)));
                    if let Some(map) = &d.spec.click_map
                        && let Some(click) = d.spec.clicks.as_ref().and_then(|c| c.get(&map.adjuster))
                    {
                        let key = format!("{name}.dampers.{}.clicks.{}", d.element, map.adjuster);
                        keys.push((key, toml_edit::Value::from(*click)));
                    }
                }
            }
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
