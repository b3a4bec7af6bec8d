//! The interactive panic hook: a panic on the main thread restores the
//! terminal before its message is printed (the user need not type `reset`),
//! and a panic on the worker thread leaves the screen alone (the worker
//! shows it on its tab). Each case runs in a child process (this test
//! binary, one ignored helper test), so the hook is the child's alone; the
//! escape sequences the restore writes are read from its stdout.

use std::process::{Command, Stdio};

/// Leave the alternate screen and show the cursor (crossterm's
/// `LeaveAlternateScreen` and `cursor::Show`).
const LEAVE_ALTERNATE_SCREEN: &str = "\x1b[?1049l";
const SHOW_CURSOR: &str = "\x1b[?25h";

/// Runs only when `the_panic_hook_restores_the_terminal_except_for_the_worker`
/// starts this test binary for it: installs the hook and panics where
/// `SETUPBENCH_PANIC_ON` says.
#[test]
#[ignore = "helper process of the_panic_hook_restores_the_terminal_except_for_the_worker"]
fn panic_hook_child() {
    let Ok(place) = std::env::var("SETUPBENCH_PANIC_ON") else { return };
    setupbench::tui::install_panic_hook();
    let name = if place == "worker" { setupbench::tui::WORKER_THREAD_NAME } else { "main-like" };
    let joined = std::thread::Builder::new().name(name.to_string()).spawn(|| panic!("injected panic")).unwrap().join();
    assert!(joined.is_err());
    println!("child done");
}

#[test]
fn the_panic_hook_restores_the_terminal_except_for_the_worker() {
    for place in ["main", "worker"] {
        let out = Command::new(std::env::current_exe().unwrap())
            .args(["panic::panic_hook_child", "--exact", "--ignored", "--nocapture", "--test-threads", "1"])
            .env("SETUPBENCH_PANIC_ON", place)
            .stdin(Stdio::null())
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stdout.contains("child done"), "{place}: the helper ran: {stdout}{stderr}");
        let restored = stdout.contains(LEAVE_ALTERNATE_SCREEN) && stdout.contains(SHOW_CURSOR);
        if place == "main" {
            assert!(restored, "main: the terminal is restored: {stdout:?}");
            // ...before the message: the restore is written to stdout, the
            // message after it to stderr by the hook it wraps.
            assert!(stderr.contains("injected panic"), "main: the message is printed: {stderr}");
        } else {
            assert!(!restored && !stdout.contains("\x1b["), "worker: the screen is left alone: {stdout:?}");
            assert!(!stderr.contains("injected panic"), "worker: nothing is printed over the TUI: {stderr}");
        }
    }
}
