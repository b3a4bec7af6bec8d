//! Physical checks a setup must pass beyond its units and keys: positive
//! masses and rates, unsprung less than total, distributions within 0..1,
//! bands with min < max, roll centres below the sprung CG; ranges of the
//! optional handling sections (alignment, steering, aero, anti-geometry);
//! spring catalogues and click maps well formed; the setup's own road.

use super::model::{Axle, AxleDampers, Band, ClickMapSpec, DamperSpec, Hardpoints, Point, Setup, Suspension};
use crate::units::{Dim, format_display};

/// A field that fails a physical check.
#[derive(Debug, Clone, PartialEq)]
pub struct Violation {
    /// Dotted path of the field.
    pub field: String,
    /// The value in engineering units (used when the file has no raw text
    /// for it, e.g. a derived quantity).
    pub value: String,
    /// What is allowed.
    pub reason: String,
}

struct Checker {
    found: Vec<Violation>,
}

impl Checker {
    fn fail(&mut self, field: &str, value: String, reason: impl Into<String>) {
        self.found.push(Violation { field: field.to_string(), value, reason: reason.into() });
    }

    fn positive<D: Dim>(&mut self, field: &str, q: crate::units::Quantity<D>) {
        if q.si() <= 0.0 {
            self.fail(field, q.to_string(), "must be greater than zero");
        }
    }

    fn non_negative<D: Dim>(&mut self, field: &str, q: crate::units::Quantity<D>) {
        if q.si() < 0.0 {
            self.fail(field, q.to_string(), "must not be negative");
        }
    }

    fn fraction<D: Dim>(&mut self, field: &str, q: crate::units::Quantity<D>) {
        if q.si() <= 0.0 || q.si() >= 1.0 {
            self.fail(field, q.to_string(), "must lie strictly between 0 % and 100 %");
        }
    }

    fn within<D: Dim>(&mut self, field: &str, q: crate::units::Quantity<D>, min: f64, max: f64, allowed: &str) {
        if !(q.si() >= min && q.si() <= max) {
            self.fail(field, q.to_string(), format!("must lie between {allowed}"));
        }
    }

    fn motion_ratio(&mut self, field: &str, q: crate::units::Ratio) {
        if !(q.si() > 0.05 && q.si() < 20.0) {
            self.fail(
                field,
                q.to_string(),
                "a motion ratio must lie between 0.05 and 20 (wheel travel per spring travel)",
            );
        }
    }

    fn band<D: Dim>(&mut self, field: &str, band: &Option<Band<D>>) {
        if let Some(b) = band
            && b.min.si() > b.max.si()
        {
            self.fail(
                field,
                format!("[{}, {}]", b.min, b.max),
                "the band's first value (min) must not exceed its second (max)",
            );
        }
    }
}

