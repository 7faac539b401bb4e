//! The optimiser warm-started from a nearby condition's multiplier (a flight's steps).

use super::{Member, Optimizer};
use crate::optimize::{Design, Objective, OptimizeError};

impl Optimizer<'_> {
    /// A bracket of `g(lambda) = 0` near `guess` (a nearby condition's multiplier) for a
    /// constraint that falls with `lambda` (`CT` or `CP` along the family): the member at
    /// the guess, then steps of 1%, 3%, 7%, ... of it towards the root, at most 8; `None`
    /// when a member on the way cannot be optimised or no sign change is found (the caller
    /// then searches the whole family).
    fn bracket_near(
        &mut self,
        guess: f64,
        g: impl Fn(&Member) -> f64,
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
            let lambda = if up {
                guess * (1.0 + step)
            } else {
                guess / (1.0 + step)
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
            step = 2.0 * step + 0.01;
        }
        None
    }

    /// Optimises for `objective` as [`Optimizer::optimize`] does, starting from `guess`, the
    /// multiplier of a nearby condition's optimum (the previous step of a flight): for a
    /// power or thrust constraint the root is bracketed near the guess and found by
    /// safeguarded Newton in a few members, instead of searching the family from its start.
    /// Where the constraint falls monotonically along the family (every continuous family:
    /// `dCT/dlambda = lambda dCP/dlambda < 0`) the root is the same one; where no bracket is
    /// found near the guess, the whole family is searched.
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
        if let (Some((target, thrust)), Some(guess)) = (target, guess) {
            let value = move |m: &Member| if thrust { m.ct } else { m.cp };
            let g = move |m: &Member| value(m) - target;
            if let Some(((a, ma), (b, mb))) = self.bracket_near(guess, g) {
                let root = self.solve_lambda((a, &ma), (b, &mb), Some(guess), |m, lambda| {
                    let slope = if thrust { lambda * m.dcp } else { m.dcp };
                    (g(m), slope)
                });
                if let Ok(lambda) = root
                    && let Ok(design) = self.design_at(objective, lambda)
                    && design.coefficients.ct > 0.0
                    && design.coefficients.cp > 0.0
                {
                    return Ok(design);
                }
            }
        }
        self.optimize(objective)
    }
}
