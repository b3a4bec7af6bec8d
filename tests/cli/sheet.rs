//! `setupbench sheet` on the real binary: golden Markdown and CSV sheets of
//! the shipped setups, every derived CSV value checked against the output of
//! the module that computes it (never typed in), JSON/CSV agreement, HTML
//! validity, comparison deltas, overwrite refusal and bad input.

use std::fs;
use std::path::{Path, PathBuf};

use assert_cmd::Command;
use serde_json::Value;
use setupbench::damper::damper_sites;
use setupbench::dynamics::{ModelKind, own_scenario, spectral_run};
use setupbench::handling::{HandlingCar, YmdMode, YmdRequest, yaw_moment_diagram};
use setupbench::ride::ride_report;
use setupbench::setup::{SetupOrigin, Suspension, load_setup};

const SETUPS: [&str; 3] = ["fsae_2022", "road_car_hatchback", "club_single_seater"];

fn bin() -> Command {
    Command::cargo_bin("setupbench").unwrap()
}

fn path(name: &str) -> PathBuf {
    PathBuf::from(format!("setups/{name}.toml"))
}

fn sheet(args: &[&str]) -> String {
    let out = bin().arg("sheet").args(args).assert().success().get_output().stdout.clone();
    String::from_utf8(out).unwrap()
}

/// CSV rows as (section, name) -> (value, unit).
fn csv_rows(text: &str) -> Vec<(String, String, String, String)> {
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    assert_eq!(reader.headers().unwrap().iter().collect::<Vec<_>>(), ["section", "name", "value", "unit"]);
    reader.records().map(|r| r.unwrap()).map(|r| (r[0].into(), r[1].into(), r[2].into(), r[3].into())).collect()
}

fn value(rows: &[(String, String, String, String)], section: &str, name: &str) -> f64 {
    let row = rows.iter().find(|r| r.0 == section && r.1 == name).unwrap_or_else(|| panic!("{section},{name}"));
    row.2.parse().unwrap_or_else(|_| panic!("{section},{name} = {:?} is not a number", row.2))
}

/// Equal to the 12 significant digits the CSV keeps.
fn close(a: f64, b: f64, what: &str) {
    assert!((a - b).abs() <= 1e-11 * b.abs().max(1e-300), "{what}: sheet {a} vs computed {b}");
}

/// The CSV with every number rounded to 9 significant digits. The sheet
/// writes 12; FFT (Welch PSD), iterative (Newmark, YMD trim, kinematics
/// Newton) and summed results move in the 11th-12th digit when the order of
/// floating-point sums changes, which is not a change of the result. At 9
/// digits the golden pins what the analyses guarantee (their own tests hold
/// them to 1e-9 relative or tighter), and
/// `csv_values_are_the_analyses_own_outputs` checks every value numerically.
fn nine_digits(text: &str) -> String {
    let mut reader = csv::ReaderBuilder::new().has_headers(false).from_reader(text.as_bytes());
    let mut writer = csv::Writer::from_writer(Vec::new());
    for record in reader.records() {
        let record = record.unwrap();
        let cells: Vec<String> = record
            .iter()
            .map(|cell| match cell.parse::<f64>() {
                Ok(v) if v.is_finite() => format!("{}", setupbench::units::round_significant(v, 9)),
                _ => cell.to_string(),
            })
            .collect();
        writer.write_record(&cells).unwrap();
    }
    String::from_utf8(writer.into_inner().unwrap()).unwrap()
}

#[test]
fn golden_markdown_and_csv_sheets_of_the_shipped_setups() {
    for name in SETUPS {
        let file = path(name);
        let f = file.to_str().unwrap();
        insta::assert_snapshot!(format!("sheet_md_{name}"), sheet(&[f, "--format", "md"]));
        insta::assert_snapshot!(format!("sheet_csv_{name}"), nine_digits(&sheet(&[f, "--format", "csv"])));
    }
}

