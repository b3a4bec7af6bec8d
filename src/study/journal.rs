//! The journal a running study appends its rows to as they finish (JSON
//! Lines beside the output, `OUT.partial.jsonl`): a header line
//! `{"study": HASH, "columns": [...]}`, then one line per row
//! `[point, scenario, [values], [metrics], status, reason]`. A killed run
//! leaves whole lines and at most one cut last line; `--resume` reads the
//! whole lines back and computes only the rows that are missing. The
//! numbers are written as the shortest decimal that reads back to the same
//! double, so a resumed study writes the bytes an uninterrupted one does.

use std::io::{self, BufRead, Read, Seek, SeekFrom};
use std::path::Path;

use serde_json::{Value, json};

use super::StudyError;
use super::evaluate::{Row, Status};
use super::plan::Study;

/// The header line of `study`'s journal (with its newline).
pub fn header_line(study: &Study) -> String {
    format!("{}\n", json!({ "study": study.hash(), "columns": study.columns() }))
}

/// The journal line of `row` (with its newline).
pub fn row_line(row: &Row) -> String {
    let line = json!([row.point, row.scenario, row.values, row.metrics, row.status.as_str(), row.reason]);
    format!("{line}\n")
}

fn parse_row(line: &str) -> Option<Row> {
    let v: Value = serde_json::from_str(line).ok()?;
    let a = v.as_array()?;
    let numbers = |v: &Value| -> Option<Vec<Option<f64>>> {
        v.as_array()?.iter().map(|x| if x.is_null() { Some(None) } else { x.as_f64().map(Some) }).collect()
    };
    let status = match a.get(4)?.as_str()? {
        "ok" => Status::Ok,
        "infeasible" => Status::Infeasible,
        _ => return None,
    };
    Some(Row {
        point: a.first()?.as_u64()? as usize,
        scenario: a.get(1)?.as_u64()? as usize,
        values: numbers(a.get(2)?)?.into_iter().collect::<Option<Vec<f64>>>()?,
        metrics: numbers(a.get(3)?)?,
        status,
        reason: a.get(5)?.as_str()?.to_string(),
    })
}

/// The rows of a journal's `text` for `study`, and the length in bytes of
/// its whole, readable lines (the rest is a line cut by a kill). `file`
/// names it in errors; a journal of another study is refused.
pub fn read(text: &str, study: &Study, file: &str) -> Result<(Vec<Row>, usize), StudyError> {
    let mut rows = Vec::new();
    let good = scan(&mut text.as_bytes(), study, file, &mut |row, _| rows.push(row))?;
    Ok((rows, good))
}

/// Where a row sits in a journal: its point and scenario (the design
/// order) and its line's bytes (start, length without the newline).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RowAt {
    /// Design point index.
    pub point: usize,
    /// Scenario index.
    pub scenario: usize,
    offset: u64,
    len: usize,
}

/// The journal at `path`'s whole, readable rows in design order, each as
/// where it sits (24 bytes a row, not the row: the output is then written
/// a row at a time, [`row_at`]).
///
/// The journal was written whole by this run, so a line that is not a row
/// is an error here (naming the journal, which is then kept), not the end
/// of the rows as it is for `--resume`. An I/O failure on the study's own
/// file is an internal error (exit 1), not bad input.
pub fn sorted_index(path: &Path, study: &Study) -> Result<Vec<RowAt>, StudyError> {
    let file = path.display().to_string();
    let io_error = |e: io::Error| StudyError::Internal(format!("{file}: {e}"));
    let opened = std::fs::File::open(path).map_err(io_error)?;
    let length = opened.metadata().map_err(io_error)?.len();
    let mut index = Vec::new();
    let good = scan(&mut io::BufReader::new(opened), study, &file, &mut |row, (offset, len)| {
        index.push(RowAt { point: row.point, scenario: row.scenario, offset, len })
    })?;
    if good as u64 != length {
        return Err(StudyError::Internal(format!(
            "{file}: the line at byte {good} is not a whole row of this study; the journal is kept"
        )));
    }
    // In place (no buffer of half the index, as a stable sort takes); the
    // offset keeps rows of one (point, scenario), if ever there were two,
    // in journal order, as a stable sort would.
    index.sort_unstable_by_key(|r| (r.point, r.scenario, r.offset));
    Ok(index)
}

/// The row at `at` of the journal `journal` (the file [`sorted_index`] read).
pub fn row_at(journal: &mut std::fs::File, at: &RowAt) -> io::Result<Row> {
    let mut line = vec![0; at.len];
    journal.seek(SeekFrom::Start(at.offset))?;
    journal.read_exact(&mut line)?;
    std::str::from_utf8(&line)
        .ok()
        .and_then(parse_row)
        .filter(|row| row.point == at.point && row.scenario == at.scenario)
        .ok_or_else(|| {
            io::Error::new(
                io::ErrorKind::InvalidData,
                format!("the journal changed under the study at byte {}", at.offset),
            )
        })
}

