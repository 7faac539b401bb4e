//! One blade-element station at one condition: the constants of Eqs. 3, 6 and 8, the
//! linear lift coupling (§5) and the integrands with their lift derivatives (Eqs. 2, 5,
//! 25, 26).

use crate::aero::parametric::ParametricPolar;
use crate::aero::section::{DragPolar, DragValue};
use crate::aero::strip::wake::{Induced, Triangle};
use crate::aero::table::TablePolar;
use serde::Serialize;

mod build;

/// Per-station constants of the strip model at one condition.
#[derive(Debug, Clone, PartialEq)]
pub struct Station {
    /// `x = r/R`.
    pub x: f64,
    /// Quadrature weight (zero for a station evaluated off the rule, such as x = 0.75).
    pub quadrature_weight: f64,
    /// Advance helix angle `phi0` [rad] (set at construction: its sine and cosine are kept).
    pub advance_angle: f64,
    /// `tau = (sigma pi/8)(J^2 + pi^2 x^2)` (Eq. 3).
    pub tau: f64,
    /// `xi = pi x tau` (Eq. 6).
    pub xi: f64,
    /// `b = sigma / (8 x G0 sin(phi0))`: induced angle per unit lift coefficient (Eq. 8).
    pub induced_angle_per_lift: f64,
    /// `sigma / (8 x G0)`: the induced angle per lift times the wake's `sin(phi)`, which
    /// the displaced wake divides by its own helix's (finite at zero speed, where `b` is
    /// not).
    pub circulation_factor: f64,
    /// Compressible lift slope `Cl_alpha Kc` [1/rad].
    pub lift_slope: f64,
    /// Zero-lift angle [rad].
    pub zero_lift_angle: f64,
    /// Tip-loss factor `G0`.
    pub tip_loss: f64,
    /// Drag polar at the station's Mach number (the quartic model).
    pub polar: DragPolar,
    /// The parametric (XROTOR) section at the station's Mach and Reynolds numbers, when the
    /// propeller has one; it then replaces the linear lift and the quartic polar.
    pub parametric: Option<Box<ParametricPolar>>,
    /// Tabulated polars (XFOIL or CSV) at the station's Reynolds and Mach numbers, when
    /// the propeller has them; they then replace the linear lift and the quartic polar.
    pub table: Option<Box<TablePolar>>,
    /// Reynolds number `rho V0 c/mu` (V0 the helical speed, as for the Mach number).
    pub reynolds: f64,
    /// `(sin phi0, cos phi0)`, for the helix angle's (see `helix_sin_cos`).
    advance_sin_cos: (f64, f64),
    /// A drag coefficient added to the section's (a deflected camber flap's increment;
    /// 0 otherwise).
    pub extra_drag: f64,
    /// A drag coefficient proportional to the lift, `Cd = eps Cl`, in place of the
    /// section's polar (a chord design's fixed drag-lift ratio at its design lift,
    /// `optimize::chord`); `None` otherwise.
    pub drag_lift_ratio: Option<f64>,
    /// The displaced wake's velocity triangle (`aero::strip::wake`); `None` for the light
    /// model, whose induced angle is `b Cl` at the speed `V0`. With it,
    /// `induced_angle_per_lift` is its `b_w`.
    pub displaced: Option<Box<Triangle>>,
    /// Solidity `sigma = B c/(pi R)` at the station.
    pub solidity: f64,
}

/// Integrands and their lift derivatives at one lift coefficient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiftSensitivities {
    pub tc: f64,
    pub pc: f64,
    /// `dTc/dCl`.
    pub dtc: f64,
    /// `dPc/dCl`.
    pub dpc: f64,
    /// Helix angle `phi = phi0 + b Cl`.
    pub phi: f64,
    /// `sin phi`, `cos phi`.
    pub sin_phi: f64,
    pub cos_phi: f64,
    pub drag: DragValue,
}

/// The full state of a station at one lift coefficient (angles in radians).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StationState {
    pub x: f64,
    pub blade_angle: f64,
    pub angle_of_attack: f64,
    pub induced_angle: f64,
    pub helix_angle: f64,
    pub mach: f64,
    pub reynolds: f64,
    /// Beyond the section's stall bounds (parametric sections only).
    pub stalled: bool,
    /// At a stall bound, where the optimiser stops (parametric sections only).
    pub at_lift_bound: bool,
    pub tip_loss: f64,
    pub cl: f64,
    pub cd: f64,
    /// `dCT/dx = Tc`.
    pub dct_dx: f64,
    /// `dCP/dx = Pc`.
    pub dcp_dx: f64,
}

