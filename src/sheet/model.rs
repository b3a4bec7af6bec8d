//! The content of a setup sheet, independent of its format: sections of
//! rows, each row one quantity (or text) with a value per column (`FL FR RL
//! RR`, `front rear`, or one `value`). Values are SI; the renderers convert
//! to engineering units (Markdown, HTML) or keep SI (CSV, JSON).

use serde::Serialize;

use crate::ride::quantities::{BandStatus, display_value};
use crate::units::{Dimension, round_significant};

/// What a cell holds.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// A number [SI unit of the row's dimension, or the row's own unit].
    Number {
        /// The value [SI unit of the row's dimension, or the row's own unit].
        si: f64,
        /// Where it stands against the setup's target band.
        status: BandStatus,
    },
    /// Text as written in the setup (names, compounds, settings).
    Text(String),
    /// Not given in the setup, or not computable: shown as a dash.
    Absent,
}

impl Cell {
    /// A number without a target band [SI].
    pub fn number(si: f64) -> Cell {
        Cell::Number { si, status: BandStatus::NoTarget }
    }

    /// A number, or a dash when absent [SI].
    pub fn optional(si: Option<f64>) -> Cell {
        si.map_or(Cell::Absent, Cell::number)
    }

    /// Text, or a dash when absent.
    pub fn text(text: Option<&str>) -> Cell {
        text.map_or(Cell::Absent, |t| Cell::Text(t.to_string()))
    }

    /// The SI number, if the cell holds one.
    pub fn si(&self) -> Option<f64> {
        match self {
            Cell::Number { si, .. } => Some(*si),
            _ => None,
        }
    }
}

/// How a row's numbers are shown.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RowUnit {
    /// A physical dimension: SI in CSV/JSON, its display unit on paper.
    Dimension(Dimension),
    /// A fixed unit the value is already in everywhere (e.g. `deg/g`, `click`).
    Fixed(&'static str),
    /// Text rows.
    Text,
}

impl RowUnit {
    /// Unit of the CSV/JSON value.
    pub fn machine_unit(self) -> &'static str {
        match self {
            RowUnit::Dimension(d) => d.si_unit(),
            RowUnit::Fixed(u) => u,
            RowUnit::Text => "",
        }
    }

    /// Unit shown on the printed sheet.
    pub fn display_unit(self) -> &'static str {
        match self {
            RowUnit::Dimension(d) => d.display_unit(),
            RowUnit::Fixed(u) => u,
            RowUnit::Text => "",
        }
    }
}

/// One quantity of a section.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// snake_case key (the CSV `name`).
    pub key: String,
    /// Human label without unit.
    pub label: String,
    /// Dimension or fixed unit of the row's numbers.
    pub unit: RowUnit,
    /// One cell per column of the section.
    pub cells: Vec<Cell>,
}

impl Row {
    /// A row of `cells` in `unit`.
    pub fn new(key: impl Into<String>, label: impl Into<String>, unit: RowUnit, cells: Vec<Cell>) -> Row {
        Row { key: key.into(), label: label.into(), unit, cells }
    }

    /// A cell as printed: engineering units, `!` outside the target band,
    /// `-` when absent.
    pub fn display(&self, cell: &Cell) -> String {
        match (cell, self.unit) {
            (Cell::Absent, _) => "-".to_string(),
            (Cell::Text(t), _) => t.clone(),
            (Cell::Number { si, status }, RowUnit::Dimension(d)) => display_value(*si, d, *status),
            (Cell::Number { si, status }, _) => display_value(*si, Dimension::Ratio, *status),
        }
    }

    /// The CSV/JSON unit of `cell`: the row's, except none for a text cell
    /// (a row whose numbers have a unit may also hold a setting as text).
    pub fn machine_unit(&self, cell: &Cell) -> &'static str {
        match cell {
            Cell::Text(_) => "",
            _ => self.unit.machine_unit(),
        }
    }

    /// A cell as machine value: SI rounded to 12 significant digits, text
    /// as is, empty when absent.
    pub fn machine(&self, cell: &Cell) -> String {
        match cell {
            Cell::Absent => String::new(),
            Cell::Text(t) => t.clone(),
            Cell::Number { si, .. } => format!("{}", round_significant(*si, 12)),
        }
    }
}

