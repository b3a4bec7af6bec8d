//! The workbench as a tuning loop (issue 23), through the headless script
//! runner (`tui --script`, here as the library's `run_script` and, where a
//! file is saved and checked, the binary): the results panel beside the
//! knobs changes on the same screen after a nudge; an optional section
//! added and saved passes `check`; every tab is reachable at 80x24; text
//! entries replace their prefill and edit in place; `/` finds a field; the
//! mouse selects tabs and rows; warnings are shown in full; wide screens
//! show long values, paths keep their file names and help wraps.

use std::fs;

use assert_cmd::Command;
use setupbench::setup::SetupDocument;
use setupbench::tui::{App, Keymap, Script, render_text, run_script};

fn root() -> &'static std::path::Path {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn app(name: &str) -> App {
    let path = std::path::PathBuf::from(format!("setups/{name}.toml"));
    let doc = SetupDocument::load(&root().join(&path)).unwrap();
    App::new(doc, Some(path), Keymap::defaults())
}

/// Play `script` at `size` and return the dumps by name.
fn play(app: &mut App, script: &str, size: (u16, u16)) -> Vec<(String, String)> {
    let script = Script::parse(script, "test.script").unwrap();
    let mut dumps = Vec::new();
    let result = run_script(app, &script, size, &mut |name, screen| {
        dumps.push((name.to_string(), screen.to_string()));
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    dumps
}

/// The text inside the popup titled `title` (its box cut out of the screen).
fn popup_text(screen: &str, title: &str) -> String {
    let lines: Vec<Vec<char>> = screen.lines().map(|l| l.chars().collect()).collect();
    let top = lines.iter().position(|l| l.iter().collect::<String>().contains(title)).expect("popup shown");
    let left = lines[top].iter().position(|c| *c == '┌').unwrap();
    let right = left + lines[top][left..].iter().position(|c| *c == '┐').unwrap();
    let mut out = Vec::new();
    for l in &lines[top + 1..] {
        if l.get(left) == Some(&'└') {
            break;
        }
        out.push(l[left + 1..right.min(l.len())].iter().collect::<String>());
    }
    out.join("\n")
}

fn line_with<'s>(screen: &'s str, text: &str) -> &'s str {
    screen.lines().find(|l| l.contains(text)).unwrap_or_else(|| panic!("no line with {text:?}:\n{screen}"))
}

/// Front sprung frequency of the FSAE car by hand for heave spring `k`
/// [N/m]: WR = k / (2 MR^2) with MR = 0.5, in series with the 100 N/mm
/// tyre, on the corner's sprung mass (208 - 43.15) kg * 43 % / 2
/// (docs/ride.md: the energy-balance wheel rate of a decoupled axle).
fn front_frequency(k: f64) -> f64 {
    let wr = k / (2.0 * 0.25);
    let rr = wr * 100_000.0 / (wr + 100_000.0);
    (rr / ((208.0 - 43.15) * 0.43 / 2.0)).sqrt() / (2.0 * std::f64::consts::PI)
}

#[test]
fn the_results_panel_changes_on_the_same_screen_after_a_nudge() {
    let mut app = app("fsae_2022");
    let dumps = play(
        &mut app,
        "select front.suspension.decoupled.heave_spring\nkey b\ndump before\nkey +\ndump after\n",
        (200, 50),
    );
    let (before, after) = (&dumps[0].1, &dumps[1].1);
    // The list and the panel share the screen: the edited row and the panel.
    assert!(after.contains("heave_spring") && after.contains(" results at heave_spring"), "{after}");
    // The panel shows the frequency the closed form gives before and after
    // the nudge to 20.5 N/mm (3 decimals: display rounding, 5e-4 Hz).
    let f0 = front_frequency(20_000.0);
    let f1 = front_frequency(20_500.0);
    // The panel is the right-hand box: the text after the list's right border.
    let row = |s: &str| line_with(s, "sprung frequency [Hz]").rsplit("││").next().unwrap_or("").to_string();
    assert!(row(before).contains(&format!("{f0:.3}")), "{f0:.3} in {}", row(before));
    assert!(row(after).contains(&format!("{f1:.3}")), "{f1:.3} in {}", row(after));
    // and the change from the baseline, in the same display rounding.
    assert!(row(after).contains(&format!("+{:.3}", f1 - f0)), "Δ {:.3} in {}", f1 - f0, row(after));
    // The wheel rate moves by exactly 0.5 N/mm / (2 * 0.5^2) = 1 N/mm.
    let wr = line_with(after, "wheel rate heave [N/mm]");
    assert!(wr.contains("41.00") && wr.contains("+1.000"), "{wr}");
    // The panel follows the cursor: on a spring field it adds the spring
    // block. The pad block stays: with no droop given, perch 0 is the
    // preload that holds the design position, so the car stands at the
    // setup's design ride heights (30 mm, 35 mm) whatever the heave spring.
    assert!(after.contains("springs"), "{after}");
    let rh = line_with(after, "ride height [mm]");
    assert!(rh.contains("30.00") && rh.contains("35.00"), "{rh}");
}

