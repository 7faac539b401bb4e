//! Optimum twist by the calculus of variations (`docs/model.md` §6): for a Lagrange multiplier
//! `lambda` every station takes the lift coefficient that maximises `Tc - lambda Pc`
//! ([`euler_lagrange`]); one scalar equation in `lambda` then picks the member of this
//! family that the objective asks for.
//!
//! Along the family `dCl_i/dlambda = (dPc/dCl)_i / (dR/dCl)_i` (implicit differentiation of
//! `R_i(Cl_i, lambda) = 0`, since `dR/dlambda = -dPc/dCl`), so
//! `dCP/dlambda = sum w_i (dPc/dCl)_i dCl_i/dlambda` and, because `dTc/dCl = lambda dPc/dCl`
//! at every station, `dCT/dlambda = lambda dCP/dlambda`. The outer equations are solved by
//! safeguarded Newton with these exact derivatives inside a bracket in `lambda`.

pub mod euler_lagrange;
pub mod multipoint;
mod requirement;

pub use requirement::Requirement;

use crate::aero::strip::{Blade, Coefficients, StripError, StripModel};
use crate::numerics::{self, Bracket};
use serde::Serialize;
use thiserror::Error;

/// Errors of the optimiser.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum OptimizeError {
    #[error(
        "no optimum lift coefficient at station x = {x:.4} for multiplier lambda = {lambda:.6}: dh/dCl keeps its sign for |Cl| < 3 (the small-angle model has no physical optimum there)"
    )]
    NoStationOptimum { x: f64, lambda: f64 },
    #[error("the Lagrange multiplier must be positive, got {0}")]
    Multiplier(f64),
    #[error("Lock's multiplier must be positive, got {0}")]
    LockMultiplier(f64),
    #[error(
        "{quantity} = {target:.6} is not reachable by an optimum blade at this condition: the optimum family spans {min:.6} to {max:.6} (lambda from {lambda_max:.4} down to 0)"
    )]
    Unreachable {
        quantity: &'static str,
        target: f64,
        min: f64,
        max: f64,
        lambda_max: f64,
    },
    #[error(
        "the optimum family produces no thrust at this condition (CT = {0:.6} even at lambda = 0)"
    )]
    NoThrust(f64),
    #[error("no collective pitch meets every operating point's constraint with this twist")]
    NoCommonPitch,
    #[error(
        "the maximum-efficiency solve did not converge to a thrusting blade (CT = {ct:.6}, CP = {cp:.6})"
    )]
    NoEfficiencyOptimum { ct: f64, cp: f64 },
    #[error(transparent)]
    Strip(#[from] StripError),
}

/// What the twist is optimised for.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "mode", rename_all = "kebab-case")]
pub enum Objective {
    /// Maximum efficiency, unconstrained (Eq. 27): `lambda = CT/CP`.
    MaxEfficiency,
    /// Maximum thrust at a power coefficient (Eq. 29).
    MaxThrust { power_coefficient: f64 },
    /// Minimum power at a thrust coefficient (the loiter case).
    MinPower { thrust_coefficient: f64 },
    /// The family member at a given multiplier.
    Multiplier { lambda: f64 },
    /// The family member at Lock's multiplier: `lambda = 1/(J + 2 pi lambda_L)` (Eq. 36).
    LockMultiplier { lambda_lock: f64 },
}

impl Objective {
    /// Short name of the mode, as in the JSON output.
    pub fn mode(&self) -> &'static str {
        match self {
            Objective::MaxEfficiency => "max-efficiency",
            Objective::MaxThrust { .. } => "max-thrust",
            Objective::MinPower { .. } => "min-power",
            Objective::Multiplier { .. } => "multiplier",
            Objective::LockMultiplier { .. } => "lock-multiplier",
        }
    }
}

/// Lock's multiplier converted to the paper's (Eq. 36): `lambda = 1/(J + 2 pi lambda_L)`.
pub fn lock_to_multiplier(advance_ratio: f64, lambda_lock: f64) -> f64 {
    1.0 / (advance_ratio + 2.0 * std::f64::consts::PI * lambda_lock)
}

/// An optimised blade at its design condition.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Design {
    pub objective: Objective,
    /// Lagrange multiplier `lambda`.
    pub multiplier: f64,
    pub coefficients: Coefficients,
    /// Optimal lift coefficient at each station.
    pub lift: Vec<f64>,
    pub blade: Blade,
}

/// One member of the optimum family: `CT`, `CP` and `dCP/dlambda`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Member {
    ct: f64,
    cp: f64,
    dcp: f64,
}

/// The optimiser bound to one strip model.
pub struct Optimizer<'a> {
    model: &'a StripModel,
    /// Scratch: lift coefficients of the last member evaluated (warm starts).
    lift: Vec<f64>,
    /// The last member evaluated and its multiplier (`lift` holds its lifts).
    last: Option<(f64, Member)>,
}

impl<'a> Optimizer<'a> {
    pub fn new(model: &'a StripModel) -> Self {
        Self {
            model,
            lift: vec![0.0; model.stations.len()],
            last: None,
        }
    }

