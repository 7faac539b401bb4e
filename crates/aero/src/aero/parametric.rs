//! XROTOR 7.55's parametric section model (subroutine CLCDCM of Drela and Youngren's
//! XROTOR, restated in `docs/model.md` §4b): Prandtl-Glauert lift with a smooth stall
//! limiter and Mach-reduced stall bounds, a quadratic profile drag scaled with the
//! Reynolds number, post-stall drag and compressibility drag.
//!
//! The lift is a function of the linear lift `t = CLA = a PG (alpha - alpha_0)`. The
//! limiter makes `Cl(t)` strictly increasing (its slope never falls below
//! `lift_slope_stall / lift_slope > 0`), so each `Cl` has exactly one angle of attack:
//! the optimiser, which works in `Cl`, recovers `t` by a safeguarded Newton solve.

use super::section::DragValue;
use crate::numerics::{self, Bracket};
pub use crate::propeller::ParametricSection;

/// XROTOR's hard-wired constants CDMFACTOR and CLMFACTOR (MEXP = 3, CDMDD = 0.002 and
/// CDMSTALL = 0.1 enter through the cube and the two margins below).
const CDM_FACTOR: f64 = 10.0;
const CLM_FACTOR: f64 = 0.25;
/// `(CDMSTALL/CDMFACTOR)^(1/MEXP)` and `(CDMDD/CDMFACTOR)^(1/MEXP)`: the Mach margins of the
/// stall bounds and of the compressibility drag (cube roots of 0.01 and 0.0002).
const DM_STALL: f64 = 0.215_443_469_003_188_4;
const DM_DD: f64 = 0.058_480_354_764_257_32;
/// XROTOR limits `M^2` to 0.99 in the Prandtl-Glauert factor.
const MACH2_LIMIT: f64 = 0.99;

/// XROTOR's Mach reach of the stall bounds about the lift of minimum drag,
/// `(MCRIT + DMSTALL - M)/CLMFACTOR`: `CLMAX' = min(CLMAX, max(0, reach) + CLDMIN)` and
/// `CLMIN' = max(CLMIN, min(0, -reach) + CLDMIN)` (`docs/model.md` §4b), for the parametric
/// sections and the tabulated ones alike (§4c).
pub fn stall_reach(mach_crit: f64, mach: f64) -> f64 {
    (mach_crit + DM_STALL - mach) / CLM_FACTOR
}

/// A parametric section at one Mach and Reynolds number, ready to evaluate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParametricPolar {
    pub section: ParametricSection,
    /// Section Mach number used by the stall bounds and the compressibility drag (0 when
    /// compressibility is off).
    pub mach: f64,
    /// Prandtl-Glauert factor `1/sqrt(1 - M^2)` (1 when compressibility is off).
    pub pg: f64,
    /// Profile-drag Reynolds factor `(Re/Re_ref)^exp` (1 for Re <= 0).
    pub reynolds_factor: f64,
    /// Mach-reduced stall bounds `CLMAX'`, `CLMIN'`.
    pub cl_max_eff: f64,
    pub cl_min_eff: f64,
    /// Whether the section has drag at all (`false`: the inviscid reference).
    pub viscous: bool,
}

/// Lift and its first two derivatives in the linear lift `t`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Lift {
    cl: f64,
    /// `dCl/dt`.
    d1: f64,
    /// `d2Cl/dt2`.
    d2: f64,
    /// The limiter `CLLIM` and its first two derivatives in `t`.
    lim: f64,
    lim_t: f64,
    lim_tt: f64,
}

impl ParametricSection {
    /// The section at Mach `mach` and Reynolds number `reynolds`; `compressible = false`
    /// drops the Prandtl-Glauert factor, the Mach reduction of the stall bounds and the
    /// compressibility drag.
    pub fn at(&self, mach: f64, reynolds: f64, compressible: bool) -> ParametricPolar {
        let m = if compressible { mach } else { 0.0 };
        let pg = 1.0 / (1.0 - (m * m).min(MACH2_LIMIT)).sqrt();
        let reach = stall_reach(self.mach_crit, m);
        let reynolds_factor = if reynolds > 0.0 {
            (reynolds / self.reynolds_ref).powf(self.reynolds_exponent)
        } else {
            1.0
        };
        ParametricPolar {
            section: *self,
            mach: m,
            pg,
            reynolds_factor,
            cl_max_eff: self.cl_max.min(reach.max(0.0) + self.cl_at_min_drag),
            cl_min_eff: self.cl_min.max((-reach).min(0.0) + self.cl_at_min_drag),
            viscous: true,
        }
    }
}

