//! The limited twist's Newton step (`super::step`).

use super::super::newton::PointHessian;
use super::super::problem::{DAMPING, Layout};
use crate::numerics::low_rank::LowRank;
use nalgebra::DMatrix;

/// A limited twist (`Phi = I`): `L` depends on point `k`'s variables only through its
/// blade `b_k = beta_base + u_k`, so the step is found in the blades' changes
/// `z_k = dbeta + du_k`, each point's quadratic `g_k^T z_k + z_k^T H_k z_k / 2` on its own,
/// except where a setting is held at its bound (`du_k,i = 0`): there `z_k,i` is the base's
/// change `t_i`, shared by the points held at station `i`. In the unknowns `y = (t, z_1F,
/// .., z_KF)` (the tied stations' `t`, then each point's free stations) each `z_k = P_k y`
/// selects distinct entries of `y`, so the matrix `sum_k P_k^T H_k P_k` is the diagonal
/// `sum_k P_k^T diag(e_k) P_k` plus `sum_k (P_k^T W_k) N_k (P_k^T W_k)^T` (`H_k = diag(e_k) +
/// W_k N_k W_k^T`, `newton::PointHessian`): a diagonal plus rank `2K`, solved at once by the
/// Woodbury identity ([`blade_changes`]; a dense elimination of the settings needed a
/// factor, `n` solves and an `n x n x n` product per point).
///
/// `H_k` is singular along `1` (a common shift of a point's blade is taken up by its
/// collective), so the matrix is singular along the indicator `1_c` of each group `c` of
/// points linked by shared tied stations (with those stations): each is gauged by
/// `gamma_c v_c v_c^T`, `v_c` the indicator of the group's tied stations (of all its
/// point's stations for a point tied nowhere). The gradient is orthogonal to every `1_c`,
/// so this only fixes the sum of those entries of the step at zero, as for the fixed
/// twist (`newton::gauged`); the choice moves each point's settings by a constant that its
/// collective takes up, so the blades do not depend on it. At a station
/// tied nowhere, the base's share of the blades' change is their mean over the points and
/// the base (`sum_k z_k,i / (K + 1)`, the least change of the variables), the settings
/// taking the rest. As in `super::step`'s modal step, a matrix that is not positive definite is damped
/// a hundredfold more.
pub(super) fn step(
    layout: &Layout,
    hessians: &[PointHessian],
    x: &[f64],
    gradient: &[f64],
) -> Option<Vec<f64>> {
    let (n, count) = (layout.n, hessians.len());
    // `held[k n + i]`: station `i`'s setting held at point `k`.
    let held: Vec<bool> = (0..count * n)
        .map(|v| layout.held(x, gradient, n + v))
        .collect();
    // Each point's `sum_i |H_k(i, i)|`.
    let curvature: Vec<f64> = hessians
        .iter()
        .map(|h| (0..n).map(|i| h.at(i, i).abs()).sum())
        .collect();
    let mean = curvature.iter().sum::<f64>() / (n * count) as f64;
    let unknowns = Unknowns::new(n, count, &held);
    let mut damping = DAMPING * mean;
    while damping <= 1e2 * mean {
        if let Some(y) = blade_changes(hessians, &unknowns, &curvature, &gradient[n..], damping) {
            return Some(spread(n, count, &held, &unknowns, &y));
        }
        damping *= 100.0;
    }
    None
}

/// The unknowns `y` of [`step`]: where each point's station angles sit in `y`, and the
/// group of points (linked by shared tied stations) of each point.
struct Unknowns {
    /// `index[k n + i]`: the entry of `y` that is `z_k,i`.
    index: Vec<usize>,
    /// The number of entries of `y`.
    size: usize,
    /// The number of tied stations (the first entries of `y`).
    tied: usize,
    /// Each point's group (named by one of its points).
    group: Vec<usize>,
}

impl Unknowns {
    /// `held[k n + i]`: whether station `i` is tied at point `k`.
    fn new(n: usize, count: usize, held: &[bool]) -> Self {
        let is_tied = |i: usize| (0..count).any(|k| held[k * n + i]);
        let mut tied_index = vec![usize::MAX; n];
        let mut tied = 0;
        for (i, t) in tied_index.iter_mut().enumerate() {
            if is_tied(i) {
                *t = tied;
                tied += 1;
            }
        }
        // Points linked through a tied station share a group (a union-find over the
        // points, each group named by its root).
        let mut parent: Vec<usize> = (0..count).collect();
        let root = |parent: &mut Vec<usize>, mut k: usize| {
            while parent[k] != k {
                parent[k] = parent[parent[k]];
                k = parent[k];
            }
            k
        };
        for i in (0..n).filter(|&i| tied_index[i] != usize::MAX) {
            let mut linked = (0..count).filter(|&k| held[k * n + i]);
            let first = linked.next().map(|k| root(&mut parent, k));
            for k in linked {
                let r = root(&mut parent, k);
                if let Some(f) = first {
                    parent[r] = root(&mut parent, f);
                }
            }
        }
        let group = (0..count).map(|k| root(&mut parent, k)).collect();
        let mut next = tied;
        let index = held
            .iter()
            .enumerate()
            .map(|(v, &h)| {
                if h {
                    tied_index[v % n]
                } else {
                    next += 1;
                    next - 1
                }
            })
            .collect();
        Self {
            index,
            size: next,
            tied,
            group,
        }
    }
}

