//! Symmetric systems whose matrix is a diagonal plus a term of low rank,
//! `A = P + U C U^T` (`P` diagonal, `U` of `r` columns, `r` much less than `n`), solved by
//! the Sherman-Morrison-Woodbury identity (Golub & Van Loan, *Matrix Computations*, 4th ed.,
//! §2.1.4),
//!
//! `A^-1 = P^-1 - P^-1 U K^-1 U^T P^-1`, `K = C^-1 + U^T P^-1 U` (`r x r`),
//!
//! in `O(n r^2)` instead of a Cholesky factor's `n^3 / 3`. Whether `A` is positive definite
//! follows from the inertia of the block matrix `[[P, U], [U^T, -C^-1]]`, whose Schur
//! complements are `-K` (of `P`) and `A` (of `-C^-1`) (Haynsworth's inertia additivity):
//! with `P > 0`, `A` is positive definite exactly when `K` has as many positive
//! eigenvalues as `C^-1` and none zero. The inertias are counted from `LDL^T` factors
//! with diagonal pivoting, or from the eigenvalues where no diagonal pivot is safe.
//!
//! The identity loses accuracy where `P` has entries of very different size or `K` is
//! nearly singular (as it is where two points' terms are proportional: `U`'s columns are
//! then dependent), so every solve is checked: where `P` is not positive, `K` is singular
//! to 1e-10, a pivot is small
//! (below 1e-10 of the largest entry), or the residual `A y - b` exceeds 1e-10 of `b` (or of
//! `P y`), the matrix is formed and factored by Cholesky instead, which then also decides
//! whether it is positive definite.

use nalgebra::DMatrix;

/// `P + U C U^T`, with `C` given by its inverse (which is what the callers know in closed
/// form).
#[derive(Debug, Clone)]
pub struct LowRank {
    /// The diagonal of `P`.
    pub diagonal: Vec<f64>,
    /// `U` (n x r).
    pub u: DMatrix<f64>,
    /// `C^-1` (r x r, symmetric).
    pub c_inverse: DMatrix<f64>,
}

/// A pivot below this fraction of the largest entry ends an `LDL^T` factorisation.
const PIVOT: f64 = 1e-10;
/// The largest residual accepted, relative to the right-hand side (or to `P y`).
const RESIDUAL: f64 = 1e-10;

impl LowRank {
    /// `Y` with `A Y = R`, or `None` when `A` is not positive definite.
    pub fn solve_positive(&self, rhs: &DMatrix<f64>) -> Option<DMatrix<f64>> {
        let (n, r) = (self.diagonal.len(), self.u.ncols());
        if 3 * r <= n
            && let Some(y) = self.woodbury(rhs)
        {
            return Some(y);
        }
        Some(self.dense()?.cholesky()?.solve(rhs))
    }

    /// `A` formed (`None` when `C^-1` is singular).
    pub fn dense(&self) -> Option<DMatrix<f64>> {
        let c = self.c_inverse.clone().try_inverse()?;
        let mut a = &self.u * c * self.u.transpose();
        for (i, p) in self.diagonal.iter().enumerate() {
            a[(i, i)] += p;
        }
        Some(a)
    }