/// Every ride row of the CSV is the ride report's own field (the report
/// serialised by serde, so the key names are the struct's), every damper,
/// road and YMD row the owning module's output for the same setup.
#[test]
fn csv_values_are_the_analyses_own_outputs() {
    for name in SETUPS {
        let file = path(name);
        let rows = csv_rows(&sheet(&[file.to_str().unwrap(), "--format", "csv"]));
        let setup = load_setup(&file).unwrap();
        let report =
            serde_json::to_value(ride_report(&setupbench::kinematics::resolve(&setup).unwrap()).unwrap()).unwrap();
        let mut checked = 0;
        for (section, key, _, _) in rows.iter().filter(|r| r.0.starts_with("ride_axle") || r.0 == "ride_car") {
            let expected = match section.as_str() {
                "ride_axle.front" | "ride_axle.rear" => {
                    let axle = &section["ride_axle.".len()..];
                    match key.strip_prefix("transfer_") {
                        Some(path) => &report["load_transfer"][axle][path],
                        None => &report[axle][key.as_str()],
                    }
                }
                "ride_car" => match key.as_str() {
                    "roll_stiffness" | "roll_arm" | "longitudinal_transfer" => &report["load_transfer"][key.as_str()],
                    _ => &report[key.as_str()],
                },
                other => panic!("unexpected ride section {other}"),
            };
            let expected = expected.as_f64().unwrap_or_else(|| panic!("{name}: {section},{key} not in the report"));
            close(value(&rows, section, key), expected, &format!("{name}: {section},{key}"));
            checked += 1;
        }
        assert!(checked >= 23 * 2 + 12, "{name}: {checked} ride rows");

        let sites = damper_sites(&setupbench::kinematics::resolve(&setup).unwrap()).unwrap();
        for s in &sites {
            let section = format!("dampers.{}", s.name);
            close(value(&rows, &section, "linear_coefficient"), s.linear_damper, &section);
            close(value(&rows, &section, "critical_damping"), s.critical_damping, &section);
            close(value(&rows, &section, "motion_ratio"), s.motion_ratio, &section);
        }

        // The car's own road: the road car's [scenario] (80 km/h), class C
        // at 60 km/h for the two without one; one road, so one column.
        let run = own_scenario(&setup).unwrap();
        let speed = if setup.scenario.is_some() { 80.0 / 3.6 } else { 60.0 / 3.6 };
        assert!((run.run.speed - speed).abs() < 1e-12, "{name}: {}", run.run.speed);
        let (_, m) =
            spectral_run(&setupbench::kinematics::resolve(&setup).unwrap(), ModelKind::Half, true, &run.run).unwrap();
        close(value(&rows, "ride_roads", "speed"), speed, "speed");
        close(value(&rows, "ride_roads", "body_accel_weighted_rms"), m.body_accel_weighted_rms, "road");
        close(value(&rows, "ride_roads", "travel_rms_front"), m.corners[0].travel_rms, "road");
        assert!(!rows.iter().any(|r| r.0.starts_with("ride_roads.")), "{name}: one road, no thesis roads");

        if setup.front.tyre_file.is_some() {
            let car = HandlingCar::from_setup(
                &setupbench::kinematics::resolve(&setup).unwrap(),
                &SetupOrigin::File(file.clone()),
            )
            .unwrap();
            let deg = std::f64::consts::PI / 180.0;
            let request = YmdRequest::new(
                YmdMode::ConstantSpeed { speed: 15.0 },
                (-8..=8).map(|b| b as f64 * deg).collect(),
                (-12..=12).map(|d| d as f64 * deg).collect(),
            );
            let s = yaw_moment_diagram(&car, &request).unwrap().summary;
            close(value(&rows, "handling", "max_ay"), s.max_ay.unwrap(), "max_ay");
            close(value(&rows, "handling", "stability_origin"), s.stability.origin.unwrap(), "stability");
        }

        // Setup fields come through in SI.
        if let Suspension::Corner(c) = &setup.front.suspension {
            close(value(&rows, "corners.fl", "spring"), c.spring.si(), "spring");
        }
    }
}

