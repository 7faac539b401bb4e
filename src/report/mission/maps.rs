//! `mission --out`: the off-design map of every designed blade and of the best fixed
//! blade, each segment's operating point marked on it (`maps/NAME.*`).

use crate::map::{self, MapCondition, MapPoint};
use crate::mission::flight::CrossValues;
use crate::mission::study::Study;
use crate::report::ReportResult;
use crate::report::map::{Quantity, write_into};
use crate::report::output::OutputDir;
use crate::report::plot::Mark;

/// Advance ratios of a map: from 0.1 to 1.25 times the largest of the mission's.
fn advance_ratios(study: &Study) -> Vec<f64> {
    let top = study
        .designs
        .iter()
        .map(|d| d.model.advance_ratio())
        .fold(0.0, f64::max);
    let (lo, hi) = (0.1, 1.25 * top.max(0.2));
    (0..25).map(|k| lo + (hi - lo) * k as f64 / 24.0).collect()
}

/// Writes the maps. Each blade is mapped at the rpm and altitude of its own segment (the
/// best fixed blade at the first segment's), with one line per pitch it takes in the
/// mission; the marks are the blade flown at each segment (whose rpm and altitude may
/// differ: coefficients against J depend on them only through Mach and Reynolds numbers).
pub fn write_maps(
    dir: &OutputDir,
    study: &Study,
    stem: &dyn Fn(&str) -> String,
) -> ReportResult<()> {
    let js = advance_ratios(study);
    let mut blades: Vec<(
        String,
        usize,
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
            (d.segment.name.clone(), b, &d.design.blade, flown)
        })
        .collect();
    if let Ok(v) = &study.verdict {
        let flown = v.fixed_at.iter().map(|r| r.as_ref().ok()).collect();
        blades.push(("best-fixed".into(), 0, &v.fixed.blade, flown));
    }
    for (name, home, blade, flown) in blades {
        let d = &study.designs[home];
        let mut pitches: Vec<f64> = flown.iter().flatten().map(|v| v.beta_75).collect();
        pitches.sort_by(f64::total_cmp);
        pitches.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        if pitches.is_empty() {
            continue;
        }
        let at = MapCondition {
            rpm: d.segment.rpm,
            altitude: d.segment.altitude,
        };
        // A map that cannot be computed (a supersonic tip at the largest J) is left out:
        // the mission's own results do not depend on it.
        let Ok(points): Result<Vec<MapPoint>, _> = map::map(
            &study.propeller,
            Some(blade),
            &js,
            &pitches,
            at,
            &study.options,
        ) else {
            continue;
        };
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
        let title = format!(
            "{} blade: map at {} rpm, {} m, segments marked",
            name,
            crate::report::table::short_number(at.rpm, 6),
            crate::report::table::short_number(at.altitude, 6)
        );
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
