//! A study or sensitivity table as one self-contained HTML file (inline
//! CSS and SVG, nothing to fetch): for a two-parameter grid a filled
//! contour of every metric on every scenario, for a sensitivity table a
//! tornado chart per metric, then the table itself (SI, as the CSV).

use super::StudyError;
use super::plots::{contour, tornado};
use super::sensitivity::Sensitivities;
use super::table::{Cell, StudyTable};
use crate::sheet::html::escape;

const STYLE: &str = "
body { font-family: 'DejaVu Sans', Arial, Helvetica, sans-serif; font-size: 10pt; color: #111; margin: 0 auto; max-width: 250mm; padding: 8mm; }
h1 { font-size: 16pt; } h2 { font-size: 11pt; border-bottom: 1px solid #888; }
table { border-collapse: collapse; } th, td { border: 1px solid #bbb; padding: 0.4mm 1.5mm; text-align: right; }
th { background: #eee; } td.text { text-align: left; }
figure { display: inline-block; width: 48%; margin: 1mm 0; vertical-align: top; }
figure svg { width: 100%; height: auto; } figcaption { font-size: 9pt; color: #333; }
";

fn page(title: &str, body: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<title>{t}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<h1>{t}</h1>\n{body}</body>\n</html>\n",
        t = escape(title)
    )
}

fn figure(caption: &str, svg: &str) -> String {
    format!("<figure>\n{svg}\n<figcaption>{}</figcaption>\n</figure>\n", escape(caption))
}

fn cell_text(c: &Cell) -> (String, bool) {
    match c {
        Cell::Int(i) => (i.to_string(), false),
        Cell::Num(x) => (format!("{}", crate::units::round_significant(*x, 6)), false),
        Cell::Text(t) => (escape(t), true),
        Cell::Empty => ("-".into(), false),
    }
}

fn html_table(columns: &[String], rows: &[Vec<Cell>]) -> String {
    let mut out = String::from("<table>\n<tr>");
    for c in columns {
        out.push_str(&format!("<th>{}</th>", escape(c)));
    }
    out.push_str("</tr>\n");
    for row in rows {
        out.push_str("<tr>");
        for c in row {
            let (text, is_text) = cell_text(c);
            out.push_str(if is_text { "<td class=\"text\">" } else { "<td>" });
            out.push_str(&text);
            out.push_str("</td>");
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</table>\n");
    out
}

fn sorted_levels(values: impl Iterator<Item = f64>) -> Vec<f64> {
    let mut v: Vec<f64> = values.collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

/// Contours of a two-parameter grid: (caption, svg) per metric and scenario;
/// empty when the table is not a full two-parameter grid.
fn contours(t: &StudyTable) -> Result<Vec<(String, String)>, StudyError> {
    if t.parameter_names().len() != 2 {
        return Ok(Vec::new());
    }
    let num = |c: &Cell| if let Cell::Num(x) = c { Some(*x) } else { None };
    let sc = t.scenario_column();
    let x = sorted_levels(t.rows.iter().filter_map(|r| num(&r[1])));
    let y = sorted_levels(t.rows.iter().filter_map(|r| num(&r[2])));
    let mut scenarios: Vec<String> = Vec::new();
    for r in &t.rows {
        if let Cell::Text(s) = &r[sc]
            && !scenarios.contains(s)
        {
            scenarios.push(s.clone());
        }
    }
    if x.len() < 2 || y.len() < 2 || t.rows.len() != x.len() * y.len() * scenarios.len() {
        return Ok(Vec::new());
    }
    let status = t.columns.len() - 2;
    let mut out = Vec::new();
    for (m, metric) in t.metric_names().iter().enumerate() {
        for s in &scenarios {
            let mut grid = vec![vec![None; y.len()]; x.len()];
            for r in t.rows.iter().filter(|r| matches!(&r[sc], Cell::Text(n) if n == s)) {
                let (Some(a), Some(b)) = (num(&r[1]), num(&r[2])) else { continue };
                let i = x.partition_point(|v| *v < a);
                let j = y.partition_point(|v| *v < b);
                let ok = matches!(&r[status], Cell::Text(t) if t == "ok");
                grid[i][j] = if ok { num(&r[sc + 1 + m]) } else { None };
            }
            let names = t.parameter_names();
            let svg = contour(&x, &y, &grid, &format!("{} [SI]", names[0]), &format!("{} [SI]", names[1]))?;
            out.push((format!("{metric} on {s} (blue low, red high, grey infeasible)"), svg));
        }
    }
    Ok(out)
}

/// The study's HTML page.
pub fn study_html(t: &StudyTable, title: &str) -> Result<String, StudyError> {
    let mut body = format!("<p>study {}: {} rows</p>\n", escape(&t.study), t.rows.len());
    let plots = contours(t)?;
    if !plots.is_empty() {
        body.push_str("<h2>Contours</h2>\n");
        for (caption, svg) in &plots {
            body.push_str(&figure(caption, svg));
        }
    }
    body.push_str("<h2>Rows (SI)</h2>\n");
    body.push_str(&html_table(&t.columns, &t.rows));
    Ok(page(title, &body))
}

/// The sensitivity table's HTML page: a tornado chart per metric and scenario.
pub fn sensitivity_html(s: &Sensitivities, title: &str) -> Result<String, StudyError> {
    let mut body = format!(
        "<p>study {}: elasticities by central differences, relative step {}</p>\n<h2>Tornado charts</h2>\n",
        escape(&s.study),
        s.step
    );
    let mut groups: Vec<(&str, &str)> = Vec::new();
    for r in &s.rows {
        if !groups.contains(&(r.metric.as_str(), r.scenario.as_str())) {
            groups.push((&r.metric, &r.scenario));
        }
    }
    for (metric, scenario) in &groups {
        let bars: Vec<(String, f64)> = s
            .rows
            .iter()
            .filter(|r| r.metric == *metric && r.scenario == *scenario)
            .filter_map(|r| r.elasticity.map(|e| (r.parameter.clone(), e)))
            .collect();
        let svg = tornado(&bars, &format!("elasticity of {metric} [-]"))?;
        let on = if *scenario == "-" { String::new() } else { format!(" on {scenario}") };
        body.push_str(&figure(&format!("{metric}{on}"), &svg));
    }
    let columns: Vec<String> =
        ["metric", "scenario", "rank", "parameter", "parameter_value", "metric_value", "elasticity"]
            .map(String::from)
            .to_vec();
    let num = |x: Option<f64>| x.map_or(Cell::Empty, Cell::Num);
    let rows: Vec<Vec<Cell>> = s
        .rows
        .iter()
        .map(|r| {
            vec![
                Cell::Text(r.metric.clone()),
                Cell::Text(r.scenario.clone()),
                Cell::Int(r.rank as u64),
                Cell::Text(r.parameter.clone()),
                Cell::Num(r.parameter_value),
                num(r.metric_value),
                num(r.elasticity),
            ]
        })
        .collect();
    body.push_str("<h2>Elasticities</h2>\n");
    body.push_str(&html_table(&columns, &rows));
    Ok(page(title, &body))
}
