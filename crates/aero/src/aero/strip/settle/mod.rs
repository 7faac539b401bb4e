//! The displaced wake settled for one solve (`docs/model.md` §4d): the wake's advance ratio
//! `l_w` equal to the advance `L(l_w)` that the loading the solve finds at `l_w` sheds
//! ([`shed_advance`]: where every station thrusts, `l_w eta_i = J/pi`), by a secant
//! iteration on the residual started at `J/pi`; the sections' Mach and Reynolds numbers
//! follow the local speed `W` of the last solve. Settled means the residual, the step and
//! the section speeds all below 1e-10; otherwise the wake is refused with its last residual.

use super::{StripError, StripModel, Wake};
use std::borrow::Cow;

mod bracketed;
mod closure;

use bracketed::bracketed;
use closure::Settling;
pub use closure::beyond_hint;

/// Iterations of the wake's advance ratio before it is refused as unsettled: ordinary
/// loadings settle in 4 to 8; a deeply braking blade, whose section speeds couple strongly
/// with the wake, converges linearly (measured: the TBM blade at 20 deg and J = 2.9 halves
/// its residual every two iterations and settles in about 70).
const MAX_ITERATIONS: usize = 120;
/// Relative change of `l_w` and of every station's `W/V0` below which the wake has
/// settled: the solve at the last `l_w` is then consistent with its own loading to that
/// fraction (far below the 0.5% between peers; 1e-10 is reached in 4-8 iterations).
const SETTLED: f64 = 1e-10;
/// The first wake advance ratio of an advance ratio below the light wake's range
/// (`condition::MIN_ADVANCE_RATIO`, `J/pi < 0.02`): a propeller near static settles its
/// wake from the induced velocity alone, some 0.03 to 0.1 (`docs/model.md` §4d).
pub const START_NEAR_STATIC: f64 = 0.05;
/// Newton steps on the collective per wake iteration of `StripModel::settled_shift`, after
/// the first frozen wake's full solve: the shift is then within the square of the wake's
/// last move of its own solution, and the two converge together (measured on the ISR
/// patrol: one step 911 M instructions, two 885 M, against 969 M solving the pitch in full
/// at every wake iteration).
const JOINED_STEPS: usize = 2;

/// Where a displaced wake stands: its advance ratio `l_w` and its stations' section
/// speeds `W/V0`. A settled wake's is the start of a nearby solve's (the next step of a
/// mission, a re-pitch): it settles in fewer iterations than from the light wake's `J/pi`.
#[derive(Debug, Clone, PartialEq)]
pub struct WakeState {
    pub advance: f64,
    pub speeds: Vec<f64>,
}

impl StripModel {
    /// The wake this model's stations are frozen at, for the displaced model (`None` for
    /// the light one).
    pub fn wake_state(&self) -> Option<WakeState> {
        (self.options.wake == Wake::Displaced && !self.section_speeds.is_empty()).then(|| {
            WakeState {
                advance: self.wake_advance,
                speeds: self.section_speeds.clone(),
            }
        })
    }

    /// The model with its wake displaced to advance ratio `wake_advance` (`l_w`) and the
    /// station sections taken at `speeds[i] = W/V0` times the helical speed.
    pub fn displaced_at(&self, wake_advance: f64, speeds: &[f64]) -> Result<Self, StripError> {
        let mut frozen = Self {
            options: super::ModelOptions {
                wake: Wake::Displaced,
                ..self.options
            },
            section_speeds: speeds.to_vec(),
            ..self.clone()
        };
        self.redisplace(&mut frozen, wake_advance, speeds)?;
        Ok(frozen)
    }

    /// `frozen` (a copy of this model, displaced or not) moved in place to wake advance ratio `wake_advance` and section speeds `speeds`:
    /// the same model as `displaced_at(wake_advance, speeds)`, without allocating its
    /// stations again.
    fn redisplace(
        &self,
        frozen: &mut StripModel,
        wake_advance: f64,
        speeds: &[f64],
    ) -> Result<(), StripError> {
        let p = &self.propeller;
        let tip_loss = self
            .options
            .tip_loss
            .at_wake_pitch(p.blades, wake_advance)?;
        for ((d, s), &r) in frozen.stations.iter_mut().zip(&self.stations).zip(speeds) {
            d.redisplace(
                p,
                &tip_loss,
                self.options.compressibility,
                (s.polar.mach * r, s.reynolds * r),
                wake_advance,
            )?;
        }
        frozen.tip_loss = tip_loss;
        frozen.wake_advance = wake_advance;
        frozen.section_speeds.copy_from_slice(speeds);
        Ok(())
    }