    /// The Woodbury solve, or `None` where it does not apply or may not be accurate.
    /// Written on the matrices' column-major slices: `n` is large and `r` small, so the
    /// work is in the `n x r` products, each one pass over `U`'s columns.
    fn woodbury(&self, rhs: &DMatrix<f64>) -> Option<DMatrix<f64>> {
        let p = &self.diagonal;
        if p.iter().any(|p| !(p.is_finite() && *p > 0.0)) {
            return None;
        }
        let (n, r) = (self.u.nrows(), self.u.ncols());
        let u = self.u.as_slice();
        let column = |j: usize| j * n..(j + 1) * n;
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(a, b)| a * b).sum::<f64>();
        // P^-1 U, and K = C^-1 + U^T P^-1 U (symmetric: its upper triangle mirrored).
        let mut pu = u.to_vec();
        for c in pu.chunks_exact_mut(n) {
            for (u, p) in c.iter_mut().zip(p) {
                *u /= p;
            }
        }
        let mut k = self.c_inverse.clone();
        for i in 0..r {
            for j in i..r {
                let v = dot(&u[column(i)], &pu[column(j)]);
                k[(i, j)] += v;
                if i != j {
                    k[(j, i)] += v;
                }
            }
        }
        let (k_factor, c_factor) = (Factor::new(&k)?, Factor::new(&self.c_inverse)?);
        if k_factor.positive() != c_factor.positive() {
            return None;
        }
        let mut y = DMatrix::<f64>::zeros(n, rhs.ncols());
        for c in 0..rhs.ncols() {
            let b = rhs.column(c);
            let b = b.as_slice();
            // y = P^-1 b - P^-1 U K^-1 U^T P^-1 b.
            let projected = DMatrix::from_fn(r, 1, |j, _| dot(&pu[column(j)], b));
            let w = k_factor.solve(projected);
            let yc = &mut y.as_mut_slice()[c * n..(c + 1) * n];
            for ((y, b), p) in yc.iter_mut().zip(b).zip(p) {
                *y = b / p;
            }
            for j in 0..r {
                let wj = w[j];
                for (y, pu) in yc.iter_mut().zip(&pu[column(j)]) {
                    *y -= pu * wj;
                }
            }
            // The residual P y + U C U^T y - b.
            let projected = DMatrix::from_fn(r, 1, |j, _| dot(&u[column(j)], yc));
            let s = c_factor.solve(projected);
            let mut low = vec![0.0; n];
            for j in 0..r {
                let sj = s[j];
                for (l, u) in low.iter_mut().zip(&u[column(j)]) {
                    *l += u * sj;
                }
            }
            let (mut largest, mut scale) = (0.0f64, b.iter().fold(0.0f64, |m, b| m.max(b.abs())));
            for (((y, b), p), low) in yc.iter().zip(b).zip(p).zip(&low) {
                let py = p * y;
                scale = scale.max(py.abs());
                let residual = (py + low - b).abs();
                // (`f64::max` would pass over a NaN.)
                largest = if residual.is_nan() {
                    f64::INFINITY
                } else {
                    largest.max(residual)
                };
            }
            if largest > RESIDUAL * scale {
                return None;
            }
        }
        Some(y)
    }
}

/// A small symmetric matrix factored: by `LDL^T` where diagonal pivots suffice, else by
/// its eigenvalues (a block such as `[[0, 1], [1, 0]]` needs a `2 x 2` pivot).
enum Factor {
    Ldl(Ldl),
    Eigen(nalgebra::SymmetricEigen<f64, nalgebra::Dyn>),
}

impl Factor {
    /// `None` when the matrix is singular to 1e-10 of its largest eigenvalue.
    fn new(a: &DMatrix<f64>) -> Option<Self> {
        if let Some(f) = Ldl::new(a) {
            return Some(Self::Ldl(f));
        }
        let eigen = a.clone().symmetric_eigen();
        let largest = eigen.eigenvalues.amax();
        let singular = eigen
            .eigenvalues
            .iter()
            .any(|l| l.is_nan() || l.abs() <= PIVOT * largest);
        (!singular).then_some(Self::Eigen(eigen))
    }

    /// The number of positive eigenvalues.
    fn positive(&self) -> usize {
        match self {
            Self::Ldl(f) => f.positive(),
            Self::Eigen(e) => e.eigenvalues.iter().filter(|&&l| l > 0.0).count(),
        }
    }

    /// `A^-1 B`.
    fn solve(&self, b: DMatrix<f64>) -> DMatrix<f64> {
        match self {
            Self::Ldl(f) => f.solve(b),
            Self::Eigen(e) => {
                let mut projected = e.eigenvectors.tr_mul(&b);
                for (mut row, l) in projected.row_iter_mut().zip(e.eigenvalues.iter()) {
                    row /= *l;
                }
                &e.eigenvectors * projected
            }
        }
    }
}

