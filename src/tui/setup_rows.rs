//! The Setup tab's rows, derived from the setup itself: the [`Setup`] is
//! serialized (quantities come out as strings in their display unit,
//! `"20 N/mm"`, ratios as plain numbers) and the resulting tree is walked in
//! the model's field order. No list of fields is kept here, so a field added
//! to the model appears in the tab without touching the TUI.
//!
//! Edits go back through [`SetupDocument::set`], so a value typed in the
//! TUI is validated exactly like one read from a file.

use toml_edit::{DocumentMut, Item, TableLike, Value};

use crate::setup::{Setup, SetupDocument, SetupError};
use crate::units::{self, Dimension, round_significant};

/// A leaf value of the setup.
#[derive(Debug, Clone, PartialEq)]
pub enum RowValue {
    /// A physical quantity in SI with its dimension.
    Quantity { si: f64, dimension: Dimension },
    /// Free text (car name, description).
    Text(String),
}

/// One row of the Setup tab: a section header or an editable value.
#[derive(Debug, Clone, PartialEq)]
pub struct SetupRow {
    /// Dotted path in the setup file, e.g. `front.suspension.decoupled.heave_spring`.
    pub path: String,
    /// Element of a band (`[min, max]`), if this row is one.
    pub index: Option<usize>,
    /// Nesting depth (0 for top-level sections).
    pub depth: usize,
    /// Key name, or `min`/`max` for band elements.
    pub label: String,
    /// The value; `None` for a section header.
    pub value: Option<RowValue>,
}

impl SetupRow {
    /// Path with the band element, for display and matching: `targets.lltd_front[1]`.
    pub fn id(&self) -> String {
        match self.index {
            Some(i) => format!("{}[{i}]", self.path),
            None => self.path.clone(),
        }
    }

    /// Dimension of a quantity row.
    pub fn dimension(&self) -> Option<Dimension> {
        match self.value {
            Some(RowValue::Quantity { dimension, .. }) => Some(dimension),
            _ => None,
        }
    }

    /// SI value of a quantity row.
    pub fn si(&self) -> Option<f64> {
        match self.value {
            Some(RowValue::Quantity { si, .. }) => Some(si),
            _ => None,
        }
    }
}

/// True when `row`'s id contains `filter`, ignoring case (the `/` filter).
pub fn matches(row: &SetupRow, filter: &str) -> bool {
    row.id().to_lowercase().contains(&filter.to_lowercase())
}

/// The value of a row as shown and typed: `"20 N/mm"`, `"0.5"`, text.
pub fn value_text(row: &SetupRow) -> String {
    match &row.value {
        Some(RowValue::Quantity { si, dimension }) => {
            let (number, unit) = number_and_unit(*si, *dimension);
            if unit.is_empty() { number } else { format!("{number} {unit}") }
        }
        Some(RowValue::Text(t)) => t.clone(),
        None => String::new(),
    }
}

/// A quantity's number in its display unit (10 significant digits) and the unit.
pub fn number_and_unit(si: f64, dimension: Dimension) -> (String, &'static str) {
    (units::display_number(si, dimension), dimension.display_unit())
}

/// Every section and value of `setup`, in the model's field order.
pub fn setup_rows(setup: &Setup) -> Vec<SetupRow> {
    // Serializing a validated model cannot fail (no maps with non-string
    // keys, no bare values at the top); an empty list would only hide rows.
    let text = toml::to_string(setup).unwrap_or_default();
    let doc: DocumentMut = text.parse().unwrap_or_default();
    let mut rows = Vec::new();
    walk(doc.as_table(), "", 0, &mut rows);
    rows
}

fn walk(table: &dyn TableLike, prefix: &str, depth: usize, rows: &mut Vec<SetupRow>) {
    for (key, item) in table.iter() {
        let path = if prefix.is_empty() { key.to_string() } else { format!("{prefix}.{key}") };
        let header = |rows: &mut Vec<SetupRow>| {
            rows.push(SetupRow { path: path.clone(), index: None, depth, label: key.to_string(), value: None })
        };
        if let Some(sub) = item.as_table_like() {
            header(rows);
            walk(sub, &path, depth + 1, rows);
        } else if let Some(array) = item.as_array() {
            header(rows);
            for (i, element) in array.iter().enumerate() {
                // Two-element arrays are bands `[min, max]` (an adjuster's
                // `range` too), except the per-side values `[left, right]`:
                // the setup sheet's (`*.sheet.*`) and an adjuster's `position`.
                let sides = prefix.ends_with(".sheet") || (prefix.contains(".adjusters.") && key == "position");
                let label = match (array.len(), i, sides) {
                    (2, 0, false) => "min".to_string(),
                    (2, 1, false) => "max".to_string(),
                    (2, 0, true) => "left".to_string(),
                    (2, 1, true) => "right".to_string(),
                    (3, i, _) => ["x", "y", "z"][i].to_string(),
                    _ => format!("[{i}]"),
                };
                rows.push(SetupRow {
                    path: path.clone(),
                    index: Some(i),
                    depth: depth + 1,
                    label,
                    value: leaf(element),
                });
            }
        } else if let Item::Value(v) = item {
            rows.push(SetupRow { path, index: None, depth, label: key.to_string(), value: leaf(v) });
        }
    }
}

