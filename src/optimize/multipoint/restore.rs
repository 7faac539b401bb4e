//! Moving a design back towards a start that keeps the engine's power bounds (`super`'s
//! text): the largest step of the line between them that keeps every bound.

use super::{ConstrainedPoint, loss_and_violations, worst};
use crate::aero::strip::Blade;

/// `blade` if it keeps every bound; else the blade `start + t (blade - start)` with the
/// largest `t` in `[0, 1]` that keeps them (bisection, 50 halvings: `t` to 1e-15), given
/// that `start` keeps them.
pub(super) fn restore(
    points: &[ConstrainedPoint<'_>],
    start: &Blade,
    blade: &Blade,
    shifts: &[f64],
    blade_of: &dyn Fn(Vec<f64>) -> Blade,
) -> Blade {
    let at = |t: f64| {
        blade_of(
            start
                .beta
                .iter()
                .zip(&blade.beta)
                .map(|(a, b)| a + t * (b - a))
                .collect(),
        )
    };
    let keeps = |b: &Blade| {
        loss_and_violations(points, b, &mut shifts.to_vec()).is_some_and(|(_, g)| worst(&g) <= 0.0)
    };
    if keeps(blade) {
        return blade.clone();
    }
    at(largest_keeping(|t| keeps(&at(t))))
}

/// The largest `t` in `[0, 1]` for which `keeps(t)` holds, given that `keeps(0)` does:
/// bisection, 50 halvings (`t` to 1e-15).
pub(super) fn largest_keeping(keeps: impl Fn(f64) -> bool) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if keeps(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}
