//! A heat map of a matrix that stays readable at any size: one colour scale with labelled
//! ticks, robust to outliers (marked in their cells), a colour bar with its quantity and
//! unit, cell values only while they fit, thinned tick labels, a title that fits, a
//! numeric row axis rising upwards, and what an empty cell means.

mod scale;

use scale::Scale;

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
    /// The rows are values of a numeric axis: row 0 at the bottom, rising upwards (else
    /// row 0 at the top, as a table reads).
    pub rows_rise: bool,
    /// What a cell without a value means (`cannot fly`, `no verdict`).
    pub empty: &'a str,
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
    let scale = Scale::robust(map.values.iter().flatten().copied());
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
                        // No "-0.00": a value that rounds to zero reads 0.
                        let text = format!("{v:.decimals$}");
                        match text.strip_prefix('-') {
                            Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => {
                                rest.to_string()
                            }
                            _ => text,
                        }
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
        // Row 0 at the top (a table), or at the bottom (a rising numeric axis); the
        // names in drawing order from the bottom.
        let row_names: Vec<String> = if map.rows_rise {
            map.rows.to_vec()
        } else {
            map.rows.iter().rev().cloned().collect()
        };
        let from_top = !map.rows_rise;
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
            .set_all_tick_mark_size(5)
            .x_desc(map.column_axis)
            .y_desc(map.row_axis)
            .x_labels(nc * 2 + 1)
            .y_labels(nr * 2 + 1)
            .x_label_formatter(&|v| label(&column_names, sc, *v, false))
            .y_label_formatter(&|v| label(&row_names, sr, *v, from_top))
            .draw()
            .map_err(plot_error)?;
        let plot_width = chart.plotting_area().dim_in_pixel().0 as f64;
        let show_values = values_fit(map, &texts, plot_width);
        for (i, row) in map.values.iter().enumerate() {
            for (j, &v) in row.iter().enumerate() {
                let t = scale.map_or(0.5, |s| s.position(v));
                let color = if v.is_finite() { shade(t) } else { EMPTY };
                let y = if map.rows_rise { i } else { nr - 1 - i } as f64;
                let x = j as f64;
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(x, y), (x + 1.0, y + 1.0)],
                        color.filled(),
                    )))
                    .map_err(plot_error)?;
                // An outlier: its colour is the scale's end; a triangle in the corner
                // (up above the scale, down below it) says that it lies beyond.
                let beyond = scale.map_or(0, |s| if v.is_finite() { s.beyond(v) } else { 0 });
                if beyond != 0 {
                    chart
                        .draw_series(std::iter::once(outlier_mark(x + 1.0, y + 1.0, beyond)))
                        .map_err(plot_error)?;
                }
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
        colour_bar(&bar, map, scale)?;
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

/// The colour of a cell without a value.
const EMPTY: RGBColor = RGBColor(200, 200, 200);

/// A small triangle at the top-right corner `(x, y)` of a cell (in cell units), pointing
/// up for a value above the scale and down for one below it.
fn outlier_mark(x: f64, y: f64, beyond: i8) -> Polygon<(f64, f64)> {
    let (w, h) = (0.16, 0.2);
    let points = if beyond > 0 {
        vec![(x - w, y - h), (x - 0.5 * w, y - 0.05), (x - 0.02, y - h)]
    } else {
        vec![
            (x - w, y - 0.05),
            (x - 0.5 * w, y - h),
            (x - 0.02, y - 0.05),
        ]
    };
    Polygon::new(points, BLACK.filled())
}

/// The colour bar at the right: the gradient with labelled ticks, the quantity along it,
/// the outlier marks' meaning where there are outliers, and the empty cells' meaning.
fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    map: &HeatMap,
    scale: Option<Scale>,
) -> crate::report::ReportResult<()> {
    let (top, bottom, left, width) = (70i32, SIZE.1 as i32 - 120, 14i32, 22i32);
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
    let small = ("sans-serif", 13).into_font().color(&BLACK);
    let at = ("sans-serif", 13)
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    if let Some(s) = scale {
        for v in s.ticks() {
            let y = bottom - ((bottom - top) as f64 * s.position(v)).round() as i32;
            area.draw(&PathElement::new(
                vec![(left + width, y), (left + width + 4, y)],
                BLACK.stroke_width(1),
            ))
            .map_err(plot_error)?;
            area.draw(&Text::new(
                short_number(v, 4),
                (left + width + 6, y),
                at.clone(),
            ))
            .map_err(plot_error)?;
        }
    }
    let mut y = bottom + 12;
    let outliers = scale.is_some_and(|s| {
        map.values
            .iter()
            .flatten()
            .any(|&v| v.is_finite() && s.beyond(v) != 0)
    });
    if outliers {
        area.draw(&Polygon::new(
            vec![(left + 4, y + 12), (left + 11, y), (left + 18, y + 12)],
            BLACK.filled(),
        ))
        .map_err(plot_error)?;
        area.draw(&Text::new("beyond", (left + width + 4, y), small.clone()))
            .map_err(plot_error)?;
        area.draw(&Text::new(
            "the scale",
            (left + width + 4, y + 13),
            small.clone(),
        ))
        .map_err(plot_error)?;
        y += 32;
    }
    if map.values.iter().flatten().any(|v| !v.is_finite()) {
        area.draw(&Rectangle::new(
            [(left, y), (left + width, y + 14)],
            EMPTY.filled(),
        ))
        .map_err(plot_error)?;
        area.draw(&Text::new(
            map.empty.to_string(),
            (left + width + 4, y),
            small,
        ))
        .map_err(plot_error)?;
    }
    let rotated = ("sans-serif", 14)
        .into_font()
        .transform(FontTransform::Rotate270)
        .color(&BLACK)
        .pos(Pos::new(HPos::Center, VPos::Center));
    area.draw(&Text::new(
        map.quantity.to_string(),
        (left + width + 72, (top + bottom) / 2),
        rotated,
    ))
    .map_err(plot_error)?;
    Ok(())
}

#[cfg(test)]
mod tests;
