//! The mission energy of every candidate blade: its shaft and lost energy and, with fuel,
//! its mission fuel; from its own flight through the mission when fuel is burned, else
//! from the blade flown at each segment's design point (`docs/model.md` §8b).

use super::flight::{CrossValues, SegmentDesign, lost_power};
use super::fuel::{FlownBlade, FuelFlight};
use super::verdict::Verdict;
use super::{CrossFailure, NoVerdict};

/// Mission energy of one blade (or of the variable-twist blade).
#[derive(Debug, Clone, PartialEq)]
pub struct Energy {
    /// The blade: variable twist (each segment's own optimum), a segment's fixed blade, or
    /// the best fixed blade.
    pub blade: FlownBlade,
    /// `sum t_k P_k` [J] (`None` when the blade cannot fly the mission).
    pub shaft_energy: Option<f64>,
    /// Lost energy `sum t_k (P_k - T_k V_k)` [J] (Lock's power loss, Eq. 33, times time).
    pub lost_energy: Option<f64>,
    /// False when the blade cannot fly some segment (timed or not).
    pub feasible: bool,
    /// Mission fuel [kg], when the engine has an `sfc`.
    pub fuel: Option<f64>,
}

/// Mission energy of flying `values[k]` (one per segment) over the timed segments; a
/// blade that cannot fly some segment, timed or not, has none.
pub fn energy_of(
    designs: &[SegmentDesign],
    values: &[Option<&CrossValues>],
    blade: FlownBlade,
) -> Energy {
    let (mut shaft, mut lost) = (0.0, 0.0);
    let feasible = values.iter().all(Option::is_some);
    for (d, v) in designs.iter().zip(values) {
        if let (Some(t), Some(v)) = (d.segment.duration, v) {
            shaft += t * v.power;
            lost += t * lost_power(d, v);
        }
    }
    Energy {
        blade,
        shaft_energy: feasible.then_some(shaft),
        lost_energy: feasible.then_some(lost),
        feasible,
        fuel: None,
    }
}

/// The energy table: variable twist, each segment's blade, the best fixed blade and the
/// propeller file's own blade (`given_at`: flown at each segment); from their fuel flights
/// (`fuel`, in that order) when there are any, else from the cross-evaluation (one point per segment). Empty when
/// no segment is timed.
pub(super) fn energy_table(
    designs: &[SegmentDesign],
    cross: &[Result<CrossValues, CrossFailure>],
    verdict: &Result<Verdict, NoVerdict>,
    fuel: Option<&[&FuelFlight]>,
    given_at: Option<&[Result<CrossValues, CrossFailure>]>,
) -> Vec<Energy> {
    if !super::is_timed(designs.iter().map(|d| &d.segment)) {
        return Vec::new();
    }
    let n = designs.len();
    if let Some(f) = fuel {
        // A segment's blade flies the mission when it flies its own flight and every
        // segment's design point (the cross-evaluation, at the variable-twist blade's
        // weights); the best fixed blade does both by construction.
        let at_design_points = |b: FlownBlade| match b {
            FlownBlade::Designed(b) => (0..n).all(|k| cross[b * n + k].is_ok()),
            FlownBlade::Given => given_at.is_some_and(|g| g.iter().all(Result::is_ok)),
            _ => true,
        };
        let of = |flight: &FuelFlight| {
            let feasible = flight.feasible() && at_design_points(flight.blade);
            let total =
                |g: &dyn Fn(&super::fuel::SegmentFuel) -> f64| flight.total(g).filter(|_| feasible);
            Energy {
                blade: flight.blade,
                shaft_energy: total(&|s| s.shaft_energy),
                lost_energy: total(&|s| s.lost_energy),
                feasible,
                fuel: total(&|s| s.fuel),
            }
        };
        return f.iter().map(|flight| of(flight)).collect();
    }
    let at = |b: usize, s: usize| cross[b * n + s].as_ref().ok();
    let own: Vec<Option<&CrossValues>> = (0..n).map(|s| at(s, s)).collect();
    let mut rows: Vec<Energy> =
        std::iter::once(energy_of(designs, &own, FlownBlade::VariableTwist))
            .chain((0..n).map(|b| {
                let flown: Vec<Option<&CrossValues>> = (0..n).map(|s| at(b, s)).collect();
                energy_of(designs, &flown, FlownBlade::Designed(b))
            }))
            .collect();
    if let Ok(v) = verdict {
        let flown: Vec<Option<&CrossValues>> = v.fixed_at.iter().map(|r| r.as_ref().ok()).collect();
        rows.push(energy_of(designs, &flown, FlownBlade::BestFixed));
    }
    if let Some(g) = given_at {
        let flown: Vec<Option<&CrossValues>> = g.iter().map(|r| r.as_ref().ok()).collect();
        rows.push(energy_of(designs, &flown, FlownBlade::Given));
    }
    rows
}
