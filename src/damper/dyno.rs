//! Dyno data as CSV: one row per measured point, columns `velocity` (damper
//! velocity, bump positive [m/s]) and `force` (damper force, bump positive
//! [N]), and one integer column per adjuster naming its click position
//! (e.g. `ls_bump,hs_bump,ls_rebound,hs_rebound`). Rows with the same
//! adjuster positions form one run; lines starting with `#` are comments.
//! Each run must be a monotone curve (velocities distinct, force
//! non-decreasing once sorted by velocity).

use std::path::Path;

use super::DamperError;
use super::curve::TableCurve;

/// A parsed row: velocity [m/s], force [N], line number.
type Point = (f64, f64, usize);

/// One dyno run: a curve at one set of adjuster positions.
#[derive(Debug, Clone, PartialEq)]
pub struct DynoRun {
    /// Click position per adjuster, in [`DynoData::adjusters`] order [clicks].
    pub positions: Vec<i64>,
    /// The measured force-velocity points of the run.
    pub curve: TableCurve,
}

/// All runs of a dyno file.
#[derive(Debug, Clone, PartialEq)]
pub struct DynoData {
    /// File name as given (for messages).
    pub file: String,
    /// Adjuster names, in column order.
    pub adjusters: Vec<String>,
    /// Each run of the file, in file order.
    pub runs: Vec<DynoRun>,
}

/// Read and parse the dyno CSV at `path`.
pub fn read_dyno(path: &Path) -> Result<DynoData, DamperError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| DamperError::DynoData { file: file.clone(), reason: format!("cannot read the file: {e}") })?;
    parse_dyno(&text, &file)
}

