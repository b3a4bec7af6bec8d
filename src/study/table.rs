//! A study's output as a table of cells, and its CSV and JSON forms:
//!
//! - CSV: a first line `# study HASH`, the header row (`point`, the
//!   parameters, `scenario`, the metrics, `status`, `reason`), one row per
//!   point and scenario; numbers in SI, shortest text that reads back to
//!   the same double; an absent value is an empty cell.
//! - JSON: `{"study": HASH, "rows": [{...}, ...]}`, one object per row
//!   with the CSV's columns as keys, in column order; absent is `null`.
//!
//! Both read back to the same table ([`StudyTable::parse_csv`],
//! [`StudyTable::parse_json`]), so merging shards writes the bytes an
//! unsharded run writes.

use std::io::{self, Write};

use serde::de::{MapAccess, Visitor};
use serde::{Deserialize, Deserializer};

use super::StudyError;
use super::evaluate::Row;
use super::plan::Study;

/// One cell.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// The point index.
    Int(u64),
    /// A value [SI].
    Num(f64),
    /// Scenario name, status, reason.
    Text(String),
    /// Not computed.
    Empty,
}

/// A study's rows with its hash and columns.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyTable {
    /// The study hash.
    pub study: String,
    /// Column names.
    pub columns: Vec<String>,
    /// Rows of cells, one per column.
    pub rows: Vec<Vec<Cell>>,
}

/// What a column holds, from its position.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Int,
    Num,
    Text,
}

impl StudyTable {
    /// An empty table of `study`.
    pub fn of(study: &Study) -> StudyTable {
        StudyTable { study: study.hash(), columns: study.columns(), rows: Vec::new() }
    }

    /// The cells of `row` of `study`.
    pub fn cells(study: &Study, row: &Row) -> Vec<Cell> {
        let mut cells = vec![Cell::Int(row.point as u64)];
        cells.extend(row.values.iter().map(|&v| Cell::Num(v)));
        cells.push(Cell::Text(study.scenarios[row.scenario].name.clone()));
        cells.extend(row.metrics.iter().map(|m| m.map_or(Cell::Empty, Cell::Num)));
        cells.push(Cell::Text(row.status.as_str().into()));
        cells.push(Cell::Text(row.reason.clone()));
        cells
    }

    /// Index of the `scenario` column (the parameters sit between it and `point`).
    pub fn scenario_column(&self) -> usize {
        self.columns.iter().position(|c| c == "scenario").unwrap_or(1)
    }

    /// Names of the varied parameters.
    pub fn parameter_names(&self) -> &[String] {
        &self.columns[1..self.scenario_column()]
    }

    /// Names of the metric columns.
    pub fn metric_names(&self) -> &[String] {
        let end = self.columns.len().saturating_sub(2).max(self.scenario_column() + 1);
        &self.columns[self.scenario_column() + 1..end]
    }

    fn kind(&self, column: usize) -> Kind {
        let n = self.columns.len();
        if column == 0 {
            Kind::Int
        } else if column == self.scenario_column() || column + 2 >= n {
            Kind::Text
        } else {
            Kind::Num
        }
    }

    fn check_columns(&self, file: &str) -> Result<(), StudyError> {
        let n = self.columns.len();
        let ok = n >= 4
            && self.columns[0] == "point"
            && self.columns.iter().any(|c| c == "scenario")
            && self.columns[n - 2] == "status"
            && self.columns[n - 1] == "reason";
        if ok {
            Ok(())
        } else {
            Err(StudyError::BadFile {
                file: file.into(),
                line: 2,
                reason: format!(
                    "not a study output (columns point, ..., scenario, ..., status, reason){}",
                    crate::csv_header::separator_hint(
                        self.columns.iter().map(String::as_str),
                        &["point", "scenario", "status", "reason"]
                    )
                ),
            })
        }
    }

    /// Write the CSV form.
    pub fn write_csv(&self, out: &mut dyn Write) -> io::Result<()> {
        write_csv_rows(&self.study, &self.columns, self.rows.iter().map(|r| Ok(r.clone())), out)
    }

    /// Write the JSON form, one row object per line.
    pub fn write_json(&self, out: &mut dyn Write) -> io::Result<()> {
        write_json_rows(&self.study, &self.columns, self.rows.iter().map(|r| Ok(r.clone())), out)
    }