/// The club single-seater's sheet fields, against the file's own numbers.
#[test]
fn sheet_fields_and_cross_weight_of_the_club_car() {
    let rows = csv_rows(&sheet(&["setups/club_single_seater.toml", "--format", "csv"]));
    // corner weights 122.0, 124.5 (front) and 162.5, 160.0 kg (rear): (FR + RL) / total
    close(value(&rows, "pad_car", "cross_weight_measured"), (124.5 + 162.5) / (122.0 + 124.5 + 162.5 + 160.0), "cross");
    close(value(&rows, "corners.rr", "cold_pressure"), 126_000.0, "pressure"); // "126 kPa"
    close(value(&rows, "corners.fr", "cold_pressure"), 130_000.0, "pressure"); // one value, both sides
    close(value(&rows, "header", "track_temperature"), 26.0 + 273.15, "temperature"); // "26 degC"
    close(value(&rows, "axles.front", "caster"), 8.0_f64.to_radians(), "caster");
    // The caster at the design position is the side-view lean of the kingpin
    // axis through the ball joints of setups/club_single_seater.toml: front
    // upper_outer 39.351 mm behind lower_outer over 410 - 130 = 280 mm, rear
    // 5 mm over 420 - 130 = 290 mm.
    close(value(&rows, "alignment.fl", "caster"), (39.3514337166696_f64 / 280.0).atan(), "front caster");
    close(value(&rows, "alignment.rr", "caster"), (5.0_f64 / 290.0).atan(), "rear caster");
    let text = |s: &str, n: &str| rows.iter().find(|r| r.0 == s && r.1 == n).unwrap().2.clone();
    assert_eq!(text("header", "driver"), "A. Driver");
    assert_eq!(text("corners.rl", "tyre_set"), "set 2");
    // Absent values are empty in the CSV and a dash on paper.
    let fsae = csv_rows(&sheet(&["setups/fsae_2022.toml", "--format", "csv"]));
    let row = fsae.iter().find(|r| r.0 == "car_settings" && r.1 == "fuel_mass").unwrap();
    assert_eq!((row.2.as_str(), row.3.as_str()), ("", "kg"));
    let md = sheet(&["setups/fsae_2022.toml"]);
    assert!(md.contains("| fuel load [kg] | - |"), "{md}");
}

#[test]
fn json_holds_the_csv_rows() {
    for name in SETUPS {
        let f = path(name);
        let f = f.to_str().unwrap();
        let rows = csv_rows(&sheet(&[f, "--format", "csv"]));
        let json: Value = serde_json::from_str(&sheet(&[f, "--format", "json"])).unwrap();
        let items = json.as_array().unwrap();
        assert_eq!(items.len(), rows.len(), "{name}");
        for (item, (section, key, value, unit)) in items.iter().zip(&rows) {
            assert_eq!(item["section"], section.as_str());
            assert_eq!(item["name"], key.as_str());
            assert_eq!(item["unit"], unit.as_str());
            match &item["value"] {
                Value::Null => assert_eq!(value, "", "{section},{key}"),
                Value::String(s) => assert_eq!(s, value),
                Value::Number(n) => assert_eq!(n.as_f64().unwrap(), value.parse::<f64>().unwrap(), "{section},{key}"),
                other => panic!("{section},{key}: {other}"),
            }
        }
    }
}

/// The HTML is one file with nothing to fetch, every plot inline, and
/// well-formed enough for an XML parser (every tag closed and nested).
#[test]
fn html_is_self_contained_and_well_formed() {
    for (name, plots) in [("fsae_2022", 3), ("club_single_seater", 3), ("road_car_hatchback", 3)] {
        let file = path(name);
        let html = sheet(&[file.to_str().unwrap(), "--format", "html"]);
        check_html(&html, plots, name);
    }
    let html = sheet(&["setups/fsae_2022.toml", "--compare", "setups/club_single_seater.toml", "--format", "html"]);
    check_html(&html, 6, "comparison");
}

