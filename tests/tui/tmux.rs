//! Real-terminal smoke tests: the binary under tmux. At 120x40: opens the
//! FSAE setup, switches to the Ride tab, checks the front frequency on
//! screen, quits, and checks the terminal was restored (the alternate
//! screen left, the shell's output visible) and the exit code is 0. At
//! 80x24, the tuning loop: a mouse click (an SGR mouse report typed into
//! the pane) selects a tab, every tab is reachable, `/` finds a field, a
//! nudge changes the results panel on the same screen, and the export
//! prompt takes a typed format. Without tmux the tests print a skip notice; under CI=true they
//! fail (`tests/support/tools.rs`).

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

/// The FSAE setup in a temporary folder and a tmux session running the
/// workbench on it at `size`; `None` (with a notice) without tmux.
fn session(size: (u16, u16), name: &str) -> Option<(Tmux, tempfile::TempDir)> {
    session_running(size, name, |bin, setup, dir| {
        format!("XDG_CONFIG_HOME='{dir}' '{bin}' tui '{setup}'; echo \"setupbench exited with $?\"; sleep 60")
    })
}

/// As [`session`], the pane running `command(binary, setup, folder)`.
fn session_running(
    size: (u16, u16),
    name: &str,
    command: impl Fn(&str, &str, &str) -> String,
) -> Option<(Tmux, tempfile::TempDir)> {
    crate::tools::required_tool(&["tmux"], "the real-terminal smoke tests need it (apt-get install tmux)")?;
    let dir = tempfile::tempdir().unwrap();
    let setup = dir.path().join("fsae.toml");
    std::fs::copy(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("setups/fsae_2022.toml"), &setup).unwrap();
    let bin = env!("CARGO_BIN_EXE_setupbench");
    let tmux = Tmux { socket: format!("setupbench-test-{name}-{}", std::process::id()) };
    let command = command(bin, &setup.display().to_string(), &dir.path().display().to_string());
    let (x, y) = (size.0.to_string(), size.1.to_string());
    let out = tmux.run(&["new-session", "-d", "-s", "smoke", "-x", &x, "-y", &y, "sh", "-c", &command]);
    assert!(out.status.success(), "tmux new-session: {}", String::from_utf8_lossy(&out.stderr));
    Some((tmux, dir))
}

#[test]
fn workbench_runs_in_a_real_terminal_under_tmux() {
    let Some((tmux, _dir)) = session((120, 40), "smoke") else { return };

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

#[test]
fn the_tuning_loop_works_at_80x24_under_tmux() {
    let Some((tmux, _dir)) = session((80, 24), "tuning") else { return };
    let keys = |k: &[&str]| {
        let mut args = vec!["send-keys", "-t", "smoke"];
        args.extend_from_slice(k);
        tmux.run(&args);
    };
    let bar = |screen: &str| screen.lines().next().unwrap_or("").to_string();
    let screen = tmux.wait_for(" results");
    assert!(bar(&screen).contains(" ›"), "hidden tabs marked: {}", bar(&screen));
    // A left click at column 8, row 0 (SGR reports are 1-based: 9;1), on
    // ` Ride ` after ` Setup |`: press then release.
    tmux.run(&["send-keys", "-t", "smoke", "-l", "\u{1b}[<0;9;1M\u{1b}[<0;9;1m"]);
    tmux.wait_for("ride: per axle");
    // Nine tabs on from Ride is Bridge, the last: shown, the bar scrolled.
    for _ in 0..9 {
        keys(&["Tab"]);
    }
    let screen = tmux.wait_for(" Bridge ");
    assert!(bar(&screen).starts_with("‹ ") && bar(&screen).contains(" Bridge "), "{}", bar(&screen));
    // `/` finds the roll spring; a nudge (15 -> 15.2 N/mm, the 1-2-5 step
    // nearest 2 %) moves the panel's roll wheel rate from 15 / (2 * 0.5^2)
    // = 30 to 15.2 / 0.5 = 30.4 N/mm on the same screen.
    keys(&["/"]);
    keys(&["-l", "roll_spr"]);
    keys(&["Enter"]);
    let screen = tmux.wait_for("filter \"roll_spr\"");
    assert!(screen.contains("roll_spring") && !screen.contains("heave_spring"), "{screen}");
    assert!(screen.lines().any(|l| l.contains("wheel rate roll") && l.contains("30.00")), "{screen}");
    keys(&["+"]);
    let screen = tmux.wait_for("roll_spring = 15.2 N/mm");
    assert!(screen.lines().any(|l| l.contains("wheel rate roll") && l.contains("30.40")), "{screen}");
    // The export prompt's `html` is replaced by the typed format.
    keys(&["e"]);
    keys(&["-l", "md"]);
    let screen = tmux.wait_for("json): md_");
    assert!(!screen.contains("htmlmd"), "{screen}");
    keys(&["Escape"]);
    keys(&["q"]);
    tmux.wait_for("Quit without saving?");
    keys(&["y"]);
    let screen = tmux.wait_for("setupbench exited with");
    assert!(screen.contains("setupbench exited with 0"), "{screen}");
}

/// `kill -TERM`, `-INT` or `-HUP` of the workbench's process restores the
/// terminal (it left the alternate screen on, the cursor hidden and the
/// line discipline raw, so the user had to type `reset`), and the process
/// still ends by the signal (the shell's status 128 + signal number).
#[test]
fn a_termination_signal_restores_the_terminal_under_tmux() {
    for (signal, status) in [("TERM", 143), ("INT", 130), ("HUP", 129)] {
        // The inner shell writes its pid and becomes the workbench (exec),
        // so the pid is the workbench's; after it, the terminal's modes.
        let started = session_running((100, 30), &format!("signal-{signal}"), |bin, setup, dir| {
            format!(
                "sh -c 'echo $$ > \"{dir}/pid\"; XDG_CONFIG_HOME=\"{dir}\" exec \"{bin}\" tui \"{setup}\"'; \
                 echo \"setupbench exited with $?\"; stty -a; sleep 60"
            )
        });
        let Some((tmux, dir)) = started else { return };
        tmux.wait_for("front_distribution");
        let modes = || {
            String::from_utf8_lossy(
                &tmux.run(&["display", "-p", "-t", "smoke", "#{alternate_on} #{cursor_flag} #{mouse_any_flag}"]).stdout,
            )
            .trim()
            .to_string()
        };
        assert_eq!(modes(), "1 0 1", "{signal}: the workbench runs on the alternate screen, cursor hidden, mouse on");
        let pid = std::fs::read_to_string(dir.path().join("pid")).unwrap().trim().to_string();
        let kill = Command::new("kill").args(["-s", signal, &pid]).status().unwrap();
        assert!(kill.success());
        let screen = tmux.wait_for("setupbench exited with");
        assert!(screen.contains(&format!("setupbench exited with {status}")), "{signal}:\n{screen}");
        let screen = tmux.wait_for("speed");
        let modes_line =
            screen.lines().skip_while(|l| !l.contains("setupbench exited with")).collect::<Vec<_>>().join("\n");
        assert!(
            !modes_line.contains("-icanon") && !modes_line.contains("-echo "),
            "{signal}: raw mode left on:\n{screen}"
        );
        assert_eq!(modes(), "0 1 0", "{signal}: alternate screen left, cursor shown, mouse off:\n{screen}");
        assert!(!screen.contains("front_distribution"), "{signal}: the TUI's screen is gone:\n{screen}");
    }
}
