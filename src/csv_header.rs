//! Reading a CSV header the same way in every reader (tyre `--inputs`,
//! damper dyno files, road profiles): a column named twice is refused (which
//! of the two holds the data is a guess, and a wrong guess is a wrong number
//! nobody sees), and a header that reads as `;`- or tab-separated column
//! names is named as a file with another separator (a spreadsheet's export
//! in a decimal-comma locale), rather than only as one missing its columns.

/// A column named twice in a header (positions 1-based, as a spreadsheet counts).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DuplicateColumn {
    /// The name, as the header spells it at the first position.
    pub name: String,
    /// The first position [column number, 1-based].
    pub first: usize,
    /// The second position [column number, 1-based].
    pub second: usize,
}

impl std::fmt::Display for DuplicateColumn {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "column `{}` is named twice (columns {} and {}); name each column once",
            self.name, self.first, self.second
        )
    }
}

/// The position (0-based) of the column `name` in `headers`, a cell naming
/// it when both are equal once put through `normalise` (as in
/// [`first_duplicate`]); `None` if no cell does, an error if two do.
pub fn find_unique(
    headers: &csv::StringRecord,
    name: &str,
    normalise: impl Fn(&str) -> String,
) -> Result<Option<usize>, DuplicateColumn> {
    let wanted = normalise(name);
    let mut found = headers.iter().enumerate().filter(|(_, cell)| normalise(cell) == wanted);
    match (found.next(), found.next()) {
        (None, _) => Ok(None),
        (Some((i, _)), None) => Ok(Some(i)),
        (Some((i, cell)), Some((j, _))) => {
            Err(DuplicateColumn { name: cell.trim().to_string(), first: i + 1, second: j + 1 })
        }
    }
}

/// The first name that two cells of `headers` share once put through
/// `normalise` (the identity for exact names, lower case for names
/// matched case-insensitively), if any; empty (or blank) cells are not
/// names and are skipped ([`first_unnamed`] finds them).
pub fn first_duplicate(headers: &csv::StringRecord, normalise: impl Fn(&str) -> String) -> Option<DuplicateColumn> {
    let mut seen = std::collections::HashMap::new();
    for (i, cell) in headers.iter().enumerate() {
        if cell.trim().is_empty() {
            continue;
        }
        if let Some(first) = seen.insert(normalise(cell), i) {
            return Some(DuplicateColumn { name: headers[first].trim().to_string(), first: first + 1, second: i + 1 });
        }
    }
    None
}

/// The 1-based number of the first header cell that is empty or blank, if any.
pub fn first_unnamed(headers: &csv::StringRecord) -> Option<usize> {
    headers.iter().position(|cell| cell.trim().is_empty()).map(|i| i + 1)
}

/// For a header row read as comma-separated whose cells split on `;` (or
/// a tab) into at least two parts that are `expected` column names
/// (case-insensitive) or numbers (a headerless row; decimal commas split
/// the cells further, so `0;0,001` gives `0;0` and `001`), the sentence
/// that says the file looks separated that way (starting with "; "), to
/// append to the error of a missing or unexpected column; empty otherwise
/// (a user's column named `a;b` alone does not raise it).
pub fn separator_hint<'a>(cells: impl IntoIterator<Item = &'a str>, expected: &[&str]) -> String {
    let known = |part: &str| {
        // A quoted export (`"Fz";"kappa"`) reaches here as one cell with its inner quotes.
        let part = part.trim().trim_matches('"').trim();
        part.parse::<f64>().is_ok() || expected.iter().any(|name| part.eq_ignore_ascii_case(name))
    };
    let cells: Vec<&str> = cells.into_iter().collect();
    let looks_split_by = |separator: char| {
        cells.iter().any(|cell| cell.contains(separator) && cell.split(separator).filter(|p| known(p)).count() >= 2)
    };
    let separator = if looks_split_by(';') {
        "`;`"
    } else if looks_split_by('\t') {
        "a tab"
    } else {
        return String::new();
    };
    format!(
        "; the header looks separated by {separator}: only comma-separated files are read \
         (with decimal points, not commas)"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn header(cells: &[&str]) -> csv::StringRecord {
        csv::StringRecord::from(cells.to_vec())
    }

    fn ignoring_case(name: &str) -> String {
        name.trim().to_ascii_lowercase()
    }

    #[test]
    fn a_column_is_found_once_or_refused_when_named_twice() {
        let h = header(&["Fz", "kappa", " fz "]);
        assert_eq!(find_unique(&h, "kappa", ignoring_case), Ok(Some(1)));
        assert_eq!(find_unique(&h, "alpha", ignoring_case), Ok(None));
        let twice = find_unique(&h, "FZ", ignoring_case).unwrap_err();
        assert_eq!(twice, DuplicateColumn { name: "Fz".into(), first: 1, second: 3 });
        assert_eq!(twice.to_string(), "column `Fz` is named twice (columns 1 and 3); name each column once");
    }

    #[test]
    fn the_first_duplicate_of_a_header_is_named() {
        let h = header(&["velocity", "force", "ls_bump", "hs_bump", "ls_bump"]);
        let twice = first_duplicate(&h, str::to_string).unwrap();
        assert_eq!((twice.name.as_str(), twice.first, twice.second), ("ls_bump", 3, 5));
        assert_eq!(first_duplicate(&header(&["a", "b", "c"]), str::to_string), None);
        let blank = header(&["velocity", "force", "ls", "", " "]);
        assert_eq!(first_duplicate(&blank, str::to_string), None);
        assert_eq!(first_unnamed(&blank), Some(4));
        assert_eq!(first_unnamed(&h), None);
        let lower = first_duplicate(&header(&["Fz", "x", "FZ"]), |c| c.trim().to_ascii_lowercase()).unwrap();
        assert_eq!((lower.first, lower.second), (1, 3));
    }

    #[test]
    fn a_header_with_another_separator_is_named() {
        let names = ["Fz", "kappa", "alpha", "x", "z"];
        assert!(separator_hint(["Fz;KAPPA;alpha"], &names).contains("separated by `;`"));
        assert!(separator_hint(["x\tz"], &names).contains("separated by a tab"));
        assert!(separator_hint(["0;0", "001"], &names).contains("separated by `;`"));
        assert!(separator_hint(["Fz;kappa;my own"], &names).contains("separated by `;`"));
        // Quoted cells as a `;` export writes them, read as one comma-separated cell.
        assert!(separator_hint(["Fz;\"kappa\";\"alpha\""], &names).contains("separated by `;`"));
        assert_eq!(separator_hint(["Fz", "kappa"], &names), "");
        assert_eq!(separator_hint(["Fz", "note;x"], &names), "");
        assert_eq!(separator_hint(std::iter::empty(), &names), "");
    }
}
