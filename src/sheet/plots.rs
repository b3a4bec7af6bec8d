//! The sheet's plots as standalone SVG, drawn with `plotters` (SVG backend,
//! its text as SVG `<text>`, no fonts embedded):
//!
//! - damper curves: force against damper velocity of every damper, +/-0.3 m/s;
//! - transmissibility: the front and rear quarter cars' body-over-road
//!   displacement gain against frequency (log axis), 0.5-30 Hz;
//! - yaw moment diagram: lines of constant steer and of constant body slip
//!   in the (a_y [g], N [N m]) plane, broken where a point did not converge;
//! - with `sheet --pareto FRONT.json`: the optimiser's comfort/grip front.

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::SheetError;
use super::analyses::{Analyses, DAMPER_VMAX, Handling, Transmissibility};
use super::model::Plot;
use crate::damper::{DamperCurve, DamperSite};
use crate::handling::Ymd;
use crate::units::STANDARD_GRAVITY;

/// Plot size [px]; the HTML scales it to the column width.
const SIZE: (u32, u32) = (640, 360);
const COLOURS: [RGBColor; 6] = [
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

fn bounds(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) =
        values.filter(|v| v.is_finite()).fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(v), h.max(v)));
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-9);
    (lo - pad, hi + pad)
}

/// Force-velocity curves of `sites` with curves `curves` [m/s, N].
pub fn damper_curves(sites: &[DamperSite], curves: &[DamperCurve]) -> Result<String, SheetError> {
    let samples: Vec<(Vec<f64>, Vec<f64>)> = curves.iter().map(|c| c.sample(DAMPER_VMAX, 61)).collect();
    let (lo, hi) = bounds(samples.iter().flat_map(|(_, f)| f.iter().copied()));
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(failed)?;
        let mut chart = ChartBuilder::on(&root)
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(56)
            .build_cartesian_2d(-DAMPER_VMAX..DAMPER_VMAX, lo..hi)
            .map_err(failed)?;
        chart
            .configure_mesh()
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 16))
            .light_line_style(RGBColor(235, 235, 235))
            .x_desc("damper velocity [m/s]")
            .y_desc("force [N]")
            .draw()
            .map_err(failed)?;
        for (i, ((v, f), site)) in samples.iter().zip(sites).enumerate() {
            let colour = COLOURS[i % COLOURS.len()];
            chart
                .draw_series(LineSeries::new(v.iter().copied().zip(f.iter().copied()), colour.stroke_width(2)))
                .map_err(failed)?
                .label(site.name.clone())
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], colour.stroke_width(2)));
        }
        draw_legend(&mut chart)?;
        root.present().map_err(failed)?;
    }
    Ok(svg)
}

/// Transmissibility curves [Hz, -] on a log frequency axis.
pub fn transmissibility(curves: &[Transmissibility]) -> Result<String, SheetError> {
    let (_, hi) = bounds(curves.iter().flat_map(|c| c.gain.iter().copied()));
    let (f_lo, f_hi) =
        curves.first().and_then(|c| Some((*c.frequency.first()?, *c.frequency.last()?))).unwrap_or((0.5, 30.0));
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(failed)?;
        let mut chart = ChartBuilder::on(&root)
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(56)
            .build_cartesian_2d((f_lo..f_hi).log_scale(), 0.0..hi)
            .map_err(failed)?;
        chart
            .configure_mesh()
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 16))
            .light_line_style(RGBColor(235, 235, 235))
            .x_desc("frequency [Hz]")
            .y_desc("|z_body / z_road|")
            .draw()
            .map_err(failed)?;
        for (i, c) in curves.iter().enumerate() {
            let colour = COLOURS[i % COLOURS.len()];
            let points = c.frequency.iter().copied().zip(c.gain.iter().copied()).filter(|(_, g)| g.is_finite());
            chart
                .draw_series(LineSeries::new(points, colour.stroke_width(2)))
                .map_err(failed)?
                .label(c.axle)
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], colour.stroke_width(2)));
        }
        draw_legend(&mut chart)?;
        root.present().map_err(failed)?;
    }
    Ok(svg)
}

/// A linear x-y plot over `x` and `y` (ranges) with the sheet's mesh and
/// axis labels; `draw` adds the series.
fn linear_plot(
    x: (f64, f64),
    y: (f64, f64),
    descriptions: (&str, &str),
    y_label_area: u32,
    draw: impl FnOnce(
        &mut ChartContext<'_, SVGBackend<'_>, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    ) -> Result<(), SheetError>,
) -> Result<String, SheetError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(failed)?;
        let mut chart = ChartBuilder::on(&root)
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(y_label_area)
            .build_cartesian_2d(x.0..x.1, y.0..y.1)
            .map_err(failed)?;
        chart
            .configure_mesh()
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 16))
            .light_line_style(RGBColor(235, 235, 235))
            .x_desc(descriptions.0)
            .y_desc(descriptions.1)
            .draw()
            .map_err(failed)?;
        draw(&mut chart)?;
        root.present().map_err(failed)?;
    }
    Ok(svg)
}

/// The comfort / road-holding trade-off of `optimise --pareto`: each solved
/// point's grip term against its comfort term (unweighted mean squares,
/// lower is better, both [-]), joined in weight order.
pub fn pareto_front(points: &[(f64, f64)]) -> Result<String, SheetError> {
    let x = bounds(points.iter().map(|p| p.0));
    let y = bounds(points.iter().map(|p| p.1));
    linear_plot(x, y, ("comfort (a_w / g)^2", "grip (sigma_F / F_static)^2"), 72, |chart| {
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
    let x = bounds(all().map(|p| p.0));
    let y = bounds(all().map(|p| p.1));
    linear_plot(x, y, ("lateral acceleration [g]", "yaw moment [N m]"), 64, |chart| {
        for (lines, colour) in [(&delta, COLOURS[0]), (&beta, COLOURS[1])] {
            for segment in lines.iter() {
                chart.draw_series(LineSeries::new(segment.iter().copied(), colour.stroke_width(1))).map_err(failed)?;
            }
        }
        Ok(())
    })
}
