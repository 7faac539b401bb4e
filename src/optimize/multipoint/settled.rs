//! The best fixed blade at the wakes it sheds (`docs/model.md` §4d): for the displaced
//! wake, the multi-point optimum at every point's frozen wake, then each point's wake
//! updated from the blade's own loading there, until every wake settles.

use super::{ConstrainedPoint, FixedTwist, best_fixed_twist_from};
use crate::aero::strip::settle::settle_wakes;
use crate::aero::strip::{Blade, StripModel};
use crate::optimize::OptimizeError;

/// [`best_fixed_twist_from`] at the settled wakes of its own blade (once, on the points'
/// own models, for the light wake). Every iteration starts from `start` and `known`.
pub fn best_fixed_twist_settled(
    points: &[ConstrainedPoint<'_>],
    start: &Blade,
    known: &[Option<f64>],
) -> Result<FixedTwist, OptimizeError> {
    let models: Vec<&StripModel> = points.iter().map(|p| p.model).collect();
    let (_, fixed) = settle_wakes(
        &models,
        |frozen| {
            let at: Vec<ConstrainedPoint<'_>> = points
                .iter()
                .zip(frozen)
                .map(|(p, &model)| ConstrainedPoint { model, ..*p })
                .collect();
            best_fixed_twist_from(&at, start, known)
        },
        |f: &FixedTwist, k, m| m.lifts(&f.blade.beta, f.shifts[k]),
    )?;
    Ok(fixed)
}

/// [`best_mechanism`](super::best_mechanism) at the settled wakes of its own blades: for
/// the displaced wake the mechanism is designed at every point's frozen wake, and each
/// wake updated from the blade that point flies (its base, settings and collective) until
/// every wake settles. The light wake's models are used as they are.
pub fn best_mechanism_settled(
    points: &[ConstrainedPoint<'_>],
    start: &FixedTwist,
    mechanism: &super::Mechanism,
    warm: Option<&super::MechanismDesign>,
) -> Result<super::MechanismDesign, OptimizeError> {
    let models: Vec<&StripModel> = points.iter().map(|p| p.model).collect();
    let (_, design) = settle_wakes(
        &models,
        |frozen| {
            let at: Vec<ConstrainedPoint<'_>> = points
                .iter()
                .zip(frozen)
                .map(|(p, &model)| ConstrainedPoint { model, ..*p })
                .collect();
            super::best_mechanism(&at, start, mechanism, warm)
        },
        |d: &super::MechanismDesign, k, m| m.lifts(&d.blades[k].beta, d.shifts[k]),
    )?;
    Ok(design)
}
