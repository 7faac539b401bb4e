//! Fixed against variable twist: the best single fixed-twist blade for the whole mission
//! (re-pitched in every segment), against the variable-twist blade that takes each
//! segment's own Euler-Lagrange optimum.
//!
//! Both are scored by the mission's lost energy `sum_k w_k t_k (P_k - T_k V_k)` (Lock's
//! power loss, Eq. 33, times the segment's duration `t_k` and weighting `w_k`); with no
//! durations in the file every segment counts one second. Under a thrust constraint this
//! is the power spent above the useful `T V`; under a power constraint, the thrust power
//! not obtained. The best fixed blade is designed within the engine's power wherever it is
//! flown (`docs/model.md` §8c), and only among blades that fly the whole mission; the
//! saving as flown, in fuel or shaft energy, is `super::payoff`'s.

use super::flight::{CrossValues, SegmentDesign, fly, fly_near, lost_power};
use super::fuel::{Flights, FlownBlade, FuelFlight};
use super::point::segment_point;
use super::{CrossConstraint, CrossFailure, Mission, MissionObjective, NoVerdict};
use crate::optimize::multipoint::{self, ConstrainedPoint, FixedTwist};
use rayon::prelude::*;

/// The verdict of a mission.
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict {
    /// Time factor `w_k t_k` [s] of each segment (duration times weighting).
    pub factors: Vec<f64>,
    /// Mission loss of the variable-twist blade [J].
    pub variable_twist_loss: f64,
    /// Mission loss of the best fixed blade [J].
    pub best_fixed_loss: f64,
    /// `100 (best fixed - variable) / best fixed`.
    pub saving_percent: f64,
    /// Mission loss of each single-segment blade [J] (`None`: cannot fly some segment).
    pub blade_losses: Vec<Option<f64>>,
    /// The best fixed blade and its optimiser's record.
    pub fixed: FixedTwist,
    /// The best fixed blade flown at each segment.
    pub fixed_at: Vec<Result<CrossValues, CrossFailure>>,
    /// The single-segment blade the optimisation started from.
    pub start_blade: usize,
    /// Why the best fixed blade is its start blade, not an optimised one, when it is (the
    /// optimiser failed, or its blade did not fly the mission, or it found nothing better).
    pub fallback: Option<String>,
    /// The optimised best fixed blade's flight through the mission in fuel, as the verdict
    /// flew it to check it (`None` without fuel, or when it fell back to its start blade).
    pub flight: Option<FuelFlight>,
    /// How the best fixed blade meets a take-off's `max_takeoff_distance`, when the
    /// mission sets one.
    pub field_length: Option<FieldLengthOutcome>,
    /// That field length, which the mechanisms are held to as well.
    pub field: Option<FieldLength>,
}

/// The field length a take-off asks of the best fixed blade: the take-off segment, the
/// aircraft on its field at the take-off weight, and the longest take-off distance [m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldLength {
    pub segment: usize,
    pub field: super::takeoff::Field,
    pub limit: f64,
}

/// How the best fixed blade meets the field length (`FieldLength`), with its take-off
/// distance [m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FieldLengthOutcome {
    /// The best fixed blade without the bound meets it: the bound does not bind.
    Inactive { distance: f64 },
    /// The bound binds: the best fixed blade is the optimum with the take-off's factor
    /// raised by `raised` [s] (its multiplier), which meets the bound from inside.
    Binding { distance: f64, raised: f64 },
    /// No fixed blade proptrade finds meets it: the shortest distance found (at most the
    /// take-off weighted a thousand times the rest of the mission); the verdict's best
    /// fixed blade is then the one without the bound.
    Unmet { distance: f64 },
}

impl FieldLengthOutcome {
    /// The best fixed blade's take-off distance [m].
    pub fn distance(&self) -> f64 {
        match *self {
            Self::Inactive { distance }
            | Self::Binding { distance, .. }
            | Self::Unmet { distance } => distance,
        }
    }
}

impl FieldLength {
    /// The take-off distance [m] of `blade` (with a flap's drag increment `extra_drag`) on
    /// this field; infinite where it cannot take off.
    pub fn distance(
        &self,
        designs: &[SegmentDesign],
        blade: &crate::aero::strip::Blade,
        extra_drag: Option<&[f64]>,
    ) -> f64 {
        super::takeoff::flown::fly(&designs[self.segment], &self.field, blade, extra_drag)
            .map_or(f64::INFINITY, |r| r.distance())
    }
}