/// `y` of [`step`] at `damping` (added to every diagonal), or `None` when the matrix is not
/// positive definite. `gradient` holds each point's `g_k` in turn; `curvature[k]` is
/// `sum_i |H_k(i, i)|`.
fn blade_changes(
    hessians: &[PointHessian],
    unknowns: &Unknowns,
    curvature: &[f64],
    gradient: &[f64],
    damping: f64,
) -> Option<DMatrix<f64>> {
    let (count, size) = (hessians.len(), unknowns.size);
    let n = unknowns.index.len() / count;
    let terms: Vec<usize> = (0..count).filter(|&k| !hessians[k].is_zero()).collect();
    // Each group's gauge: the mean of `|diag H_k|` over its points' stations.
    let mut gauge = vec![(0.0, 0usize); count];
    for (k, &c) in unknowns.group.iter().enumerate() {
        gauge[c].0 += curvature[k];
        gauge[c].1 += n;
    }
    let gauged: Vec<(usize, f64)> = gauge
        .iter()
        .enumerate()
        .filter(|(_, (sum, _))| *sum > 0.0)
        .map(|(c, (sum, stations))| (c, sum / *stations as f64))
        .collect();
    let r = 2 * terms.len() + gauged.len();
    let mut diagonal = vec![damping; size];
    let mut u = DMatrix::<f64>::zeros(size, r);
    let mut c_inverse = DMatrix::<f64>::zeros(r, r);
    let mut rhs = DMatrix::<f64>::zeros(size, 1);
    for (&v, g) in unknowns.index.iter().zip(gradient) {
        rhs[v] -= g;
    }
    for (c, &k) in terms.iter().enumerate() {
        let h = &hessians[k];
        let index = &unknowns.index[k * n..(k + 1) * n];
        for ((&v, &e), &a) in index.iter().zip(&h.e).zip(&h.a) {
            diagonal[v] += e;
            u[(v, 2 * c)] = e;
            u[(v, 2 * c + 1)] = a;
        }
        // `N^-1 = [[-g, 1], [1, 0]]` (`newton::low_rank`).
        c_inverse[(2 * c, 2 * c)] = -h.g;
        c_inverse[(2 * c, 2 * c + 1)] = 1.0;
        c_inverse[(2 * c + 1, 2 * c)] = 1.0;
    }
    for (j, &(c, gamma)) in gauged.iter().enumerate() {
        let column = 2 * terms.len() + j;
        // The group's tied stations, or (a point tied nowhere) all its stations.
        let members = (0..count).filter(|&k| unknowns.group[k] == c);
        let mut any_tied = false;
        for k in members.clone() {
            for &v in &unknowns.index[k * n..(k + 1) * n] {
                if v < unknowns.tied {
                    u[(v, column)] = 1.0;
                    any_tied = true;
                }
            }
        }
        if !any_tied {
            for k in members {
                for &v in &unknowns.index[k * n..(k + 1) * n] {
                    u[(v, column)] = 1.0;
                }
            }
        }
        c_inverse[(column, column)] = 1.0 / gamma;
    }
    LowRank {
        diagonal,
        u,
        c_inverse,
    }
    .solve_positive(&rhs)
}

/// The step in `(beta_base, u_1, .., u_K)` from `y` (see [`step`]).
fn spread(
    n: usize,
    count: usize,
    held: &[bool],
    unknowns: &Unknowns,
    y: &DMatrix<f64>,
) -> Vec<f64> {
    let z = |k: usize, i: usize| y[unknowns.index[k * n + i]];
    let mut full = vec![0.0; n * (1 + count)];
    for i in 0..n {
        let base = match (0..count).find(|&k| held[k * n + i]) {
            Some(k) => z(k, i),
            None => (0..count).map(|k| z(k, i)).sum::<f64>() / (count + 1) as f64,
        };
        full[i] = base;
        for k in 0..count {
            full[n + k * n + i] = if held[k * n + i] { 0.0 } else { z(k, i) - base };
        }
    }
    full
}
