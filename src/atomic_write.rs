//! Atomic file writes: write to a temporary file in the same folder, flush
//! it and the folder to disk, then rename it over the target, so a crash,
//! a kill or a full disk never leaves a half-written or lost file: the
//! target holds either its old or its new complete content.
//!
//! - The temporary file is named `.<target name>.setupbench-tmp-XXXXXX`
//!   (`temp_prefix`), so one left behind by a killed process is
//!   recognised and removed by the next write of the same target.
//! - Permissions: a replaced file keeps its mode; a new file gets the
//!   process's default (0o666 less the umask), not the 0o600 a temporary
//!   file is created with, so a shared setup stays readable by the team.
//! - Durability: the temporary file is fsynced before the rename and the
//!   folder after it (on Unix), so the rename itself survives a power loss.
//!
//! Two processes writing the same target at the same instant are not
//! supported: each removes the other's leftovers, so one of them may fail
//! with an error (the target is still one complete content).

use std::io::Write;
use std::path::Path;

/// The marker in a temporary file's name: `.<name>` + this + random.
const TEMP_MARKER: &str = ".setupbench-tmp-";

/// The name prefix of the temporary files of a target named `name`.
fn temp_prefix(name: &str) -> String {
    format!(".{name}{TEMP_MARKER}")
}

/// Write `contents` to `path` atomically. With `overwrite` false an existing
/// file is refused (`AlreadyExists`) and left untouched.
pub fn write_atomic(path: &Path, contents: &[u8], overwrite: bool) -> std::io::Result<()> {
    write_atomic_with(path, overwrite, |out| out.write_all(contents))
}

/// Write what `write` produces to `path` atomically, through a buffered
/// writer on the temporary file, so a large output is streamed rather than
/// held; an error from `write` leaves `path` untouched. `overwrite` as in
/// [`write_atomic`].
pub fn write_atomic_with(
    path: &Path,
    overwrite: bool,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let Some(name) = path.file_name() else {
        return Err(std::io::Error::new(std::io::ErrorKind::InvalidInput, "the path names no file"));
    };
    let prefix = temp_prefix(&name.to_string_lossy());
    if !overwrite && path.exists() {
        return Err(std::io::Error::new(std::io::ErrorKind::AlreadyExists, "the file exists"));
    }
    let existing = std::fs::metadata(path).ok().filter(|m| m.is_file()).map(|m| m.permissions());
    remove_leftovers(folder, &prefix);
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).rand_bytes(6);
    #[cfg(unix)]
    {
        // Created through open(2) with this mode, so the umask applies: a
        // new file gets what any other program would have given it.
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let mut temp = builder.tempfile_in(folder)?;
    if let Some(permissions) = existing {
        temp.as_file().set_permissions(permissions)?;
    }
    {
        let mut out = std::io::BufWriter::with_capacity(1 << 16, temp.as_file_mut());
        write(&mut out)?;
        out.flush()?;
    }
    temp.as_file().sync_all()?;
    if overwrite {
        temp.persist(path).map_err(|e| e.error)?;
    } else {
        temp.persist_noclobber(path).map_err(|e| e.error)?;
    }
    sync_folder(folder)
}

/// Remove temporary files of this target left by a process that was
/// killed mid-write (best effort: a file that cannot be removed stays).
fn remove_leftovers(folder: &Path, prefix: &str) {
    let Ok(entries) = std::fs::read_dir(folder) else { return };
    for entry in entries.flatten() {
        let is_leftover = entry.file_name().to_str().is_some_and(|n| {
            n.strip_prefix(prefix)
                .is_some_and(|rest| !rest.is_empty() && rest.chars().all(|c| c.is_ascii_alphanumeric()))
        });
        if is_leftover && entry.file_type().is_ok_and(|t| t.is_file()) {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

/// Flush the folder's entry table, so the rename is on disk (Unix; other
/// systems have no portable way and need none for NTFS's journal).
fn sync_folder(folder: &Path) -> std::io::Result<()> {
    #[cfg(unix)]
    std::fs::File::open(folder)?.sync_all()?;
    #[cfg(not(unix))]
    let _ = folder;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn replaces_or_refuses_as_asked() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.toml");
        write_atomic(&path, b"one", false).unwrap();
        let err = write_atomic(&path, b"two", false).unwrap_err();
        assert_eq!(err.kind(), std::io::ErrorKind::AlreadyExists);
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "one");
        write_atomic(&path, b"three", true).unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "three");
        // Only the target is left in the folder: no temporary files.
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    /// A temporary file left by a killed writer (its name made by this
    /// module) is removed by the next write of the same target; another
    /// target's, or a file that only looks similar, is not.
    #[test]
    fn the_next_write_removes_a_killed_writers_temporary_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("car.toml");
        let leftover = dir.path().join(format!("{}Ab12Cd", temp_prefix("car.toml")));
        let other = dir.path().join(format!("{}Ab12Cd", temp_prefix("other.toml")));
        let lookalike = dir.path().join(temp_prefix("car.toml"));
        for p in [&leftover, &other, &lookalike] {
            std::fs::write(p, "half").unwrap();
        }
        write_atomic(&path, b"new", true).unwrap();
        assert!(!leftover.exists());
        assert!(other.exists() && lookalike.exists());
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new");
    }

    /// The temporary file is named after the target, so a leftover says
    /// whose it is.
    #[test]
    fn the_temporary_file_is_named_after_the_target() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("car.toml");
        let mut seen = Vec::new();
        write_atomic_with(&path, true, |_| {
            seen = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
            Ok(())
        })
        .unwrap();
        assert_eq!(seen.len(), 1);
        let name = seen[0].to_string_lossy().to_string();
        assert!(name.starts_with(".car.toml.setupbench-tmp-") && name.len() == ".car.toml.setupbench-tmp-".len() + 6);
    }

    #[cfg(unix)]
    mod permissions {
        use super::*;
        use std::os::unix::fs::PermissionsExt;

        fn mode(path: &Path) -> u32 {
            std::fs::metadata(path).unwrap().permissions().mode() & 0o7777
        }

        /// What a plain `File::create` gives a new file here (0o666 less
        /// this process's umask).
        fn umask_default(dir: &Path) -> u32 {
            let probe = dir.join("probe");
            std::fs::File::create(&probe).unwrap();
            let m = mode(&probe);
            std::fs::remove_file(probe).unwrap();
            m
        }

        #[test]
        fn a_replaced_file_keeps_its_mode() {
            let dir = tempfile::tempdir().unwrap();
            let path = dir.path().join("shared.toml");
            std::fs::write(&path, "old").unwrap();
            for wanted in [0o644, 0o664, 0o640, 0o600] {
                std::fs::set_permissions(&path, std::fs::Permissions::from_mode(wanted)).unwrap();
                write_atomic(&path, b"new", true).unwrap();
                assert_eq!(mode(&path), wanted, "mode {wanted:o}");
            }
        }

        #[test]
        fn a_new_file_gets_the_umask_default_not_0600() {
            let dir = tempfile::tempdir().unwrap();
            let expected = umask_default(dir.path());
            let path = dir.path().join("new.toml");
            write_atomic(&path, b"new", false).unwrap();
            // Under a umask of 077 this cannot tell the two apart; under the
            // usual 022 or 002 the old code's 0o600 fails it.
            assert_eq!(mode(&path), expected);
        }
    }
}
