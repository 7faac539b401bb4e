//! The sweep table (one row per grid point) and its plot.

use super::output::OutputDir;
use super::plot::{self, Series};
use super::table::{float_column, frame, write_parquet};
use crate::sweep::{SweepPoint, Vary};
use polars::prelude::*;
use std::path::{Path, PathBuf};

/// One row per point: the point number, the varied values, then the verdict columns
/// (empty where the point failed, with the reason in `status`).
pub fn frame_of(
    points: &[SweepPoint],
    varies: &[Vary],
    segments: &[String],
) -> crate::report::ReportResult<DataFrame> {
    let timed = points
        .iter()
        .find_map(|p| p.result.as_ref().ok().map(|r| r.timed))
        .unwrap_or(true);
    let loss = if timed {
        super::mission::rows::LossUnit::KilowattHour
    } else {
        super::mission::rows::LossUnit::Kilowatt
    };
    let (unit, per) = (loss.column_suffix(), loss.scale());
    let mut columns = vec![Column::new(
        "point".into(),
        points.iter().map(|p| p.index as u64).collect::<Vec<u64>>(),
    )];
    for (k, v) in varies.iter().enumerate() {
        columns.push(float_column(&v.label, points.iter().map(|p| p.shown[k])));
    }
    let opt = |name: String, f: &dyn Fn(&crate::sweep::PointResult) -> Option<f64>| {
        Column::new(
            name.into(),
            points
                .iter()
                .map(|p| p.result.as_ref().ok().and_then(f))
                .collect::<Vec<Option<f64>>>(),
        )
    };
    columns.push(opt(format!("variable_twist_loss_{unit}"), &|r| {
        Some(r.variable_twist_loss / per)
    }));
    columns.push(opt(format!("best_fixed_loss_{unit}"), &|r| {
        Some(r.best_fixed_loss / per)
    }));
    columns.push(opt("saving_percent".into(), &|r| Some(r.saving_percent)));
    for (b, name) in segments.iter().enumerate() {
        columns.push(opt(format!("blade_{name}_loss_{unit}"), &|r| {
            r.blade_losses.get(b).copied().flatten().map(|l| l / per)
        }));
    }
    columns.push(opt("cd0".into(), &|r| r.cd0));
    let burns_fuel = points
        .iter()
        .any(|p| p.result.as_ref().is_ok_and(|r| r.fuel_saving_kg.is_some()));
    if burns_fuel {
        columns.push(opt("fuel_saving_kg".into(), &|r| r.fuel_saving_kg));
        columns.push(opt("fuel_saving_percent".into(), &|r| {
            r.fuel_saving_percent
        }));
    }
    columns.push(super::table::text_column(
        "warnings",
        points.iter().map(|p| {
            p.result
                .as_ref()
                .map(|r| r.warnings.join("; "))
                .unwrap_or_default()
        }),
    ));
    columns.push(super::table::text_column(
        "status",
        points.iter().map(|p| match &p.result {
            Ok(_) => "ok".to_string(),
            Err(e) => e.to_string(),
        }),
    ));
    frame(columns)
}

/// The saving against the first varied field (one curve per value of a second), or a heat
/// map over the first two varied fields.
pub fn saving_plot(points: &[SweepPoint], varies: &[Vary]) -> crate::report::ReportResult<String> {
    let saving = |p: &SweepPoint| p.result.as_ref().map_or(f64::NAN, |r| r.saving_percent);
    match varies {
        [] => plot::line_chart("Variable-twist saving", "point", "saving [%]", &[]),
        [one] => plot::line_chart(
            "Variable-twist saving over the best fixed blade",
            &axis_words(one),
            "saving of lost energy [%]",
            &[Series {
                name: "saving".into(),
                points: points
                    .iter()
                    .map(|p| (p.shown[0], saving(p)))
                    .filter(|q| q.1.is_finite())
                    .collect(),
            }],
        ),
        [a, b, ..] => {
            let rows = axis_labels(&a.shown);
            let cols = axis_labels(&b.shown);
            let mut grid = vec![vec![f64::NAN; cols.len()]; rows.len()];
            for p in points {
                let i = a.shown.iter().position(|v| *v == p.shown[0]);
                let j = b.shown.iter().position(|v| *v == p.shown[1]);
                if let (Some(i), Some(j)) = (i, j) {
                    grid[i][j] = saving(p);
                }
            }
            let (row_axis, column_axis) = (axis_words(a), axis_words(b));
            super::heatmap::draw(&super::heatmap::HeatMap {
                title: "Variable-twist saving over the best fixed blade",
                row_axis: &row_axis,
                column_axis: &column_axis,
                rows: &rows,
                columns: &cols,
                values: &grid,
                digits: 3,
                quantity: "saving of lost energy [%] (higher: variable twist pays more)",
                per_row: false,
            })
        }
    }
}

/// Tick labels of one axis: a common number of decimals, the fewest (at most 6) that
/// keep the labels distinct.
pub fn axis_labels(values: &[f64]) -> Vec<String> {
    let format = |d: usize| -> Vec<String> { values.iter().map(|v| format!("{v:.d$}")).collect() };
    let distinct = |texts: &[String]| {
        let mut sorted = texts.to_vec();
        sorted.sort();
        sorted.dedup();
        sorted.len() == texts.len()
    };
    let decimals = (0..=6).find(|&d| distinct(&format(d))).unwrap_or(6);
    format(decimals)
}

/// A varied field as words with its unit: `dash.speed` in kt becomes `dash speed [kt]`.
pub fn axis_words(v: &Vary) -> String {
    let words = format!("{} {}", v.table, v.field.replace('_', " "));
    if v.unit.is_empty() {
        words
    } else {
        format!("{words} [{}]", v.unit)
    }
}

/// Writes `sweep.csv`, `sweep.parquet`, `sweep.md` and `saving.svg` into `out` (atomically).
pub fn write(
    df: &DataFrame,
    points: &[SweepPoint],
    varies: &[Vary],
    out: &Path,
) -> crate::report::ReportResult<PathBuf> {
    let dir = OutputDir::create(out)?;
    dir.write("sweep.csv", &super::table::to_csv(df)?)?;
    write_parquet(df, &dir.staging().join("sweep.parquet"))?;
    dir.write(
        "sweep.md",
        &format!("# Sweep\n\n{}", super::table::to_markdown(df)),
    )?;
    dir.write("saving.svg", &saving_plot(points, varies)?)?;
    dir.commit()
}