/// The field-length bound is met to this fraction of the limit, from inside.
pub const FIELD_LENGTH_TOLERANCE: f64 = 1e-4;

/// Segment time factors: `w_k t_k`, or `w_k` (one second each) when no segment is timed.
pub fn factors(designs: &[SegmentDesign]) -> Vec<f64> {
    let timed = super::is_timed(designs.iter().map(|d| &d.segment));
    designs
        .iter()
        .map(|d| {
            d.segment.weighting
                * match (&d.takeoff, timed) {
                    // A take-off lasts its own blade's run.
                    (Some(run), _) => run.time,
                    (None, true) => d.segment.duration.unwrap_or(0.0),
                    (None, false) => 1.0,
                }
        })
        .collect()
}

/// Mission loss of a blade flown at every segment (`None` if some pair is infeasible).
pub fn mission_loss(
    designs: &[SegmentDesign],
    factors: &[f64],
    flown: &[Result<&CrossValues, &CrossFailure>],
) -> Option<f64> {
    designs
        .iter()
        .zip(factors)
        .zip(flown)
        .map(|((d, f), v)| v.as_ref().ok().map(|v| f * lost_power(d, v)))
        .sum()
}

/// The factors the best fixed blade is designed on. For the lost energy, [`factors`]. For
/// fuel, each segment's duration where the blades meet its thrust (there the fuel is
/// `sfc t P` and `P - T V` differs from `P` by the same `T V` for every blade) and 0 where
/// they meet its power (every blade burns the same fuel there), but a take-off, whose time
/// and so fuel fall as its thrust rises (`TakeoffRun::credit_factor`); when no segment is
/// flown at a thrust, fuel cannot tell the blades apart and the lost energy decides.
pub fn design_factors(
    designs: &[SegmentDesign],
    lost: &[f64],
    objective: MissionObjective,
) -> Vec<f64> {
    if objective == MissionObjective::LostEnergy {
        return lost.to_vec();
    }
    let fuel: Vec<f64> = designs
        .iter()
        .map(|d| match (d.segment.evaluate, &d.takeoff) {
            // A take-off burns `sfc P t` over a run whose time falls as the thrust rises.
            (_, Some(run)) => d.available_power.map_or(0.0, |p| run.credit_factor(p)),
            (CrossConstraint::Thrust, None) => d.segment.duration.unwrap_or(0.0),
            (CrossConstraint::Power, None) => 0.0,
        })
        .collect();
    if fuel.iter().all(|&f| f == 0.0) {
        lost.to_vec()
    } else {
        fuel
    }
}

/// The segments as the multi-point machinery takes them: each segment's model, the
/// constraint other blades meet there, its factor `factors[k]` and, where blades are
/// compared at a thrust, the engine's power as a bound.
pub fn design_points<'a>(
    designs: &'a [SegmentDesign],
    factors: &[f64],
) -> Vec<ConstrainedPoint<'a>> {
    designs
        .iter()
        .zip(factors)
        .map(|(d, &f)| ConstrainedPoint {
            model: &d.model,
            target: d.target,
            factor: f,
            max_power: match d.segment.evaluate {
                CrossConstraint::Thrust => d.available_power,
                CrossConstraint::Power => None,
            },
        })
        .collect()
}

/// A point that only bounds the best fixed blade's power: a segment at another weight
/// than its design point (the heaviest step of a flight in fuel), with its model, the
/// thrust the blade meets there and the engine's power there [W].
#[derive(Debug, Clone)]
pub struct PowerBound {
    pub model: crate::aero::strip::StripModel,
    pub target: crate::aero::strip::PitchTarget,
    pub max_power: f64,
}

/// The power bounds of the mission as flown: every weight-dependent segment flown at a
/// thrust, at its heaviest step of the variable-twist blade's flight. No blade is heavier
/// there (none burns less fuel before it), and a re-pitched fixed blade needs more power
/// the heavier the aircraft (more drag at a level-flight, climb or loiter thrust), so a
/// blade within these bounds flies every step within the engine's power.
pub(super) fn power_bounds(
    mission: &Mission,
    cd0: Option<f64>,
    designs: &[SegmentDesign],
    variable: &FuelFlight,
) -> Vec<PowerBound> {
    let Some(aircraft) = mission.aircraft else {
        return Vec::new();
    };
    designs
        .par_iter()
        .zip(variable.segments.par_iter())
        .filter(|(d, _)| {
            d.segment.depends_on_weight() && d.segment.evaluate == CrossConstraint::Thrust
        })
        .filter_map(|(d, flown)| {
            let heaviest = flown
                .as_ref()
                .ok()?
                .step_table
                .iter()
                .filter_map(|s| s.mass)
                .max_by(f64::total_cmp)?;
            let weight = heaviest * crate::units::STANDARD_GRAVITY;
            let point = segment_point(
                mission,
                &d.segment,
                cd0,
                Some(&aircraft.with_weight(weight)),
                Some(&d.model),
            )
            .ok()?;
            Some(PowerBound {
                target: point.requirement?.pitch_target(&point.model),
                max_power: point.available_power?,
                model: point.model.into_owned(),
            })
        })
        .collect()
}

