//! External tools some tests drive (tmux, Chromium): found on `PATH`, or the
//! test is skipped with a visible reason — except under `CI=true`, where a
//! missing tool fails the test, so CI can never go green on a skipped check
//! (`.ci/run` installs the tools and fails when an install fails).

use std::ffi::OsString;
use std::path::PathBuf;

/// The first of `names` found on `PATH`. `None` means "skip": the caller
/// prints nothing more and returns. Under `CI=true` a missing tool panics.
pub fn required_tool(names: &[&str], why: &str) -> Option<PathBuf> {
    find_tool(names, why, std::env::var_os("PATH"), std::env::var("CI").ok().as_deref())
}

/// [`required_tool`] with the search path and the value of `CI` given.
fn find_tool(names: &[&str], why: &str, path: Option<OsString>, ci: Option<&str>) -> Option<PathBuf> {
    let found = path.and_then(|path| {
        std::env::split_paths(&path).flat_map(|dir| names.iter().map(move |n| dir.join(n))).find(|p| p.is_file())
    });
    if found.is_none() {
        let message = format!("{} is not installed: {why}", names[0]);
        assert!(ci != Some("true"), "CI=true and {message} (.ci/run must install it)");
        eprintln!("SKIPPED: {message}");
    }
    found
}

/// CI cannot go green on a skipped check: a missing tool is a skip
/// locally and a failure under `CI=true`; a present one is found either way.
#[test]
fn a_missing_tool_fails_under_ci_and_is_skipped_locally() {
    let empty = tempfile::tempdir().unwrap();
    let with_tool = tempfile::tempdir().unwrap();
    std::fs::write(with_tool.path().join("fake-tool"), "").unwrap();
    let path = |dir: &tempfile::TempDir| Some(dir.path().as_os_str().to_owned());
    assert_eq!(find_tool(&["fake-tool"], "test", path(&empty), None), None);
    assert_eq!(find_tool(&["fake-tool"], "test", path(&empty), Some("false")), None);
    let under_ci = std::panic::catch_unwind(|| find_tool(&["fake-tool"], "test", path(&empty), Some("true")));
    let message = *under_ci.unwrap_err().downcast::<String>().unwrap();
    assert!(message.contains("CI=true and fake-tool is not installed"), "{message}");
    for ci in [None, Some("true")] {
        assert_eq!(find_tool(&["fake-tool"], "test", path(&with_tool), ci), Some(with_tool.path().join("fake-tool")));
    }
}
