//! The sheet's plots as standalone SVG, drawn with `plotters` (SVG backend,
//! its text as SVG `<text>`, no fonts embedded):
//!
//! - damper curves: force against damper velocity of every damper, +/-0.3 m/s;
//! - transmissibility: the front and rear quarter cars' body-over-road
//!   displacement gain against frequency (log axis), 0.5-30 Hz;
//! - yaw moment diagram: lines of constant steer and of constant body slip
//!   in the (a_y [g], N [N m]) plane, broken where a point did not converge;
//! - with `sheet --pareto FRONT.json`: the optimiser's comfort/grip front.

use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;

use super::SheetError;
use super::analyses::{Analyses, DAMPER_VMAX, Handling, Transmissibility};
use super::model::Plot;
use crate::damper::{DamperCurve, DamperSite};
use crate::handling::Ymd;
use crate::units::STANDARD_GRAVITY;

/// Plot size [px]; the HTML scales it to the column width.
pub(crate) const SIZE: (u32, u32) = (640, 360);
pub(crate) const COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(23, 190, 207),
];

fn failed(e: impl std::fmt::Display) -> SheetError {
    SheetError::Internal(format!("plot: {e}"))
}

/// The series legend every sheet plot draws, in the sheet's one style.
fn draw_legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
) -> Result<(), SheetError> {
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 15))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(failed)
}

/// Every plot the analyses allow, in print order.
pub fn plots(a: &Analyses) -> Result<Vec<Plot>, SheetError> {
    let mut out = vec![
        Plot {
            key: "damper_curves".into(),
            caption: "Damper curves (force at the damper, bump positive)".into(),
            svg: damper_curves(&a.sites, &a.curves)?,
        },
        Plot {
            key: "transmissibility".into(),
            caption: "Quarter-car transmissibility, body over road displacement".into(),
            svg: transmissibility(&a.transmissibility)?,
        },
    ];
    if let Handling::Diagram(ymd) = &a.handling {
        out.push(Plot {
            key: "yaw_moment_diagram".into(),
            caption: "Yaw moment diagram (constant steer: blue, constant body slip: red)".into(),
            svg: yaw_moment_diagram(ymd)?,
        });
    }
    Ok(out)
}

pub(crate) fn bounds(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) =
        values.filter(|v| v.is_finite()).fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(v), h.max(v)));
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-9);
    (lo - pad, hi + pad)
}

/// Axis descriptions of a sheet chart.
struct Axes<'a> {
    /// Horizontal axis description, with its unit.
    x: &'a str,
    /// Vertical axis description, with its unit.
    y: &'a str,
    /// Width of the vertical tick labels [px].
    y_labels: u32,
    /// Whether the chart has a legend of its labelled series.
    legend: bool,
}

/// A standalone SVG chart in the sheet's one style (size, margins, fonts,
/// mesh) on the coordinate ranges `x`, `y`; `series` draws into it.
fn chart_svg<X, Y>(
    x: X,
    y: Y,
    axes: Axes,
    series: impl FnOnce(
        &mut ChartContext<'_, SVGBackend<'_>, Cartesian2d<X::CoordDescType, Y::CoordDescType>>,
    ) -> Result<(), SheetError>,
) -> Result<String, SheetError>
where
    X: AsRangedCoord,
    Y: AsRangedCoord,
    X::CoordDescType: ValueFormatter<<X::CoordDescType as Ranged>::ValueType>,
    Y::CoordDescType: ValueFormatter<<Y::CoordDescType as Ranged>::ValueType>,
{
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(failed)?;
        let mut chart = ChartBuilder::on(&root)
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(axes.y_labels)
            .build_cartesian_2d(x, y)
            .map_err(failed)?;
        chart
            .configure_mesh()
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 16))
            .light_line_style(RGBColor(235, 235, 235))
            .x_desc(axes.x)
            .y_desc(axes.y)
            .draw()
            .map_err(failed)?;
        series(&mut chart)?;
        if axes.legend {
            draw_legend(&mut chart)?;
        }
        root.present().map_err(failed)?;
    }
    Ok(svg)
}

