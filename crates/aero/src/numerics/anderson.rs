//! Anderson acceleration of a fixed-point iteration `x = g(x)` (D. G. Anderson, J. ACM 12,
//! 1965; in the form of H. F. Walker and P. Ni, SIAM J. Numer. Anal. 49, 2011, Eq. 1.2):
//! from the last `m + 1` iterates `x_j`, their images `g_j = g(x_j)` and residuals
//! `f_j = g_j - x_j`, the next iterate is
//!
//! `x_{k+1} = g_k - dG gamma`, with `gamma = argmin_gamma |f_k - dF gamma|_2`,
//!
//! the columns of `dF` and `dG` the differences `f_{j+1} - f_j` and `g_{j+1} - g_j` of
//! successive iterates. For a scalar and `m = 1` it is the secant method; for a linear
//! `g` of dimension `n` it reaches the fixed point in at most `n + 1` steps (GMRES's
//! iterates, Walker and Ni's Theorem 2.2). The least-squares problem (at most `m`
//! unknowns) is solved by its normal equations, with a small ridge for columns that become
//! dependent as the iteration converges; a history that gives no solution is dropped.

use nalgebra::{DMatrix, DVector};
use std::collections::VecDeque;

/// The history of an Anderson-accelerated iteration: at most `depth + 1` iterates, the
/// newest last.
#[derive(Debug, Clone)]
pub struct Anderson {
    depth: usize,
    history: VecDeque<Iterate>,
}

/// One iterate's image `g_j = g(x_j)` and residual `f_j = g_j - x_j`.
#[derive(Debug, Clone)]
struct Iterate {
    image: Vec<f64>,
    residual: Vec<f64>,
}

/// The ridge added to the least-squares problem's normal equations, relative to their trace.
const RIDGE: f64 = 1e-14;

impl Anderson {
    /// An empty history that mixes at most `depth` differences.
    pub fn new(depth: usize) -> Self {
        Self {
            depth,
            history: VecDeque::with_capacity(depth + 1),
        }
    }

    /// Forgets the history: the next step is the plain substitution `x = g`.
    pub fn restart(&mut self) {
        self.history.clear();
    }

    /// The next iterate after `x` whose image is `g` (same length): written into `next`.
    /// With no history, `g` itself.
    pub fn next(&mut self, x: &[f64], g: &[f64], next: &mut [f64]) {
        debug_assert!(x.len() == g.len() && g.len() == next.len());
        let f: Vec<f64> = g.iter().zip(x).map(|(g, x)| g - x).collect();
        if self.history.len() > self.depth {
            self.history.pop_front();
        }
        self.history.push_back(Iterate {
            image: g.to_vec(),
            residual: f,
        });
        next.copy_from_slice(g);
        let m = self.history.len() - 1;
        if m == 0 {
            return;
        }
        let n = x.len();
        let h = &self.history;
        let d_residual = |i: usize, j: usize| h[j + 1].residual[i] - h[j].residual[i];
        let d_image = |i: usize, j: usize| h[j + 1].image[i] - h[j].image[i];
        // The normal equations `(dF' dF + delta I) gamma = dF' f_k`, `delta` a relative
        // [`RIDGE`] of their trace (columns that become dependent as the iteration
        // converges), solved by Cholesky's factorisation.
        let df = DMatrix::from_fn(n, m, d_residual);
        let fk = DVector::from_column_slice(&h[m].residual);
        let mut gram = df.tr_mul(&df);
        let trace = gram.trace();
        if !(trace.is_finite() && trace > 0.0 && fk.iter().all(|v| v.is_finite())) {
            self.restart();
            return;
        }
        for j in 0..m {
            gram[(j, j)] += RIDGE * trace;
        }
        let Some(gamma) = gram.cholesky().map(|c| c.solve(&df.tr_mul(&fk))) else {
            self.restart();
            return;
        };
        for (i, out) in next.iter_mut().enumerate() {
            *out -= (0..m).map(|j| d_image(i, j) * gamma[j]).sum::<f64>();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A linear contraction `g(x) = A x + b` of dimension 3: Anderson with depth 3 reaches
    /// its fixed point (solved directly) in at most n + 1 = 4 steps (Walker and Ni's
    /// Theorem 2.2), where the plain substitution (spectral radius 0.9) takes hundreds.
    #[test]
    fn reaches_a_linear_fixed_point_in_n_plus_one_steps() {
        let a = DMatrix::from_row_slice(3, 3, &[0.9, 0.05, 0.0, 0.02, 0.5, 0.1, 0.0, 0.1, -0.3]);
        let b = DVector::from_column_slice(&[1.0, -2.0, 0.5]);
        let exact = (DMatrix::identity(3, 3) - &a)
            .lu()
            .solve(&b)
            .expect("I - A is regular");
        let mut acc = Anderson::new(3);
        let mut x = vec![0.0; 3];
        let mut next = vec![0.0; 3];
        for _ in 0..5 {
            let g = &a * DVector::from_column_slice(&x) + &b;
            acc.next(&x, g.as_slice(), &mut next);
            x.copy_from_slice(&next);
        }
        let error = (DVector::from_column_slice(&x) - &exact).amax();
        assert!(error < 1e-9, "{error}");
    }

    /// For a scalar with depth 1 the step is the secant's on `f(x) = g(x) - x`.
    #[test]
    fn is_the_secant_method_for_a_scalar() {
        let g = |x: f64| (x * 0.7).cos();
        let mut acc = Anderson::new(1);
        let mut next = [0.0];
        acc.next(&[0.2], &[g(0.2)], &mut next);
        assert_eq!(next[0], g(0.2));
        let (x0, x1) = (0.2, next[0]);
        acc.next(&[x1], &[g(x1)], &mut next);
        let (f0, f1) = (g(x0) - x0, g(x1) - x1);
        let secant = x1 - f1 * (x1 - x0) / (f1 - f0);
        assert!((next[0] - secant).abs() < 1e-12, "{} {secant}", next[0]);
    }
}
