//! A setup's tyre property files: where a `tyre_file` points, reading it
//! (from disk, or from the shipped files compiled into the binary), and
//! rewriting it when the setup is saved somewhere else.
//!
//! A `tyre_file` is one of
//!
//! - `builtin:NAME` ([`BUILTIN_PREFIX`]): a shipped file compiled into the
//!   binary (`builtin:FSAE_Defaults.tir`), the same wherever the setup is;
//! - an absolute path;
//! - a path relative to the setup file's folder (for the embedded default,
//!   relative to the repository's `setups/`, read from the compiled-in copies).
//!
//! Saving a setup to another place rewrites each relative `tyre_file` so it
//! names the same file from the new folder ([`rebase_tyre_file`]); the
//! embedded default's shipped files become `builtin:` names, so a copy of it
//! saved anywhere still finds its tyres.
//!
//! The setup layer reads the `.tir` file itself (through `tyre`'s reader,
//! which depends on nothing but `units`) because a missing `tyre_rate` is
//! filled from the file's `VERTICAL_STIFFNESS` while the setup is loaded:
//! every analysis then sees one resolved tyre rate.

use std::path::{Component, Path, PathBuf};

use crate::tyre::{TyreError, TyreModel};

/// Shipped property files compiled into the binary, by their path in the
/// repository; the embedded default setup resolves its `tyre_file` here, and
/// `builtin:NAME` names one by its file name.
pub const EMBEDDED_TIR_FILES: &[(&str, &str)] = &[
    ("tire_files/FSAE_Defaults.tir", include_str!("../../tire_files/FSAE_Defaults.tir")),
    ("tire_files/PacejkaBook_Defaults.tir", include_str!("../../tire_files/PacejkaBook_Defaults.tir")),
    ("tire_files/Sedan_Pac02Tire.tir", include_str!("../../tire_files/Sedan_Pac02Tire.tir")),
    ("tire_files/MagicFormula52_Parameters.tir", include_str!("../../tire_files/MagicFormula52_Parameters.tir")),
    ("tire_files/MagicFormula61_Parameters.tir", include_str!("../../tire_files/MagicFormula61_Parameters.tir")),
    ("tire_files/MagicFormula62_Parameters.tir", include_str!("../../tire_files/MagicFormula62_Parameters.tir")),
];

/// The prefix of a built-in tyre file's name: `builtin:FSAE_Defaults.tir`.
pub const BUILTIN_PREFIX: &str = "builtin:";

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

/// The built-in names, `builtin:FSAE_Defaults.tir`, ..., in shipped order.
pub fn builtin_names() -> Vec<String> {
    EMBEDDED_TIR_FILES.iter().map(|(path, _)| format!("{BUILTIN_PREFIX}{}", file_name(path))).collect()
}

/// The compiled-in text of the built-in file `builtin:NAME` (`name` is the
/// whole value, prefix included), or `None` when `name` is not one.
pub fn builtin_text(name: &str) -> Option<&'static str> {
    let wanted = name.strip_prefix(BUILTIN_PREFIX)?;
    EMBEDDED_TIR_FILES.iter().find(|(path, _)| file_name(path) == wanted).map(|(_, text)| *text)
}

fn file_name(repo_path: &str) -> &str {
    repo_path.rsplit('/').next().unwrap_or(repo_path)
}

/// Resolve `relative` against the folder of a setup at `origin` (a
/// `builtin:` name or an absolute path is returned as it is).
pub fn resolve_tyre_path(origin: &SetupOrigin, relative: &str) -> PathBuf {
    if relative.starts_with(BUILTIN_PREFIX) || Path::new(relative).is_absolute() {
        return PathBuf::from(relative);
    }
    match origin {
        SetupOrigin::File(file) => file.parent().unwrap_or(Path::new("")).join(relative),
        SetupOrigin::Embedded => normalise(&Path::new("setups").join(relative)),
    }
}

/// Read a tyre property file named on the command line or in the TUI: a
/// `builtin:` name, else a path.
pub fn read_named_tyre(name: &Path) -> Result<TyreModel, TyreError> {
    let text = name.to_string_lossy();
    if text.starts_with(BUILTIN_PREFIX) {
        let Some(content) = builtin_text(&text) else {
            return Err(TyreError::Io { path: name.to_path_buf(), reason: unknown_builtin(&text) });
        };
        return TyreModel::from_text(content, &text);
    }
    TyreModel::from_file(name)
}

fn unknown_builtin(name: &str) -> String {
    format!("{name} is not a built-in tyre file (they are {})", builtin_names().join(", "))
}