/// Parse dyno CSV `text`; `file` names it in errors.
pub fn parse_dyno(text: &str, file: &str) -> Result<DynoData, DamperError> {
    let data_err = |reason: String| DamperError::DynoData { file: file.to_string(), reason };
    let mut reader =
        csv::ReaderBuilder::new().comment(Some(b'#')).trim(csv::Trim::All).flexible(false).from_reader(text.as_bytes());
    let headers = reader.headers().map_err(|e| data_err(format!("cannot read the header row: {e}")))?.clone();
    if let Some(twice) = crate::csv_header::first_duplicate(&headers, str::to_string) {
        return Err(data_err(format!("{twice} (velocity, force and each adjuster)")));
    }
    if let Some(column) = crate::csv_header::first_unnamed(&headers) {
        return Err(data_err(format!(
            "header column {column} has no name: name every column (velocity, force, one per adjuster) \
             or delete the empty ones"
        )));
    }
    let column = |name: &str| headers.iter().position(|h| h == name);
    let (Some(v_col), Some(f_col)) = (column("velocity"), column("force")) else {
        return Err(data_err(format!(
            "the header must name `velocity` (m/s) and `force` (N) columns and one column per adjuster; found: {}{}",
            headers.iter().collect::<Vec<_>>().join(","),
            crate::csv_header::separator_hint(&headers, &["velocity", "force"])
        )));
    };
    let adjuster_cols: Vec<usize> = (0..headers.len()).filter(|&i| i != v_col && i != f_col).collect();
    if adjuster_cols.is_empty() {
        return Err(data_err(
            "no adjuster columns (e.g. ls_bump,hs_bump,ls_rebound,hs_rebound) besides velocity and force".into(),
        ));
    }
    let adjusters: Vec<String> = adjuster_cols.iter().map(|&i| headers[i].to_string()).collect();
    let mut runs: Vec<(Vec<i64>, Vec<Point>)> = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| {
            let line = e.position().map_or(0, |p| p.line() as usize);
            DamperError::DynoParse {
                file: file.to_string(),
                line,
                column: String::new(),
                value: String::new(),
                reason: format!("{e} (every row needs {} fields)", headers.len()),
            }
        })?;
        let line = record.position().map_or(0, |p| p.line() as usize);
        let bad = |col: usize, reason: &str| DamperError::DynoParse {
            file: file.to_string(),
            line,
            column: headers[col].to_string(),
            value: record[col].to_string(),
            reason: reason.to_string(),
        };
        let number = |col: usize, what: &str| -> Result<f64, DamperError> {
            record[col].parse::<f64>().ok().filter(|x| x.is_finite()).ok_or_else(|| bad(col, what))
        };
        let v = number(v_col, "must be a finite number, damper velocity in m/s (bump positive)")?;
        let f = number(f_col, "must be a finite number, damper force in N (bump positive)")?;
        let positions = adjuster_cols
            .iter()
            .map(|&c| {
                record[c]
                    .parse::<i64>()
                    .ok()
                    .filter(|k| *k >= 0)
                    .ok_or_else(|| bad(c, "must be a whole click count >= 0"))
            })
            .collect::<Result<Vec<i64>, _>>()?;
        match runs.iter_mut().find(|(p, _)| *p == positions) {
            Some((_, points)) => points.push((v, f, line)),
            None => runs.push((positions, vec![(v, f, line)])),
        }
    }
    if runs.is_empty() {
        return Err(data_err("no data rows".into()));
    }
    let runs = runs
        .into_iter()
        .map(|(positions, mut points)| {
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            let label = adjusters.iter().zip(&positions).map(|(a, p)| format!("{a}={p}")).collect::<Vec<_>>().join(",");
            for w in points.windows(2) {
                if w[1].0 == w[0].0 {
                    return Err(DamperError::DynoParse {
                        file: file.to_string(),
                        line: w[1].2,
                        column: "velocity".into(),
                        value: w[1].0.to_string(),
                        reason: format!("run {label} already has a point at this velocity (line {})", w[0].2),
                    });
                }
                if w[1].1 < w[0].1 {
                    return Err(DamperError::DynoParse {
                        file: file.to_string(),
                        line: w[1].2,
                        column: "force".into(),
                        value: w[1].1.to_string(),
                        reason: format!(
                            "run {label}: force falls below {} N at the next lower velocity (line {}); a damper curve must not decrease",
                            w[0].1, w[0].2
                        ),
                    });
                }
            }
            if points.len() < 2 {
                return Err(data_err(format!("run {label} has {} point(s); a curve needs at least two", points.len())));
            }
            let (v, f): (Vec<f64>, Vec<f64>) = points.iter().map(|p| (p.0, p.1)).unzip();
            Ok(DynoRun { positions, curve: TableCurve::new(v, f)? })
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(DynoData { file: file.to_string(), adjusters, runs })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_are_grouped_by_adjuster_positions() {
        let text = "# comment\nvelocity,force,ls,hs\n0.1,50,1,2\n-0.1,-80,1,2\n0.0,0,1,2\n0.1,60,2,2\n-0.1,-70,2,2\n";
        let d = parse_dyno(text, "d.csv").unwrap();
        assert_eq!(d.adjusters, ["ls", "hs"]);
        assert_eq!(d.runs.len(), 2);
        assert_eq!(d.runs[0].positions, [1, 2]);
        assert_eq!(d.runs[0].curve.velocities(), [-0.1, 0.0, 0.1]);
    }

    #[test]
    fn errors_name_file_line_column_and_value() {
        let text = "velocity,force,ls\n0.1,50,1\n0.2,abc,1\n";
        let e = parse_dyno(text, "d.csv").unwrap_err().to_string();
        assert!(e.contains("d.csv:3") && e.contains("`force`") && e.contains("\"abc\""), "{e}");
        let e = parse_dyno("velocity,force,ls\n0.1,50,-1\n", "d.csv").unwrap_err().to_string();
        assert!(e.contains("d.csv:2") && e.contains("`ls`") && e.contains(">= 0"), "{e}");
        let e = parse_dyno("velocity,force,ls\n0.1,50,1\n0.2,40,1\n", "d.csv").unwrap_err().to_string();
        assert!(e.contains("d.csv:3") && e.contains("must not decrease"), "{e}");
        let e = parse_dyno("speed,force,ls\n0.1,50,1\n", "d.csv").unwrap_err().to_string();
        assert!(e.contains("velocity"), "{e}");
        let e = parse_dyno("velocity,force,ls\n0.1,50\n", "d.csv").unwrap_err().to_string();
        assert!(e.contains("d.csv:2"), "{e}");
    }

    /// Two columns of one name would leave which is the force, or which
    /// adjuster a click belongs to, a guess; a `;` export is named.
    #[test]
    fn a_column_named_twice_or_a_semicolon_header_is_refused() {
        for (text, expected) in [
            ("velocity,force,ls,hs,ls\n0.1,50,1,2,3\n", "column `ls` is named twice (columns 3 and 5)"),
            ("velocity,force,force,ls\n0.1,50,60,1\n", "column `force` is named twice (columns 2 and 3)"),
            ("velocity;force;ls\n0,1;50;1\n", "separated by `;`"),
            ("\"velocity\";\"force\";\"ls\"\n0,1;50;1\n", "separated by `;`"),
            ("velocity,force,ls,,\n0.1,50,1,,\n", "header column 4 has no name"),
        ] {
            let e = parse_dyno(text, "d.csv").unwrap_err().to_string();
            assert!(e.contains("d.csv") && e.contains(expected), "{e}");
        }
    }
}
