//! Collective pitch: the shift of a whole blade that meets a power or thrust coefficient
//! (`docs/model.md` §7), as a constant-speed propeller re-pitches.

use super::{Blade, Coefficients, StripError, StripModel};
use crate::numerics::{self, Bracket};

/// What a collective pitch change must meet (`docs/model.md` §7).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PitchTarget {
    PowerCoefficient(f64),
    ThrustCoefficient(f64),
    /// Blade angle at x = 0.75 [rad].
    BladeAngle75(f64),
}

impl PitchTarget {
    /// The coefficient held (`CP` at a power target, else `CT`) and its goal; `None` for a
    /// blade angle, which is no coefficient.
    fn held(self, c: &Coefficients) -> Option<(f64, f64)> {
        match self {
            PitchTarget::PowerCoefficient(v) => Some((c.cp, v)),
            PitchTarget::ThrustCoefficient(v) => Some((c.ct, v)),
            PitchTarget::BladeAngle75(_) => None,
        }
    }

    /// Whether coefficients `c` meet the target: the held coefficient within 1e-12 of its
    /// goal (relative, or of 1e-3 for a goal near zero), with positive thrust.
    fn is_met(self, c: &Coefficients) -> bool {
        self.held(c).is_some_and(|(v, goal)| {
            thrusts(self, c.ct) && (v - goal).abs() <= 1e-12 * goal.abs().max(1e-3)
        })
    }
}

/// Whether a pitch that gives `ct` is a propulsive solution for `target`: positive thrust,
/// or, for a thrust target of zero (the edge of the propulsive range), zero to round-off.
fn thrusts(target: PitchTarget, ct: f64) -> bool {
    ct > 0.0 || (target == PitchTarget::ThrustCoefficient(0.0) && ct.abs() <= 1e-15)
}

/// One Newton step on the collective (`StripModel::collective_step`): whether the shift it
/// was taken from meets the target, and the shift to try next.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PitchStep {
    pub met: bool,
    pub next: f64,
}

/// Largest collective shift tried when solving for a pitch [deg].
const PITCH_REACH_DEG: f64 = 45.0;

impl StripModel {
    /// The collective shift meeting `target`, by Newton's method from `guess` (a nearby
    /// solution, e.g. the last one of an outer iteration); falls back to
    /// [`collective_shift`](Self::collective_shift) when Newton does not settle on a
    /// propulsive solution where the constrained quantity rises with pitch.
    pub fn collective_shift_near(
        &self,
        blade: &Blade,
        target: PitchTarget,
        guess: f64,
    ) -> Result<f64, StripError> {
        self.newton_shift(blade, target, guess, true)
    }

    /// [`collective_shift_near`](Self::collective_shift_near) from a guess predicted to
    /// first order (e.g. from the shift's linearised slope in the blade angles): refined by
    /// at least one Newton step even where it meets the target already, so that the shift
    /// is as accurate as one found from afar (a guess within the target's tolerance of
    /// 1e-12 may still be off by that much, and the lost power with it).
    pub fn collective_shift_refined(
        &self,
        blade: &Blade,
        target: PitchTarget,
        guess: f64,
    ) -> Result<f64, StripError> {
        self.newton_shift(blade, target, guess, false)
    }

    /// Newton's method from `guess`, which is the answer as it stands when
    /// `accept_guess` and it meets the target.
    /// One step of Newton's method on the collective, for a solve joined with an outer
    /// iteration (a settling wake, `settle::settled_shift`): `blade` evaluated at `shift`,
    /// its stations' lift coefficients written into `lifts`, and whether `shift` meets
    /// `target` there to the tolerance of
    /// [`collective_shift_near`](Self::collective_shift_near) (1e-12 relative, with
    /// positive thrust), with the next shift to try (`shift` itself where it meets it; else
    /// a Newton step of at most 0.05 rad). `None` where the slope is not positive (the
    /// caller then solves the pitch in full).
    pub fn collective_step(
        &self,
        blade: &Blade,
        target: PitchTarget,
        shift: f64,
        lifts: &mut [f64],
    ) -> Option<PitchStep> {
        if matches!(target, PitchTarget::BladeAngle75(_)) {
            return None;
        }
        let (c, d) = self.coefficients_slopes_lifts(&blade.beta, shift, Some(lifts));
        let (value, goal) = target.held(&c)?;
        let (f, df) = (value - goal, target.held(&d)?.0);
        if target.is_met(&c) {
            return Some(PitchStep {
                met: true,
                next: shift,
            });
        }
        (df > 0.0).then(|| PitchStep {
            met: false,
            next: shift - (f / df).clamp(-0.05, 0.05),
        })
    }

