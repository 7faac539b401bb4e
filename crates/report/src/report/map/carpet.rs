//! The propeller engineer's classic chart: the power coefficient against the advance
//! ratio, a line per blade angle, with contours of efficiency (`map --out`:
//! `map_carpet.svg`).

use crate::map::{MapPoint, is_drawn};
use crate::report::{ReportResult, plot};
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
    let (x0, x1) = plot::range(drawn.iter().map(|c| c.0));
    let (y0, y1) = plot::range(drawn.iter().map(|c| c.1));
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, plot::SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(plot::plot_error)?;
        let labels = ("advance ratio J = V/(n D)", "power coefficient CP");
        let mut chart = plot::axes(&root, title, labels, (x0, x1), (y0, y1))?;
        let grey = RGBColor(130, 130, 130);
        for level in LEVELS {
            let segments = contour(&lines, level);
            for &(a, b) in &segments {
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        vec![a, b],
                        grey.stroke_width(1),
                    )))
                    .map_err(plot::plot_error)?;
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
                    .map_err(plot::plot_error)?;
            }
        }
        for (k, (line, &b)) in lines.iter().zip(&pitches).enumerate() {
            let color = plot::palette(k);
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
                    .map_err(plot::plot_error)?;
            }
            chart
                .draw_series(LineSeries::new(shown, color.stroke_width(2)))
                .map_err(plot::plot_error)?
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
            .map_err(plot::plot_error)?;
        root.present().map_err(plot::plot_error)?;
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
