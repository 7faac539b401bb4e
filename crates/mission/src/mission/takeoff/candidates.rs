//! Every candidate of a study through its take-off (the `takeoff` table).

use super::TakeoffRun;
use super::flown::fly;
use crate::aero::strip::Blade;
use crate::mission::flight::SegmentDesign;
use crate::mission::fuel::{FlownBlade, FuelFlight};
use crate::mission::{CrossFailure, Mission};

/// One candidate blade through one take-off segment (a row of the `takeoff` table).
#[derive(Debug, Clone, PartialEq)]
pub struct TakeoffRow {
    pub blade: FlownBlade,
    /// The take-off segment (index).
    pub segment: usize,
    /// The run, or why the blade cannot take the aircraft off.
    pub run: Result<TakeoffRun, CrossFailure>,
    /// Whether the run is no longer than the segment's `max_takeoff_distance` (`None`:
    /// the segment gives none, or the blade does not take off).
    pub meets_field: Option<bool>,
}

/// Every candidate (`candidates`: each blade and what it is) through every take-off segment
/// of `designs`, the aircraft at its take-off weight, in parallel; empty without a take-off.
/// A candidate's run is taken from its flight in fuel (`flights`, from the take-off weight:
/// the same run) where it has one, and from the segment's design for its own blade; the
/// others are flown here.
pub fn table(
    mission: &Mission,
    designs: &[SegmentDesign],
    cd0: Option<f64>,
    candidates: &[(FlownBlade, &Blade)],
    flights: &[&FuelFlight],
) -> Vec<TakeoffRow> {
    use rayon::prelude::*;
    let (Some(aircraft), Some(cd0)) = (mission.aircraft.as_ref(), cd0) else {
        return Vec::new();
    };
    let pairs: Vec<(usize, FlownBlade, &Blade)> = designs
        .iter()
        .enumerate()
        .filter(|(_, d)| d.takeoff.is_some())
        .flat_map(|(k, _)| candidates.iter().map(move |&(b, blade)| (k, b, blade)))
        .collect();
    pairs
        .into_par_iter()
        .map(|(k, blade, angles)| {
            let design = &designs[k];
            // A run flown already: in the candidate's flight, or the segment's own blade's.
            let flown =
                flights
                    .iter()
                    .find(|f| f.blade == blade)
                    .and_then(|f| match &f.segments[k] {
                        Ok(s) => s.takeoff.map(Ok),
                        Err(e) => Some(Err(e.clone())),
                    });
            let run = match (
                flown,
                design.takeoff,
                angles.beta == design.design.blade.beta,
            ) {
                (Some(run), _, _) => run,
                (None, Some(own), true) => Ok(own),
                _ => {
                    let field = design
                        .segment
                        .takeoff_field(aircraft, cd0)
                        .expect("a take-off's field altitude is checked when it is designed");
                    fly(design, &field, angles, None)
                }
            };
            let limit = design.segment.takeoff.and_then(|s| s.max_distance);
            TakeoffRow {
                blade,
                segment: k,
                meets_field: limit.zip(run.as_ref().ok()).map(|(l, r)| r.distance() <= l),
                run,
            }
        })
        .collect()
}
