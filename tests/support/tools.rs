//! External tools some tests drive (tmux, Chromium): found on `PATH`, or the
//! test is skipped with a visible reason — except under `CI=true`, where a
//! missing tool fails the test, so CI can never go green on a skipped check
//! (`.ci/run` installs the tools and fails when an install fails).

use std::path::PathBuf;

/// The first of `names` found on `PATH`. `None` means "skip": the caller
/// prints nothing more and returns. Under `CI=true` a missing tool panics.
pub fn required_tool(names: &[&str], why: &str) -> Option<PathBuf> {
    let found = std::env::var_os("PATH").and_then(|path| {
        std::env::split_paths(&path).flat_map(|dir| names.iter().map(move |n| dir.join(n))).find(|p| p.is_file())
    });
    if found.is_none() {
        let message = format!("{} is not installed: {why}", names[0]);
        assert!(std::env::var("CI").as_deref() != Ok("true"), "CI=true and {message} (.ci/run must install it)");
        eprintln!("SKIPPED: {message}");
    }
    found
}
