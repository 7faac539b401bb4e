//! The propeller engineer's classic chart: the power coefficient against the advance
//! ratio, a line per blade angle, with contours of efficiency (`map --out`:
//! `map_carpet.svg`).

use crate::map::{MapPoint, is_drawn};
use crate::report::ReportResult;
use plotters::prelude::*;

/// Efficiency levels drawn as contours (those the map reaches).
const LEVELS: [f64; 8] = [0.3, 0.5, 0.6, 0.7, 0.75, 0.8, 0.85, 0.9];

/// A point of the chart: `(J, CP, efficiency)`.
type Corner = (f64, f64, f64);

/// The segments of the contour `level` in the cell of four corners (in order around the
/// cell), by linear interpolation along its edges (marching squares; a saddle cell's four
/// crossings are joined in order).
fn cell_segments(corners: [Corner; 4], level: f64) -> Vec<((f64, f64), (f64, f64))> {
    let mut crossings = Vec::with_capacity(4);
    for k in 0..4 {
        let (a, b) = (corners[k], corners[(k + 1) % 4]);
        if (a.2 - level) * (b.2 - level) < 0.0 {
            let t = (level - a.2) / (b.2 - a.2);
            crossings.push((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)));
        }
    }
    crossings.chunks_exact(2).map(|p| (p[0], p[1])).collect()
}

/// The contour segments of `level` over the map: cells between neighbouring pitches and
/// neighbouring advance ratios whose four corners are all propulsive.
pub fn contour(lines: &[Vec<Corner>], level: f64) -> Vec<((f64, f64), (f64, f64))> {
    let mut out = Vec::new();
    for pair in lines.windows(2) {
        let (lo, hi) = (&pair[0], &pair[1]);
        for i in 0..lo.len().min(hi.len()).saturating_sub(1) {
            // The same advance ratios on both lines (a map's grid is shared).
            if lo[i].0 != hi[i].0 || lo[i + 1].0 != hi[i + 1].0 {
                continue;
            }
            out.extend(cell_segments([lo[i], lo[i + 1], hi[i + 1], hi[i]], level));
        }
    }
    out
}

/// The chart as an SVG document; `None` with fewer than two blade angles (no contours).
pub fn draw(points: &[MapPoint], title: &str) -> ReportResult<Option<String>> {
    let mut pitches: Vec<f64> = points.iter().map(|p| p.beta75_deg).collect();
    pitches.sort_by(f64::total_cmp);
    pitches.dedup();
    if pitches.len() < 2 {
        return Ok(None);
    }
    // Per pitch, every advance ratio in order; a point that is not propulsive ends the
    // cells it belongs to (its efficiency is NaN there, and no contour crosses it).
    let lines: Vec<Vec<Corner>> = pitches
        .iter()
        .map(|&b| {
            let mut line: Vec<Corner> = points
                .iter()
                .filter(|p| p.beta75_deg == b)
                .map(|p| {
                    let drawn = is_drawn(p);
                    let cp = p.cp.filter(|_| drawn).unwrap_or(f64::NAN);
                    (
                        p.advance_ratio,
                        cp,
                        p.efficiency.filter(|_| drawn).unwrap_or(f64::NAN),
                    )
                })
                .collect();
            line.sort_by(|a, b| a.0.total_cmp(&b.0));
            line
        })
        .collect();
    let drawn: Vec<&Corner> = lines.iter().flatten().filter(|c| c.1.is_finite()).collect();
    if drawn.is_empty() {
        return Ok(None);
    }
    let span = |f: fn(&Corner) -> f64| {
        let (lo, hi) = drawn
            .iter()
            .map(|c| f(c))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
        let pad = ((hi - lo) * 0.05).max(1e-9);
        (lo - pad, hi + pad)
    };
    let (x0, x1) = span(|c| c.0);
    let (y0, y1) = span(|c| c.1);
    let error = |e: &dyn std::fmt::Display| crate::report::ReportError::output("drawing a plot", e);
    let (fitted, size) = crate::report::heatmap::fitted_title(title);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| error(&e))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(&fitted, ("sans-serif", size))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(64)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| error(&e))?;
        let tick = |v: &f64| crate::report::table::short_number(*v, 6);
        chart
            .configure_mesh()
            .x_desc("advance ratio J = V/(n D)")
            .y_desc("power coefficient CP")
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .light_line_style(RGBColor(240, 240, 240))
            .draw()
            .map_err(|e| error(&e))?;
        let grey = RGBColor(130, 130, 130);
        for level in LEVELS {
            let segments = contour(&lines, level);
            for &(a, b) in &segments {
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        vec![a, b],
                        grey.stroke_width(1),
                    )))
                    .map_err(|e| error(&e))?;
            }
            // The level's label at its highest point (the contour's upper end, away from
            // the lines' ends at the right and bottom, where their own labels are).
            let top = segments
                .iter()
                .flat_map(|&(a, b)| [a, b])
                .max_by(|p, q| p.1.total_cmp(&q.1));
            if let Some(a) = top {
                // Just above and left of that end (a line's label sits right of its end).
                chart
                    .draw_series(std::iter::once(
                        EmptyElement::at(a)
                            + Text::new(
                                format!("η {level}"),
                                (-40, -14),
                                ("sans-serif", 12).into_font().color(&grey),
                            ),
                    ))
                    .map_err(|e| error(&e))?;
            }
        }
        for (k, (line, &b)) in lines.iter().zip(&pitches).enumerate() {
            let color = crate::report::plot::palette(k);
            let shown: Vec<(f64, f64)> = line
                .iter()
                .filter(|c| c.1.is_finite())
                .map(|c| (c.0, c.1))
                .collect();
            // Each line named at its right end too (the palette repeats after eight).
            if let Some(&end) = shown.last() {
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!("{}°", crate::report::table::short_number(b, 4)),
                        end,
                        ("sans-serif", 12).into_font().color(&color),
                    )))
                    .map_err(|e| error(&e))?;
            }
            chart
                .draw_series(LineSeries::new(shown, color.stroke_width(2)))
                .map_err(|e| error(&e))?
                .label(format!(
                    "beta_0.75 = {} deg",
                    crate::report::table::short_number(b, 4)
                ))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperLeft)
            .draw()
            .map_err(|e| error(&e))?;
        root.present().map_err(|e| error(&e))?;
    }
    Ok(Some(svg))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cell with efficiency rising along J: the 0.5 contour crosses its two J-edges
    /// where linear interpolation puts it.
    #[test]
    fn a_contour_crosses_a_cell_where_the_efficiency_interpolates() {
        let lines = vec![
            vec![(1.0, 0.1, 0.4), (2.0, 0.2, 0.6)],
            vec![(1.0, 0.3, 0.4), (2.0, 0.4, 0.6)],
        ];
        let s = contour(&lines, 0.5);
        assert_eq!(s.len(), 1);
        let ((ja, ca), (jb, cb)) = s[0];
        assert!((ja - 1.5).abs() < 1e-12 && (jb - 1.5).abs() < 1e-12);
        let mut cps = [ca, cb];
        cps.sort_by(f64::total_cmp);
        assert!(
            (cps[0] - 0.15).abs() < 1e-12 && (cps[1] - 0.35).abs() < 1e-12,
            "{cps:?}"
        );
        assert!(contour(&lines, 0.9).is_empty());
    }
}
