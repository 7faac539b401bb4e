//! One evaluation of a blade at a fuel step: the blade (or the step's own optimum, for
//! variable twist) flown at the segment's condition at the step's weight.

use super::Flights;
use crate::aero::strip::settle::WakeState;
use crate::aero::strip::{Blade, PitchTarget, StripModel};
use crate::mission::flight::{CrossValues, SegmentDesign, fly_at_near, lost_power_at, pitch_guess};
use crate::mission::point::{optimum_near_reusing, segment_point};
use crate::mission::{CrossConstraint, CrossFailure, MissionError};
use crate::optimize::Optimizer;

/// What one evaluation gives: shaft power [W], lost power `P - T V` [W], thrust [N] and
/// the engine's available power [W].
#[derive(Debug, Clone)]
pub(super) struct Evaluated {
    pub(super) power: f64,
    pub(super) lost: f64,
    pub(super) thrust: f64,
    pub(super) available: Option<f64>,
    /// The collective shift the blade took [rad].
    pub(super) shift: f64,
    /// The multiplier of the step's own optimum (the variable-twist blade's).
    pub(super) multiplier: Option<f64>,
    /// The displaced wake the flown blade shed, and the one its optimum shed (the
    /// variable-twist blade's): where the next step's wakes start.
    pub(super) wake: Option<WakeState>,
    pub(super) optimum_wake: Option<WakeState>,
}

pub(super) type Evaluation = Result<Evaluated, CrossFailure>;

fn at_weight(e: MissionError) -> CrossFailure {
    CrossFailure::AtWeight {
        message: e.to_string(),
    }
}

impl<'a> Flights<'a> {
    /// Flies `blade` (`None`: variable twist) through segment `k` at weight `weight` [N];
    /// within the engine's power when `limited` (a step), or not (the estimate of a
    /// step's power that places its midpoint).
    /// `previous` is the blade's evaluation at a nearby weight (the previous step), a warm
    /// start for its shift and its optimum's multiplier.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn evaluate<'m>(
        &self,
        k: usize,
        blade: Option<&Blade>,
        base: &'m StripModel,
        extra_drag: Option<&[f64]>,
        weight: f64,
        limited: bool,
        previous: Option<&Evaluated>,
        optimizer: &mut Option<Optimizer<'m>>,
    ) -> Evaluation
    where
        'a: 'm,
    {
        let designs: &'a [SegmentDesign] = self.designs;
        let d = &designs[k];
        let segment = &d.segment;
        let values = |v: CrossValues, lost: f64, available: Option<f64>, optimum| {
            let (multiplier, optimum_wake) = match optimum {
                Some((m, w)) => (Some(m), w),
                None => (None, None),
            };
            Evaluated {
                power: v.power,
                lost,
                thrust: v.thrust,
                available,
                shift: v.shift,
                multiplier,
                wake: v.wake,
                optimum_wake,
            }
        };
        let aircraft = self.mission.aircraft.map(|a| a.with_weight(weight));
        if !segment.depends_on_weight() || aircraft.is_none() {
            let b = blade.unwrap_or(&d.design.blade);
            let v = fly_at_near(
                base,
                d.target,
                d.flight,
                d.available_power,
                b,
                Some(pitch_guess(d, b)),
                previous.and_then(|p| p.wake.as_ref()).or(d.wake.as_ref()),
            )?;
            let lost = lost_power_at(base, &v);
            return Ok(values(v, lost, d.available_power, None));
        }
        let mut point = segment_point(
            self.mission,
            segment,
            self.cd0,
            aircraft.as_ref(),
            Some(base),
        )
        .map_err(at_weight)?;
        // A model built afresh for the step (its condition moved with the weight) takes
        // the flap's drag too.
        if let (Some(extra), std::borrow::Cow::Owned(m)) = (extra_drag, &mut point.model) {
            for (s, e) in m.stations.iter_mut().zip(extra) {
                s.extra_drag = *e;
            }
        }
        let requirement = point
            .requirement
            .expect("a weight-dependent segment has a thrust requirement");
        let own = match (blade, segment.evaluate) {
            (Some(_), CrossConstraint::Thrust) => None,
            // From the previous step's optimum, else the segment's design (at its mean
            // weight), which is near every step's.
            _ => {
                let guess = previous.and_then(|p| p.multiplier);
                let wake = previous
                    .and_then(|p| p.optimum_wake.as_ref())
                    .or(d.wake.as_ref());
                let (_, design, wake) = optimum_near_reusing(
                    segment,
                    &point,
                    (guess.or(Some(d.design.multiplier)), wake),
                    optimizer,
                )
                .map_err(at_weight)?;
                Some((design, wake))
            }
        };
        let target = match (&own, segment.evaluate) {
            (Some((o, _)), CrossConstraint::Power) => {
                PitchTarget::PowerCoefficient(o.coefficients.cp)
            }
            _ => requirement.pitch_target(&point.model),
        };
        let flown = match (blade, &own) {
            (Some(b), _) => b,
            (None, Some((o, _))) => &o.blade,
            (None, None) => unreachable!("the variable-twist blade has its optimum"),
        };
        // The step's own optimum meets its constraint at its design pitch (shift 0); a
        // fixed blade is re-pitched from its shift at the previous step.
        // Its wake is the optimum's, a fixed blade's near the one it shed at the step before.
        let (guess, wake) = match (blade, &own) {
            (None, Some((_, w))) => (Some(0.0), w.as_ref()),
            (None, None) => (Some(0.0), None),
            (Some(b), _) => (
                Some(previous.map_or_else(|| pitch_guess(d, b), |p| p.shift)),
                previous.and_then(|p| p.wake.as_ref()).or(d.wake.as_ref()),
            ),
        };
        let v = fly_at_near(
            &point.model,
            target,
            point.flight,
            point.available_power.filter(|_| limited),
            flown,
            guess,
            wake,
        )?;
        let lost = lost_power_at(&point.model, &v);
        let optimum = own.map(|(o, w)| (o.multiplier, w));
        Ok(values(v, lost, point.available_power, optimum))
    }
}