/// `P A P^T = L D L^T` of a small symmetric matrix, with symmetric pivoting on the
/// largest remaining diagonal entry (the multi-point Hessians' `K` has a zero first
/// entry: `-g + sum_i e_i^2 / e_i`).
struct Ldl {
    l: DMatrix<f64>,
    d: Vec<f64>,
    /// Row `j` of `P A P^T` is row `order[j]` of `A`.
    order: Vec<usize>,
}

impl Ldl {
    /// `None` when a pivot falls below [`PIVOT`] of the largest entry (a symmetric
    /// permutation cannot find a safe one: the matrix is singular or needs `2 x 2` pivots).
    fn new(a: &DMatrix<f64>) -> Option<Self> {
        let r = a.nrows();
        let tiny = PIVOT * a.amax();
        let mut a = a.clone();
        let mut l = DMatrix::<f64>::identity(r, r);
        let mut d = vec![0.0; r];
        let mut order: Vec<usize> = (0..r).collect();
        for j in 0..r {
            let p = (j..r).fold(j, |p, i| {
                if a[(i, i)].abs() > a[(p, p)].abs() {
                    i
                } else {
                    p
                }
            });
            if p != j {
                a.swap_rows(j, p);
                a.swap_columns(j, p);
                order.swap(j, p);
                for k in 0..j {
                    l.swap((j, k), (p, k));
                }
            }
            let dj = a[(j, j)];
            if dj.is_nan() || dj.abs() <= tiny {
                return None;
            }
            d[j] = dj;
            for i in j + 1..r {
                l[(i, j)] = a[(i, j)] / dj;
            }
            for k in j + 1..r {
                for i in j + 1..r {
                    a[(i, k)] -= l[(i, j)] * dj * l[(k, j)];
                }
            }
        }
        Some(Self { l, d, order })
    }

    /// The number of positive eigenvalues (Sylvester's law of inertia: those of `D`).
    fn positive(&self) -> usize {
        self.d.iter().filter(|&&d| d > 0.0).count()
    }