    fn newton_shift(
        &self,
        blade: &Blade,
        target: PitchTarget,
        guess: f64,
        accept_guess: bool,
    ) -> Result<f64, StripError> {
        if let PitchTarget::BladeAngle75(b) = target {
            return Ok(b - blade.beta_75);
        }
        let met = |c: &Coefficients| target.is_met(c);
        let mut shift = guess;
        for k in 0..20 {
            let (c, d) = self.coefficients_and_slopes(&blade.beta, shift);
            let (Some((value, goal)), Some((slope, _))) = (target.held(&c), target.held(&d)) else {
                break;
            };
            let (f, df) = (value - goal, slope);
            // A guess that meets the target already (a blade at its own design point) is
            // the answer as it stands, not moved by round-off.
            if k == 0 && accept_guess && met(&c) {
                return Ok(shift);
            }
            if df.is_nan() || df <= 0.0 {
                break;
            }
            let step = (f / df).clamp(-0.05, 0.05);
            shift -= step;
            // After a Newton step below 1e-9 rad the shift is off by about its square
            // (round-off); the constraint is checked there.
            if step.abs() < 1e-9 {
                if met(&self.coefficients(&blade.beta, shift)) {
                    return Ok(shift);
                }
                break;
            }
        }
        self.collective_shift(blade, target)
    }

