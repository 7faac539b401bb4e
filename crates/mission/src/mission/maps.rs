//! The study's maps, a stage of its own: the off-design map of every designed blade and of
//! the best fixed blade, at every condition (rpm and altitude) of the segments it flies, so
//! that each segment's operating point lies on its line (`report::mission::maps` draws them,
//! `map::map` computes each). Computed when asked for (`mission --out`, or `maps` in the
//! request), and stored in the study, so that every front end has them.

use super::flight::SegmentDesign;
use super::fuel::FlownBlade;
use crate::map::{self, MapCondition, MapPoint};
use rayon::prelude::*;

/// One blade's map.
#[derive(Debug, Clone)]
pub struct BladeMap {
    /// The blade: a segment's (its name) or `best-fixed`.
    pub name: String,
    pub blade: FlownBlade,
    /// The conditions mapped, in segment order.
    pub conditions: Vec<MapCondition>,
    /// The points, or why the map could not be computed (a supersonic tip at the largest
    /// advance ratio, say): that blade's failure, not the study's.
    pub points: Result<Vec<MapPoint>, String>,
}

/// Advance ratios of a map: from 0.1 to 1.25 times the largest of the mission's, 61
/// points (steps of 2% of the range: an efficiency peak is drawn within about 0.1% of its
/// height, where 25 points cut it by up to 2%).
fn advance_ratios(designs: &[SegmentDesign]) -> Vec<f64> {
    let top = designs
        .iter()
        .map(|d| d.model.advance_ratio())
        .fold(0.0, f64::max);
    let (lo, hi) = (0.1, 1.25 * top.max(0.2));
    (0..61).map(|k| lo + (hi - lo) * k as f64 / 60.0).collect()
}

/// A blade to map: its name, which it is, its angles and the pitch [rad at x = 0.75] it
/// takes at each segment (`None` where it does not fly it).
pub struct ToMap<'a> {
    pub name: String,
    pub blade: FlownBlade,
    pub angles: &'a crate::aero::strip::Blade,
    pub pitches: Vec<Option<f64>>,
}

/// Every map of `blades` (a study's designed blades and best fixed blade), in parallel.
/// Each is mapped at the condition of every segment it flies, one set of lines per
/// distinct condition, with the pitches it takes at that condition's segments and those
/// segments' own advance ratios added to the grid: every segment's operating point lies on
/// a vertex of the line at its own condition and pitch.
pub fn of_blades(
    propeller: &crate::propeller::Propeller,
    options: &crate::aero::strip::ModelOptions,
    designs: &[SegmentDesign],
    blades: Vec<ToMap<'_>>,
) -> Vec<BladeMap> {
    let grid = advance_ratios(designs);
    blades
        .into_par_iter()
        .map(|b| {
            let ToMap {
                name,
                blade: which,
                angles: blade,
                pitches,
            } = b;
            let mut conditions: Vec<MapCondition> = Vec::new();
            for (s, p) in designs.iter().zip(&pitches) {
                let at = MapCondition {
                    rpm: s.segment.rpm,
                    altitude: s.segment.altitude,
                };
                if p.is_some() && !conditions.contains(&at) {
                    conditions.push(at);
                }
            }
            let points = conditions
                .iter()
                .map(|at| {
                    let here = || {
                        designs.iter().zip(&pitches).filter(move |(s, _)| {
                            s.segment.rpm == at.rpm && s.segment.altitude == at.altitude
                        })
                    };
                    let mut at_pitches: Vec<f64> = here().filter_map(|(_, p)| *p).collect();
                    at_pitches.sort_by(f64::total_cmp);
                    at_pitches.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
                    let mut js: Vec<f64> = grid
                        .iter()
                        .copied()
                        .chain(
                            here()
                                .filter(|(_, p)| p.is_some())
                                .map(|(s, _)| s.model.advance_ratio()),
                        )
                        .collect();
                    js.sort_by(f64::total_cmp);
                    js.dedup();
                    map::map(
                        propeller,
                        Some(blade),
                        &js,
                        &at_pitches,
                        *at,
                        options,
                        &|| {},
                    )
                    .map_err(|e| e.to_string())
                })
                .collect::<Result<Vec<Vec<MapPoint>>, String>>()
                .map(|sets| sets.concat());
            BladeMap {
                name,
                blade: which,
                conditions,
                points,
            }
        })
        .collect()
}