    /// `solve` at the settled wake: for the light model `solve(self)` once; for the
    /// displaced one, `solve` at `l_w` from `J/pi` until `l_w` and the local speeds settle,
    /// the loading taken from `lifts` (the lift coefficient at every station of `solve`'s
    /// result at the frozen model; not asked for the light model). Where the loading's
    /// inviscid thrust or power is not positive, `l_w = J/pi`.
    /// The iteration starts from `start` where one is given (a nearby solve's settled
    /// wake, [`wake_state`](Self::wake_state)).
    pub fn settle_wake<T, E: From<StripError>>(
        &self,
        start: Option<&WakeState>,
        solve: impl FnMut(&StripModel) -> Result<T, E>,
        lifts: impl Fn(&T, &StripModel) -> Vec<f64>,
    ) -> Result<(Cow<'_, StripModel>, T), E> {
        self.settle_wake_until(start, solve, lifts, |_| true)
    }

    /// [`settle_wake`](Self::settle_wake) whose solve is itself iterated alongside the
    /// wake: settled only where `done(result)` too (the solve converged at the last
    /// frozen model).
    pub fn settle_wake_until<T, E: From<StripError>>(
        &self,
        start: Option<&WakeState>,
        mut solve: impl FnMut(&StripModel) -> Result<T, E>,
        lifts: impl Fn(&T, &StripModel) -> Vec<f64>,
        done: impl Fn(&T) -> bool,
    ) -> Result<(Cow<'_, StripModel>, T), E> {
        let (mut models, t) = settle_wakes(
            &[self],
            &[start],
            |m| solve(m[0]),
            |t, _, m| lifts(t, m),
            done,
        )?;
        Ok((models.swap_remove(0), t))
    }

    /// The lift coefficient at every station of blade angles `beta` turned by `shift`.
    pub fn lifts(&self, beta: &[f64], shift: f64) -> Vec<f64> {
        self.stations
            .iter()
            .zip(beta)
            .map(|(s, b)| s.lift_at_blade_angle(b + shift))
            .collect()
    }

    /// The collective shift that makes `blade` meet `target` at the wake it sheds there,
    /// with the model at that wake: [`collective_shift`](Self::collective_shift) (or, from
    /// `guess`, [`collective_shift_near`](Self::collective_shift_near)) at a frozen wake,
    /// settled (`docs/model.md` §4d).
    /// The wake's iteration starts from `start` where one is given.
    pub fn settled_shift(
        &self,
        blade: &super::Blade,
        target: super::PitchTarget,
        guess: Option<f64>,
        start: Option<&WakeState>,
    ) -> Result<(Cow<'_, StripModel>, f64), StripError> {
        // The first frozen wake's shift solved; after it, the shift and the wake iterated
        // together, one Newton step on the shift per wake iteration from the last one's
        // (`collective_step`): settled where the wake has and the shift meets the target at
        // the last frozen model.
        if self.options.wake == Wake::Light {
            let shift = match guess {
                Some(g) => self.collective_shift_near(blade, target, g)?,
                None => self.collective_shift(blade, target)?,
            };
            return Ok((Cow::Borrowed(self), shift));
        }
        // The last frozen wake's shift.
        let mut next: Option<f64> = None;
        let shift_at = |m: &StripModel| {
            // At most JOINED_STEPS Newton steps at each later frozen wake: the wake
            // follows the shift they reach (its lifts solved again) or the shift that met
            // the target (the step's own lifts).
            if let Some(mut shift) = next {
                let mut lifts = vec![0.0; m.stations.len()];
                let mut stepped = true;
                for _ in 0..JOINED_STEPS {
                    match m.collective_step(blade, target, shift, &mut lifts) {
                        Some(step) if step.met => {
                            next = Some(shift);
                            return Ok((shift, true, lifts));
                        }
                        Some(step) => shift = step.next,
                        None => {
                            stepped = false;
                            break;
                        }
                    }
                }
                if stepped {
                    next = Some(shift);
                    return Ok((shift, false, m.lifts(&blade.beta, shift)));
                }
            }
            let shift = match next.or(guess) {
                Some(g) => m.collective_shift_near(blade, target, g)?,
                None => m.collective_shift(blade, target)?,
            };
            next = Some(shift);
            Ok::<_, StripError>((shift, true, m.lifts(&blade.beta, shift)))
        };
        self.settle_wake_until(
            start,
            shift_at,
            |(_, _, lifts), _| lifts.clone(),
            |&(_, met, _)| met,
        )
        .map(|(m, (shift, _, _))| (m, shift))
    }

