//! Section aerodynamics: pure functions of the lift coefficient, the section Mach number
//! and the thickness ratio (`docs/model.md` sections 3 and 4).
//!
//! - Lift: `Cl = Cl_alpha Kc(M, t/c) (alpha - alpha_ZL)` (Eq. 9 with Eq. 11), where `Kc` is
//!   Kaplan's compressibility correction of the lift slope.
//! - Drag: the quartic polar `Cd = 0.1 (Cl_minCd - Cl)^4 + Cd_min` (Eq. 10) plus Korn's drag
//!   rise `1.1 ((M - M_DD)/(1 - M_DD))^3` above `M_DD = kappa - t/c - Cl/10` (Eqs. 12-13).

/// Ratio of specific heats of air, in Kaplan's correction.
const GAMMA: f64 = 1.4;

/// Which compressibility correction scales the incompressible lift slope (`docs/model.md` §3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Compressibility {
    /// Kaplan's thickness-dependent correction (Eq. 11), with Korn drag rise.
    #[default]
    Kaplan,
    /// `Kc = 1/sqrt(1 - M^2)`, with Korn drag rise.
    PrandtlGlauert,
    /// Incompressible: `Kc = 1` and no drag rise.
    None,
}

crate::named!(Compressibility {
    Kaplan => "kaplan",
    PrandtlGlauert => "prandtl-glauert",
    None => "none",
});

impl Compressibility {
    /// Lift-slope factor `Kc = Cl_compressible / Cl_incompressible` at Mach `mach` for a
    /// section of thickness ratio `thickness`. Requires `0 <= mach < 1`.
    ///
    /// Kaplan (Eq. 11), with `beta_M = sqrt(1 - M^2)`:
    /// `Kc = 1/beta_M + t/(1+t) [ (1/beta_M)(1/beta_M - 1) + (gamma+1)/4 (M^2/beta_M^2)^2 ]`.
    pub fn lift_factor(self, mach: f64, thickness: f64) -> f64 {
        match self {
            Compressibility::None => 1.0,
            Compressibility::PrandtlGlauert => 1.0 / (1.0 - mach * mach).sqrt(),
            Compressibility::Kaplan => {
                let beta_sq = 1.0 - mach * mach;
                let inv_beta = 1.0 / beta_sq.sqrt();
                let m2_over_b2 = mach * mach / beta_sq;
                inv_beta
                    + thickness / (1.0 + thickness)
                        * (inv_beta * (inv_beta - 1.0)
                            + (GAMMA + 1.0) / 4.0 * m2_over_b2 * m2_over_b2)
            }
        }
    }

    /// Whether Korn's drag rise applies (every option but `none`).
    pub fn has_drag_rise(self) -> bool {
        self != Compressibility::None
    }
}

/// The drag polar of one section at a fixed Mach number (Eqs. 10, 12, 13, 28).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DragPolar {
    /// Minimum drag coefficient `Cd_min`.
    pub cd_min: f64,
    /// Lift coefficient at minimum drag `Cl_minCd`.
    pub cl_min_drag: f64,
    /// Thickness ratio `t/c`.
    pub thickness: f64,
    /// Korn technology factor `kappa`.
    pub korn_factor: f64,
    /// Section Mach number `M`.
    pub mach: f64,
    /// Whether Korn's drag rise is modelled.
    pub drag_rise: bool,
    /// Whether the section has drag at all; `false` gives the inviscid reference
    /// (`Cd = 0`), used for the Betz limit.
    pub viscous: bool,
}

/// Drag coefficient and its first two derivatives with respect to `Cl`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DragValue {
    /// `Cd`.
    pub cd: f64,
    /// `dCd/dCl` (Eq. 28).
    pub slope: f64,
    /// `d²Cd/dCl²`, used by the Newton steps of the optimiser.
    pub curvature: f64,
}

impl DragValue {
    /// No drag (the inviscid reference).
    pub const ZERO: DragValue = DragValue {
        cd: 0.0,
        slope: 0.0,
        curvature: 0.0,
    };
}

impl DragPolar {
    /// Korn's drag-divergence Mach number `M_DD = kappa - t/c - Cl/10` (Eq. 13).
    pub fn drag_divergence_mach(&self, cl: f64) -> f64 {
        self.korn_factor - self.thickness - cl / 10.0
    }