    /// Solves every station at `lambda`; allocation-free.
    fn member(&mut self, lambda: f64) -> Result<Member, OptimizeError> {
        if let Some((l, m)) = self.last
            && l == lambda
        {
            return Ok(m);
        }
        self.last = None;
        let (mut ct, mut cp, mut dcp) = (0.0, 0.0, 0.0);
        for (s, cl) in self.model.stations.iter().zip(self.lift.iter_mut()) {
            let root = euler_lagrange::optimal_lift(s, lambda, Some(*cl))
                .ok_or(OptimizeError::NoStationOptimum { x: s.x, lambda })?;
            *cl = root;
            let r = euler_lagrange::residual(s, root, lambda);
            ct += s.quadrature_weight * r.tc;
            cp += s.quadrature_weight * r.pc;
            if r.slope != 0.0 {
                dcp += s.quadrature_weight * r.dpc * r.dpc / r.slope;
            }
        }
        let m = Member { ct, cp, dcp };
        self.last = Some((lambda, m));
        Ok(m)
    }

    /// Solves `g(lambda) = 0` in `[lo, hi]` by safeguarded Newton, `g` given with its
    /// derivative from a family member; the members at both ends are already known.
    fn solve_lambda(
        &mut self,
        (lo, m_lo): (f64, &Member),
        (hi, m_hi): (f64, &Member),
        guess: Option<f64>,
        g: impl Fn(&Member, f64) -> (f64, f64),
    ) -> Result<f64, OptimizeError> {
        let bracket = Bracket {
            a: lo,
            fa: g(m_lo, lo).0,
            b: hi,
            fb: g(m_hi, hi).0,
        };
        let mut failure = None;
        let root = numerics::safeguarded_newton(
            |lambda| match self.member(lambda) {
                Ok(m) => g(&m, lambda),
                Err(e) => {
                    failure.get_or_insert(e);
                    (0.0, 1.0)
                }
            },
            bracket,
            guess,
            1e-14,
        );
        match failure {
            Some(e) => Err(e),
            None => Ok(root),
        }
    }

    /// A multiplier at which the family gives no thrust, so that `[0, hi]` brackets every
    /// propulsive member. At `lambda = 1/J` every symmetric section is at zero lift and the
    /// thrust is negative (profile drag); a cambered polar may need it widened.
    fn upper_multiplier(&mut self, zero: &Member) -> Result<(f64, Member), OptimizeError> {
        if zero.ct <= 0.0 {
            return Err(OptimizeError::NoThrust(zero.ct));
        }
        let mut hi = 1.0 / self.model.advance_ratio();
        for _ in 0..8 {
            let m = self.member(hi)?;
            if m.ct <= 0.0 {
                return Ok((hi, m));
            }
            hi *= 1.5;
        }
        Err(OptimizeError::NoThrust(zero.ct))
    }

    /// The multiplier at which the family's thrust vanishes (the end of the useful family),
    /// for stating the reachable range.
    fn zero_thrust_multiplier(
        &mut self,
        zero: &Member,
        hi: (f64, &Member),
    ) -> Result<(f64, Member), OptimizeError> {
        let lambda =
            self.solve_lambda((0.0, zero), hi, None, |m, lambda| (m.ct, lambda * m.dcp))?;
        Ok((lambda, self.member(lambda)?))
    }

    /// Optimises for `objective`.
    pub fn optimize(&mut self, objective: Objective) -> Result<Design, OptimizeError> {
        let j = self.model.advance_ratio();
        let lambda = match objective {
            Objective::Multiplier { lambda } => {
                if !(lambda > 0.0 && lambda.is_finite()) {
                    return Err(OptimizeError::Multiplier(lambda));
                }
                lambda
            }
            Objective::LockMultiplier { lambda_lock } => {
                if !(lambda_lock > 0.0 && lambda_lock.is_finite()) {
                    return Err(OptimizeError::LockMultiplier(lambda_lock));
                }
                lock_to_multiplier(j, lambda_lock)
            }
            Objective::MaxEfficiency => {
                // g = lambda CP - CT < 0 at lambda = 0, > 0 where CT <= 0 < CP;
                // g' = CP + lambda CP' - CT' = CP.
                let zero = self.member(0.0)?;
                let (hi, m_hi) = self.upper_multiplier(&zero)?;
                // At the optimum lambda = eta/J: start from a typical efficiency of 0.8.
                let guess = Some((0.8 / j).min(0.9 * hi));
                let lambda = self.solve_lambda((0.0, &zero), (hi, &m_hi), guess, |m, lambda| {
                    (lambda * m.cp - m.ct, m.cp)
                })?;
                let m = self.member(lambda)?;
                if m.ct <= 0.0 || m.cp <= 0.0 {
                    return Err(OptimizeError::NoEfficiencyOptimum { ct: m.ct, cp: m.cp });
                }
                lambda
            }
            Objective::MaxThrust { power_coefficient } => {
                let zero = self.member(0.0)?;
                let (hi, m_hi) = self.upper_multiplier(&zero)?;
                let unreachable = |s: &mut Self| -> OptimizeError {
                    match s.zero_thrust_multiplier(&zero, (hi, &m_hi)) {
                        Ok((lambda_max, end)) => OptimizeError::Unreachable {
                            quantity: "power coefficient CP",
                            target: power_coefficient,
                            min: end.cp,
                            max: zero.cp,
                            lambda_max,
                        },
                        Err(e) => e,
                    }
                };
                if !(power_coefficient <= zero.cp && power_coefficient > m_hi.cp) {
                    return Err(unreachable(self));
                }
                let lambda = self.solve_lambda((0.0, &zero), (hi, &m_hi), None, |m, _| {
                    (m.cp - power_coefficient, m.dcp)
                })?;
                if self.member(lambda)?.ct <= 0.0 {
                    return Err(unreachable(self));
                }
                lambda
            }
            Objective::MinPower { thrust_coefficient } => {
                let zero = self.member(0.0)?;
                let (hi, m_hi) = self.upper_multiplier(&zero)?;
                if !(thrust_coefficient > 0.0 && thrust_coefficient <= zero.ct) {
                    let lambda_max = self.zero_thrust_multiplier(&zero, (hi, &m_hi))?.0;
                    return Err(OptimizeError::Unreachable {
                        quantity: "thrust coefficient CT",
                        target: thrust_coefficient,
                        min: 0.0,
                        max: zero.ct,
                        lambda_max,
                    });
                }
                self.solve_lambda((0.0, &zero), (hi, &m_hi), None, |m, lambda| {
                    (m.ct - thrust_coefficient, lambda * m.dcp)
                })?
            }
        };
        self.design_at(objective, lambda)
    }

