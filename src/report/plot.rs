//! SVG plots (plotters): line charts of distributions and a labelled heat map of a matrix.
//! Each function returns the SVG document as a string; writing it is the caller's job.

use plotters::prelude::*;

/// One named curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
}

const SIZE: (u32, u32) = (900, 560);

fn palette(k: usize) -> RGBColor {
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

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() || !hi.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-9);
    (lo - pad, hi + pad)
}

fn plot_error(e: impl std::fmt::Display) -> crate::report::ReportError {
    crate::report::ReportError::output("drawing a plot", e)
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
        let (y0, y1) = range(ys.chain(marks.iter().map(|m| m.y)));
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 22))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(64)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(plot_error)?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(plot_error)?;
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
                Legend::UpperRight => SeriesLabelPosition::UpperRight,
                Legend::LowerRight => SeriesLabelPosition::LowerRight,
            })
            .draw()
            .map_err(plot_error)?;
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

/// A heat map of `values[row][column]` with the value printed in each cell.
pub fn heat_map(
    title: &str,
    row_axis: &str,
    column_axis: &str,
    rows: &[String],
    columns: &[String],
    values: &[Vec<f64>],
    decimals: usize,
) -> crate::report::ReportResult<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let (lo, hi) = range(values.iter().flatten().copied().filter(|v| v.is_finite()));
        let (nr, nc) = (rows.len(), columns.len());
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 22))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(110)
            .build_cartesian_2d(0f64..nc as f64, 0f64..nr as f64)
            .map_err(plot_error)?;
        let column_names = columns.to_vec();
        // Row 0 is drawn at the top.
        let row_names: Vec<String> = rows.iter().rev().cloned().collect();
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(column_axis)
            .y_desc(row_axis)
            .x_labels(nc * 2 + 1)
            .y_labels(nr * 2 + 1)
            .x_label_formatter(&|v| label_at(&column_names, *v))
            .y_label_formatter(&|v| label_at(&row_names, *v))
            .draw()
            .map_err(plot_error)?;
        for (i, row) in values.iter().enumerate() {
            for (j, &v) in row.iter().enumerate() {
                let t = if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
                let color = if v.is_finite() {
                    shade(t)
                } else {
                    RGBColor(200, 200, 200)
                };
                let (x, y) = (j as f64, (nr - 1 - i) as f64);
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(x, y), (x + 1.0, y + 1.0)],
                        color.filled(),
                    )))
                    .map_err(plot_error)?;
                let text = if v.is_finite() {
                    format!("{v:.decimals$}")
                } else {
                    "n/a".to_string()
                };
                chart
                    .draw_series(std::iter::once(Text::new(
                        text,
                        (x + 0.38, y + 0.55),
                        ("sans-serif", 16)
                            .into_font()
                            .color(if t > 0.6 { &WHITE } else { &BLACK }),
                    )))
                    .map_err(plot_error)?;
            }
        }
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

/// Labels sit at cell centres (`k + 0.5`); other tick positions stay blank.
fn label_at(names: &[String], v: f64) -> String {
    let k = v - 0.5;
    if (k - k.round()).abs() < 1e-6 && k >= 0.0 {
        names.get(k.round() as usize).cloned().unwrap_or_default()
    } else {
        String::new()
    }
}

/// From pale yellow (low) to deep blue (high).
fn shade(t: f64) -> RGBColor {
    let t = t.clamp(0.0, 1.0);
    let lerp = |a: f64, b: f64| (a + (b - a) * t).round() as u8;
    RGBColor(lerp(255.0, 33.0), lerp(247.0, 102.0), lerp(188.0, 172.0))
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
        let h = heat_map(
            "h",
            "r",
            "c",
            &["r1".into()],
            &["c1".into(), "c2".into()],
            &[vec![0.5, 0.7]],
            3,
        )
        .unwrap();
        assert!(h.contains("0.700"));
    }
}