impl Station {
    /// Lift coefficient of the section set at blade angle `beta`: the linear coupling (§5)
    /// for the paper's section; for a parametric section the root of
    /// `F(alpha) = b Cl(alpha) + alpha - (beta - phi0)`, which is strictly increasing
    /// (`F' = b Cl' + 1 > 0`), so the root is unique and a bracketed Newton solve finds it.
    #[inline]
    pub fn lift_at_blade_angle(&self, beta: f64) -> f64 {
        if self.parametric.is_some() || self.table.is_some() || self.displaced.is_some() {
            return self.section_lift_at_blade_angle(beta);
        }
        let a = self.lift_slope;
        a * (beta - self.advance_angle - self.zero_lift_angle)
            / (1.0 + self.induced_angle_per_lift * a)
    }

    /// Lift and drag coefficients and the angle of attack of the section set at blade
    /// angle `beta`: as [`lift_at_blade_angle`](Self::lift_at_blade_angle), with the drag
    /// taken at the angle found, which, for a table in stall, is off the attached branch.
    pub fn lift_and_drag_at_blade_angle(&self, beta: f64) -> (f64, f64, f64) {
        if let Some(t) = &self.table {
            let (cl, alpha) = self.table_lift(t, beta);
            return (cl, self.table_drag(t, cl, alpha), alpha);
        }
        let cl = self.lift_at_blade_angle(beta);
        (cl, self.drag(cl).cd, self.alpha_at_lift(cl))
    }

    /// The angle of attack [rad] at lift coefficient `cl`.
    #[inline]
    pub fn alpha_at_lift(&self, cl: f64) -> f64 {
        match (&self.parametric, &self.table) {
            (Some(p), _) => p.alpha_at_lift(cl),
            (None, Some(t)) => t.alpha_at_lift(cl),
            (None, None) => self.zero_lift_angle + cl / self.lift_slope,
        }
    }

    /// Blade angle that gives lift coefficient `cl`: `beta = phi0 + alpha_i(Cl) + alpha(Cl)`
    /// (`alpha_i = b Cl` and `alpha = alpha_ZL + Cl/a` for the paper's section).
    #[inline]
    pub fn blade_angle_at_lift(&self, cl: f64) -> f64 {
        self.advance_angle + self.induced_angle(cl) + self.alpha_at_lift(cl)
    }

    /// The induced angle `alpha_i` [rad] at lift coefficient `cl`: `b Cl` (light), or
    /// `asin(b_w Cl)` (displaced).
    #[inline]
    pub fn induced_angle(&self, cl: f64) -> f64 {
        match &self.displaced {
            None => self.induced_angle_per_lift * cl,
            Some(t) => t.at(cl).angle,
        }
    }

    /// The induced angle, the speed ratio `(W/V0)^2` and their derivatives in `Cl`.
    #[inline]
    pub fn induced(&self, cl: f64) -> Induced {
        match &self.displaced {
            None => {
                let b = self.induced_angle_per_lift;
                Induced {
                    angle: b * cl,
                    slope: b,
                    curvature: 0.0,
                    g: 1.0,
                    dg: 0.0,
                    ddg: 0.0,
                }
            }
            Some(t) => t.at(cl),
        }
    }

    /// The lift coefficient at which the induced angle is `angle` (the inverse of
    /// [`induced_angle`](Self::induced_angle), clamped to the triangle's reach).
    #[inline]
    pub fn lift_at_induced_angle(&self, angle: f64) -> f64 {
        match &self.displaced {
            None => angle / self.induced_angle_per_lift,
            Some(t) => t.lift_at_induced_angle(angle),
        }
    }

    /// The section's drag and its derivatives in `Cl`.
    #[inline]
    pub fn drag(&self, cl: f64) -> DragValue {
        if let Some(eps) = self.drag_lift_ratio {
            return DragValue {
                cd: eps * cl + self.extra_drag,
                slope: eps,
                curvature: 0.0,
            };
        }
        self.polar_drag(cl)
    }

    /// A table section's drag at lift `cl` and angle of attack `alpha` (off the attached
    /// branch in stall), or the station's drag-lift ratio's; with a flap's increment.
    pub(super) fn table_drag(&self, t: &TablePolar, cl: f64, alpha: f64) -> f64 {
        self.extra_drag
            + match self.drag_lift_ratio {
                Some(eps) => eps * cl,
                None => t.drag_at_alpha(alpha),
            }
    }