fn check_html(html: &str, plots: usize, what: &str) {
    for external in ["http://", "https://", "src=", "href=", "url(", "@import", "<script", "<link", "<img"] {
        assert!(!html.contains(external), "{what}: holds {external:?}");
    }
    assert_eq!(html.matches("<svg").count(), plots, "{what}: plots");
    assert!(html.contains("@media print") && html.contains("@page"), "{what}: print stylesheet");
    let body = html.strip_prefix("<!DOCTYPE html>\n").expect("doctype");
    let doc = roxmltree::Document::parse(body).unwrap_or_else(|e| panic!("{what}: not well-formed: {e}"));
    let figures = doc.descendants().filter(|n| n.has_tag_name("figure")).count();
    assert_eq!(figures, plots, "{what}: figures");
    for svg in doc.descendants().filter(|n| n.has_tag_name("svg")) {
        // a real plot: axes, lines and labels, not an empty frame
        assert!(svg.descendants().filter(|n| n.has_tag_name("polyline")).count() >= 2, "{what}: empty plot");
        assert!(svg.descendants().any(|n| n.has_tag_name("text")), "{what}: plot without labels");
    }
}

/// Comparing a setup with itself changes nothing; against an edited copy
/// the delta is the edit, and the derived deltas are the ride report's.
#[test]
fn comparison_shows_the_edit_and_its_consequences() {
    let dir = tempfile::tempdir().unwrap();
    let base = fs::read_to_string("setups/fsae_2022.toml").unwrap();
    let edited = base.replace("heave_spring = \"20 N/mm\"", "heave_spring = \"25 N/mm\"");
    assert_ne!(base, edited);
    // beside the original so the relative tyre paths resolve
    let other = dir.path().join("edited.toml");
    fs::write(&other, edited.replace("../tire_files/", &format!("{}/tire_files/", env!("CARGO_MANIFEST_DIR"))))
        .unwrap();
    let same = sheet(&["setups/fsae_2022.toml", "--compare", "setups/fsae_2022.toml", "--format", "csv"]);
    let mut reader = csv::Reader::from_reader(same.as_bytes());
    assert_eq!(
        reader.headers().unwrap().iter().collect::<Vec<_>>(),
        ["section", "name", "base", "compare", "delta", "unit"]
    );
    for r in reader.records().map(|r| r.unwrap()) {
        assert!(r[4].is_empty() || r[4].parse::<f64>().unwrap() == 0.0, "{r:?}");
    }

    let out = sheet(&["setups/fsae_2022.toml", "--compare", other.to_str().unwrap(), "--format", "csv"]);
    let mut reader = csv::Reader::from_reader(out.as_bytes());
    let rows: Vec<csv::StringRecord> = reader.records().map(|r| r.unwrap()).collect();
    let delta = |section: &str, name: &str| -> f64 {
        let r = rows.iter().find(|r| &r[0] == section && &r[1] == name).unwrap();
        r[4].parse().unwrap()
    };
    close(delta("axles.front", "heave_spring"), 5_000.0, "edit");
    let mut setup = load_setup(Path::new("setups/fsae_2022.toml")).unwrap();
    let f0 = ride_report(&setupbench::kinematics::resolve(&setup).unwrap()).unwrap().front.sprung_frequency;
    if let Suspension::Decoupled(d) = &mut setup.front.suspension {
        d.heave_spring = setupbench::units::Stiffness::new(25_000.0);
    }
    let f1 = ride_report(&setupbench::kinematics::resolve(&setup).unwrap()).unwrap().front.sprung_frequency;
    assert!((delta("ride_axle.front", "sprung_frequency") - (f1 - f0)).abs() < 1e-10);
    // unchanged rows carry a zero delta
    assert_eq!(delta("ride_axle.rear", "sprung_frequency"), 0.0);

    let md = sheet(&["setups/fsae_2022.toml", "--compare", other.to_str().unwrap()]);
    assert!(md.contains("| heave spring [N/mm] | front | **20.00** | **25.00** | **+5.000** |"), "{md}");
    assert!(md.contains("| heave spring [N/mm] | rear | 35.00 | 35.00 |  |"), "{md}");
    let html = sheet(&["setups/fsae_2022.toml", "--compare", other.to_str().unwrap(), "--format", "html"]);
    assert!(html.contains("<td class=\"changed\">+5.000</td>"), "highlighted delta");
}

