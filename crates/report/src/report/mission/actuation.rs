//! What the ideal variable twist asks for (`mission::mechanisms::ideal_actuation`): each
//! segment's optimum twist minus the best fixed blade's, collective removed, as a table
//! (`actuation`), a plot (`actuation.svg`), a line of the terminal and JSON `actuation`.

use crate::mission::authority::{IdealActuation, ideal_actuation};
use crate::mission::study::Study;
use crate::report::ReportResult;
use crate::report::plot::{Legend, Series, line_chart_marked};
use crate::report::table::{float_column, frame};
use polars::prelude::*;
use serde::Serialize;

/// Each segment's actuation, when the study has a verdict.
pub fn of(study: &Study) -> Option<Vec<IdealActuation>> {
    study
        .verdict
        .as_ref()
        .ok()
        .map(|v| ideal_actuation(&study.designs, v))
}

/// JSON `actuation`: per segment, the largest change and the change at each station.
#[derive(Debug, Clone, Serialize)]
pub struct JsonActuation {
    pub segment: String,
    pub largest_deg: f64,
    /// `(x, change [deg])` at the stations.
    pub change_deg: Vec<(f64, f64)>,
}

pub fn json(study: &Study) -> Vec<JsonActuation> {
    of(study)
        .unwrap_or_default()
        .into_iter()
        .map(|a| JsonActuation {
            largest_deg: a.largest.to_degrees(),
            change_deg: a
                .x
                .iter()
                .zip(&a.change)
                .map(|(x, c)| (*x, c.to_degrees()))
                .collect(),
            segment: a.segment,
        })
        .collect()
}

/// The table: `x`, then `change_deg_SEGMENT` per segment.
pub fn frame_of(study: &Study) -> ReportResult<Option<DataFrame>> {
    let Some(all) = of(study) else {
        return Ok(None);
    };
    let Some(first) = all.first() else {
        return Ok(None);
    };
    let mut columns = vec![float_column("x", first.x.iter().copied())];
    for a in &all {
        columns.push(float_column(
            &format!("change_deg_{}", a.segment),
            a.change.iter().map(|c| c.to_degrees()),
        ));
    }
    Ok(Some(frame(columns)?))
}

/// One line: the authority each segment asks for.
pub fn summary(study: &Study) -> Option<String> {
    let all = of(study)?;
    let parts: Vec<String> = all
        .iter()
        .map(|a| format!("{} +-{:.2} deg", a.segment, a.largest.to_degrees()))
        .collect();
    Some(format!(
        "The ideal variable twist asks for a twist change about the best fixed blade (collective removed) of {}.",
        parts.join(", ")
    ))
}

/// `actuation.svg`: the change per segment along the blade.
pub fn plot(study: &Study) -> ReportResult<Option<String>> {
    let Some(all) = of(study) else {
        return Ok(None);
    };
    let series: Vec<Series> = all
        .iter()
        .map(|a| Series {
            name: format!("{} (+-{:.2} deg)", a.segment, a.largest.to_degrees()),
            points: a
                .x
                .iter()
                .zip(&a.change)
                .map(|(x, c)| (*x, c.to_degrees()))
                .collect(),
        })
        .collect();
    line_chart_marked(
        &format!("{}: what the ideal variable twist asks for", study.name),
        "x = r/R",
        "twist change about the best fixed blade, collective removed [deg]",
        &series,
        &[],
        Legend::Above,
    )
    .map(Some)
}
