//! A segment's operating point at one aircraft weight (its condition, strip model, the
//! power or thrust it asks for, the aircraft's flight state there), and the segment's
//! optimum blade at that point (`docs/model.md` §§8, 8b).

use super::flight::SegmentDesign;
use super::{
    Aircraft, Airspeed, CrossConstraint, FlightState, Mission, MissionError, PowerSpec, Segment,
    SegmentKind, ThrustSpec,
};
use crate::aero::strip::settle::WakeState;
use crate::aero::strip::{Condition, PitchTarget, StripModel, Wake};
use crate::atmosphere::Atmosphere;
use crate::optimize::{self, Objective, Optimizer, Requirement};
use std::borrow::Cow;

fn condition(
    mission: &Mission,
    segment: &Segment,
    airspeed: f64,
) -> Result<Condition, MissionError> {
    Ok(Condition::from_speed(
        airspeed,
        segment.rpm,
        segment.altitude,
        mission.propeller.diameter,
    )?)
}

/// A segment's operating point at one aircraft weight, before any blade is chosen.
pub(super) struct SegmentPoint<'a> {
    /// Built for the point, or the segment's design model where the condition is its own.
    pub model: Cow<'a, StripModel>,
    /// The power or thrust the segment asks for (`None`: max-efficiency).
    pub requirement: Option<Requirement>,
    /// The aircraft in level flight (or at maximum endurance) there.
    pub flight: Option<FlightState>,
    /// The engine's power available there [W].
    pub available_power: Option<f64>,
    /// Air density at the segment's altitude [kg/m3].
    pub density: f64,
}

/// The operating point of `segment` with the aircraft `aircraft` (the mission's, at the
/// weight it has there); `cd0` is known for every segment but dashes when the aircraft
/// needs it. `built` is a model of the mission's propeller and options built before for
/// this segment (its design's): where its condition is the point's (a segment flown at a
/// set airspeed, whose weight changes only what it asks), it serves as it is.
pub(super) fn segment_point<'a>(
    mission: &Mission,
    segment: &Segment,
    cd0: Option<f64>,
    aircraft: Option<&Aircraft>,
    built: Option<&'a StripModel>,
) -> Result<SegmentPoint<'a>, MissionError> {
    let atmosphere = Atmosphere::at(segment.altitude)?;
    let rho = atmosphere.density;
    let d = mission.propeller.diameter;
    let endurance = match (segment.airspeed, aircraft, cd0) {
        (Airspeed::Endurance, Some(a), Some(c)) => Some(a.endurance(rho, c)),
        _ => None,
    };
    let cond = match segment.airspeed {
        Airspeed::Speed(v) => condition(mission, segment, v)?,
        Airspeed::AdvanceRatio(j) => Condition::new(j, segment.rpm, segment.altitude)?,
        Airspeed::Endurance => {
            let state = endurance.expect("loiter has an aircraft and a CD0 (checked when loading)");
            condition(mission, segment, state.airspeed)?
        }
        Airspeed::Takeoff => {
            let (a, spec) = aircraft
                .zip(segment.takeoff)
                .expect("a take-off has an aircraft and its run (checked when loading)");
            // The design speed follows from the weight and the wing alone (no drag).
            let field = super::takeoff::Field::new(a, 0.0, rho, spec);
            condition(mission, segment, field.design_speed())?
        }
    };
    let v = cond.airspeed(d);
    let model = match built {
        Some(m) if m.condition == cond => Cow::Borrowed(m),
        _ => Cow::Owned(StripModel::new(
            &mission.propeller,
            &cond,
            &mission.options,
        )?),
    };
    // At zero speed there is no flight to hold: a static segment gives its power or thrust
    // (a level flight, a loiter or a climb at zero speed is refused).
    let needs_flight = matches!(
        segment.thrust,
        Some(ThrustSpec::LevelFlight | ThrustSpec::Endurance | ThrustSpec::Climb { .. })
    );
    if v <= 0.0 && needs_flight {
        return Err(crate::input::InputError::field(
            "speed",
            "0: a level flight, a loiter or a climb needs an airspeed above zero; a static segment is a power or thrust segment at zero speed".into(),
        )
        .into());
    }
    let level = match (aircraft, cd0) {
        (Some(a), Some(c)) if v > 0.0 => Some(a.level_flight(rho, v, c)),
        _ => None,
    };
    let requirement = match (segment.power, segment.thrust) {
        (Some(PowerSpec::Power(p)), _) => Some(Requirement::Power(p)),
        (Some(PowerSpec::Coefficient(c)), _) => Some(Requirement::PowerCoefficient(c)),
        (Some(PowerSpec::Available), _) => mission
            .engine
            .map(|e| Requirement::Power(e.available_power(rho))),
        (_, Some(ThrustSpec::Thrust(t))) => Some(Requirement::Thrust(t)),
        (_, Some(ThrustSpec::Coefficient(c))) => Some(Requirement::ThrustCoefficient(c)),
        (_, Some(ThrustSpec::LevelFlight)) => level.map(|f| Requirement::Thrust(f.drag)),
        (_, Some(ThrustSpec::Endurance)) => endurance.map(|f| Requirement::Thrust(f.drag)),
        (_, Some(ThrustSpec::Climb { sin_gamma })) => level
            .zip(aircraft)
            .map(|(f, a)| Requirement::Thrust(f.drag + a.weight * sin_gamma)),
        (None, None) => None,
    };
    Ok(SegmentPoint {
        model,
        requirement,
        // A take-off's design point is on the ground: no flight to hold there.
        flight: match segment.kind {
            SegmentKind::Loiter => endurance,
            SegmentKind::Takeoff => None,
            _ => level,
        },
        available_power: mission.engine.map(|e| e.available_power(rho)),
        density: rho,
    })
}

