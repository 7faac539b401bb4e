//! Small numerical building blocks shared by the solvers: quadrature, bracketing and
//! bracketed root finding (nothing here allocates except the quadrature rule), and
//! symmetric systems of a diagonal plus low rank (`low_rank`).

pub mod anderson;
pub mod low_rank;

use std::num::NonZeroUsize;

/// The sine's Taylor coefficients `-1/3!, 1/5!, ..`: `sin a / a = 1 - a^2/3! + a^4/5! - ..`.
const SIN_SERIES: [f64; 7] = [
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5040.0,
    1.0 / 362_880.0,
    -1.0 / 39_916_800.0,
    1.0 / 6_227_020_800.0,
    -1.0 / 1_307_674_368_000.0,
];
/// The cosine's, `-1/2!, 1/4!, ..`: `cos a = 1 - a^2/2! + a^4/4! - ..`.
const COS_SERIES: [f64; 8] = [
    -0.5,
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40_320.0,
    -1.0 / 3_628_800.0,
    1.0 / 479_001_600.0,
    -1.0 / 87_178_291_200.0,
    1.0 / 20_922_789_888_000.0,
];
/// Largest angle [rad] of [`small_angle_sin_cos`]'s short series, and of its long one.
const SHORT_REACH: f64 = 0.25;
const SERIES_REACH: f64 = 0.5;

/// `(sin a, cos a)` for `|a| <= 0.5` by their Taylor series in Horner's form in `a^2`
/// (multiplications and additions only), `None` beyond. For `|a| <= 0.25` the series end
/// at the `a^11` and `a^12` terms, else at `a^15` and `a^16`: the first term left out is
/// below 1e-17 of the sine and 5e-20 of the cosine, so the values are the library's to
/// a few units of the last digit. Used for the helix angle `phi0 + a` of a station, whose
/// induced angle `a` is small (`aero::strip::Station::helix_sin_cos`).
#[inline]
pub fn small_angle_sin_cos(a: f64) -> Option<(f64, f64)> {
    let z = a * a;
    let horner = |c: &[f64]| c.iter().rev().fold(0.0, |acc, c| (acc + c) * z) + 1.0;
    if a.abs() <= SHORT_REACH {
        Some((a * horner(&SIN_SERIES[..5]), horner(&COS_SERIES[..6])))
    } else if a.abs() <= SERIES_REACH {
        Some((a * horner(&SIN_SERIES), horner(&COS_SERIES)))
    } else {
        None
    }
}

/// Gauss-Legendre nodes and weights on `[a, b]`, increasing nodes (Bogaert's method via
/// the `gauss-quad` crate). The rule has no node at either end, which suits the
/// `sqrt(1 - x)` behaviour of the circulation at the tip (`docs/model.md` §5).
/// The rule on `[-1, 1]` is computed once per `n` (every strip model of a flight uses the
/// same one).
pub fn gauss_legendre(n: usize, a: f64, b: f64) -> (Vec<f64>, Vec<f64>) {
    static RULES: crate::memo::Memo<usize, Vec<(f64, f64)>> = crate::memo::Memo::new(None);
    let pairs = RULES.get_or_make(n.max(1), || {
        let n = NonZeroUsize::new(n.max(1)).expect("n >= 1");
        let rule = gauss_quad::legendre::GaussLegendre::new(n);
        let mut pairs: Vec<(f64, f64)> = rule.as_node_weight_pairs().to_vec();
        pairs.sort_by(|p, q| p.0.total_cmp(&q.0));
        pairs
    });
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
/// direction of `step`, up to the step's resolution. `f` is called at the grid points
/// `start + k step`, `k = 1, 2, ...`, in that order (callers may cache by `k`).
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
    f: impl FnMut(f64) -> (f64, f64),
    bracket: Bracket,
    guess: Option<f64>,
    tol: f64,
) -> f64 {
    safeguarded_newton_until(f, bracket, guess, tol, tol)
}