/// Where a fixed blade fails in the mission as flown (its flight in fuel): the segment
/// index and why.
pub type Failure = (usize, CrossFailure);

/// The first segment a flown blade fails at, and why.
fn first_failure<'a>(
    flown: &[Result<&CrossValues, &'a CrossFailure>],
) -> Option<(usize, &'a CrossFailure)> {
    flown
        .iter()
        .enumerate()
        .find_map(|(k, r)| r.as_ref().err().map(|e| (k, *e)))
}

/// What the verdict needs beyond the designs and the cross-evaluation, as data: the best
/// fixed blade's solver, each designed blade's failure in the mission as flown (`None`: it
/// flies), the mission in fuel (`None` where it is not flown in fuel), whose flight every
/// candidate best fixed blade must survive, and the variable-twist blade's flight, whose
/// heaviest steps bound the best fixed blade's power when the blade optimised at the
/// design points fails as flown ([`power_bounds`]).
pub struct AsFlown<'a> {
    /// The best fixed blade's solver (`multipoint::ProjectedNewton::default()`).
    pub solver: &'a dyn multipoint::Solver,
    pub designed: &'a [Option<Failure>],
    pub flights: Option<&'a Flights<'a>>,
    pub variable: Option<&'a FuelFlight>,
    /// A take-off's field length, which the best fixed blade must meet.
    pub field_length: Option<FieldLength>,
}

impl AsFlown<'_> {
    /// The power bounds of the mission as flown (none without fuel).
    fn bounds(&self, designs: &[SegmentDesign]) -> Vec<PowerBound> {
        match (self.flights, self.variable) {
            (Some(f), Some(v)) => power_bounds(f.mission, f.cd0, designs, v),
            _ => Vec::new(),
        }
    }
}

/// `flight`, a candidate best fixed blade's flight through the mission in fuel, if it
/// flies every step; else why not (the segment and the reason).
pub fn flies_as_flown(
    designs: &[SegmentDesign],
    flight: Option<FuelFlight>,
) -> Result<Option<FuelFlight>, String> {
    match flight.as_ref().and_then(FuelFlight::first_failure) {
        Some((k, e)) => Err(format!(
            "the optimised blade cannot fly the mission as flown: segment '{}' ({e})",
            designs[k].segment.name
        )),
        None => Ok(flight),
    }
}