/// A serialized leaf: `"20 N/mm"` -> 20000 N/m stiffness, `0.5` -> ratio.
fn leaf(value: &Value) -> Option<RowValue> {
    match value {
        Value::Float(f) => Some(RowValue::Quantity { si: *f.value(), dimension: Dimension::Ratio }),
        Value::Integer(i) => Some(RowValue::Quantity { si: *i.value() as f64, dimension: Dimension::Ratio }),
        Value::String(s) => Some(quantity_of(s.value()).unwrap_or_else(|| RowValue::Text(s.value().clone()))),
        other => Some(RowValue::Text(other.to_string().trim().to_string())),
    }
}

/// Read `"20 N/mm"` as written by the model's serializer ([`units::parse_display`]).
fn quantity_of(text: &str) -> Option<RowValue> {
    units::parse_display(text).map(|(si, dimension)| RowValue::Quantity { si, dimension })
}

/// Read what the user typed for a field of `dimension`: a number with or
/// without a unit; without one it is in the field's display unit.
pub fn parse_typed(text: &str, dimension: Dimension) -> Result<f64, String> {
    let result = if dimension.display_unit().is_empty() {
        units::parse(text, dimension)
    } else {
        units::parse_with_default_unit(text, dimension, dimension.display_unit())
    };
    result.map_err(|e| e.to_string())
}

/// For a refused edit of a percentage field typed as a bare fraction-looking
/// number (`0.45`): the reminder that the number was read in % (the unit
/// shown beside the field), so 0.45 is 0.45 % and 45 is 45 %. Empty
/// otherwise.
pub fn percent_hint(text: &str, dimension: Dimension) -> String {
    let bare = units::split_number(text).ok().filter(|(_, unit)| unit.is_empty()).map(|(n, _)| n);
    match bare {
        Some(n) if dimension == Dimension::Fraction && n > 0.0 && n <= 1.0 => {
            let percent = units::round_significant(n * 100.0, 10);
            format!("; {n} in this field is {n} % (the unit shown): type {percent} for {percent} %")
        }
        _ => String::new(),
    }
}

/// The TOML value a quantity is written as: a plain number for a ratio,
/// else a string in the display unit.
fn toml_value(si: f64, dimension: Dimension) -> Value {
    if dimension == Dimension::Ratio {
        Value::from(round_significant(si, 10))
    } else {
        Value::from(units::format_display(si, dimension))
    }
}

/// Set `row` of `doc` to the SI value `si`; band elements rewrite their
/// band with the other element kept. On error the document is unchanged.
pub fn set_row(doc: &mut SetupDocument, rows: &[SetupRow], row: &SetupRow, si: f64) -> Result<(), String> {
    let Some(dimension) = row.dimension() else { return Err(format!("{} is not a quantity", row.id())) };
    let result = match row.index {
        None => doc.set_quantity(&row.path, si, dimension),
        Some(index) => {
            let mut array = toml_edit::Array::new();
            for r in rows.iter().filter(|r| r.path == row.path && r.index.is_some()) {
                let value = if r.index == Some(index) { si } else { r.si().unwrap_or(f64::NAN) };
                array.push(toml_value(value, dimension));
            }
            doc.set(&row.path, Value::Array(array))
        }
    };
    result.map_err(|e| edit_message(&e))
}

/// Set a text row of `doc` to `text`.
pub fn set_text(doc: &mut SetupDocument, row: &SetupRow, text: &str) -> Result<(), String> {
    doc.set(&row.path, Value::from(text)).map_err(|e| edit_message(&e))
}

/// The reason an edit was refused, without the file prefix (the TUI shows
/// it next to the field).
pub fn edit_message(e: &SetupError) -> String {
    match e {
        SetupError::Invalid(errors) => {
            errors.iter().map(|f| format!("{} = {}: {}", f.field, f.value, f.reason)).collect::<Vec<_>>().join("; ")
        }
        other => other.to_string(),
    }
}

/// Nudge step for a value shown as `display` in its display unit: the
/// 1-2-5 step nearest (in ratio) to 2 % of the value; for a zero value,
/// 1 display unit (0.01 for a ratio).
pub fn nudge_step(display: f64, dimension: Dimension) -> f64 {
    let target = 0.02 * display.abs();
    if target == 0.0 || !target.is_finite() {
        return if dimension == Dimension::Ratio { 0.01 } else { 1.0 };
    }
    let decade = 10f64.powf(target.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * decade)
        .min_by(|a, b| (a / target).ln().abs().total_cmp(&(b / target).ln().abs()))
        .unwrap_or(decade)
}

