//! A blade flown at a segment: the segment with its optimum blade, and any blade
//! re-pitched to the segment's constraint (`docs/model.md` §7).

use super::{CrossFailure, FlightState, Segment};
use crate::aero::strip::settle::WakeState;
use crate::aero::strip::{Blade, Coefficients, PitchTarget, StripModel};
use crate::optimize::{Design, Objective};

/// A segment with its optimum blade.
#[derive(Debug, Clone)]
pub struct SegmentDesign {
    pub segment: Segment,
    pub model: StripModel,
    pub objective: Objective,
    pub design: Design,
    /// The aircraft in level flight at this segment, where the aircraft defines it.
    pub flight: Option<FlightState>,
    /// What other blades must meet here.
    pub target: PitchTarget,
    /// The engine's power available at the segment [W], when the mission has an engine.
    pub available_power: Option<f64>,
    /// The displaced wake the segment's optimum sheds (`None` in the light wake): where
    /// the wake of every blade flown here starts, to the same thrust or power.
    pub wake: Option<WakeState>,
    /// A take-off segment's own blade through its run (`mission::takeoff`).
    pub takeoff: Option<super::takeoff::TakeoffRun>,
}

impl SegmentDesign {
    /// The model at the wake the optimum sheds (`model` itself in the light wake): where the
    /// design's own stations are read.
    pub fn design_model(
        &self,
    ) -> Result<std::borrow::Cow<'_, StripModel>, crate::aero::strip::StripError> {
        match &self.wake {
            Some(w) => Ok(std::borrow::Cow::Owned(
                self.model.displaced_at(w.advance, &w.speeds)?,
            )),
            None => Ok(std::borrow::Cow::Borrowed(&self.model)),
        }
    }

    /// Airspeed [m/s].
    pub fn airspeed(&self) -> f64 {
        self.model.condition.airspeed(self.model.propeller.diameter)
    }

    /// Thrust [N] and shaft power [W] of coefficients `c` at this segment.
    pub fn dimensional(&self, c: Coefficients) -> (f64, f64) {
        let cond = &self.model.condition;
        let d = self.model.propeller.diameter;
        (c.ct * cond.thrust_scale(d), c.cp * cond.power_scale(d))
    }
}

/// One blade flown at one segment.
#[derive(Debug, Clone, PartialEq)]
pub struct CrossValues {
    /// Collective shift from the blade's design pitch [rad].
    pub shift: f64,
    pub coefficients: Coefficients,
    pub efficiency: f64,
    pub thrust: f64,
    pub power: f64,
    /// Blade angle at 0.75 after re-pitching [rad].
    pub beta_75: f64,
    /// The displaced wake the blade sheds there (`None` in the light wake): the start of
    /// a nearby flight's (the next step's).
    pub wake: Option<WakeState>,
}

/// Flies `blade` at the segment of `design`, re-pitched to its target: by Newton's method
/// from the shift that gives it the segment's own optimum's blade angle at x = 0.75
/// ([`pitch_guess`]), falling back to the bracketed search.
pub fn fly(design: &SegmentDesign, blade: &Blade) -> Result<CrossValues, CrossFailure> {
    fly_near(design, blade, Some(pitch_guess(design, blade)))
}

/// The shift [rad] that turns `blade` to the blade angle at x = 0.75 of the segment's own
/// optimum, which meets the segment's target at its design pitch: where a blade must be
/// re-pitched to meet the same target, to first order (exactly 0 for the optimum itself).
pub fn pitch_guess(design: &SegmentDesign, blade: &Blade) -> f64 {
    design.design.blade.beta_75 - blade.beta_75
}

/// As [`fly`], the pitch found by Newton's method from the shift `guess` where one is
/// given (see [`fly_at_near`]).
pub fn fly_near(
    design: &SegmentDesign,
    blade: &Blade,
    guess: Option<f64>,
) -> Result<CrossValues, CrossFailure> {
    fly_at_near(
        &design.model,
        design.target,
        design.flight,
        design.available_power,
        blade,
        guess,
        design.wake.as_ref(),
    )
}

/// Flies `blade` at `model`'s condition, re-pitched to `target`: refused above the
/// aircraft's `cl_max` (in `flight`) and beyond the engine's `available_power` [W].
pub fn fly_at(
    model: &StripModel,
    target: PitchTarget,
    flight: Option<FlightState>,
    available_power: Option<f64>,
    blade: &Blade,
) -> Result<CrossValues, CrossFailure> {
    fly_at_near(model, target, flight, available_power, blade, None, None)
}

/// As [`fly_at`], the pitch found by Newton's method from the shift `guess` where one is
/// given (a blade designed at the point itself: 0), falling back to the bracketed search,
/// and the displaced wake settled from `wake` where one is given (a nearby flight's).
pub fn fly_at_near(
    model: &StripModel,
    target: PitchTarget,
    flight: Option<FlightState>,
    available_power: Option<f64>,
    blade: &Blade,
    guess: Option<f64>,
    wake: Option<&WakeState>,
) -> Result<CrossValues, CrossFailure> {
    if let Some(f) = flight
        && let Some(cl_max) = f.cl_max
        && f.cl > cl_max
    {
        return Err(CrossFailure::AboveClMax { cl: f.cl, cl_max });
    }
    // At the wake this blade sheds here (the displaced wake; the light one is the model's).
    let (model, shift) = model.settled_shift(blade, target, guess, wake)?;
    let c = model.coefficients(&blade.beta, shift);
    let (cond, d) = (&model.condition, model.propeller.diameter);
    let (thrust, power) = (c.ct * cond.thrust_scale(d), c.cp * cond.power_scale(d));
    // A blade designed at the rated power meets it to the solver's tolerance (1e-9).
    if let Some(available) = available_power
        && power > available * (1.0 + 1e-9)
    {
        let hp = crate::units::HORSEPOWER;
        return Err(CrossFailure::EnginePower {
            needed_hp: power / hp,
            available_hp: available / hp,
        });
    }
    Ok(CrossValues {
        shift,
        coefficients: c,
        efficiency: c.efficiency(model.advance_ratio()),
        thrust,
        power,
        beta_75: blade.beta_75 + shift,
        wake: model.wake_state(),
    })
}

/// Lost power `P - T V` [W] of a flown blade at a segment (Lock's power loss, Eq. 33).
pub fn lost_power(design: &SegmentDesign, v: &CrossValues) -> f64 {
    lost_power_at(&design.model, v)
}

/// Lost power `P - T V` [W] of a blade flown at `model`'s condition.
pub fn lost_power_at(m: &StripModel, v: &CrossValues) -> f64 {
    v.coefficients.lost_power(m.advance_ratio()) * m.condition.power_scale(m.propeller.diameter)
}
