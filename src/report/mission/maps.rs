//! `mission --out`: the off-design map of every designed blade and of the best fixed
//! blade, each segment's operating point marked on it (`maps/NAME.*`).

use crate::map::{self, MapCondition, MapPoint};
use crate::mission::flight::CrossValues;
use crate::mission::study::Study;
use crate::report::ReportResult;
use crate::report::map::{Quantity, write_into};
use crate::report::output::OutputDir;
use crate::report::plot::Mark;

/// Advance ratios of a map: from 0.1 to 1.25 times the largest of the mission's, 61
/// points (steps of 2% of the range: an efficiency peak is drawn within about 0.1% of its
/// height, where 25 points cut it by up to 2%).
fn advance_ratios(study: &Study) -> Vec<f64> {
    let top = study
        .designs
        .iter()
        .map(|d| d.model.advance_ratio())
        .fold(0.0, f64::max);
    let (lo, hi) = (0.1, 1.25 * top.max(0.2));
    (0..61).map(|k| lo + (hi - lo) * k as f64 / 60.0).collect()
}

/// Writes the maps. Each blade is mapped at the condition (rpm and altitude) of every
/// segment it flies, one set of lines per distinct condition, each with the pitches the
/// blade takes at that condition's segments and those segments' own advance ratios added
/// to the grid: every segment's mark (the blade flown there) lies on a vertex of the line
/// drawn at its own condition and pitch, so no mark sits off its curve or above a peak
/// that the grid cuts.
pub fn write_maps(
    dir: &OutputDir,
    study: &Study,
    stem: &dyn Fn(&str) -> String,
) -> ReportResult<()> {
    let grid = advance_ratios(study);
    let mut blades: Vec<(
        String,
        &crate::aero::strip::Blade,
        Vec<Option<&CrossValues>>,
    )> = study
        .designs
        .iter()
        .enumerate()
        .map(|(b, d)| {
            let flown = (0..study.designs.len())
                .map(|k| study.at(b, k).result.as_ref().ok())
                .collect();
            (d.segment.name.clone(), &d.design.blade, flown)
        })
        .collect();
    if let Ok(v) = &study.verdict {
        let flown = v.fixed_at.iter().map(|r| r.as_ref().ok()).collect();
        blades.push(("best-fixed".into(), &v.fixed.blade, flown));
    }
    'blade: for (name, blade, flown) in blades {
        // The conditions the blade flies, in segment order.
        let mut conditions: Vec<MapCondition> = Vec::new();
        for (s, v) in study.designs.iter().zip(&flown) {
            let at = MapCondition {
                rpm: s.segment.rpm,
                altitude: s.segment.altitude,
            };
            if v.is_some() && !conditions.contains(&at) {
                conditions.push(at);
            }
        }
        let mut points: Vec<MapPoint> = Vec::new();
        for at in &conditions {
            let here = || {
                study
                    .designs
                    .iter()
                    .zip(&flown)
                    .filter(move |(s, _)| {
                        s.segment.rpm == at.rpm && s.segment.altitude == at.altitude
                    })
                    .filter_map(|(s, v)| v.map(|v| (s, v)))
            };
            let mut pitches: Vec<f64> = here().map(|(_, v)| v.beta_75).collect();
            pitches.sort_by(f64::total_cmp);
            pitches.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
            let mut js: Vec<f64> = grid
                .iter()
                .copied()
                .chain(here().map(|(s, _)| s.model.advance_ratio()))
                .collect();
            js.sort_by(f64::total_cmp);
            js.dedup();
            // A map that cannot be computed (a supersonic tip at the largest J) is left
            // out: the mission's own results do not depend on it.
            match map::map(
                &study.propeller,
                Some(blade),
                &js,
                &pitches,
                *at,
                &study.options,
            ) {
                Ok(p) => points.extend(p),
                Err(_) => continue 'blade,
            }
        }
        if points.is_empty() {
            continue;
        }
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
        let title = match conditions.as_slice() {
            [at] => format!(
                "{} blade: map at {} rpm, {} m, segments marked",
                name,
                crate::report::table::short_number(at.rpm, 6),
                crate::report::table::short_number(at.altitude, 6)
            ),
            _ => format!("{name} blade: map at each segment's rpm and altitude, segments marked"),
        };
        write_into(
            dir,
            &format!("maps/{}", stem(&name)),
            &points,
            &title,
            &marks,
        )?;
    }
    Ok(())
}
