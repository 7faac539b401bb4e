//! Every blade flown through the mission in file order, burning fuel (`docs/model.md` §8b).
//!
//! A timed segment of duration `t` is flown in `n` steps of `dt = t/n`. Each step is
//! evaluated at the weight of its midpoint (the midpoint rule): the weight at the step's
//! start less half the fuel the step burns at the previous evaluation's power, and burns
//! `m_fuel = sfc P dt`. The aircraft's weight decreases by `g m_fuel`. A segment whose thrust
//! or airspeed follows from the weight (level flight, maximum endurance, climb) is
//! evaluated afresh at each step: the variable-twist blade re-optimises there, a fixed
//! blade re-pitches to the thrust. Any other segment asks the same of every step, so it is
//! evaluated once. A blade that cannot fly a step ends its flight there.

use super::flight::SegmentDesign;
use super::{CrossFailure, Mission, MissionError};
use crate::aero::strip::{Blade, StripModel};
use crate::units::STANDARD_GRAVITY;
use rayon::prelude::*;

mod step;

use step::Evaluated;

/// Which blade a flight flies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FlownBlade {
    /// Each step's own optimum.
    VariableTwist,
    /// The fixed blade designed at this segment (index).
    Designed(usize),
    /// The best fixed blade of the verdict.
    BestFixed,
    /// The blade the propeller file carries (`beta` in `[propeller.span]`).
    Given,
    /// A mechanism of the file (index in `[[mechanism]]`), at its settings of each segment.
    Mechanism(usize),
}

/// What a flight flies at each segment.
#[derive(Debug, Clone, Copy)]
pub enum Flown<'b> {
    /// Each step's own optimum (the variable-twist blade).
    Optimum,
    /// One blade at every segment, re-pitched at every step.
    Fixed(&'b Blade),
    /// A mechanism: its blade at each segment (the shared shape with that segment's
    /// settings), re-pitched at every step, with its flap's drag increment at each station
    /// where it has one (`extra_drag[k]`, empty or absent without a flap).
    Settings {
        blades: &'b [Blade],
        extra_drag: &'b [Vec<f64>],
    },
}

impl<'b> Flown<'b> {
    /// The blade flown at segment `k` (`None`: the step's own optimum).
    fn blade(&self, k: usize) -> Option<&'b Blade> {
        match *self {
            Self::Optimum => None,
            Self::Fixed(b) => Some(b),
            Self::Settings { blades, .. } => blades.get(k),
        }
    }

    /// The drag increment at segment `k`'s stations, if any.
    fn extra_drag(&self, k: usize) -> Option<&'b [f64]> {
        match *self {
            Self::Settings { extra_drag, .. } => extra_drag
                .get(k)
                .map(Vec::as_slice)
                .filter(|e| e.iter().any(|&c| c != 0.0)),
            _ => None,
        }
    }
}

/// One integration step of a blade's flight: the point it is evaluated at (the step's
/// midpoint) and what the blade does there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// Aircraft mass at the step's midpoint [kg] (`None` without an aircraft).
    pub mass: Option<f64>,
    /// Shaft power [W].
    pub power: f64,
    /// Thrust [N].
    pub thrust: f64,
    /// The engine's power available there [W], when the mission has an engine.
    pub available_power: Option<f64>,
}

/// One blade's flight through one segment.
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentFuel {
    /// Integration steps (0: an untimed segment, which burns nothing).
    pub steps: usize,
    /// Every step as flown (one evaluation, no step, for an untimed segment: it is flown
    /// to check that the blade can, and burns nothing).
    pub step_table: Vec<Step>,
    /// Fuel burned [kg].
    pub fuel: f64,
    /// Aircraft mass at the segment's start and end [kg] (`None` without an aircraft).
    pub start_mass: Option<f64>,
    pub end_mass: Option<f64>,
    /// `sum P dt` [J].
    pub shaft_energy: f64,
    /// `sum (P - T V) dt` [J].
    pub lost_energy: f64,
    /// A take-off segment's run, flown by this blade (its time is the segment's).
    pub takeoff: Option<super::takeoff::TakeoffRun>,
}

