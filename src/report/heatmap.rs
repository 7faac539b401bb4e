//! A heat map of a matrix that stays readable at any size: a colour bar with its quantity
//! and unit, cell values only while they fit, thinned tick labels, a title that fits, and
//! optionally one colour scale per row (for rows that differ in magnitude).

use super::table::short_number;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The size of the SVG [px].
const SIZE: (u32, u32) = (900, 560);
/// Width of the colour bar's area at the right [px].
const BAR_AREA: u32 = 120;
/// Most rows or columns whose cells carry their value.
const MAX_LABELLED_CELLS: usize = 12;
/// Most tick labels along an axis.
const MAX_TICKS: usize = 12;

/// What to draw.
#[derive(Debug, Clone, Copy)]
pub struct HeatMap<'a> {
    pub title: &'a str,
    /// Axis descriptions in words, with units (`"dash speed [kt]"`).
    pub row_axis: &'a str,
    pub column_axis: &'a str,
    pub rows: &'a [String],
    pub columns: &'a [String],
    /// `values[row][column]`; NaN where there is no value.
    pub values: &'a [Vec<f64>],
    /// Significant digits of the printed cell values.
    pub digits: usize,
    /// The colour bar's label: the quantity and its unit.
    pub quantity: &'a str,
    /// One colour scale per row (each row from its own lowest to highest value).
    pub per_row: bool,
}

fn plot_error(e: impl std::fmt::Display) -> crate::report::ReportError {
    crate::report::ReportError::output("drawing a heat map", e)
}

/// From pale yellow (low) to deep blue (high).
pub fn shade(t: f64) -> RGBColor {
    let t = t.clamp(0.0, 1.0);
    let lerp = |a: f64, b: f64| (a + (b - a) * t).round() as u8;
    RGBColor(lerp(255.0, 33.0), lerp(247.0, 102.0), lerp(188.0, 172.0))
}

fn finite_range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

/// The stride between labelled ticks for `n` cells: every one up to [`MAX_TICKS`], then
/// every `ceil(n / MAX_TICKS)`-th.
pub fn tick_stride(n: usize) -> usize {
    n.div_ceil(MAX_TICKS).max(1)
}

/// Whether the cells carry their values: at most [`MAX_LABELLED_CELLS`] each way, and the
/// longest value fits the cell's width (about 9 px per character at 15 px).
fn values_fit(map: &HeatMap, texts: &[Vec<String>], plot_width: f64) -> bool {
    let (nr, nc) = (map.rows.len(), map.columns.len());
    let longest = texts.iter().flatten().map(String::len).max().unwrap_or(0);
    nr <= MAX_LABELLED_CELLS
        && nc <= MAX_LABELLED_CELLS
        && (longest as f64) * 9.0 < plot_width / nc.max(1) as f64 - 6.0
}

/// A title that fits the width (about 0.55 em per character): its font size, from 22 px
/// down to 11 px, and the text, cut with an ellipsis if even 11 px is too wide.
pub fn fitted_title(title: &str) -> (String, f64) {
    let width = f64::from(SIZE.0) - 40.0;
    let n = title.chars().count().max(1);
    let size = (width / (0.55 * n as f64)).clamp(11.0, 22.0);
    let room = (width / (0.55 * size)) as usize;
    if n <= room {
        (title.to_string(), size)
    } else {
        let kept: String = title.chars().take(room.saturating_sub(1)).collect();
        (format!("{kept}…"), size)
    }
}

