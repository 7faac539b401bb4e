//! SVG plots (plotters): line charts of distributions and a labelled heat map of a matrix.
//! Each function returns the SVG document as a string; writing it is the caller's job.

use plotters::prelude::*;

/// One named curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
}

/// The size of every line chart [px].
pub(crate) const SIZE: (u32, u32) = (900, 560);

pub(crate) fn palette(k: usize) -> RGBColor {
    const COLORS: [RGBColor; 8] = [
        RGBColor(31, 119, 180),
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(255, 127, 14),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(23, 190, 207),
    ];
    COLORS[k % COLORS.len()]
}

/// The range of `values` padded by 5% either side (`0..1` without finite values).
pub(crate) fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() || !hi.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-9);
    (lo - pad, hi + pad)
}

/// `v`, or 0 where it is round-off of zero on an axis spanning `span` (below 1e-9 of it).
fn snap(v: f64, span: f64) -> f64 {
    if v.abs() < 1e-9 * span.abs() { 0.0 } else { v }
}

pub(crate) fn plot_error(e: impl std::fmt::Display) -> crate::report::ReportError {
    crate::report::ReportError::output("drawing a plot", e)
}

/// The chart area of a line chart on `root`: its title fitted to the width, the axes
/// `x` and `y` described by `labels` (x, then y), and the mesh drawn, its tick values
/// without trailing zeros (`0.5`, `5000`) and 0 where a tick's value is round-off of zero
/// (`-5.55e-17`).
pub(crate) fn axes<'a, DB: DrawingBackend + 'a>(
    root: &'a DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    labels: (&str, &str),
    x: (f64, f64),
    y: (f64, f64),
) -> crate::report::ReportResult<
    ChartContext<
        'a,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
> {
    let (fitted, size) = super::heatmap::fitted_title(title);
    let mut chart = ChartBuilder::on(root)
        .caption(&fitted, ("sans-serif", size))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(plot_error)?;
    let tick = |span: f64| move |v: &f64| super::table::short_number(snap(*v, span), 6);
    let (x_tick, y_tick) = (tick(x.1 - x.0), tick(y.1 - y.0));
    chart
        .configure_mesh()
        .x_desc(labels.0)
        .y_desc(labels.1)
        .x_label_formatter(&x_tick)
        .y_label_formatter(&y_tick)
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(plot_error)?;
    Ok(chart)
}

/// A labelled point drawn over a chart (an operating point on a map).
#[derive(Debug, Clone, PartialEq)]
pub struct Mark {
    pub label: String,
    pub x: f64,
    pub y: f64,
}

/// Where a chart's legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Legend {
    UpperRight,
    LowerRight,
    /// Upper right, in a band added above the data, so that it covers no line.
    Above,
}

/// A line chart with a legend.
pub fn line_chart(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> crate::report::ReportResult<String> {
    line_chart_marked(title, x_label, y_label, series, &[], Legend::UpperRight)
}

/// A line chart with a legend and labelled points `marks`.
pub fn line_chart_marked(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    marks: &[Mark],
    legend: Legend,
) -> crate::report::ReportResult<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let xs = series.iter().flat_map(|s| s.points.iter().map(|p| p.0));
        let ys = series.iter().flat_map(|s| s.points.iter().map(|p| p.1));
        let (x0, x1) = range(xs.chain(marks.iter().map(|m| m.x)));
        let (y0, mut y1) = range(ys.chain(marks.iter().map(|m| m.y)));
        if legend == Legend::Above {
            // A line of the legend is about 6% of the plot's height, plus its margins.
            y1 += (y1 - y0) * 0.065 * (series.len() as f64 + 1.0);
        }
        let mut chart = axes(&root, title, (x_label, y_label), (x0, x1), (y0, y1))?;
        for (k, s) in series.iter().enumerate() {
            let color = palette(k);
            chart
                .draw_series(LineSeries::new(
                    s.points.iter().copied(),
                    color.stroke_width(2),
                ))
                .map_err(plot_error)?
                .label(s.name.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
                });
        }
        for (k, m) in marks.iter().enumerate() {
            // A label stacks one line above each earlier mark close to it (within 6% of
            // either axis), so that labels of coinciding points do not overprint.
            let near = marks[..k]
                .iter()
                .filter(|o| {
                    (o.x - m.x).abs() < 0.06 * (x1 - x0) && (o.y - m.y).abs() < 0.06 * (y1 - y0)
                })
                .count();
            let dy = -14 - 13 * near as i32;
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((m.x, m.y))
                        + Circle::new((0, 0), 5, BLACK.filled())
                        + Text::new(m.label.clone(), (7, dy), ("sans-serif", 13)),
                ))
                .map_err(plot_error)?;
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(match legend {
                Legend::UpperRight | Legend::Above => SeriesLabelPosition::UpperRight,
                Legend::LowerRight => SeriesLabelPosition::LowerRight,
            })
            .draw()
            .map_err(plot_error)?;
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_svg_documents() {
        let s = line_chart(
            "t",
            "x",
            "y",
            &[Series {
                name: "a".into(),
                points: vec![(0.0, 1.0), (1.0, 2.0)],
            }],
        )
        .unwrap();
        assert!(s.starts_with("<svg") && s.contains("polyline"));
    }
}