/// One blade's flight through the mission.
#[derive(Debug, Clone, PartialEq)]
pub struct FuelFlight {
    pub blade: FlownBlade,
    /// Per segment, in file order; `Err` at the segment the blade could not fly, and
    /// after it.
    pub segments: Vec<Result<SegmentFuel, CrossFailure>>,
}

impl FuelFlight {
    /// Whether the blade flies every segment.
    pub fn feasible(&self) -> bool {
        self.segments.iter().all(Result::is_ok)
    }

    /// The mission total of `f` over the segments, when the blade flies them all.
    pub fn total(&self, f: impl Fn(&SegmentFuel) -> f64) -> Option<f64> {
        self.segments.iter().map(|s| s.as_ref().ok().map(&f)).sum()
    }

    /// Mission fuel [kg].
    pub fn fuel(&self) -> Option<f64> {
        self.total(|s| s.fuel)
    }

    /// The segment where the blade's flight fails, and why (`None`: it flies them all).
    pub fn first_failure(&self) -> Option<(usize, CrossFailure)> {
        self.segments
            .iter()
            .enumerate()
            .find_map(|(k, s)| s.as_ref().err().map(|e| (k, e.clone())))
    }
}

/// What the flights need: the mission, its CD0 and the segment designs (the blades and,
/// for segments that do not depend on the weight, the whole operating point).
pub struct Flights<'a> {
    pub mission: &'a Mission,
    pub cd0: Option<f64>,
    pub designs: &'a [SegmentDesign],
    /// Specific fuel consumption [kg/J].
    pub sfc: f64,
}

impl<'a> Flights<'a> {
    /// Flies segment `k` from weight `weight` [N]; returns the segment and the end weight.
    /// A step the blade cannot fly fails the segment, naming the step and the mass.
    fn segment(
        &self,
        k: usize,
        flown: &Flown<'_>,
        weight: f64,
    ) -> Result<(SegmentFuel, f64), CrossFailure> {
        let designs: &'a [SegmentDesign] = self.designs;
        let segment = &designs[k].segment;
        let blade = flown.blade(k);
        let extra_drag = flown.extra_drag(k);
        if segment.takeoff.is_some() {
            return self.takeoff(k, blade, extra_drag, weight);
        }
        // A flap's drag on the segment's model, built once for all its steps.
        let with_flap = extra_drag.map(|e| designs[k].model.with_extra_drag(e));
        let base: &StripModel = with_flap.as_ref().unwrap_or(&designs[k].model);
        let n = segment.step_count();
        let mass = |w: f64| self.mission.aircraft.map(|_| w / STANDARD_GRAVITY);
        let mut out = SegmentFuel {
            steps: n,
            step_table: Vec::with_capacity(n.max(1)),
            fuel: 0.0,
            start_mass: mass(weight),
            end_mass: mass(weight),
            shaft_energy: 0.0,
            lost_energy: 0.0,
            takeoff: None,
        };
        let at_step = |step: usize, w: f64, e: CrossFailure| CrossFailure::AtStep {
            step: step + 1,
            steps: n.max(1),
            mass_kg: mass(w),
            source: Box::new(e),
        };
        let record = |w: f64, e: &Evaluated| Step {
            mass: mass(w),
            power: e.power,
            thrust: e.thrust,
            available_power: e.available,
        };
        if n == 0 {
            // Untimed: flown once, to know whether the blade can; nothing is burned.
            let e = self
                .evaluate(k, blade, base, extra_drag, weight, true, None, &mut None)
                .map_err(|e| at_step(0, weight, e))?;
            out.step_table.push(record(weight, &e));
            return Ok((out, weight));
        }
        let dt = segment.duration.unwrap_or(0.0) / n as f64;
        let mut w = weight;
        // A segment whose thrust follows from a weight that changes (fuel is burned) asks
        // something new at every step; any other asks the same of every step, and one
        // evaluation at the segment's weight serves them all.
        let by_weight =
            segment.depends_on_weight() && self.mission.aircraft.is_some() && self.sfc > 0.0;
        // The variable-twist blade's optimiser, kept from step to step where the steps
        // share their segment's model (`point::optimum_near_reusing`).
        let mut optimizer = None;
        let fixed = if by_weight {
            None
        } else {
            Some(
                self.evaluate(k, blade, base, extra_drag, w, true, None, &mut optimizer)
                    .map_err(|e| at_step(0, w, e))?,
            )
        };
        // The first step's midpoint from the power at the segment's start (an estimate:
        // the engine's limit applies at the step itself).
        let mut predictor = match &fixed {
            Some(e) => e.clone(),
            None => self
                .evaluate(k, blade, base, extra_drag, w, false, None, &mut optimizer)
                .map_err(|e| at_step(0, w, e))?,
        };
        // A segment that would burn the aircraft's whole mass stops at the step where it
        // would (its weight is then no weight the blade can be flown at).
        let burns_all = |step: usize| CrossFailure::AtWeight {
            message: format!(
                "the aircraft burns more fuel than it weighs: by step {} of {n} ({:.1} h into the segment) it would have burned its {:.1} kg",
                step + 1,
                (step + 1) as f64 * dt / 3600.0,
                weight / STANDARD_GRAVITY
            ),
        };
        let weighed = self.mission.aircraft.is_some();
        for step in 0..n {
            let mid = w - 0.5 * STANDARD_GRAVITY * self.sfc * predictor.power * dt;
            if weighed && mid <= 0.0 {
                return Err(burns_all(step));
            }
            let e = match &fixed {
                Some(e) => e.clone(),
                None => self
                    .evaluate(
                        k,
                        blade,
                        base,
                        extra_drag,
                        mid,
                        true,
                        Some(&predictor),
                        &mut optimizer,
                    )
                    .map_err(|e| at_step(step, mid, e))?,
            };
            out.step_table.push(record(mid, &e));
            let burned = self.sfc * e.power * dt;
            out.fuel += burned;
            out.shaft_energy += e.power * dt;
            out.lost_energy += e.lost * dt;
            w -= STANDARD_GRAVITY * burned;
            if weighed && w <= 0.0 {
                return Err(burns_all(step));
            }
            predictor = e;
        }
        out.end_mass = mass(w);
        Ok((out, w))
    }