#[test]
fn refuses_to_overwrite_without_force() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sheet.md");
    fs::write(&out, "keep me").unwrap();
    let assert = bin().args(["sheet", "setups/fsae_2022.toml", "-o"]).arg(&out).assert().code(2);
    let err = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
    assert!(err.contains("sheet.md: the file exists; give --force to replace it"), "{err}");
    assert_eq!(fs::read_to_string(&out).unwrap(), "keep me");
    bin().args(["sheet", "setups/fsae_2022.toml", "--force", "-o"]).arg(&out).assert().success();
    let written = fs::read_to_string(&out).unwrap();
    assert_eq!(written, sheet(&["setups/fsae_2022.toml"]), "the file holds what stdout would");
    // a new file needs no --force, and nothing but the two files is left behind
    let html = dir.path().join("sheet.html");
    bin().args(["sheet", "setups/fsae_2022.toml", "--format", "html", "-o"]).arg(&html).assert().success();
    assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 2);
}

#[test]
fn bad_input_exits_2_with_a_located_message() {
    let dir = tempfile::tempdir().unwrap();
    let text = fs::read_to_string("setups/club_single_seater.toml").unwrap();
    let bad = dir.path().join("bad.toml");
    fs::write(&bad, text.replace("cold_pressure = \"130 kPa\"", "cold_pressure = \"130 kg\"")).unwrap();
    let line = text.lines().position(|l| l.starts_with("cold_pressure = \"130 kPa\"")).unwrap() + 1;
    let assert = bin().arg("sheet").arg(&bad).assert().code(2);
    let err = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
    assert!(err.contains(&format!("bad.toml:{line}: front.sheet.cold_pressure")), "{err}");
    assert!(err.contains("pressure"), "{err}");

    fs::write(&bad, text.replace("brake_bias = \"58 %\"", "brake_bias = \"158 %\"")).unwrap();
    let err = bin().arg("sheet").arg(&bad).assert().code(2).get_output().stderr.clone();
    let err = String::from_utf8(err).unwrap();
    assert!(err.contains("sheet.brake_bias = \"158 %\": must lie between 0 % and 100 %"), "{err}");

    fs::write(&bad, text.replace("[front.sheet]", "[front.sheet]\npressure_hot = 1")).unwrap();
    let err = String::from_utf8(bin().arg("sheet").arg(&bad).assert().code(2).get_output().stderr.clone()).unwrap();
    assert!(err.contains("pressure_hot"), "{err}");

    bin().args(["sheet", "setups/fsae_2022.toml", "--compare", "no/such.toml"]).assert().code(2);
    bin().args(["sheet", "setups/fsae_2022.toml", "--format", "pdf"]).assert().code(2);
    let missing_dir = dir.path().join("no_such_dir/sheet.md");
    bin().args(["sheet", "setups/fsae_2022.toml", "-o"]).arg(&missing_dir).assert().code(2);
}

