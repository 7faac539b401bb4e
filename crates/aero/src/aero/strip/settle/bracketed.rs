//! The fallback of one displaced wake whose joint iteration did not settle: its closure's
//! root bracketed and found by Brent's method, the section speeds settled at each wake.

use super::SETTLED;
use super::closure::{Settling, shed_advance, subsonic};
use crate::aero::strip::{StripError, StripModel};

/// Section-speed solves at one wake advance ratio before it is given up (the speeds alone
/// converge by substitution, the wake frozen).
const INNER_ITERATIONS: usize = 60;
/// The fraction of each section-speed update taken in the bracketed fallback.
const RELAXATION: f64 = 0.5;
/// Steps of 5% outward from the joint iteration's last iterate in search of a sign change
/// of the closure's residual.
const BRACKET_STEPS: usize = 40;

/// The fallback of one displaced wake whose joint iteration (the secant on `l` with the
/// section speeds substituted alongside) did not settle, as where stalled sections couple
/// the speeds strongly with the wake: the residual `f(l) = L(l) - l` with the speeds
/// settled at each `l` (substitution, the wake frozen) is bracketed from the last iterate
/// outward and its root found by Brent's method (the `roots` crate). Settled as the joint
/// iteration is (the residual and the speeds within 1e-10; the speeds by half steps, see
/// [`RELAXATION`]); `None` where no bracket is
/// found or its root is a jump of the residual (a station changing branch), which the
/// caller refuses.
pub(super) fn bracketed<T, E: From<StripError>>(
    model: &StripModel,
    st: &mut Settling,
    solve: &mut impl FnMut(&[&StripModel]) -> Result<T, E>,
    lifts: &impl Fn(&T, usize, &StripModel) -> Vec<f64>,
    done: &impl Fn(&T) -> bool,
) -> Result<Option<(StripModel, T)>, E> {
    let mut speeds = st.speeds.clone();
    let mut failure: Option<E> = None;
    // The evaluation nearest the root: (l, residual, model, solve's result).
    let mut best: Option<(f64, f64, StripModel, T)> = None;
    let (lo, hi) = st.range;
    let mut f = |l: f64| -> f64 {
        if failure.is_some() || !(l >= lo && l <= hi) {
            return f64::NAN;
        }
        for _ in 0..INNER_ITERATIONS {
            let (capped, held) = subsonic(model, &speeds);
            let frozen = match model.displaced_at(l, &capped) {
                Ok(m) => m,
                Err(e) => {
                    failure = Some(e.into());
                    return f64::NAN;
                }
            };
            let t = match solve(&[&frozen]) {
                Ok(t) => t,
                Err(e) => {
                    failure = Some(e);
                    return f64::NAN;
                }
            };
            let before = speeds.clone();
            let (shed, moved) = shed_advance(&frozen, &lifts(&t, 0, &frozen), &mut speeds);
            if !(shed.is_finite() && moved.is_finite()) {
                return f64::NAN;
            }
            // Half steps: a stalled section's speed, through its Mach and Reynolds numbers,
            // can flip its lift from one solve to the next (a two-cycle of plain
            // substitution); the fixed point is the same.
            for (r, b) in speeds.iter_mut().zip(&before) {
                *r = b + RELAXATION * (*r - b);
            }
            if moved <= SETTLED && !held && done(&t) {
                let r = shed - l;
                if best.as_ref().is_none_or(|b| r.abs() < b.1.abs()) {
                    best = Some((l, r, frozen, t));
                }
                return r;
            }
        }
        f64::NAN
    };
    let a = st.l;
    let fa = f(a);
    if !fa.is_finite() {
        return failure.map_or(Ok(None), Err);
    }
    let factor = if fa > 0.0 { 1.05 } else { 1.0 / 1.05 };
    let mut b = a;
    let mut bracket = None;
    for _ in 0..BRACKET_STEPS {
        b *= factor;
        let fb = f(b);
        if !fb.is_finite() {
            break;
        }
        if fb.signum() != fa.signum() {
            bracket = Some(b);
            break;
        }
    }
    if let Some(b) = bracket {
        let mut convergency = roots::SimpleConvergency {
            eps: 1e-13 * a,
            max_iter: 80,
        };
        let _ = roots::find_root_brent(a.min(b), a.max(b), &mut f, &mut convergency);
    }
    if let Some(e) = failure {
        return Err(e);
    }
    Ok(best
        .filter(|(l, r, _, _)| (r / l).abs() <= SETTLED)
        .map(|(l, r, frozen, t)| {
            st.l = l;
            st.residual = r / l;
            (frozen, t)
        }))
}