    /// The model at the wake that blade angles `beta` turned by `shift` settle (the
    /// analysis of a given blade).
    pub fn settled_for(&self, beta: &[f64], shift: f64) -> Result<Cow<'_, StripModel>, StripError> {
        self.settle_wake(
            None,
            |_| Ok::<_, StripError>(()),
            |(), m| m.lifts(beta, shift),
        )
        .map(|(m, ())| m)
    }
}

/// `solve` over several models at once (the segments of a multi-point design), each
/// model's wake settled by its own loading: `lifts(t, k, model)` gives the lift
/// coefficient at every station of model `k` in `solve`'s result `t`. For light models,
/// `solve` once on them as they are (`lifts` is not called); displaced ones are iterated
/// together until every wake has settled and `done(t)` ([`StripModel::settle_wake`] for
/// one).
pub fn settle_wakes<'a, T, E: From<StripError>>(
    models: &[&'a StripModel],
    starts: &[Option<&WakeState>],
    mut solve: impl FnMut(&[&StripModel]) -> Result<T, E>,
    lifts: impl Fn(&T, usize, &StripModel) -> Vec<f64>,
    done: impl Fn(&T) -> bool,
) -> Result<(Vec<Cow<'a, StripModel>>, T), E> {
    if models.iter().all(|m| m.options.wake == Wake::Light) {
        let t = solve(models)?;
        return Ok((models.iter().map(|&m| Cow::Borrowed(m)).collect(), t));
    }
    let mut states: Vec<Settling> = models
        .iter()
        .enumerate()
        .map(|(k, m)| Settling::start(m, starts.get(k).copied().flatten()))
        .collect();
    // Each model's frozen wake, built at the first iteration and moved in place after.
    let mut frozen: Vec<StripModel> = Vec::with_capacity(models.len());
    for iteration in 1..=MAX_ITERATIONS {
        for (k, (m, st)) in models.iter().zip(&mut states).enumerate() {
            if m.options.wake == Wake::Light {
                if iteration == 1 {
                    frozen.push((*m).clone());
                }
                continue;
            }
            let speeds = st.subsonic_speeds(m);
            if iteration == 1 {
                frozen.push(m.displaced_at(st.l, &speeds)?);
            } else {
                m.redisplace(&mut frozen[k], st.l, &speeds)?;
            }
        }
        let refs: Vec<&StripModel> = frozen.iter().collect();
        let t = solve(&refs)?;
        let mut settled = true;
        for (k, (m, st)) in frozen.iter().zip(&mut states).enumerate() {
            if m.options.wake == Wake::Light {
                continue;
            }
            let (next, moved) = st.step(m, &lifts(&t, k, m));
            // A loading past the velocity triangle's reach (a local speed that is not a
            // positive number): no wake settles it.
            if !(next.is_finite() && moved.is_finite())
                || st.speeds.iter().any(|r| !(r.is_finite() && *r > 0.0))
            {
                return Err(st.not_settled(m, iteration).into());
            }
            settled &= st.settled(next, moved);
            st.l = next;
        }
        if settled && done(&t) {
            return Ok((frozen.into_iter().map(Cow::Owned).collect(), t));
        }
    }
    // One displaced wake whose joint iteration did not settle: its root bracketed.
    if let ([m], [st]) = (models, states.as_mut_slice())
        && m.options.wake == Wake::Displaced
        && let Some((frozen, t)) = bracketed(m, st, &mut solve, &lifts, &done)?
    {
        return Ok((vec![Cow::Owned(frozen)], t));
    }
    let unsettled = models
        .iter()
        .zip(&states)
        .find(|(m, _)| m.options.wake == Wake::Displaced);
    Err(match unsettled {
        Some((m, st)) => st.not_settled(m, MAX_ITERATIONS),
        None => StripError::WakeNotSettled {
            advance_ratio: f64::NAN,
            first: f64::NAN,
            last: f64::NAN,
            residual: f64::NAN,
            iterations: MAX_ITERATIONS,
        },
    }
    .into())
}
