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
    let mut writer = csv::Writer::from_writer(out);
    writer.write_record(header).map_err(csv_to_io)?;
    for row in rows {
        writer.write_record(&row).map_err(csv_to_io)?;
    }
    writer.flush()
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