    /// Flies take-off segment `k` from weight `weight` [N] with `blade` (`None`: the
    /// variable-twist blade, which is the segment's own optimum) and a flap's drag
    /// increment `extra_drag`: the run (`mission::takeoff`) at the engine's power, its time
    /// the segment's, burning `sfc P t`. One step, recorded at the run's distance-weighted
    /// mean thrust `int T V dt / S`.
    fn takeoff(
        &self,
        k: usize,
        blade: Option<&Blade>,
        extra_drag: Option<&[f64]>,
        weight: f64,
    ) -> Result<(SegmentFuel, f64), CrossFailure> {
        let design = &self.designs[k];
        let aircraft = self
            .mission
            .aircraft
            .expect("a take-off has an aircraft (checked when loading)");
        let cd0 = self
            .cd0
            .expect("a take-off has the aircraft's CD0 (checked when loading)");
        let field = design
            .segment
            .takeoff_field(&aircraft.with_weight(weight), cd0)
            .expect("a take-off's field altitude is checked when loading");
        let run = super::takeoff::flown::fly(
            design,
            &field,
            blade.unwrap_or(&design.design.blade),
            extra_drag,
        )?;
        let power = design
            .available_power
            .expect("a take-off has an engine (checked when loading)");
        let burned = self.sfc * power * run.time;
        let end = weight - STANDARD_GRAVITY * burned;
        let mass = |w: f64| w / STANDARD_GRAVITY;
        Ok((
            SegmentFuel {
                steps: 1,
                step_table: vec![Step {
                    mass: Some(mass(weight - 0.5 * STANDARD_GRAVITY * burned)),
                    power,
                    thrust: run.useful_energy / run.distance(),
                    available_power: Some(power),
                }],
                fuel: burned,
                start_mass: Some(mass(weight)),
                end_mass: Some(mass(end)),
                shaft_energy: power * run.time,
                lost_energy: power * run.time - run.useful_energy,
                takeoff: Some(run),
            },
            end,
        ))
    }

