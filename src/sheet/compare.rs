//! Two sheets side by side: every row of either, both values and the delta
//! (other minus base, in the printed unit), changed values highlighted.
//! Rows are matched by section, column and key, so setups of different
//! layouts (decoupled against corner springs) still line up where they can;
//! a row only one of them has shows a dash for the other.

use serde::Serialize;

use super::html::{document_start, escape, inline_svg};
use super::md::{cell, heading, label};
use super::model::{Cell, Row, RowUnit, Sheet};
use crate::ride::quantities::{BandStatus, display_value};
use crate::units::{Dimension, round_significant};

/// One compared quantity.
#[derive(Debug, Clone, PartialEq)]
pub struct ComparedRow {
    /// Section key (with `.column` for multi-column sections, as in the CSV).
    pub section: String,
    /// Section title, as printed.
    pub section_title: String,
    /// Column heading (empty for one-column sections).
    pub column: String,
    /// The base sheet's row (key, label, unit).
    pub row: Row,
    /// The base sheet's cell.
    pub base: Cell,
    /// The other sheet's cell (absent when the other sheet has no such row).
    pub other: Cell,
}

impl ComparedRow {
    /// Other minus base in the row's machine unit (SI), when both are numbers.
    pub fn delta_si(&self) -> Option<f64> {
        Some(self.other.si()? - self.base.si()?)
    }

    /// Other minus base in the printed unit, when both are numbers (for
    /// temperatures the difference of the printed values, not of offsets).
    pub fn delta_display(&self) -> Option<f64> {
        let (a, b) = (self.base.si()?, self.other.si()?);
        Some(match self.row.unit {
            RowUnit::Dimension(d) => d.to_display(b) - d.to_display(a),
            _ => b - a,
        })
    }

    /// Whether the two differ as printed.
    pub fn changed(&self) -> bool {
        self.row.display(&self.base).trim_end_matches(" !") != self.row.display(&self.other).trim_end_matches(" !")
    }

    /// The delta as printed: signed, a dash when not numeric, empty when unchanged.
    pub fn delta_text(&self) -> String {
        if !self.changed() {
            return String::new();
        }
        match self.delta_display() {
            Some(d) => {
                let text = display_value(d, Dimension::Ratio, BandStatus::NoTarget);
                if d > 0.0 { format!("+{text}") } else { text }
            }
            None => "-".into(),
        }
    }
}

/// Two sheets compared.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// The reference sheet.
    pub base: Sheet,
    /// The sheet compared with it.
    pub other: Sheet,
    /// Every quantity of either sheet, in the base sheet's order.
    pub rows: Vec<ComparedRow>,
}

/// One CSV/JSON row of a comparison (values SI, as in the sheet's CSV).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlatComparedRow {
    /// Section key (with `.column` for multi-column sections).
    pub section: String,
    /// Row key.
    pub name: String,
    /// The base value; `null` when absent.
    pub base: Option<serde_json::Value>,
    /// The compared value; `null` when absent.
    pub compare: Option<serde_json::Value>,
    /// Compared minus base in `unit`, when both are numbers.
    pub delta: Option<f64>,
    /// Unit of the values (SI symbol, or the row's fixed unit).
    pub unit: String,
}

fn json(cell: &Cell) -> Option<serde_json::Value> {
    match cell {
        Cell::Absent => None,
        Cell::Text(t) => Some(serde_json::Value::String(t.clone())),
        Cell::Number { si, .. } => {
            serde_json::Number::from_f64(round_significant(*si, 12)).map(serde_json::Value::Number)
        }
    }
}

/// Flatten `sheet` to (section key, section title, column heading, row, cell).
fn entries(sheet: &Sheet) -> Vec<(String, String, String, Row, Cell)> {
    let mut out = Vec::new();
    for s in &sheet.sections {
        for row in &s.rows {
            for (i, c) in row.cells.iter().enumerate() {
                let column = if s.columns.len() == 1 { String::new() } else { heading(&s.columns[i]) };
                out.push((s.column_section(i), s.title.clone(), column, row.clone(), c.clone()));
            }
        }
    }
    out
}