/// Draws the heat map as an SVG document.
pub fn draw(map: &HeatMap) -> crate::report::ReportResult<String> {
    let (nr, nc) = (map.rows.len(), map.columns.len());
    let global = finite_range(map.values.iter().flatten().copied());
    let scale = |i: usize| -> Option<(f64, f64)> {
        if map.per_row {
            finite_range(map.values[i].iter().copied())
        } else {
            global
        }
    };
    // One precision for every cell: `digits` significant digits of the largest value.
    let largest = global.map_or(1.0, |(lo, hi)| lo.abs().max(hi.abs()));
    let decimals = super::table::column_decimals(largest, map.digits);
    let texts: Vec<Vec<String>> = map
        .values
        .iter()
        .map(|row| {
            row.iter()
                .map(|&v| {
                    if v.is_finite() {
                        format!("{v:.decimals$}")
                    } else {
                        "n/a".into()
                    }
                })
                .collect()
        })
        .collect();
    let (title, title_size) = fitted_title(map.title);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let (main, bar) = root.split_horizontally(SIZE.0 - BAR_AREA);
        let longest_row = map.rows.iter().map(String::len).max().unwrap_or(0);
        let y_area = (longest_row as u32 * 7 + 40).clamp(60, 200);
        let mut chart = ChartBuilder::on(&main)
            .caption(&title, ("sans-serif", title_size))
            .margin(16)
            .x_label_area_size(52)
            .y_label_area_size(y_area)
            .build_cartesian_2d(0f64..nc as f64, 0f64..nr as f64)
            .map_err(plot_error)?;
        let (sr, sc) = (tick_stride(nr), tick_stride(nc));
        let column_names = map.columns.to_vec();
        // Row 0 is drawn at the top.
        let row_names: Vec<String> = map.rows.iter().rev().cloned().collect();
        let label = move |names: &[String], stride: usize, v: f64, from_top: bool| {
            let k = v - 0.5;
            if (k - k.round()).abs() > 1e-6 || k < 0.0 {
                return String::new();
            }
            let k = k.round() as usize;
            // Thin from the first row as a reader counts it (the top one).
            let counted = if from_top { names.len() - 1 - k } else { k };
            if counted % stride == 0 {
                names.get(k).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        };
        chart
            .configure_mesh()
            .disable_mesh()
            .set_all_tick_mark_size(0)
            .x_desc(map.column_axis)
            .y_desc(map.row_axis)
            .x_labels(nc * 2 + 1)
            .y_labels(nr * 2 + 1)
            .x_label_formatter(&|v| label(&column_names, sc, *v, false))
            .y_label_formatter(&|v| label(&row_names, sr, *v, true))
            .draw()
            .map_err(plot_error)?;
        let plot_width = chart.plotting_area().dim_in_pixel().0 as f64;
        let show_values = values_fit(map, &texts, plot_width);
        for (i, row) in map.values.iter().enumerate() {
            let range = scale(i);
            for (j, &v) in row.iter().enumerate() {
                let t = match range {
                    Some((lo, hi)) if hi > lo => (v - lo) / (hi - lo),
                    _ => 0.5,
                };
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
                if show_values {
                    let style = ("sans-serif", 15)
                        .into_font()
                        .color(if t > 0.6 && v.is_finite() {
                            &WHITE
                        } else {
                            &BLACK
                        })
                        .pos(Pos::new(HPos::Center, VPos::Center));
                    chart
                        .draw_series(std::iter::once(Text::new(
                            texts[i][j].clone(),
                            (x + 0.5, y + 0.5),
                            style,
                        )))
                        .map_err(plot_error)?;
                }
            }
        }
        colour_bar(&bar, map, global)?;
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

/// The colour bar at the right: the gradient, its end values (global scale) or "row
/// lowest/highest" (per-row scale), and the quantity along it.
fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    map: &HeatMap,
    global: Option<(f64, f64)>,
) -> crate::report::ReportResult<()> {
    let (top, bottom, left, width) = (70i32, SIZE.1 as i32 - 90, 14i32, 22i32);
    let steps = 60;
    for k in 0..steps {
        let t = 1.0 - k as f64 / (steps - 1) as f64;
        let y0 = top + (bottom - top) * k / steps;
        let y1 = top + (bottom - top) * (k + 1) / steps;
        area.draw(&Rectangle::new(
            [(left, y0), (left + width, y1 + 1)],
            shade(t).filled(),
        ))
        .map_err(plot_error)?;
    }
    area.draw(&Rectangle::new(
        [(left, top), (left + width, bottom)],
        BLACK.stroke_width(1),
    ))
    .map_err(plot_error)?;
    let (high, low) = match (map.per_row, global) {
        (true, _) => ("row max".to_string(), "row min".to_string()),
        (false, Some((lo, hi))) => (short_number(hi, 4), short_number(lo, 4)),
        (false, None) => (String::new(), String::new()),
    };
    let small = ("sans-serif", 13).into_font().color(&BLACK);
    area.draw(&Text::new(high, (left + width + 4, top - 6), small.clone()))
        .map_err(plot_error)?;
    area.draw(&Text::new(
        low,
        (left + width + 4, bottom - 6),
        small.clone(),
    ))
    .map_err(plot_error)?;
    // Grey cells: no value there (a pair that cannot fly, a sweep point without a verdict).
    if map.values.iter().flatten().any(|v| !v.is_finite()) {
        let y = bottom + 14;
        area.draw(&Rectangle::new(
            [(left, y), (left + width, y + 14)],
            RGBColor(200, 200, 200).filled(),
        ))
        .map_err(plot_error)?;
        area.draw(&Text::new("none", (left + width + 4, y), small))
            .map_err(plot_error)?;
    }
    let quantity = if map.per_row {
        format!("{} (each row on its own scale)", map.quantity)
    } else {
        map.quantity.to_string()
    };
    let rotated = ("sans-serif", 14)
        .into_font()
        .transform(FontTransform::Rotate270)
        .color(&BLACK)
        .pos(Pos::new(HPos::Center, VPos::Center));
    area.draw(&Text::new(
        quantity,
        (left + width + 62, (top + bottom) / 2),
        rotated,
    ))
    .map_err(plot_error)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The text elements of an SVG: (x, y, font size, text).
    fn texts(svg: &str) -> Vec<(f64, f64, f64, String)> {
        let attr = |tag: &str, name: &str| -> f64 {
            let key = format!(" {name}=\"");
            tag.find(&key)
                .and_then(|i| {
                    let rest = &tag[i + key.len()..];
                    rest[..rest.find('"')?].parse().ok()
                })
                .unwrap_or(f64::NAN)
        };
        svg.split("<text")
            .skip(1)
            .map(|part| {
                let (tag, rest) = part.split_once('>').unwrap();
                let body = rest.split("</text>").next().unwrap().trim().to_string();
                (attr(tag, "x"), attr(tag, "y"), attr(tag, "font-size"), body)
            })
            .collect()
    }

    fn grid(nr: usize, nc: usize) -> (Vec<String>, Vec<String>, Vec<Vec<f64>>) {
        let rows = (0..nr).map(|i| format!("{}", 220 + 2 * i)).collect();
        let cols = (0..nc)
            .map(|j| format!("{:.1}", 1.0 + 0.2 * j as f64))
            .collect();
        let values = (0..nr)
            .map(|i| {
                (0..nc)
                    .map(|j| 0.3 + 0.01 * i as f64 + 0.001 * j as f64)
                    .collect()
            })
            .collect();
        (rows, cols, values)
    }

    fn draw_grid(nr: usize, nc: usize) -> String {
        let (rows, cols, values) = grid(nr, nc);
        draw(&HeatMap {
            title: "A saving",
            row_axis: "dash speed [kt]",
            column_axis: "loiter duration [h]",
            rows: &rows,
            columns: &cols,
            values: &values,
            digits: 3,
            quantity: "saving [%]",
            per_row: false,
        })
        .unwrap()
    }

    #[test]
    fn a_large_map_thins_its_ticks_and_prints_no_cells() {
        let svg = draw_grid(40, 25);
        let t = texts(&svg);
        assert!(t.iter().any(|x| x.3 == "saving [%]"), "colour-bar label");
        assert!(t.iter().any(|x| x.3 == "dash speed [kt]"));
        // No cell value (they read 0.xxx) among the texts, but the bar's two ends.
        let cells: Vec<_> = t.iter().filter(|x| x.3.starts_with("0.")).collect();
        assert!(cells.len() <= 2, "cell text drawn: {cells:?}");
        // Tick labels along x (the column names) sit on one line and do not overlap:
        // each is at most 0.6 em per character wide.
        let (_, cols, _) = grid(40, 25);
        let mut xs: Vec<&(f64, f64, f64, String)> =
            t.iter().filter(|x| cols.contains(&x.3)).collect();
        xs.sort_by(|a, b| a.0.total_cmp(&b.0));
        assert!(
            xs.len() >= 5 && xs.len() <= MAX_TICKS + 1,
            "{} x ticks",
            xs.len()
        );
        for w in xs.windows(2) {
            let width = 0.6 * w[0].2 * w[0].3.len() as f64;
            assert!(w[1].0 - w[0].0 > width, "{:?} overlaps {:?}", w[0], w[1]);
        }
        // And along y, no two row labels closer than a line.
        let (rows, _, _) = grid(40, 25);
        let mut ys: Vec<f64> = t
            .iter()
            .filter(|x| rows.contains(&x.3))
            .map(|x| x.1)
            .collect();
        ys.sort_by(f64::total_cmp);
        assert!(ys.len() <= MAX_TICKS + 1);
        for w in ys.windows(2) {
            assert!(w[1] - w[0] > 12.0, "{ys:?}");
        }
    }

    #[test]
    fn a_small_map_prints_its_values_and_its_scale() {
        let svg = draw_grid(4, 4);
        let t = texts(&svg);
        for i in 0..4 {
            for j in 0..4 {
                let v = format!("{:.3}", 0.3 + 0.01 * i as f64 + 0.001 * j as f64);
                assert!(t.iter().any(|x| x.3 == v), "{v} missing");
            }
        }
        // The bar's ends are the extreme values.
        assert!(t.iter().any(|x| x.3 == "0.333") && t.iter().any(|x| x.3 == "0.3"));
    }

    #[test]
    fn a_per_row_scale_says_so_and_long_titles_shrink() {
        let (rows, cols, values) = grid(3, 3);
        let title = "A".repeat(150);
        let svg = draw(&HeatMap {
            title: &title,
            row_axis: "r",
            column_axis: "c",
            rows: &rows,
            columns: &cols,
            values: &values,
            digits: 4,
            quantity: "efficiency",
            per_row: true,
        })
        .unwrap();
        let t = texts(&svg);
        assert!(
            t.iter()
                .any(|x| x.3 == "efficiency (each row on its own scale)")
        );
        assert!(t.iter().any(|x| x.3 == "row max"));
        // Cut to fit at the smallest size: about 141 characters at 11 px in 860 px.
        let caption = t.iter().find(|x| x.3.starts_with("AAAA")).unwrap();
        assert!(
            caption.3.ends_with('…') && caption.3.chars().count() < 150,
            "{caption:?}"
        );
    }
}
