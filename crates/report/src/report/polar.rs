//! The section polar a station uses (`proptrade polar`): the table and its plots.

use super::ReportResult;
use super::output::OutputDir;
use super::plot::{self, Series};
use super::table::{float_column, frame};
use crate::aero::strip::Station;
use polars::prelude::DataFrame;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// One point of a section polar.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PolarPoint {
    pub alpha_deg: f64,
    pub cl: f64,
    pub cd: f64,
}

/// The polar of `station` at angles of attack from `from` to `to` [deg] in `step`; with a
/// deflected flap, `shift` [rad] is the angle of attack it adds (the station's
/// `extra_drag` holds its drag).
pub fn sample(station: &Station, from: f64, to: f64, step: f64, shift: f64) -> Vec<PolarPoint> {
    let n = ((to - from) / step).round() as usize;
    (0..=n)
        .map(|k| {
            let alpha_deg = from + step * k as f64;
            let (cl, cd) = station.section_at_alpha(alpha_deg.to_radians() + shift);
            PolarPoint { alpha_deg, cl, cd }
        })
        .collect()
}

/// The polar as a table (`alpha_deg, cl, cd, cl_over_cd`).
pub fn frame_of(points: &[PolarPoint]) -> ReportResult<DataFrame> {
    frame(vec![
        float_column("alpha_deg", points.iter().map(|p| p.alpha_deg)),
        float_column("cl", points.iter().map(|p| p.cl)),
        float_column("cd", points.iter().map(|p| p.cd)),
        float_column("cl_over_cd", points.iter().map(|p| p.cl / p.cd)),
    ])
}

/// Where the station is and its Mach and Reynolds numbers, short enough for a plot title.
pub fn describe(station: &Station) -> String {
    if station.parametric.is_none() && station.table.is_none() {
        // The paper's quartic polar has no Reynolds number.
        return format!("x = {:.3}, Mach {:.3}", station.x, station.polar.mach);
    }
    format!(
        "x = {:.3}, Mach {:.3}, Re {:.3e}",
        station.x, station.polar.mach, station.reynolds
    )
}

/// Writes the table (CSV, Parquet, Markdown) and the three plots (Cl and Cd against alpha,
/// Cd against Cl) into `out`.
pub fn write(points: &[PolarPoint], title: &str, out: &Path) -> ReportResult<PathBuf> {
    let dir = OutputDir::create(out)?;
    let df = frame_of(points)?;
    dir.write_table("polar", title, &df)?;
    let series = |name: &str, f: &dyn Fn(&PolarPoint) -> (f64, f64)| {
        vec![Series {
            name: name.into(),
            points: points.iter().map(f).collect(),
        }]
    };
    dir.write(
        "cl_alpha.svg",
        &plot::line_chart(
            &format!("Lift: {title}"),
            "angle of attack [deg]",
            "Cl",
            &series("Cl", &|p| (p.alpha_deg, p.cl)),
        )?,
    )?;
    // The drag plots show the drag bucket and its rise, not the post-stall drag that the
    // quartic polar runs up to (Cd of 5 and more at 25 deg), which would flatten the rest.
    let cap = drag_view(points);
    let shown: Vec<PolarPoint> = points
        .iter()
        .filter(|p| cap.is_none_or(|c| p.cd <= c))
        .cloned()
        .collect();
    let note = cap.map_or(String::new(), |c| {
        let top = points.iter().map(|p| p.cd).fold(0.0, f64::max);
        format!(
            " (Cd to {}; up to {} in polar.csv)",
            super::table::short_number(c, 3),
            super::table::short_number(top, 3)
        )
    });
    let drag_series = |name: &str, f: &dyn Fn(&PolarPoint) -> (f64, f64)| {
        vec![Series {
            name: name.into(),
            points: shown.iter().map(f).collect(),
        }]
    };
    dir.write(
        "cd_alpha.svg",
        &plot::line_chart_marked(
            &format!("Drag: {title}{note}"),
            "angle of attack [deg]",
            "Cd",
            &drag_series("Cd", &|p| (p.alpha_deg, p.cd)),
            &[],
            plot::Legend::Above,
        )?,
    )?;
    dir.write(
        "drag_polar.svg",
        &plot::line_chart_marked(
            &format!("Drag polar: {title}{note}"),
            "Cd",
            "Cl",
            &drag_series("Cl against Cd", &|p| (p.cd, p.cl)),
            &[],
            plot::Legend::Above,
        )?,
    )?;
    dir.commit()
}

/// The largest drag coefficient the drag plots show: 20 times the least (the bucket and
/// the rise towards stall, where a propeller works), at least 0.05; `None` when every
/// point is below it.
fn drag_view(points: &[PolarPoint]) -> Option<f64> {
    let least = points.iter().map(|p| p.cd).fold(f64::INFINITY, f64::min);
    let most = points.iter().map(|p| p.cd).fold(0.0, f64::max);
    let cap = (20.0 * least).max(0.05);
    (least.is_finite() && most > cap).then_some(cap)
}
