//! The displaced wake settled for one solve (`docs/model.md` §4d): the wake's advance ratio
//! `l_w` equal to the advance `L(l_w)` that the loading the solve finds at `l_w` sheds
//! ([`shed_advance`]: where every station thrusts, `l_w eta_i = J/pi`), by a secant
//! iteration on the residual started at `J/pi`; the sections' Mach and Reynolds numbers
//! follow the local speed `W` of the last solve. Settled means the residual, the step and
//! the section speeds all below 1e-10; otherwise the wake is refused with its last residual.

use super::{Station, StripError, StripModel, Wake};
use crate::numerics::anderson::Anderson;
use std::borrow::Cow;
use std::f64::consts::PI;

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
/// The differences of iterates that Anderson's acceleration of the settling wake mixes
/// (`Settling::step`).
const ANDERSON_DEPTH: usize = 4;
/// The largest residual (relative in `l`, absolute in `W/V0`) at which Anderson's
/// acceleration is used: farther from the fixed point, the plain iteration (a deeply
/// stalled or near-static blade's iterates jump by tens of percent, where an
/// extrapolation from them may leave the velocity triangle's reach).
const ANDERSON_FROM: f64 = 0.01;
/// The Mach number below which an iterate's section speeds are held (`Settling::subsonic_speeds`).
const TRANSIENT_MACH: f64 = 0.999;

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
        let p = &self.propeller;
        let tip_loss = self
            .options
            .tip_loss
            .at_wake_pitch(p.blades, wake_advance)?;
        let mut stations = Vec::with_capacity(self.stations.len());
        for (s, &r) in self.stations.iter().zip(speeds) {
            let mut d = Station::with_flow(
                p,
                &self.condition,
                &tip_loss,
                self.options.compressibility,
                (s.x, s.quadrature_weight),
                s.polar.mach * r,
                s.reynolds * r,
            )?;
            d.extra_drag = s.extra_drag;
            d.make_inviscid(self.inviscid);
            d.displace(wake_advance);
            stations.push(d);
        }
        Ok(Self {
            propeller: self.propeller.clone(),
            condition: self.condition,
            options: super::ModelOptions {
                wake: Wake::Displaced,
                ..self.options
            },
            stations,
            tip_loss,
            inviscid: self.inviscid,
            wake_advance,
            section_speeds: speeds.to_vec(),
        })
    }

    /// `frozen` (this model displaced before, by [`displaced_at`](Self::displaced_at))
    /// moved in place to wake advance ratio `wake_advance` and section speeds `speeds`:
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
        mut solve: impl FnMut(&StripModel) -> Result<T, E>,
        lifts: impl Fn(&T, &StripModel) -> Vec<f64>,
    ) -> Result<(Cow<'_, StripModel>, T), E> {
        let (mut models, t) =
            settle_wakes(&[self], &[start], |m| solve(m[0]), |t, _, m| lifts(t, m))?;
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
        // Each wake iteration's shift from the last one's (the wakes move less each time).
        let mut guess = guess;
        let shift_at = |m: &StripModel| {
            let shift = match guess {
                Some(g) => m.collective_shift_near(blade, target, g),
                None => m.collective_shift(blade, target),
            }?;
            guess = Some(shift);
            Ok::<_, StripError>(shift)
        };
        self.settle_wake(start, shift_at, |&shift, m| m.lifts(&blade.beta, shift))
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

/// One model's settling wake: its advance ratio, the history of its iterates, the
/// section speeds and the last residual of the closure.
struct Settling {
    l0: f64,
    /// The wake advance ratios the tip-loss model takes (Goldstein's pitch table).
    range: (f64, f64),
    l: f64,
    /// The joint iteration's history (`Settling::step`) and the advance ratio that scales
    /// its first component (the first iterate's).
    anderson: Anderson,
    scale: f64,
    /// The largest component of the joint residual `G(z) - z` at the last iterate.
    norm: f64,
    /// The secant's last point `(l, L(l) - l)`: its step where Anderson's is no iterate.
    last: Option<(f64, f64)>,
    /// The last solve's section speeds `W/V0` (the images of the frozen model's).
    speeds: Vec<f64>,
    /// `L(l)/l - 1` at the last solve: how far the wake is from its own loading's.
    residual: f64,
    /// Whether the last frozen model held a section below its speed.
    held: bool,
}

/// The wake advance ratio that a loading sheds (`docs/model.md` §4d): the mean of every
/// station's local advance `x tan(phi)` (at its induced helix angle `phi`), weighted by
/// the magnitude of the station's inviscid thrust,
///
/// `L = sum_i w_i |Tc_i| x_i tan(phi_i) / sum_i w_i |Tc_i| = sum_i w_i sgn(Tc_i) Pc_i / (pi sum_i w_i |Tc_i|)`
///
/// (an inviscid element has `Pc/Tc = pi x tan(phi)`). Where every station thrusts, this is
/// `CP_i/(pi CT_i)`, i.e. `l_w eta_i = J/pi` (XROTOR's theory notes, after Theodorsen); it
/// does not contain `J`, so it holds at zero speed (the hover limit: the wake carried by
/// the induced velocity alone); and as the loading goes to zero, from either side, every
/// `phi_i` goes to the undisturbed `phi0_i` and `L` to the light wake's `J/pi`, where
/// `CP_i/(pi CT_i)` grows without bound as the thrust goes to zero. With no thrust at any
/// station, `J/pi`.
///
/// Writes each station's local speed `W/V0` into `speeds` and returns, with `L`, the
/// largest relative difference from the speeds the model's sections were taken at.
fn shed_advance(model: &StripModel, lifts: &[f64], speeds: &mut [f64]) -> (f64, f64) {
    let (mut thrust, mut power) = (0.0, 0.0);
    let mut moved: f64 = 0.0;
    let used = &model.section_speeds;
    for (((s, &cl), r), &u) in model
        .stations
        .iter()
        .zip(lifts)
        .zip(speeds.iter_mut())
        .zip(used)
    {
        let (tc, pc, w) = s.inviscid_loading(cl);
        thrust += s.quadrature_weight * tc.abs();
        power += s.quadrature_weight * tc.signum() * pc;
        moved = moved.max((w / u - 1.0).abs());
        *r = w;
    }
    let shed = if thrust > 0.0 {
        power / (PI * thrust)
    } else {
        model.condition.advance_ratio / PI
    };
    (shed, moved)
}

/// What to do about a wake beyond the tip-loss model's pitches (`StripError::WakeBeyondRange`)
/// whose loading sheds `shed`.
pub fn beyond_hint(shed: f64) -> &'static str {
    if shed <= 0.0 {
        "a loading that carries its wake back through the disk (the flow reversed, a braking blade near static) is outside the model"
    } else {
        "Prandtl's tip loss (--tip-loss prandtl) takes any wake pitch"
    }
}