/// All physical violations of `setup` (empty when it is usable).
pub fn validate(setup: &Setup) -> Vec<Violation> {
    let mut c = Checker { found: Vec::new() };
    let m = &setup.mass;
    c.positive("mass.total", m.total);
    c.fraction("mass.front_distribution", m.front_distribution);
    c.positive("mass.cg_height", m.cg_height);
    c.positive("mass.pitch_inertia", m.pitch_inertia);
    c.positive("mass.roll_inertia", m.roll_inertia);
    c.positive("mass.yaw_inertia", m.yaw_inertia);
    c.positive("geometry.wheelbase", setup.geometry.wheelbase);

    match m.unsprung.per_axle(m.total.si(), m.front_distribution.si()) {
        Err(reason) => c.fail("mass.unsprung", String::new(), reason),
        Ok((front, rear)) => {
            let total = m.total.si();
            if let Some(sd) = m.unsprung.sprung_front_distribution {
                c.fraction("mass.unsprung.sprung_front_distribution", sd);
            }
            let field = if m.unsprung.total.is_some() { "mass.unsprung.total" } else { "mass.unsprung" };
            if front + rear >= total {
                c.fail(
                    field,
                    format_display(front + rear, crate::units::Dimension::Mass),
                    "unsprung mass must be less than the total mass",
                );
            } else if front <= 0.0 || rear <= 0.0 {
                c.fail(
                    field,
                    format!("front {:.2} kg, rear {:.2} kg", front, rear),
                    "each axle's unsprung mass must be positive (check the total and sprung distributions)",
                );
            }
        }
    }

    for (key, d) in setup.carried_masses() {
        c.non_negative(&format!("{key}.mass"), d.mass);
        c.positive(&format!("{key}.cg_height"), d.cg_height);
        let x = d.x_from_front_axle.si();
        if x < 0.0 || x > setup.geometry.wheelbase.si() {
            c.fail(
                &format!("{key}.x_from_front_axle"),
                d.x_from_front_axle.to_string(),
                "must lie between the axles (0 to the wheelbase)",
            );
        }
    }

    for (name, axle) in [("front", &setup.front), ("rear", &setup.rear)] {
        check_axle(&mut c, name, axle, m.cg_height.si());
    }

    let t = &setup.targets;
    c.band("targets.ride_frequency_front", &t.ride_frequency_front);
    c.band("targets.ride_frequency_rear", &t.ride_frequency_rear);
    c.band("targets.frequency_ratio", &t.frequency_ratio);
    c.band("targets.damping_ratio", &t.damping_ratio);
    c.band("targets.roll_gradient", &t.roll_gradient);
    c.band("targets.lltd_front", &t.lltd_front);
    check_handling(&mut c, setup);
    check_sheet(&mut c, setup);
    if let Some(road) = &setup.scenario {
        // The setup's road has no file-level speed to fall back on.
        for e in road.check(None) {
            c.fail(&format!("scenario.{}", e.key), e.value, e.reason);
        }
    }
    check_text_words(&mut c, setup);
    // A value far past anything a vehicle has comes first, as the probable
    // cause of the others (a field already refused is not named twice).
    let mut found: Vec<Violation> = super::plausibility::impossible_values(setup)
        .into_iter()
        .filter(|i| !c.found.iter().any(|v| v.field == i.field))
        .collect();
    found.append(&mut c.found);
    found
}

/// Free text (names, tyre sets, notes) holding `NaN`, `inf` or `infinity`
/// as a word: every command's output is checked for numbers that are not
/// finite (`cli::finite_guard`), and such a word in a sheet's text cell
/// reads as one (the fuzz harness's `tyre_set = "set NaN"` stopped the
/// sheet with an internal error). Refused here, naming the field.
fn check_text_words(c: &mut Checker, setup: &Setup) {
    fn walk(node: &toml::Value, path: &str, c: &mut Checker) {
        match node {
            toml::Value::Table(t) => {
                for (key, value) in t {
                    walk(value, &if path.is_empty() { key.clone() } else { format!("{path}.{key}") }, c);
                }
            }
            toml::Value::Array(items) => {
                for (i, item) in items.iter().enumerate() {
                    walk(item, &format!("{path}[{i}]"), c);
                }
            }
            toml::Value::String(text)
                if crate::units::parse_display(text).is_none()
                    && crate::number_text::has_non_finite_word(text.as_bytes()) =>
            {
                c.fail(
                    path,
                    format!("{text:?}"),
                    "text may not hold NaN, inf or infinity as a word: outputs refuse what reads as a number \
                     that is not finite; write it otherwise (\"n/a\", \"infinite\")",
                );
            }
            _ => {}
        }
    }
    if let Ok(tree) = toml::Value::try_from(setup) {
        walk(&tree, "", c);
    }
}