/// [`safeguarded_newton`] that also stops after a Newton step below `newton_tol` without
/// evaluating `f` at its end: near a simple root Newton's error after a step `dx` is
/// `|f''/(2 f')| dx^2` (Press et al. §9.4), so a Newton step of `1e-6` leaves an error of
/// order `1e-12` where `f''/f'` is of order 1, and the evaluation that would confirm it is
/// saved. A bisection step still has to fall below `tol`.
pub fn safeguarded_newton_until(
    mut f: impl FnMut(f64) -> (f64, f64),
    bracket: Bracket,
    guess: Option<f64>,
    tol: f64,
    newton_tol: f64,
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
        let newton = !(newton_leaves || too_slow || dfx == 0.0);
        if newton {
            dx = fx / dfx;
            x -= dx;
        } else {
            dx = 0.5 * (hi - lo);
            x = lo + dx;
        }
        if dx.abs() < tol || (newton && dx.abs() < newton_tol) {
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

/// The maximum of `f` on `[a, b]` by golden-section search, `iterations` steps (the
/// interval shrinks by 0.618 per step): `(x, f(x))` of the best point evaluated. For a
/// function unimodal on the interval this is its maximum to the final interval's width.
pub fn golden_maximum(
    mut f: impl FnMut(f64) -> f64,
    a: f64,
    b: f64,
    iterations: usize,
) -> (f64, f64) {
    let ratio = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (a, b);
    let mut best = (f64::NAN, f64::NEG_INFINITY);
    let mut at = |x: f64| {
        let v = f(x);
        if v > best.1 {
            best = (x, v);
        }
        v
    };
    let (mut c, mut d) = (b - ratio * (b - a), a + ratio * (b - a));
    let (mut fc, mut fd) = (at(c), at(d));
    for _ in 0..iterations {
        if fc >= fd {
            (b, d, fd) = (d, c, fc);
            c = b - ratio * (b - a);
            fc = at(c);
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + ratio * (b - a);
            fd = at(d);
        }
    }
    best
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

    /// Stopping after a Newton step below 1e-6 leaves an error of order that step squared
    /// (here `|f''/(2 f')|` is below 0.5), and saves the evaluations that would confirm it.
    #[test]
    fn newton_stops_after_a_small_newton_step() {
        let f = |x: f64| (x.cos() - x, -x.sin() - 1.0);
        let br = first_sign_change(|x| f(x).0, 0.0, 1.0, 0.1, 3.0).unwrap();
        let count = |newton_tol: f64| {
            let mut n = 0;
            let root = safeguarded_newton_until(
                |x| {
                    n += 1;
                    f(x)
                },
                br,
                Some(0.7),
                1e-14,
                newton_tol,
            );
            (root, n)
        };
        let ((strict, n_strict), (loose, n_loose)) = (count(1e-14), count(1e-6));
        assert!((loose - strict).abs() < 1e-12, "{loose} against {strict}");
        assert!(
            n_loose < n_strict,
            "{n_loose} evaluations against {n_strict}"
        );
    }
}

/// Slopes of the monotone piecewise-cubic Hermite interpolant of `(x, y)` (Fritsch and
/// Carlson 1980, with the three-point end slopes of Fritsch and Butland): C1, no overshoot
/// where the data are monotone. `x` strictly increasing, at least two points.
pub fn pchip_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let d: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    if n == 2 {
        return vec![d[0], d[0]];
    }
    let mut m = vec![0.0; n];
    for i in 1..n - 1 {
        if d[i - 1] * d[i] > 0.0 {
            let (w1, w2) = (2.0 * h[i] + h[i - 1], h[i] + 2.0 * h[i - 1]);
            m[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i]);
        }
    }
    let end = |h0: f64, h1: f64, d0: f64, d1: f64| {
        let s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
        if s * d0 <= 0.0 {
            0.0
        } else if d0 * d1 <= 0.0 && s.abs() > 3.0 * d0.abs() {
            3.0 * d0
        } else {
            s
        }
    };
    m[0] = end(h[0], h[1], d[0], d[1]);
    m[n - 1] = end(h[n - 2], h[n - 3], d[n - 2], d[n - 3]);
    m
}

/// The cubic Hermite interpolant of `(x, y)` with slopes `m` at `at` (within `x`'s range):
/// its value and first two derivatives.
pub fn hermite(x: &[f64], y: &[f64], m: &[f64], at: f64) -> (f64, f64, f64) {
    let i = match x.partition_point(|&v| v <= at) {
        0 => 0,
        k if k >= x.len() => x.len() - 2,
        k => k - 1,
    };
    let h = x[i + 1] - x[i];
    let t = (at - x[i]) / h;
    let (t2, t3) = (t * t, t * t * t);
    let (y0, y1, m0, m1) = (y[i], y[i + 1], m[i] * h, m[i + 1] * h);
    let v = (2.0 * t3 - 3.0 * t2 + 1.0) * y0
        + (t3 - 2.0 * t2 + t) * m0
        + (-2.0 * t3 + 3.0 * t2) * y1
        + (t3 - t2) * m1;
    let d1 = (6.0 * t2 - 6.0 * t) * y0
        + (3.0 * t2 - 4.0 * t + 1.0) * m0
        + (-6.0 * t2 + 6.0 * t) * y1
        + (3.0 * t2 - 2.0 * t) * m1;
    let d2 = (12.0 * t - 6.0) * y0
        + (6.0 * t - 4.0) * m0
        + (-12.0 * t + 6.0) * y1
        + (6.0 * t - 2.0) * m1;
    (v, d1 / h, d2 / (h * h))
}

#[cfg(test)]
mod pchip_tests {
    use super::*;

    #[test]
    fn pchip_interpolates_is_monotone_and_reproduces_lines() {
        let x = [0.0, 1.0, 2.0, 3.0, 4.0];
        let y = [0.0, 0.1, 0.9, 1.0, 1.0];
        let m = pchip_slopes(&x, &y);
        let mut last = f64::NEG_INFINITY;
        for k in 0..=400 {
            let at = 4.0 * f64::from(k) / 400.0;
            let (v, d1, _) = hermite(&x, &y, &m, at);
            assert!(v >= last - 1e-15 && d1 >= -1e-12, "overshoot at {at}");
            last = v;
        }
        for (i, &xi) in x.iter().enumerate() {
            assert!((hermite(&x, &y, &m, xi).0 - y[i]).abs() < 1e-15);
        }
        // A straight line is reproduced exactly, with its slope.
        let y: Vec<f64> = x.iter().map(|v| 2.0 * v + 1.0).collect();
        let m = pchip_slopes(&x, &y);
        let (v, d1, d2) = hermite(&x, &y, &m, 2.7);
        assert!((v - 6.4).abs() < 1e-14 && (d1 - 2.0).abs() < 1e-14 && d2.abs() < 1e-12);
    }
}
