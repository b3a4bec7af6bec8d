//! Plot helpers shared by the chart tabs (Tyre, Road, Dampers): axis
//! bounds with tick labels on round numbers, log10 axes (the data is
//! plotted as log10 values and the ticks are labelled with the decades),
//! and a parameter panel (label, value, the selected row highlighted) that
//! the tabs step with `up`/`down` and `+`/`-`.

use ratatui::Frame;
use ratatui::layout::{Constraint, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::Marker;
use ratatui::text::Span;
use ratatui::widgets::{Axis, Block, Borders, Dataset, GraphType, Row, Table};

/// Line colours of the curves of a family, in order.
pub const PALETTE: [Color; 6] = [Color::Cyan, Color::Yellow, Color::Magenta, Color::Green, Color::Blue, Color::Red];

/// A step of the 1-2-5 series near `span / 4`: tick spacing for an axis
/// spanning `span` (> 0).
pub fn tick_step(span: f64) -> f64 {
    let raw = span / 4.0;
    let decade = 10f64.powf(raw.log10().floor());
    let mantissa = raw / decade;
    let nice = if mantissa < 1.5 {
        1.0
    } else if mantissa < 3.5 {
        2.0
    } else if mantissa < 7.5 {
        5.0
    } else {
        10.0
    };
    nice * decade
}

/// Bounds `[lo, hi]` widened outwards to multiples of the tick step, and
/// the step. A degenerate range (`lo == hi`) is widened by one unit of its
/// magnitude so an axis is always drawable.
pub fn nice_bounds(lo: f64, hi: f64) -> ([f64; 2], f64) {
    let (mut lo, mut hi) = if lo.is_finite() && hi.is_finite() { (lo.min(hi), lo.max(hi)) } else { (0.0, 1.0) };
    if hi - lo <= f64::EPSILON * hi.abs().max(lo.abs()).max(1.0) {
        let pad = hi.abs().max(1.0) * 0.5;
        lo -= pad;
        hi += pad;
    }
    let step = tick_step(hi - lo);
    ([(lo / step).floor() * step, (hi / step).ceil() * step], step)
}

/// Text of a tick value: at most six decimals, trailing zeros cut (`0.15`, `-15`, `0`).
pub fn tick_label(value: f64) -> String {
    let text = format!("{value:.6}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" { "0".into() } else { text.to_string() }
}

/// Linear y axis over the data range `lo..hi`: round bounds, a label on
/// every tick (every other one when there are more than six).
pub fn linear_y_axis(title: &str, lo: f64, hi: f64) -> Axis<'static> {
    let ([a, b], step) = nice_bounds(lo, hi);
    let ticks = ((b - a) / step).round() as usize;
    let every = if ticks > 6 { 2 } else { 1 };
    let labels: Vec<Span> = (0..=ticks)
        .map(|i| if i % every == 0 || i == ticks { tick_label(a + step * i as f64) } else { String::new() })
        .map(Span::raw)
        .collect();
    Axis::default().title(title.to_string()).bounds([a, b]).labels(labels).style(Style::new().fg(Color::Gray))
}

/// Linear x axis over the data range `lo..hi`: round bounds labelled at
/// both ends and the middle. (ratatui spaces intermediate x labels by
/// width / count rather than width / (count - 1); with three labels the
/// middle one is centred exactly.)
pub fn linear_x_axis(title: &str, lo: f64, hi: f64) -> Axis<'static> {
    let ([a, b], _) = nice_bounds(lo, hi);
    let labels = [a, 0.5 * (a + b), b].map(|v| Span::raw(tick_label(v)));
    Axis::default().title(title.to_string()).bounds([a, b]).labels(labels.to_vec()).style(Style::new().fg(Color::Gray))
}

/// Log10 axis over whole decades `10^lo_decade .. 10^hi_decade`; the data
/// must be given as log10 values. Ticks are labelled `1e-6`, `0.01`, `1`.
pub fn log_axis(title: &str, lo_decade: i32, hi_decade: i32) -> Axis<'static> {
    let hi_decade = hi_decade.max(lo_decade + 1);
    let labels: Vec<Span> = (lo_decade..=hi_decade).map(|d| Span::raw(decade_label(d))).collect();
    Axis::default()
        .title(title.to_string())
        .bounds([f64::from(lo_decade), f64::from(hi_decade)])
        .labels(labels)
        .style(Style::new().fg(Color::Gray))
}

