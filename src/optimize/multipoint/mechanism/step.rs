//! The mechanisms' Newton step (`super::mechanism`): the Newton matrix by blocks (modes and
//! flaps) or by points (the limited twist), and the step on the free settings by Schur
//! complements solved as a diagonal plus low rank (`crate::numerics::low_rank`).

use super::super::ConstrainedPoint;
use super::super::newton::{self, PointHessian, point_scale};
use super::{DAMPING, Layout};
use nalgebra::{DMatrix, DVector};

/// The Newton matrix of `L / normaliser` in `(beta_base, u)` (the module's text).
pub(super) enum Curvature {
    /// Twist modes and flaps: the matrix by blocks.
    Modal(Blocks),
    /// A limited twist (`Phi = I`): each point's Hessian `H_k` in its own station angles.
    Stations(Vec<PointHessian>),
}

/// The Newton matrix of modes and flaps by blocks: the base angles' `sum_k H_k` (each
/// point's term kept by its factors) and, per point, the coupling `H_k Phi` and the
/// settings' block `Phi^T H_k Phi` (the settings of two points do not couple).
pub(super) struct Blocks {
    points: Vec<PointHessian>,
    coupling: Vec<DMatrix<f64>>,
    settings: Vec<DMatrix<f64>>,
}

/// The Newton matrix at `x` (collectives `shifts`); `drag_slopes` are a flap's
/// `sum_i (dL_k/dCd_i) drag_i` there (`super::Evaluation`).
pub(super) fn hessian(
    points: &[ConstrainedPoint<'_>],
    layout: &Layout,
    x: &[f64],
    shifts: &[f64],
    drag_slopes: &[f64],
    normaliser: f64,
) -> Curvature {
    let (n, m) = (layout.n, layout.m);
    let mut terms = vec![(0.0, 0.0, 0.0, 0.0); n];
    let mut own = Vec::with_capacity(points.len());
    let mut drag_curvature = Vec::with_capacity(points.len());
    for (k, (p, &shift)) in points.iter().zip(shifts).enumerate() {
        let f = point_scale(p, normaliser);
        let flapped = layout.model(p, x, k);
        let p = &flapped
            .as_ref()
            .map_or(*p, |model| ConstrainedPoint { model, ..*p });
        let blade = layout.blade(x, k);
        own.push(PointHessian::new(p, &blade, shift, f, &mut terms));
        // A flap's drag: its curvature in the deflection, to first order,
        // 2 sum_i (dL/dCd_i) drag_i (its second-order part and its coupling with the
        // angles are left to the line search).
        drag_curvature.push(if layout.drag.is_some() && f != 0.0 {
            2.0 * p.factor / normaliser * drag_slopes[k]
        } else {
            0.0
        });
    }
    if layout.stations {
        return Curvature::Stations(own);
    }
    let mut blocks = Blocks {
        points: Vec::new(),
        coupling: Vec::with_capacity(points.len()),
        settings: Vec::with_capacity(points.len()),
    };
    for (h, curvature) in own.iter().zip(drag_curvature) {
        let mut coupling = DMatrix::<f64>::zeros(n, m);
        for j in 0..m {
            h.apply_add(
                layout.basis.column(j).as_slice(),
                coupling.column_mut(j).as_mut_slice(),
            );
        }
        let mut settings = layout.basis.tr_mul(&coupling);
        settings[(0, 0)] += curvature.max(0.0);
        blocks.settings.push(settings);
        blocks.coupling.push(coupling);
    }
    blocks.points = own;
    Curvature::Modal(blocks)
}

/// Newton's step on the free variables (zero on the held ones), or `None` when no damping
/// makes the matrix positive definite.
pub(super) fn step(
    layout: &Layout,
    h: &Curvature,
    x: &[f64],
    gradient: &[f64],
) -> Option<Vec<f64>> {
    match h {
        Curvature::Modal(blocks) => modal_step(layout, blocks, x, gradient),
        Curvature::Stations(points) => station_step(layout, points, x, gradient),
    }
}

/// Modes and flaps: the settings are eliminated point by point (the
/// Schur complement of the block-arrow matrix: `S = A - sum_k B_k D_k^-1 B_k^T` in the base
/// angles, then `du_k = D_k^-1 (-g_k - B_k^T dbeta)`), so that the work grows with the
/// number of points instead of its cube; the matrix is positive definite exactly when every
/// `D_k` and `S` are.
fn modal_step(layout: &Layout, h: &Blocks, x: &[f64], gradient: &[f64]) -> Option<Vec<f64>> {
    let (n, m) = (layout.n, layout.m);
    let free: Vec<Vec<usize>> = (0..h.settings.len())
        .map(|k| {
            (0..m)
                .filter(|&j| !layout.held(x, gradient, n + k * m + j))
                .collect()
        })
        .collect();
    let size = n + free.iter().map(Vec::len).sum::<usize>();
    // The base block's share is `n gamma` (`gamma` the mean of `|diag sum_k H_k|`).
    let gamma = newton::gauge(&h.points);
    let diagonal = n as f64 * gamma
        + h.settings
            .iter()
            .zip(&free)
            .map(|(d, f)| f.iter().map(|&j| d[(j, j)].abs()).sum::<f64>())
            .sum::<f64>();
    let mean = diagonal / size as f64;
    let reduced: Vec<(DMatrix<f64>, DMatrix<f64>)> = h
        .coupling
        .iter()
        .zip(&h.settings)
        .zip(&free)
        .map(|((b, d), f)| (b.select_columns(f), d.select_rows(f).select_columns(f)))
        .collect();
    let g_base = DVector::from_column_slice(&gradient[..n]);
    let g_settings: Vec<DVector<f64>> = free
        .iter()
        .enumerate()
        .map(|(k, f)| DVector::from_iterator(f.len(), f.iter().map(|&j| gradient[n + k * m + j])))
        .collect();
    // The Schur complement's low-rank part `-B D^-1 B^T`: `V = [B_1 .. B_K]`, `E^-1 =
    // -diag(D_1, .., D_K)`. A twist mode free at every point has the null direction of the
    // module's text (the base by `phi_j`, every point's amplitude by -1): `S phi_j` is
    // only the damping, so it is gauged as the common shift is, `+ gamma phi_j phi_j^T`
    // (the gradient has no component along it; the result is centred afterwards).
    let columns: usize = free.iter().map(Vec::len).sum();
    let gauged: Vec<usize> = (0..m)
        .filter(|&j| gamma > 0.0 && layout.drag.is_none() && free.iter().all(|f| f.contains(&j)))
        .collect();
    let mut v = DMatrix::<f64>::zeros(n, columns + gauged.len());
    let mut next = 0;
    for (b, _) in &reduced {
        v.columns_mut(next, b.ncols()).copy_from(b);
        next += b.ncols();
    }
    for (c, &j) in gauged.iter().enumerate() {
        v.column_mut(columns + c).copy_from(&layout.basis.column(j));
    }
    let mut damping = DAMPING * mean;
    'damping: while damping <= 1e2 * mean {
        let mut rhs = -&g_base;
        let mut factors = Vec::with_capacity(reduced.len());
        let mut e_inverse = DMatrix::<f64>::zeros(columns + gauged.len(), columns + gauged.len());
        for c in columns..columns + gauged.len() {
            e_inverse[(c, c)] = 1.0 / gamma;
        }
        let mut next = 0;
        for ((b, d), g) in reduced.iter().zip(&g_settings) {
            let mut d = d.clone();
            for j in 0..d.nrows() {
                d[(j, j)] += damping;
            }
            e_inverse
                .view_mut((next, next), (d.nrows(), d.nrows()))
                .copy_from(&-&d);
            next += d.nrows();
            let Some(c) = d.cholesky() else {
                damping *= 100.0;
                continue 'damping;
            };
            // rhs += B D^-1 g.
            rhs.gemv(1.0, b, &c.solve(g), 1.0);
            factors.push(c);
        }
        let schur = newton::low_rank(&h.points, Some(gamma), damping, Some((&v, &e_inverse)));
        let Some(d_base) = schur.solve_positive(&DMatrix::from_column_slice(n, 1, rhs.as_slice()))
        else {
            damping *= 100.0;
            continue;
        };
        let d_base = DVector::from_column_slice(d_base.as_slice());
        let mut full = vec![0.0; x.len()];
        full[..n].copy_from_slice(d_base.as_slice());
        for (k, (((b, _), g), c)) in reduced.iter().zip(&g_settings).zip(&factors).enumerate() {
            let du = c.solve(&(-g - b.tr_mul(&d_base)));
            for (&j, v) in free[k].iter().zip(du.iter()) {
                full[n + k * m + j] = *v;
            }
        }
        return Some(full);
    }
    None
}