impl ParametricPolar {
    fn lift_at_linear(&self, t: f64) -> Lift {
        let s = &self.section;
        let w = s.stall_width;
        let ecmax = ((t - self.cl_max_eff) / w).min(200.0).exp();
        let ecmin = ((self.cl_min_eff - t) / w).min(200.0).exp();
        let lim = w * ((1.0 + ecmax) / (1.0 + ecmin)).ln();
        let (smax, smin) = (ecmax / (1.0 + ecmax), ecmin / (1.0 + ecmin));
        let lim_t = smax + smin;
        let lim_tt = (smax * (1.0 - smax) - smin * (1.0 - smin)) / w;
        let k = 1.0 - s.lift_slope_stall / s.lift_slope;
        Lift {
            cl: t - k * lim,
            d1: 1.0 - k * lim_t,
            d2: -k * lim_tt,
            lim,
            lim_t,
            lim_tt,
        }
    }

    /// `da/dt`: the linear lift per radian of angle of attack.
    fn linear_slope(&self) -> f64 {
        self.section.lift_slope * self.pg
    }

    /// Lift coefficient and `dCl/dalpha` at angle of attack `alpha` [rad].
    pub fn lift(&self, alpha: f64) -> (f64, f64) {
        let t = self.linear_slope() * (alpha - self.section.zero_lift_angle);
        let l = self.lift_at_linear(t);
        (l.cl, l.d1 * self.linear_slope())
    }

    /// The linear lift `t` at which the lift coefficient is `cl` (Newton inside a bracket:
    /// `Cl(t)` is strictly increasing with slope between `lift_slope_stall/lift_slope` and 1).
    fn linear_at_lift(&self, cl: f64) -> f64 {
        let f = |t: f64| self.lift_at_linear(t).cl - cl;
        // Cl(t) lies within the limiter's reach of t: |Cl - t| <= k |lim|, so start at cl
        // and widen until the sign changes.
        let (mut lo, mut hi) = (cl - 1.0, cl + 1.0);
        let mut width = 1.0;
        while f(lo) > 0.0 && width < 1e6 {
            width *= 4.0;
            lo = cl - width;
        }
        width = 1.0;
        while f(hi) < 0.0 && width < 1e6 {
            width *= 4.0;
            hi = cl + width;
        }
        let bracket = Bracket {
            a: lo,
            fa: f(lo),
            b: hi,
            fb: f(hi),
        };
        numerics::safeguarded_newton(
            |t| {
                let l = self.lift_at_linear(t);
                (l.cl - cl, l.d1)
            },
            bracket,
            Some(cl),
            1e-14,
        )
    }

    /// The angle of attack [rad] at which the lift coefficient is `cl`.
    pub fn alpha_at_lift(&self, cl: f64) -> f64 {
        self.linear_at_lift(cl) / self.linear_slope() + self.section.zero_lift_angle
    }

    /// `dCl/dalpha` at lift coefficient `cl`.
    pub fn slope_at_lift(&self, cl: f64) -> f64 {
        self.lift_at_linear(self.linear_at_lift(cl)).d1 * self.linear_slope()
    }

    /// Whether the section is stalled at `cl` (beyond the Mach-reduced bounds).
    pub fn is_stalled(&self, cl: f64) -> bool {
        cl > self.cl_max_eff || cl < self.cl_min_eff
    }

    /// The compressibility drag alone at lift coefficient `cl`, with the effective critical
    /// Mach number it rises from: `(M_crit,eff, 10 (M - M_crit,eff)^3)` above it (as in
    /// [`ParametricPolar::drag`]), `None` below.
    pub fn compressibility_drag(&self, cl: f64) -> Option<(f64, f64)> {
        let s = &self.section;
        let crit = s.mach_crit - CLM_FACTOR * (cl - s.cl_at_min_drag).abs() - DM_DD;
        let u = self.mach - crit;
        (self.viscous && self.mach > 0.0 && u > 0.0).then_some((crit, CDM_FACTOR * u * u * u))
    }

