//! Small numerical building blocks shared by the solvers: quadrature, bracketing and
//! bracketed root finding. Nothing here allocates except the quadrature rule.

use std::num::NonZeroUsize;

/// Gauss-Legendre nodes and weights on `[a, b]`, increasing nodes (Bogaert's method via
/// the `gauss-quad` crate). The rule has no node at either end, which suits the
/// `sqrt(1 - x)` behaviour of the circulation at the tip (`docs/model.md` §5).
pub fn gauss_legendre(n: usize, a: f64, b: f64) -> (Vec<f64>, Vec<f64>) {
    let n = NonZeroUsize::new(n.max(1)).expect("n >= 1");
    let rule = gauss_quad::legendre::GaussLegendre::new(n);
    let mut pairs: Vec<(f64, f64)> = rule.as_node_weight_pairs().to_vec();
    pairs.sort_by(|p, q| p.0.total_cmp(&q.0));
    let half = 0.5 * (b - a);
    let mid = 0.5 * (b + a);
    pairs
        .iter()
        .map(|&(t, w)| (mid + half * t, half * w))
        .unzip()
}

/// A bracket `[a, b]` with `f(a)` and `f(b)` of opposite signs (or one of them zero).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bracket {
    pub a: f64,
    pub fa: f64,
    pub b: f64,
    pub fb: f64,
}

/// Steps from `start` by `step` (either sign) until `f` changes sign, at most until
/// `|x - start| = reach` (the last step is shortened to end there). Returns the first bracket found: the root nearest `start` in the
/// direction of `step`, up to the step's resolution.
pub fn first_sign_change(
    mut f: impl FnMut(f64) -> f64,
    start: f64,
    f_start: f64,
    step: f64,
    reach: f64,
) -> Option<Bracket> {
    let (mut a, mut fa) = (start, f_start);
    let steps = (reach / step.abs()).ceil() as usize;
    for k in 1..=steps {
        let b = start + (step * k as f64).clamp(-reach, reach);
        let fb = f(b);
        if !fb.is_finite() {
            return None;
        }
        if fb == 0.0 || (fa > 0.0) != (fb > 0.0) {
            return Some(Bracket { a, fa, b, fb });
        }
        (a, fa) = (b, fb);
    }
    None
}

/// Newton's method safeguarded by bisection inside a bracket ("rtsafe", Press et al.,
/// Numerical Recipes §9.4): a Newton step that would leave the bracket, or that shrinks
/// it too slowly, is replaced by bisection, so convergence is guaranteed and quadratic
/// near the root. `f` returns the function and its derivative. Converges when the step
/// falls below `tol` (absolute).
pub fn safeguarded_newton(
    mut f: impl FnMut(f64) -> (f64, f64),
    bracket: Bracket,
    guess: Option<f64>,
    tol: f64,
) -> f64 {
    let Bracket { a, fa, b, fb } = bracket;
    if fa == 0.0 {
        return a;
    }
    if fb == 0.0 {
        return b;
    }
    // Orient so that f(lo) < 0 < f(hi).
    let (mut lo, mut hi) = if fa < 0.0 { (a, b) } else { (b, a) };
    let mut x = guess
        .filter(|g| (g - a) * (g - b) < 0.0)
        .unwrap_or(0.5 * (a + b));
    let mut dx_old = (b - a).abs();
    let mut dx = dx_old;
    let (mut fx, mut dfx) = f(x);
    for _ in 0..100 {
        let newton_leaves = ((x - hi) * dfx - fx) * ((x - lo) * dfx - fx) > 0.0;
        let too_slow = (2.0 * fx).abs() > (dx_old * dfx).abs();
        dx_old = dx;
        if newton_leaves || too_slow || dfx == 0.0 {
            dx = 0.5 * (hi - lo);
            x = lo + dx;
        } else {
            dx = fx / dfx;
            x -= dx;
        }
        if dx.abs() < tol {
            return x;
        }
        (fx, dfx) = f(x);
        if fx == 0.0 {
            return x;
        }
        if fx < 0.0 {
            lo = x;
        } else {
            hi = x;
        }
    }
    x
}

/// Brent's method (the `roots` crate) on a bracket, to absolute tolerance `tol`.
pub fn brent(f: impl Fn(f64) -> f64, bracket: Bracket, tol: f64) -> Option<f64> {
    if bracket.fa == 0.0 {
        return Some(bracket.a);
    }
    if bracket.fb == 0.0 {
        return Some(bracket.b);
    }
    let mut convergency = roots::SimpleConvergency {
        eps: tol,
        max_iter: 200,
    };
    roots::find_root_brent(bracket.a, bracket.b, &f, &mut convergency).ok()
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn gauss_legendre_integrates_polynomials_exactly() {
        let (x, w) = gauss_legendre(5, 0.2, 1.0);
        // 2n - 1 = 9: the integral of x^9 from 0.2 to 1 is (1 - 0.2^10)/10.
        let integral: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(9)).sum();
        assert_relative_eq!(
            integral,
            (1.0 - 0.2f64.powi(10)) / 10.0,
            max_relative = 1e-14
        );
        assert!(x.windows(2).all(|p| p[0] < p[1]));
        assert!(x[0] > 0.2 && x[4] < 1.0);
    }

    #[test]
    fn newton_and_brent_find_the_bracketed_root() {
        let f = |x: f64| x.cos() - x;
        let br = first_sign_change(f, 0.0, 1.0, 0.1, 3.0).unwrap();
        let r1 = safeguarded_newton(|x| (x.cos() - x, -x.sin() - 1.0), br, None, 1e-14);
        let r2 = brent(f, br, 1e-14).unwrap();
        // Dottie number.
        assert_relative_eq!(r1, 0.739_085_133_215_160_6, max_relative = 1e-13);
        assert_relative_eq!(r2, 0.739_085_133_215_160_6, max_relative = 1e-12);
        assert!(first_sign_change(|x| x * x + 1.0, 0.0, 1.0, 0.1, 3.0).is_none());
    }
}
