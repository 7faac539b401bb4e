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
    dir.write(
        "cd_alpha.svg",
        &plot::line_chart(
            &format!("Drag: {title}"),
            "angle of attack [deg]",
            "Cd",
            &series("Cd", &|p| (p.alpha_deg, p.cd)),
        )?,
    )?;
    dir.write(
        "drag_polar.svg",
        &plot::line_chart(
            &format!("Drag polar: {title}"),
            "Cd",
            "Cl",
            &series("Cl against Cd", &|p| (p.cd, p.cl)),
        )?,
    )?;
    dir.commit()
}
