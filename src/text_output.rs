//! Writing rows and values as CSV and pretty JSON: the one writer behind the
//! CLI's `--format csv|json` (`cli::format`) and the sheet export
//! (`sheet::export`), so both produce the same bytes. Errors are I/O errors
//! (a CSV encoding failure becomes `ErrorKind::Other`), for the caller to map.

use std::io::{self, Write};

use serde::Serialize;

/// Write `value` as pretty JSON followed by a newline.
pub fn write_json<T: Serialize>(out: &mut dyn Write, value: &T) -> io::Result<()> {
    serde_json::to_writer_pretty(&mut *out, value).map_err(io::Error::from)?;
    writeln!(out)
}

/// Write CSV rows after the `header` row.
pub fn write_csv(out: &mut dyn Write, header: &[&str], rows: impl IntoIterator<Item = Vec<String>>) -> io::Result<()> {
    try_write_csv(out, header, rows.into_iter().map(Ok))
}

/// [`write_csv`] of rows that can fail as they are made (read from a file
/// as they are written): the first error stops the writing and is returned.
pub fn try_write_csv(
    out: &mut dyn Write,
    header: &[&str],
    rows: impl IntoIterator<Item = io::Result<Vec<String>>>,
) -> io::Result<()> {
    let mut writer = csv::Writer::from_writer(out);
    writer.write_record(header).map_err(csv_to_io)?;
    for row in rows {
        writer.write_record(&row?).map_err(csv_to_io)?;
    }
    writer.flush()
}

/// Append `field` as the `csv` crate's writer (default settings, quoting
/// where necessary) writes it: as it is, or in double quotes with its quotes
/// doubled if it holds a comma, a quote, `\r` or `\n`. For streaming
/// writers that build rows in their own buffers.
pub fn push_csv_field(out: &mut Vec<u8>, field: &[u8]) {
    if !field.iter().any(|b| matches!(b, b',' | b'"' | b'\r' | b'\n')) {
        out.extend_from_slice(field);
        return;
    }
    out.push(b'"');
    for &b in field {
        if b == b'"' {
            out.push(b'"');
        }
        out.push(b);
    }
    out.push(b'"');
}

/// Rows formatted per parallel task by [`write_rows`].
const ROWS_PER_TASK: usize = 1024;
/// Tasks per round of [`write_rows`]: the text held at once is at most
/// this many tasks' rows, whatever the number of rows.
const TASKS_PER_ROUND: usize = 16;

/// Write rows `0..count` to `out` in order, `row(j, buffer)` appending row
/// `j` (its line end included) to a buffer. Blocks of rows are formatted on
/// every core into reused buffers and written in row order, so the bytes
/// are those of a sequential loop and memory does not grow with `count`.
pub fn write_rows(out: &mut dyn Write, count: usize, row: impl Fn(usize, &mut Vec<u8>) + Sync) -> io::Result<()> {
    use rayon::prelude::*;
    let mut buffers = vec![Vec::new(); TASKS_PER_ROUND];
    let mut start = 0;
    while start < count {
        let round = (count - start).min(ROWS_PER_TASK * TASKS_PER_ROUND);
        buffers.par_iter_mut().enumerate().for_each(|(task, buffer)| {
            buffer.clear();
            let first = start + task * ROWS_PER_TASK;
            for j in first..(first + ROWS_PER_TASK).min(start + round) {
                row(j, buffer);
            }
        });
        for buffer in &buffers {
            out.write_all(buffer)?;
        }
        start += round;
    }
    out.flush()
}

/// A CSV writer's error as an I/O error: its own I/O errors as they are (so
/// a closed pipe stays a closed pipe), anything else as `Other`.
fn csv_to_io(e: csv::Error) -> io::Error {
    match e.into_kind() {
        csv::ErrorKind::Io(io) => io,
        other => io::Error::other(format!("{other:?}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rows in parallel blocks come out in row order, across round edges.
    #[test]
    fn rows_are_written_in_order() {
        for count in [0, 1, ROWS_PER_TASK + 3, ROWS_PER_TASK * TASKS_PER_ROUND * 2 + 17] {
            let mut out = Vec::new();
            write_rows(&mut out, count, |j, b| b.extend_from_slice(format!("{j}\n").as_bytes())).unwrap();
            let expected: String = (0..count).map(|j| format!("{j}\n")).collect();
            assert_eq!(String::from_utf8(out).unwrap(), expected);
        }
    }

    /// Fields pushed as the csv writer writes them, every special byte alone
    /// and mixed into text (the writer's records of two fields, so no
    /// empty-record rule applies).
    #[test]
    fn pushed_fields_are_the_csv_writers() {
        let mut fields: Vec<String> = vec![String::new(), "abc".into(), "1.5".into(), " x ".into(), "é;ü".into()];
        for special in [",", "\"", "\r", "\n", "\"\"", "\\", "'", "\t"] {
            fields.extend([special.to_string(), format!("a{special}b"), format!("{special}x{special}")]);
        }
        for field in &fields {
            let mut expected = Vec::new();
            write_csv(&mut expected, &[field.as_str(), "z"], std::iter::empty()).unwrap();
            let mut pushed = Vec::new();
            push_csv_field(&mut pushed, field.as_bytes());
            pushed.extend_from_slice(b",z\n");
            assert_eq!(String::from_utf8(pushed).unwrap(), String::from_utf8(expected).unwrap(), "{field:?}");
        }
    }

    #[test]
    fn csv_quotes_fields_that_need_it_and_json_ends_with_a_newline() {
        let mut out = Vec::new();
        write_csv(&mut out, &["a", "b"], [vec!["1".into(), "x,y".into()]]).unwrap();
        assert_eq!(String::from_utf8(out).unwrap(), "a,b\n1,\"x,y\"\n");
        let mut out = Vec::new();
        write_json(&mut out, &[1, 2]).unwrap();
        assert_eq!(String::from_utf8(out).unwrap(), "[\n  1,\n  2\n]\n");
    }
}
