//! The optimiser: the family of Euler-Lagrange optima over the multiplier `lambda`, and
//! the scalar searches in `lambda` that pick the member each objective asks for
//! (`docs/model.md` §6).

mod constraint;
pub(crate) use constraint::target_miss;
mod efficiency;
mod near;

use super::{Design, Objective, OptimizeError, euler_lagrange, lock_to_multiplier};
use crate::aero::strip::{Blade, Coefficients, StripModel};
use crate::numerics::{self, Bracket};

/// Absolute tolerance on the last step in the multiplier (of order `1/J`): as for the
/// stations' lift (`euler_lagrange`), the point returned after a Newton step below it is
/// off by about the step squared, below 1e-15.
const MULTIPLIER_TOL: f64 = 1e-8;
/// One member of the optimum family: `CT`, `CP` and `dCP/dlambda`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Member {
    /// The member's multiplier.
    lambda: f64,
    ct: f64,
    cp: f64,
    dcp: f64,
}

/// The optimiser bound to one strip model.
pub struct Optimizer<'a> {
    model: &'a StripModel,
    /// Scratch: lift coefficients of the last member evaluated (warm starts).
    lift: Vec<f64>,
    /// Each station's bracketing search, kept across members.
    scans: Vec<euler_lagrange::LiftScan>,
    /// `dCl/dlambda` of each station at the multiplier `lift` belongs to, and that
    /// multiplier: the next member's first guess is `Cl + (lambda - lambda_0) dCl/dlambda`.
    lift_rate: Vec<f64>,
    lift_lambda: Option<f64>,
    /// The last member evaluated and its multiplier (`lift` holds its lifts).
    last: Option<(f64, Member)>,
}

impl<'a> Optimizer<'a> {
    pub fn new(model: &'a StripModel) -> Self {
        Self {
            model,
            lift: vec![0.0; model.stations.len()],
            scans: vec![euler_lagrange::LiftScan::default(); model.stations.len()],
            lift_rate: vec![0.0; model.stations.len()],
            lift_lambda: None,
            last: None,
        }
    }

