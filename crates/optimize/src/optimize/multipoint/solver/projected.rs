//! The projected Newton iteration (`super::super::mechanism`'s text; without settings,
//! Newton's method on the stationarity condition), with three savings that
//! leave its answer unchanged to well below its tolerance (`docs/model.md` §8e):
//!
//! - **Predicted collectives.** A trial's pitch solves start from the collectives
//!   predicted to first order, `delta_k + a_k^T (b_k(trial) - b_k(x))`, with `a_k` the
//!   linearised `d delta_k / d beta` of point `k`'s Hessian term (`newton`'s text), instead
//!   of the last ones found: the same root, in fewer Newton steps.
//! - **A lagged Hessian.** After a step below [`HESSIAN_LAG`] the Hessian of the step
//!   before is used again: the step it gives differs from Newton's by about
//!   `|dH/H| |d| <= HESSIAN_LAG |d|` (the curvatures change by the relative size of the
//!   last step), so the variables end within about 1e-9 of [`STEP_TOL`]'s point and the
//!   loss, quadratic in their error, within round-off of its value.
//! - **No confirming evaluation.** A whole step below [`STEP_TOL`] is not evaluated here:
//!   the design's flight that follows (`super::fly`) evaluates it, and falls back to the
//!   last state evaluated should it be worse.

use super::step::{Curvature, hessian, step};
use super::{Outcome, Termination};
use crate::optimize::multipoint::problem::{Layout, Problem, State};

/// Most projected Newton iterations, by default.
pub(crate) const ITERATIONS: u64 = 60;
/// Most halvings of a step that does not lower `L`.
const HALVINGS: usize = 30;
/// The largest change of a variable [rad] below which the iteration has converged: as
/// for the best fixed twist (`newton::STEP_TOL`), once the active bounds have settled the
/// next step would be of the order of this one's square, so the variables are within
/// about 1e-12 rad of the stationary point and the loss within round-off of its value.
pub(super) const STEP_TOL: f64 = 1e-6;
/// The largest change of a variable [rad] in the last step below which the next step
/// uses the last Hessian again (see the module's text).
const HESSIAN_LAG: f64 = 1e-3;
/// The loss's relative round-off (as `newton`'s).
pub(crate) const ROUND_OFF: f64 = 1e-14;

/// The projected Newton iteration from `state`, at most `budget` steps. A last step below
/// [`STEP_TOL`] is left unevaluated (`Outcome::last`, see the module's text).
pub(crate) fn minimise(problem: &Problem<'_, '_>, mut state: State, budget: u64) -> Outcome {
    let (points, layout, normaliser) = (problem.points, problem.layout, problem.normaliser);
    let mut trial = state.x.clone();
    let mut curvature: Option<Curvature> = None;
    let mut last_step = f64::INFINITY;
    let end = |state, last, iterations, termination| Outcome {
        state,
        last,
        iterations,
        termination,
    };
    for iteration in 1..=budget {
        let (x, gradient) = (&state.x, &state.at.gradient);
        let fresh = |state: &State| {
            hessian(
                points,
                layout,
                &state.x,
                &state.shifts,
                &state.at,
                normaliser,
            )
        };
        let lagged = last_step < HESSIAN_LAG && curvature.is_some();
        if !lagged {
            curvature = Some(fresh(&state));
        }
        let mut d = curvature
            .as_ref()
            .and_then(|h| step(layout, h, x, gradient));
        if d.is_none() && lagged {
            // The last Hessian does not serve here: this point's own.
            curvature = Some(fresh(&state));
            d = curvature
                .as_ref()
                .and_then(|h| step(layout, h, x, gradient));
        }
        let (Some(d), Some(h)) = (d, curvature.as_ref()) else {
            return end(state, None, iteration - 1, Termination::NotConvex);
        };
        let promised = -0.5 * d.iter().zip(gradient).map(|(d, g)| d * g).sum::<f64>();
        if promised <= ROUND_OFF * state.at.loss.abs() {
            return end(state, None, iteration - 1, Termination::Converged);
        }
        let mut t = 1.0;
        let mut accepted = None;
        for halving in 0..=HALVINGS {
            for ((v, s), d) in trial.iter_mut().zip(x).zip(&d) {
                *v = s + t * d;
            }
            layout.project(&mut trial);
            let mut tried = predicted_shifts(layout, h, x, &trial, &state.shifts);
            if halving == 0 && largest_change(&trial, x) < STEP_TOL {
                return end(
                    state,
                    Some((trial, tried)),
                    iteration,
                    Termination::StepTolerance,
                );
            }
            if let Some(e) = problem.evaluate(&trial, &mut tried, true, true)
                && e.loss <= state.at.loss
            {
                accepted = Some((e, tried));
                break;
            }
            t *= 0.5;
        }
        let Some((at, shifts)) = accepted else {
            return end(state, None, iteration, Termination::NoDescent);
        };
        last_step = largest_change(&trial, x);
        std::mem::swap(&mut state.x, &mut trial);
        state.shifts = shifts;
        state.at = at;
        if last_step < STEP_TOL {
            return end(state, None, iteration, Termination::StepTolerance);
        }
    }
    end(state, None, budget, Termination::IterationsExhausted)
}

/// The largest change of a variable from `x` to `y`.
fn largest_change(y: &[f64], x: &[f64]) -> f64 {
    y.iter()
        .zip(x)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
}

/// The collectives at `trial` predicted from `shifts` at `x` (see the module's text).
fn predicted_shifts(
    layout: &Layout,
    h: &Curvature,
    x: &[f64],
    trial: &[f64],
    shifts: &[f64],
) -> Vec<f64> {
    let (n, m) = (layout.n, layout.m);
    let mut change = vec![0.0; n];
    h.points()
        .iter()
        .zip(shifts)
        .enumerate()
        .map(|(k, (h, &shift))| {
            let du: Vec<f64> = (0..m)
                .map(|j| trial[n + k * m + j] - x[n + k * m + j])
                .collect();
            for (i, c) in change.iter_mut().enumerate() {
                *c = trial[i] - x[i]
                    + if layout.stations {
                        du[i]
                    } else {
                        (0..m).map(|j| layout.basis[(i, j)] * du[j]).sum()
                    };
            }
            shift + h.a.iter().zip(&change).map(|(a, c)| a * c).sum::<f64>()
        })
        .collect()
}