#[test]
fn the_panel_follows_the_cursor_to_dampers_and_hardpoints() {
    let mut app = app("fsae_2022");
    let dumps = play(
        &mut app,
        "select front.suspension.decoupled.heave_damper\ndump damper\nselect front.hardpoints.upper_front[2]\ndump point\n",
        (200, 50),
    );
    assert!(dumps[0].1.contains("quarter-car damping ratio roll") && dumps[0].1.contains("critical damping at damper"));
    let point = &dumps[1].1;
    assert!(point.contains("kinematics at static") && point.contains("roll centre height [mm]"), "{point}");
}

#[test]
fn at_80x24_every_tab_is_reachable_and_the_current_one_shown() {
    let mut app = app("fsae_2022");
    let titles: Vec<&str> = app.tabs.iter().map(|t| t.title()).collect();
    let script: String = (0..titles.len()).map(|i| format!("dump {i}\nkey tab\n")).collect();
    let dumps = play(&mut app, &script, (80, 24));
    for (i, (_, screen)) in dumps.iter().enumerate() {
        let bar = screen.lines().next().unwrap();
        assert!(bar.contains(&format!(" {} ", titles[i])), "tab {} on the bar: {bar}", titles[i]);
        assert!(!screen.contains("Terminal too small"), "{screen}");
    }
    // Where tabs are hidden the bar says so.
    let last = dumps.last().unwrap().1.lines().next().unwrap();
    assert!(last.starts_with("‹ "), "{last}");
    assert!(dumps[0].1.lines().next().unwrap().contains(" ›"), "{}", dumps[0].1);
}

#[test]
fn the_export_prompt_takes_a_typed_format_and_entries_edit_in_place() {
    let mut app = app("fsae_2022");
    let dumps = play(
        &mut app,
        "key e\nassert-contains format (md, html, csv, json): html_\ntype html\ndump typed\nkey enter\n\
         assert-contains export html sheet to (file path): setups/fsae_2022_sheet.html_\n\
         key home\ntype my_\nkey end\nkey left\nkey left\nkey left\nkey left\nkey backspace\nkey delete\n\
         dump edited\nkey esc\n",
        (120, 40),
    );
    let typed = line_with(&dumps[0].1, "export sheet, format");
    assert!(typed.contains("json): html_") && !typed.contains("htmlhtml"), "{typed}");
    // home, typing, end, left x4 (before `html`), backspace (the `.`), delete (the `h`).
    let edited = line_with(&dumps[1].1, "export html sheet to");
    assert!(edited.contains("(file path): my_setups/fsae_2022_sheettml"), "{edited}");
}

#[test]
fn slash_finds_a_field_by_name() {
    let mut app = app("fsae_2022");
    let dumps = play(&mut app, "key /\ntype roll_spr\ndump typing\nkey enter\nkey +\ndump nudged\n", (120, 40));
    let typing = &dumps[0].1;
    assert!(typing.contains("roll_spring") && !typing.contains("heave_spring"), "{typing}");
    assert!(typing.contains("filter parameters by name: roll_spr_"), "{typing}");
    // The filtered list selects the match: a nudge edits it (15 N/mm: the
    // 1-2-5 step nearest 2 % = 0.3 N/mm is 0.2 N/mm).
    let nudged = &dumps[1].1;
    assert!(nudged.contains("front.suspension.decoupled.roll_spring = 15.2 N/mm"), "{nudged}");
    // esc in the filter entry clears it.
    let dumps = play(&mut app, "key /\nkey esc\ndump all\n", (120, 40));
    assert!(dumps[0].1.contains("car") && dumps[0].1.contains("mass"), "{}", dumps[0].1);
}

#[test]
fn a_click_selects_a_tab_and_a_row_and_the_wheel_scrolls() {
    let mut app = app("fsae_2022");
    // At 200 columns the bar is ` Setup | Ride | ...`: column 8 is in ` Ride `.
    let dumps = play(&mut app, "click 8 0\ndump ride\nclick 1 0\nclick 10 6\ndump row\n", (200, 50));
    assert!(dumps[0].1.contains("ride: per axle"), "{}", dumps[0].1);
    // Row 6 of the screen: bar (0), border (1), header (2), then car (3),
    // name (4), description (5), mass (6: a section, not selectable), so
    // the click keeps the selection; row 7 is `total`.
    let dumps2 = play(&mut app, "click 10 7\nkey +\ndump total\nscroll down 10 10\nkey +\ndump scrolled\n", (200, 50));
    assert!(dumps2[0].1.contains("mass.total = "), "{}", dumps2[0].1);
    // Three rows down from total: front_distribution, cg_height, pitch_inertia.
    assert!(dumps2[1].1.contains("mass.pitch_inertia = "), "{}", dumps2[1].1);
    assert!(dumps[1].1.contains(" results"), "back on the Setup tab: {}", dumps[1].1);
}