/// Read and parse the tyre file `relative` of a setup at `origin`.
pub fn read_tyre_file(origin: &SetupOrigin, relative: &str) -> Result<TyreModel, TyreFileError> {
    if relative.starts_with(BUILTIN_PREFIX) {
        let Some(text) = builtin_text(relative) else {
            return Err(TyreFileError { path: relative.to_string(), reason: unknown_builtin(relative) });
        };
        return TyreModel::from_text(text, relative)
            .map_err(|e| TyreFileError { path: relative.to_string(), reason: e.to_string() });
    }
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

/// The `tyre_file` value that names, from a setup saved at `to`, the file
/// that `value` names from a setup at `from`:
///
/// - `builtin:` names and absolute paths are kept;
/// - from the embedded default, a shipped file becomes its `builtin:` name
///   (the compiled-in copy is what it read);
/// - from a file, the path is made relative to `to`'s folder (kept as it is
///   when the folder is the same; absolute when the two share no root, as
///   on two Windows drives).
///
/// Paths are compared after resolving symbolic links in the folders where
/// they exist; the value is written with `/`.
pub fn rebase_tyre_file(value: &str, from: &SetupOrigin, to: &Path) -> String {
    if value.starts_with(BUILTIN_PREFIX) || Path::new(value).is_absolute() {
        return value.to_string();
    }
    let old_folder = match from {
        SetupOrigin::Embedded => {
            let key = resolve_tyre_path(from, value).to_string_lossy().replace('\\', "/");
            return match EMBEDDED_TIR_FILES.iter().find(|(name, _)| *name == key) {
                Some((name, _)) => format!("{BUILTIN_PREFIX}{}", file_name(name)),
                None => value.to_string(),
            };
        }
        SetupOrigin::File(file) => absolute_folder(file),
    };
    let new_folder = absolute_folder(to);
    if old_folder == new_folder {
        return value.to_string();
    }
    let target = normalise(&old_folder.join(value));
    match relative_to(&target, &new_folder) {
        Some(rel) => slashes(&rel),
        None => slashes(&target),
    }
}

/// The folder of `file`, absolute and with symbolic links resolved where it
/// exists (lexically normalised otherwise).
fn absolute_folder(file: &Path) -> PathBuf {
    let folder = match file.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    folder.canonicalize().unwrap_or_else(|_| normalise(&std::path::absolute(&folder).unwrap_or(folder)))
}

/// `target` as a path relative to the folder `base` (both absolute and
/// normalised), or `None` when they share no root.
fn relative_to(target: &Path, base: &Path) -> Option<PathBuf> {
    let t: Vec<Component> = target.components().collect();
    let b: Vec<Component> = base.components().collect();
    if t.first() != b.first() {
        return None;
    }
    let common = t.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let mut out = PathBuf::new();
    for _ in common..b.len() {
        out.push("..");
    }
    for c in &t[common..] {
        out.push(c);
    }
    Some(out)
}

/// `path` as text with `/` between components (TOML files travel between systems).
fn slashes(path: &Path) -> String {
    let text = path.to_string_lossy().into_owned();
    if std::path::MAIN_SEPARATOR == '\\' { text.replace('\\', "/") } else { text }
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
    fn builtin_names_read_the_compiled_in_files_from_anywhere() {
        let names = builtin_names();
        assert_eq!(names[0], "builtin:FSAE_Defaults.tir");
        for name in &names {
            for origin in [SetupOrigin::Embedded, SetupOrigin::File("/nowhere/at/all/car.toml".into())] {
                let model = read_tyre_file(&origin, name).unwrap();
                assert!(model.coefficients.fnomin > 0.0, "{name}");
            }
            assert!(read_named_tyre(Path::new(name)).is_ok(), "{name}");
        }
        let e = read_tyre_file(&SetupOrigin::Embedded, "builtin:Mine.tir").unwrap_err();
        assert!(e.reason.contains("builtin:FSAE_Defaults.tir"), "{e:?}");
    }

    #[test]
    fn the_embedded_defaults_shipped_files_become_builtin_names() {
        let to = Path::new("/tmp/anywhere/car.toml");
        assert_eq!(
            rebase_tyre_file("../tire_files/FSAE_Defaults.tir", &SetupOrigin::Embedded, to),
            "builtin:FSAE_Defaults.tir"
        );
        assert_eq!(
            rebase_tyre_file("builtin:Sedan_Pac02Tire.tir", &SetupOrigin::Embedded, to),
            "builtin:Sedan_Pac02Tire.tir"
        );
    }

    /// A relative path names the same file from the new folder; the same
    /// folder or an absolute path leaves the value as it was.
    #[test]
    fn relative_paths_are_rebased_on_the_new_folder() {
        let from = SetupOrigin::File("/data/team/setups/car.toml".into());
        let rebase = |value: &str, to: &str| rebase_tyre_file(value, &from, Path::new(to));
        assert_eq!(rebase("../tire_files/x.tir", "/data/team/setups/copy.toml"), "../tire_files/x.tir");
        assert_eq!(rebase("../tire_files/x.tir", "/data/team/runs/day1/car.toml"), "../../tire_files/x.tir");
        assert_eq!(rebase("../tire_files/x.tir", "/data/team/car.toml"), "tire_files/x.tir");
        assert_eq!(rebase("./x.tir", "/elsewhere/car.toml"), "../data/team/setups/x.tir");
        assert_eq!(rebase("/abs/x.tir", "/elsewhere/car.toml"), "/abs/x.tir");
        assert_eq!(rebase("builtin:FSAE_Defaults.tir", "/elsewhere/car.toml"), "builtin:FSAE_Defaults.tir");
    }

    #[test]
    fn embedded_setup_refuses_files_that_are_not_shipped() {
        let e = read_tyre_file(&SetupOrigin::Embedded, "mine.tir").unwrap_err();
        assert!(e.reason.contains("shipped"), "{e:?}");
    }
}
