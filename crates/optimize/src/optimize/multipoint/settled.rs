//! Designs at the wakes they shed (`docs/model.md` §4d): for the displaced wake, the
//! multi-point optimum at every point's frozen wake, then each point's wake updated from
//! the blade's own loading there, until every wake settles. Each wake iteration starts from
//! the last one's design (its blade, settings and collectives), which is near the next
//! one's: the wakes move less every iteration.

use super::mechanism::best_mechanism_within;
use super::{Bounds, ConstrainedPoint, FixedTwist, Mechanism, MechanismDesign, Method, Solver};
use super::{best_fixed_twist_with, keeps_bounds};
use crate::aero::strip::settle::settle_wakes;
use crate::aero::strip::{Blade, StripModel};
use crate::optimize::OptimizeError;

/// `design(points, last)` solved at every point's frozen wake (`last`: the design of the
/// wake iteration before, if any), each wake then updated from the blade that its point
/// flies (`lifts(result, point, model)`) until every wake settles; the light wake's models
/// are used as they are.
fn settled<T: Clone>(
    points: &[ConstrainedPoint<'_>],
    design: impl Fn(&[ConstrainedPoint<'_>], Option<&T>) -> Result<T, OptimizeError>,
    lifts: impl Fn(&T, usize, &StripModel) -> Vec<f64>,
) -> Result<T, OptimizeError> {
    let models: Vec<&StripModel> = points.iter().map(|p| p.model).collect();
    let mut last: Option<T> = None;
    let (_, result) = settle_wakes(
        &models,
        &[],
        |frozen| {
            let at: Vec<ConstrainedPoint<'_>> = points
                .iter()
                .zip(frozen)
                .map(|(p, &model)| ConstrainedPoint { model, ..*p })
                .collect();
            let t = design(&at, last.as_ref())?;
            last = Some(t.clone());
            Ok::<T, OptimizeError>(t)
        },
        lifts,
        |_| true,
    )?;
    Ok(result)
}

/// The best fixed blade ([`best_fixed_twist_with`]) at the settled wakes of its own blade
/// (once, on the points' own models, for the light wake), by `solver`. The first wake
/// iteration starts from `start` and `known`, each later one from the last one's blade and
/// collectives where that keeps every engine bound at the new wakes (else from `start`).
/// Where the wakes do not settle with the design on its bounds, the design pulled back
/// inside them.
pub fn best_fixed_twist_settled(
    points: &[ConstrainedPoint<'_>],
    start: &Blade,
    known: &[Option<f64>],
    solver: &dyn Solver,
) -> Result<FixedTwist, OptimizeError> {
    let with = |bounds| {
        settled(
            points,
            |at, last: Option<&FixedTwist>| {
                let warm =
                    last.filter(|l| keeps_bounds(at, &vec![l.blade.clone(); at.len()], &l.shifts));
                match warm {
                    Some(l) => {
                        let shifts: Vec<Option<f64>> = l.shifts.iter().map(|&s| Some(s)).collect();
                        let f = best_fixed_twist_with(at, &l.blade, &shifts, bounds, solver)?;
                        Ok(FixedTwist {
                            method: continued(f.method, l.method),
                            iterations: l.iterations + f.iterations,
                            ..f
                        })
                    }
                    None => best_fixed_twist_with(at, start, known, bounds, solver),
                }
            },
            |f: &FixedTwist, k, m| m.lifts(&f.blade.beta, f.shifts[k]),
        )
    };
    with(Bounds::Multipliers).or_else(|e| match e {
        OptimizeError::Strip(crate::aero::strip::StripError::WakeNotSettled { .. }) => {
            with(Bounds::PullBack)
        }
        e => Err(e),
    })
}

/// [`best_mechanism`](super::best_mechanism) at the settled wakes of its own blades: each
/// point's wake follows the blade it flies (its base, settings and collective). The first
/// wake iteration starts from `warm` (else `start`), each later one from the last one's
/// design.
pub fn best_mechanism_settled(
    points: &[ConstrainedPoint<'_>],
    start: &FixedTwist,
    mechanism: &Mechanism,
    warm: Option<&MechanismDesign>,
    solver: &dyn Solver,
) -> Result<MechanismDesign, OptimizeError> {
    let with = |bounds| {
        settled(
            points,
            |at, last: Option<&MechanismDesign>| {
                let Some(l) = last else {
                    return best_mechanism_within(
                        at,
                        start,
                        mechanism,
                        (warm, true),
                        bounds,
                        solver,
                    );
                };
                let d =
                    best_mechanism_within(at, start, mechanism, (Some(l), false), bounds, solver)?;
                Ok(MechanismDesign {
                    method: continued(d.method, l.method),
                    iterations: l.iterations + d.iterations,
                    ..d
                })
            },
            |d: &MechanismDesign, k, m| m.lifts(&d.blades[k].beta, d.shifts[k]),
        )
    };
    // Where the wakes do not settle with the design on its bounds (each wake iteration's
    // multipliers move its blades), the design pulled back inside them.
    with(Bounds::Multipliers).or_else(|_| with(Bounds::PullBack))
}

/// How a design started from the last wake iteration's was found: as that one was, where
/// it only confirmed it (`Method::Start`).
fn continued(method: Method, last: Method) -> Method {
    if method == Method::Start {
        last
    } else {
        method
    }
}