    /// The section's own drag and its derivatives in `Cl` (its polar, with a flap's
    /// increment), whatever drag-lift ratio the station is given.
    #[inline]
    pub fn polar_drag(&self, cl: f64) -> DragValue {
        let mut d = if self.parametric.is_none() && self.table.is_none() {
            self.polar.eval(cl)
        } else {
            self.section_drag(cl)
        };
        d.cd += self.extra_drag;
        d
    }

    #[cold]
    #[inline(never)]
    fn section_drag(&self, cl: f64) -> DragValue {
        match (&self.parametric, &self.table) {
            (Some(p), _) => p.drag(cl),
            (None, Some(t)) => t.drag(cl),
            (None, None) => self.polar.eval(cl),
        }
    }

    /// The lift coefficients the optimiser may use: the Mach-reduced stall bounds of a
    /// parametric section; none for the paper's section (its search is bounded by
    /// `|Cl| < 3` and the helix angle).
    pub fn lift_bounds(&self) -> Option<(f64, f64)> {
        match (&self.parametric, &self.table) {
            (Some(p), _) => Some((p.cl_min_eff, p.cl_max_eff)),
            (None, Some(t)) => Some(t.bounds()),
            (None, None) => None,
        }
    }

    /// Whether `cl` is at one of the section's stall bounds (within 1e-12).
    pub fn is_at_lift_bound(&self, cl: f64) -> bool {
        self.lift_bounds()
            .is_some_and(|(lo, hi)| cl <= lo + 1e-12 || cl >= hi - 1e-12)
    }

    /// Whether the section is beyond its stall bounds at `cl` (parametric sections).
    pub fn is_stalled(&self, cl: f64) -> bool {
        self.parametric.as_ref().is_some_and(|p| p.is_stalled(cl))
    }

    /// Drops the section's drag (the inviscid reference).
    pub fn make_inviscid(&mut self, inviscid: bool) {
        if inviscid {
            self.extra_drag = 0.0;
        }
        self.polar.viscous = !inviscid;
        self.make_inviscid_sections(inviscid);
    }

    /// The parametric or tabulated section made inviscid (or viscous), as the quartic
    /// polar's `viscous` switch.
    fn make_inviscid_sections(&mut self, inviscid: bool) {
        if let Some(p) = &mut self.parametric {
            p.viscous = !inviscid;
        }
        if let Some(t) = &mut self.table {
            t.viscous = !inviscid;
        }
    }

    /// Thrust and power integrands `(Tc, Pc)` at lift coefficient `cl` (Eqs. 2, 5).
    #[inline]
    pub fn integrands(&self, cl: f64) -> (f64, f64) {
        self.integrands_with_drag(cl, self.drag(cl).cd)
    }

    /// `(sin phi, cos phi)` of the helix angle `phi = phi0 + a`, `a = b Cl` the induced
    /// angle: `sin(phi0 + a) = sin phi0 cos a + cos phi0 sin a` (and the cosine likewise)
    /// with `sin phi0`, `cos phi0` kept and `sin a`, `cos a` from their Taylor series
    /// (`numerics::small_angle_sin_cos`, `|a| <= 0.5`): the same values as
    /// `phi.sin_cos()` to a few units of the last digit, for a fraction of the library's
    /// cost (which was a third of a station evaluation). Beyond, the library's.
    #[inline]
    pub fn helix_sin_cos(&self, induced: f64) -> (f64, f64) {
        let Some((sin, cos)) = crate::numerics::small_angle_sin_cos(induced) else {
            return (self.advance_angle + induced).sin_cos();
        };
        let (s0, c0) = self.advance_sin_cos;
        (s0 * cos + c0 * sin, c0 * cos - s0 * sin)
    }

    /// `(Tc, Pc)` at lift coefficient `cl` with its drag coefficient `cd` already known.
    #[inline(always)]
    pub fn integrands_with_drag(&self, cl: f64, cd: f64) -> (f64, f64) {
        if let Some(t) = &self.displaced {
            return self.displaced_integrands(t, cl, cd);
        }
        let (s, c) = self.helix_sin_cos(self.induced_angle_per_lift * cl);
        (self.tau * (cl * c - cd * s), self.xi * (cl * s + cd * c))
    }