/// Checks of the optional handling sections: alignment, steering, aero,
/// anti-geometry and tyre file names.
fn check_handling(c: &mut Checker, setup: &Setup) {
    let deg = std::f64::consts::PI / 180.0;
    for (name, axle) in [("front", &setup.front), ("rear", &setup.rear)] {
        if let Some(file) = &axle.tyre_file
            && !file.to_ascii_lowercase().ends_with(".tir")
        {
            c.fail(&format!("{name}.tyre_file"), format!("{file:?}"), "must name a .tir property file");
        }
        if let Some(a) = &axle.alignment {
            let f = |key: &str| format!("{name}.alignment.{key}");
            c.within(&f("static_camber"), a.static_camber, -10.0 * deg, 10.0 * deg, "-10 deg to +10 deg");
            c.within(&f("camber_gain_roll"), a.camber_gain_roll, -3.0, 3.0, "-3 to +3 deg/deg");
            c.within(&f("camber_gain_steer"), a.camber_gain_steer, -1.0, 1.0, "-1 to +1 deg/deg");
            c.within(&f("toe"), a.toe, -5.0 * deg, 5.0 * deg, "-5 deg to +5 deg");
        }
    }
    if let Some(s) = &setup.steering {
        c.within("steering.ratio", s.ratio, 1.0, 40.0, "1 to 40 (steering-wheel angle per road-wheel angle)");
        c.within("steering.ackermann", s.ackermann, -1.0, 2.0, "-100 % (anti) to 200 %");
    }
    if let Some(a) = &setup.aero {
        c.within("aero.cla", a.cla, 0.0, 20.0, "0 to 20 m^2 (lift coefficient times area, downforce positive)");
        c.within("aero.front_balance", a.front_balance, 0.0, 1.0, "0 % to 100 %");
        if let Some(rho) = a.air_density {
            c.within("aero.air_density", rho, 0.5, 1.6, "0.5 to 1.6 kg/m^3");
        }
    }
    if let Some(g) = &setup.anti_geometry {
        c.non_negative("anti_geometry.front_ic_height", g.front_ic_height);
        c.positive("anti_geometry.front_ic_length", g.front_ic_length);
        c.non_negative("anti_geometry.rear_ic_height", g.rear_ic_height);
        c.positive("anti_geometry.rear_ic_length", g.rear_ic_length);
        c.within("anti_geometry.brake_front_share", g.brake_front_share, 0.0, 1.0, "0 % to 100 %");
        c.within("anti_geometry.drive_front_share", g.drive_front_share, 0.0, 1.0, "0 % to 100 %");
    }
}

/// Ranges of the optional setup-sheet fields.
fn check_sheet(c: &mut Checker, setup: &Setup) {
    let deg = std::f64::consts::PI / 180.0;
    if let Some(s) = &setup.sheet {
        if let Some(t) = s.track_temperature {
            c.within("sheet.track_temperature", t, 233.15, 363.15, "-40 degC and 90 degC");
        }
        if let Some(b) = s.brake_bias {
            c.within("sheet.brake_bias", b, 0.0, 1.0, "0 % and 100 % (front share of the brake force)");
        }
    }
    for (name, axle) in [("front", &setup.front), ("rear", &setup.rear)] {
        let Some(s) = &axle.sheet else { continue };
        let f = |key: &str| format!("{name}.sheet.{key}");
        for (key, pressure) in [("cold_pressure", s.cold_pressure), ("hot_pressure", s.hot_pressure)] {
            for q in pressure.iter().flat_map(|p| [p.left, p.right]) {
                c.within(&f(key), q, 0.0, 1.0e6, "0 and 1000 kPa (gauge)");
            }
        }
        if let Some(h) = s.ride_height {
            for q in [h.left, h.right] {
                c.within(&f("ride_height"), q, 0.0, 0.5, "0 and 500 mm");
            }
        }
        if let Some(w) = s.corner_weight {
            for q in [w.left, w.right] {
                c.positive(&f("corner_weight"), q);
            }
        }
        if let Some(p) = s.spring_preload {
            for q in [p.left, p.right] {
                c.within(&f("spring_preload"), q, -0.1, 0.1, "-100 mm and +100 mm");
            }
        }
        if let Some(a) = s.caster {
            c.within(&f("caster"), a, -10.0 * deg, 20.0 * deg, "-10 deg and +20 deg");
        }
    }
}

