//! The engine's power bounds of a multi-point design, met by their multipliers
//! (`docs/model.md` §8c).
//!
//! At a point held to its thrust `T_k`, the design's term of the mission loss is
//! `f_k (P_k - T_k V_k)`, and `T_k V_k` does not depend on the blade. The Lagrangian of the
//! bounds `P_k <= P_max,k` (Karush-Kuhn-Tucker, multipliers `nu_k >= 0` [s]) is therefore
//!
//! `L + sum_k nu_k (P_k - P_max,k) = sum_k (f_k + nu_k) P_k + const`:
//!
//! the loss of the same points with the factors `f_k + nu_k`. The bounded optimum is the
//! unbounded optimum at the multipliers where every bound holds, and every bound with
//! `nu_k > 0` is met (`P_k = P_max,k`). A point's power does not rise as its own weight does,
//! so each multiplier is the root of `P_k(nu_k)/P_max,k - 1` on a bracket `[0, nu_hi]`
//! (the upper end found by doubling), by Brent's method; with several bounds, each in turn
//! until none moves (Gauss-Seidel). The design returned is one evaluated on the feasible
//! side of every root, within `MEET_TOL` of it: a design is never reported over a bound.
//! This replaces pulling a design back along the line to the start, which keeps the bound but
//! loses the optimum (measured on a three-point Beech problem: 0.27% of the loss, 130 times
//! the resolution of a brute-force grid that respects the bound).

use super::ConstrainedPoint;
use crate::optimize::OptimizeError;

/// A bound counts as kept within this fraction of the engine's power.
pub const BOUND_TOL: f64 = 1e-9;
/// A binding bound is met from inside within this fraction of the engine's power (0.5 W of
/// 500 kW: below the iteration's own tolerance of 1e-6 rad, far below a grid's resolution).
const MEET_TOL: f64 = 1e-6;
/// Sweeps over the bounds, at most (each bound's multiplier solved in each).
const ROUNDS: usize = 8;
/// Doublings of a multiplier's upper end, at most.
const DOUBLINGS: usize = 40;
/// Brent's iterations on one multiplier, at most.
const ROOT_ITERATIONS: usize = 40;

/// The unbounded design of weighted points, started from a design (see [`on_bounds`]).
pub type Solve<'s, T> = dyn Fn(&[ConstrainedPoint<'_>], &T) -> Result<T, OptimizeError> + 's;

