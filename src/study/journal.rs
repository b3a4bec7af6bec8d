//! The journal a running study appends its rows to as they finish (JSON
//! Lines beside the output, `OUT.partial.jsonl`): a header line
//! `{"study": HASH, "columns": [...]}`, then one line per row
//! `[point, scenario, [values], [metrics], status, reason]`. A killed run
//! leaves whole lines and at most one cut last line; `--resume` reads the
//! whole lines back and computes only the rows that are missing. The
//! numbers are written as the shortest decimal that reads back to the same
//! double, so a resumed study writes the bytes an uninterrupted one does.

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
    let expected = study.hash();
    let mut lines = text.split_inclusive('\n');
    let header = lines.next().unwrap_or("");
    let found: Option<String> = serde_json::from_str::<Value>(header)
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
    let mut rows = Vec::new();
    let mut good = header.len();
    for line in lines {
        let row = line.strip_suffix('\n').and_then(parse_row).filter(|r| {
            r.scenario < study.scenarios.len()
                && r.point < study.points()
                && r.metrics.len() == columns
                && r.values.len() == study.parameters.len()
        });
        match row {
            Some(r) => {
                rows.push(r);
                good += line.len();
            }
            None => break,
        }
    }
    Ok((rows, good))
}