/// `[axle.tyre_scaling]`: known `L*` factors, each a positive finite multiplier.
fn check_tyre_scaling(c: &mut Checker, name: &str, axle: &Axle) {
    for (key, factor) in axle.tyre_scaling.iter().flatten() {
        let field = format!("{name}.tyre_scaling.{key}");
        if !crate::tyre::Coefficients::scaling_keys().any(|k| k.eq_ignore_ascii_case(key)) {
            let known: Vec<String> = crate::tyre::Coefficients::scaling_keys().map(str::to_ascii_lowercase).collect();
            c.fail(&field, key.clone(), format!("is not a Magic Formula scaling factor; known: {}", known.join(", ")));
        } else if !(factor.si().is_finite() && factor.si() > 0.0) {
            c.fail(&field, factor.to_string(), "a tyre scaling factor must be a positive finite number");
        }
    }
}

fn check_axle(c: &mut Checker, name: &str, axle: &Axle, cg_height: f64) {
    check_tyre_scaling(c, name, axle);
    let f = |key: &str| format!("{name}.{key}");
    c.positive(&f("track"), axle.track);
    c.positive(&f("unsprung_cg_height"), axle.unsprung_cg_height);
    c.positive(&f("tyre_rate"), axle.tyre_rate);
    if axle.roll_centre_height.si() >= cg_height {
        c.fail(
            &f("roll_centre_height"),
            axle.roll_centre_height.to_string(),
            "must lie below the CG height (a roll centre above the CG reverses the roll moment)",
        );
    }
    match (axle.tyre_damping_ratio, axle.tyre_damping) {
        (Some(_), Some(_)) => {
            c.fail(&f("tyre_damping"), String::new(), "give tyre_damping or tyre_damping_ratio, not both")
        }
        (Some(r), None) => c.non_negative(&f("tyre_damping_ratio"), r),
        (None, Some(d)) => c.non_negative(&f("tyre_damping"), d),
        (None, None) => {}
    }
    match &axle.suspension {
        Suspension::Decoupled(d) => {
            let g = |key: &str| format!("{name}.suspension.decoupled.{key}");
            c.positive(&g("heave_spring"), d.heave_spring);
            c.positive(&g("roll_spring"), d.roll_spring);
            c.motion_ratio(&g("heave_motion_ratio"), d.heave_motion_ratio);
            c.motion_ratio(&g("roll_motion_ratio"), d.roll_motion_ratio);
            c.non_negative(&g("heave_damper"), d.heave_damper);
            c.non_negative(&g("roll_damper"), d.roll_damper);
        }
        Suspension::Corner(s) => {
            let g = |key: &str| format!("{name}.suspension.corner.{key}");
            c.positive(&g("spring"), s.spring);
            c.motion_ratio(&g("motion_ratio"), s.motion_ratio);
            c.non_negative(&g("damper"), s.damper);
            if let Some(mr) = s.damper_motion_ratio {
                c.motion_ratio(&g("damper_motion_ratio"), mr);
            }
            match (s.bar_rate, s.bar_motion_ratio) {
                (Some(rate), Some(mr)) => {
                    c.non_negative(&g("bar_rate"), rate);
                    c.motion_ratio(&g("bar_motion_ratio"), mr);
                }
                (Some(_), None) => {
                    c.fail(&g("bar_motion_ratio"), "(missing)".into(), "required when bar_rate is given")
                }
                (None, Some(_)) => {
                    c.fail(&g("bar_rate"), "(missing)".into(), "required when bar_motion_ratio is given")
                }
                (None, None) => {}
            }
        }
    }
    if let Some(travel) = axle.available_travel {
        c.positive(&f("available_travel"), travel);
    }
    for (key, value, reason) in axle.spring_catalogue.iter().flat_map(|s| s.problems()) {
        c.fail(&f(&format!("spring_catalogue.{key}")), value, reason);
    }
    if let Some(stop) = &axle.bump_stop {
        c.non_negative(&f("bump_stop.gap"), stop.gap);
        c.positive(&f("bump_stop.rate"), stop.rate);
    }
    if let Some(dampers) = &axle.dampers {
        check_dampers(c, name, axle, dampers);
    }
    if let Some(h) = &axle.hardpoints {
        check_hardpoints(c, name, axle, h);
    }
    check_adjusters(c, name, axle);
}