    /// The design at multiplier `lambda`: station lifts, blade angles and the reference
    /// angles at the hub, at x = 0.75 and at the tip.
    fn design_at(&mut self, objective: Objective, lambda: f64) -> Result<Design, OptimizeError> {
        let m = self.member(lambda)?;
        let model = self.model;
        let blade_angle_at = |x: f64| -> Result<f64, OptimizeError> {
            let s = model.station_at(x)?;
            if s.tip_loss > 0.0 && s.induced_angle_per_lift.is_finite() {
                let cl = euler_lagrange::optimal_lift(&s, lambda, None)
                    .ok_or(OptimizeError::NoStationOptimum { x, lambda })?;
                Ok(s.blade_angle_at_lift(cl))
            } else {
                euler_lagrange::tip_blade_angle(&s, lambda)
                    .ok_or(OptimizeError::NoStationOptimum { x, lambda })
            }
        };
        let blade = Blade {
            x: model.nodes(),
            beta: model
                .stations
                .iter()
                .zip(&self.lift)
                .map(|(s, &cl)| s.blade_angle_at_lift(cl))
                .collect(),
            beta_hub: blade_angle_at(model.propeller.hub_ratio)?,
            beta_75: blade_angle_at(0.75)?,
            beta_tip: blade_angle_at(1.0)?,
        };
        Ok(Design {
            objective,
            multiplier: lambda,
            coefficients: Coefficients { ct: m.ct, cp: m.cp },
            lift: self.lift.clone(),
            blade,
        })
    }
}

/// Optimises the blade of `model` for `objective`.
pub fn optimize(model: &StripModel, objective: Objective) -> Result<Design, OptimizeError> {
    Optimizer::new(model).optimize(objective)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::strip::beech_takeoff_model;

    /// The family's exact derivative `dCP/dlambda` (implicit differentiation of every
    /// station's equation) and `dCT/dlambda = lambda dCP/dlambda` against central
    /// differences of re-solved members. h = 1e-5 gives truncation ~1e-10 and the station
    /// roots converge to ~1e-14, so 1e-6 of the derivative's size is a safe tolerance.
    #[test]
    fn family_derivatives_match_finite_differences() {
        let model = beech_takeoff_model();
        let mut opt = Optimizer::new(&model);
        for lambda in [0.3, 0.6, 1.0] {
            let m = opt.member(lambda).unwrap();
            let h = 1e-5;
            let up = opt.member(lambda + h).unwrap();
            let down = opt.member(lambda - h).unwrap();
            let fd_cp = (up.cp - down.cp) / (2.0 * h);
            let fd_ct = (up.ct - down.ct) / (2.0 * h);
            assert!(
                (m.dcp - fd_cp).abs() < 1e-6 * fd_cp.abs(),
                "{} {fd_cp}",
                m.dcp
            );
            assert!((lambda * m.dcp - fd_ct).abs() < 1e-6 * fd_ct.abs());
            // CT and CP fall as lambda rises (Fig. 5).
            assert!(m.dcp < 0.0);
        }
    }

    #[test]
    fn lock_multiplier_follows_eq_36() {
        // lambda = 1/(J + 2 pi lambda_L): at J = 1, lambda_L = 1/(2 pi) gives 1/2.
        assert!((lock_to_multiplier(1.0, 0.5 / std::f64::consts::PI) - 0.5).abs() < 1e-15);
    }
}
