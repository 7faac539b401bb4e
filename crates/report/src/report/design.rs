//! A designed blade's stations (`proptrade design`): the terminal table, CSV and the plot
//! of chord and blade angle along the span.

use super::ReportResult;
use super::plot::{Series, line_chart};
use super::table::{TextTable, float_column, frame, to_csv};
use crate::optimize::chord::DesignStation;

/// The stations as a terminal table: `x, c/R, beta, Cl`.
pub fn design_text(stations: &[DesignStation]) -> String {
    TextTable::default()
        .number("x", "", stations.iter().map(|s| Some(s.x)), 4)
        .number(
            "c/R",
            "",
            stations.iter().map(|s| Some(s.chord_over_radius)),
            4,
        )
        .number("beta", "deg", stations.iter().map(|s| Some(s.beta_deg)), 4)
        .number("Cl", "", stations.iter().map(|s| Some(s.cl)), 4)
        .render()
}

/// The stations as a table: `x, chord_over_radius, beta_deg, cl`.
pub fn design_frame(stations: &[DesignStation]) -> ReportResult<polars::prelude::DataFrame> {
    frame(vec![
        float_column("x", stations.iter().map(|s| s.x)),
        float_column(
            "chord_over_radius",
            stations.iter().map(|s| s.chord_over_radius),
        ),
        float_column("beta_deg", stations.iter().map(|s| s.beta_deg)),
        float_column("cl", stations.iter().map(|s| s.cl)),
    ])
}

/// The stations as CSV ([`design_frame`]).
pub fn design_csv(stations: &[DesignStation]) -> ReportResult<String> {
    to_csv(&design_frame(stations)?)
}

/// The chord (above) and the blade angle (below) along the span, one SVG of two charts.
pub fn design_plot(title: &str, stations: &[DesignStation]) -> ReportResult<String> {
    let series = |name: &str, f: fn(&DesignStation) -> f64| Series {
        name: name.to_string(),
        points: stations.iter().map(|s| (s.x, f(s))).collect(),
    };
    let chord = line_chart(
        &format!("{title}: chord"),
        "x = r/R",
        "chord over tip radius c/R",
        &[series("c/R", |s| s.chord_over_radius)],
    )?;
    let beta = line_chart(
        &format!("{title}: blade angle"),
        "x = r/R",
        "blade angle [deg]",
        &[series("beta", |s| s.beta_deg)],
    )?;
    let (w, h) = super::plot::SIZE;
    let inner = |svg: &str, y: u32| {
        let body = svg.trim_start_matches(|c| c != '<').replacen(
            "<svg ",
            &format!("<svg x=\"0\" y=\"{y}\" "),
            1,
        );
        if body.starts_with("<?xml") {
            body.split_once("?>")
                .map_or(body.clone(), |(_, rest)| rest.to_string())
        } else {
            body
        }
    };
    Ok(format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{}\" viewBox=\"0 0 {w} {}\">\n{}\n{}\n</svg>\n",
        2 * h,
        2 * h,
        inner(&chord, 0),
        inner(&beta, h)
    ))
}
