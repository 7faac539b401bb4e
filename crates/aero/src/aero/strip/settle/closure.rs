//! One displaced wake's settling iteration: the advance ratio its loading sheds (the
//! closure, [`shed_advance`]), the joint iteration of the wake's advance ratio and its
//! sections' speeds ([`Settling`]), and its end (settled, or refused with its last residual).

use super::{SETTLED, WakeState};
use crate::aero::strip::{StripError, StripModel};
use crate::numerics::anderson::Anderson;
use std::f64::consts::PI;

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

/// One model's settling wake: its advance ratio, the history of its iterates, the
/// section speeds and the last residual of the closure.
pub(super) struct Settling {
    l0: f64,
    /// The wake advance ratios the tip-loss model takes (Goldstein's pitch table).
    pub(super) range: (f64, f64),
    pub(super) l: f64,
    /// The joint iteration's history (`Settling::step`) and the advance ratio that scales
    /// its first component (the first iterate's).
    pub(super) anderson: Anderson,
    pub(super) scale: f64,
    /// The largest component of the joint residual `G(z) - z` at the last iterate.
    pub(super) norm: f64,
    /// The secant's last point `(l, L(l) - l)`: its step where Anderson's is no iterate.
    pub(super) last: Option<(f64, f64)>,
    /// The last solve's section speeds `W/V0` (the images of the frozen model's).
    pub(super) speeds: Vec<f64>,
    /// `L(l)/l - 1` at the last solve: how far the wake is from its own loading's.
    pub(super) residual: f64,
    /// Whether the last frozen model held a section below its speed.
    pub(super) held: bool,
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
pub(super) fn shed_advance(model: &StripModel, lifts: &[f64], speeds: &mut [f64]) -> (f64, f64) {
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
pub(super) fn subsonic(model: &StripModel, speeds: &[f64]) -> (Vec<f64>, bool) {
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
    /// The iteration of `model`'s wake from `start` where it fits the model (its
    /// stations, a pitch the tip-loss model takes), else from the light wake's `J/pi`
    /// (near static, [`START_NEAR_STATIC`](super::START_NEAR_STATIC)) with the section
    /// speeds at 1.
    pub(super) fn start(model: &StripModel, start: Option<&WakeState>) -> Self {
        let m = model;
        let l0 = m.condition.advance_ratio / PI;
        let range = match m.options.tip_loss {
            crate::aero::tiploss::TipLoss::Goldstein => crate::aero::goldstein::PITCH_RANGE,
            _ => (1e-4, f64::INFINITY),
        };
        let own = if l0 < crate::aero::goldstein::PITCH_RANGE.0 {
            super::START_NEAR_STATIC
        } else {
            l0
        };
        let start = start.filter(|w| {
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
    }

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
    pub(super) fn step(&mut self, model: &StripModel, lifts: &[f64]) -> (f64, f64) {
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
    pub(super) fn not_settled(&self, model: &StripModel, iterations: usize) -> StripError {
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
    pub(super) fn settled(&self, next: f64, moved: f64) -> bool {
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
    pub(super) fn subsonic_speeds(&mut self, model: &StripModel) -> Vec<f64> {
        let (speeds, held) = subsonic(model, &self.speeds);
        self.held = held;
        speeds
    }
}