/// The pad section is the statics' equilibrium, read back by hand: corner
/// weights are the loads over g, the cross weight (FR + RL) / total and the
/// front weight (FL + FR) / total of those loads (not the statics' own
/// shares), the measured rows the setup's numbers as typed, the
/// differences computed minus measured; camber and toe the equilibrium's,
/// caster the hardpoints' kingpin axis at design; every adjuster listed
/// with its position and `Adjuster::show`.
#[test]
fn pad_rows_are_the_statics_numbers() {
    use setupbench::statics::{Pad, adjusters_of};
    const G: f64 = 9.80665;
    // (setup, measured fl fr rl rr [kg], measured ride heights [m]) as the files type them
    let measured = [
        ("fsae_2022", [46.5, 47.1, 57.5, 56.9], [0.0305, 0.0300, 0.0350, 0.0355]),
        ("road_car_hatchback", [437.0, 431.5, 280.5, 276.0], [0.1395, 0.1405, 0.1500, 0.1505]),
        ("club_single_seater", [122.0, 124.5, 162.5, 160.0], [0.030, 0.030, 0.045, 0.045]),
    ];
    for (name, weights, heights) in measured {
        let file = path(name);
        let rows = csv_rows(&sheet(&[file.to_str().unwrap(), "--format", "csv"]));
        let setup = load_setup(&file).unwrap();
        let resolved = setupbench::kinematics::resolve(&setup).unwrap();
        let eq = Pad::new(&resolved).unwrap().solve().unwrap();
        let c = eq.corners.all();
        let total: f64 = c.iter().map(|c| c.load).sum();
        for (i, corner) in ["fl", "fr", "rl", "rr"].into_iter().enumerate() {
            let section = format!("pad.{corner}");
            let what = format!("{name} {corner}");
            close(value(&rows, &section, "corner_weight"), c[i].load / G, &what);
            close(value(&rows, &section, "corner_weight_measured"), weights[i], &what);
            close(value(&rows, &section, "corner_weight_difference"), c[i].load / G - weights[i], &what);
            let height = c[i].ride_height.unwrap();
            close(value(&rows, &section, "ride_height"), height, &what);
            close(value(&rows, &section, "ride_height_measured"), heights[i], &what);
            close(value(&rows, &section, "ride_height_difference"), height - heights[i], &what);
            close(value(&rows, &section, "spring_force"), c[i].spring_force, &what);
            let alignment = format!("alignment.{corner}");
            close(value(&rows, &alignment, "camber"), c[i].camber, &what);
            close(value(&rows, &alignment, "toe"), c[i].toe, &what);
            // The shipped sheets are near the equilibrium: a few kg, 1 mm.
            assert!((c[i].load / G - weights[i]).abs() < 4.0, "{what}: {} kg", c[i].load / G);
            assert!((height - heights[i]).abs() <= 1e-3, "{what}: {height} m");
        }
        close(value(&rows, "pad_car", "weight"), total / G, name);
        close(value(&rows, "pad_car", "cross_weight"), (c[1].load + c[2].load) / total, name);
        close(value(&rows, "pad_car", "front_weight"), (c[0].load + c[1].load) / total, name);
        let cross = (weights[1] + weights[2]) / weights.iter().sum::<f64>();
        close(value(&rows, "pad_car", "cross_weight_measured"), cross, name);
        close(value(&rows, "pad_car", "rake"), eq.rake.unwrap(), name);

        let caster = (0..2).map(|a| resolved.kinematics(a).map(|k| k.heave.caster));
        for (axle, caster) in [["fl", "fr"], ["rl", "rr"]].into_iter().zip(caster) {
            for corner in axle {
                let row = rows.iter().find(|r| r.0 == format!("alignment.{corner}") && r.1 == "caster").unwrap();
                match caster {
                    Some(k) => close(row.2.parse().unwrap(), k, name),
                    None => assert_eq!(row.2, "", "{name}: no hardpoints, no sheet.caster"),
                }
            }
        }

        let adjusters = adjusters_of(&setup);
        assert!(adjusters.len() >= 4, "{name}: {} adjusters", adjusters.len());
        for a in adjusters {
            let key = a.to_string();
            close(value(&rows, "adjusters.position", &key), a.position(&setup), &key);
            let shown = rows.iter().find(|r| r.0 == "adjusters.setting" && r.1 == key).unwrap();
            assert_eq!((shown.2.clone(), shown.3.as_str()), (a.show(&setup, a.position(&setup)), ""), "{key}");
        }
    }
    // The layouts' adjusters: the decoupled FSAE car's perch is the axle's
    // heave spring, no bar, clicks on its heave and roll dampers; the road
    // car (no hardpoints) perches, bars and the clicks of its corner dampers.
    let names = |name: &str| -> Vec<String> {
        adjusters_of(&load_setup(&path(name)).unwrap()).iter().map(ToString::to_string).collect()
    };
    let fsae = names("fsae_2022");
    assert!(fsae.contains(&"front_perch".to_string()) && fsae.contains(&"rr_camber_shim".to_string()), "{fsae:?}");
    assert!(!fsae.iter().any(|n| n.ends_with("_bar") || n.ends_with("_packer")), "{fsae:?}");
    assert!(fsae.contains(&"front_heave_clicks".to_string()) && fsae.contains(&"rear_roll_clicks".to_string()));
    assert_eq!(
        names("road_car_hatchback"),
        ["fl_perch", "fr_perch", "front_bar", "front_clicks", "rl_perch", "rr_perch", "rear_bar", "rear_clicks"]
    );
}