    /// Flies `blade` (`None`: the variable-twist blade) through the whole mission from the
    /// aircraft's take-off weight.
    pub fn fly(&self, which: FlownBlade, blade: Option<&Blade>) -> FuelFlight {
        self.fly_with_mass(which, blade, 0.0)
    }

    /// The flown blade of `blade` (`None`: the variable-twist blade).
    fn flown(blade: Option<&Blade>) -> Flown<'_> {
        blade.map_or(Flown::Optimum, Flown::Fixed)
    }

    /// As [`Flights::fly`], the aircraft heavier by `extra_mass` [kg] from take-off (a
    /// variable-twist mechanism's mass).
    pub fn fly_with_mass(
        &self,
        which: FlownBlade,
        blade: Option<&Blade>,
        extra_mass: f64,
    ) -> FuelFlight {
        self.fly_flown(which, &Self::flown(blade), extra_mass)
    }

    /// Flies `flown` through the whole mission, the aircraft heavier by `extra_mass` [kg]
    /// from take-off: every candidate (variable twist, a fixed blade, a mechanism at its
    /// settings) goes through the same steps, weights and engine limits.
    pub fn fly_flown(&self, which: FlownBlade, flown: &Flown<'_>, extra_mass: f64) -> FuelFlight {
        let mut weight = self
            .mission
            .aircraft
            .map_or(0.0, |a| a.weight + STANDARD_GRAVITY * extra_mass);
        let mut segments = Vec::with_capacity(self.designs.len());
        let mut failed: Option<String> = None;
        for (k, d) in self.designs.iter().enumerate() {
            if let Some(first) = &failed {
                segments.push(Err(CrossFailure::NotReached {
                    segment: first.clone(),
                }));
                continue;
            }
            match self.segment(k, flown, weight) {
                Ok((s, w)) => {
                    weight = w;
                    segments.push(Ok(s));
                }
                Err(e) => {
                    failed = Some(d.segment.name.clone());
                    segments.push(Err(e));
                }
            }
        }
        FuelFlight {
            blade: which,
            segments,
        }
    }
}

/// The weight-dependent segments designed again at the weight the variable-twist blade
/// has at their midpoint (the mean of its start and end weights there); a segment it cannot
/// fly, at the weight of the step where it fails (so that the design, the cross-evaluation
/// and the flight give the same figure for it).
pub(super) fn redesign_as_flown(
    mission: &Mission,
    cd0: Option<f64>,
    designs: Vec<SegmentDesign>,
    variable: &FuelFlight,
) -> Result<Vec<SegmentDesign>, MissionError> {
    let Some(aircraft) = mission.aircraft else {
        return Ok(designs);
    };
    let g = crate::units::STANDARD_GRAVITY;
    designs
        .into_par_iter()
        .zip(variable.segments.par_iter())
        .map(|(d, flown)| {
            if !d.segment.depends_on_weight() {
                return Ok(d);
            }
            let mass = match flown {
                Ok(f) => match (f.start_mass, f.end_mass) {
                    (Some(start), Some(end)) => 0.5 * (start + end),
                    // A segment flown without masses keeps its design point's weight.
                    _ => return Ok(d),
                },
                Err(e) => match e.failed_at_mass() {
                    Some(m) => m,
                    None => return Ok(d),
                },
            };
            let redesigned = super::point::design_segment(
                mission,
                &d.segment,
                cd0,
                Some(&aircraft.with_weight(mass * g)),
            )
            .map_err(|e| e.in_segment(&d.segment.name));
            match (redesigned, flown) {
                (Ok(r), _) => Ok(r),
                (Err(e), Ok(_)) => Err(e),
                // Where even the failing weight has no design, the flight's reason stands.
                (Err(_), Err(_)) => Ok(d),
            }
        })
        .collect()
}