/// `speeds` (`W/V0` per station) each held below Mach [`TRANSIENT_MACH`], and whether any
/// was (`Settling::subsonic_speeds`).
fn subsonic(model: &StripModel, speeds: &[f64]) -> (Vec<f64>, bool) {
    let mut held = false;
    let out = model
        .stations
        .iter()
        .zip(speeds)
        .map(|(s, &r)| {
            let most = TRANSIENT_MACH / s.polar.mach;
            if s.polar.mach > 0.0 && r > most {
                held = true;
                most
            } else {
                r
            }
        })
        .collect();
    (out, held)
}

impl Settling {
    /// The next advance ratio and how far the section speeds moved, from the solve's lifts
    /// at `model` (this wake's frozen model). The wake's advance ratio and the section
    /// speeds are one fixed point `z = G(z)`, `z = (l/l_1, W_1/V0, .., W_n/V0)` and `G`
    /// the advance the loading sheds and its local speeds ([`shed_advance`]), iterated
    /// with Anderson's acceleration ([`Anderson`], depth [`ANDERSON_DEPTH`], from a
    /// residual of [`ANDERSON_FROM`] on, while it falls): plain
    /// substitution converges linearly, by a factor of 0.03 to 0.25 an iteration where the
    /// speeds couple with the wake, and a fixed point in `l` alone oscillates at high
    /// loading (Anderson's first steps are the secant's on `f(l) = L(l) - l`). Where
    /// Anderson's iterate is not a wake (a speed that is not a positive number), its history
    /// is dropped and the step is the secant's in `l` with the speeds substituted. The
    /// iterate is kept within the tip-loss model's pitches; one held there is not settled
    /// unless the residual itself vanishes ([`Settling::settled`]).
    fn step(&mut self, model: &StripModel, lifts: &[f64]) -> (f64, f64) {
        let (shed, moved) = shed_advance(model, lifts, &mut self.speeds);
        let l = self.l;
        let f = shed - l;
        self.residual = f / l;
        let secant = match self.last {
            Some((lp, fp)) if f != fp => -f * (l - lp) / (f - fp),
            _ => f,
        };
        self.last = Some((l, f));
        if !(shed.is_finite() && moved.is_finite()) {
            return (f64::NAN, moved);
        }
        let n = self.speeds.len();
        let z: Vec<f64> = std::iter::once(l / self.scale)
            .chain(model.section_speeds.iter().copied())
            .collect();
        let g: Vec<f64> = std::iter::once(shed / self.scale)
            .chain(self.speeds.iter().copied())
            .collect();
        // The residual's largest component; where it is not small or it grew, the history
        // is dropped and the step is the plain one (Anderson's extrapolation is safe only
        // where the iteration contracts, near its fixed point).
        let norm = z
            .iter()
            .zip(&g)
            .map(|(z, g)| (g - z).abs())
            .fold(0.0, f64::max);
        let mut next = vec![0.0; n + 1];
        let contracting = norm < self.norm && norm < ANDERSON_FROM;
        self.norm = norm;
        if contracting {
            self.anderson.next(&z, &g, &mut next);
        } else {
            self.anderson.restart();
        }
        let wake =
            contracting && next.iter().all(|v| v.is_finite()) && next[1..].iter().all(|&r| r > 0.0);
        let l_next = if wake {
            self.speeds.copy_from_slice(&next[1..]);
            next[0] * self.scale
        } else {
            if contracting {
                self.anderson.restart();
            }
            l + secant
        };
        (l_next.clamp(self.range.0, self.range.1), moved)
    }