/// The SI value one step up (`direction` +1) or down (-1) from `si`,
/// landing on a multiple of the step in display units.
pub fn nudged(si: f64, dimension: Dimension, direction: f64) -> f64 {
    let display = dimension.to_display(si);
    let step = nudge_step(display, dimension);
    let next = round_significant(((display + direction * step) / step).round() * step, 10);
    let unit = dimension.display_unit();
    if unit.is_empty() { next } else { dimension.to_si(next, unit).unwrap_or(si) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::{EMBEDDED_DEFAULT, parse_embedded_default, parse_setup};

    #[test]
    fn rows_cover_every_serialized_leaf_with_its_dimension() {
        let setup = parse_embedded_default().unwrap();
        let rows = setup_rows(&setup);
        let find = |id: &str| rows.iter().find(|r| r.id() == id).unwrap_or_else(|| panic!("no row {id}"));
        let heave = find("front.suspension.decoupled.heave_spring");
        assert_eq!(heave.value, Some(RowValue::Quantity { si: 20_000.0, dimension: Dimension::Stiffness }));
        assert_eq!(find("front.suspension.decoupled.heave_motion_ratio").dimension(), Some(Dimension::Ratio));
        assert_eq!(find("mass.front_distribution").dimension(), Some(Dimension::Fraction));
        assert!((find("mass.front_distribution").si().unwrap() - 0.45).abs() < 1e-12);
        assert_eq!(find("mass.pitch_inertia").dimension(), Some(Dimension::Inertia));
        assert_eq!(find("targets.lltd_front[1]").label, "max");
        let club = parse_setup(&std::fs::read_to_string("setups/club_single_seater.toml").unwrap(), "club").unwrap();
        let club_rows = setup_rows(&club);
        let side = |id: &str| club_rows.iter().find(|r| r.id() == id).map(|r| r.label.clone());
        assert_eq!(side("rear.sheet.corner_weight[1]").as_deref(), Some("right"));
        assert_eq!(side("rear.sheet.cold_pressure[0]").as_deref(), Some("left"));
        assert_eq!(side("front.adjusters.pushrod.position[1]").as_deref(), Some("right"));
        assert_eq!(find("car.name").value, Some(RowValue::Text("FSAE 2022 (thesis Table 3.1)".into())));
        // Model field order, not alphabetical: car before mass before geometry.
        let pos = |id: &str| rows.iter().position(|r| r.id() == id).unwrap();
        assert!(pos("car") < pos("mass") && pos("mass") < pos("geometry") && pos("front") < pos("rear"));
        // Every value line of the file has a row (the file sets no optional
        // field the model would drop): count the `key = value` lines of the
        // file against value rows, counting a band as its two elements and
        // a point as its three coordinates and an inline table as its entries.
        let value_rows = rows.iter().filter(|r| r.value.is_some()).count();
        let file_values: usize = EMBEDDED_DEFAULT
            .lines()
            .filter(|l| !l.trim_start().starts_with('#') && l.contains(" = "))
            .map(|l| {
                if l.contains('{') {
                    l.matches(" = ").count() - 1
                } else if l.contains('[') {
                    l.split('#').next().unwrap_or("").matches(',').count() + 1
                } else {
                    1
                }
            })
            .sum();
        assert_eq!(value_rows, file_values);
    }

    #[test]
    fn typed_values_take_the_display_unit_by_default() {
        assert_eq!(parse_typed("25", Dimension::Stiffness).unwrap(), 25_000.0);
        assert_eq!(parse_typed("25 N/mm", Dimension::Stiffness).unwrap(), 25_000.0);
        // 1 lbf/in = 4.4482216152605 N / 0.0254 m = 175.126835... N/m.
        assert!((parse_typed("1 lbf/in", Dimension::Stiffness).unwrap() - 175.126_835_246_476_4).abs() < 1e-9);
        assert!((parse_typed("45", Dimension::Fraction).unwrap() - 0.45).abs() < 1e-15);
        assert_eq!(parse_typed("0.6", Dimension::Ratio).unwrap(), 0.6);
        assert!(parse_typed("25 kg", Dimension::Stiffness).unwrap_err().contains("mass"));
    }

    #[test]
    fn nudge_steps_follow_1_2_5_near_two_percent() {
        for (value, step) in [(20.0, 0.5), (100.0, 2.0), (45.0, 1.0), (0.5, 0.01), (503.2, 10.0), (1530.0, 20.0)] {
            assert!((nudge_step(value, Dimension::Stiffness) - step).abs() < 1e-12, "{value}: {step}");
        }
        assert_eq!(nudged(20_000.0, Dimension::Stiffness, 1.0), 20_500.0);
        assert_eq!(nudged(20_000.0, Dimension::Stiffness, -1.0), 19_500.0);
        assert_eq!(nudged(0.5, Dimension::Ratio, 1.0), 0.51);
    }
}