    /// `A^-1 B`.
    fn solve(&self, b: DMatrix<f64>) -> DMatrix<f64> {
        let r = self.d.len();
        let mut x = b.clone();
        for c in 0..b.ncols() {
            let mut z: Vec<f64> = self.order.iter().map(|&i| b[(i, c)]).collect();
            for i in 0..r {
                z[i] -= (0..i).map(|k| self.l[(i, k)] * z[k]).sum::<f64>();
            }
            for (z, d) in z.iter_mut().zip(&self.d) {
                *z /= d;
            }
            for i in (0..r).rev() {
                z[i] -= (i + 1..r).map(|k| self.l[(k, i)] * z[k]).sum::<f64>();
            }
            for (j, &i) in self.order.iter().enumerate() {
                x[(i, c)] = z[j];
            }
        }
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A diagonal plus rank two of one positive and one negative eigenvalue (the shape of
    /// a multi-point Hessian's term), with and without a rank-one gauge.
    fn example(gauge: bool, shift: f64) -> LowRank {
        let n = 12;
        let e: Vec<f64> = (0..n).map(|i| 1.0 + 0.3 * i as f64).collect();
        let a: Vec<f64> = (0..n).map(|i| -0.05 + 0.01 * (i as f64).sin()).collect();
        let g: f64 = e.iter().sum::<f64>() * shift;
        let r = if gauge { 3 } else { 2 };
        let u = DMatrix::from_fn(n, r, |i, j| [e[i], a[i], 1.0][j]);
        let mut c_inverse = DMatrix::zeros(r, r);
        c_inverse[(0, 0)] = -g;
        c_inverse[(0, 1)] = 1.0;
        c_inverse[(1, 0)] = 1.0;
        if gauge {
            c_inverse[(2, 2)] = 0.5;
        }
        LowRank {
            diagonal: e,
            u,
            c_inverse,
        }
    }

    /// The Woodbury solve against a Cholesky solve of the formed matrix: they agree to
    /// 1e-12 (both are backward stable at these condition numbers, below 1e3).
    #[test]
    fn woodbury_matches_the_dense_solve() {
        for (gauge, shift) in [(false, 1.0), (true, 1.0), (true, 0.2)] {
            let m = example(gauge, shift);
            let rhs = DMatrix::from_fn(12, 2, |i, j| (i as f64 + 1.0).cos() + j as f64);
            let y = m.woodbury(&rhs).expect("the Woodbury route applies");
            let dense = m.dense().unwrap().cholesky().unwrap().solve(&rhs);
            assert!(
                (&y - &dense).amax() <= 1e-12 * dense.amax(),
                "{y} vs {dense}"
            );
        }
    }

    /// A matrix that no diagonal pivot can start (`[[0, 1], [1, 0]]` to round-off) is
    /// factored by its eigenvalues; the capacitance matrix met in the TBM loiter-dash
    /// mission's mechanism design (two points of proportional curvature: its first and
    /// third rows opposite to 1e-10) is singular, refused, and the solve then forms the
    /// matrix.
    #[test]
    fn a_block_that_diagonal_pivots_cannot_start_is_factored_by_its_eigenvalues() {
        let swap = DMatrix::from_row_slice(2, 2, &[1e-14, 1.0, 1.0, -1e-14]);
        assert!(
            Ldl::new(&swap).is_none(),
            "diagonal pivots do not start this matrix"
        );
        let factor = Factor::new(&swap).expect("nonsingular");
        assert!(matches!(factor, Factor::Eigen(_)));
        assert_eq!(factor.positive(), 1);
        let identity = factor.solve(swap.clone());
        assert!((&identity - DMatrix::<f64>::identity(2, 2)).amax() <= 1e-12);
        #[rustfmt::skip]
        let k = DMatrix::from_row_slice(7, 7, &[
            -97.94299585357066, 0.43516858255071145, 97.94299583014721, -0.5633680868158331,
                24.07872849637535, 0.7504886075763322, 0.13019649927788288,
            0.43516858255071134, 0.002627105940252982, -0.4351685824455386, 0.002543588673999142,
                -0.10811505852020126, -0.031310375907203356, -0.023309573960727997,
            97.94299583014723, -0.43516858244553863, -97.94299584563512, 0.5633680869079496,
                15.92127148302952, -0.7504886130825861, -0.13019650118834608,
            -0.5633680868158331, 0.002543588673999142, 0.5633680869079496, 0.002520637658388224,
                -0.0946937186781227, -0.009229669386904678, -0.008946381891385151,
            24.07872849637535, -0.10811505852020126, 15.921271483029521, -0.0946937186781227,
                21.274904719741706, 5.6603102493532305, 1.9639079781378082,
            0.750488607576332, -0.03131037590720335, -0.7504886130825861, -0.009229669386904678,
                5.6603102493532305, -5.0239963604963105, 5.380909572264845,
            0.13019649927788254, -0.023309573960727997, -0.13019650118834597, -0.008946381891385153,
                1.9639079781378082, 5.380909572264845, -5.091785428246582,
        ]);
        assert!(Ldl::new(&k).is_none() && Factor::new(&k).is_none());
    }

    /// An indefinite matrix is refused by both routes: the inertia test agrees with the
    /// Cholesky factor.
    #[test]
    fn an_indefinite_matrix_is_refused() {
        let mut m = example(false, 1.0);
        // A large negative rank-one part: C^-1 = diag(-1/50, 1/1) in the basis (1, e).
        m.u = DMatrix::from_fn(12, 2, |i, j| [1.0, m.diagonal[i]][j]);
        m.c_inverse = DMatrix::from_row_slice(2, 2, &[-1.0 / 50.0, 0.0, 0.0, 1.0]);
        assert!(m.dense().unwrap().cholesky().is_none());
        let rhs = DMatrix::from_element(12, 1, 1.0);
        assert!(m.woodbury(&rhs).is_none());
        assert!(m.solve_positive(&rhs).is_none());
    }
}
