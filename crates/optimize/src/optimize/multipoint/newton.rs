//! The Hessian of the multi-point problem's stationarity condition (`docs/model.md` §8),
//! which Newton's method (`super::solver::ProjectedNewton`) solves.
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
//! zero), a diagonal plus `2K + 1` rank-one terms, by the Woodbury identity
//! (`crate::numerics::low_rank`, [`low_rank`]). The stations' curvatures are differences of
//! the analytic slopes: central (step 1e-5 rad, relative error about 1e-10) or, where the
//! slopes at the centre are known, forward (step 1e-6 rad, relative error about 1e-6). With
//! settings, the matrix gains their blocks (`super::mechanism::step`).

use super::{ConstrainedPoint, point_slopes};
use crate::aero::strip::Blade;
use crate::numerics::low_rank::LowRank;
use nalgebra::DMatrix;

/// Central-difference step of the stations' curvatures [rad].
const CURVATURE_STEP: f64 = 1e-5;
/// Forward-difference step of the stations' curvatures [rad], where the slopes at the
/// centre are known: relative error about `h |l'''| / (2 |l''|)`, some 1e-6, plus the
/// slopes' round-off over `h`, some 1e-9.
const FORWARD_STEP: f64 = 1e-6;

/// Each station's `(l, c', dl/dbeta, dc'/dbeta)` in point `p` at `blade` shifted by
/// `shift`, written into `out`. Without `centre`, by central differences (relative error
/// about 1e-10, what this module's Newton iteration needs to converge quadratically to
/// round-off); with `centre`, the `(l, c')` there that the point's evaluation found
/// already (`super::point_loss`), by one forward difference (relative error about 1e-6:
/// the mechanisms' iteration, which reuses a Hessian one step old, lives with larger).
pub(super) fn station_curvatures(
    p: &ConstrainedPoint<'_>,
    blade: &Blade,
    shift: f64,
    centre: Option<&[(f64, f64)]>,
    out: &mut [(f64, f64, f64, f64)],
) {
    let h = CURVATURE_STEP;
    for (i, ((s, b), o)) in p
        .model
        .stations
        .iter()
        .zip(&blade.beta)
        .zip(out.iter_mut())
        .enumerate()
    {
        let angle = b + shift;
        *o = match centre {
            Some(centre) => {
                let (l, c) = centre[i];
                let h = FORWARD_STEP;
                let (_, lu, cu) = point_slopes(p, s, angle + h);
                (l, c, (lu - l) / h, (cu - c) / h)
            }
            None => {
                let (_, l, c) = point_slopes(p, s, angle);
                let (_, lu, cu) = point_slopes(p, s, angle + h);
                let (_, ld, cd) = point_slopes(p, s, angle - h);
                (l, c, (lu - ld) / (2.0 * h), (cu - cd) / (2.0 * h))
            }
        };
    }
}

/// One point's term of the Hessian `H` of the module's text, kept by its factors:
/// `H_k = diag(e) + e a^T + a e^T + g a a^T`, a diagonal plus rank two (`W N W^T` with
/// `W = [e a]` and `N = [[0, 1], [1, g]]`), so that it is stored and applied in `O(n)`.
pub(super) struct PointHessian {
    pub(super) e: Vec<f64>,
    pub(super) a: Vec<f64>,
    pub(super) g: f64,
}

impl PointHessian {
    /// Point `p`'s term scaled by `f` (its factor over the normaliser), at `blade` shifted
    /// by `shift` (its stations' `(l, c')` there in `centre`, when known:
    /// [`station_curvatures`]); `terms` is per-station scratch. All zero when `f` is.
    pub(super) fn new(
        p: &ConstrainedPoint<'_>,
        blade: &Blade,
        shift: f64,
        f: f64,
        centre: Option<&[(f64, f64)]>,
        terms: &mut [(f64, f64, f64, f64)],
    ) -> Self {
        let n = blade.beta.len();
        let mut h = Self {
            e: vec![0.0; n],
            a: vec![0.0; n],
            g: 0.0,
        };
        if f == 0.0 {
            return h;
        }
        let m = p.model;
        station_curvatures(p, blade, shift, centre, terms);
        let w = |i: usize| m.stations[i].quadrature_weight;
        let sum_c: f64 = (0..n).map(|i| w(i) * terms[i].1).sum();
        let sum_l: f64 = (0..n).map(|i| w(i) * terms[i].0).sum();
        let mu = -f * sum_l / sum_c;
        for (i, &(_, c, dl, dc)) in terms.iter().enumerate() {
            h.e[i] = w(i) * (f * dl + mu * dc);
            h.a[i] = -w(i) * c / sum_c;
            h.g += h.e[i];
        }
        h
    }

    /// Entry `(i, j)`.
    pub(super) fn at(&self, i: usize, j: usize) -> f64 {
        let (e, a) = (&self.e, &self.a);
        let own = if i == j { e[i] } else { 0.0 };
        own + e[i] * a[j] + a[i] * (e[j] + self.g * a[j])
    }