/// `[axle.pad]` and `[axle.adjusters]`: ranges ordered and holding the
/// position, pitches positive, whole turns whole, the adjusters that move
/// the linkage only with hardpoints, the bar's rate at its position equal to
/// `bar_rate`, one perch value on a decoupled axle and the perch agreeing
/// with the sheet's `spring_preload` (`docs/statics.md`).
fn check_adjusters(c: &mut Checker, name: &str, axle: &Axle) {
    if let Some(pad) = &axle.pad {
        if let Some(h) = pad.design_ride_height {
            c.within(&format!("{name}.pad.design_ride_height"), h, 0.0, 0.5, "0 and 500 mm");
        }
        if let Some(l) = pad.spring_free_length {
            c.within(&format!("{name}.pad.spring_free_length"), l, 1e-3, 2.0, "1 mm and 2 m");
        }
    }
    let Some(a) = &axle.adjusters else { return };
    let f = |key: &str| format!("{name}.adjusters.{key}");
    let lengths = [("perch", a.perch.as_ref()), ("pushrod", a.pushrod.as_ref()), ("toe_link", a.toe_link.as_ref())];
    for (key, adjuster) in lengths.into_iter().chain([("packer", a.packer.as_ref())]) {
        let Some(adj) = adjuster else { continue };
        check_length_adjuster(c, &f(key), adj.position, adj.range, adj.pitch, adj.whole_turns);
    }
    if let Some(s) = &a.camber_shim {
        check_length_adjuster(c, &f("camber_shim"), s.position, s.range, None, false);
    }
    let needs_hardpoints = [("pushrod", a.pushrod.is_some()), ("toe_link", a.toe_link.is_some())];
    for (key, given) in needs_hardpoints.into_iter().chain([("camber_shim", a.camber_shim.is_some())]) {
        if given && axle.hardpoints.is_none() {
            c.fail(&f(key), String::new(), format!("moves the linkage: needs [{name}.hardpoints]"));
        }
    }
    if let Some(p) = &a.perch {
        if matches!(axle.suspension, Suspension::Decoupled(_)) && p.position.left.si() != p.position.right.si() {
            c.fail(
                &f("perch.position"),
                format!("[{}, {}]", p.position.left, p.position.right),
                "a decoupled axle's perch sets its one heave spring: give one value",
            );
        }
        if let Some(sheet) = axle.sheet.as_ref().and_then(|s| s.spring_preload)
            && (sheet.left.si() != p.position.left.si() || sheet.right.si() != p.position.right.si())
        {
            c.fail(
                &f("perch.position"),
                format!("[{}, {}]", p.position.left, p.position.right),
                format!(
                    "differs from {name}.sheet.spring_preload [{}, {}], the same preload: give one of them",
                    sheet.left, sheet.right
                ),
            );
        }
    }
    if let Some(bar) = &a.bar {
        check_bar(c, &f("bar"), axle, bar);
    }
}

