//! A setup's tyre property files: where a relative `tyre_file` points, and
//! reading it (from disk, or from the shipped files compiled into the binary
//! for the embedded default setup).
//!
//! The setup layer reads the `.tir` file itself (through `tyre`'s reader,
//! which depends on nothing but `units`) because a missing `tyre_rate` is
//! filled from the file's `VERTICAL_STIFFNESS` while the setup is loaded:
//! every analysis then sees one resolved tyre rate.

use std::path::{Component, Path, PathBuf};

use crate::tyre::TyreModel;

/// Shipped property files compiled into the binary, by their path in the
/// repository; the embedded default setup resolves its `tyre_file` here.
pub const EMBEDDED_TIR_FILES: &[(&str, &str)] = &[
    ("tire_files/FSAE_Defaults.tir", include_str!("../../tire_files/FSAE_Defaults.tir")),
    ("tire_files/PacejkaBook_Defaults.tir", include_str!("../../tire_files/PacejkaBook_Defaults.tir")),
    ("tire_files/Sedan_Pac02Tire.tir", include_str!("../../tire_files/Sedan_Pac02Tire.tir")),
    ("tire_files/MagicFormula52_Parameters.tir", include_str!("../../tire_files/MagicFormula52_Parameters.tir")),
    ("tire_files/MagicFormula61_Parameters.tir", include_str!("../../tire_files/MagicFormula61_Parameters.tir")),
    ("tire_files/MagicFormula62_Parameters.tir", include_str!("../../tire_files/MagicFormula62_Parameters.tir")),
];

/// Where a setup came from, to resolve its relative `tyre_file` paths.
#[derive(Debug, Clone, PartialEq)]
pub enum SetupOrigin {
    /// Read from this file: tyre files are relative to its folder.
    File(PathBuf),
    /// The embedded default (`setups/fsae_2022.toml` compiled in): tyre
    /// files are resolved as if the setup sat in the repository's `setups/`
    /// folder and read from [`EMBEDDED_TIR_FILES`].
    Embedded,
}

/// A tyre file that could not be read or parsed.
#[derive(Debug, Clone, PartialEq)]
pub struct TyreFileError {
    /// The path as resolved (or the embedded name).
    pub path: String,
    /// Why it failed.
    pub reason: String,
}

/// Resolve `relative` against the folder of a setup at `origin`.
pub fn resolve_tyre_path(origin: &SetupOrigin, relative: &str) -> PathBuf {
    match origin {
        SetupOrigin::File(file) => file.parent().unwrap_or(Path::new("")).join(relative),
        SetupOrigin::Embedded => normalise(&Path::new("setups").join(relative)),
    }
}

/// Read and parse the tyre file `relative` of a setup at `origin`.
pub fn read_tyre_file(origin: &SetupOrigin, relative: &str) -> Result<TyreModel, TyreFileError> {
    let path = resolve_tyre_path(origin, relative);
    let model = match origin {
        SetupOrigin::File(_) => TyreModel::from_file(&path),
        SetupOrigin::Embedded => {
            let key = path.to_string_lossy().replace('\\', "/");
            let Some((_, text)) = EMBEDDED_TIR_FILES.iter().find(|(name, _)| *name == key) else {
                return Err(TyreFileError {
                    path: relative.to_string(),
                    reason: format!("the embedded setup can only use the shipped tyre files ({key} is not one)"),
                });
            };
            TyreModel::from_text(text, &key)
        }
    };
    model.map_err(|e| TyreFileError { path: path.display().to_string(), reason: e.to_string() })
}

/// Remove `.` and `name/..` pairs lexically.
fn normalise(path: &Path) -> PathBuf {
    let mut out: Vec<Component> = Vec::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir if matches!(out.last(), Some(Component::Normal(_))) => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out.iter().collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_setup_resolves_into_the_repository() {
        let p = resolve_tyre_path(&SetupOrigin::Embedded, "../tire_files/FSAE_Defaults.tir");
        assert_eq!(p, PathBuf::from("tire_files/FSAE_Defaults.tir"));
        assert!(read_tyre_file(&SetupOrigin::Embedded, "../tire_files/FSAE_Defaults.tir").is_ok());
    }

    #[test]
    fn file_setup_resolves_next_to_the_file() {
        let p = resolve_tyre_path(&SetupOrigin::File("setups/a.toml".into()), "../tire_files/x.tir");
        assert_eq!(p, PathBuf::from("setups/../tire_files/x.tir"));
    }

    #[test]
    fn embedded_setup_refuses_files_that_are_not_shipped() {
        let e = read_tyre_file(&SetupOrigin::Embedded, "mine.tir").unwrap_err();
        assert!(e.reason.contains("shipped"), "{e:?}");
    }
}
