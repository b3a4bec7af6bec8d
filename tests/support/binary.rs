//! The real binary, as the command-line and workbench tests run it.

use assert_cmd::Command;

/// A command that runs the built `setupbench` binary.
pub fn setupbench() -> Command {
    Command::cargo_bin("setupbench").unwrap()
}

/// What a run of `command` printed on standard output, parsed as JSON; the
/// test fails with the run's standard error when it did not exit 0, and
/// with the output when it is not JSON.
pub fn json_stdout(command: &mut Command) -> serde_json::Value {
    let out = command.assert().success().get_output().stdout.clone();
    serde_json::from_slice(&out)
        .unwrap_or_else(|e| panic!("standard output is not JSON ({e}): {}", String::from_utf8_lossy(&out)))
}