    /// `H v` added to `out`.
    pub(super) fn apply_add(&self, v: &[f64], out: &mut [f64]) {
        let dot = |x: &[f64]| x.iter().zip(v).map(|(x, v)| x * v).sum::<f64>();
        let (ev, av) = (dot(&self.e), dot(&self.a));
        for (((o, e), a), v) in out.iter_mut().zip(&self.e).zip(&self.a).zip(v) {
            *o += e * v + e * av + a * (ev + self.g * av);
        }
    }

    /// Whether the term is zero (a point that does not count).
    pub(super) fn is_zero(&self) -> bool {
        self.g == 0.0 && self.e.iter().chain(&self.a).all(|v| *v == 0.0)
    }
}

/// `sum_k H_k (+ gamma 1 1^T) + damping I`, with `extra` terms `V E V^T` given as `(V,
/// E^-1)`, as a diagonal plus low rank (`crate::numerics::low_rank`): `P = sum_k e_k +
/// damping`, `U = [e_1 a_1 .. e_K a_K (1) V]` and `C^-1 = diag(N_1^-1, .., N_K^-1,
/// (1/gamma), E^-1)`, `N^-1 = [[-g, 1], [1, 0]]`. Zero terms are left out, and so is a
/// gauge of zero.
pub(super) fn low_rank(
    hessians: &[PointHessian],
    gamma: Option<f64>,
    damping: f64,
    extra: Option<(&DMatrix<f64>, &DMatrix<f64>)>,
) -> LowRank {
    let n = hessians.first().map_or(0, |h| h.e.len());
    let terms: Vec<&PointHessian> = hessians.iter().filter(|h| !h.is_zero()).collect();
    // No curvature at all (every point's factor zero): nothing to gauge.
    let gamma = gamma.filter(|g| *g > 0.0);
    let (extra_columns, extra_rank) = extra.map_or((0, 0), |(v, e)| (v.ncols(), e.nrows()));
    debug_assert_eq!(extra_columns, extra_rank);
    let gauged = usize::from(gamma.is_some());
    let r = 2 * terms.len() + gauged + extra_columns;
    let mut diagonal = vec![damping; n];
    let mut u = DMatrix::<f64>::zeros(n, r);
    let mut c_inverse = DMatrix::<f64>::zeros(r, r);
    for (k, h) in terms.iter().enumerate() {
        for (d, e) in diagonal.iter_mut().zip(&h.e) {
            *d += e;
        }
        u.column_mut(2 * k).copy_from_slice(&h.e);
        u.column_mut(2 * k + 1).copy_from_slice(&h.a);
        c_inverse[(2 * k, 2 * k)] = -h.g;
        c_inverse[(2 * k, 2 * k + 1)] = 1.0;
        c_inverse[(2 * k + 1, 2 * k)] = 1.0;
    }
    let mut next = 2 * terms.len();
    if let Some(gamma) = gamma {
        u.column_mut(next).fill(1.0);
        c_inverse[(next, next)] = 1.0 / gamma;
        next += 1;
    }
    if let Some((v, e)) = extra {
        u.columns_mut(next, extra_columns).copy_from(v);
        c_inverse
            .view_mut((next, next), (extra_rank, extra_rank))
            .copy_from(e);
    }
    LowRank {
        diagonal,
        u,
        c_inverse,
    }
}

/// The `gamma` of the gauge: the mean of `|diag sum_k H_k|`.
pub(super) fn gauge(hessians: &[PointHessian]) -> f64 {
    let n = hessians.first().map_or(0, |h| h.e.len());
    (0..n)
        .map(|i| hessians.iter().map(|h| h.at(i, i)).sum::<f64>().abs())
        .sum::<f64>()
        / n.max(1) as f64
}

/// A point's factor in the normalised loss: `f_k s_k / normaliser` (`s_k` the power
/// scale `rho n^3 D^5`).
pub(super) fn point_scale(p: &ConstrainedPoint<'_>, normaliser: f64) -> f64 {
    let m = p.model;
    p.factor * m.condition.power_scale(m.propeller.diameter) / normaliser
}

/// Each point's term of the Hessian `H` of the module's text at `blade` (collectives
/// `shifts`), normalised by `normaliser`.
#[cfg(test)]
pub(super) fn hessians(
    points: &[ConstrainedPoint<'_>],
    blade: &Blade,
    shifts: &[f64],
    normaliser: f64,
) -> Vec<PointHessian> {
    let mut terms = vec![(0.0, 0.0, 0.0, 0.0); blade.beta.len()];
    points
        .iter()
        .zip(shifts)
        .map(|(p, &shift)| {
            let f = point_scale(p, normaliser);
            PointHessian::new(p, blade, shift, f, None, &mut terms)
        })
        .collect()
}

/// `H + gamma 1 1^T` with `gamma` the mean of `|diag H|`: the common shift's null direction
/// of `H` fixed at a step of zero (see the module's text).
#[cfg(test)]
pub(super) fn gauged(hessians: &[PointHessian]) -> LowRank {
    low_rank(hessians, Some(gauge(hessians)), 0.0, None)
}