/// A limited twist (`Phi = I`): `L` depends on point `k`'s variables only through its
/// blade `b_k = beta_base + u_k`, so the step is found in the blades' changes
/// `z_k = dbeta + du_k`, each point's quadratic `g_k^T z_k + z_k^T H_k z_k / 2` on its own,
/// except where a setting is held at its bound (`du_k,i = 0`): there `z_k,i` is the base's
/// change `t_i`, shared by the points held at station `i`. Eliminating each point's free
/// stations `F` leaves a system in the tied stations' `t` alone,
///
/// `S = sum_k (H_TT - H_TF H_FF^-1 H_FT)`, `r = sum_k (g_T - H_TF H_FF^-1 g_F)`, `S t = -r`,
///
/// and since `H_TF = W_T N W_F^T` (off the diagonal `H_k` is its rank-two part), each
/// point's term needs `H_FF^-1` applied to three vectors only (`W_F` and `g_F`). Then
/// `z_F = -H_FF^-1 (g_F + W_F N W_T^T t)`. `H_FF` is a diagonal plus rank two, so each
/// point's solves are `O(n)` by the Woodbury identity ([`free_solve`]), and only `S` is
/// factored densely (a dense elimination of the settings needed a factor, `n` solves and an
/// `n x n x n` product per point).
///
/// `H_k` is singular along `1` (a common shift of a point's blade is taken up by its
/// collective), and so is `S` along the tied stations' `1`: a point with no tied station
/// is solved with `H_k + gamma_k 1 1^T` and `S` with `S + gamma 1 1^T` (each gradient is
/// orthogonal to its `1`, so this only fixes the step's common shift at zero, as for the
/// fixed twist, `newton::gauged`). At a station tied nowhere, the base's share of the
/// blades' change is their mean over the points and the base (`sum_k z_k,i / (K + 1)`,
/// the least change of the variables), the settings taking the rest. As in
/// [`modal_step`], a matrix that is not positive definite is damped a hundredfold more.
fn station_step(
    layout: &Layout,
    hessians: &[PointHessian],
    x: &[f64],
    gradient: &[f64],
) -> Option<Vec<f64>> {
    let n = layout.n;
    let held: Vec<Vec<bool>> = (0..hessians.len())
        .map(|k| {
            (0..n)
                .map(|i| layout.held(x, gradient, n + k * n + i))
                .collect()
        })
        .collect();
    let mean = hessians
        .iter()
        .map(|h| (0..n).map(|i| h.at(i, i).abs()).sum::<f64>())
        .sum::<f64>()
        / (n * hessians.len()) as f64;
    let mut damping = DAMPING * mean;
    while damping <= 1e2 * mean {
        if let Some(z) = blade_changes(hessians, &held, &gradient[n..], damping) {
            return Some(spread(n, &held, &z));
        }
        damping *= 100.0;
    }
    None
}

