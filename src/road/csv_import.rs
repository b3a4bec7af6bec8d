//! Measured profiles from CSV: columns `x,z` (one track) or
//! `x,z_left,z_right` (two tracks), all in metres, x equally spaced and
//! increasing. A header row with those names is optional (a first row of
//! numbers is data); lines starting with `#` are comments. Every error
//! names the file, line, column and value.

use std::path::Path;

use super::RoadError;
use super::profile::Profile;

/// Relative tolerance on equal spacing (as [`Profile::new`]).
const SPACING_TOLERANCE: f64 = 0.01;

/// The largest elevation of a profile, either way [m]: 10 km, above any
/// road (the highest pass is under 6 km) whether the file holds unevenness
/// or altitude. Past it the car's accelerations overflow (one sample of
/// 1e300 m printed an infinite RMS).
pub const MAX_ELEVATION: f64 = 1e4;

/// Read a profile from the CSV file at `path`.
pub fn read_profile_csv(path: &Path) -> Result<Profile, RoadError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| RoadError::CsvRead { file: path.to_path_buf(), reason: e.to_string() })?;
    parse_profile_csv(&text, path)
}

/// Parse CSV `text`; `path` names the file in errors.
pub fn parse_profile_csv(text: &str, path: &Path) -> Result<Profile, RoadError> {
    let file = path.to_path_buf();
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .flexible(true)
        .from_reader(text.as_bytes());
    let field_error = |line: u64, column: &str, value: &str, reason: String| RoadError::CsvField {
        file: file.clone(),
        line,
        column: column.to_string(),
        value: value.to_string(),
        reason,
    };
    let mut columns: Option<Vec<String>> = None;
    let (mut x, mut left, mut right): (Vec<f64>, Vec<f64>, Vec<f64>) = (Vec::new(), Vec::new(), Vec::new());
    for record in reader.records() {
        let record = record.map_err(|e| RoadError::CsvRead { file: file.clone(), reason: e.to_string() })?;
        let line = record.position().map_or(0, |p| p.line());
        if record.iter().all(str::is_empty) {
            continue;
        }
        if columns.is_none() {
            let is_header = record.iter().any(|cell| cell.parse::<f64>().is_err());
            let names: Vec<String> = if is_header {
                record.iter().map(str::to_ascii_lowercase).collect()
            } else {
                match record.len() {
                    2 => vec!["x".into(), "z".into()],
                    3 => vec!["x".into(), "z_left".into(), "z_right".into()],
                    _ => vec![],
                }
            };
            let valid = names == ["x", "z"] || names == ["x", "z_left", "z_right"];
            if !valid {
                return Err(field_error(
                    line,
                    "header",
                    &record.iter().collect::<Vec<_>>().join(","),
                    format!(
                        "expected columns `x,z` or `x,z_left,z_right` (metres){}",
                        crate::csv_header::separator_hint(&record, &["x", "z", "z_left", "z_right"])
                    ),
                ));
            }
            columns = Some(names);
            if is_header {
                continue;
            }
        }
        let names = columns.as_ref().expect("set above");
        if record.len() != names.len() {
            return Err(field_error(
                line,
                names.get(record.len()).map_or("(extra)", String::as_str),
                &record.iter().collect::<Vec<_>>().join(","),
                format!("expected {} columns ({}), found {}", names.len(), names.join(","), record.len()),
            ));
        }
        let mut values = [0.0f64; 3];
        for (i, (cell, name)) in record.iter().zip(names).enumerate() {
            values[i] = match cell.parse::<f64>() {
                Ok(v) if v.is_finite() && (i == 0 || v.abs() <= MAX_ELEVATION) => v,
                Ok(v) if v.is_finite() => {
                    let allowed = format!("an elevation of at most {MAX_ELEVATION} m either way (no road is higher)");
                    return Err(field_error(line, name, cell, allowed));
                }
                _ => return Err(field_error(line, name, cell, "expected a finite number in metres".into())),
            };
        }
        if let Some(&previous) = x.last() {
            let spacing = values[0] - previous;
            let first_spacing = if x.len() >= 2 { x[1] - x[0] } else { spacing };
            let ok = if x.len() >= 2 {
                let expected = x[0] + x.len() as f64 * first_spacing;
                (values[0] - expected).abs() <= SPACING_TOLERANCE * first_spacing
            } else {
                spacing > 0.0
            };
            if !ok {
                return Err(field_error(
                    line,
                    "x",
                    &record[0],
                    format!(
                        "x must increase in equal steps (dx = {first_spacing} m from the first two rows, within 1 %); \
                         resample the profile to a uniform grid"
                    ),
                ));
            }
        }
        x.push(values[0]);
        left.push(values[1]);
        if names.len() == 3 {
            right.push(values[2]);
        }
    }
    let two_tracks = columns.as_ref().is_some_and(|c| c.len() == 3);
    if x.len() < 2 {
        return Err(RoadError::CsvRead {
            file,
            reason: format!("{} data rows; a profile needs at least 2 (columns x,z or x,z_left,z_right)", x.len()),
        });
    }
    Profile::new(x, left, two_tracks.then_some(right))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Profile, RoadError> {
        parse_profile_csv(text, Path::new("road.csv"))
    }

    #[test]
    fn reads_one_and_two_tracks_with_or_without_header() {
        let one = parse("x,z\n0,0.001\n0.1,0.002\n0.2,-0.001\n").unwrap();
        assert_eq!(one.z_left, vec![0.001, 0.002, -0.001]);
        assert!(one.z_right.is_none());
        let two = parse("# measured\nX, Z_left, Z_right\n0,1e-3,2e-3\n0.5,0,0\n").unwrap();
        assert_eq!(two.z_right, Some(vec![2e-3, 0.0]));
        let bare = parse("0,1\n1,2\n2,3\n").unwrap();
        assert_eq!(bare.x, vec![0.0, 1.0, 2.0]);
    }

    /// One elevation past 10 km is refused naming its line and column; 10 km is read.
    #[test]
    fn an_elevation_above_any_road_is_refused() {
        for (text, line, column) in [("0,0\n0.1,1e300\n", 2, "z"), ("0,0,0\n0.1,0,-1.0001e4\n", 2, "z_right")] {
            let err = parse(text).unwrap_err();
            assert!(
                matches!(&err, RoadError::CsvField { line: l, column: c, .. } if *l == line && c == column),
                "{err:?}"
            );
            assert!(err.to_string().contains("at most 10000 m"), "{err}");
        }
        assert!(parse("0,0\n0.1,1e4\n").is_ok());
    }

    #[test]
    fn errors_name_file_line_column_and_value() {
        let err = parse("x,z\n0,0.001\n0.1,abc\n").unwrap_err();
        assert_eq!(
            err,
            RoadError::CsvField {
                file: "road.csv".into(),
                line: 3,
                column: "z".into(),
                value: "abc".into(),
                reason: "expected a finite number in metres".into()
            }
        );
        assert_eq!(err.to_string(), "road.csv:3: column `z`: `abc`: expected a finite number in metres");
        let err = parse("x,z_left,z_right\n0,1,2\n0.1,1\n").unwrap_err();
        assert!(matches!(err, RoadError::CsvField { line: 3, ref column, .. } if column == "z_right"), "{err}");
        let err = parse("x,y\n0,1\n").unwrap_err();
        assert!(matches!(err, RoadError::CsvField { line: 1, ref column, .. } if column == "header"), "{err}");
        // A `;` export, with or without its header row, is named as one.
        for text in ["x;z\n0;0,001\n", "0;0,001\n0,1;0\n"] {
            let err = parse(text).unwrap_err();
            assert!(
                matches!(err, RoadError::CsvField { line: 1, ref column, .. } if column == "header")
                    && err.to_string().contains("separated by `;`"),
                "{err}"
            );
        }
        let err = parse("x,z\n0,0\n0.1,0\n0.3,0\n").unwrap_err();
        assert!(matches!(err, RoadError::CsvField { line: 4, ref column, .. } if column == "x"), "{err}");
        let err = parse("x,z\n0,0\n-0.1,0\n").unwrap_err();
        assert!(matches!(err, RoadError::CsvField { line: 3, .. }), "{err}");
        let err = parse("x,z\n0,inf\n").unwrap_err();
        assert!(matches!(err, RoadError::CsvField { line: 2, .. }), "{err}");
        assert!(matches!(parse("x,z\n0,0\n"), Err(RoadError::CsvRead { .. })));
        assert!(matches!(read_profile_csv(Path::new("/nonexistent/road.csv")), Err(RoadError::CsvRead { .. })));
    }
}