    /// `Cd`, `dCd/dCl` and `d2Cd/dCl2` at lift coefficient `cl`: profile drag scaled with
    /// the Reynolds number, post-stall drag `2 ((1 - f) CLLIM/(PG a))^2` and
    /// compressibility drag `10 (M - M_crit,eff)^3` above
    /// `M_crit,eff = MCRIT - 0.25 |Cl - CLDMIN| - 0.0585`.
    pub fn drag(&self, cl: f64) -> DragValue {
        if !self.viscous {
            return DragValue::ZERO;
        }
        let s = &self.section;
        let t = self.linear_at_lift(cl);
        let l = self.lift_at_linear(t);
        // Every term as a function of t, then to Cl by the chain rule.
        let r = self.reynolds_factor;
        let d = cl - s.cl_at_min_drag;
        let (mut cd, mut cd_t, mut cd_tt) = (
            (s.cd_min + s.drag_curvature * d * d) * r,
            2.0 * s.drag_curvature * d * l.d1 * r,
            2.0 * s.drag_curvature * (l.d1 * l.d1 + d * l.d2) * r,
        );
        let k = (1.0 - s.lift_slope_stall / s.lift_slope) / (self.pg * s.lift_slope);
        let k2 = k * k;
        cd += 2.0 * k2 * l.lim * l.lim;
        cd_t += 4.0 * k2 * l.lim * l.lim_t;
        cd_tt += 4.0 * k2 * (l.lim_t * l.lim_t + l.lim * l.lim_tt);
        let u = self.mach - (s.mach_crit - CLM_FACTOR * d.abs() - DM_DD);
        if self.mach > 0.0 && u > 0.0 {
            let sign = d.signum();
            let (u_t, u_tt) = (CLM_FACTOR * sign * l.d1, CLM_FACTOR * sign * l.d2);
            cd += CDM_FACTOR * u * u * u;
            cd_t += 3.0 * CDM_FACTOR * u * u * u_t;
            cd_tt += CDM_FACTOR * (6.0 * u * u_t * u_t + 3.0 * u * u * u_tt);
        }
        let slope = cd_t / l.d1;
        DragValue {
            cd,
            slope,
            curvature: (cd_tt - slope * l.d2) / (l.d1 * l.d1),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// XROTOR's aero set 1 (the data of `data/xrotor/`).
    fn aero_set_1() -> ParametricSection {
        ParametricSection::default()
    }

    #[test]
    fn mach_margins_are_the_cube_roots() {
        const M_EXP: f64 = 3.0;
        const CDM_DD: f64 = 0.002;
        const CDM_STALL: f64 = 0.1;
        assert!((DM_STALL - (CDM_STALL / CDM_FACTOR).powf(1.0 / M_EXP)).abs() < 1e-16);
        assert!((DM_DD - (CDM_DD / CDM_FACTOR).powf(1.0 / M_EXP)).abs() < 1e-16);
    }

    #[test]
    fn attached_lift_is_prandtl_glauert_and_inverts() {
        let p = aero_set_1().at(0.5, 1e6, true);
        let pg = 1.0 / (0.75f64).sqrt();
        let (cl, slope) = p.lift(0.0);
        // Between the stall bounds the limiter is small (e^-7.4 from CLMIN' = -0.5 at
        // t = 0.24): Cl = 6 PG (0 + 2 deg) to 1e-4, the slope to 0.1%.
        assert!((cl - 6.0 * pg * 2f64.to_radians()).abs() < 1e-4);
        assert!((slope - 6.0 * pg).abs() < 1e-3 * 6.0 * pg);
        for cl in [-0.8, -0.2, 0.3, 1.0, 1.4, 2.0] {
            let a = p.alpha_at_lift(cl);
            assert!((p.lift(a).0 - cl).abs() < 1e-12, "{cl}");
        }
    }

    #[test]
    fn drag_derivatives_match_finite_differences() {
        let p = aero_set_1().at(0.7, 4e5, true);
        let h = 1e-5;
        for cl in [-0.4, 0.1, 0.6, 1.1, 1.35] {
            let d = p.drag(cl);
            let (up, down) = (p.drag(cl + h), p.drag(cl - h));
            let fd1 = (up.cd - down.cd) / (2.0 * h);
            let fd2 = (up.cd - 2.0 * d.cd + down.cd) / (h * h);
            assert!(
                (d.slope - fd1).abs() < 1e-6 * (1.0 + fd1.abs()),
                "{cl}: {} {fd1}",
                d.slope
            );
            assert!(
                (d.curvature - fd2).abs() < 1e-3 * (1.0 + fd2.abs()),
                "{cl}: {} {fd2}",
                d.curvature
            );
        }
    }
}