    /// The error of a wake that did not settle after `iterations`: held at a bound of the
    /// tip-loss model's pitches with its loading shedding beyond it, or unsettled.
    fn not_settled(&self, model: &StripModel, iterations: usize) -> StripError {
        let (lo, hi) = self.range;
        let shed = self.l * (1.0 + self.residual);
        let beyond = (self.l <= lo && shed < lo) || (self.l >= hi && shed > hi);
        if beyond && shed.is_finite() {
            return StripError::WakeBeyondRange {
                advance_ratio: model.condition.advance_ratio,
                bound: self.l,
                shed,
                lo,
                hi,
            };
        }
        StripError::WakeNotSettled {
            advance_ratio: model.condition.advance_ratio,
            first: self.l0,
            last: self.l,
            residual: self.residual,
            iterations,
        }
    }

    /// Whether the wake has settled: the closure met (`|L(l)/l - 1|`), the step and every
    /// section speed's change all below [`SETTLED`], and no section held below its speed
    /// ([`Settling::subsonic_speeds`]).
    fn settled(&self, next: f64, moved: f64) -> bool {
        !self.held
            && self.residual.abs() <= SETTLED
            && (next / self.l - 1.0).abs() <= SETTLED
            && moved <= SETTLED
    }

    /// The section speeds `W/V0` of the next frozen model: the last solve's, each held
    /// below Mach [`TRANSIENT_MACH`] (the model takes subsonic sections) where an iterate
    /// far from the settled wake took them past it (at the undisplaced first iterate a braking tip's induced angle of -28 deg
    /// gives `W/V0 = 1/cos(alpha_i) = 1.13`, the settled wake 0.98). A wake whose settled
    /// speeds need the hold does not settle (`Settling::settled`), so the hold only
    /// carries the iteration past such an iterate; a settled section past Mach 1 is still
    /// refused.
    fn subsonic_speeds(&mut self, model: &StripModel) -> Vec<f64> {
        let (speeds, held) = subsonic(model, &self.speeds);
        self.held = held;
        speeds
    }
}

