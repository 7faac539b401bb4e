//! The optimiser warm-started from a nearby condition's multiplier (a flight's steps).

use super::{Member, Optimizer};
use crate::optimize::{Design, Objective, OptimizeError};

/// The multiplier times the advance ratio, `lambda J`, that a constrained optimisation
/// without a nearby optimum starts Newton's iteration from: the middle of the range that
/// propulsive optima take (`lambda J = 1` puts a symmetric section at zero lift; the
/// bundled designs lie between about 0.4 and 0.9). A poor start costs a few members, and
/// where Newton's iteration does not settle, the family search takes over.
const COLD_START: f64 = 0.6;

impl Optimizer<'_> {
    /// A bracket of `g(lambda) = 0` near `guess` (a nearby condition's multiplier) for a
    /// constraint that falls with `lambda` (`CT` or `CP` along the family), `slope` its
    /// derivative along the family: from the member at the guess, Newton steps lengthened
    /// by 2% (so that the step past a root nearer than 2% of it is taken: Newton's error
    /// after a step is of the order of the step squared), at most 8, each from the last
    /// member on the guess's side; a step that would not move the multiplier towards the
    /// root, or out of `(0, inf)`, is replaced by one of 1%, 3%, 7%, ... of the guess.
    /// `None` when a member on the way cannot be optimised or no sign change is found (the
    /// caller then searches the whole family).
    fn bracket_near(
        &mut self,
        guess: f64,
        g: impl Fn(&Member) -> f64,
        slope: impl Fn(&Member, f64) -> f64,
    ) -> Option<((f64, Member), (f64, Member))> {
        if !(guess > 0.0 && guess.is_finite()) {
            return None;
        }
        let first = self.member(guess).ok()?;
        let g0 = g(&first);
        // g falls with lambda: above zero, the root lies at a larger multiplier.
        let up = g0 > 0.0;
        let mut near = (guess, first);
        let mut step = 0.01;
        for _ in 0..8 {
            let fallback = if up {
                near.0 * (1.0 + step)
            } else {
                near.0 / (1.0 + step)
            };
            step = 2.0 * step + 0.01;
            let newton = near.0 - 1.02 * g(&near.1) / slope(&near.1, near.0);
            let towards = if up { newton > near.0 } else { newton < near.0 };
            let lambda = if towards && newton > 0.0 && newton.is_finite() {
                newton
            } else {
                fallback
            };
            let m = self.member(lambda).ok()?;
            if (g(&m) > 0.0) != up || g(&m) == 0.0 {
                return Some(if up {
                    (near, (lambda, m))
                } else {
                    ((lambda, m), near)
                });
            }
            near = (lambda, m);
        }
        None
    }

    /// The root of `g(lambda) = 0` by plain Newton steps on the family's analytic slope
    /// from `guess`, without a bracket: `g` falls monotonically along a continuous family
    /// (`dCT/dlambda = lambda dCP/dlambda < 0`), so its root is the one a bracket would
    /// hold. Returns the end of the first step below `NEWTON_STEP` of the multiplier, its
    /// member carried there along the family's tangent rather than solved again
    /// ([`Optimizer::carry`]; off by about that step squared: `1e-12` relative, where
    /// `g''/g'` is of the order of `1/lambda`, so that the constraint is met as closely as
    /// the family search meets it: the brute-force tests compare optima to 1e-10); `None`
    /// (the caller brackets) when a step leaves `(0, inf)`, fails to halve the previous
    /// one, a member cannot be optimised, or six steps do not converge.
    fn newton_near(
        &mut self,
        guess: f64,
        g: impl Fn(&Member) -> f64,
        slope: impl Fn(&Member, f64) -> f64,
    ) -> Option<f64> {
        const NEWTON_STEP: f64 = 1e-6;
        if !(guess > 0.0 && guess.is_finite()) {
            return None;
        }
        let mut lambda = guess;
        let mut previous = f64::INFINITY;
        for _ in 0..6 {
            let m = self.member(lambda).ok()?;
            if g(&m) == 0.0 {
                return Some(lambda);
            }
            let step = g(&m) / slope(&m, lambda);
            let next = lambda - step;
            if !(next > 0.0 && next.is_finite()) || step.abs() > 0.5 * previous {
                return None;
            }
            if step.abs() < NEWTON_STEP * lambda {
                self.carry(next);
                return Some(next);
            }
            (lambda, previous) = (next, step.abs());
        }
        None
    }

    /// The design at `lambda` where it meets `objective`'s constraint and is propulsive
    /// (`CT > 0`, `CP > 0`): a root found near a guess that the caller may return.
    fn propulsive_meeting(&mut self, objective: Objective, lambda: f64) -> Option<Design> {
        let design = self.design_at(objective, lambda).ok()?;
        let c = design.coefficients;
        (Self::meets(objective, &design) && c.ct > 0.0 && c.cp > 0.0).then_some(design)
    }

    /// Optimises for `objective` as [`Optimizer::optimize_by_family`] does, starting from
    /// `guess`, the multiplier of a nearby condition's optimum (the previous step of a
    /// flight), or without one from `lambda J =` [`COLD_START`]: for a power or thrust
    /// constraint, Newton's iteration on the family's analytic slope from there; failing
    /// that (and only with a guess), the root bracketed near the guess and found by
    /// safeguarded Newton in a few members. Where the constraint falls monotonically along
    /// the family (every continuous family: `dCT/dlambda = lambda dCP/dlambda < 0`) a root
    /// that meets the target is the family search's; where neither finds one, the whole
    /// family is searched (which also refuses a target out of reach with its range).
    pub fn optimize_near(
        &mut self,
        objective: Objective,
        guess: Option<f64>,
    ) -> Result<Design, OptimizeError> {
        let target = match objective {
            Objective::MinPower { thrust_coefficient } => Some((thrust_coefficient, true)),
            Objective::MaxThrust { power_coefficient } => Some((power_coefficient, false)),
            _ => None,
        };
        if let Some((target, thrust)) = target {
            let value = move |m: &Member| if thrust { m.ct } else { m.cp };
            let g = move |m: &Member| value(m) - target;
            let slope = move |m: &Member, lambda: f64| if thrust { lambda * m.dcp } else { m.dcp };
            let start = guess.unwrap_or(COLD_START / self.multiplier_scale());
            if let Some(design) = self
                .newton_near(start, g, slope)
                .and_then(|lambda| self.propulsive_meeting(objective, lambda))
            {
                return Ok(design);
            }
            if let Some(guess) = guess
                && let Some(((a, ma), (b, mb))) = self.bracket_near(guess, g, slope)
            {
                // The first iterate: Newton's step from the end nearer the root.
                let root = self.solve_lambda((a, &ma), (b, &mb), None, |m, lambda| {
                    (g(m), slope(m, lambda))
                });
                if let Some(design) = root
                    .ok()
                    .and_then(|lambda| self.propulsive_meeting(objective, lambda))
                {
                    return Ok(design);
                }
            }
        }
        self.optimize_by_family(objective)
    }
}