/// A setup copied into `dir` with `edit` applied and its tyre files named
/// by absolute path (so it reads them from anywhere).
fn edited_copy(dir: &Path, name: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let text = fs::read_to_string(path(name)).unwrap();
    let tyres = fs::canonicalize("tire_files").unwrap();
    let text = edit(text.replace("../tire_files", tyres.to_str().unwrap()));
    let out = dir.join(format!("{name}.toml"));
    fs::write(&out, text).unwrap();
    out
}

/// Fuel, hot pressures, spring part numbers and notes on the sheet: the
/// fuel adds its mass to the car on the pad and to the total; the text
/// fields print as written; the notes are a box (Markdown fence, HTML
/// bordered div) and an empty box with room to write when absent.
#[test]
fn fuel_pressures_parts_and_notes() {
    let dir = tempfile::tempdir().unwrap();
    let file = edited_copy(dir.path(), "club_single_seater", |t| {
        t.replace(
            "[geometry]",
            "[fuel]\nmass = \"40 kg\"\nx_from_front_axle = \"1.5 m\"\ncg_height = \"0.25 m\"\n\n[geometry]",
        )
        .replace(
            "[front.sheet]\n",
            "[front.sheet]\nhot_pressure = [\"152 kPa\", \"154 kPa\"]\nspring_part = \"7in 65N ```x```\"\n",
        )
        .replace(
            "brake_bias = \"58 %\"",
            "brake_bias = \"58 %\"\nnotes = \"understeer in T3\\nfront bar +1 ```next run```\"",
        )
    });
    let rows = csv_rows(&sheet(&[file.to_str().unwrap(), "--format", "csv"]));
    close(value(&rows, "car_settings", "fuel_mass"), 40.0, "fuel");
    close(value(&rows, "car_settings", "fuel_x_from_front_axle"), 1.5, "fuel x");
    // car 500 kg + driver 70 kg + fuel 40 kg, on the pad and in the total
    close(value(&rows, "car_settings", "total_mass"), 610.0, "total");
    assert!((value(&rows, "pad_car", "weight") - 610.0).abs() < 1e-9, "the statics carries the fuel");
    // CG height by the lever rule: car 500 kg at its cg_height, driver 70 kg, fuel 40 kg
    let setup = load_setup(&file).unwrap();
    let (car_h, driver_h) = (setup.mass.cg_height.si(), setup.driver.as_ref().unwrap().cg_height.si());
    close(
        value(&rows, "car_settings", "cg_height_loaded"),
        (500.0 * car_h + 70.0 * driver_h + 40.0 * 0.25) / 610.0,
        "cg",
    );
    close(value(&rows, "corners.fl", "hot_pressure"), 152_000.0, "hot");
    close(value(&rows, "corners.fr", "hot_pressure"), 154_000.0, "hot");
    let text = |s: &str, n: &str| rows.iter().find(|r| r.0 == s && r.1 == n).unwrap().2.clone();
    assert_eq!(text("axles.front", "spring_part"), "7in 65N ```x```");
    assert_eq!(text("notes", "notes"), "understeer in T3\nfront bar +1 ```next run```");

    let md = sheet(&[file.to_str().unwrap()]);
    // A fence longer than the notes' own backtick runs, which cannot close it.
    assert!(md.contains("## Notes\n\n````text\nundersteer in T3\nfront bar +1 ```next run```\n````\n"), "{md}");
    let html = sheet(&[file.to_str().unwrap(), "--format", "html"]);
    assert!(html.contains("<div class=\"notes\">understeer in T3\nfront bar +1 ```next run```</div>"), "{html}");
    // Without notes: an empty box to write in.
    let md = sheet(&["setups/fsae_2022.toml"]);
    assert!(md.contains(&format!("## Notes\n\n```text\n{}```\n", "\n".repeat(6))), "{md}");
    let html = sheet(&["setups/fsae_2022.toml", "--format", "html"]);
    assert!(html.contains("<div class=\"notes\"></div>") && html.contains("min-height: 40mm"), "{html}");
}