    /// [`integrands_with_drag`](Self::integrands_with_drag) in the displaced wake: scaled by
    /// `(W/V0)^2` at the helix angle `phi0 + alpha_i(Cl)` (kept out of the light path).
    #[cold]
    #[inline(never)]
    fn displaced_integrands(&self, t: &Triangle, cl: f64, cd: f64) -> (f64, f64) {
        let i = t.at(cl);
        let (s, c) = self.helix_sin_cos(i.angle);
        (
            self.tau * i.g * (cl * c - cd * s),
            self.xi * i.g * (cl * s + cd * c),
        )
    }

    /// The inviscid integrands `(Tc_i, Pc_i)` at `cl` (the section's drag left out), the
    /// loading whose efficiency sets the displaced wake's pitch, and `W/V0` there
    /// (`cos(eps)/cos(alpha_i - eps)` displaced, 1 light).
    pub fn inviscid_loading(&self, cl: f64) -> (f64, f64, f64) {
        let i = self.induced(cl);
        let (s, c) = self.helix_sin_cos(i.angle);
        (self.tau * i.g * cl * c, self.xi * i.g * cl * s, i.g.sqrt())
    }

    /// `dTc/dCl = tau [A cos phi - Q sin phi]` and `dPc/dCl = xi [A sin phi + Q cos phi]`
    /// with `A = 1 - b Cd`, `Q = b Cl + dCd/dCl` (Eqs. 25, 26 without the factor
    /// `dCl/dbeta`), and the drag's slope and curvature.
    #[inline]
    pub fn lift_sensitivities(&self, cl: f64) -> LiftSensitivities {
        if self.displaced.is_some() {
            return self.displaced_sensitivities(cl);
        }
        let b = self.induced_angle_per_lift;
        let drag = self.drag(cl);
        let phi = self.advance_angle + b * cl;
        let (s, c) = self.helix_sin_cos(b * cl);
        let a = 1.0 - b * drag.cd;
        let q = b * cl + drag.slope;
        LiftSensitivities {
            tc: self.tau * (cl * c - drag.cd * s),
            pc: self.xi * (cl * s + drag.cd * c),
            dtc: self.tau * (a * c - q * s),
            dpc: self.xi * (a * s + q * c),
            phi,
            sin_phi: s,
            cos_phi: c,
            drag,
        }
    }

    /// The displaced model's [`lift_sensitivities`](Self::lift_sensitivities): with
    /// `g = (W/V0)^2`, `u = Cl cos phi - Cd sin phi`, `v = Cl sin phi + Cd cos phi`,
    /// `Tc = tau g u`, `Pc = xi g v`, `dTc/dCl = tau (g u' + g' u)`, `dPc/dCl = xi (g v' + g' v)`,
    /// `u' = A cos phi - Q sin phi`, `v' = A sin phi + Q cos phi`, `A = 1 - alpha_i' Cd`,
    /// `Q = alpha_i' Cl + dCd/dCl` (`docs/model.md` §4d).
    #[cold]
    fn displaced_sensitivities(&self, cl: f64) -> LiftSensitivities {
        let i = self.induced(cl);
        let drag = self.drag(cl);
        let (s, c) = self.helix_sin_cos(i.angle);
        let a = 1.0 - i.slope * drag.cd;
        let q = i.slope * cl + drag.slope;
        let (u, v) = (cl * c - drag.cd * s, cl * s + drag.cd * c);
        let (du, dv) = (a * c - q * s, a * s + q * c);
        LiftSensitivities {
            tc: self.tau * i.g * u,
            pc: self.xi * i.g * v,
            dtc: self.tau * (i.g * du + i.dg * u),
            dpc: self.xi * (i.g * dv + i.dg * v),
            phi: self.advance_angle + i.angle,
            sin_phi: s,
            cos_phi: c,
            drag,
        }
    }

    /// `dCl/dbeta = a/(1 + alpha_i' a)` at lift coefficient `cl`, `a = dCl/dalpha` there (a
    /// constant for the paper's linear lift; `alpha_i' = b` for the light model).
    #[inline]
    pub fn lift_per_blade_angle(&self, cl: f64) -> f64 {
        let a = match (&self.parametric, &self.table) {
            (Some(p), _) => p.slope_at_lift(cl),
            (None, Some(t)) => t.slope_at_lift(cl),
            (None, None) => self.lift_slope,
        };
        match &self.displaced {
            None => a / (1.0 + self.induced_angle_per_lift * a),
            Some(t) => a / (1.0 + t.at(cl).slope * a),
        }
    }

