//! The displaced wake settled for one solve (`docs/model.md` §4d): the wake's advance ratio
//! `l_w` with `l_w eta_i = J/pi`, `eta_i = J CT_i/CP_i` the inviscid efficiency of the
//! loading that the solve finds at that `l_w`, by a secant iteration started at `J/pi`
//! (the plain fixed point `l_w = (J/pi)/eta_i` oscillates at high loading); the sections'
//! Mach and Reynolds numbers follow the local speed `W` of the last solve. A loading with
//! no positive inviscid thrust or power keeps the undisplaced wake and the speed `V0`.

use super::{Station, StripError, StripModel, Wake};
use std::borrow::Cow;
use std::f64::consts::PI;

/// Iterations of the wake's advance ratio before it is refused as unsettled.
const MAX_ITERATIONS: usize = 40;
/// Relative change of `l_w` and of every station's `W/V0` below which the wake has
/// settled: the solve at the last `l_w` is then consistent with its own loading to that
/// fraction (far below the 0.5% between peers; 1e-10 is reached in 4-8 iterations).
const SETTLED: f64 = 1e-10;

impl StripModel {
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
        })
    }

    /// `solve` at the settled wake: for the light model `solve(self)` once; for the
    /// displaced one, `solve` at `l_w` from `J/pi` until `l_w` and the local speeds settle,
    /// the loading taken from `lifts` (the lift coefficient at every station of `solve`'s
    /// result at the frozen model; not asked for the light model). Where the loading's
    /// inviscid thrust or power is not positive, `l_w = J/pi`.
    pub fn settle_wake<T, E: From<StripError>>(
        &self,
        mut solve: impl FnMut(&StripModel) -> Result<T, E>,
        lifts: impl Fn(&T, &StripModel) -> Vec<f64>,
    ) -> Result<(Cow<'_, StripModel>, T), E> {
        let (mut models, t) = settle_wakes(&[self], |m| solve(m[0]), |t, _, m| lifts(t, m))?;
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
    pub fn settled_shift(
        &self,
        blade: &super::Blade,
        target: super::PitchTarget,
        guess: Option<f64>,
    ) -> Result<(Cow<'_, StripModel>, f64), StripError> {
        let shift_at = |m: &StripModel| match guess {
            Some(g) => m.collective_shift_near(blade, target, g),
            None => m.collective_shift(blade, target),
        };
        self.settle_wake(shift_at, |&shift, m| m.lifts(&blade.beta, shift))
    }

    /// The model at the wake that blade angles `beta` turned by `shift` settle (the
    /// analysis of a given blade).
    pub fn settled_for(&self, beta: &[f64], shift: f64) -> Result<Cow<'_, StripModel>, StripError> {
        self.settle_wake(|_| Ok::<_, StripError>(()), |(), m| m.lifts(beta, shift))
            .map(|(m, ())| m)
    }
}

/// One model's settling wake: its advance ratio, the secant's last point, the section
/// speeds, and whether it fell back to `J/pi`.
struct Settling {
    l0: f64,
    /// The largest wake advance ratio the tip-loss model takes.
    reach: f64,
    l: f64,
    last: Option<(f64, f64)>,
    speeds: Vec<f64>,
    undisplaced: bool,
}