/// Compare `other` against `base`.
pub fn compare(base: Sheet, other: Sheet) -> Comparison {
    let a = entries(&base);
    let b = entries(&other);
    let key = |e: &(String, String, String, Row, Cell)| (e.0.clone(), e.3.key.clone());
    let mut rows: Vec<ComparedRow> = a
        .iter()
        .map(|e| {
            let found = b.iter().find(|o| key(o) == key(e)).map_or(Cell::Absent, |o| o.4.clone());
            ComparedRow {
                section: e.0.clone(),
                section_title: e.1.clone(),
                column: e.2.clone(),
                row: e.3.clone(),
                base: e.4.clone(),
                other: found,
            }
        })
        .collect();
    for e in b.iter().filter(|o| !a.iter().any(|x| key(x) == key(o))) {
        // Keep the other sheet's extra rows beside their section where it exists.
        let at = rows.iter().rposition(|r| r.section_title == e.1).map_or(rows.len(), |i| i + 1);
        rows.insert(
            at,
            ComparedRow {
                section: e.0.clone(),
                section_title: e.1.clone(),
                column: e.2.clone(),
                row: e.3.clone(),
                base: Cell::Absent,
                other: e.4.clone(),
            },
        );
    }
    Comparison { base, other, rows }
}

impl Comparison {
    /// Names of the two setups for column headings (car names, or the
    /// files when the names agree).
    pub fn names(&self) -> (String, String) {
        if self.base.car == self.other.car {
            (self.base.source.clone(), self.other.source.clone())
        } else {
            (self.base.car.clone(), self.other.car.clone())
        }
    }

    /// Rows grouped by section title, in order.
    fn groups(&self) -> Vec<(&str, Vec<&ComparedRow>)> {
        let mut out: Vec<(&str, Vec<&ComparedRow>)> = Vec::new();
        for r in &self.rows {
            match out.last_mut() {
                Some((title, rows)) if *title == r.section_title => rows.push(r),
                _ => out.push((&r.section_title, vec![r])),
            }
        }
        out
    }

    /// Every compared quantity as one row (SI values).
    pub fn flat_rows(&self) -> Vec<FlatComparedRow> {
        self.rows
            .iter()
            .map(|r| FlatComparedRow {
                section: r.section.clone(),
                name: r.row.key.clone(),
                base: json(&r.base),
                compare: json(&r.other),
                delta: r.delta_si().map(|d| round_significant(d, 12)),
                unit: r.row.unit.machine_unit().to_string(),
            })
            .collect()
    }

    /// CSV cells of [`Comparison::flat_rows`]: `section,name,base,compare,delta,unit`.
    pub fn csv_rows(&self) -> Vec<Vec<String>> {
        self.rows
            .iter()
            .map(|r| {
                vec![
                    r.section.clone(),
                    r.row.key.clone(),
                    r.row.machine(&r.base),
                    r.row.machine(&r.other),
                    r.delta_si().map_or(String::new(), |d| format!("{}", round_significant(d, 12))),
                    r.row.unit.machine_unit().to_string(),
                ]
            })
            .collect()
    }

    /// The comparison as Markdown; changed values in bold.
    pub fn markdown(&self) -> String {
        let (a, b) = self.names();
        let mut out = format!("# Setup comparison: {} / {}\n\n", cell(&a), cell(&b));
        out.push_str(&format!(
            "Base `{}`, compared `{}`; delta = compared - base, changed values in bold.\n\n",
            self.base.source, self.other.source
        ));
        for (title, rows) in self.groups() {
            out.push_str(&format!(
                "## {title}\n\n| | | {} | {} | delta |\n|---|---|---:|---:|---:|\n",
                cell(&a),
                cell(&b)
            ));
            for r in rows {
                let (x, y) = (cell(&r.row.display(&r.base)), cell(&r.row.display(&r.other)));
                let (x, y, d) = if r.changed() {
                    (format!("**{x}**"), format!("**{y}**"), format!("**{}**", r.delta_text()))
                } else {
                    (x, y, String::new())
                };
                out.push_str(&format!("| {} | {} | {x} | {y} | {d} |\n", cell(&label(&r.row)), r.column));
            }
            out.push('\n');
        }
        out
    }

