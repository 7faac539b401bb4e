//! The study's first stages (`super::study::run`): one optimum blade per segment, then
//! every blade flown at every segment, re-pitched to meet that segment's constraint
//! (`docs/model.md` §§7-8).

use super::flight::{CrossValues, SegmentDesign, fly};
use super::fuel::{Flights, FlownBlade, FuelFlight};
use super::point::design_segment;
use super::{CrossFailure, Mission, MissionError, Segment, SegmentKind};
use rayon::prelude::*;

/// Where the aircraft's zero-lift drag coefficient came from.
#[derive(Debug, Clone, PartialEq)]
pub enum Cd0Source {
    Given,
    /// Derived from the thrust of the named dash segment.
    Dash(String),
}

/// The cross-evaluation of blade `blade` (designed at that segment index) at segment
/// `segment`; `Err` holds why no pitch meets the constraint.
#[derive(Debug, Clone, PartialEq)]
pub struct CrossPoint {
    pub blade: usize,
    pub segment: usize,
    pub result: Result<CrossValues, CrossFailure>,
}

/// The first stage's output: one design per segment, in file order, where CD0 came from,
/// and, with fuel, the variable-twist blade's flight (at whose weights the weight-dependent
/// segments are designed).
pub struct Designed {
    pub designs: Vec<SegmentDesign>,
    pub cd0: Option<(f64, Cd0Source)>,
    pub variable: Option<FuelFlight>,
}

/// The designs: dashes first, since they fix the aircraft's CD0, then the other segments;
/// with fuel, the variable-twist blade flies first and the weight-dependent segments are
/// then designed at the weight it has at their midpoint (or, where it cannot fly, at the
/// step where it fails).
pub fn designs(mission: &Mission) -> Result<Designed, MissionError> {
    let given = mission.aircraft.as_ref().and_then(|a| a.cd0);
    let is_dash = |s: &Segment| s.kind == SegmentKind::Dash;
    let dashes: Vec<SegmentDesign> = mission
        .segments
        .par_iter()
        .filter(|s| is_dash(s))
        .map(|s| {
            design_segment(mission, s, given, mission.aircraft.as_ref())
                .map_err(|e| e.in_segment(&s.name))
        })
        .collect::<Result<_, MissionError>>()?;
    let cd0 = match (given, dashes.first()) {
        (Some(c), _) => Some((c, Cd0Source::Given)),
        (None, Some(d)) => d
            .flight
            .map(|f| (f.cd0, Cd0Source::Dash(d.segment.name.clone()))),
        (None, None) => None,
    };
    // Every dash's thrust must exceed the induced drag (the first dash fixes CD0).
    for d in &dashes {
        if let Some(f) = d.flight
            && f.cd0 <= 0.0
        {
            return Err(MissionError::NonPositiveCd0 {
                segment: d.segment.name.clone(),
                cd0: f.cd0,
            });
        }
    }
    let cd0_value = cd0.as_ref().map(|c| c.0);
    let others: Vec<SegmentDesign> = mission
        .segments
        .par_iter()
        .filter(|s| !is_dash(s))
        .map(|s| {
            design_segment(mission, s, cd0_value, mission.aircraft.as_ref())
                .map_err(|e| e.in_segment(&s.name))
        })
        .collect::<Result<_, MissionError>>()?;
    // Back into file order.
    let (mut dash_iter, mut other_iter) = (dashes.into_iter(), others.into_iter());
    let designs: Vec<SegmentDesign> = mission
        .segments
        .iter()
        .filter_map(|s| {
            if is_dash(s) {
                dash_iter.next()
            } else {
                other_iter.next()
            }
        })
        .collect();
    let Some(sfc) = mission.sfc() else {
        return Ok(Designed {
            designs,
            cd0,
            variable: None,
        });
    };
    let variable = Flights {
        mission,
        cd0: cd0_value,
        designs: &designs,
        sfc,
    }
    .fly(FlownBlade::VariableTwist, None);
    let designs = super::fuel::redesign_as_flown(mission, cd0_value, designs, &variable)?;
    Ok(Designed {
        designs,
        cd0,
        variable: Some(variable),
    })
}

/// Every designed blade flown at every segment, in parallel (`cross[b * n + k]`: blade `b`
/// at segment `k`).
pub fn cross_evaluation(designs: &[SegmentDesign]) -> Vec<CrossPoint> {
    let n = designs.len();
    (0..n * n)
        .into_par_iter()
        .map(|k| {
            let (blade, segment) = (k / n, k % n);
            CrossPoint {
                blade,
                segment,
                result: fly(&designs[segment], &designs[blade].design.blade),
            }
        })
        .collect()
}
