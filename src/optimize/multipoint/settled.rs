//! The best fixed blade at the wakes it sheds (`docs/model.md` §4d): for the displaced
//! wake, the multi-point optimum at every point's frozen wake, then each point's wake
//! updated from the blade's own loading there, until every wake settles.

use super::{ConstrainedPoint, FixedTwist, best_fixed_twist_from};
use crate::aero::strip::settle::settle_wakes;
use crate::aero::strip::{Blade, StripModel};
use crate::optimize::OptimizeError;

/// `design` solved at every point's frozen wake, each wake then updated from the blade
/// that its point flies (`lifts(result, point, model)`) until every wake settles; the light
/// wake's models are used as they are.
fn settled<T>(
    points: &[ConstrainedPoint<'_>],
    design: impl Fn(&[ConstrainedPoint<'_>]) -> Result<T, OptimizeError>,
    lifts: impl Fn(&T, usize, &StripModel) -> Vec<f64>,
) -> Result<T, OptimizeError> {
    let models: Vec<&StripModel> = points.iter().map(|p| p.model).collect();
    let (_, result) = settle_wakes(
        &models,
        |frozen| {
            let at: Vec<ConstrainedPoint<'_>> = points
                .iter()
                .zip(frozen)
                .map(|(p, &model)| ConstrainedPoint { model, ..*p })
                .collect();
            design(&at)
        },
        lifts,
    )?;
    Ok(result)
}

/// [`best_fixed_twist_from`] at the settled wakes of its own blade (once, on the points'
/// own models, for the light wake). Every iteration starts from `start` and `known`.
pub fn best_fixed_twist_settled(
    points: &[ConstrainedPoint<'_>],
    start: &Blade,
    known: &[Option<f64>],
) -> Result<FixedTwist, OptimizeError> {
    settled(
        points,
        |at| best_fixed_twist_from(at, start, known),
        |f: &FixedTwist, k, m| m.lifts(&f.blade.beta, f.shifts[k]),
    )
}

/// [`best_mechanism`](super::best_mechanism) at the settled wakes of its own blades: each
/// point's wake follows the blade it flies (its base, settings and collective).
pub fn best_mechanism_settled(
    points: &[ConstrainedPoint<'_>],
    start: &FixedTwist,
    mechanism: &super::Mechanism,
    warm: Option<&super::MechanismDesign>,
) -> Result<super::MechanismDesign, OptimizeError> {
    let with = |bounds| {
        settled(
            points,
            |at| super::mechanism::best_mechanism_with(at, start, mechanism, warm, bounds),
            |d: &super::MechanismDesign, k, m| m.lifts(&d.blades[k].beta, d.shifts[k]),
        )
    };
    // Where the wakes do not settle with the design on its bounds (each wake iteration's
    // multipliers move its blades), the design pulled back inside them.
    with(super::mechanism::Bounds::Multipliers)
        .or_else(|_| with(super::mechanism::Bounds::PullBack))
}