/// Draw `points` as a labelled line in `colour` (legend entry included).
fn labelled_line<DB: DrawingBackend, X: Ranged, Y: Ranged>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<X, Y>>,
    points: impl IntoIterator<Item = (X::ValueType, Y::ValueType)>,
    colour: RGBColor,
    label: String,
) -> Result<(), SheetError>
where
    X::ValueType: Clone + 'static,
    Y::ValueType: Clone + 'static,
{
    chart
        .draw_series(LineSeries::new(points, colour.stroke_width(2)))
        .map_err(failed)?
        .label(label)
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], colour.stroke_width(2)));
    Ok(())
}

/// A labelled series: its legend label and its points.
type Series = (String, Vec<(f64, f64)>);

/// Series that would be drawn on top of each other merged into one with
/// both labels (`"fl, fr"`): a series whose points have the same abscissae
/// as an earlier one and lie within `tolerance` of it everywhere (less
/// than a pixel: the later line would hide the earlier one) joins it, so
/// every legend entry is a line the reader can see.
fn merge_coincident(series: Vec<Series>, tolerance: f64) -> Vec<Series> {
    let mut out: Vec<Series> = Vec::new();
    for (label, points) in series {
        let same = |other: &Series| {
            other.1.len() == points.len()
                && other.1.iter().zip(&points).all(|(a, b)| a.0 == b.0 && (a.1 - b.1).abs() <= tolerance)
        };
        match out.iter_mut().find(|o| same(o)) {
            Some(o) => o.0 = format!("{}, {label}", o.0),
            None => out.push((label, points)),
        }
    }
    out
}

/// One pixel of the plot's height in the units of the `lo..hi` vertical range.
fn pixel(lo: f64, hi: f64) -> f64 {
    (hi - lo) / f64::from(SIZE.1)
}

/// Force-velocity curves of `sites` with curves `curves` [m/s, N]; dampers
/// with the same curve (left and right of an axle) are one line.
pub fn damper_curves(sites: &[DamperSite], curves: &[DamperCurve]) -> Result<String, SheetError> {
    let samples: Vec<(Vec<f64>, Vec<f64>)> = curves.iter().map(|c| c.sample(DAMPER_VMAX, 61)).collect();
    let (lo, hi) = bounds(samples.iter().flat_map(|(_, f)| f.iter().copied()));
    let series = samples
        .iter()
        .zip(sites)
        .map(|((v, f), site)| (site.name.clone(), v.iter().copied().zip(f.iter().copied()).collect()));
    let series = merge_coincident(series.collect(), pixel(lo, hi));
    let axes = Axes { x: "damper velocity [m/s]", y: "force [N]", y_labels: 76, legend: true };
    chart_svg(-DAMPER_VMAX..DAMPER_VMAX, lo..hi, axes, |chart| {
        for (i, (label, points)) in series.into_iter().enumerate() {
            labelled_line(chart, points, COLOURS[i % COLOURS.len()], label)?;
        }
        Ok(())
    })
}

/// Labelled ticks of a log frequency axis from `lo` to `hi` [Hz]: 1, 2 and
/// 5 times the powers of ten (never two labels nearer than a factor 2,
/// about 90 px on the sheet's axis); grid lines at every integer multiple.
fn log_ticks(lo: f64, hi: f64) -> (Vec<f64>, Vec<f64>) {
    let mut bold = Vec::new();
    let mut light = Vec::new();
    let mut decade = 10f64.powf(lo.log10().floor());
    while decade <= hi {
        for m in 1..10 {
            let v = decade * f64::from(m);
            if v >= lo * (1.0 - 1e-12) && v <= hi * (1.0 + 1e-12) {
                light.push(v);
                if matches!(m, 1 | 2 | 5) {
                    bold.push(v);
                }
            }
        }
        decade *= 10.0;
    }
    (bold, light)
}