    /// `Cd`, `dCd/dCl` and `d²Cd/dCl²` at lift coefficient `cl`.
    ///
    /// Polar (Eq. 10): `0.1 (Cl_minCd - Cl)^4 + Cd_min`, slope `-0.4 (Cl_minCd - Cl)^3`.
    /// Above `M_DD` (Eq. 12) add `1.1 u^3`, `u = (M - M_DD)/(1 - M_DD)`, whose slope is
    /// `0.33 (M - M_DD)^2 (1 - M)/(1 - M_DD)^4` (Eq. 28) since `dM_DD/dCl = -1/10`.
    #[inline]
    pub fn eval(&self, cl: f64) -> DragValue {
        if !self.viscous {
            return DragValue::ZERO;
        }
        let d = self.cl_min_drag - cl;
        let d2 = d * d;
        let rise = self.drag_rise(cl);
        DragValue {
            cd: 0.1 * d2 * d2 + self.cd_min + rise.cd,
            slope: -0.4 * d2 * d + rise.slope,
            curvature: 1.2 * d2 + rise.curvature,
        }
    }

    /// Korn's drag rise alone (Eqs. 12-13, 28): `1.1 u^3` above `M_DD`, with its slope
    /// and curvature in `Cl`; zero below `M_DD` or when the option has no drag rise.
    #[inline]
    pub fn drag_rise(&self, cl: f64) -> DragValue {
        let mut value = DragValue::ZERO;
        if self.drag_rise {
            let mdd = self.drag_divergence_mach(cl);
            let m = self.mach;
            if m > mdd && mdd < 1.0 {
                let over = m - mdd;
                let span = 1.0 - mdd;
                let u = over / span;
                let span4 = span * span * span * span;
                value.cd = 1.1 * u * u * u;
                value.slope = 0.33 * over * over * (1.0 - m) / span4;
                value.curvature =
                    0.033 * (1.0 - m) * (2.0 * over / span4 - 4.0 * over * over / (span4 * span));
            }
        }
        value
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn kaplan_matches_the_numerical_solution_quoted_in_the_model() {
        // model.md §3: t/c = 0.02, M = 0.5 gives Kc = 1.1595.
        let kc = Compressibility::Kaplan.lift_factor(0.5, 0.02);
        assert_relative_eq!(kc, 1.1595, max_relative = 1e-4);
    }

    #[test]
    fn kaplan_reduces_to_prandtl_glauert_for_thin_sections() {
        for m in [0.1, 0.4, 0.7, 0.9] {
            let pg = Compressibility::PrandtlGlauert.lift_factor(m, 0.3);
            let k = Compressibility::Kaplan.lift_factor(m, 1e-9);
            assert_relative_eq!(k, pg, max_relative = 1e-8);
            assert_relative_eq!(pg, 1.0 / (1.0 - m * m).sqrt());
        }
        assert_eq!(Compressibility::None.lift_factor(0.8, 0.1), 1.0);
    }

    #[test]
    fn drag_polar_hand_values() {
        let polar = DragPolar {
            cd_min: 0.008,
            cl_min_drag: 0.2,
            thickness: 0.1,
            korn_factor: 0.87,
            mach: 0.3,
            drag_rise: true,
            viscous: true,
        };
        // Below M_DD = 0.87 - 0.1 - 0.07 = 0.70: Cd = 0.1 (0.2 - 0.7)^4 + 0.008 = 0.01425.
        let v = polar.eval(0.7);
        assert_relative_eq!(v.cd, 0.01425, max_relative = 1e-12);
        assert_relative_eq!(v.slope, -0.4 * (-0.5f64).powi(3), max_relative = 1e-12);
        // Above: M = 0.8, Cl = 0.5: M_DD = 0.72, u = 0.08/0.28,
        // Cd = 0.1*0.3^4 + 0.008 + 1.1 u^3 = 0.00881 + 0.0256560 = 0.0344660.
        let fast = DragPolar { mach: 0.8, ..polar };
        let v = fast.eval(0.5);
        let u: f64 = 0.08 / 0.28;
        assert_relative_eq!(
            v.cd,
            0.1 * 0.3f64.powi(4) + 0.008 + 1.1 * u.powi(3),
            max_relative = 1e-12
        );
        assert_relative_eq!(v.cd, 0.034_466, max_relative = 1e-4);
    }

    #[test]
    fn drag_derivatives_match_finite_differences() {
        for mach in [0.3, 0.75, 0.85] {
            let polar = DragPolar {
                cd_min: 0.01,
                cl_min_drag: 0.1,
                thickness: 0.08,
                korn_factor: 0.87,
                mach,
                drag_rise: true,
                viscous: true,
            };
            for cl in [-0.4, 0.2, 0.6, 1.1] {
                let h = 1e-6;
                let (lo, hi) = (polar.eval(cl - h), polar.eval(cl + h));
                let v = polar.eval(cl);
                assert_relative_eq!(
                    v.slope,
                    (hi.cd - lo.cd) / (2.0 * h),
                    epsilon = 1e-7,
                    max_relative = 1e-6
                );
                assert_relative_eq!(
                    v.curvature,
                    (hi.slope - lo.slope) / (2.0 * h),
                    epsilon = 1e-6,
                    max_relative = 1e-5
                );
            }
        }
    }
}