/// A titled group of rows sharing columns.
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    /// snake_case key (the CSV `section`, with the column for multi-column sections).
    pub key: String,
    /// Title, as printed.
    pub title: String,
    /// Column keys: `["value"]`, `["front", "rear"]`, `["fl", "fr", "rl", "rr"]`.
    pub columns: Vec<String>,
    /// The rows, in print order.
    pub rows: Vec<Row>,
    /// A note printed under the section (assumptions of the analysis).
    pub note: Option<String>,
    /// Printed as a box of free text (the notes box) rather than a table:
    /// each row's text in one bordered box, left room to write in when
    /// empty. CSV and JSON keep its rows as any other.
    pub boxed: bool,
}

impl Section {
    /// An empty section.
    pub fn new(key: &str, title: &str, columns: &[&str]) -> Section {
        Section {
            key: key.to_string(),
            title: title.to_string(),
            columns: columns.iter().map(|c| c.to_string()).collect(),
            rows: Vec::new(),
            note: None,
            boxed: false,
        }
    }

    /// The text cells of every row, in order (a boxed section's content).
    pub fn texts(&self) -> Vec<&str> {
        self.rows
            .iter()
            .flat_map(|r| &r.cells)
            .filter_map(|c| match c {
                Cell::Text(t) => Some(t.as_str()),
                _ => None,
            })
            .collect()
    }

    /// Append a row.
    pub fn push(&mut self, row: Row) {
        self.rows.push(row);
    }

    /// The CSV `section` of column `i`: the section key, with `.column`
    /// when the section has more than one column.
    pub fn column_section(&self, i: usize) -> String {
        if self.columns.len() == 1 { self.key.clone() } else { format!("{}.{}", self.key, self.columns[i]) }
    }
}

/// A plot of the sheet: an SVG document and its caption.
#[derive(Debug, Clone, PartialEq)]
pub struct Plot {
    /// snake_case key, used as the HTML id.
    pub key: String,
    /// Caption printed under the plot.
    pub caption: String,
    /// A standalone `<svg>` element.
    pub svg: String,
}

/// A whole sheet.
#[derive(Debug, Clone, PartialEq)]
pub struct Sheet {
    /// Car name (the sheet's title).
    pub car: String,
    /// The setup file as given (or `<embedded default>`).
    pub source: String,
    /// The sections, in print order.
    pub sections: Vec<Section>,
    /// The plots, in print order.
    pub plots: Vec<Plot>,
}

/// One CSV/JSON row: `section,name,value,unit` (SI or the row's fixed unit).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlatRow {
    /// Section key (with `.column` for multi-column sections).
    pub section: String,
    /// Row key.
    pub name: String,
    /// The value; `null` in JSON (empty in CSV) when absent.
    pub value: Option<serde_json::Value>,
    /// Unit of the value (SI symbol, or the row's fixed unit).
    pub unit: String,
}

impl Sheet {
    /// Every value of the sheet as one row per quantity and column.
    pub fn flat_rows(&self) -> Vec<FlatRow> {
        let mut out = Vec::new();
        for section in &self.sections {
            for row in &section.rows {
                for (i, cell) in row.cells.iter().enumerate() {
                    let value = match cell {
                        Cell::Absent => None,
                        Cell::Text(t) => Some(serde_json::Value::String(t.clone())),
                        Cell::Number { si, .. } => {
                            serde_json::Number::from_f64(round_significant(*si, 12)).map(serde_json::Value::Number)
                        }
                    };
                    out.push(FlatRow {
                        section: section.column_section(i),
                        name: row.key.clone(),
                        value,
                        unit: row.machine_unit(cell).to_string(),
                    });
                }
            }
        }
        out
    }

    /// The CSV cells of [`Sheet::flat_rows`], in the same order.
    pub fn csv_rows(&self) -> Vec<Vec<String>> {
        let mut out = Vec::new();
        for section in &self.sections {
            for row in &section.rows {
                for (i, cell) in row.cells.iter().enumerate() {
                    out.push(vec![
                        section.column_section(i),
                        row.key.clone(),
                        row.machine(cell),
                        row.machine_unit(cell).to_string(),
                    ]);
                }
            }
        }
        out
    }

    /// The section with key `key`.
    pub fn section(&self, key: &str) -> Option<&Section> {
        self.sections.iter().find(|s| s.key == key)
    }
}