impl Settling {
    /// The next advance ratio and how far the section speeds moved, from the solve's lifts
    /// at `model` (this wake's frozen model).
    fn step(&mut self, model: &StripModel, lifts: &[f64]) -> (f64, f64) {
        let j = model.condition.advance_ratio;
        let (mut cti, mut cpi) = (0.0, 0.0);
        let mut ratios = Vec::with_capacity(lifts.len());
        for (s, &cl) in model.stations.iter().zip(lifts) {
            let (tc, pc, w) = s.inviscid_loading(cl);
            cti += s.quadrature_weight * tc;
            cpi += s.quadrature_weight * pc;
            ratios.push(w);
        }
        let propulsive = cti > 0.0 && cpi > 0.0 && !self.undisplaced;
        let mut moved: f64 = 0.0;
        for (&w, r) in ratios.iter().zip(&mut self.speeds) {
            // A loading that gives no inviscid thrust or takes no inviscid power (a braking
            // or windmilling blade): the wake undisplaced and the sections at V0.
            let w = if propulsive { w } else { 1.0 };
            moved = moved.max((w / *r - 1.0).abs());
            *r = w;
        }
        let (l, l0) = (self.l, self.l0);
        let next = if propulsive {
            let eta = j * cti / cpi;
            let f = l * eta - l0;
            let step = match self.last {
                Some((lp, fp)) if f != fp => -f * (l - lp) / (f - fp),
                _ => l0 / eta - l,
            };
            self.last = Some((l, f));
            // The inviscid efficiency is at most 1, so l_w >= J/pi; at most 20 J/pi (an
            // inviscid efficiency of 5%) and within Goldstein's pitches.
            (l + step).clamp(l0, (20.0 * l0).min(self.reach).max(l0))
        } else {
            self.undisplaced = true;
            l0
        };
        (next, moved)
    }
}

/// `solve` over several models at once (the segments of a multi-point design), each
/// model's wake settled by its own loading: `lifts(t, k, model)` gives the lift
/// coefficient at every station of model `k` in `solve`'s result `t`. For light models,
/// `solve` once on them as they are (`lifts` is not called); displaced ones are iterated
/// together until every wake has settled ([`StripModel::settle_wake`] for one).
pub fn settle_wakes<'a, T, E: From<StripError>>(
    models: &[&'a StripModel],
    mut solve: impl FnMut(&[&StripModel]) -> Result<T, E>,
    lifts: impl Fn(&T, usize, &StripModel) -> Vec<f64>,
) -> Result<(Vec<Cow<'a, StripModel>>, T), E> {
    if models.iter().all(|m| m.options.wake == Wake::Light) {
        let t = solve(models)?;
        return Ok((models.iter().map(|&m| Cow::Borrowed(m)).collect(), t));
    }
    let mut states: Vec<Settling> = models
        .iter()
        .map(|m| {
            let l0 = m.condition.advance_ratio / PI;
            Settling {
                l0,
                reach: match m.options.tip_loss {
                    crate::aero::tiploss::TipLoss::Goldstein => {
                        crate::aero::goldstein::PITCH_RANGE.1
                    }
                    _ => f64::INFINITY,
                },
                l: l0,
                last: None,
                speeds: vec![1.0; m.stations.len()],
                undisplaced: false,
            }
        })
        .collect();
    for _ in 0..MAX_ITERATIONS {
        let frozen = models
            .iter()
            .zip(&states)
            .map(|(m, st)| {
                if m.options.wake == Wake::Light {
                    Ok((*m).clone())
                } else {
                    m.displaced_at(st.l, &st.speeds)
                }
            })
            .collect::<Result<Vec<_>, StripError>>()?;
        let refs: Vec<&StripModel> = frozen.iter().collect();
        let t = solve(&refs)?;
        let mut settled = true;
        for (k, (m, st)) in frozen.iter().zip(&mut states).enumerate() {
            if m.options.wake == Wake::Light {
                continue;
            }
            let (next, moved) = st.step(m, &lifts(&t, k, m));
            settled &= (next / st.l - 1.0).abs() <= SETTLED && moved <= SETTLED;
            st.l = next;
        }
        if settled {
            return Ok((frozen.into_iter().map(Cow::Owned).collect(), t));
        }
    }
    let (m, st) = models
        .iter()
        .zip(&states)
        .find(|(m, _)| m.options.wake == Wake::Displaced)
        .expect("a displaced model");
    Err(StripError::WakeNotSettled {
        advance_ratio: m.condition.advance_ratio,
        first: st.l0,
        last: st.l,
        iterations: MAX_ITERATIONS,
    }
    .into())
}
