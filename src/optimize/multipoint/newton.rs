//! Newton's method on the stationarity condition of the multi-point problem
//! (`docs/model.md` §8).
//!
//! With the collective shifts `delta_k(beta)` that meet every point's constraint, the lost
//! energy `L(beta)` is stationary where its Lagrangian
//! `sum_k [F_k(beta + delta_k) + mu_k (C_k(beta + delta_k) - target_k)]` is, station by
//! station and point by point: `dL/dbeta_i = w_i sum_k (f_k s_k l_ik + mu_k c'_ik) = 0`, the
//! weighted sum over points of each point's pointwise Euler-Lagrange residual, with the
//! multipliers `mu_k = -f_k s_k sum_j w_j l_jk / sum_j w_j c'_jk` (the stationarity in
//! `delta_k`). Its Hessian is a diagonal plus a term of rank two per point: with
//! `h_ik = f_k s_k dl_ik/dbeta + mu_k dc'_ik/dbeta` (each station's own curvature in point
//! `k`), `e_k = (w_i h_ik)`, `a_k = (-w_i c'_ik / sum_j w_j c'_jk)` (the linearised
//! `d delta_k/d beta_i`) and `G_k = sum_i w_i h_ik`,
//!
//! `H = diag(sum_k w_i h_ik) + sum_k (e_k a_k^T + a_k e_k^T + G_k a_k a_k^T)`,
//!
//! the Lagrangian's Hessian in `(beta, delta)` projected on the constraints' tangent. `L`
//! does not change under a common shift of every angle (the collectives absorb it), so `H`
//! has the null direction `1`; the step solves `(H + gamma 1 1^T) dbeta = -grad L` (the
//! gradient is orthogonal to `1`, so the added term only fixes the step's common shift at
//! zero). The stations' curvatures are central differences of the analytic slopes (step
//! 1e-5 rad: relative error about 1e-10, so the iteration converges as fast as Newton's
//! does until round-off). A step is taken whole when it lowers `L`, else halved (at most
//! [`HALVINGS`] times); the iteration stops after a step below [`STEP_TOL`] or when `L`
//! stops falling. `None` when `H` is not positive definite at the start (the problem is not
//! locally convex there: L-BFGS takes over) or a point cannot be met.

use super::{ConstrainedPoint, point_slopes};
use crate::aero::strip::Blade;
use nalgebra::{DMatrix, DVector};

/// Most Newton iterations.
const ITERATIONS: u64 = 30;
/// Most halvings of a step that does not lower `L`.
const HALVINGS: usize = 12;
/// The largest angle change [rad] below which the iteration has converged: the next step
/// would be of the order of its square (times the Hessian's relative curvature, of order
/// one) plus 1e-10 of it (the differenced curvatures), so the angles returned are within
/// about 1e-12 rad of the stationary point and the loss within round-off of its value
/// there (its error is quadratic in the angles'). Stopping here saves the iteration that
/// would only confirm it.
const STEP_TOL: f64 = 1e-6;
/// The loss's relative round-off (of its pitch solves' sums).
const ROUND_OFF: f64 = 1e-14;
/// Central-difference step of the stations' curvatures [rad].
const CURVATURE_STEP: f64 = 1e-5;

/// Each station's `(l, c', dl/dbeta, dc'/dbeta)` in point `p` at `blade` shifted by
/// `shift`, written into `out`.
pub(super) fn station_curvatures(
    p: &ConstrainedPoint<'_>,
    blade: &Blade,
    shift: f64,
    out: &mut [(f64, f64, f64, f64)],
) {
    let h = CURVATURE_STEP;
    for ((s, b), o) in p.model.stations.iter().zip(&blade.beta).zip(out.iter_mut()) {
        let angle = b + shift;
        let (_, l, c) = point_slopes(p, s, angle);
        let (_, lu, cu) = point_slopes(p, s, angle + h);
        let (_, ld, cd) = point_slopes(p, s, angle - h);
        *o = (l, c, (lu - ld) / (2.0 * h), (cu - cd) / (2.0 * h));
    }
}

/// Adds point `p`'s term of the Hessian `H` of the module's text, scaled by `f` (its
/// factor over the normaliser), at `blade` shifted by `shift`, to `hessian` (n x n);
/// `terms` is per-station scratch.
pub(super) fn add_point_hessian(
    p: &ConstrainedPoint<'_>,
    blade: &Blade,
    shift: f64,
    f: f64,
    terms: &mut [(f64, f64, f64, f64)],
    hessian: &mut DMatrix<f64>,
) {
    let n = blade.beta.len();
    let m = p.model;
    let (mut a, mut e) = (DVector::<f64>::zeros(n), DVector::<f64>::zeros(n));
    station_curvatures(p, blade, shift, terms);
    let w = |i: usize| m.stations[i].quadrature_weight;
    let sum_c: f64 = (0..n).map(|i| w(i) * terms[i].1).sum();
    let sum_l: f64 = (0..n).map(|i| w(i) * terms[i].0).sum();
    let mu = -f * sum_l / sum_c;
    let mut g = 0.0;
    for (i, &(_, c, dl, dc)) in terms.iter().enumerate() {
        let h = f * dl + mu * dc;
        e[i] = w(i) * h;
        a[i] = -w(i) * c / sum_c;
        g += e[i];
        hessian[(i, i)] += e[i];
    }
    // H += e a^T + a e^T + g a a^T, in place (column-major: j outer).
    for j in 0..n {
        let (aj, ej) = (a[j], e[j]);
        let column = hessian.column_mut(j);
        for (i, h) in column.into_iter().enumerate() {
            *h += e[i] * aj + a[i] * (ej + g * aj);
        }
    }
}

