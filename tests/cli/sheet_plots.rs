//! The sheet's plots as drawn: in the HTML sheet of every shipped setup, no
//! two text labels of a plot overlap (tick labels, axis descriptions,
//! legend), and every legend entry names a line that is drawn and not
//! hidden under another. Both are read from the SVG the sheet embeds.

use assert_cmd::Command;

const SETUPS: [&str; 3] = ["fsae_2022", "road_car_hatchback", "club_single_seater"];

/// Advance of one character as a share of the font size: 0.6 em is wider
/// than every digit, the minus sign and the lower-case letters the labels
/// use in DejaVu Sans or Arial (digits 0.556-0.636 em), so an estimated box
/// holds the drawn text (the estimate errs towards finding an overlap).
const ADVANCE: f64 = 0.64;
/// Ascent and descent of the text box as shares of the font size.
const ASCENT: f64 = 0.76;
const DESCENT: f64 = 0.24;

fn html(name: &str) -> String {
    let out = Command::cargo_bin("setupbench")
        .unwrap()
        .args(["sheet", &format!("setups/{name}.toml"), "--format", "html"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{name}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

/// An axis-aligned box [px].
#[derive(Debug, Clone, Copy)]
struct Box2 {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
}

impl Box2 {
    fn overlaps(&self, o: &Box2) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }
}

fn attr(n: &roxmltree::Node, name: &str) -> f64 {
    n.attribute(name).unwrap_or_else(|| panic!("<{}> without {name}", n.tag_name().name())).parse().unwrap()
}

/// `dy` in px: `0.76em`, `-0.5ex` (an ex taken as half an em).
fn dy(text: &str, size: f64) -> f64 {
    if let Some(em) = text.strip_suffix("em") {
        em.parse::<f64>().unwrap() * size
    } else if let Some(ex) = text.strip_suffix("ex") {
        ex.parse::<f64>().unwrap() * size / 2.0
    } else {
        text.parse().unwrap()
    }
}

/// The box a `<text>` element covers, from its position, anchor, font
/// size, `dy` and a `rotate(a, cx, cy)` transform (plotters' vertical
/// axis description).
fn text_box(n: &roxmltree::Node) -> (String, Box2) {
    let text = n.text().unwrap_or("").trim().to_string();
    let size = attr(n, "font-size");
    let (x, y) = (attr(n, "x"), attr(n, "y") + n.attribute("dy").map_or(0.0, |d| dy(d, size)));
    let width = text.chars().count() as f64 * ADVANCE * size;
    let (x0, x1) = match n.attribute("text-anchor").unwrap_or("start") {
        "middle" => (x - width / 2.0, x + width / 2.0),
        "end" => (x - width, x),
        _ => (x, x + width),
    };
    let b = Box2 { x0, x1, y0: y - ASCENT * size, y1: y + DESCENT * size };
    let Some(t) = n.attribute("transform") else { return (text, b) };
    let args: Vec<f64> =
        t.trim_start_matches("rotate(").trim_end_matches(')').split(',').map(|a| a.trim().parse().unwrap()).collect();
    let (angle, cx, cy) = (args[0].to_radians(), args[1], args[2]);
    let turn = |px: f64, py: f64| {
        let (dx, dy) = (px - cx, py - cy);
        (cx + dx * angle.cos() - dy * angle.sin(), cy + dx * angle.sin() + dy * angle.cos())
    };
    let corners = [turn(b.x0, b.y0), turn(b.x1, b.y0), turn(b.x0, b.y1), turn(b.x1, b.y1)];
    let fold =
        |f: fn(f64, f64) -> f64, pick: fn(&(f64, f64)) -> f64, start: f64| corners.iter().map(pick).fold(start, f);
    let rotated = Box2 {
        x0: fold(f64::min, |c| c.0, f64::INFINITY),
        x1: fold(f64::max, |c| c.0, f64::NEG_INFINITY),
        y0: fold(f64::min, |c| c.1, f64::INFINITY),
        y1: fold(f64::max, |c| c.1, f64::NEG_INFINITY),
    };
    (text, rotated)
}

fn points(n: &roxmltree::Node) -> Vec<(f64, f64)> {
    n.attribute("points")
        .unwrap_or("")
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

fn svgs(html: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = html;
    while let Some(start) = rest.find("<svg") {
        let end = rest[start..].find("</svg>").unwrap() + start + "</svg>".len();
        out.push(rest[start..end].to_string());
        rest = &rest[end..];
    }
    out
}

/// No two labels of a plot overlap: the transmissibility plot's log axis
/// once labelled 5, 6, 7, 8, 9, 10 (and 10 twice) within 60 px.
#[test]
fn plot_labels_do_not_overlap() {
    for name in SETUPS {
        for (i, svg) in svgs(&html(name)).iter().enumerate() {
            let doc = roxmltree::Document::parse(svg).unwrap();
            let boxes: Vec<(String, Box2)> =
                doc.descendants().filter(|n| n.has_tag_name("text")).map(|n| text_box(&n)).collect();
            assert!(boxes.len() >= 6, "{name} plot {i}: {} labels", boxes.len());
            for (a, (ta, ba)) in boxes.iter().enumerate() {
                for (tb, bb) in &boxes[a + 1..] {
                    assert!(!ba.overlaps(bb), "{name} plot {i}: {ta:?} {ba:?} overlaps {tb:?} {bb:?}");
                }
            }
        }
    }
}

/// Every legend entry has its line in the plot, and no line is drawn over
/// by a later one with the same points (the club car's damper legend once
/// listed fl, fr, rl, rr over two visible lines: each rear damper's curve
/// covered the other's).
#[test]
fn every_legend_entry_is_a_visible_line() {
    let mut legends = 0;
    for name in SETUPS {
        for (i, svg) in svgs(&html(name)).iter().enumerate() {
            let doc = roxmltree::Document::parse(svg).unwrap();
            // The legend: the framed rectangle drawn with a black stroke.
            let Some(frame) = doc.descendants().find(|n| {
                n.has_tag_name("rect")
                    && n.attribute("stroke") == Some("#000000")
                    && n.attribute("fill") == Some("none")
            }) else {
                continue;
            };
            legends += 1;
            let b = Box2 {
                x0: attr(&frame, "x"),
                x1: attr(&frame, "x") + attr(&frame, "width"),
                y0: attr(&frame, "y"),
                y1: attr(&frame, "y") + attr(&frame, "height"),
            };
            let inside = |p: &(f64, f64)| p.0 >= b.x0 && p.0 <= b.x1 && p.1 >= b.y0 && p.1 <= b.y1;
            let lines: Vec<(String, Vec<(f64, f64)>)> = doc
                .descendants()
                .filter(|n| n.has_tag_name("polyline"))
                .map(|n| (n.attribute("stroke").unwrap_or("").to_string(), points(&n)))
                .collect();
            let (samples, series): (Vec<_>, Vec<_>) =
                lines.into_iter().partition(|(_, p)| p.len() == 2 && p.iter().all(inside));
            let labels = doc
                .descendants()
                .filter(|n| n.has_tag_name("text"))
                .filter(|n| inside(&(attr(n, "x"), attr(n, "y"))))
                .count();
            assert_eq!(samples.len(), labels, "{name} plot {i}: one line sample per legend label");
            for (colour, _) in &samples {
                let drawn = series.iter().position(|(c, _)| c == colour);
                let k = drawn.unwrap_or_else(|| panic!("{name} plot {i}: legend colour {colour} has no line"));
                let covered = series[k + 1..].iter().any(|(c, p)| c != colour && *p == series[k].1);
                assert!(!covered, "{name} plot {i}: the {colour} line is drawn over by a later one");
            }
        }
    }
    assert!(legends >= 6, "damper and transmissibility legends of three setups: {legends}");
}