/// One length adjuster: `min <= position <= max` per side, a positive
/// pitch, whole turns only with a pitch and at whole multiples of it.
fn check_length_adjuster(
    c: &mut Checker,
    field: &str,
    position: super::model::PerSide<crate::units::dim::Length>,
    range: [crate::units::Length; 2],
    pitch: Option<crate::units::Length>,
    whole_turns: bool,
) {
    let [min, max] = range;
    if !(min.si().is_finite() && max.si().is_finite() && min.si() <= max.si() && max.si() - min.si() <= 0.2) {
        c.fail(
            &format!("{field}.range"),
            format!("[{min}, {max}]"),
            "must be [min, max] with min <= max, at most 200 mm apart",
        );
        return;
    }
    for q in [position.left, position.right] {
        if !(q.si() >= min.si() && q.si() <= max.si()) {
            c.fail(&format!("{field}.position"), q.to_string(), format!("must lie in the range [{min}, {max}]"));
        }
    }
    match pitch {
        Some(p) if !(p.si() > 0.0 && p.si() <= 0.01) => {
            c.fail(&format!("{field}.pitch"), p.to_string(), "must lie between 0 and 10 mm per turn")
        }
        Some(p) if whole_turns => {
            for q in [position.left, position.right] {
                let turns = q.si() / p.si();
                if (turns - turns.round()).abs() > 1e-6 {
                    c.fail(
                        &format!("{field}.position"),
                        q.to_string(),
                        format!("is {turns} turns of {p}; this adjuster has whole turns only"),
                    );
                }
            }
        }
        None if whole_turns => c.fail(&format!("{field}.whole_turns"), "true".into(), "needs a pitch"),
        _ => {}
    }
}

/// The bar's positions: on a corner axle with a bar, rates positive and
/// strictly monotonic (so a rate reads as one position, or between two).
fn check_bar(c: &mut Checker, field: &str, axle: &Axle, bar: &super::model::BarAdjuster) {
    let Suspension::Corner(s) = &axle.suspension else {
        c.fail(field, String::new(), "bar positions need the corner layout with a bar_rate");
        return;
    };
    if s.bar_rate.is_none() {
        c.fail(field, String::new(), "bar positions need suspension.corner.bar_rate");
    }
    let rates: Vec<f64> = bar.rates.iter().map(|r| r.si()).collect();
    let positive = !rates.is_empty() && rates.iter().all(|r| *r > 0.0 && r.is_finite());
    let rising = rates.windows(2).all(|w| w[1] > w[0]);
    let falling = rates.windows(2).all(|w| w[1] < w[0]);
    if !(positive && (rising || falling)) {
        let shown: Vec<String> = bar.rates.iter().map(|r| r.to_string()).collect();
        c.fail(
            &format!("{field}.rates"),
            format!("[{}]", shown.join(", ")),
            "must list positive rates, strictly increasing or strictly decreasing",
        );
    }
}