/// A point's factor in the normalised loss: `f_k s_k / normaliser` (`s_k` the power
/// scale `rho n^3 D^5`).
pub(super) fn point_scale(p: &ConstrainedPoint<'_>, normaliser: f64) -> f64 {
    let m = p.model;
    p.factor * m.condition.power_scale(m.propeller.diameter) / normaliser
}

/// The Hessian `H` of the module's text at `blade` (collectives `shifts`), normalised by
/// `normaliser`.
pub(super) fn hessian(
    points: &[ConstrainedPoint<'_>],
    blade: &Blade,
    shifts: &[f64],
    normaliser: f64,
) -> DMatrix<f64> {
    let n = blade.beta.len();
    let mut hessian = DMatrix::<f64>::zeros(n, n);
    let mut terms = vec![(0.0, 0.0, 0.0, 0.0); n];
    for (p, &shift) in points.iter().zip(shifts) {
        let f = point_scale(p, normaliser);
        if f != 0.0 {
            add_point_hessian(p, blade, shift, f, &mut terms, &mut hessian);
        }
    }
    hessian
}

/// `H + gamma 1 1^T` with `gamma` the mean of `|diag H|`: the common shift's null direction
/// of `H` fixed at a step of zero (see the module's text).
pub(super) fn gauged(mut h: DMatrix<f64>) -> DMatrix<f64> {
    h.add_scalar_mut(gauge(&h));
    h
}

/// The `gamma` of [`gauged`]: the mean of `|diag H|`.
pub(super) fn gauge(h: &DMatrix<f64>) -> f64 {
    h.diagonal().iter().map(|d| d.abs()).sum::<f64>() / h.nrows() as f64
}

/// `L / normaliser` and its gradient at `beta`, the shifts warm-started and updated.
fn loss_and_gradient(
    points: &[ConstrainedPoint<'_>],
    blade: &Blade,
    shifts: &mut [f64],
    normaliser: f64,
) -> Option<(f64, Vec<f64>)> {
    let (loss, mut gradient) = super::loss_and_gradient(points, blade, shifts)?;
    gradient.iter_mut().for_each(|g| *g /= normaliser);
    Some((loss / normaliser, gradient))
}

/// Newton's method from `start` (collectives `shifts`, updated): the angles found and the
/// iterations, or `None` (see the module's text).
pub(super) fn minimise(
    points: &[ConstrainedPoint<'_>],
    start: &Blade,
    shifts: &mut [f64],
    normaliser: f64,
) -> Option<(Vec<f64>, u64)> {
    let mut blade = start.clone();
    let (mut loss, mut gradient) = loss_and_gradient(points, &blade, shifts, normaliser)?;
    let mut trial = blade.clone();
    for iteration in 1..=ITERATIONS {
        let Some(cholesky) = gauged(hessian(points, &blade, shifts, normaliser)).cholesky() else {
            // Not locally convex: at the start, L-BFGS takes over; later, what was found.
            return (iteration > 1).then(|| (blade.beta.clone(), iteration - 1));
        };
        let step = cholesky.solve(&-DVector::from_column_slice(&gradient));
        // The decrease the step promises, `-g.d/2` of the normalised loss (about 1): below
        // round-off of the loss, there is nothing left to take (halving would only meet
        // the noise of the pitch solves).
        let promised = -0.5 * step.iter().zip(&gradient).map(|(d, g)| d * g).sum::<f64>();
        if promised <= ROUND_OFF * loss.abs() {
            return Some((blade.beta, iteration - 1));
        }
        let mut t = 1.0;
        let mut accepted = None;
        for _ in 0..=HALVINGS {
            for ((b, s), d) in trial.beta.iter_mut().zip(&blade.beta).zip(step.iter()) {
                *b = s + t * d;
            }
            let mut tried = shifts.to_vec();
            if let Some((l, g)) = loss_and_gradient(points, &trial, &mut tried, normaliser)
                && l <= loss
            {
                accepted = Some((l, g, tried));
                break;
            }
            t *= 0.5;
        }
        let Some((l, g, tried)) = accepted else {
            // No step lowers L: converged to round-off.
            return Some((blade.beta, iteration));
        };
        let largest = step.iter().fold(0.0f64, |m, d| m.max((t * d).abs()));
        std::mem::swap(&mut blade, &mut trial);
        (loss, gradient) = (l, g);
        shifts.copy_from_slice(&tried);
        if largest < STEP_TOL {
            return Some((blade.beta, iteration));
        }
    }
    Some((blade.beta, ITERATIONS))
}