    /// Read the CSV form back (`file` names it in errors).
    pub fn parse_csv(text: &str, file: &str) -> Result<StudyTable, StudyError> {
        let bad = |line: usize, reason: String| StudyError::BadFile { file: file.into(), line, reason };
        let (first, rest) = text.split_once('\n').unwrap_or((text, ""));
        let study = first
            .strip_prefix("# study ")
            .map(|h| h.trim().to_string())
            .ok_or_else(|| bad(1, "the first line must be `# study HASH` (a study's CSV output)".into()))?;
        let mut reader = csv::ReaderBuilder::new().has_headers(true).from_reader(rest.as_bytes());
        let headers = reader.headers().map_err(|e| bad(2, e.to_string()))?;
        if let Some(twice) = crate::csv_header::first_duplicate(headers, str::to_string) {
            return Err(bad(2, twice.to_string()));
        }
        let columns: Vec<String> = headers.iter().map(str::to_string).collect();
        let mut table = StudyTable { study, columns, rows: Vec::new() };
        table.check_columns(file)?;
        for (i, record) in reader.records().enumerate() {
            let line = i + 3;
            let record = record.map_err(|e| bad(line, e.to_string()))?;
            if record.len() != table.columns.len() {
                return Err(bad(line, format!("{} cells, the header has {}", record.len(), table.columns.len())));
            }
            let mut row = Vec::with_capacity(record.len());
            for (c, text) in record.iter().enumerate() {
                let cell = match (table.kind(c), text) {
                    (Kind::Text, t) => Cell::Text(t.to_string()),
                    (_, "") => Cell::Empty,
                    (Kind::Int, t) => Cell::Int(t.parse().map_err(|_| bad(line, format!("point `{t}`")))?),
                    (Kind::Num, t) => Cell::Num(
                        t.parse().map_err(|_| bad(line, format!("{} `{t}` is not a number", table.columns[c])))?,
                    ),
                };
                row.push(cell);
            }
            table.rows.push(row);
        }
        Ok(table)
    }

    /// Read the JSON form back (`file` names it in errors).
    pub fn parse_json(text: &str, file: &str) -> Result<StudyTable, StudyError> {
        #[derive(Deserialize)]
        struct Doc {
            study: String,
            rows: Vec<OrderedRow>,
        }
        let doc: Doc = serde_json::from_str(text).map_err(|e| StudyError::BadFile {
            file: file.into(),
            line: e.line(),
            reason: format!("{e} (a study's JSON output has `study` and `rows`)"),
        })?;
        let columns: Vec<String> =
            doc.rows.first().map(|r| r.0.iter().map(|(k, _)| k.clone()).collect()).unwrap_or_default();
        let mut table = StudyTable { study: doc.study, columns, rows: Vec::new() };
        if doc.rows.is_empty() {
            return Ok(table);
        }
        table.check_columns(file)?;
        for (i, OrderedRow(fields)) in doc.rows.into_iter().enumerate() {
            let bad = |reason: String| StudyError::BadFile {
                file: file.into(),
                line: 0,
                reason: format!("row {i}: {reason}"),
            };
            let keys: Vec<&String> = fields.iter().map(|(k, _)| k).collect();
            if keys.len() != table.columns.len() || keys.iter().zip(&table.columns).any(|(a, b)| *a != b) {
                return Err(bad("keys differ from the first row's".into()));
            }
            let mut row = Vec::with_capacity(fields.len());
            for (c, (key, value)) in fields.into_iter().enumerate() {
                let cell = match (table.kind(c), value) {
                    (_, serde_json::Value::Null) => Cell::Empty,
                    (Kind::Text, serde_json::Value::String(s)) => Cell::Text(s),
                    (Kind::Int, v) => Cell::Int(v.as_u64().ok_or_else(|| bad(format!("{key} is not a point index")))?),
                    (Kind::Num, v) => Cell::Num(v.as_f64().ok_or_else(|| bad(format!("{key} is not a number")))?),
                    (Kind::Text, _) => return Err(bad(format!("{key} is not text"))),
                };
                row.push(cell);
            }
            table.rows.push(row);
        }
        Ok(table)
    }

    /// Point index of a row.
    pub fn point_of(row: &[Cell]) -> Option<u64> {
        match row.first() {
            Some(Cell::Int(p)) => Some(*p),
            _ => None,
        }
    }
}

/// Write the CSV form of a study (its hash and columns) whose rows, cells
/// in column order, come one at a time (read from a journal while they are
/// written): the first error stops the writing and is returned.
pub fn write_csv_rows(
    study: &str,
    columns: &[String],
    rows: impl Iterator<Item = io::Result<Vec<Cell>>>,
    out: &mut dyn Write,
) -> io::Result<()> {
    writeln!(out, "# study {study}")?;
    let header: Vec<&str> = columns.iter().map(String::as_str).collect();
    crate::text_output::try_write_csv(out, &header, rows.map(|r| r.map(|cells| cells.iter().map(csv_text).collect())))
}