/// The optimum at a segment's point: its objective and blade.
pub(super) fn optimum(
    segment: &Segment,
    point: &SegmentPoint,
) -> Result<(Objective, optimize::Design), MissionError> {
    optimum_near(segment, point, None)
}

/// The optimum at a segment's point, from the multiplier `guess` of a nearby point's
/// optimum (the previous step of a flight), see [`optimize::optimize_near`].
pub(super) fn optimum_near(
    segment: &Segment,
    point: &SegmentPoint,
    guess: Option<f64>,
) -> Result<(Objective, optimize::Design), MissionError> {
    optimum_near_reusing(segment, point, (guess, None), &mut None).map(|(o, d, _)| (o, d))
}

/// [`optimum_near`] by `optimizer`, kept by the caller from one call to the next: where the
/// point's model is one it shares with the calls before (a flight's steps at a segment
/// flown at a set airspeed borrow the segment's model) and the wake is the light one (its
/// model does not move with the blade), the optimiser of that model is reused, so that its
/// stations' bracketing searches and lifts carry over from step to step (the same roots, to
/// the stations' tolerance). Otherwise a fresh one, and the wake settled from `wake` (a
/// nearby optimum's, `near = (multiplier, wake)`); returned with the wake it settled.
pub(super) fn optimum_near_reusing<'m>(
    segment: &Segment,
    point: &SegmentPoint<'m>,
    near: (Option<f64>, Option<&WakeState>),
    optimizer: &mut Option<Optimizer<'m>>,
) -> Result<(Objective, optimize::Design, Option<WakeState>), MissionError> {
    let (guess, wake) = near;
    let objective = match (segment.kind, point.requirement) {
        (SegmentKind::MaxEfficiency, _) => Objective::MaxEfficiency,
        (_, Some(r)) => r.objective(&point.model),
        (_, None) => unreachable!("segments are validated when loading"),
    };
    let shared = match &point.model {
        Cow::Borrowed(m) if m.options.wake == Wake::Light => Some(*m),
        _ => None,
    };
    let mut settled = None;
    let found = match shared {
        Some(m) => {
            if optimizer
                .as_ref()
                .is_some_and(|o| !std::ptr::eq(o.model(), m))
            {
                *optimizer = None;
            }
            optimizer
                .get_or_insert_with(|| Optimizer::new(m))
                .optimize_near(objective, guess)
        }
        None => {
            optimize::optimize_settled_near(&point.model, objective, guess, wake).map(|(m, d)| {
                settled = m.wake_state();
                d
            })
        }
    };
    let design = found.map_err(|e| match point.requirement {
        Some(r) => r.explain(&point.model, e),
        None => e,
    })?;
    Ok((objective, design, settled))
}

/// Designs one segment with the aircraft `aircraft` (at the weight it has there).
pub(super) fn design_segment(
    mission: &Mission,
    segment: &Segment,
    cd0: Option<f64>,
    aircraft: Option<&Aircraft>,
) -> Result<SegmentDesign, MissionError> {
    let point = segment_point(mission, segment, cd0, aircraft, None)?;
    let (objective, design, wake) = optimum_near_reusing(segment, &point, (None, None), &mut None)?;
    let flight = match (segment.kind, aircraft) {
        (SegmentKind::Dash, Some(a)) => {
            let cond = &point.model.condition;
            let d = mission.propeller.diameter;
            let thrust = design.coefficients.ct * cond.thrust_scale(d);
            Some(a.cd0_from_thrust(point.density, cond.airspeed(d), thrust))
        }
        _ => point.flight,
    };
    let target = match segment.evaluate {
        CrossConstraint::Thrust => PitchTarget::ThrustCoefficient(design.coefficients.ct),
        CrossConstraint::Power => PitchTarget::PowerCoefficient(design.coefficients.cp),
    };
    let mut out = SegmentDesign {
        segment: segment.clone(),
        model: point.model.into_owned(),
        objective,
        design,
        flight,
        target,
        available_power: point.available_power,
        wake,
        takeoff: None,
    };
    // A take-off's own blade flown through its run: its time is the segment's, and the
    // blade that cannot take the aircraft off leaves no mission to study.
    if let Some(field) = aircraft
        .zip(cd0)
        .and_then(|(a, c)| segment.takeoff_field(a, c))
    {
        out.takeoff = Some(
            super::takeoff::flown::fly(&out, &field, &out.design.blade, None)
                .map_err(MissionError::Takeoff)?,
        );
    }
    Ok(out)
}