/// `solve` over several models at once (the segments of a multi-point design), each
/// model's wake settled by its own loading: `lifts(t, k, model)` gives the lift
/// coefficient at every station of model `k` in `solve`'s result `t`. For light models,
/// `solve` once on them as they are (`lifts` is not called); displaced ones are iterated
/// together until every wake has settled ([`StripModel::settle_wake`] for one).
pub fn settle_wakes<'a, T, E: From<StripError>>(
    models: &[&'a StripModel],
    starts: &[Option<&WakeState>],
    mut solve: impl FnMut(&[&StripModel]) -> Result<T, E>,
    lifts: impl Fn(&T, usize, &StripModel) -> Vec<f64>,
) -> Result<(Vec<Cow<'a, StripModel>>, T), E> {
    if models.iter().all(|m| m.options.wake == Wake::Light) {
        let t = solve(models)?;
        return Ok((models.iter().map(|&m| Cow::Borrowed(m)).collect(), t));
    }
    let mut states: Vec<Settling> = models
        .iter()
        .enumerate()
        .map(|(k, m)| {
            let l0 = m.condition.advance_ratio / PI;
            let range = match m.options.tip_loss {
                crate::aero::tiploss::TipLoss::Goldstein => crate::aero::goldstein::PITCH_RANGE,
                _ => (1e-4, f64::INFINITY),
            };
            let own = if l0 < crate::aero::goldstein::PITCH_RANGE.0 {
                START_NEAR_STATIC
            } else {
                l0
            };
            // A nearby wake's start where it fits this model (its stations, a pitch the
            // tip-loss model takes), else the light wake's.
            let start = starts.get(k).copied().flatten().filter(|w| {
                w.speeds.len() == m.stations.len()
                    && w.advance >= range.0
                    && w.advance <= range.1
                    && w.speeds.iter().all(|r| r.is_finite() && *r > 0.0)
            });
            Settling {
                l0,
                range,
                l: start.map_or(own, |w| w.advance),
                anderson: Anderson::new(ANDERSON_DEPTH),
                scale: start.map_or(own, |w| w.advance),
                norm: f64::INFINITY,
                last: None,
                speeds: start.map_or_else(|| vec![1.0; m.stations.len()], |w| w.speeds.clone()),
                residual: f64::INFINITY,
                held: false,
            }
        })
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
        if settled {
            return Ok((frozen.into_iter().map(Cow::Owned).collect(), t));
        }
    }
    // One displaced wake whose joint iteration did not settle: its root bracketed.
    if let ([m], [st]) = (models, states.as_mut_slice())
        && m.options.wake == Wake::Displaced
        && let Some((frozen, t)) = bracketed(m, st, &mut solve, &lifts)?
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

/// Section-speed solves at one wake advance ratio before it is given up (the speeds alone
/// converge by substitution, the wake frozen).
const INNER_ITERATIONS: usize = 60;
/// The fraction of each section-speed update taken in the bracketed fallback.
const RELAXATION: f64 = 0.5;
/// Steps of 5% outward from the joint iteration's last iterate in search of a sign change
/// of the closure's residual.
const BRACKET_STEPS: usize = 40;

