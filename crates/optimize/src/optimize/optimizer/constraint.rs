//! A constrained optimum's target: met by the multiplier found, found again where
//! Newton's iteration stopped short of it, or refused where the family jumps over it.

use super::{MULTIPLIER_TOL, Member, Optimizer};
use crate::aero::strip::Coefficients;
use crate::optimize::{Design, Objective, OptimizeError};

/// A constrained optimum meets its target to this fraction of it (a continuous family
/// meets it to about 1e-10: the multiplier's last Newton step squared, else the bisection
/// of [`Optimizer::settled`] to 1e-13 of the multiplier); more is a jump.
pub(crate) const TARGET_TOL: f64 = 1e-9;

/// The constraint of a constrained objective: what it fixes and to what.
#[derive(Clone, Copy)]
struct Constraint {
    quantity: &'static str,
    target: f64,
    thrust: bool,
}

impl Constraint {
    fn of(objective: Objective) -> Option<Self> {
        match objective {
            Objective::MinPower { thrust_coefficient } => Some(Self {
                quantity: "thrust coefficient CT",
                target: thrust_coefficient,
                thrust: true,
            }),
            Objective::MaxThrust { power_coefficient } => Some(Self {
                quantity: "power coefficient CP",
                target: power_coefficient,
                thrust: false,
            }),
            _ => None,
        }
    }

    fn value(&self, ct: f64, cp: f64) -> f64 {
        if self.thrust { ct } else { cp }
    }

    fn met_by(&self, c: &Coefficients) -> bool {
        (self.value(c.ct, c.cp) - self.target).abs() <= TARGET_TOL * self.target.abs()
    }
}

impl Optimizer<'_> {
    /// A constrained design meets its target to [`TARGET_TOL`] of it, or the family jumps
    /// over the target where the bracket closed (a continuous family's constraint is met
    /// to round-off there): the error gives the values on either side of the jump, the
    /// members a relative `1e-7` below and above the multiplier found (the bracket closes
    /// to `MULTIPLIER_TOL`).
    pub(super) fn check_met(
        &mut self,
        objective: Objective,
        design: &Design,
    ) -> Result<(), OptimizeError> {
        let Some(constraint) = Constraint::of(objective) else {
            return Ok(());
        };
        if constraint.met_by(&design.coefficients) {
            return Ok(());
        }
        let lambda = design.multiplier;
        let step = 1e-7 * lambda.max(MULTIPLIER_TOL);
        let before = self.member(lambda - step)?;
        let after = self.member(lambda + step)?;
        Err(OptimizeError::FamilyJumps {
            quantity: constraint.quantity,
            target: constraint.target,
            lambda,
            before: constraint.value(before.ct, before.cp),
            after: constraint.value(after.ct, after.cp),
        })
    }

    /// The multiplier `lambda` that Newton's iteration found for a constrained objective,
    /// checked: where its member misses the target (the family's analytic slope is wrong
    /// where a station sits on a kink of a table polar, so Newton's steps can shrink
    /// before the constraint is met), the root is found again by bisection of the
    /// constraint alone in `[lo, hi]` (its value falls along the family), to 1e-13 of the
    /// multiplier. [`Optimizer::check_met`] then tells a jump from a root.
    pub(super) fn settled(
        &mut self,
        objective: Objective,
        lambda: f64,
        lo: f64,
        hi: f64,
    ) -> Result<f64, OptimizeError> {
        let Some(constraint) = Constraint::of(objective) else {
            return Ok(lambda);
        };
        let m = self.member(lambda)?;
        if constraint.met_by(&Coefficients { ct: m.ct, cp: m.cp }) {
            return Ok(lambda);
        }
        let (mut lo, mut hi) = (lo, hi);
        while hi - lo > 1e-13 * hi {
            let mid = 0.5 * (lo + hi);
            let m = self.member(mid)?;
            let residual = constraint.value(m.ct, m.cp) - constraint.target;
            if residual == 0.0 {
                return Ok(mid);
            }
            // The constraint falls with lambda: above the target, the root is further on.
            if residual > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        // The end nearer the target.
        let (a, b) = (self.member(lo)?, self.member(hi)?);
        let miss = |m: &Member| (constraint.value(m.ct, m.cp) - constraint.target).abs();
        Ok(if miss(&a) <= miss(&b) { lo } else { hi })
    }

    /// Whether a constrained `design` meets its target (see [`Optimizer::check_met`]).
    pub(super) fn meets(objective: Objective, design: &Design) -> bool {
        target_miss(objective, design).is_none()
    }
}

/// Where a constrained `design` misses its target by more than [`TARGET_TOL`]: the
/// quantity, the target and the design's value.
pub(crate) fn target_miss(
    objective: Objective,
    design: &Design,
) -> Option<(&'static str, f64, f64)> {
    let c = Constraint::of(objective)?;
    (!c.met_by(&design.coefficients)).then(|| {
        (
            c.quantity,
            c.target,
            c.value(design.coefficients.ct, design.coefficients.cp),
        )
    })
}