    /// The comparison as one self-contained HTML file; changed rows highlighted.
    pub fn html(&self) -> String {
        let (a, b) = self.names();
        let mut out = document_start(&format!("Setup comparison: {a} / {b}"));
        out.push_str(&format!("<h1>Setup comparison: {} / {}</h1>\n", escape(&a), escape(&b)));
        out.push_str(&format!(
            "<p class=\"source\">Base {}, compared {}; delta = compared - base, changed values highlighted.</p>\n",
            escape(&self.base.source),
            escape(&self.other.source)
        ));
        for (title, rows) in self.groups() {
            out.push_str(&format!(
                "<h2>{}</h2>\n<table>\n<tr><th class=\"label\"></th><th class=\"label\"></th><th>{}</th><th>{}</th><th>delta</th></tr>\n",
                escape(title),
                escape(&a),
                escape(&b)
            ));
            for r in rows {
                let class = if r.changed() { " class=\"changed\"" } else { "" };
                out.push_str(&format!(
                    "<tr><td class=\"label\">{}</td><td class=\"label\">{}</td><td{class}>{}</td><td{class}>{}</td><td{class}>{}</td></tr>\n",
                    escape(&label(&r.row)),
                    escape(&r.column),
                    escape(&r.row.display(&r.base)),
                    escape(&r.row.display(&r.other)),
                    escape(&r.delta_text())
                ));
            }
            out.push_str("</table>\n");
        }
        out.push_str("<h2>Plots</h2>\n");
        for (name, sheet) in [(&a, &self.base), (&b, &self.other)] {
            for p in &sheet.plots {
                out.push_str(&format!(
                    "<figure id=\"{}-{}\">\n{}\n<figcaption>{}: {}</figcaption>\n</figure>\n",
                    if std::ptr::eq(sheet, &self.base) { "base" } else { "compare" },
                    escape(&p.key),
                    inline_svg(&p.svg),
                    escape(name),
                    escape(&p.caption)
                ));
            }
        }
        out.push_str("</body>\n</html>\n");
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sheet::model::Section;

    fn sheet(temperature_c: f64, name: &str) -> Sheet {
        let mut s = Section::new("header", "Header", &["value"]);
        s.push(Row::new(
            "track_temperature",
            "track temperature",
            RowUnit::Dimension(Dimension::Temperature),
            vec![Cell::number(temperature_c + 273.15)],
        ));
        s.push(Row::new("driver", "driver", RowUnit::Text, vec![Cell::Text(name.into())]));
        Sheet { car: "car".into(), source: name.into(), sections: vec![s], plots: vec![] }
    }

    /// 26 degC against 30 degC is a +4 (degC or K) difference, not the
    /// offset-converted 4 K - 273.15; text differences show a dash delta.
    #[test]
    fn deltas_in_printed_units() {
        let c = compare(sheet(26.0, "a"), sheet(30.0, "b"));
        assert_eq!(c.rows.len(), 2);
        assert!((c.rows[0].delta_display().unwrap() - 4.0).abs() < 1e-9);
        assert!((c.rows[0].delta_si().unwrap() - 4.0).abs() < 1e-9);
        assert_eq!(c.rows[0].delta_text(), "+4.000");
        assert!(c.rows[1].changed());
        assert_eq!(c.rows[1].delta_text(), "-");
        let same = compare(sheet(26.0, "a"), sheet(26.0, "a"));
        assert!(same.rows.iter().all(|r| !r.changed() && r.delta_text().is_empty()));
    }
}
