//! Real-terminal smoke test: the binary under tmux at 120x40. Opens the
//! FSAE setup, switches to the Ride tab, checks the front frequency on
//! screen, quits, and checks the terminal was restored (the alternate
//! screen left, the shell's output visible) and the exit code is 0.
//! Without tmux the test prints a skip notice; under CI=true it fails
//! (`tests/support/tools.rs`).

use std::process::Command;
use std::time::{Duration, Instant};

/// A private tmux server (own socket), killed when dropped.
struct Tmux {
    socket: String,
}

impl Tmux {
    fn run(&self, args: &[&str]) -> std::process::Output {
        Command::new("tmux").arg("-L").arg(&self.socket).args(args).output().unwrap()
    }

    fn screen(&self) -> String {
        String::from_utf8_lossy(&self.run(&["capture-pane", "-p", "-t", "smoke"]).stdout).into_owned()
    }

    /// Wait (up to a generous timeout; this is not a speed check) until
    /// the pane shows `text`.
    fn wait_for(&self, text: &str) -> String {
        let start = Instant::now();
        loop {
            let screen = self.screen();
            if screen.contains(text) {
                return screen;
            }
            assert!(start.elapsed() < Duration::from_secs(20), "pane never showed {text:?}:\n{screen}");
            std::thread::sleep(Duration::from_millis(100));
        }
    }
}

impl Drop for Tmux {
    fn drop(&mut self) {
        let _ = self.run(&["kill-server"]);
    }
}

#[test]
fn workbench_runs_in_a_real_terminal_under_tmux() {
    if crate::tools::required_tool(&["tmux"], "the real-terminal smoke test needs it (apt-get install tmux)").is_none()
    {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let setup = dir.path().join("fsae.toml");
    std::fs::copy(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("setups/fsae_2022.toml"), &setup).unwrap();
    let bin = env!("CARGO_BIN_EXE_setupbench");
    let tmux = Tmux { socket: format!("setupbench-test-{}", std::process::id()) };
    let command = format!(
        "XDG_CONFIG_HOME='{}' '{bin}' tui '{}'; echo \"setupbench exited with $?\"; sleep 60",
        dir.path().display(),
        setup.display()
    );
    let out = tmux.run(&["new-session", "-d", "-s", "smoke", "-x", "120", "-y", "40", "sh", "-c", &command]);
    assert!(out.status.success(), "tmux new-session: {}", String::from_utf8_lossy(&out.stderr));

    tmux.wait_for("heave_spring");
    tmux.run(&["send-keys", "-t", "smoke", "Tab"]);
    // Wait for the row itself, not just the table title: under load tmux can
    // capture the pane between the two writes of one frame.
    tmux.wait_for("ride: per axle");
    let screen = tmux.wait_for("sprung frequency [Hz]");
    // Front sprung frequency by hand: WR = 20 N/mm / (2 * 0.5^2) = 40 N/mm,
    // in series with the 100 N/mm tyre, on (208 - 43.15) kg * 43 % / 2.
    let rr: f64 = 40_000.0 * 100_000.0 / 140_000.0;
    let f = (rr / ((208.0 - 43.15) * 0.43 / 2.0)).sqrt() / (2.0 * std::f64::consts::PI);
    let line = screen.lines().find(|l| l.contains("sprung frequency [Hz]")).unwrap();
    assert!(line.contains(&format!("{f:.3}")), "expected {f:.3} Hz on {line:?}");

    tmux.run(&["send-keys", "-t", "smoke", "q"]);
    let screen = tmux.wait_for("setupbench exited with");
    assert!(screen.contains("setupbench exited with 0"), "{screen}");
    assert!(!screen.contains("ride: per axle"), "the TUI's screen is gone (alternate screen left):\n{screen}");
}
