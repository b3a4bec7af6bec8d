//! Joining the outputs of a study's shards: every part must carry the
//! same study hash and columns and no point may appear in two parts; the
//! rows are put back in design order (each point's rows keep their
//! scenario order), so the merged file is the file an unsharded run writes.

use std::collections::HashMap;

use super::StudyError;
use super::table::StudyTable;

/// Merge `parts` (file name, table) into one table.
pub fn merge(parts: Vec<(String, StudyTable)>) -> Result<StudyTable, StudyError> {
    let Some((first_file, first)) = parts.first() else {
        return Err(StudyError::BadOption {
            name: "merge".into(),
            value: String::new(),
            reason: "give the parts to merge".into(),
        });
    };
    let (study, columns) = (first.study.clone(), first.columns.clone());
    let mut owner: HashMap<u64, usize> = HashMap::new();
    let mut rows = Vec::new();
    for (index, (file, part)) in parts.iter().enumerate() {
        if part.study != study {
            return Err(StudyError::OtherStudy {
                file: file.clone(),
                found: part.study.clone(),
                expected: study.clone(),
                reason: format!("the hash of {first_file}; merge only the shards of one study"),
            });
        }
        if part.columns != columns && !part.rows.is_empty() {
            return Err(StudyError::BadFile {
                file: file.clone(),
                line: 2,
                reason: format!("columns differ from {first_file}'s"),
            });
        }
        let mut mine: Vec<u64> = Vec::new();
        for row in &part.rows {
            let p = StudyTable::point_of(row).ok_or_else(|| StudyError::BadFile {
                file: file.clone(),
                line: 0,
                reason: "a row without a point index".into(),
            })?;
            if let Some(&other) = owner.get(&p).filter(|o| **o != index) {
                return Err(StudyError::BadFile {
                    file: file.clone(),
                    line: 0,
                    reason: format!(
                        "point {p} is also in {} (part {}): give each shard once",
                        parts[other].0,
                        other + 1
                    ),
                });
            }
            mine.push(p);
            rows.push((p, row.clone()));
        }
        for p in mine {
            owner.insert(p, index);
        }
    }
    // Stable: a point's rows keep their (scenario) order.
    rows.sort_by_key(|(p, _)| *p);
    Ok(StudyTable { study, columns, rows: rows.into_iter().map(|(_, r)| r).collect() })
}