/// Hand each whole, readable row line of a journal (header first) to
/// `each` with its bytes (start, length without the newline), stopping at
/// the first line that is not one (a line cut by a kill); the length of
/// the lines handed, header included.
fn scan(
    reader: &mut dyn BufRead,
    study: &Study,
    file: &str,
    each: &mut dyn FnMut(Row, (u64, usize)),
) -> Result<usize, StudyError> {
    let expected = study.hash();
    let read_error = |e: io::Error| StudyError::Internal(format!("{file}: {e}"));
    let mut line = String::new();
    reader.read_line(&mut line).map_err(read_error)?;
    let found: Option<String> = serde_json::from_str::<Value>(&line)
        .ok()
        .and_then(|v| v.get("study").and_then(Value::as_str).map(str::to_string));
    let Some(found) = found else {
        return Err(StudyError::BadFile { file: file.into(), line: 1, reason: "not a study journal".into() });
    };
    if found != expected {
        return Err(StudyError::OtherStudy {
            file: file.into(),
            found,
            expected,
            reason: "resume with the same setup, parameters, scenarios and metrics, or run without --resume".into(),
        });
    }
    let columns = study.metric_columns().len();
    let mut good = line.len();
    loop {
        line.clear();
        if reader.read_line(&mut line).map_err(read_error)? == 0 {
            break;
        }
        let row = line.strip_suffix('\n').and_then(parse_row).filter(|r| {
            r.scenario < study.scenarios.len()
                && r.point < study.points()
                && r.metrics.len() == columns
                && r.values.len() == study.parameters.len()
        });
        match row {
            Some(r) => {
                each(r, (good as u64, line.len() - 1));
                good += line.len();
            }
            None => break,
        }
    }
    Ok(good)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::evaluate::Status;
    use crate::study::scenario::parse_inline;
    use crate::study::{Design, Domain};

    fn study() -> Study {
        let setup = crate::setup::parse_setup(crate::setup::EMBEDDED_DEFAULT, "t").unwrap();
        let vary = ["front.tyre_rate=150N/mm..250N/mm:3".to_string()];
        let metrics = ["heave_frequency".to_string()];
        Study::new(setup, &vary, Design::Grid, parse_inline("B@60km/h,90km/h").unwrap(), &metrics, Domain::Spectral)
            .unwrap()
    }

    fn row(point: usize, scenario: usize) -> Row {
        Row {
            point,
            scenario,
            values: vec![150e3 + 5e4 * point as f64],
            metrics: vec![Some(1.0 / (1 + point + scenario) as f64)],
            status: if point == 1 { Status::Infeasible } else { Status::Ok },
            reason: if point == 1 { "a, \"quoted\" reason".into() } else { String::new() },
        }
    }

    /// Rows journaled out of design order come back in design order, each
    /// as it was written; a line that is not a row (here cut in the middle
    /// of the journal) is an error naming the journal, where `--resume`
    /// would stop reading there.
    #[test]
    fn the_sorted_index_reads_every_row_back_in_design_order() {
        let study = study();
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("j.partial.jsonl");
        let order = [(2, 1), (0, 0), (1, 1), (2, 0), (0, 1), (1, 0)];
        let mut text = header_line(&study);
        for (p, s) in order {
            text.push_str(&row_line(&row(p, s)));
        }
        std::fs::write(&path, &text).unwrap();
        let index = sorted_index(&path, &study).unwrap();
        let keys: Vec<(usize, usize)> = index.iter().map(|at| (at.point, at.scenario)).collect();
        assert_eq!(keys, [(0, 0), (0, 1), (1, 0), (1, 1), (2, 0), (2, 1)]);
        let mut file = std::fs::File::open(&path).unwrap();
        for at in &index {
            let got = row_at(&mut file, at).unwrap();
            let want = row(at.point, at.scenario);
            assert_eq!(
                (got.values, got.metrics, got.status, got.reason),
                (want.values, want.metrics, want.status, want.reason)
            );
        }
        // A cut line in the middle: resume reads the rows before it, the index refuses.
        let lines: Vec<&str> = text.split_inclusive('\n').collect();
        let cut = format!("{}{}{}\n{}", lines[0], lines[1], &lines[2][..10], lines[3]);
        std::fs::write(&path, &cut).unwrap();
        assert_eq!(read(&cut, &study, "j").unwrap().0.len(), 1);
        let e = sorted_index(&path, &study).unwrap_err().to_string();
        assert!(e.contains("j.partial.jsonl") && e.contains("not a whole row"), "{e}");
    }
}
