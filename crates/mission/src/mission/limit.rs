//! What the engine allows where a segment asks too much of it: the highest airspeed of a
//! level-flight segment, or the highest climb rate of a climb, at which the segment's own
//! optimum blade needs no more than the available power (`docs/model.md` §8c).

use super::point::{optimum, segment_point};
use super::{Aircraft, Airspeed, CrossFailure, Mission, Segment, SegmentKind, ThrustSpec};
use crate::numerics::{Bracket, brent};
use crate::units::{FOOT, KNOT};

/// The most a segment can ask within the engine's power.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Allowance {
    /// The highest airspeed [m/s] in level flight (cruise).
    Speed(f64),
    /// The highest climb rate [m/s] at the segment's airspeed.
    ClimbRate(f64),
}

impl std::fmt::Display for Allowance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Allowance::Speed(v) => write!(
                f,
                "the engine's power allows at most {:.1} kt ({:.1} m/s) there",
                v / KNOT,
                v
            ),
            Allowance::ClimbRate(c) => write!(
                f,
                "the engine's power allows at most {:.0} ft/min ({:.2} m/s) of climb there",
                c / FOOT * 60.0,
                c
            ),
        }
    }
}

/// Power [W] that the segment's own optimum needs minus the power available; `None` where
/// the segment cannot be designed.
fn excess(mission: &Mission, segment: &Segment, cd0: Option<f64>, a: &Aircraft) -> Option<f64> {
    let point = segment_point(mission, segment, cd0, Some(a), None).ok()?;
    let available = point.available_power?;
    let (_, design) = optimum(segment, &point).ok()?;
    let m = &point.model;
    let power = design.coefficients.cp * m.condition.power_scale(m.propeller.diameter);
    Some(power - available)
}

/// The highest airspeed (cruise) or climb rate (climb) at which `segment`'s own optimum
/// flies within the engine's power, with the aircraft `aircraft` (at the weight it has
/// there); `None` for other segments, or where even the lowest value tried needs too much.
pub fn allowance(
    mission: &Mission,
    segment: &Segment,
    cd0: Option<f64>,
    aircraft: &Aircraft,
) -> Option<Allowance> {
    let Airspeed::Speed(speed) = segment.airspeed else {
        return None;
    };
    let with = |s: &dyn Fn(&mut Segment)| {
        let mut trial = segment.clone();
        s(&mut trial);
        excess(mission, &trial, cd0, aircraft).unwrap_or(f64::NAN)
    };
    // The root of `excess` between the segment's value (too much: more power than the
    // engine gives, or more thrust than any blade can give, NaN) and the highest lower
    // value tried that fits (in steps of 5% of it); an unreachable upper end is narrowed by
    // bisection to a reachable one first.
    let root = |f: &dyn Fn(f64) -> f64, high: f64, floor: f64| -> Option<f64> {
        let f_high = f(high);
        if f_high <= 0.0 {
            return None;
        }
        let mut x = high;
        let mut fx_upper = f_high;
        for _ in 0..19 {
            let lower = x - 0.05 * high;
            if lower < floor {
                break;
            }
            let fx = f(lower);
            if fx <= 0.0 {
                let (mut lo, mut f_lo, mut hi, mut f_hi) = (lower, fx, x, fx_upper);
                for _ in 0..40 {
                    if f_hi.is_finite() {
                        break;
                    }
                    let mid = 0.5 * (lo + hi);
                    let fm = f(mid);
                    if fm <= 0.0 {
                        (lo, f_lo) = (mid, fm);
                    } else {
                        (hi, f_hi) = (mid, fm);
                    }
                }
                let bracket = Bracket {
                    a: lo,
                    fa: f_lo,
                    b: hi,
                    fb: f_hi,
                };
                return f_hi
                    .is_finite()
                    .then(|| brent(f, bracket, 1e-6 * high))
                    .flatten();
            }
            x = lower;
            fx_upper = fx;
        }
        None
    };
    match (segment.kind, segment.thrust) {
        (SegmentKind::Cruise | SegmentKind::Thrust, Some(ThrustSpec::LevelFlight)) => {
            let f = |v: f64| with(&|s| s.airspeed = Airspeed::Speed(v));
            root(&f, speed, 0.0).map(Allowance::Speed)
        }
        (SegmentKind::Climb, Some(ThrustSpec::Climb { sin_gamma })) => {
            let f = |sg: f64| with(&|s| s.thrust = Some(ThrustSpec::Climb { sin_gamma: sg }));
            root(&f, sin_gamma, 0.0).map(|sg| Allowance::ClimbRate(sg * speed))
        }
        _ => None,
    }
}

/// Why a segment's own blade cannot fly it, and, where the engine is what stops it, what the
/// engine allows there at the mass it fails at (the aircraft's weight when no mass is known).
pub fn explain(
    mission: &Mission,
    segment: &Segment,
    cd0: Option<f64>,
    failure: &CrossFailure,
) -> String {
    let allowed = mission
        .aircraft
        .filter(|_| failure.is_engine_limit())
        .and_then(|a| {
            let weight = failure
                .failed_at_mass()
                .map_or(a.weight, |m| m * crate::units::STANDARD_GRAVITY);
            allowance(mission, segment, cd0, &a.with_weight(weight))
        });
    match allowed {
        Some(a) => format!("{failure}; {a} at that mass"),
        None => failure.to_string(),
    }
}