/// The blades' changes `z_k` of [`station_step`] at `damping` (added to every diagonal),
/// or `None` when a matrix is not positive definite. `gradient` holds each point's `g_k`
/// in turn; `held[k][i]` whether station `i` is tied at point `k`.
fn blade_changes(
    hessians: &[PointHessian],
    held: &[Vec<bool>],
    gradient: &[f64],
    damping: f64,
) -> Option<Vec<Vec<f64>>> {
    let n = held[0].len();
    let mut tied_index = vec![usize::MAX; n];
    let mut tied = 0;
    for i in 0..n {
        if held.iter().any(|h| h[i]) {
            tied_index[i] = tied;
            tied += 1;
        }
    }
    let mut schur = DMatrix::<f64>::zeros(tied, tied);
    let mut rhs = DVector::<f64>::zeros(tied);
    // Per point: its free stations and `H_FF^-1 [e_F a_F g_F]`.
    let mut solved = Vec::with_capacity(hessians.len());
    for (k, h) in hessians.iter().enumerate() {
        let g = &gradient[k * n..(k + 1) * n];
        let free: Vec<usize> = (0..n).filter(|&i| !held[k][i]).collect();
        let rhs3 = DMatrix::from_fn(free.len(), 3, |r, c| {
            [h.e[free[r]], h.a[free[r]], g[free[r]]][c]
        });
        let y = free_solve(h, &free, free.len() == n, damping, &rhs3)?;
        if free.len() < n {
            // `W_F^T H_FF^-1 [W_F g_F]`, then `N` on both sides.
            let dot = |w: &[f64], c: usize| -> f64 {
                free.iter()
                    .enumerate()
                    .map(|(r, &i)| w[i] * y[(r, c)])
                    .sum()
            };
            let q = [
                [dot(&h.e, 0), dot(&h.e, 1), dot(&h.e, 2)],
                [dot(&h.a, 0), dot(&h.a, 1), dot(&h.a, 2)],
            ];
            // N [v0, v1] = [v1, v0 + g v1].
            let nq = |c: usize| [q[1][c], q[0][c] + h.g * q[1][c]];
            let (c0, c1, cg) = (nq(0), nq(1), nq(2));
            // H_TT - W_T N Q N W_T^T = diag(e_T) + W_T M W_T^T, M = N - N Q N (the columns
            // of N Q are c0 and c1; N on their right gives N Q N's columns c1 and
            // c0 + g c1).
            let m = [
                [-c1[0], 1.0 - (c0[0] + h.g * c1[0])],
                [1.0 - c1[1], h.g - (c0[1] + h.g * c1[1])],
            ];
            let tied_here: Vec<usize> = (0..n).filter(|&i| held[k][i]).collect();
            for &j in &tied_here {
                let (ej, aj) = (h.e[j], h.a[j]);
                let (mj0, mj1) = (m[0][0] * ej + m[0][1] * aj, m[1][0] * ej + m[1][1] * aj);
                let column = tied_index[j];
                rhs[column] += g[j] - (ej * cg[0] + aj * cg[1]);
                schur[(column, column)] += ej;
                for &i in &tied_here {
                    schur[(tied_index[i], column)] += h.e[i] * mj0 + h.a[i] * mj1;
                }
            }
        }
        solved.push((free, y));
    }
    let t = if tied > 0 {
        let gamma = schur.diagonal().iter().map(|d| d.abs()).sum::<f64>() / tied as f64;
        schur.add_scalar_mut(gamma);
        for r in 0..tied {
            schur[(r, r)] += damping;
        }
        schur.cholesky()?.solve(&-rhs)
    } else {
        rhs
    };
    let changes = hessians
        .iter()
        .zip(&solved)
        .enumerate()
        .map(|(k, (h, (free, y)))| {
            let mut z = vec![0.0; n];
            // `N W_T^T t`.
            let (mut et, mut at) = (0.0, 0.0);
            for i in (0..n).filter(|&i| held[k][i]) {
                z[i] = t[tied_index[i]];
                et += h.e[i] * z[i];
                at += h.a[i] * z[i];
            }
            let (n0, n1) = (at, et + h.g * at);
            for (r, &i) in free.iter().enumerate() {
                z[i] = -(y[(r, 2)] + y[(r, 0)] * n0 + y[(r, 1)] * n1);
            }
            z
        })
        .collect();
    Some(changes)
}