/// Hardpoints: the points the layout needs, the left corner on the left,
/// and no link of zero length. (Whether the linkage assembles and moves is
/// the kinematics' report, not a field error.)
fn check_hardpoints(c: &mut Checker, name: &str, axle: &Axle, h: &Hardpoints) {
    let f = |key: &str| format!("{name}.hardpoints.{key}");
    let shown = |p: &Point| format!("[{}, {}, {}]", p[0], p[1], p[2]);
    c.positive(&f("loaded_radius"), h.loaded_radius);
    let lever = [h.drop_link_rocker.is_some(), h.lever_arm.is_some(), h.lever_axis.is_some()];
    let (needs_lever, needs_spring_chassis, layout) = match &axle.suspension {
        Suspension::Decoupled(_) => (true, false, "the decoupled layout's roll element"),
        Suspension::Corner(s) => (s.bar_rate.is_some(), true, "the anti-roll bar"),
    };
    if needs_spring_chassis && h.spring_chassis.is_none() {
        c.fail(&f("spring_chassis"), "(missing)".into(), "required for the corner layout (the spring's chassis end)");
    }
    if !needs_spring_chassis && h.spring_chassis.is_some() {
        c.fail(&f("spring_chassis"), String::new(), "only for the corner layout; the heave element joins the rockers");
    }
    if needs_lever || lever.iter().any(|&g| g) {
        for (key, given) in ["drop_link_rocker", "lever_arm", "lever_axis"].into_iter().zip(lever) {
            if !given {
                let why = if needs_lever {
                    format!("required for {layout} (drop link, lever and its lateral axis)")
                } else {
                    "give drop_link_rocker, lever_arm and lever_axis together".to_string()
                };
                c.fail(&f(key), "(missing)".into(), why);
            }
        }
    }
    let y = |p: &Point| p[1].si();
    if y(&h.wheel_centre) <= 0.0 {
        c.fail(&f("wheel_centre"), shown(&h.wheel_centre), "give the left corner: y must be positive (y left)");
    } else if y(&h.spindle_point) <= y(&h.wheel_centre) {
        c.fail(&f("spindle_point"), shown(&h.spindle_point), "must lie outboard of the wheel centre (larger y)");
    }
    let dist = |a: &Point, b: &Point| (0..3).map(|i| (a[i].si() - b[i].si()).powi(2)).sum::<f64>().sqrt();
    let mut links = vec![
        ("upper_outer", &h.upper_outer, &h.upper_front),
        ("upper_outer", &h.upper_outer, &h.upper_rear),
        ("upper_rear", &h.upper_rear, &h.upper_front),
        ("lower_outer", &h.lower_outer, &h.lower_front),
        ("lower_outer", &h.lower_outer, &h.lower_rear),
        ("lower_rear", &h.lower_rear, &h.lower_front),
        ("upper_outer", &h.upper_outer, &h.lower_outer),
        ("tie_rod_outer", &h.tie_rod_outer, &h.tie_rod_inner),
        ("pushrod_inner", &h.pushrod_inner, &h.pushrod_outer),
        ("rocker_axis", &h.rocker_axis, &h.rocker_pivot),
    ];
    if let (Some(a), Some(b)) = (&h.drop_link_rocker, &h.lever_arm) {
        links.push(("lever_arm", b, a));
    }
    if let Some(s) = &h.spring_chassis {
        links.push(("spring_chassis", s, &h.spring_rocker));
    }
    for (key, a, b) in links {
        if dist(a, b) < 1e-4 {
            c.fail(&f(key), shown(a), "coincides with the point it links to (a link needs a length above 0.1 mm)");
        }
    }
}

/// Damper curves: the right dampers for the layout, and each curve complete
/// and physical.
fn check_dampers(c: &mut Checker, name: &str, axle: &Axle, dampers: &AxleDampers) {
    let decoupled = matches!(axle.suspension, Suspension::Decoupled(_));
    let entries = [
        ("heave", &dampers.heave, decoupled),
        ("roll", &dampers.roll, decoupled),
        ("corner", &dampers.corner, !decoupled),
    ];
    for (key, spec, allowed) in entries {
        let Some(spec) = spec else { continue };
        let path = format!("{name}.dampers.{key}");
        if !allowed {
            let layout = if decoupled { "decoupled: use `heave` and `roll`" } else { "corner: use `corner`" };
            c.fail(&path, String::new(), format!("this axle's layout is {layout}"));
            continue;
        }
        check_damper(c, &path, spec);
    }
}

