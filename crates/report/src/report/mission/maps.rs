//! `mission --out`: the study's maps (`mission::maps`, a stage of the study) drawn, each
//! segment's operating point marked on its blade's map (`maps/NAME.*`).

use crate::mission::flight::CrossValues;
use crate::mission::maps::BladeMap;
use crate::mission::study::Study;
use crate::report::ReportResult;
use crate::report::map::{Quantity, write_into};
use crate::report::output::OutputDir;
use crate::report::plot::Mark;

/// Draws the maps (a map that could not be computed is left out; `failures` names it).
pub fn write_maps(
    dir: &OutputDir,
    study: &Study,
    maps: &[BladeMap],
    stem: &dyn Fn(&str) -> String,
) -> ReportResult<()> {
    for m in maps {
        let Ok(points) = &m.points else { continue };
        if points.is_empty() {
            continue;
        }
        let flown: Vec<Option<&CrossValues>> = study.flown_at(m.blade).collect();
        let marks = |q: Quantity| -> Vec<Mark> {
            study
                .designs
                .iter()
                .zip(&flown)
                .filter_map(|(s, v)| {
                    let v = (*v)?;
                    let c = v.coefficients;
                    let j = s.model.advance_ratio();
                    let y = match q {
                        Quantity::Efficiency => c.propulsive_efficiency(j)?,
                        Quantity::ThrustCoefficient => c.ct,
                        Quantity::PowerCoefficient => c.cp,
                    };
                    Some(Mark {
                        label: s.segment.name.clone(),
                        x: j,
                        y,
                    })
                })
                .collect()
        };
        let title = match m.conditions.as_slice() {
            [at] => format!(
                "{} blade: map at {} rpm, {} m, segments marked",
                m.name,
                crate::report::table::short_number(at.rpm, 6),
                crate::report::table::short_number(at.altitude, 6)
            ),
            _ => format!(
                "{} blade: map at each segment's rpm and altitude, segments marked",
                m.name
            ),
        };
        write_into(
            dir,
            &format!("maps/{}", stem(&m.name)),
            points,
            &title,
            &marks,
        )?;
    }
    Ok(())
}

/// The maps that could not be computed, each with its reason (for `report.md`).
pub fn failures(maps: &[BladeMap]) -> Vec<String> {
    maps.iter()
        .filter_map(|m| {
            m.points
                .as_ref()
                .err()
                .map(|e| format!("the {} blade's map: {e}", m.name))
        })
        .collect()
}

/// The study's maps in one table: `blade`, then the map's columns (`report::map`); the
/// blades whose map could not be computed have no rows.
pub fn frame(study: &Study) -> ReportResult<Option<polars::prelude::DataFrame>> {
    let Some(maps) = &study.maps else {
        return Ok(None);
    };
    let drawn: Vec<(&str, &[crate::map::MapPoint])> = maps
        .iter()
        .filter_map(|m| {
            m.points
                .as_ref()
                .ok()
                .map(|p| (m.name.as_str(), p.as_slice()))
        })
        .collect();
    let points: Vec<crate::map::MapPoint> =
        drawn.iter().flat_map(|(_, p)| p.iter().cloned()).collect();
    let mut df = crate::report::map::frame_of(&points)?;
    let names: Vec<&str> = drawn
        .iter()
        .flat_map(|(n, p)| std::iter::repeat_n(*n, p.len()))
        .collect();
    df.insert_column(0, polars::prelude::Column::new("blade".into(), names))
        .map_err(|e| crate::report::ReportError::output("the blade maps' table", e))?;
    Ok(Some(df))
}
