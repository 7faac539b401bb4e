//! The mechanisms' Newton step (`super::mechanism`): the Newton matrix by blocks (modes and
//! flaps) or by points (the limited twist), and the step on the free settings by Schur
//! complements solved as a diagonal plus low rank (`crate::numerics::low_rank`).

use super::super::ConstrainedPoint;
use super::super::newton::{self, PointHessian, point_scale};
use super::super::problem::{DAMPING, Evaluation, Layout};
use nalgebra::{DMatrix, DVector};

/// The Newton matrix of `L / normaliser` in `(beta_base, u)` (the module's text).
pub(super) enum Curvature {
    /// Twist modes and flaps: the matrix by blocks.
    Modal(Blocks),
    /// A limited twist (`Phi = I`): each point's Hessian `H_k` in its own station angles.
    Stations(Vec<PointHessian>),
}

impl Curvature {
    /// Each point's Hessian term `H_k` in its station angles.
    pub(super) fn points(&self) -> &[PointHessian] {
        match self {
            Self::Modal(blocks) => &blocks.points,
            Self::Stations(points) => points,
        }
    }
}

/// The Newton matrix of modes and flaps by blocks: the base angles' `sum_k H_k` (each
/// point's term kept by its factors) and, per point, the coupling `H_k Phi` and the
/// settings' block `Phi^T H_k Phi` (the settings of two points do not couple).
pub(super) struct Blocks {
    points: Vec<PointHessian>,
    coupling: Vec<DMatrix<f64>>,
    settings: Vec<DMatrix<f64>>,
}

/// The Newton matrix at `x` (collectives `shifts`), where `at` was found (a flap's drag
/// slopes, and the stations' slopes that the curvatures reuse).
pub(super) fn hessian(
    points: &[ConstrainedPoint<'_>],
    layout: &Layout,
    x: &[f64],
    shifts: &[f64],
    at: &Evaluation,
    normaliser: f64,
) -> Curvature {
    let (n, m) = (layout.n, layout.m);
    let mut terms = vec![(0.0, 0.0, 0.0, 0.0); n];
    let mut own = Vec::with_capacity(points.len());
    let mut drag_curvature = Vec::with_capacity(points.len());
    for (k, (p, &shift)) in points.iter().zip(shifts).enumerate() {
        let f = point_scale(p, normaliser);
        let centre = at.slopes.get(k).map(Vec::as_slice);
        own.push(layout.with_blade(x, k, |blade| {
            layout.with_point(p, x, k, |p| {
                PointHessian::new(p, blade, shift, f, centre, &mut terms)
            })
        }));
        // A flap's drag: its curvature in the deflection, to first order,
        // 2 sum_i (dL/dCd_i) drag_i (its second-order part and its coupling with the
        // angles are left to the line search).
        drag_curvature.push(if layout.drag.is_some() && f != 0.0 {
            2.0 * p.factor / normaliser * at.drag_slopes[k]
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
        if m > 0 {
            settings[(0, 0)] += curvature.max(0.0);
        }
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
        Curvature::Stations(points) => super::station_step::step(layout, points, x, gradient),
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
