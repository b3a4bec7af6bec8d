//! The HTML sheet rendered by headless Chromium to a PNG and a PDF, as a
//! printer would get it: the render happens (files exist, are not trivial,
//! the PDF is a PDF, the PNG decodes and is not blank) and the rendered page
//! holds the car name and every plot (`--dump-dom`).
//!
//! Chromium is a system package (`apt-get install chromium`; `.ci/run`
//! installs it under CI). Without it the test prints why and is skipped;
//! under CI=true it fails (`tests/support/tools.rs`).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use assert_cmd::cargo::CommandCargoExt;

fn chromium() -> Option<PathBuf> {
    crate::tools::required_tool(
        &["chromium", "chromium-browser", "google-chrome", "google-chrome-stable"],
        "the HTML sheet was not rendered (apt-get install chromium)",
    )
}

/// What a chromium run printed.
struct Printed {
    stdout: Vec<u8>,
    stderr: Vec<u8>,
}

/// Run `chromium` headless with `args` on `page`, killed after two minutes.
/// Its output goes to files beside the profile (a pipe nobody reads while
/// waiting would fill and stall it).
fn run_chromium(chromium: &Path, profile: &Path, args: &[String], page: &Path) -> Printed {
    let (out_path, err_path) = (profile.with_extension("stdout"), profile.with_extension("stderr"));
    let mut child = Command::new(chromium)
        .args(["--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--no-first-run"])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(args)
        .arg(format!("file://{}", page.display()))
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&out_path).unwrap())
        .stderr(std::fs::File::create(&err_path).unwrap())
        .spawn()
        .expect("start chromium");
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > Duration::from_secs(120) {
            let _ = child.kill();
            panic!("chromium did not finish within 120 s");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    Printed { stdout: std::fs::read(&out_path).unwrap(), stderr: std::fs::read(&err_path).unwrap() }
}

#[test]
fn html_sheet_renders_to_png_and_pdf_in_headless_chromium() {
    let Some(chromium) = chromium() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let page = dir.path().join("sheet.html");
    let status = Command::cargo_bin("setupbench")
        .unwrap()
        .args(["sheet", "setups/club_single_seater.toml", "--format", "html", "-o"])
        .arg(&page)
        .status()
        .unwrap();
    assert!(status.success());
    let profile = dir.path().join("profile");
    let (png, pdf) = (dir.path().join("sheet.png"), dir.path().join("sheet.pdf"));

    let out = run_chromium(
        &chromium,
        &profile,
        &[format!("--screenshot={}", png.display()), "--window-size=900,3600".into()],
        &page,
    );
    assert!(png.is_file(), "no screenshot: {}", String::from_utf8_lossy(&out.stderr));
    let out = run_chromium(&chromium, &profile, &[format!("--print-to-pdf={}", pdf.display())], &page);
    assert!(pdf.is_file(), "no PDF: {}", String::from_utf8_lossy(&out.stderr));

    let pdf_bytes = std::fs::read(&pdf).unwrap();
    assert!(pdf_bytes.starts_with(b"%PDF"), "not a PDF");
    assert!(pdf_bytes.len() > 20_000, "PDF of {} bytes", pdf_bytes.len());

    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&png).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buffer = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buffer).unwrap();
    assert_eq!((info.width, info.height), (900, 3600));
    let channels = info.color_type.samples();
    let pixels = &buffer[..info.buffer_size()];
    let dark = pixels.chunks(channels).filter(|p| p.iter().take(3).any(|&c| c < 128)).count();
    let total = (info.width * info.height) as usize;
    // Text, table rules and plot lines: well above nothing, well below a black page.
    assert!(dark > total / 200 && dark < total / 2, "{dark} dark pixels of {total}");

    let out = run_chromium(&chromium, &profile, &["--dump-dom".into()], &page);
    let dom = String::from_utf8_lossy(&out.stdout);
    assert!(dom.contains("Setup sheet: Club single-seater (Formula 4 class)"), "car name not rendered");
    for plot in ["damper_curves", "transmissibility", "yaw_moment_diagram"] {
        assert!(dom.contains(&format!("<figure id=\"{plot}\">")), "plot {plot} not in the page");
    }
    assert_eq!(dom.matches("<svg").count(), 3, "plots in the rendered DOM");
}