    /// The strip model the optimiser is bound to.
    pub fn model(&self) -> &'a StripModel {
        self.model
    }

    /// Solves every station at `lambda`; allocation-free. Each station's Newton iteration
    /// starts from the last member's lift moved along its tangent: `R(Cl, lambda) = dTc/dCl
    /// - lambda dPc/dCl = 0` gives `dCl/dlambda = (dPc/dCl) / (dR/dCl)` (implicit
    /// function theorem), so the guess is off by `O(dlambda^2)`.
    fn member(&mut self, lambda: f64) -> Result<Member, OptimizeError> {
        if let Some((l, m)) = self.last
            && l == lambda
        {
            return Ok(m);
        }
        self.last = None;
        let moved = self.lift_lambda.map_or(0.0, |l| lambda - l);
        self.lift_lambda = None;
        let (mut ct, mut cp, mut dcp) = (0.0, 0.0, 0.0);
        let stations = self.model.stations.iter().zip(self.scans.iter_mut());
        let lifts = self.lift.iter_mut().zip(self.lift_rate.iter_mut());
        for ((s, scan), (cl, rate)) in stations.zip(lifts) {
            let guess = *cl + moved * *rate;
            let (root, r) = euler_lagrange::optimal_lift_scanned(s, lambda, Some(guess), scan)
                .ok_or(OptimizeError::NoStationOptimum { x: s.x, lambda })?;
            *cl = root;
            ct += s.quadrature_weight * r.tc;
            cp += s.quadrature_weight * r.pc;
            *rate = 0.0;
            if r.slope != 0.0 {
                *rate = r.dpc / r.slope;
                dcp += s.quadrature_weight * r.dpc * r.dpc / r.slope;
            }
        }
        self.lift_lambda = Some(lambda);
        let m = Member {
            lambda,
            ct,
            cp,
            dcp,
        };
        self.last = Some((lambda, m));
        Ok(m)
    }

    /// Moves the last member to the nearby multiplier `lambda` along the family's tangent
    /// instead of solving its stations again: each lift by `(lambda - lambda_0) dCl/dlambda`,
    /// `CP` by `(lambda - lambda_0) dCP/dlambda` and `CT` by `lambda_m (lambda - lambda_0)
    /// dCP/dlambda` (`dCT/dlambda = lambda dCP/dlambda`, taken at the midpoint `lambda_m`),
    /// each off by the step squared times the family's curvature: below `1e-12` relative
    /// for the steps below `1e-6` of the multiplier that Newton's iteration ends with
    /// (`near::newton_near`), within the stations' own tolerance (`euler_lagrange`).
    fn carry(&mut self, lambda: f64) {
        let (Some((l0, m)), Some(lifted)) = (self.last, self.lift_lambda) else {
            return;
        };
        if l0 != lifted || !lambda.is_finite() {
            return;
        }
        let step = lambda - l0;
        for (cl, rate) in self.lift.iter_mut().zip(&self.lift_rate) {
            *cl += step * rate;
        }
        let carried = Member {
            lambda,
            ct: m.ct + (l0 + 0.5 * step) * m.dcp * step,
            cp: m.cp + m.dcp * step,
            dcp: m.dcp,
        };
        self.lift_lambda = Some(lambda);
        self.last = Some((lambda, carried));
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
        let ((fa, da), (fb, db)) = (g(m_lo, lo), g(m_hi, hi));
        let bracket = Bracket {
            a: lo,
            fa,
            b: hi,
            fb,
        };
        // Without a guess, the first iterate is the Newton step from the end nearer the
        // root (both ends' slopes are known), or the secant point if that leaves the bracket.
        let inside = |x: f64| x.is_finite() && (x - lo) * (x - hi) < 0.0;
        let guess = guess.or_else(|| {
            let newton = if fa.abs() < fb.abs() {
                lo - fa / da
            } else {
                hi - fb / db
            };
            let secant = lo - fa * (hi - lo) / (fb - fa);
            [newton, secant].into_iter().find(|&x| inside(x))
        });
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
            MULTIPLIER_TOL,
        );
        match failure {
            Some(e) => Err(e),
            None => Ok(root),
        }
    }

    /// The family's first member: `lambda = 0` (the most thrust and power), or, where some
    /// station has no physical optimum there (a tip in strong drag rise, where thrust
    /// would grow until the helix angle wraps), the smallest multiplier on a grid of
    /// `lambda J` in steps of 0.01 up to 1 at which every station has one, refined by
    /// bisection to where the stations' optima begin.
    fn lowest_member(&mut self) -> Result<Member, OptimizeError> {
        let first = match self.member(0.0) {
            Ok(m) => return Ok(m),
            Err(e) => e,
        };
        let j = self.multiplier_scale();
        for k in 1..=100 {
            let lambda = 0.01 * f64::from(k) / j;
            if let Ok(found) = self.member(lambda) {
                // Bisect down to where the stations' optima begin (to 1e-12 in lambda J).
                let (mut fails, mut works, mut member) = (lambda - 0.01 / j, lambda, found);
                while (works - fails) * j > 1e-12 {
                    let mid = 0.5 * (fails + works);
                    match self.member(mid) {
                        Ok(m) => (works, member) = (mid, m),
                        Err(_) => fails = mid,
                    }
                }
                return Ok(member);
            }
        }
        Err(first)
    }

    /// The first member, past `zero`, at which `done` holds, so that `[zero, hi]` brackets
    /// what the objective asks for: the multiplier starts at `1/J` (where every symmetric
    /// section is at zero lift) and grows by 1.5 up to 40 times. With cambered sections the
    /// minimum-power blade may still give thrust as `lambda` grows without bound; then the
    /// last member tried is returned and the caller finds `done` false.
    fn upper_member(
        &mut self,
        zero: &Member,
        done: impl Fn(&Member) -> bool,
    ) -> Result<Member, OptimizeError> {
        if zero.ct <= 0.0 {
            return Err(OptimizeError::NoThrust {
                ct: zero.ct,
                lambda: zero.lambda,
            });
        }
        let mut hi = (1.0 / self.multiplier_scale()).max(1.5 * zero.lambda);
        let mut last = *zero;
        for _ in 0..40 {
            let m = self.member(hi)?;
            if done(&m) {
                return Ok(m);
            }
            last = m;
            hi *= 1.5;
        }
        Ok(last)
    }

    /// The end of the useful family for stating the reachable range: the multiplier at
    /// which the thrust vanishes when `hi` has none, else `hi` itself.
    fn family_end(&mut self, zero: &Member, hi: &Member) -> Result<Member, OptimizeError> {
        if hi.ct > 0.0 {
            return Ok(*hi);
        }
        let lambda =
            self.solve_lambda((zero.lambda, zero), (hi.lambda, hi), None, |m, lambda| {
                (m.ct, lambda * m.dcp)
            })?;
        self.member(lambda)
    }

    /// The advance ratio whose inverse scales the multiplier's search (`lambda ~ CT/CP <=
    /// 1/J`): `J`, or near static, `pi l_w` of the model's displaced wake (§4d).
    pub(super) fn multiplier_scale(&self) -> f64 {
        let j = self.model.advance_ratio();
        if j >= crate::aero::strip::condition::MIN_ADVANCE_RATIO {
            j
        } else {
            std::f64::consts::PI * self.model.wake_advance
        }
    }

    /// Optimises for `objective`: a constrained objective by Newton's iteration on the
    /// multiplier from a typical one ([`Optimizer::optimize_near`] without a nearby
    /// optimum), the rest, and a constrained one where that fails, by
    /// [`Optimizer::optimize_by_family`].
    pub fn optimize(&mut self, objective: Objective) -> Result<Design, OptimizeError> {
        self.optimize_near(objective, None)
    }

    /// Optimises for `objective` by searching the family from its first member: the
    /// member at `lambda = 0` (or where the stations' optima begin) and one past the
    /// target bound the search, so that a target out of reach is refused with the
    /// family's range.
    pub fn optimize_by_family(&mut self, objective: Objective) -> Result<Design, OptimizeError> {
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
                let zero = self.lowest_member()?;
                let m_hi = self.upper_member(&zero, |m| m.lambda * m.cp - m.ct >= 0.0)?;
                self.max_efficiency_multiplier(&zero, &m_hi)?
            }
            Objective::MaxThrust { power_coefficient } => {
                let zero = self.lowest_member()?;
                let m_hi = self.upper_member(&zero, |m| m.cp < power_coefficient || m.ct <= 0.0)?;
                let unreachable = |s: &mut Self| -> OptimizeError {
                    match s.family_end(&zero, &m_hi) {
                        Ok(end) => OptimizeError::Unreachable {
                            quantity: "power coefficient CP",
                            target: power_coefficient,
                            min: end.cp,
                            max: zero.cp,
                            lambda_max: end.lambda,
                            lambda_min: zero.lambda,
                        },
                        Err(e) => e,
                    }
                };
                if !(power_coefficient <= zero.cp && power_coefficient > m_hi.cp) {
                    return Err(unreachable(self));
                }
                let lambda =
                    self.solve_lambda((zero.lambda, &zero), (m_hi.lambda, &m_hi), None, |m, _| {
                        (m.cp - power_coefficient, m.dcp)
                    })?;
                let lambda = self.settled(objective, lambda, zero.lambda, m_hi.lambda)?;
                if self.member(lambda)?.ct <= 0.0 {
                    return Err(unreachable(self));
                }
                lambda
            }
            Objective::MinPower { thrust_coefficient } => {
                let zero = self.lowest_member()?;
                let m_hi = self.upper_member(&zero, |m| m.ct < thrust_coefficient)?;
                if !(thrust_coefficient > 0.0
                    && thrust_coefficient <= zero.ct
                    && thrust_coefficient > m_hi.ct)
                {
                    let end = self.family_end(&zero, &m_hi)?;
                    return Err(OptimizeError::Unreachable {
                        quantity: "thrust coefficient CT",
                        target: thrust_coefficient,
                        min: end.ct.max(0.0),
                        max: zero.ct,
                        lambda_max: end.lambda,
                        lambda_min: zero.lambda,
                    });
                }
                let lambda = self.solve_lambda(
                    (zero.lambda, &zero),
                    (m_hi.lambda, &m_hi),
                    None,
                    |m, lambda| (m.ct - thrust_coefficient, lambda * m.dcp),
                )?;
                self.settled(objective, lambda, zero.lambda, m_hi.lambda)?
            }
        };
        let design = self.design_at(objective, lambda)?;
        self.check_met(objective, &design)?;
        let c = design.coefficients;
        if matches!(
            objective,
            Objective::Multiplier { .. } | Objective::LockMultiplier { .. }
        ) && !(c.ct > 0.0 && c.cp > 0.0)
        {
            let zero = self.lowest_member()?;
            let m_hi = self.upper_member(&zero, |m| m.ct <= 0.0)?;
            let end = self.family_end(&zero, &m_hi)?;
            return Err(OptimizeError::NotPropulsive {
                lambda,
                ct: c.ct,
                cp: c.cp,
                lambda_min: zero.lambda,
                lambda_max: end.lambda,
            });
        }
        Ok(design)
    }

    /// The family's member at `lambda` whatever it does (also braking or windmilling),
    /// for plotting the whole family (the paper's Figs. 4-5).
    pub fn member_design(&mut self, lambda: f64) -> Result<Design, OptimizeError> {
        if !(lambda > 0.0 && lambda.is_finite()) {
            return Err(OptimizeError::Multiplier(lambda));
        }
        self.design_at(Objective::Multiplier { lambda }, lambda)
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
        // A blade angle no propeller file may hold (the reader's limit) is no design.
        let angles = blade.x.iter().zip(&blade.beta).map(|(&x, &b)| (x, b));
        let ends = [
            (model.propeller.hub_ratio, blade.beta_hub),
            (1.0, blade.beta_tip),
        ];
        if let Some((x, beta)) = angles
            .chain(ends)
            .find(|&(_, b)| !crate::propeller::holds_blade_angle(b))
        {
            return Err(OptimizeError::BladeAngleBeyond {
                x,
                angle_deg: beta.to_degrees(),
                limit_deg: crate::propeller::MAX_BLADE_ANGLE_DEG,
            });
        }
        Ok(Design {
            objective,
            multiplier: lambda,
            coefficients: Coefficients { ct: m.ct, cp: m.cp },
            lift: self.lift.clone(),
            blade,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::strip::beech_takeoff_model;
    use crate::optimize::lock_to_multiplier;

    /// The family's exact derivative `dCP/dlambda` (implicit differentiation of every
    /// station's equation) and `dCT/dlambda = lambda dCP/dlambda` against central
    /// differences of re-solved members. h = 1e-5 gives truncation ~1e-10 and the station
    /// roots converge to ~1e-12 (a last Newton step below 1e-6), an error of 1e-7 in the
    /// differences, so 1e-6 of the derivative's size is a safe tolerance.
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

    /// A member carried along the family's tangent over a step of 1e-6 of the multiplier
    /// (the largest that Newton's iteration ends with) is the member solved there: every
    /// lift within 1e-10 and CT, CP within 1e-10 relative (the step squared, 1e-12 of the
    /// multiplier squared, times the family's curvature, and the stations' own tolerance).
    #[test]
    fn a_carried_member_is_the_solved_one() {
        let model = beech_takeoff_model();
        for lambda in [0.3, 0.6, 1.0] {
            let next = lambda * (1.0 + 1e-6);
            let mut carried = Optimizer::new(&model);
            carried.member(lambda).unwrap();
            carried.carry(next);
            let c = carried.member(next).unwrap();
            let mut solved = Optimizer::new(&model);
            let s = solved.member(next).unwrap();
            assert!(
                (c.ct - s.ct).abs() <= 1e-10 * s.ct.abs(),
                "{} {}",
                c.ct,
                s.ct
            );
            assert!(
                (c.cp - s.cp).abs() <= 1e-10 * s.cp.abs(),
                "{} {}",
                c.cp,
                s.cp
            );
            for (a, b) in carried.lift.iter().zip(&solved.lift) {
                assert!((a - b).abs() <= 1e-10, "{a} {b}");
            }
        }
    }

    #[test]
    fn lock_multiplier_follows_eq_36() {
        // lambda = 1/(J + 2 pi lambda_L): at J = 1, lambda_L = 1/(2 pi) gives 1/2.
        assert!((lock_to_multiplier(1.0, 0.5 / std::f64::consts::PI) - 0.5).abs() < 1e-15);
    }
}