/// `free` (the design without bounds) if it keeps every bound of `points`, or the design
/// optimised on the bounds that bind: `power(p, k, d)` is design `d`'s shaft power [W] at
/// point `k`; `solve(weighted, from)` the unbounded design of the points with their factors
/// moved by the multipliers, started from `from`, whose loss is of the original factors. Where the start of the design breaks a bound itself (`start_keeps` false), no
/// design is known to keep it and `free` is returned as it is (the caller's flight reports
/// the engine).
pub fn on_bounds<T: Clone>(
    points: &[ConstrainedPoint<'_>],
    free: T,
    power: &dyn Fn(&ConstrainedPoint<'_>, usize, &T) -> f64,
    solve: &Solve<'_, T>,
    start_keeps: bool,
) -> Result<T, OptimizeError> {
    let bounds: Vec<(usize, f64)> = points
        .iter()
        .enumerate()
        .filter_map(|(k, p)| p.power_bound().map(|max| (k, max)))
        .collect();
    let excess = |d: &T, k: usize, max: f64| power(&points[k], k, d) / max - 1.0;
    let keeps = |d: &T| {
        bounds
            .iter()
            .all(|&(k, max)| excess(d, k, max) <= BOUND_TOL)
    };
    if bounds.is_empty() || !start_keeps || keeps(&free) {
        return Ok(free);
    }
    // A multiplier's scale: the largest factor (a second of the mission where every factor
    // is zero, for points that only bound the power).
    let scale = points.iter().map(|p| p.factor).fold(0.0, f64::max).max(1.0);
    let mut nu = vec![0.0; points.len()];
    let weighted = |nu: &[f64]| -> Vec<ConstrainedPoint<'_>> {
        points
            .iter()
            .zip(nu)
            .map(|(p, n)| ConstrainedPoint {
                factor: p.factor + n,
                ..*p
            })
            .collect()
    };
    let mut design = free;
    for _ in 0..ROUNDS {
        let mut moved = false;
        for &(k, max) in &bounds {
            let before = nu[k];
            // A bound that holds without its multiplier needs none.
            if before == 0.0 && excess(&design, k, max) <= 0.0 {
                continue;
            }
            // The design at this multiplier, every other held.
            let at = |n: f64, from: &T| -> Result<T, OptimizeError> {
                let mut trial = nu.clone();
                trial[k] = n;
                solve(&weighted(&trial), from)
            };
            let with_none = at(0.0, &design)?;
            if excess(&with_none, k, max) <= 0.0 {
                nu[k] = 0.0;
                moved |= before != 0.0;
                design = with_none;
                continue;
            }
            // Bracket the root in t = nu / hi, on [0, 1].
            let mut hi = (2.0 * before).max(scale);
            let mut top = at(hi, &with_none)?;
            let mut doublings = 0;
            let mut last = excess(&top, k, max);
            while last > 0.0 {
                doublings += 1;
                hi *= 2.0;
                top = at(hi, &top)?;
                let now = excess(&top, k, max);
                // A doubled multiplier that takes less than a hundredth off the excess is
                // near the least power the points' other terms leave it: no multiplier keeps
                // the bound (the start's flight at these points does, so the design is in a
                // basin of its own).
                if doublings > DOUBLINGS || (now > 0.0 && now > 0.99 * last) {
                    return Err(OptimizeError::EngineBound(
                        "no multiplier of the engine's power bound keeps it".into(),
                    ));
                }
                last = now;
            }
            // Every design evaluated, kept: the answer is the feasible one nearest the root.
            let evaluated = std::cell::RefCell::new(vec![(1.0, excess(&top, k, max), top)]);
            let f = |t: f64| -> f64 {
                let from = evaluated
                    .borrow()
                    .iter()
                    .min_by(|a, b| (a.0 - t).abs().total_cmp(&(b.0 - t).abs()))
                    .map(|e| e.2.clone());
                let Some(from) = from else { return f64::NAN };
                match at(t * hi, &from) {
                    Ok(d) => {
                        let e = excess(&d, k, max);
                        evaluated.borrow_mut().push((t, e, d));
                        // Aim just inside the bound.
                        e + 0.5 * MEET_TOL
                    }
                    Err(_) => f64::NAN,
                }
            };
            // Brent's method (the `roots` crate) until the excess is within a quarter of
            // the tolerance of the aim (so on the feasible side, within the tolerance of
            // the bound), or the bracket is that narrow in `t`.
            let mut convergency = roots::SimpleConvergency {
                eps: 0.25 * MEET_TOL,
                max_iter: ROOT_ITERATIONS,
            };
            let _ = roots::find_root_brent(0.0, 1.0, &f, &mut convergency);
            let (t, _, found) = evaluated
                .into_inner()
                .into_iter()
                .filter(|e| e.1 <= 0.0)
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .expect("the bracket's upper end keeps the bound");
            nu[k] = t * hi;
            moved |= (nu[k] - before).abs() > 1e-6 * nu[k].max(scale);
            design = found;
        }
        // One bound that binds is met by its own root; several, until none moves.
        if !moved || nu.iter().filter(|&&n| n > 0.0).count() <= 1 && keeps(&design) {
            break;
        }
    }
    if !keeps(&design) {
        return Err(OptimizeError::EngineBound(
            "the multipliers did not settle".into(),
        ));
    }
    Ok(design)
}
