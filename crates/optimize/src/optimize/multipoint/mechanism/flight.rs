//! A mechanism's design flown at its points (`super::best_mechanism`'s closing flight).

use super::Layout;
use crate::aero::strip::{Blade, StripModel};
use crate::optimize::multipoint::ConstrainedPoint;
use crate::optimize::multipoint::point_loss::repitch;

/// A design flown: its variables (centred, `Layout::centre`), each point's
/// blade re-pitched to its constraint from `shifts` (`predicted` or found before, as for
/// `super::evaluate`), `L` [J] and the shaft powers [W].
pub(super) struct Flight {
    pub(super) x: Vec<f64>,
    pub(super) blades: Vec<Blade>,
    pub(super) shifts: Vec<f64>,
    pub(super) loss: f64,
    pub(super) powers: Vec<f64>,
}

/// `x` flown at every point (see [`Flight`]).
pub(super) fn fly(
    points: &[ConstrainedPoint<'_>],
    layout: &Layout,
    x: &[f64],
    shifts: &[f64],
    predicted: bool,
) -> Result<Flight, crate::optimize::OptimizeError> {
    let mut x = x.to_vec();
    layout.centre(&mut x);
    let blades: Vec<Blade> = (0..points.len()).map(|k| layout.blade(&x, k)).collect();
    let models: Vec<Option<StripModel>> = points
        .iter()
        .enumerate()
        .map(|(k, p)| layout.model(p, &x, k))
        .collect();
    let flown: Vec<ConstrainedPoint<'_>> = points
        .iter()
        .zip(&models)
        .map(|(p, m)| {
            m.as_ref()
                .map_or(*p, |model| ConstrainedPoint { model, ..*p })
        })
        .collect();
    let mut shifts = shifts.to_vec();
    for ((p, s), blade) in flown.iter().zip(shifts.iter_mut()).zip(&blades) {
        *s = repitch(p, blade, *s, predicted)?;
    }
    let (loss, powers) = super::super::flown_loss(&flown, &blades, &shifts);
    Ok(Flight {
        x,
        blades,
        shifts,
        loss,
        powers,
    })
}
