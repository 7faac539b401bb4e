//! The mission study: one optimum blade per segment, then every blade flown at every
//! segment, re-pitched to meet that segment's constraint (`docs/model.md` §§7-8).

use super::flight::{CrossValues, SegmentDesign, fly, lost_power};
use super::verdict::{self, Verdict};
use super::{
    Airspeed, CrossConstraint, CrossFailure, Mission, MissionError, NoVerdict, PowerSpec, Segment,
    SegmentKind, ThrustSpec,
};
use crate::aero::strip::{Condition, PitchTarget, StripModel};
use crate::aero::warning::{HIGH_AIRCRAFT_LIFT, Warning};
use crate::atmosphere::Atmosphere;
use crate::optimize::{self, Objective, Requirement};
use rayon::prelude::*;

/// Where the aircraft's zero-lift drag coefficient came from.
#[derive(Debug, Clone, PartialEq)]
pub enum Cd0Source {
    Given,
    /// Derived from the thrust of the named dash segment.
    Dash(String),
}

/// The cross-evaluation of blade `blade` (designed at that segment index) at segment
/// `segment`; `Err` holds why no pitch meets the constraint.
#[derive(Debug, Clone, PartialEq)]
pub struct CrossPoint {
    pub blade: usize,
    pub segment: usize,
    pub result: Result<CrossValues, CrossFailure>,
}

/// Mission energy of one blade (or of the variable-twist blade).
#[derive(Debug, Clone, PartialEq)]
pub struct Energy {
    /// The fixed blade's design segment, or `None` for the variable-twist blade that takes
    /// each segment's own optimum.
    pub blade: Option<usize>,
    /// `sum t_k P_k` [J].
    pub shaft_energy: f64,
    /// Lost energy `sum t_k (P_k - T_k V_k)` [J] (Lock's power loss, Eq. 33, times time).
    pub lost_energy: f64,
    /// False when the blade cannot fly some timed segment.
    pub feasible: bool,
}

/// Everything a mission study computes.
#[derive(Debug, Clone)]
pub struct Study {
    pub name: String,
    pub propeller: crate::propeller::Propeller,
    pub options: crate::aero::strip::ModelOptions,
    pub designs: Vec<SegmentDesign>,
    pub cross: Vec<CrossPoint>,
    pub cd0: Option<(f64, Cd0Source)>,
    /// Present when at least one segment has a duration.
    pub energy: Vec<Energy>,
    /// Fixed against variable twist; `Err` says why there is none.
    pub verdict: Result<Verdict, NoVerdict>,
    /// Where the designs lie outside the model's comfort (see `aero::warning`).
    pub warnings: Vec<Warning>,
}

impl Study {
    /// Whether the mission's energy is counted in time (some segment has a duration).
    pub fn is_timed(&self) -> bool {
        super::is_timed(self.designs.iter().map(|d| &d.segment))
    }

    /// The cross point of `blade` at `segment`.
    pub fn at(&self, blade: usize, segment: usize) -> &CrossPoint {
        &self.cross[blade * self.designs.len() + segment]
    }
}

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

/// Designs one segment; `cd0` is known for every segment but dashes when the aircraft
/// needs it.
fn design_segment(
    mission: &Mission,
    segment: &Segment,
    cd0: Option<f64>,
) -> Result<SegmentDesign, MissionError> {
    let atmosphere = Atmosphere::at(segment.altitude)?;
    let rho = atmosphere.density;
    let d = mission.propeller.diameter;
    let aircraft = mission.aircraft.as_ref();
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
    };
    let v = cond.airspeed(d);
    let model = StripModel::new(&mission.propeller, &cond, &mission.options)?;
    let level = match (aircraft, cd0) {
        (Some(a), Some(c)) => Some(a.level_flight(rho, v, c)),
        _ => None,
    };
    let requirement = match (segment.power, segment.thrust) {
        (Some(PowerSpec::Power(p)), _) => Some(Requirement::Power(p)),
        (Some(PowerSpec::Coefficient(c)), _) => Some(Requirement::PowerCoefficient(c)),
        (_, Some(ThrustSpec::Thrust(t))) => Some(Requirement::Thrust(t)),
        (_, Some(ThrustSpec::Coefficient(c))) => Some(Requirement::ThrustCoefficient(c)),
        (_, Some(ThrustSpec::LevelFlight)) => level.map(|f| Requirement::Thrust(f.drag)),
        (_, Some(ThrustSpec::Endurance)) => endurance.map(|f| Requirement::Thrust(f.drag)),
        (_, Some(ThrustSpec::Climb { sin_gamma })) => level
            .zip(aircraft)
            .map(|(f, a)| Requirement::Thrust(f.drag + a.weight * sin_gamma)),
        (None, None) => None,
    };
    let objective = match (segment.kind, requirement) {
        (SegmentKind::MaxEfficiency, _) => Objective::MaxEfficiency,
        (_, Some(r)) => r.objective(&model),
        (_, None) => unreachable!("segments are validated when loading"),
    };
    let design = optimize::optimize(&model, objective)?;
    let flight = match (segment.kind, aircraft) {
        (SegmentKind::Dash, Some(a)) => {
            let thrust = design.coefficients.ct * cond.thrust_scale(d);
            Some(a.cd0_from_thrust(rho, v, thrust))
        }
        (SegmentKind::Loiter, _) => endurance,
        _ => level,
    };
    let target = match segment.evaluate {
        CrossConstraint::Thrust => PitchTarget::ThrustCoefficient(design.coefficients.ct),
        CrossConstraint::Power => PitchTarget::PowerCoefficient(design.coefficients.cp),
    };
    Ok(SegmentDesign {
        segment: segment.clone(),
        model,
        objective,
        design,
        flight,
        target,
        available_power: mission.engine.map(|e| e.available_power(rho)),
    })
}