/// Computes the verdict from the designs and the cross-evaluation (`cross[b * n + k]` is
/// blade `b` at segment `k`); the best fixed blade is designed on `objective` within the
/// engine's power everywhere it is flown (`flown`), the losses are the lost energy either
/// way. Only a blade that flies every segment (as flown) is a candidate.
pub fn verdict(
    designs: &[SegmentDesign],
    cross: &[Result<CrossValues, CrossFailure>],
    objective: MissionObjective,
    flown: &AsFlown<'_>,
) -> Result<Verdict, NoVerdict> {
    let n = designs.len();
    let factors = factors(designs);
    let design_factors = design_factors(designs, &factors, objective);
    let row = |b: usize| -> Vec<Result<&CrossValues, &CrossFailure>> {
        (0..n).map(|k| cross[b * n + k].as_ref()).collect()
    };
    let own: Vec<Result<&CrossValues, &CrossFailure>> =
        (0..n).map(|k| cross[k * n + k].as_ref()).collect();
    let variable_twist_loss = mission_loss(designs, &factors, &own).ok_or_else(|| {
        let (k, e) = first_failure(&own).expect("a loss is missing only where a pair failed");
        NoVerdict::OwnBladeCannotFly {
            segment: designs[k].segment.name.clone(),
            reason: e.to_string(),
        }
    })?;
    let blade_losses: Vec<Option<f64>> = (0..n)
        .map(|b| mission_loss(designs, &factors, &row(b)))
        .collect();
    // A blade's failure: at fixed weight (the cross-evaluation) or as flown.
    let failure = |b: usize| -> Option<Failure> {
        first_failure(&row(b))
            .map(|(k, e)| (k, e.clone()))
            .or_else(|| flown.designed.get(b).cloned().flatten())
    };
    let start_blade = (0..n)
        .filter(|&b| failure(b).is_none())
        .filter_map(|b| mission_loss(designs, &design_factors, &row(b)).map(|l| (b, l)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(b, _)| b)
        .ok_or_else(|| {
            // The nearest: the blade least past the engine's power, else the first.
            let (b, (k, e)) = (0..n)
                .filter_map(|b| failure(b).map(|f| (b, f)))
                .min_by(|x, y| {
                    let miss = |f: &Failure| f.1.engine_excess().unwrap_or(f64::INFINITY);
                    miss(&x.1).total_cmp(&miss(&y.1))
                })
                .expect("every blade fails somewhere");
            NoVerdict::OnlyVariableTwistFlies {
                blade: designs[b].segment.name.clone(),
                segment: designs[k].segment.name.clone(),
                reason: e.to_string(),
            }
        })?;
    let start = &designs[start_blade].design.blade;
    let fly_all = |blade: &crate::aero::strip::Blade| -> Vec<Result<CrossValues, CrossFailure>> {
        designs.iter().map(|d| fly(d, blade)).collect()
    };
    // The optimised blade, if it flies every segment at fixed weight and as flown.
    let optimise = |extra: &[PowerBound], factors: &[f64]| {
        let points: Vec<ConstrainedPoint<'_>> = design_points(designs, factors)
            .into_iter()
            .chain(extra.iter().map(|b| ConstrainedPoint {
                model: &b.model,
                target: b.target,
                factor: 0.0,
                max_power: Some(b.max_power),
            }))
            .collect();
        // The start blade's shifts at the design points are its cross-evaluation's; the
        // optimised blade is flown there from the shifts its optimisation tracked.
        let known: Vec<Option<f64>> = (0..n)
            .map(|k| cross[start_blade * n + k].as_ref().ok().map(|v| v.shift))
            .collect();
        let f = multipoint::best_fixed_twist_settled(&points, start, &known, flown.solver)
            .map_err(|e| format!("its optimiser failed ({e})"))?;
        if !f.termination.converged() {
            return Err(format!(
                "its optimiser {} after {} iteration{}",
                f.termination,
                f.iterations,
                if f.iterations == 1 { "" } else { "s" }
            ));
        }
        let at = designs
            .iter()
            .enumerate()
            .map(|(k, d)| fly_near(d, &f.blade, f.shifts.get(k).copied()))
            .collect::<Vec<_>>();
        if let Some((k, e)) = at
            .iter()
            .enumerate()
            .find_map(|(k, r)| r.as_ref().err().map(|e| (k, e)))
        {
            return Err(format!(
                "the optimised blade cannot fly segment '{}' ({e})",
                designs[k].segment.name
            ));
        }
        let flight = flown
            .flights
            .map(|fl| fl.fly(FlownBlade::BestFixed, Some(&f.blade)));
        let flight = flies_as_flown(designs, flight)?;
        Ok((f, at, flight))
    };
    // Bounded at the design points; if that blade fails as flown, bounded where it is
    // flown too; else the start blade, which flies (that is how it was chosen), so that a
    // verdict is never lost to the optimiser: the verdict then says why.
    let mut bounded: Vec<PowerBound> = Vec::new();
    let optimised = optimise(&[], &design_factors).or_else(|first| {
        bounded = flown.bounds(designs);
        if bounded.is_empty() {
            Err(first)
        } else {
            optimise(&bounded, &design_factors)
                .map_err(|e| format!("{first}; bounded where it is flown, {e}"))
        }
    });
    // A field length: the blade raised at the take-off until it meets it.
    let mut field_length = None;
    let optimised = match (flown.field_length, optimised) {
        (Some(fl), Ok(found)) => {
            let (outcome, met) = meet_field_length(
                &fl,
                &design_factors,
                found,
                |f| optimise(&bounded, f),
                |found: &Optimised| fl.distance(designs, &found.0.blade, None),
            );
            field_length = Some(outcome);
            Ok(met)
        }
        (_, other) => other,
    };
    let mut fallback = None;
    let mut fixed_flight = None;
    let (fixed, fixed_at) = match optimised {
        Ok((fixed, at, flight)) => {
            if fixed.method == multipoint::Method::Start {
                fallback = Some("its optimiser found no blade that beats it".to_string());
            }
            fixed_flight = flight;
            (fixed, at)
        }
        Err(why) => {
            fallback = Some(why.clone());
            let loss = blade_losses[start_blade].unwrap_or(0.0);
            let fixed = FixedTwist {
                blade: start.clone(),
                shifts: Vec::new(),
                loss,
                start_loss: loss,
                iterations: 0,
                method: multipoint::Method::Start,
                termination: multipoint::Termination::FellBack(why.clone()),
            };
            (fixed, fly_all(start))
        }
    };
    let at_fixed: Vec<Result<&CrossValues, &CrossFailure>> =
        fixed_at.iter().map(|r| r.as_ref()).collect();
    let best_fixed_loss = mission_loss(designs, &factors, &at_fixed).unwrap_or(fixed.loss);
    let saving_percent = if best_fixed_loss != 0.0 {
        100.0 * (best_fixed_loss - variable_twist_loss) / best_fixed_loss
    } else {
        0.0
    };
    Ok(Verdict {
        factors,
        variable_twist_loss,
        best_fixed_loss,
        saving_percent,
        blade_losses,
        fixed,
        fixed_at,
        start_blade,
        fallback,
        flight: fixed_flight,
        field_length,
        field: flown.field_length,
    })
}

/// One optimised best fixed blade: its record, its flights at the design points and, with
/// fuel, through the mission.
type Optimised = (
    FixedTwist,
    Vec<Result<CrossValues, CrossFailure>>,
    Option<FuelFlight>,
);

/// The design that meets the field length `fl` (the best fixed blade, or a mechanism),
/// from the one without the bound, `unbounded`, `optimise` (the design for given design
/// factors) and `distance` (a design's take-off distance [m]; infinite where it cannot
/// take off): like the engine's power bound, the bound's multiplier raises the take-off's
/// factor by `r = t/(1 - t) F` (`F` the sum of the factors, `t` in [0, 1)) until the
/// distance meets the limit, the root in `t` by Brent's method; the answer is the evaluated
/// design nearest the root on the feasible side. Where even `t` = 0.999 (the take-off
/// weighted a thousand times the rest of the mission) misses, the bound is unmet and the
/// design without it stands.
pub fn meet_field_length<T>(
    fl: &FieldLength,
    factors: &[f64],
    unbounded: T,
    optimise: impl Fn(&[f64]) -> Result<T, String>,
    distance: impl Fn(&T) -> f64,
) -> (FieldLengthOutcome, T) {
    let free = distance(&unbounded);
    if free <= fl.limit {
        return (FieldLengthOutcome::Inactive { distance: free }, unbounded);
    }
    let scale: f64 = factors.iter().sum::<f64>().max(1.0);
    let raised = |t: f64| t / (1.0 - t) * scale;
    let with = |t: f64| {
        let mut f = factors.to_vec();
        f[fl.segment] += raised(t);
        f
    };
    // Every design evaluated, with its distance.
    let evaluated = std::cell::RefCell::new(vec![(0.0, free, unbounded)]);
    let aim = fl.limit * (1.0 - 0.5 * FIELD_LENGTH_TOLERANCE);
    let excess = |t: f64| -> f64 {
        match optimise(&with(t)) {
            Ok(found) => {
                let d = distance(&found);
                evaluated.borrow_mut().push((t, d, found));
                (d - aim) / fl.limit
            }
            Err(_) => f64::NAN,
        }
    };
    let top = [0.5, 0.9, 0.99, 0.999]
        .into_iter()
        .find(|&t| excess(t) <= 0.0);
    let Some(top) = top else {
        let mut all = evaluated.into_inner();
        let nearest = all.iter().map(|e| e.1).fold(f64::INFINITY, f64::min);
        let (_, _, free) = all.swap_remove(0);
        return (FieldLengthOutcome::Unmet { distance: nearest }, free);
    };
    let bottom = evaluated
        .borrow()
        .iter()
        .filter(|e| e.0 < top && e.1 > fl.limit)
        .map(|e| e.0)
        .fold(0.0, f64::max);
    let mut convergency = roots::SimpleConvergency {
        eps: 0.25 * FIELD_LENGTH_TOLERANCE,
        max_iter: 30,
    };
    let _ = roots::find_root_brent(bottom, top, &excess, &mut convergency);
    // The least raised design that meets the bound (the top of the bracket does).
    let (t, d, found) = evaluated
        .into_inner()
        .into_iter()
        .filter(|e| e.1 <= fl.limit)
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .expect("the top of the bracket meets the bound");
    (
        FieldLengthOutcome::Binding {
            distance: d,
            raised: raised(t),
        },
        found,
    )
}
