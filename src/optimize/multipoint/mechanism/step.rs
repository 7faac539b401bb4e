//! The mechanisms' Newton step (`super::mechanism`): the Newton matrix by blocks, the
//! flap's drag slope, and the step on the free settings by the Schur complement.

use super::super::newton::{self, add_point_hessian, point_scale};
use super::super::{ConstrainedPoint, point_slopes};
use super::{DAMPING, Layout};
use crate::aero::strip::{Blade, PitchTarget};
use nalgebra::{DMatrix, DVector};

/// `sum_i (d lost/d Cd_i) drag_i` [W] of point `p` at `blade` shifted by `shift`: the
/// lost power's slope in the drag coefficients weighted by `drag`, the collective
/// re-pitched to the constraint. At a fixed blade angle the lift does not depend on the
/// drag, so `dTc/dCd = -tau sin(phi)` and `dPc/dCd = xi cos(phi)` (Eqs. 2, 5), and the
/// collective's response is that of the blade-angle gradient (`super::point_loss`):
/// `w_i (dl_i - (sum_j w_j l_j / sum_j w_j c'_j) dc_i)`.
pub(super) fn drag_slope(p: &ConstrainedPoint<'_>, blade: &Blade, shift: f64, drag: &[f64]) -> f64 {
    let m = p.model;
    let j = m.advance_ratio();
    let (mut sum_l, mut sum_c, mut dl, mut dc) = (0.0, 0.0, 0.0, 0.0);
    for ((s, b), d) in m.stations.iter().zip(&blade.beta).zip(drag) {
        let (sens, l, c) = point_slopes(p, s, b + shift);
        let (dtc, dpc) = (-s.tau * sens.sin_phi, s.xi * sens.cos_phi);
        let constrained = match p.target {
            PitchTarget::PowerCoefficient(_) => dpc,
            _ => dtc,
        };
        sum_l += s.quadrature_weight * l;
        sum_c += s.quadrature_weight * c;
        dl += s.quadrature_weight * d * (dpc - j * dtc);
        dc += s.quadrature_weight * d * constrained;
    }
    m.condition.power_scale(m.propeller.diameter) * (dl - sum_l / sum_c * dc)
}

/// The Newton matrix of `L / normaliser` in `(beta_base, u)` (the module's text), by
/// blocks: `base = sum_k H_k` and, per point, the coupling `H_k Phi` and the settings'
/// block `Phi^T H_k Phi` (the settings of two points do not couple).
pub(super) struct Blocks {
    base: DMatrix<f64>,
    coupling: Vec<DMatrix<f64>>,
    settings: Vec<DMatrix<f64>>,
}

pub(super) fn hessian(
    points: &[ConstrainedPoint<'_>],
    layout: &Layout,
    x: &[f64],
    shifts: &[f64],
    normaliser: f64,
) -> Blocks {
    let (n, m) = (layout.n, layout.m);
    let mut blocks = Blocks {
        base: DMatrix::zeros(n, n),
        coupling: Vec::with_capacity(points.len()),
        settings: Vec::with_capacity(points.len()),
    };
    let mut terms = vec![(0.0, 0.0, 0.0, 0.0); n];
    for (k, (p, &shift)) in points.iter().zip(shifts).enumerate() {
        let f = point_scale(p, normaliser);
        let mut own = DMatrix::<f64>::zeros(n, n);
        let flapped = layout.model(p, x, k);
        let p = &flapped
            .as_ref()
            .map_or(*p, |model| ConstrainedPoint { model, ..*p });
        let blade = layout.blade(x, k);
        if f != 0.0 {
            add_point_hessian(p, &blade, shift, f, &mut terms, &mut own);
        }
        blocks.base += &own;
        if layout.stations {
            // Phi = I: every block is H_k itself.
            blocks.coupling.push(own.clone());
            blocks.settings.push(own);
        } else {
            let coupling = &own * &layout.basis;
            blocks.settings.push(layout.basis.tr_mul(&coupling));
            blocks.coupling.push(coupling);
        }
        if let Some(drag) = layout.drag.as_ref().filter(|_| f != 0.0) {
            // The drag's curvature in the deflection, to first order: 2 sum_i (dL/dCd_i)
            // drag_i (its second-order part and its coupling with the angles are left to
            // the line search).
            let curvature = 2.0 * p.factor / normaliser * drag_slope(p, &blade, shift, drag);
            blocks.settings[k][(0, 0)] += curvature.max(0.0);
        }
        debug_assert_eq!(blocks.settings[k].ncols(), m);
    }
    blocks
}

/// Newton's step on the free variables (zero on the held ones), or `None` when no damping
/// makes the matrix positive definite. The settings are eliminated point by point (the
/// Schur complement of the block-arrow matrix: `S = A - sum_k B_k D_k^-1 B_k^T` in the base
/// angles, then `du_k = D_k^-1 (-g_k - B_k^T dbeta)`), so that the work grows with the
/// number of points instead of its cube; the matrix is positive definite exactly when every
/// `D_k` and `S` are.
pub(super) fn step(layout: &Layout, h: &Blocks, x: &[f64], gradient: &[f64]) -> Option<Vec<f64>> {
    let (n, m) = (layout.n, layout.m);
    let free: Vec<Vec<usize>> = (0..h.settings.len())
        .map(|k| {
            (0..m)
                .filter(|&j| !layout.held(x, gradient, n + k * m + j))
                .collect()
        })
        .collect();
    let size = n + free.iter().map(Vec::len).sum::<usize>();
    let diagonal = h.base.diagonal().iter().map(|d| d.abs()).sum::<f64>()
        + h.settings
            .iter()
            .zip(&free)
            .map(|(d, f)| f.iter().map(|&j| d[(j, j)].abs()).sum::<f64>())
            .sum::<f64>();
    let mean = diagonal / size as f64;
    let gamma = newton::gauge(&h.base);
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
    let mut damping = DAMPING * mean;
    'damping: while damping <= 1e2 * mean {
        let mut schur = h.base.add_scalar(gamma);
        for i in 0..n {
            schur[(i, i)] += damping;
        }
        let mut rhs = -&g_base;
        let mut factors = Vec::with_capacity(reduced.len());
        for ((b, d), g) in reduced.iter().zip(&g_settings) {
            let mut d = d.clone();
            for j in 0..d.nrows() {
                d[(j, j)] += damping;
            }
            let Some(c) = d.cholesky() else {
                damping *= 100.0;
                continue 'damping;
            };
            // S -= B D^-1 B^T; rhs += B D^-1 g.
            let solved = c.solve(&b.transpose());
            schur -= b * &solved;
            rhs += b * c.solve(g);
            factors.push(c);
        }
        let Some(s) = schur.cholesky() else {
            damping *= 100.0;
            continue;
        };
        let d_base = s.solve(&rhs);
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