/// The warnings of a segment's own design: its blade's sections and tip, and the
/// aircraft's lift coefficient.
fn segment_warnings(d: &SegmentDesign) -> Vec<Warning> {
    let name = &d.segment.name;
    let mut out: Vec<Warning> = d
        .model
        .warnings(&d.design.blade.beta, 0.0)
        .into_iter()
        .map(|w| Warning::InSegment {
            segment: name.clone(),
            warning: Box::new(w),
        })
        .collect();
    if let Some(f) = d.flight {
        if f.speed_limited
            && let Some(vs) = f.stall_speed
        {
            out.push(Warning::LoiterSpeedLimited {
                segment: name.clone(),
                speed_kt: f.airspeed / crate::units::KNOT,
                stall_kt: vs / crate::units::KNOT,
            });
        }
        if f.cl > HIGH_AIRCRAFT_LIFT {
            out.push(Warning::AircraftLift {
                segment: name.clone(),
                cl: f.cl,
            });
        }
    }
    out
}

/// Mission energy of flying `values[k]` (one per segment) over the timed segments.
pub fn energy_of(
    designs: &[SegmentDesign],
    values: &[Option<&CrossValues>],
    blade: Option<usize>,
) -> Energy {
    let mut e = Energy {
        blade,
        shaft_energy: 0.0,
        lost_energy: 0.0,
        feasible: true,
    };
    for (d, v) in designs.iter().zip(values) {
        let Some(t) = d.segment.duration else {
            continue;
        };
        match v {
            Some(v) => {
                e.shaft_energy += t * v.power;
                e.lost_energy += t * lost_power(d, v);
            }
            None => e.feasible = false,
        }
    }
    e
}

/// Runs the study: designs (dash segments first, since they fix CD0), then the
/// cross-evaluation of every (blade, segment) pair in parallel. Results do not depend on
/// the number of threads: every pair is computed independently and collected in order.
pub fn run(mission: &Mission) -> Result<Study, MissionError> {
    let given = mission.aircraft.as_ref().and_then(|a| a.cd0);
    let is_dash = |s: &Segment| s.kind == SegmentKind::Dash;
    let dashes: Vec<SegmentDesign> = mission
        .segments
        .par_iter()
        .filter(|s| is_dash(s))
        .map(|s| design_segment(mission, s, given).map_err(|e| e.in_segment(&s.name)))
        .collect::<Result<_, MissionError>>()?;
    let cd0 = match (given, dashes.first()) {
        (Some(c), _) => Some((c, Cd0Source::Given)),
        (None, Some(d)) => d
            .flight
            .map(|f| (f.cd0, Cd0Source::Dash(d.segment.name.clone()))),
        (None, None) => None,
    };
    // Every dash's thrust must exceed the induced drag (the first dash fixes CD0).
    for d in &dashes {
        if let Some(f) = d.flight
            && f.cd0 <= 0.0
        {
            return Err(MissionError::NonPositiveCd0 {
                segment: d.segment.name.clone(),
                cd0: f.cd0,
            });
        }
    }
    let others: Vec<SegmentDesign> = mission
        .segments
        .par_iter()
        .filter(|s| !is_dash(s))
        .map(|s| {
            design_segment(mission, s, cd0.as_ref().map(|c| c.0)).map_err(|e| e.in_segment(&s.name))
        })
        .collect::<Result<_, MissionError>>()?;
    // Back into file order.
    let (mut dash_iter, mut other_iter) = (dashes.into_iter(), others.into_iter());
    let designs: Vec<SegmentDesign> = mission
        .segments
        .iter()
        .map(|s| {
            if is_dash(s) {
                dash_iter.next()
            } else {
                other_iter.next()
            }
            .expect("one design per segment")
        })
        .collect();

    let n = designs.len();
    let cross: Vec<CrossPoint> = (0..n * n)
        .into_par_iter()
        .map(|k| {
            let (blade, segment) = (k / n, k % n);
            CrossPoint {
                blade,
                segment,
                result: fly(&designs[segment], &designs[blade].design.blade),
            }
        })
        .collect();

    let timed = super::is_timed(designs.iter().map(|d| &d.segment));
    let energy = if timed {
        let of_blade = |b: usize| -> Vec<Option<&CrossValues>> {
            (0..n)
                .map(|s| cross[b * n + s].result.as_ref().ok())
                .collect()
        };
        let own: Vec<Option<&CrossValues>> = (0..n)
            .map(|s| cross[s * n + s].result.as_ref().ok())
            .collect();
        std::iter::once(energy_of(&designs, &own, None))
            .chain((0..n).map(|b| energy_of(&designs, &of_blade(b), Some(b))))
            .collect()
    } else {
        Vec::new()
    };
    let results: Vec<Result<CrossValues, CrossFailure>> =
        cross.iter().map(|p| p.result.clone()).collect();
    let verdict = verdict::verdict(&designs, &results);
    let warnings = designs.iter().flat_map(segment_warnings).collect();
    Ok(Study {
        warnings,
        name: mission.name.clone(),
        propeller: mission.propeller.clone(),
        options: mission.options,
        designs,
        cross,
        cd0,
        energy,
        verdict,
    })
}