#[test]
fn warnings_are_shown_in_full() {
    // The FSAE car without its stated reasons warns (tyre rate against its tyre file).
    let path = root().join("setups/fsae_2022.toml");
    let text: String = fs::read_to_string(&path)
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with("tyre_rate_reason"))
        .map(|l| format!("{l}\n"))
        .collect();
    let doc = SetupDocument::parse(&text, path.to_str().unwrap()).unwrap();
    let mut app = App::new(doc, None, Keymap::defaults());
    assert!(!app.model.warnings.is_empty(), "the FSAE car warns (tyre rate against its tyre file)");
    let dumps = play(&mut app, "dump status\nkey w\ndump popup\n", (80, 24));
    let n = app.model.warnings.len();
    assert!(dumps[0].1.contains(&format!("! {n} warning")), "{}", dumps[0].1);
    // Every word of every warning is on the popup, in order, at 80 columns.
    let popup = popup_text(&dumps[1].1, " warnings ");
    for w in &app.model.warnings {
        let words: Vec<&str> = w.split_whitespace().collect();
        let flat: Vec<&str> = popup.split_whitespace().filter(|w| *w != "-").collect();
        assert!(flat.windows(words.len()).any(|win| win == words.as_slice()), "{w:?} in full:\n{}", dumps[1].1);
    }
}

#[test]
fn wide_screens_show_long_values_paths_keep_file_names_help_wraps() {
    let mut app = app("fsae_2022");
    let screen = render_text(&app, 200, 50);
    let description = app.model.setup().car.description.clone().unwrap();
    // The value column sizes to its content: more than 30 characters shown.
    let cut: String = description.chars().take(50).collect();
    assert!(screen.contains(&cut), "{cut:?}:\n{screen}");
    // The Tyre tab's file row keeps the file name at 80 columns.
    assert!(app.select_tab("Tyre"));
    app.model.worker.wait_idle();
    let tyre = render_text(&app, 80, 24);
    assert!(tyre.contains(".tir"), "{tyre}");
    // Help wraps its descriptions: the longest one is there in full.
    let (_, longest) = app.keymap.help().into_iter().flat_map(|(_, lines)| lines).max_by_key(|(_, d)| d.len()).unwrap();
    let dumps = play(&mut app, "key ?\ndump help\n", (120, 60));
    let flat: Vec<String> = popup_text(&dumps[0].1, " keys ").split_whitespace().map(str::to_string).collect();
    let words: Vec<&str> = longest.split_whitespace().collect();
    assert!(flat.windows(words.len()).any(|w| w.iter().map(String::as_str).eq(words.iter().copied())), "{longest:?}");
}

/// Through the binary: `+ bump_stop` found with `/`, added with enter,
/// a sheet field typed as PATH = VALUE, saved with ctrl-s; the file then
/// passes `setupbench check` and reads back the added values. Removing
/// the section again works and is undone by `u`.
#[test]
fn an_optional_section_added_and_saved_passes_check() {
    let dir = tempfile::tempdir().unwrap();
    let text = fs::read_to_string(root().join("setups/fsae_2022.toml")).unwrap();
    let tyres = format!("{}/tire_files/", root().display());
    let setup = dir.path().join("car.toml");
    fs::write(&setup, text.replace("../tire_files/", &tyres)).unwrap();
    let script = dir.path().join("add.script");
    fs::write(
        &script,
        "key /\ntype front.bump\nkey enter\nassert-contains + bump_stop\nkey enter\n\
         assert-contains added front.bump_stop with club_single_seater's values\n\
         key /\nkey esc\nkey A\ntype front.sheet.caster = 7 deg\nkey enter\nassert-contains added front.sheet.caster\n\
         select rear.suspension.decoupled.heave_spring\nkey delete\nassert-contains not removed\n\
         key ctrl-s\nassert-contains saved\nkey q\n",
    )
    .unwrap();
    let run = Command::cargo_bin("setupbench").unwrap().arg("tui").arg(&setup).arg("--script").arg(&script).assert();
    let out = run.get_output();
    assert!(out.status.success(), "{}\n{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    Command::cargo_bin("setupbench").unwrap().arg("check").arg(&setup).assert().success();
    let saved = SetupDocument::load(&setup).unwrap();
    let stop = saved.setup().front.bump_stop.clone().expect("bump stop saved");
    // club_single_seater.toml: gap = "20 mm", rate = "150 N/mm".
    assert_eq!((stop.gap.si(), stop.rate.si()), (0.020, 150_000.0));
    let caster = saved.setup().front.sheet.as_ref().and_then(|s| s.caster).expect("caster saved");
    assert!((caster.si() - 7f64.to_radians()).abs() < 1e-12);
    assert!(saved.setup().rear.bump_stop.is_none(), "only the front one was added");
}

#[test]
fn removing_an_optional_field_takes_its_section_when_needed_and_undoes() {
    let mut app = app("club_single_seater");
    assert!(app.model.setup().front.bump_stop.is_some());
    play(&mut app, "select front.bump_stop.gap\nkey delete\nassert-contains removed front.bump_stop\n", (120, 40));
    assert!(app.model.setup().front.bump_stop.is_none());
    assert!(app.model.addable.iter().any(|a| a.path == "front.bump_stop"), "offered again as a + row");
    play(&mut app, "key u\n", (120, 40));
    assert!(app.model.setup().front.bump_stop.is_some());
}