fn check_damper(c: &mut Checker, path: &str, spec: &DamperSpec) {
    let p = |key: &str| format!("{path}.{key}");
    let slopes = [
        ("ls_bump", spec.ls_bump),
        ("hs_bump", spec.hs_bump),
        ("ls_rebound", spec.ls_rebound),
        ("hs_rebound", spec.hs_rebound),
    ];
    let any_slope = slopes.iter().any(|(_, s)| s.is_some()) || spec.knee_velocity.is_some();
    match (&spec.table, any_slope) {
        (Some(_), true) => {
            c.fail(path, String::new(), "give either the slopes with knee_velocity, or a table, not both")
        }
        (None, false) if spec.click_map.is_some() => {
            // A click map alone: the damper stays the linear coefficient.
            for (key, value) in [
                ("rebound_knee_velocity", spec.rebound_knee_velocity.is_some()),
                ("gas_force", spec.gas_force.is_some()),
            ] {
                if value {
                    c.fail(&p(key), String::new(), "only with the slopes (a click map alone leaves the damper linear)");
                }
            }
        }
        (None, false) => c.fail(
            path,
            String::new(),
            "give ls_bump, hs_bump, ls_rebound, hs_rebound and knee_velocity, or a table \
             (or a click_map alone for the linear damper)",
        ),
        (None, true) => {
            for (key, slope) in slopes {
                match slope {
                    Some(s) => c.non_negative(&p(key), s),
                    None => c.fail(&p(key), "(missing)".into(), "required with the other slopes"),
                }
            }
            match spec.knee_velocity {
                Some(k) => c.positive(&p("knee_velocity"), k),
                None => c.fail(&p("knee_velocity"), "(missing)".into(), "required with the slopes"),
            }
        }
        (Some(t), false) => {
            if spec.rebound_knee_velocity.is_some() {
                c.fail(&p("rebound_knee_velocity"), String::new(), "only with the slopes, not with a table");
            }
            if spec.gas_force.is_some() {
                c.fail(
                    &p("gas_force"),
                    String::new(),
                    "only with the slopes; a measured table already holds the gas force",
                );
            }
            if t.velocity.len() != t.force.len() || t.velocity.len() < 2 {
                c.fail(
                    &p("table"),
                    format!("{} velocities, {} forces", t.velocity.len(), t.force.len()),
                    "needs at least two points and as many forces as velocities",
                );
            } else {
                for i in 1..t.velocity.len() {
                    if t.velocity[i].si() <= t.velocity[i - 1].si() {
                        c.fail(
                            &p("table.velocity"),
                            t.velocity[i].to_string(),
                            format!("entry {} must exceed the one before (velocities strictly increase)", i + 1),
                        );
                    }
                    if t.force[i].si() < t.force[i - 1].si() {
                        c.fail(
                            &p("table.force"),
                            t.force[i].to_string(),
                            format!("entry {} is below the one before (a damper curve must not decrease)", i + 1),
                        );
                    }
                }
            }
        }
    }
    if let Some(k) = spec.rebound_knee_velocity {
        c.positive(&p("rebound_knee_velocity"), k);
    }
    if let Some(g) = spec.gas_force {
        c.non_negative(&p("gas_force"), g);
    }
    for (adjuster, click) in spec.clicks.iter().flatten() {
        if *click < 0 {
            c.fail(
                &p(&format!("clicks.{adjuster}")),
                click.to_string(),
                "clicks count from 0 (fully open or closed, as your damper's manual counts)",
            );
        }
    }
    if let Some(map) = &spec.click_map {
        check_click_map(c, path, spec, map);
    }
}

/// A click map: well formed, and where the damper's `clicks` give its
/// adjuster's position, that click within the map.
fn check_click_map(c: &mut Checker, path: &str, spec: &DamperSpec, map: &ClickMapSpec) {
    let p = |key: &str| format!("{path}.click_map.{key}");
    let problems = map.problems();
    for (key, value, reason) in &problems {
        c.fail(&p(key), value.clone(), reason.clone());
    }
    let last = map.coefficients().len() as i64 - 1;
    if let Some(&click) = spec.clicks.as_ref().and_then(|c| c.get(&map.adjuster))
        && problems.is_empty()
        && click > last
    {
        c.fail(
            &format!("{path}.clicks.{}", map.adjuster),
            click.to_string(),
            format!("lies beyond the click map's last click, {last}"),
        );
    }
}