    /// Everything about the station set at blade angle `beta` (also a table in stall).
    pub fn state_at_blade_angle(&self, beta: f64) -> StationState {
        if self.table.is_none() {
            return self.state(self.lift_at_blade_angle(beta));
        }
        let (cl, cd, alpha) = self.lift_and_drag_at_blade_angle(beta);
        self.state_with(cl, cd, alpha)
    }

    /// Everything about the station at lift coefficient `cl`.
    pub fn state(&self, cl: f64) -> StationState {
        self.state_with(cl, self.drag(cl).cd, self.alpha_at_lift(cl))
    }

    fn state_with(&self, cl: f64, cd: f64, alpha: f64) -> StationState {
        let induced = self.induced_angle(cl);
        let (dct_dx, dcp_dx) = self.integrands_with_drag(cl, cd);
        StationState {
            x: self.x,
            blade_angle: self.blade_angle_at_lift(cl),
            angle_of_attack: alpha,
            induced_angle: induced,
            helix_angle: self.advance_angle + induced,
            mach: self.polar.mach,
            reynolds: self.reynolds,
            stalled: self.is_stalled(cl)
                || self.table.as_ref().is_some_and(|t| t.is_stalled_at(alpha)),
            at_lift_bound: self.is_at_lift_bound(cl),
            tip_loss: self.tip_loss,
            cl,
            cd,
            dct_dx,
            dcp_dx,
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::aero::strip::beech_takeoff_model;

    #[test]
    fn lift_and_blade_angle_are_inverse() {
        let model = beech_takeoff_model();
        for s in &model.stations {
            for cl in [-0.5, 0.0, 0.3, 1.2] {
                let beta = s.blade_angle_at_lift(cl);
                assert!((s.lift_at_blade_angle(beta) - cl).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn lift_sensitivities_are_the_derivatives_of_the_integrands() {
        let model = beech_takeoff_model();
        let h = 1e-6;
        for s in &model.stations {
            for cl in [0.1, 0.5, 1.0] {
                let l = s.lift_sensitivities(cl);
                let (tp, pp) = s.integrands(cl + h);
                let (tm, pm) = s.integrands(cl - h);
                // Central differences: error ~ h^2 f''' + eps/h, far below 1e-6 of the scale.
                let scale = s.tau.max(s.xi);
                assert!((l.dtc - (tp - tm) / (2.0 * h)).abs() < 1e-6 * scale);
                assert!((l.dpc - (pp - pm) / (2.0 * h)).abs() < 1e-6 * scale);
                assert_eq!((l.tc, l.pc), s.integrands(cl));
            }
        }
    }

    #[test]
    fn state_is_consistent_with_the_angles() {
        let model = beech_takeoff_model();
        let s = &model.stations[10];
        let st = s.state(0.4);
        // Eqs. 14, 15: phi = phi0 + alpha_i, beta = phi + alpha.
        assert!((st.helix_angle - (s.advance_angle + st.induced_angle)).abs() < 1e-15);
        assert!((st.blade_angle - (st.helix_angle + st.angle_of_attack)).abs() < 1e-14);
    }

    /// The helix angle's sine and cosine from the kept advance angle's and the series
    /// against the library's, over induced angles inside and outside the series' reach
    /// and advance angles from 1 to 85 deg: within 4 units of the last digit (the series
    /// truncation is below 1e-17; the rest is the rounding of a dozen operations).
    #[test]
    fn helix_sine_and_cosine_agree_with_the_library() {
        let model = crate::aero::strip::beech_takeoff_model();
        let mut s = model.stations[10].clone();
        for phi0_deg in [1.0, 10.0, 30.0, 45.0, 60.0, 85.0] {
            let phi0: f64 = f64::to_radians(phi0_deg);
            s.advance_angle = phi0;
            s.advance_sin_cos = phi0.sin_cos();
            for k in -120..=120 {
                let a = 0.005 * k as f64;
                let (sin, cos) = s.helix_sin_cos(a);
                let (ls, lc) = (phi0 + a).sin_cos();
                assert!(
                    (sin - ls).abs() <= 4.0 * f64::EPSILON,
                    "phi0 {phi0_deg}, a {a}: sin {sin} vs {ls}"
                );
                assert!(
                    (cos - lc).abs() <= 4.0 * f64::EPSILON,
                    "phi0 {phi0_deg}, a {a}: cos {cos} vs {lc}"
                );
            }
        }
    }
}
