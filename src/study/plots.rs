//! The study's plots as standalone SVG, drawn with `plotters` in the
//! setup sheet's style (its size, palette and axis padding,
//! `sheet::plots`):
//!
//! - filled contour of one metric over a two-parameter grid: each grid
//!   node's cell (reaching half-way to its neighbours) filled with one of
//!   ten colour bands between the metric's least and greatest value, blue
//!   (low) to red (high); infeasible points grey;
//! - tornado chart of one metric's elasticities: one bar per parameter,
//!   largest |elasticity| on top.

use plotters::coord::ranged1d::AsRangedCoord;
use plotters::prelude::*;

use super::StudyError;
use crate::sheet::plots::{COLOURS, SIZE, bounds};

fn failed(e: impl std::fmt::Display) -> StudyError {
    StudyError::Internal(format!("plot: {e}"))
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;
type Chart<'a, 'b, X, Y> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<X, Y>>;

/// An SVG of the sheet's plot size, white, drawn by `draw`.
fn svg(draw: impl FnOnce(&Area) -> Result<(), StudyError>) -> Result<String, StudyError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(failed)?;
        draw(&root)?;
        root.present().map_err(failed)?;
    }
    Ok(svg)
}

/// Cartesian axes over `x` and `y` with the sheet's margins.
fn axes<'a, 'b, X: AsRangedCoord, Y: AsRangedCoord>(
    root: &'a Area<'b>,
    y_label_area: u32,
    x: X,
    y: Y,
) -> Result<Chart<'a, 'b, X::CoordDescType, Y::CoordDescType>, StudyError> {
    ChartBuilder::on(root)
        .margin(10)
        .x_label_area_size(36)
        .y_label_area_size(y_label_area)
        .build_cartesian_2d(x, y)
        .map_err(failed)
}

/// Colour bands of the contour.
const BANDS: usize = 10;

/// Band colour of `t` in 0..1: blue through white to red.
fn band_colour(t: f64) -> RGBColor {
    let band = ((t * BANDS as f64).floor() as usize).min(BANDS - 1);
    let s = (band as f64 + 0.5) / BANDS as f64;
    let (low, high) = (COLOURS[0], COLOURS[1]);
    let mix = |a: u8, b: u8, u: f64| (a as f64 + (b as f64 - a as f64) * u).round() as u8;
    if s < 0.5 {
        let u = s / 0.5;
        RGBColor(mix(low.0, 255, u), mix(low.1, 255, u), mix(low.2, 255, u))
    } else {
        let u = (s - 0.5) / 0.5;
        RGBColor(mix(255, high.0, u), mix(255, high.1, u), mix(255, high.2, u))
    }
}

/// Cell edges of grid levels `x` (sorted): half-way between neighbours.
fn edges(x: &[f64]) -> Vec<f64> {
    let n = x.len();
    if n == 1 {
        let half = (x[0].abs() * 0.05).max(1e-9);
        return vec![x[0] - half, x[0] + half];
    }
    let mut e = vec![x[0] - (x[1] - x[0]) / 2.0];
    e.extend(x.windows(2).map(|w| (w[0] + w[1]) / 2.0));
    e.push(x[n - 1] + (x[n - 1] - x[n - 2]) / 2.0);
    e
}

/// Filled contour of `values[i][j]` (`None`: infeasible) over levels `x`
/// (first parameter) and `y` (second), axes labelled `x_desc`, `y_desc`.
pub fn contour(
    x: &[f64],
    y: &[f64],
    values: &[Vec<Option<f64>>],
    x_desc: &str,
    y_desc: &str,
) -> Result<String, StudyError> {
    let (xe, ye) = (edges(x), edges(y));
    let (lo, hi) = bounds(values.iter().flatten().flatten().copied());
    svg(|root| {
        let mut chart = axes(root, 64, xe[0]..xe[xe.len() - 1], ye[0]..ye[ye.len() - 1])?;
        chart
            .configure_mesh()
            .disable_mesh()
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 16))
            .x_desc(x_desc)
            .y_desc(y_desc)
            .draw()
            .map_err(failed)?;
        let cells = (0..x.len()).flat_map(|i| (0..y.len()).map(move |j| (i, j)));
        chart
            .draw_series(cells.map(|(i, j)| {
                let colour = match values[i][j] {
                    Some(v) if v.is_finite() => band_colour((v - lo) / (hi - lo)),
                    _ => RGBColor(190, 190, 190),
                };
                Rectangle::new([(xe[i], ye[j]), (xe[i + 1], ye[j + 1])], colour.filled())
            }))
            .map_err(failed)?;
        Ok(())
    })
}

/// Tornado chart of `bars` (parameter, elasticity), in the order given
/// (largest first: drawn on top).
pub fn tornado(bars: &[(String, f64)], x_desc: &str) -> Result<String, StudyError> {
    let reach = bars.iter().map(|(_, e)| e.abs()).fold(0.0, f64::max).max(1e-9) * 1.1;
    let n = bars.len().max(1);
    let names: Vec<String> = bars.iter().map(|(name, _)| name.clone()).collect();
    svg(|root| {
        let mut chart = axes(root, 20, -reach..reach, 0.0..n as f64)?;
        chart
            .configure_mesh()
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .light_line_style(RGBColor(235, 235, 235))
            .y_labels(0)
            .x_desc(x_desc)
            .draw()
            .map_err(failed)?;
        let slot = |k: usize| (n - 1 - k) as f64;
        chart
            .draw_series(bars.iter().enumerate().map(|(k, (_, e))| {
                let colour = if *e >= 0.0 { COLOURS[1] } else { COLOURS[0] };
                Rectangle::new([(0.0, slot(k) + 0.15), (*e, slot(k) + 0.85)], colour.filled())
            }))
            .map_err(failed)?;
        // Names at the left edge, over the bars.
        chart
            .draw_series(names.iter().enumerate().map(|(k, name)| {
                Text::new(name.clone(), (-0.98 * reach, slot(k) + 0.7), ("sans-serif", 14).into_font())
            }))
            .map_err(failed)?;
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edges_bisect_the_levels_and_bands_run_blue_to_red() {
        assert_eq!(edges(&[1.0, 2.0, 4.0]), vec![0.5, 1.5, 3.0, 5.0]);
        let (low, high) = (band_colour(0.0), band_colour(1.0));
        assert!(low.2 > low.0 && high.0 > high.2);
    }

    #[test]
    fn plots_are_svg_with_one_cell_per_node() {
        let values = vec![vec![Some(1.0), Some(2.0)], vec![None, Some(4.0)], vec![Some(0.0), Some(3.0)]];
        let svg = contour(&[1.0, 2.0, 3.0], &[10.0, 20.0], &values, "a", "b").unwrap();
        assert!(svg.starts_with("<svg") && svg.matches("<rect").count() >= 6);
        let svg = tornado(&[("a".into(), 0.5), ("b".into(), -0.2)], "elasticity").unwrap();
        // Each name is the content of a `<text>` element (plotters may put
        // white space around it).
        let texts: Vec<&str> = svg
            .split("<text")
            .skip(1)
            .filter_map(|t| t.split_once('>').map(|(_, rest)| rest.split("</text>").next().unwrap_or("").trim()))
            .collect();
        assert!(texts.contains(&"a") && texts.contains(&"b"), "{texts:?}");
    }
}
