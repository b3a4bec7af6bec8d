//! Output formats shared by every subcommand: aligned text tables in
//! engineering units, JSON (SI, one object) and CSV.

use std::io::Write;

use serde::Serialize;

use super::CliError;

/// `--format` of every analysis subcommand.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum OutputFormat {
    /// Aligned text table in engineering units (the default).
    #[default]
    Table,
    /// One JSON object on stdout, SI units, snake_case keys.
    Json,
    /// Comma-separated values with a header row.
    Csv,
}

/// A text table: headers carry their unit, e.g. `"wheel rate [N/mm]"`.
#[derive(Debug, Default, Clone)]
pub struct Table {
    /// Column titles, each with its unit.
    pub headers: Vec<String>,
    /// The cells, row by row, as many as there are headers.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// A table with these column headers.
    pub fn new<S: Into<String>>(headers: impl IntoIterator<Item = S>) -> Self {
        Table { headers: headers.into_iter().map(Into::into).collect(), rows: Vec::new() }
    }

    /// Append one row.
    pub fn row<S: Into<String>>(&mut self, cells: impl IntoIterator<Item = S>) {
        self.rows.push(cells.into_iter().map(Into::into).collect());
    }

    /// Render with columns padded to their widest cell; the first column is
    /// left aligned, the others right aligned (numbers).
    pub fn render(&self) -> String {
        let columns = self.headers.len().max(self.rows.iter().map(Vec::len).max().unwrap_or(0));
        let mut widths = vec![0usize; columns];
        for row in std::iter::once(&self.headers).chain(&self.rows) {
            for (i, cell) in row.iter().enumerate() {
                widths[i] = widths[i].max(cell.chars().count());
            }
        }
        let mut out = String::new();
        let mut line = |row: &[String]| {
            let cells: Vec<String> = (0..columns)
                .map(|i| {
                    let cell = row.get(i).map_or("", String::as_str);
                    pad(cell, widths[i], i == 0)
                })
                .collect();
            out.push_str(cells.join("  ").trim_end());
            out.push('\n');
        };
        line(&self.headers);
        let rule: Vec<String> = widths.iter().map(|w| "-".repeat(*w)).collect();
        line(&rule);
        for row in &self.rows {
            line(row);
        }
        out
    }
}

/// `cell` padded with spaces to `width` characters, on the right (`left`
/// aligned) or on the left. By hand rather than `{:<w$}`, whose width must
/// fit in 16 bits: a 100,000-character `.tir` key made that panic.
fn pad(cell: &str, width: usize, left: bool) -> String {
    let fill = " ".repeat(width.saturating_sub(cell.chars().count()));
    if left { format!("{cell}{fill}") } else { format!("{fill}{cell}") }
}

/// Write `value` as pretty JSON followed by a newline (`text_output`).
pub fn write_json<T: Serialize>(out: &mut dyn Write, value: &T) -> Result<(), CliError> {
    Ok(crate::text_output::write_json(out, value)?)
}

/// Write CSV rows (first row the header) (`text_output`).
pub fn write_csv(
    out: &mut dyn Write,
    header: &[&str],
    rows: impl IntoIterator<Item = Vec<String>>,
) -> Result<(), CliError> {
    Ok(crate::text_output::write_csv(out, header, rows)?)
}

/// Format a number for a table with `decimals` places.
pub fn fixed(value: f64, decimals: usize) -> String {
    format!("{value:.decimals$}")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cell wider than a format width can be (u16::MAX) pads the others
    /// to it rather than panicking.
    #[test]
    fn a_cell_of_any_width_is_rendered() {
        let long = "K".repeat(100_000);
        let mut t = Table::new(["key", "value"]);
        t.row([long.as_str(), "1"]);
        t.row(["FNOMIN", "1000"]);
        let text = t.render();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[2], format!("{long}      1"));
        assert_eq!(lines[3].chars().count(), 100_000 + 2 + 5);
        assert!(lines[3].starts_with("FNOMIN ") && lines[3].ends_with(" 1000"));
    }

    #[test]
    fn table_aligns_columns() {
        let mut t = Table::new(["name", "value [N/mm]"]);
        t.row(["front", "20.0"]);
        t.row(["rear", "135.5"]);
        let text = t.render();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "name   value [N/mm]");
        assert_eq!(lines[2], "front          20.0");
        assert_eq!(lines[3], "rear          135.5");
    }
}
