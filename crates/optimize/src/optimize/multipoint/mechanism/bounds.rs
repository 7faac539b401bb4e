//! How a mechanism's design meets the engine's power bounds: on them, by their multipliers
//! (`super::super::engine_bounds`), or, as the fallback, pulled back inside them.

use super::flight::{Flight, fly};
use super::{Layout, Mechanism, MechanismDesign};
use crate::aero::strip::Blade;
use crate::optimize::multipoint::{ConstrainedPoint, FixedTwist};

/// How a mechanism's design meets the engine's power bounds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bounds {
    /// Optimised on the bounds that bind, by their multipliers
    /// ([`super::engine_bounds::on_bounds`]).
    Multipliers,
    /// Moved back along the line to the start until every bound holds (the fallback where
    /// the multipliers' designs do not settle: see `super::settled`).
    PullBack,
}

/// `design` moved back along the line to the start (every setting zero, the start's base)
/// to the largest step that keeps every power bound, where it breaks one that the start
/// keeps ([`largest_keeping`], bisection).
pub(super) fn pull_back(
    points: &[ConstrainedPoint<'_>],
    start: &FixedTwist,
    mechanism: &Mechanism,
    design: MechanismDesign,
    start_keeps: bool,
) -> Result<MechanismDesign, crate::optimize::OptimizeError> {
    let breaks = |d: &MechanismDesign| {
        points
            .iter()
            .zip(&d.powers)
            .any(|(p, &power)| p.power_bound().is_some_and(|max| power > max))
    };
    if !start_keeps || !breaks(&design) {
        return Ok(design);
    }
    let hub = points[0].model.propeller.hub_ratio;
    let layout = Layout::new(mechanism, &start.blade, hub);
    let n = layout.n;
    let mut found = design.base.beta.clone();
    for u in &design.settings {
        found.extend_from_slice(u);
    }
    let mut x0 = vec![0.0; found.len()];
    x0[..n].copy_from_slice(&start.blade.beta);
    let at = |t: f64| -> Vec<f64> {
        x0.iter()
            .zip(&found)
            .map(|(a, b)| a + t * (b - a))
            .collect()
    };
    let flies = |t: f64| {
        fly(points, &layout, &at(t), &design.shifts, false)
            .ok()
            .is_some_and(|f| {
                points
                    .iter()
                    .zip(&f.powers)
                    .all(|(p, &power)| p.power_bound().is_none_or(|max| power <= max))
            })
    };
    let x = at(largest_keeping(flies));
    let Flight {
        x,
        blades,
        shifts,
        loss,
        powers,
    } = fly(points, &layout, &x, &design.shifts, false)?;
    Ok(MechanismDesign {
        base: Blade::from_stations(start.blade.x.clone(), x[..n].to_vec(), hub),
        settings: (0..points.len())
            .map(|k| layout.settings(&x, k).to_vec())
            .collect(),
        extra_drag: (0..points.len())
            .filter_map(|k| layout.extra_drag(&x, k))
            .collect(),
        blades,
        shifts,
        loss,
        powers,
        ..design
    })
}

/// The largest `t` in `[0, 1]` for which `keeps(t)` holds, given that `keeps(0)` does:
/// bisection, 50 halvings (`t` to 1e-15).
fn largest_keeping(keeps: impl Fn(f64) -> bool) -> f64 {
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
