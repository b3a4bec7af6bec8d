//! `e` in the workbench exports the current setup's sheet, through the
//! binary's headless script runner: it asks for the format and the path,
//! writes what `setupbench sheet` writes (with the edits made in the
//! workbench), refuses to replace a file unless confirmed, and reports in
//! the status line.

use std::fs;

use assert_cmd::Command;

fn root() -> &'static std::path::Path {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn e_exports_the_sheet_asking_format_path_and_before_replacing() {
    let dir = tempfile::tempdir().unwrap();
    // A copy of the thesis car whose tyre files resolve from the temporary folder.
    let text = fs::read_to_string(root().join("setups/fsae_2022.toml")).unwrap();
    let tyres = format!("{}/tire_files/", root().display());
    let setup = dir.path().join("car.toml");
    fs::write(&setup, text.replace("../tire_files/", &tyres)).unwrap();
    let md = dir.path().join("car_sheet.md");
    let csv = dir.path().join("run3.csv");
    let script = dir.path().join("export.script");
    let lines = [
        // md at the proposed path, beside the setup
        "select front.suspension.decoupled.heave_spring",
        "type 25 N/mm",
        "key enter",
        "key e",
        "assert-contains export sheet, format (md, html, csv, json): html_",
        "key backspace",
        "key backspace",
        "key backspace",
        "key backspace",
        "type md",
        "key enter",
        &format!("assert-contains export md sheet to (file path): {}_", md.display()),
        "key enter",
        &format!("assert-contains sheet exported to {} (md)", md.display()),
        // a wrong format is refused and names what is allowed
        // (the prefilled `html` is replaced by what is typed)
        "key e",
        "type x",
        "key enter",
        "assert-contains sheet not exported: format \"x\" is not md, html, csv or json",
        // the same file again: asked, kept on n
        "key e",
        "key backspace",
        "key backspace",
        "key backspace",
        "key backspace",
        "type md",
        "key enter",
        "key enter",
        "assert-contains Replace it?",
        "key n",
        &format!("assert-contains sheet not exported: {} kept as it was", md.display()),
        // csv at a typed path
        "key e",
        "key backspace",
        "key backspace",
        "key backspace",
        "key backspace",
        "type csv",
        "key enter",
    ];
    let mut script_text = lines.join("\n");
    // clear the proposed path and type another
    let proposed = dir.path().join("car_sheet.csv").display().to_string();
    for _ in 0..proposed.chars().count() {
        script_text.push_str("\nkey backspace");
    }
    script_text.push_str(&format!(
        "\ntype {}\nkey enter\nassert-contains sheet exported to {} (csv)\n",
        csv.display(),
        csv.display()
    ));
    fs::write(&script, &script_text).unwrap();
    let run = Command::cargo_bin("setupbench")
        .unwrap()
        .arg("tui")
        .arg(&setup)
        .arg("--script")
        .arg(&script)
        .arg("--dump")
        .arg(dir.path().join("dumps"))
        .assert();
    let out = run.get_output();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));

    // The exported sheet is the CLI's sheet of the edited setup.
    let edited = dir.path().join("edited.toml");
    fs::write(
        &edited,
        fs::read_to_string(&setup).unwrap().replace("heave_spring = \"20 N/mm\"", "heave_spring = \"25 N/mm\""),
    )
    .unwrap();
    let cli = |format: &str| {
        let out = Command::cargo_bin("setupbench")
            .unwrap()
            .args(["sheet", "--format", format])
            .arg(&edited)
            .assert()
            .success()
            .get_output()
            .stdout
            .clone();
        String::from_utf8(out).unwrap().replace(&edited.display().to_string(), &setup.display().to_string())
    };
    let exported = fs::read_to_string(&md).unwrap();
    assert!(exported.contains("| heave spring [N/mm] | 25.00 | 35.00 |"), "{exported}");
    assert_eq!(exported, cli("md"));
    assert_eq!(fs::read_to_string(&csv).unwrap(), cli("csv"));
}

#[test]
fn y_replaces_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sheet.json");
    fs::write(&out, "old").unwrap();
    let script = dir.path().join("s.script");
    let mut text =
        String::from("key e\nkey backspace\nkey backspace\nkey backspace\nkey backspace\ntype json\nkey enter\n");
    for _ in 0.."setup_sheet.json".len() {
        text.push_str("key backspace\n");
    }
    text.push_str(&format!(
        "type {}\nkey enter\nassert-contains Replace it?\nkey y\nassert-contains sheet exported to {}\n",
        out.display(),
        out.display()
    ));
    fs::write(&script, text).unwrap();
    // the embedded default setup (no file): its tyre files are the embedded ones
    let run = Command::cargo_bin("setupbench").unwrap().arg("tui").arg("--script").arg(&script).assert();
    assert!(run.get_output().status.success(), "{}", String::from_utf8_lossy(&run.get_output().stderr));
    let json: serde_json::Value = serde_json::from_str(&fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(json[0]["value"], "FSAE 2022 (thesis Table 3.1)");
}