/// Write the JSON form of a study, rows one at a time as [`write_csv_rows`].
pub fn write_json_rows(
    study: &str,
    columns: &[String],
    rows: impl Iterator<Item = io::Result<Vec<Cell>>>,
    out: &mut dyn Write,
) -> io::Result<()> {
    writeln!(out, "{{\n  \"study\": {},\n  \"rows\": [", json(study))?;
    let mut rows = rows.peekable();
    while let Some(row) = rows.next() {
        let fields: Vec<String> = columns
            .iter()
            .zip(&row?)
            .map(|(c, cell)| {
                let value = match cell {
                    Cell::Int(i) => i.to_string(),
                    Cell::Num(x) => serde_json::to_string(x).unwrap_or_else(|_| "null".into()),
                    Cell::Text(t) => json(t),
                    Cell::Empty => "null".into(),
                };
                format!("{}: {value}", json(c))
            })
            .collect();
        let comma = if rows.peek().is_some() { "," } else { "" };
        writeln!(out, "    {{{}}}{comma}", fields.join(", "))?;
    }
    writeln!(out, "  ]\n}}")
}

fn csv_text(cell: &Cell) -> String {
    match cell {
        Cell::Int(i) => i.to_string(),
        Cell::Num(x) => format!("{x}"),
        Cell::Text(t) => t.clone(),
        Cell::Empty => String::new(),
    }
}

fn json(text: &str) -> String {
    serde_json::to_string(text).unwrap_or_else(|_| "\"\"".into())
}

/// A JSON object's fields in file order (serde_json's map sorts its keys).
struct OrderedRow(Vec<(String, serde_json::Value)>);

impl<'de> Deserialize<'de> for OrderedRow {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Fields;
        impl<'de> Visitor<'de> for Fields {
            type Value = OrderedRow;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a row object")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<OrderedRow, A::Error> {
                let mut fields = Vec::new();
                while let Some(entry) = map.next_entry::<String, serde_json::Value>()? {
                    fields.push(entry);
                }
                Ok(OrderedRow(fields))
            }
        }
        d.deserialize_map(Fields)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> StudyTable {
        StudyTable {
            study: "0123456789abcdef".into(),
            columns: ["point", "front_heave_spring", "scenario", "lltd_front", "status", "reason"]
                .map(String::from)
                .to_vec(),
            rows: vec![
                vec![
                    Cell::Int(0),
                    Cell::Num(80_000.0),
                    Cell::Text("class B 60 km/h".into()),
                    Cell::Num(0.1 + 0.2),
                    Cell::Text("ok".into()),
                    Cell::Text(String::new()),
                ],
                vec![
                    Cell::Int(1),
                    Cell::Num(1e-7),
                    Cell::Text("class B 60 km/h".into()),
                    Cell::Empty,
                    Cell::Text("infeasible".into()),
                    Cell::Text("x = -1, \"quoted\": must be > 0".into()),
                ],
            ],
        }
    }

    /// Both forms read back to the same cells (the doubles bit for bit) and
    /// so write the same bytes again.
    #[test]
    fn csv_and_json_round_trip_exactly() {
        let t = sample();
        let mut csv = Vec::new();
        t.write_csv(&mut csv).unwrap();
        let back = StudyTable::parse_csv(std::str::from_utf8(&csv).unwrap(), "t.csv").unwrap();
        assert_eq!(back, t);
        let mut json = Vec::new();
        t.write_json(&mut json).unwrap();
        let back = StudyTable::parse_json(std::str::from_utf8(&json).unwrap(), "t.json").unwrap();
        assert_eq!(back, t);
        assert_eq!(t.parameter_names(), ["front_heave_spring"]);
        assert_eq!(t.metric_names(), ["lltd_front"]);
    }

    /// A hand-edited output that names a column twice is refused (which of
    /// the two a comparison would read is a guess); a `;` re-save is named.
    #[test]
    fn a_column_named_twice_is_refused() {
        let text = "# study abc\npoint;scenario;status;reason\n0;s;ok;\n";
        let e = StudyTable::parse_csv(text, "t.csv").unwrap_err().to_string();
        assert!(e.contains("t.csv: line 2") && e.contains("separated by `;`"), "{e}");
        let text = "# study abc\npoint,scenario,lltd_front,lltd_front,status,reason\n0,s,0.5,0.6,ok,\n";
        let e = StudyTable::parse_csv(text, "t.csv").unwrap_err().to_string();
        assert!(
            e.contains("t.csv: line 2") && e.contains("column `lltd_front` is named twice (columns 3 and 4)"),
            "{e}"
        );
    }
}