    /// The collective shift [rad] that makes `blade` meet `target`: the propulsive solution
    /// nearest the blade's own pitch. The shift is stepped outwards from zero in both
    /// directions (0.5 deg steps, up to 45 deg); a sign change counts only where the
    /// constrained quantity *rises* with pitch and the blade gives positive thrust there,
    /// and it is solved by Brent's method. Far from its pitch the quartic polar has
    /// spurious branches (a windmilling blade at a large negative shift absorbs power again
    /// through drag), which this rules out.
    pub fn collective_shift(&self, blade: &Blade, target: PitchTarget) -> Result<f64, StripError> {
        let (quantity, goal) = match target {
            PitchTarget::BladeAngle75(b) => return Ok(b - blade.beta_75),
            PitchTarget::PowerCoefficient(cp) => ("power coefficient CP", cp),
            PitchTarget::ThrustCoefficient(ct) => ("thrust coefficient CT", ct),
        };
        let value = |shift: f64| {
            let c = self.coefficients(&blade.beta, shift);
            match target {
                PitchTarget::PowerCoefficient(_) => c.cp,
                _ => c.ct,
            }
        };
        let reach = PITCH_REACH_DEG.to_radians();
        let residual = |shift: f64| value(shift) - goal;
        // A rising crossing in [lo, hi] (lo < hi), solved and checked for thrust.
        let solve = |lo: f64, flo: f64, hi: f64, fhi: f64| -> Option<f64> {
            if !(flo < 0.0 && fhi >= 0.0) {
                return None;
            }
            let root = numerics::brent(
                residual,
                Bracket {
                    a: lo,
                    fa: flo,
                    b: hi,
                    fb: fhi,
                },
                1e-13,
            )?;
            thrusts(target, self.coefficients(&blade.beta, root).ct).then_some(root)
        };
        let f0 = residual(0.0);
        if f0 == 0.0 && thrusts(target, self.coefficients(&blade.beta, 0.0).ct) {
            return Ok(0.0);
        }
        let step = 0.5f64.to_radians();
        let steps = (reach / step).round() as usize;
        let (mut up, mut down) = ((0.0, f0), (0.0, f0));
        for k in 1..=steps {
            let (a, b) = (step * k as f64, -step * k as f64);
            let (fa, fb) = (residual(a), residual(b));
            if let Some(root) = solve(up.0, up.1, a, fa).or_else(|| solve(b, fb, down.0, down.1)) {
                return Ok(root);
            }
            (up, down) = ((a, fa), (b, fb));
        }
        // The propulsive range, for the message: the quantity where the blade thrusts, over
        // samples every 0.25 deg and at each pitch of zero thrust between two of them
        // (Brent's method on CT), where the least propulsive power lies.
        let at = |shift: f64| {
            let c = self.coefficients(&blade.beta, shift);
            let v = match target {
                PitchTarget::PowerCoefficient(_) => c.cp,
                _ => c.ct,
            };
            (v, c.ct)
        };
        let mut propulsive: Option<(f64, f64)> = None;
        let mut include = |v: f64| {
            if v.is_finite() {
                propulsive = Some(propulsive.map_or((v, v), |(lo, hi)| (lo.min(v), hi.max(v))));
            }
        };
        let mut last: Option<(f64, f64)> = None;
        for k in 0..=360 {
            let shift = -reach + 2.0 * reach * k as f64 / 360.0;
            let (v, ct) = at(shift);
            if thrusts(target, ct) {
                include(v);
            }
            if let Some((a, ct_a)) = last
                && (ct_a < 0.0) != (ct < 0.0)
                && let Some(edge) = numerics::brent(
                    |s| self.coefficients(&blade.beta, s).ct,
                    Bracket {
                        a,
                        fa: ct_a,
                        b: shift,
                        fb: ct,
                    },
                    1e-13,
                )
            {
                include(at(edge).0);
            }
            last = Some((shift, ct));
        }
        Err(StripError::Unreachable {
            quantity,
            target: goal,
            propulsive,
            reach: PITCH_REACH_DEG,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::strip::beech_takeoff_model;

    #[test]
    fn collective_shift_meets_the_target_and_newton_agrees() {
        let model = beech_takeoff_model();
        let blade = model.table_blade().unwrap();
        let own = model.coefficients(&blade.beta, 0.0);
        for (target, value) in [
            (PitchTarget::PowerCoefficient(own.cp * 1.2), own.cp * 1.2),
            (PitchTarget::ThrustCoefficient(own.ct * 0.8), own.ct * 0.8),
        ] {
            let shift = model.collective_shift(&blade, target).unwrap();
            let c = model.coefficients(&blade.beta, shift);
            let got = match target {
                PitchTarget::PowerCoefficient(_) => c.cp,
                _ => c.ct,
            };
            assert!((got - value).abs() < 1e-10 * value, "{got} against {value}");
            assert!(c.ct > 0.0);
            let near = model
                .collective_shift_near(&blade, target, shift + 0.01)
                .unwrap();
            assert!((near - shift).abs() < 1e-9, "{near} against {shift}");
        }
    }

    /// A guess off by a shift that moves `CP` by 3e-13 of itself meets the target's
    /// tolerance (1e-12): `collective_shift_near` takes it as it stands, while
    /// `collective_shift_refined` takes a Newton step from it, which lands within round-off
    /// of the root (its error is the guess's squared times the curvature, 1e-26 rad; the
    /// bound allows a tenth of the guess's error, far above round-off's 1e-16 rad).
    #[test]
    fn a_refined_shift_takes_a_newton_step_from_a_guess_that_meets_the_target() {
        let model = beech_takeoff_model();
        let blade = model.table_blade().unwrap();
        let own = model.coefficients(&blade.beta, 0.0);
        let target = PitchTarget::PowerCoefficient(own.cp * 1.2);
        // The root: Brent's, polished by two Newton steps written out here.
        let mut shift = model.collective_shift(&blade, target).unwrap();
        for _ in 0..2 {
            let (c, slope) = model.coefficients_and_slopes(&blade.beta, shift);
            shift -= (c.cp - own.cp * 1.2) / slope.cp;
        }
        let (c, slope) = model.coefficients_and_slopes(&blade.beta, shift);
        let off = 3e-13 * c.cp / slope.cp;
        let guess = shift + off;
        let near = model.collective_shift_near(&blade, target, guess).unwrap();
        assert_eq!(
            near, guess,
            "the guess meets the target and is taken as it stands"
        );
        let refined = model
            .collective_shift_refined(&blade, target, guess)
            .unwrap();
        assert!(
            (refined - shift).abs() <= 0.1 * off.abs(),
            "refined {refined:e} against the root {shift:e}, the guess {guess:e}"
        );
    }

    #[test]
    fn blade_angle_target_is_a_plain_shift() {
        let model = beech_takeoff_model();
        let blade = model.table_blade().unwrap();
        let shift = model
            .collective_shift(&blade, PitchTarget::BladeAngle75(blade.beta_75 + 0.1))
            .unwrap();
        assert!((shift - 0.1).abs() < 1e-15);
    }

    #[test]
    fn an_unreachable_power_states_the_range() {
        let model = beech_takeoff_model();
        let blade = model.table_blade().unwrap();
        match model.collective_shift(&blade, PitchTarget::PowerCoefficient(50.0)) {
            Err(StripError::Unreachable {
                propulsive: Some((min, max)),
                ..
            }) => assert!(min < max && max < 50.0),
            other => panic!("expected Unreachable, got {other:?}"),
        }
    }

    /// A power too small to thrust with (issue 39, item 8: "20 hp" refused with a range that
    /// contained it) is refused with the propulsive range, whose least is the power at the
    /// pitch of zero thrust: found here independently, by bisection on CT, to within the
    /// range's own solve of zero thrust (1e-13 rad).
    #[test]
    fn a_power_too_small_to_thrust_states_the_least_propulsive_one() {
        let model = beech_takeoff_model();
        let blade = model.table_blade().unwrap();
        let err = model
            .collective_shift(&blade, PitchTarget::PowerCoefficient(1e-4))
            .unwrap_err();
        let StripError::Unreachable {
            propulsive: Some((min, _)),
            ..
        } = err
        else {
            panic!("expected Unreachable with a range, got {err:?}");
        };
        assert!(err.to_string().contains("brake or windmill"), "{err}");
        let ct = |shift: f64| model.coefficients(&blade.beta, shift).ct;
        let (mut lo, mut hi) = (-45f64.to_radians(), 0.0);
        assert!(ct(lo) < 0.0 && ct(hi) > 0.0);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if ct(mid) > 0.0 { hi = mid } else { lo = mid }
        }
        let at_zero_thrust = model.coefficients(&blade.beta, hi).cp;
        assert!(
            min >= at_zero_thrust * (1.0 - 1e-9),
            "{min} < {at_zero_thrust}"
        );
        assert!(
            min <= at_zero_thrust * 1.03 + 1e-6,
            "{min} against {at_zero_thrust}"
        );
    }
}