/// Transmissibility curves [Hz, -] on a log frequency axis.
pub fn transmissibility(curves: &[Transmissibility]) -> Result<String, SheetError> {
    let (_, hi) = bounds(curves.iter().flat_map(|c| c.gain.iter().copied()));
    let (f_lo, f_hi) =
        curves.first().and_then(|c| Some((*c.frequency.first()?, *c.frequency.last()?))).unwrap_or((0.5, 30.0));
    let axes = Axes { x: "frequency [Hz]", y: "|z_body / z_road|", y_labels: 56, legend: true };
    let series = curves.iter().map(|c| {
        let points = c.frequency.iter().copied().zip(c.gain.iter().copied()).filter(|(_, g)| g.is_finite());
        (c.axle.to_string(), points.collect())
    });
    let series = merge_coincident(series.collect(), pixel(0.0, hi));
    // plotters' own log-axis ticks label 1..10 in each decade (crowding
    // 5-10 Hz into overlapping labels, and 10 twice): label 1-2-5 only.
    let (bold, light) = log_ticks(f_lo, f_hi);
    let x = (f_lo..f_hi).log_scale().with_key_points(bold).with_light_points(light);
    chart_svg(x, 0.0..hi, axes, |chart| {
        for (i, (label, points)) in series.into_iter().enumerate() {
            labelled_line(chart, points, COLOURS[i % COLOURS.len()], label)?;
        }
        Ok(())
    })
}

/// The comfort / road-holding trade-off of `optimise --pareto`: each solved
/// point's grip term against its comfort term (unweighted mean squares,
/// lower is better, both [-]), joined in weight order.
pub fn pareto_front(points: &[(f64, f64)]) -> Result<String, SheetError> {
    let (x_lo, x_hi) = bounds(points.iter().map(|p| p.0));
    let (y_lo, y_hi) = bounds(points.iter().map(|p| p.1));
    let axes = Axes { x: "comfort (a_w / g)^2", y: "grip (sigma_F / F_static)^2", y_labels: 72, legend: false };
    chart_svg(x_lo..x_hi, y_lo..y_hi, axes, |chart| {
        let colour = COLOURS[0];
        chart.draw_series(LineSeries::new(points.iter().copied(), colour.stroke_width(2))).map_err(failed)?;
        chart.draw_series(points.iter().map(|p| Circle::new(*p, 4, colour.filled()))).map_err(failed)?;
        Ok(())
    })
}

/// The yaw moment diagram in (a_y [g], N [N m]).
pub fn yaw_moment_diagram(ymd: &Ymd) -> Result<String, SheetError> {
    let in_g = |segments: Vec<Vec<(f64, f64)>>| -> Vec<Vec<(f64, f64)>> {
        segments.into_iter().map(|s| s.into_iter().map(|(ay, n)| (ay / STANDARD_GRAVITY, n)).collect()).collect()
    };
    let delta: Vec<_> = in_g(ymd.lines_constant_delta().iter().flat_map(|l| l.segments()).collect());
    let beta: Vec<_> = in_g(ymd.lines_constant_beta().iter().flat_map(|l| l.segments()).collect());
    let all = || delta.iter().chain(&beta).flatten();
    let (x_lo, x_hi) = bounds(all().map(|p| p.0));
    let (y_lo, y_hi) = bounds(all().map(|p| p.1));
    let axes = Axes { x: "lateral acceleration [g]", y: "yaw moment [N m]", y_labels: 80, legend: false };
    chart_svg(x_lo..x_hi, y_lo..y_hi, axes, |chart| {
        for (lines, colour) in [(&delta, COLOURS[0]), (&beta, COLOURS[1])] {
            for segment in lines.iter() {
                chart.draw_series(LineSeries::new(segment.iter().copied(), colour.stroke_width(1))).map_err(failed)?;
            }
        }
        Ok(())
    })
}