/// The new fields are checked like the old: a fuel load outside the
/// wheelbase, a negative fuel mass and a hot pressure out of range are
/// exit 2 naming the field and the value.
#[test]
fn fuel_and_hot_pressure_are_validated() {
    let dir = tempfile::tempdir().unwrap();
    fn fuel(x: &'static str, m: &'static str) -> Box<dyn Fn(String) -> String> {
        Box::new(move |t: String| {
            let table = format!("[fuel]\nmass = \"{m}\"\nx_from_front_axle = \"{x}\"\ncg_height = \"0.25 m\"\n\n");
            t.replace("[geometry]", &(table + "[geometry]"))
        })
    }
    for (edit, expected) in [
        (fuel("3 m", "40 kg"), "fuel.x_from_front_axle"),
        (fuel("1.5 m", "-4 kg"), "fuel.mass"),
        (
            Box::new(|t: String| t.replace("[front.sheet]\n", "[front.sheet]\nhot_pressure = \"1200 kPa\"\n")),
            "front.sheet.hot_pressure",
        ),
    ] {
        let file = edited_copy(dir.path(), "club_single_seater", edit);
        let out = bin().arg("sheet").arg(&file).assert().code(2).get_output().stderr.clone();
        let err = String::from_utf8(out).unwrap();
        assert!(err.contains(expected), "{expected}: {err}");
    }
}

/// When the statics finds no equilibrium (a pushrod lengthened past what
/// the linkage reaches) the sheet still prints, its pad section says why
/// and leaves the computed cells empty; the measured ones remain.
#[test]
fn a_failed_statics_is_a_note_not_a_failed_sheet() {
    let dir = tempfile::tempdir().unwrap();
    let file = edited_copy(dir.path(), "fsae_2022", |t| {
        t.replace(
            "[front.adjusters.pushrod]\nposition = [\"0 mm\", \"0 mm\"]\nrange = [\"-5 mm\", \"5 mm\"]",
            "[front.adjusters.pushrod]\nposition = \"150 mm\"\nrange = [\"-5 mm\", \"150 mm\"]",
        )
    });
    let rows = csv_rows(&sheet(&[file.to_str().unwrap(), "--format", "csv"]));
    let cell = |s: &str, n: &str| rows.iter().find(|r| r.0 == s && r.1 == n).unwrap().2.clone();
    assert_eq!(cell("pad.fl", "corner_weight"), "");
    assert_eq!(cell("pad_car", "cross_weight"), "");
    assert_eq!(cell("alignment.fl", "camber"), "");
    close(value(&rows, "pad.fl", "corner_weight_measured"), 46.5, "measured");
    let md = sheet(&[file.to_str().unwrap()]);
    assert!(md.contains("_no static equilibrium: front: the linkage does not reach"), "{md}");
}