/// The fallback of one displaced wake whose joint iteration (the secant on `l` with the
/// section speeds substituted alongside) did not settle, as where stalled sections couple
/// the speeds strongly with the wake: the residual `f(l) = L(l) - l` with the speeds
/// settled at each `l` (substitution, the wake frozen) is bracketed from the last iterate
/// outward and its root found by Brent's method (the `roots` crate). Settled as the joint
/// iteration is (the residual and the speeds within 1e-10; the speeds by half steps, see
/// [`RELAXATION`]); `None` where no bracket is
/// found or its root is a jump of the residual (a station changing branch), which the
/// caller refuses.
fn bracketed<T, E: From<StripError>>(
    model: &StripModel,
    st: &mut Settling,
    solve: &mut impl FnMut(&[&StripModel]) -> Result<T, E>,
    lifts: &impl Fn(&T, usize, &StripModel) -> Vec<f64>,
) -> Result<Option<(StripModel, T)>, E> {
    let mut speeds = st.speeds.clone();
    let mut failure: Option<E> = None;
    // The evaluation nearest the root: (l, residual, model, solve's result).
    let mut best: Option<(f64, f64, StripModel, T)> = None;
    let (lo, hi) = st.range;
    let mut f = |l: f64| -> f64 {
        if failure.is_some() || !(l >= lo && l <= hi) {
            return f64::NAN;
        }
        for _ in 0..INNER_ITERATIONS {
            let (capped, held) = subsonic(model, &speeds);
            let frozen = match model.displaced_at(l, &capped) {
                Ok(m) => m,
                Err(e) => {
                    failure = Some(e.into());
                    return f64::NAN;
                }
            };
            let t = match solve(&[&frozen]) {
                Ok(t) => t,
                Err(e) => {
                    failure = Some(e);
                    return f64::NAN;
                }
            };
            let before = speeds.clone();
            let (shed, moved) = shed_advance(&frozen, &lifts(&t, 0, &frozen), &mut speeds);
            if !(shed.is_finite() && moved.is_finite()) {
                return f64::NAN;
            }
            // Half steps: a stalled section's speed, through its Mach and Reynolds numbers,
            // can flip its lift from one solve to the next (a two-cycle of plain
            // substitution); the fixed point is the same.
            for (r, b) in speeds.iter_mut().zip(&before) {
                *r = b + RELAXATION * (*r - b);
            }
            if moved <= SETTLED && !held {
                let r = shed - l;
                if best.as_ref().is_none_or(|b| r.abs() < b.1.abs()) {
                    best = Some((l, r, frozen, t));
                }
                return r;
            }
        }
        f64::NAN
    };
    let a = st.l;
    let fa = f(a);
    if !fa.is_finite() {
        return failure.map_or(Ok(None), Err);
    }
    let factor = if fa > 0.0 { 1.05 } else { 1.0 / 1.05 };
    let mut b = a;
    let mut bracket = None;
    for _ in 0..BRACKET_STEPS {
        b *= factor;
        let fb = f(b);
        if !fb.is_finite() {
            break;
        }
        if fb.signum() != fa.signum() {
            bracket = Some(b);
            break;
        }
    }
    if let Some(b) = bracket {
        let mut convergency = roots::SimpleConvergency {
            eps: 1e-13 * a,
            max_iter: 80,
        };
        let _ = roots::find_root_brent(a.min(b), a.max(b), &mut f, &mut convergency);
    }
    if let Some(e) = failure {
        return Err(e);
    }
    Ok(best
        .filter(|(l, r, _, _)| (r / l).abs() <= SETTLED)
        .map(|(l, r, frozen, t)| {
            st.l = l;
            st.residual = r / l;
            (frozen, t)
        }))
}
