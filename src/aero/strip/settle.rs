//! The displaced wake settled for one solve (`docs/model.md` §4d): the wake's advance ratio
//! `l_w` with `l_w eta_i = J/pi`, `eta_i = J CT_i/CP_i` the inviscid efficiency of the
//! loading that the solve finds at that `l_w`, by a secant iteration started at `J/pi`
//! (the plain fixed point `l_w = (J/pi)/eta_i` oscillates at high loading); the sections'
//! Mach and Reynolds numbers follow the local speed `W` of the last solve.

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
        let stations = self
            .stations
            .iter()
            .zip(speeds)
            .map(|(s, &r)| {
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
                Ok(d)
            })
            .collect::<Result<Vec<_>, StripError>>()?;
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
    /// displaced one, `solve` at `l_w` from `J/pi` until `l_w` and the local speeds settle.
    /// `solve` returns its result and the lift coefficient at every station. Where the
    /// loading's inviscid thrust or power is not positive, `l_w = J/pi`.
    pub fn settle_wake<T, E: From<StripError>>(
        &self,
        mut solve: impl FnMut(&StripModel) -> Result<(T, Vec<f64>), E>,
    ) -> Result<(Cow<'_, StripModel>, T), E> {
        if self.options.wake == Wake::Light {
            let (t, _) = solve(self)?;
            return Ok((Cow::Borrowed(self), t));
        }
        let j = self.condition.advance_ratio;
        let l0 = j / PI;
        let mut speeds = vec![1.0; self.stations.len()];
        let mut l = l0;
        let mut last: Option<(f64, f64)> = None;
        let mut undisplaced = false;
        for _ in 0..MAX_ITERATIONS {
            let model = self.displaced_at(l, &speeds)?;
            let (t, lifts) = solve(&model)?;
            let (mut cti, mut cpi) = (0.0, 0.0);
            let mut moved: f64 = 0.0;
            for ((s, &cl), r) in model.stations.iter().zip(&lifts).zip(&mut speeds) {
                let (tc, pc) = s.inviscid_integrands(cl);
                cti += s.quadrature_weight * tc;
                cpi += s.quadrature_weight * pc;
                let w = s.speed_ratio(cl);
                moved = moved.max((w / *r - 1.0).abs());
                *r = w;
            }
            let next = if cti > 0.0 && cpi > 0.0 && !undisplaced {
                let eta = j * cti / cpi;
                let f = l * eta - l0;
                let step = match last {
                    Some((lp, fp)) if f != fp => -f * (l - lp) / (f - fp),
                    _ => l0 / eta - l,
                };
                last = Some((l, f));
                // The inviscid efficiency is at most 1, so l_w >= J/pi.
                (l + step).clamp(l0, 20.0 * l0)
            } else {
                undisplaced = true;
                l0
            };
            if (next / l - 1.0).abs() <= SETTLED && moved <= SETTLED {
                return Ok((Cow::Owned(model), t));
            }
            l = next;
        }
        Err(StripError::WakeNotSettled {
            advance_ratio: j,
            first: l0,
            last: l,
            iterations: MAX_ITERATIONS,
        }
        .into())
    }

    /// The lift coefficient at every station of blade angles `beta` turned by `shift`.
    pub fn lifts(&self, beta: &[f64], shift: f64) -> Vec<f64> {
        self.stations
            .iter()
            .zip(beta)
            .map(|(s, b)| s.lift_at_blade_angle(b + shift))
            .collect()
    }

    /// The model at the wake that blade angles `beta` turned by `shift` settle (the
    /// analysis of a given blade).
    pub fn settled_for(&self, beta: &[f64], shift: f64) -> Result<Cow<'_, StripModel>, StripError> {
        if self.options.wake == Wake::Light {
            return Ok(Cow::Borrowed(self));
        }
        self.settle_wake(|m| Ok::<_, StripError>(((), m.lifts(beta, shift))))
            .map(|(m, ())| m)
    }
}