/// The step in `(beta_base, u_1, .., u_K)` from the blades' changes `z_k` (see
/// [`station_step`]).
fn spread(n: usize, held: &[Vec<bool>], z: &[Vec<f64>]) -> Vec<f64> {
    let count = z.len();
    let mut full = vec![0.0; n * (1 + count)];
    for i in 0..n {
        let tied = held.iter().position(|h| h[i]);
        let base = match tied {
            Some(k) => z[k][i],
            None => z.iter().map(|z| z[i]).sum::<f64>() / (count + 1) as f64,
        };
        full[i] = base;
        for k in 0..count {
            full[n + k * n + i] = if held[k][i] { 0.0 } else { z[k][i] - base };
        }
    }
    full
}

/// `(H_FF + gamma 1 1^T + damping I)^-1 rhs` for one point's free stations `F` (the
/// gauge `gamma`, the mean of `|diag H_FF|`, only when `gauged`), or `None` when that
/// matrix is not positive definite: by the Woodbury identity
/// (`crate::numerics::low_rank`), `H_FF` being a diagonal plus rank two.
fn free_solve(
    h: &PointHessian,
    free: &[usize],
    gauged: bool,
    damping: f64,
    rhs: &DMatrix<f64>,
) -> Option<DMatrix<f64>> {
    let own = [h.restricted(free)];
    let gamma = gauged.then(|| newton::gauge(&own));
    newton::low_rank(&own, gamma, damping, None).solve_positive(rhs)
}