#[cfg(test)]
mod tests {
    use crate::aero::strip::{Condition, StripModel, beech_takeoff_model};
    use crate::optimize::{Objective, Optimizer};

    /// Started from a multiplier off by -50% to +100% (Newton without a bracket where it
    /// converges, else the bracket near the guess, else the whole family), the optimum
    /// near a guess is the one the family search finds: the same multiplier to 1e-9 (the
    /// last Newton step below 1e-6 of it leaves about its square) and the target met to
    /// 1e-9 of it.
    #[test]
    fn the_optimum_near_a_guess_is_the_family_optimum() {
        let model = beech_takeoff_model();
        let blade = model.table_blade().unwrap();
        let own = model.coefficients(&blade.beta, 0.0);
        for objective in [
            Objective::MinPower {
                thrust_coefficient: own.ct,
            },
            Objective::MaxThrust {
                power_coefficient: own.cp,
            },
        ] {
            let full = Optimizer::new(&model)
                .optimize_by_family(objective)
                .unwrap();
            for factor in [0.5, 0.9, 0.999, 1.0, 1.001, 1.1, 2.0] {
                let guess = factor * full.multiplier;
                let near = Optimizer::new(&model)
                    .optimize_near(objective, Some(guess))
                    .unwrap();
                let (a, b) = (near.multiplier, full.multiplier);
                assert!((a - b).abs() <= 1e-9 * b, "{factor}: {a} against {b}");
                let (got, want) = match objective {
                    Objective::MinPower { thrust_coefficient } => {
                        (near.coefficients.ct, thrust_coefficient)
                    }
                    Objective::MaxThrust { power_coefficient } => {
                        (near.coefficients.cp, power_coefficient)
                    }
                    _ => unreachable!(),
                };
                assert!(
                    (got - want).abs() <= 1e-9 * want,
                    "{factor}: {got} against {want}"
                );
            }
        }
    }

    /// Without a nearby optimum, Newton's iteration from `lambda J = 0.6` gives the family
    /// search's optimum, and where it cannot (heavy loading, `lambda J` near 0.13 at J 0.3;
    /// a target out of reach) the family search's answer or its refusal: over J 0.3 to 2.4
    /// and power and thrust targets from light to heavy loading, the same multiplier to
    /// 1e-9 (as above) or the same error message.
    #[test]
    fn the_cold_start_gives_the_family_search_optimum() {
        let base = beech_takeoff_model();
        for j in [0.3, 0.6, 1.0, 1.6, 2.4] {
            let condition = Condition::new(j, 1725.0, 0.0).unwrap();
            let model = StripModel::new(&base.propeller, &condition, &base.options).unwrap();
            for c in [0.02, 0.05, 0.1, 0.2, 0.4] {
                for objective in [
                    Objective::MaxThrust {
                        power_coefficient: c,
                    },
                    Objective::MinPower {
                        thrust_coefficient: 0.5 * c,
                    },
                ] {
                    let cold = Optimizer::new(&model).optimize(objective);
                    let full = Optimizer::new(&model).optimize_by_family(objective);
                    match (&cold, &full) {
                        (Ok(a), Ok(b)) => assert!(
                            (a.multiplier - b.multiplier).abs() <= 1e-9 * b.multiplier,
                            "J {j} {objective:?}: {} against {}",
                            a.multiplier,
                            b.multiplier
                        ),
                        // The same refusal as the user reads it (its figures to six
                        // digits: the family's ends are solved by differently warmed
                        // members, equal to the stations' tolerance).
                        (Err(a), Err(b)) => {
                            assert_eq!(a.to_string(), b.to_string(), "J {j} {objective:?}")
                        }
                        _ => panic!("J {j} {objective:?}: {cold:?} against {full:?}"),
                    }
                }
            }
        }
    }
}
