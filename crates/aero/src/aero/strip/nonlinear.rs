//! The lift of a nonlinear section (parametric or tabulated), or of any section in the
//! displaced wake, set at a blade angle: the root of
//! `F(alpha) = alpha_i(Cl(alpha)) + alpha - (beta - phi0)` (`docs/model.md` §4b, §4c, §4d;
//! `alpha_i = b Cl` for the light model).

use super::Station;
use crate::aero::table::TablePolar;
use crate::numerics::{self, Bracket};

impl Station {
    /// The lift of a parametric or tabulated section at `beta` (kept out of the paper's
    /// hot path).
    #[cold]
    #[inline(never)]
    pub(super) fn section_lift_at_blade_angle(&self, beta: f64) -> f64 {
        if let Some(p) = &self.parametric {
            return self.nonlinear_lift(&|a| p.lift(a), beta).0;
        }
        match &self.table {
            Some(t) => self.table_lift(t, beta).0,
            None => self.linear_lift_displaced(beta),
        }
    }

    /// A table's lift at `beta`: the root of `F(alpha) = b Cl(alpha) + alpha - (beta - phi0)`
    /// on the attached branch, where `F` rises; in stall (where a table's lift may fall and
    /// `F` have several roots) the root reached by stepping out from the attached branch,
    /// the one continuous with it.
    pub(super) fn table_lift(&self, t: &TablePolar, beta: f64) -> (f64, f64) {
        let target = beta - self.advance_angle;
        let f = |alpha: f64| {
            let (cl, slope) = t.lift(alpha);
            let (angle, per_lift) = self.induced_angle_and_slope(cl);
            (angle + alpha - target, per_lift * slope + 1.0)
        };
        let (flo, fhi) = (f(t.alpha_lo).0, f(t.alpha_hi).0);
        let bracket = if flo <= 0.0 && fhi >= 0.0 {
            Some(Bracket {
                a: t.alpha_lo,
                fa: flo,
                b: t.alpha_hi,
                fb: fhi,
            })
        } else {
            let (start, f0, step) = if fhi < 0.0 {
                (t.alpha_hi, fhi, 0.01)
            } else {
                (t.alpha_lo, flo, -0.01)
            };
            let limit = 1.5 - start.abs().min(1.5);
            numerics::first_sign_change(|a| f(a).0, start, f0, step, limit.max(0.01)).map(|br| {
                if br.a < br.b {
                    br
                } else {
                    Bracket {
                        a: br.b,
                        fa: br.fb,
                        b: br.a,
                        fb: br.fa,
                    }
                }
            })
        };
        match bracket {
            Some(br) => {
                let alpha = numerics::safeguarded_newton(f, br, None, 1e-14);
                (t.lift(alpha).0, alpha)
            }
            None => (f64::NAN, f64::NAN),
        }
    }

    fn nonlinear_lift(&self, lift: &dyn Fn(f64) -> (f64, f64), beta: f64) -> (f64, f64) {
        let target = beta - self.advance_angle;
        let f = |alpha: f64| {
            let (cl, slope) = lift(alpha);
            let (angle, per_lift) = self.induced_angle_and_slope(cl);
            (angle + alpha - target, per_lift * slope + 1.0)
        };
        // At alpha = target the induced angle is zero; F rises with alpha, so step away
        // from there (0.1 rad, widening) until F changes sign.
        let f0 = f(target).0;
        let step = if f0 > 0.0 { -0.1 } else { 0.1 };
        let (mut a, mut fa) = (target, f0);
        let mut width = step;
        let mut bracket = None;
        for _ in 0..60 {
            let next = target + width;
            let fb = f(next).0;
            if (fa > 0.0) != (fb > 0.0) || fb == 0.0 {
                bracket = Some(if a < next {
                    Bracket { a, fa, b: next, fb }
                } else {
                    Bracket {
                        a: next,
                        fa: fb,
                        b: a,
                        fb: fa,
                    }
                });
                break;
            }
            (a, fa) = (next, fb);
            width *= 1.5;
        }
        let Some(bracket) = bracket else {
            return if f0 == 0.0 {
                (lift(target).0, target)
            } else {
                (f64::NAN, f64::NAN)
            };
        };
        let alpha = numerics::safeguarded_newton(f, bracket, None, 1e-14);
        (lift(alpha).0, alpha)
    }

    /// The paper's linear lift in the displaced wake at `beta`: the root of
    /// `F(Cl) = alpha_i(Cl) + Cl/a - (beta - phi0 - alpha_ZL)`, which rises with `Cl`. The
    /// light model's lift `Cl_l = a t/(1 + b a)` (`t` the right-hand side) bounds it: since
    /// `|asin(s)| >= |s|`, `F(Cl_l)` has the sign of `t` and `F(0) = -t`, so the root lies
    /// between 0 and `Cl_l`, where safeguarded Newton starts from `Cl_l`.
    fn linear_lift_displaced(&self, beta: f64) -> f64 {
        let a = self.lift_slope;
        let target = beta - self.advance_angle - self.zero_lift_angle;
        let light = a * target / (1.0 + self.induced_angle_per_lift * a);
        let f = |cl: f64| {
            let (angle, per_lift) = self.induced_angle_and_slope(cl);
            (angle + cl / a - target, per_lift + 1.0 / a)
        };
        if target == 0.0 {
            return 0.0;
        }
        let (f0, fl) = (f(0.0).0, f(light).0);
        let bracket = if light > 0.0 {
            Bracket {
                a: 0.0,
                fa: f0,
                b: light,
                fb: fl,
            }
        } else {
            Bracket {
                a: light,
                fa: fl,
                b: 0.0,
                fb: f0,
            }
        };
        if !(bracket.fa <= 0.0 && bracket.fb >= 0.0) {
            // Not bracketed (beyond the triangle's reach): the general search.
            let zero = self.zero_lift_angle;
            return self
                .nonlinear_lift(&|alpha| (a * (alpha - zero), a), beta)
                .0;
        }
        numerics::safeguarded_newton(f, bracket, Some(light), 1e-15)
    }

    /// `alpha_i` and `d alpha_i/dCl` at `cl` (`b Cl` and `b` for the light model).
    #[inline]
    fn induced_angle_and_slope(&self, cl: f64) -> (f64, f64) {
        match &self.displaced {
            None => (
                self.induced_angle_per_lift * cl,
                self.induced_angle_per_lift,
            ),
            Some(t) => {
                let i = t.at(cl);
                (i.angle, i.slope)
            }
        }
    }

    /// The section's lift and drag coefficients at angle of attack `alpha` [rad], as the
    /// engine uses them at this station (its Mach and Reynolds numbers).
    pub fn section_at_alpha(&self, alpha: f64) -> (f64, f64) {
        if let Some(t) = &self.table {
            let cl = t.lift(alpha).0;
            return (cl, self.table_drag(t, cl, alpha));
        }
        let cl = match &self.parametric {
            None => self.lift_slope * (alpha - self.zero_lift_angle),
            Some(p) => p.lift(alpha).0,
        };
        (cl, self.drag(cl).cd)
    }
}