/// `10^d` written compactly: `0.01`, `0.1`, `1`, `10` for |d| <= 2, else `1e-6`.
pub fn decade_label(d: i32) -> String {
    match d {
        -2 => "0.01".into(),
        -1 => "0.1".into(),
        0 => "1".into(),
        1 => "10".into(),
        2 => "100".into(),
        _ => format!("1e{d}"),
    }
}

/// The decades enclosing positive values `lo..hi`: (floor log10 lo, ceil log10 hi).
pub fn decades(lo: f64, hi: f64) -> (i32, i32) {
    let lo = lo.max(f64::MIN_POSITIVE).log10().floor() as i32;
    let hi = hi.max(f64::MIN_POSITIVE).log10().ceil() as i32;
    (lo, hi.max(lo + 1))
}

/// Points mapped to (log10 x, log10 y); points with a non-positive
/// coordinate are dropped (they have no place on a log axis).
pub fn log_points(points: impl IntoIterator<Item = (f64, f64)>) -> Vec<(f64, f64)> {
    points.into_iter().filter(|(x, y)| *x > 0.0 && *y > 0.0).map(|(x, y)| (x.log10(), y.log10())).collect()
}

/// A line dataset in braille.
pub fn line<'a>(name: String, data: &'a [(f64, f64)], color: Color) -> Dataset<'a> {
    Dataset::default()
        .name(name)
        .marker(Marker::Braille)
        .graph_type(GraphType::Line)
        .style(Style::new().fg(color))
        .data(data)
}

/// Smallest and largest of `values` (NaN ignored); `(0, 0)` when empty.
pub fn range(values: impl IntoIterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if lo.is_finite() { (lo, hi) } else { (0.0, 0.0) }
}

/// One row of a parameter panel.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamRow {
    pub label: String,
    pub value: String,
}

impl ParamRow {
    pub fn new(label: impl Into<String>, value: impl Into<String>) -> ParamRow {
        ParamRow { label: label.into(), value: value.into() }
    }
}

/// Draw a parameter panel: the selected row reversed, a hint in the title.
pub fn render_params(frame: &mut Frame, area: Rect, title: &str, rows: &[ParamRow], selected: usize) {
    // The label column as wide as the longest label; a value that does not
    // fit is shortened, a path from the left so its file name stays.
    let label_w = rows.iter().map(|r| r.label.chars().count()).max().unwrap_or(0).max(16) as u16;
    let value_w = area.width.saturating_sub(label_w + 3) as usize;
    let table_rows: Vec<Row> = rows
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let style = if i == selected {
                Style::new().add_modifier(Modifier::REVERSED | Modifier::BOLD)
            } else {
                Style::new()
            };
            let value = if r.value.contains('/') {
                crate::tui::text::shorten_left(&r.value, value_w)
            } else {
                crate::tui::text::shorten_right(&r.value, value_w)
            };
            Row::new([r.label.clone(), value]).style(style)
        })
        .collect();
    let table = Table::new(table_rows, [Constraint::Length(label_w), Constraint::Min(8)])
        .block(Block::new().borders(Borders::ALL).title(format!(" {title} (up/down select, +/- change) ")));
    frame.render_widget(table, area);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_cover_the_data() {
        // -7300..7300 N: a quarter of the span is 3650, the 1-2-5 step above it 5000.
        let ([a, b], step) = nice_bounds(-7300.0, 7300.0);
        assert_eq!(step, 5000.0);
        assert_eq!([a, b], [-10000.0, 10000.0]);
        let ([a, b], step) = nice_bounds(0.0, 0.27);
        assert_eq!(step, 0.05);
        assert!(a == 0.0 && (b - 0.3).abs() < 1e-12);
        assert_eq!(tick_label(0.15000000000000002), "0.15");
        assert_eq!(tick_label(-0.0), "0");
        assert_eq!(tick_label(-15.0), "-15");
        assert_eq!(tick_label(2.5), "2.5");
        // A constant series still gets a drawable axis around it.
        let ([a, b], _) = nice_bounds(3.0, 3.0);
        assert!(a < 3.0 && b > 3.0);
    }

    #[test]
    fn log_helpers() {
        assert_eq!(decades(0.011, 2.83), (-2, 1));
        assert_eq!(decades(3.2e-8, 4.1e-3), (-8, -2));
        assert_eq!(decade_label(-6), "1e-6");
        assert_eq!(decade_label(-1), "0.1");
        let p = log_points([(0.1, 1e-6), (0.0, 1.0), (1.0, -1.0)]);
        assert_eq!(p.len(), 1, "non-positive points have no log coordinates");
        assert!((p[0].0 + 1.0).abs() < 1e-15 && (p[0].1 + 6.0).abs() < 1e-15);
    }
}
