//! The tip-loss factor `G0(x)` of the vortex theory (`docs/model.md` §3), normalised so that
//! it tends to 1 for many blades: `Cl = 8 x G0 sin(phi0) alpha_i / sigma` (Eq. 8).

use super::goldstein::{GoldsteinError, GoldsteinSolution};
use super::goldstein_table;

use std::f64::consts::{FRAC_2_PI, PI};
use std::sync::Arc;

/// Which tip-loss model the strip theory uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TipLoss {
    /// Goldstein's factor `K/K_Betz` for `B` rigid helical sheets of pitch `l = J/pi`,
    /// computed by a helical lifting line (see [`goldstein`]).
    #[default]
    Goldstein,
    /// Prandtl's approximation `(2/pi) arccos(exp(-B (1-x) / (2 x sin(phi0))))`.
    Prandtl,
    /// No tip loss: `G0 = 1` (infinitely many blades).
    None,
}

crate::named!(TipLoss {
    Goldstein => "goldstein",
    Prandtl => "prandtl",
    None => "none",
});

impl TipLoss {
    /// The factor for `blades` blades at advance ratio `advance_ratio`, ready to evaluate at
    /// any `x`. Goldstein solutions come from the process-wide cache.
    pub fn at_condition(
        self,
        blades: u32,
        advance_ratio: f64,
    ) -> Result<TipLossFactor, GoldsteinError> {
        Ok(match self {
            TipLoss::Goldstein => {
                TipLossFactor::Goldstein(goldstein_table::cached(blades, advance_ratio / PI)?)
            }
            TipLoss::Prandtl => TipLossFactor::Prandtl {
                blades: f64::from(blades),
                advance_ratio,
            },
            TipLoss::None => TipLossFactor::None,
        })
    }
}

impl TipLoss {
    /// The factor for `blades` blades whose wake is a helix of advance ratio `pitch`
    /// (`l_w`, the displaced wake's): Goldstein's at that pitch, interpolated from the
    /// table and not cached (a settling wake visits many pitches once each); Prandtl's
    /// with `sin(phi)` of the wake helix.
    pub fn at_wake_pitch(self, blades: u32, pitch: f64) -> Result<TipLossFactor, GoldsteinError> {
        Ok(match self {
            TipLoss::Goldstein => {
                TipLossFactor::Goldstein(Arc::new(goldstein_table::interpolated(blades, pitch)?))
            }
            TipLoss::Prandtl | TipLoss::None => self.at_condition(blades, pitch * PI)?,
        })
    }
}

/// A tip-loss model bound to one `(B, J)`.
#[derive(Debug, Clone)]
pub enum TipLossFactor {
    Goldstein(Arc<GoldsteinSolution>),
    Prandtl { blades: f64, advance_ratio: f64 },
    None,
}

impl TipLossFactor {
    /// `G0(x)` for `0 < x <= 1`.
    pub fn factor(&self, x: f64) -> f64 {
        match self {
            TipLossFactor::Goldstein(solution) => solution.factor(x),
            TipLossFactor::Prandtl {
                blades,
                advance_ratio,
            } => prandtl(*blades, *advance_ratio, x),
            TipLossFactor::None => 1.0,
        }
    }
}

/// Prandtl's tip-loss factor `(2/pi) arccos(exp(-B (1 - x) / (2 x sin(phi0))))`,
/// `phi0 = atan(J/(pi x))` (`docs/model.md` §3).
pub fn prandtl(blades: f64, advance_ratio: f64, x: f64) -> f64 {
    let sin_phi0 = (advance_ratio / (PI * x)).atan().sin();
    let f = blades * (1.0 - x) / (2.0 * x * sin_phi0);
    FRAC_2_PI * (-f).exp().clamp(0.0, 1.0).acos()
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn prandtl_closed_form_hand_value() {
        // B = 4, J = 1, x = 0.9: phi0 = atan(1/(0.9 pi)) = 0.339947 rad, sin = 0.333437,
        // f = 4*0.1/(2*0.9*0.333437) = 0.666458, exp(-f) = 0.513524, (2/pi) acos(.) = 0.656679.
        assert_relative_eq!(prandtl(4.0, 1.0, 0.9), 0.656_679, max_relative = 1e-5);
        assert_eq!(prandtl(4.0, 1.0, 1.0), 0.0);
        assert!(prandtl(4.0, 1.0, 0.3) > 0.998);
    }
}
