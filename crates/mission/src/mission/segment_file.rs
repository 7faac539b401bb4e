//! Reading one `[[segment]]` of a mission file: its kind, airspeed, the power or thrust
//! it is designed for, its duration and weighting, each field checked through
//! `mission::fields`.

use super::fields::segment_field;
use super::takeoff::TakeoffSpec;
use super::{
    Aircraft, Airspeed, CrossConstraint, MAX_STEPS, PowerSpec, Segment, SegmentKind, ThrustSpec,
};
use crate::input::{InputError, TableReader};
use crate::names::Named;
use toml::Value;

pub(super) fn segment(
    t: &toml::Table,
    index: usize,
    aircraft: Option<&Aircraft>,
) -> Result<Segment, InputError> {
    let label = match t.get("name") {
        Some(Value::String(s)) => s.clone(),
        _ => index.to_string(),
    };
    let r = TableReader::new(t, &format!("segment[{label}]"));
    r.only(
        &[
            "name",
            "kind",
            "speed",
            "advance_ratio",
            "rpm",
            "altitude",
            "power",
            "power_coefficient",
            "thrust",
            "thrust_coefficient",
            "level_flight",
            "duration",
            "distance",
            "climb_rate",
            "climb_gradient",
            "evaluate",
            "weighting",
            "weight",
            "steps",
        ]
        .iter()
        .chain(&TAKEOFF_KEYS)
        .copied()
        .collect::<Vec<_>>(),
    )?;
    let name = r.string("name")?.ok_or_else(|| r.missing("name"))?;
    const MAX_NAME_BYTES: usize = 64;
    if name.trim().is_empty() || super::is_reserved_name(&name) {
        return Err(r.invalid(
            "name",
            format!(
                "'{name}' cannot name a segment: use a word other than {} (and not empty)",
                super::RESERVED_NAMES.join(", ")
            ),
        ));
    }
    // Names become file names (`blades/NAME.toml`, `maps/NAME_*.svg`) and column names:
    // file systems allow 255 bytes in a name, and the longest suffix added is well under 64.
    if name.len() > MAX_NAME_BYTES {
        return Err(r.invalid(
            "name",
            format!(
                "is {} bytes long; a segment name becomes file and column names, so at most {MAX_NAME_BYTES} bytes",
                name.len()
            ),
        ));
    }
    let kind_text = r.string("kind")?.ok_or_else(|| r.missing("kind"))?;
    let kind = SegmentKind::from_name(&kind_text).map_err(|m| r.invalid("kind", m))?;
    // A climb's fields on another kind would be ignored: refused instead.
    for key in ["climb_rate", "climb_gradient"] {
        if kind != SegmentKind::Climb && r.value(key).is_some() {
            return Err(r.invalid(
                key,
                format!(
                    "applies to climb segments only; this is a {} segment",
                    kind.name()
                ),
            ));
        }
    }
    // A take-off's fields on another kind would be ignored, and what a take-off computes
    // (its speed, power, time) cannot be given.
    if kind == SegmentKind::Takeoff {
        for key in [
            "speed",
            "advance_ratio",
            "power",
            "power_coefficient",
            "thrust",
            "thrust_coefficient",
            "level_flight",
            "duration",
            "distance",
            "steps",
        ] {
            if r.value(key).is_some() {
                return Err(r.invalid(
                    key,
                    "a take-off run is flown at the engine's power from brake release to the screen height: its speeds, power and time are computed; remove it".into(),
                ));
            }
        }
    } else {
        for key in TAKEOFF_KEYS {
            if r.value(key).is_some() {
                return Err(r.invalid(
                    key,
                    format!(
                        "applies to takeoff segments only; this is a {} segment",
                        kind.name()
                    ),
                ));
            }
        }
    }
    let field = |name: &str| segment_field(name).read(&r);
    let rpm = field("rpm")?.ok_or_else(|| r.missing("rpm"))?;
    let altitude = field("altitude")?.ok_or_else(|| r.missing("altitude"))?;
    let airspeed = airspeed(&r, kind)?;
    let (power, thrust) = constraint(&r, kind, aircraft)?;
    let evaluate = match r.string("evaluate")? {
        Some(text) => CrossConstraint::from_name(&text).map_err(|m| r.invalid("evaluate", m))?,
        None => match kind {
            SegmentKind::Dash
            | SegmentKind::Loiter
            | SegmentKind::Thrust
            | SegmentKind::Climb
            | SegmentKind::Cruise => CrossConstraint::Thrust,
            SegmentKind::Power | SegmentKind::MaxEfficiency | SegmentKind::Takeoff => {
                CrossConstraint::Power
            }
        },
    };
    if kind == SegmentKind::Takeoff && evaluate != CrossConstraint::Power {
        return Err(r.invalid(
            "evaluate",
            "every blade is flown through a take-off at the engine's power (the constant-speed hub); remove evaluate".into(),
        ));
    }
    let takeoff = match kind {
        SegmentKind::Takeoff => Some(takeoff_spec(&r, aircraft)?),
        _ => None,
    };
    let duration = duration(&r, kind, airspeed)?;
    let steps = steps(&r)?;
    if steps.is_some() && duration.is_none() {
        return Err(r.invalid(
            "steps",
            "integrates a timed segment: give the segment a duration (or a distance)".into(),
        ));
    }
    Ok(Segment {
        name,
        kind,
        airspeed,
        rpm,
        altitude,
        power,
        thrust,
        duration,
        evaluate,
        weighting: weighting(&r)?,
        steps,
        takeoff,
    })
}

/// The fields of a take-off segment only.
const TAKEOFF_KEYS: [&str; 7] = [
    "friction",
    "cl_ground",
    "delta_cd",
    "cl_max",
    "liftoff_factor",
    "screen_height",
    "max_takeoff_distance",
];

/// A take-off's run: its fields with their defaults, `cl_max` from the segment or else the
/// aircraft's, each checked ([`TakeoffSpec::check`]).
fn takeoff_spec(r: &TableReader, aircraft: Option<&Aircraft>) -> Result<TakeoffSpec, InputError> {
    let field = |name: &str| segment_field(name).read(r);
    let cl_max = match (field("cl_max")?, aircraft.and_then(|a| a.cl_max)) {
        (Some(c), _) | (None, Some(c)) => c,
        (None, None) => {
            return Err(r.missing(
                "cl_max (the take-off configuration's maximum lift coefficient: here, or [aircraft] cl_max)",
            ));
        }
    };
    let spec = TakeoffSpec {
        friction: field("friction")?.unwrap_or(TakeoffSpec::DEFAULT_FRICTION),
        cl_ground: field("cl_ground")?.ok_or_else(|| {
            r.missing(
                "cl_ground (the aircraft's lift coefficient in its rolling attitude, e.g. 0.3)",
            )
        })?,
        delta_cd: field("delta_cd")?.unwrap_or(0.0),
        cl_max,
        liftoff_factor: field("liftoff_factor")?.unwrap_or(TakeoffSpec::DEFAULT_LIFTOFF_FACTOR),
        screen_height: field("screen_height")?.unwrap_or(TakeoffSpec::DEFAULT_SCREEN_HEIGHT),
        max_distance: field("max_takeoff_distance")?,
    };
    spec.check().map_err(|(key, m)| r.invalid(key, m))?;
    Ok(spec)
}

/// The number of fuel-integration steps, when given: a whole number from 1 to
/// [`MAX_STEPS`].
fn steps(r: &TableReader) -> Result<Option<usize>, InputError> {
    match r.number("steps")? {
        None => Ok(None),
        Some(n) if n.fract() == 0.0 && (1.0..=MAX_STEPS as f64).contains(&n) => {
            Ok(Some(n as usize))
        }
        Some(n) => Err(r.invalid(
            "steps",
            format!(
                "{n} must be a whole number from 1 to {MAX_STEPS} (more steps change the fuel by \
                 less than 1e-8 of itself: the midpoint rule's error falls as 1/steps^2)"
            ),
        )),
    }
}

/// How the segment's airspeed is set: a speed, an advance ratio, or (loiter) the
/// maximum-endurance speed.
fn airspeed(r: &TableReader, kind: SegmentKind) -> Result<Airspeed, InputError> {
    let speed = segment_field("speed").read(r)?;
    let advance_ratio = segment_field("advance_ratio").read(r)?;
    Ok(match (kind, speed, advance_ratio) {
        (SegmentKind::Takeoff, _, _) => Airspeed::Takeoff,
        (SegmentKind::Loiter, None, None) => Airspeed::Endurance,
        (SegmentKind::Loiter, _, _) => {
            return Err(r.invalid(
                "speed",
                "a loiter flies at its maximum-endurance airspeed, which proptrade computes; remove speed/advance_ratio".into(),
            ));
        }
        (_, Some(_), Some(_)) => {
            return Err(r.invalid("speed", "give speed or advance_ratio, not both".into()));
        }
        (_, Some(v), None) => Airspeed::Speed(v),
        (_, None, Some(j)) => Airspeed::AdvanceRatio(j),
        (_, None, None) => return Err(r.missing("speed (or advance_ratio)")),
    })
}

/// The power or thrust the segment is designed for, as its kind requires.
fn constraint(
    r: &TableReader,
    kind: SegmentKind,
    aircraft: Option<&Aircraft>,
) -> Result<(Option<PowerSpec>, Option<ThrustSpec>), InputError> {
    let field = |name: &str| segment_field(name).read(r);
    let power = match (field("power")?, field("power_coefficient")?) {
        (Some(_), Some(_)) => {
            return Err(r.invalid("power", "give power or power_coefficient, not both".into()));
        }
        (Some(p), None) => Some(PowerSpec::Power(p)),
        (None, Some(c)) => Some(PowerSpec::Coefficient(c)),
        (None, None) => None,
    };
    let level_flight = match r.value("level_flight") {
        None => false,
        Some(Value::Boolean(b)) => *b,
        Some(_) => return Err(r.invalid("level_flight", "must be true or false".into())),
    };
    let thrust = match (field("thrust")?, field("thrust_coefficient")?, level_flight) {
        (Some(t), None, false) => Some(ThrustSpec::Thrust(t)),
        (None, Some(c), false) => Some(ThrustSpec::Coefficient(c)),
        (None, None, true) => Some(ThrustSpec::LevelFlight),
        (None, None, false) => None,
        _ => {
            return Err(r.invalid(
                "thrust",
                "give one of thrust, thrust_coefficient or level_flight = true".into(),
            ));
        }
    };
    let kind_text = kind.name();
    Ok(match kind {
        SegmentKind::Takeoff => {
            if aircraft.is_none() {
                return Err(r.invalid(
                    "kind",
                    "a takeoff segment needs an [aircraft] table (its weight, wing and drag set the run)".into(),
                ));
            }
            (Some(PowerSpec::Available), None)
        }
        SegmentKind::Dash | SegmentKind::Power => {
            let p = power.ok_or_else(|| r.missing("power (or power_coefficient)"))?;
            if thrust.is_some() {
                return Err(r.invalid(
                    "thrust",
                    format!("a {kind_text} segment is set by its power; remove the thrust"),
                ));
            }
            if kind == SegmentKind::Dash && aircraft.is_none() {
                return Err(r.invalid(
                    "kind",
                    "a dash segment needs an [aircraft] table (its thrust is the drag)".into(),
                ));
            }
            (Some(p), None)
        }
        SegmentKind::Loiter => {
            if aircraft.is_none() {
                return Err(r.invalid("kind", "a loiter segment needs an [aircraft] table".into()));
            }
            if power.is_some() || thrust.is_some() {
                return Err(r.invalid(
                    "power",
                    "a loiter's thrust is the drag at maximum endurance; remove power/thrust"
                        .into(),
                ));
            }
            (None, Some(ThrustSpec::Endurance))
        }
        SegmentKind::Thrust => {
            let th = thrust.ok_or_else(|| {
                r.missing("thrust (or thrust_coefficient, or level_flight = true)")
            })?;
            if power.is_some() {
                return Err(r.invalid(
                    "power",
                    "a thrust segment is set by its thrust; remove the power".into(),
                ));
            }
            if th == ThrustSpec::LevelFlight && aircraft.is_none() {
                return Err(r.invalid("level_flight", "needs an [aircraft] table".into()));
            }
            (None, Some(th))
        }
        SegmentKind::MaxEfficiency => {
            if power.is_some() || thrust.is_some() {
                return Err(r.invalid(
                    "power",
                    "a max-efficiency segment is unconstrained; remove power/thrust".into(),
                ));
            }
            (None, None)
        }
        SegmentKind::Climb | SegmentKind::Cruise => {
            if aircraft.is_none() {
                return Err(r.invalid(
                    "kind",
                    format!("a {kind_text} segment needs an [aircraft] table (its thrust follows from the drag)"),
                ));
            }
            if power.is_some() || thrust.is_some() {
                return Err(r.invalid(
                    "power",
                    format!("a {kind_text} segment's thrust follows from the aircraft; remove power/thrust"),
                ));
            }
            if kind == SegmentKind::Cruise {
                (None, Some(ThrustSpec::LevelFlight))
            } else {
                (
                    None,
                    Some(ThrustSpec::Climb {
                        sin_gamma: climb_angle(r)?,
                    }),
                )
            }
        }
    })
}

/// A climb's `sin(gamma)`: from `climb_gradient` (`tan(gamma)`), or from `climb_rate`
/// over the airspeed.
fn climb_angle(r: &TableReader) -> Result<f64, InputError> {
    let rate = segment_field("climb_rate").read(r)?;
    let gradient = segment_field("climb_gradient").read(r)?;
    match (rate, gradient) {
        (Some(_), Some(_)) => Err(r.invalid(
            "climb_rate",
            "give climb_rate or climb_gradient, not both".into(),
        )),
        (None, Some(g)) => Ok(g / (1.0 + g * g).sqrt()),
        (Some(rate), None) => {
            let speed = segment_field("speed")
                .read(r)?
                .ok_or_else(|| r.missing("speed (a climb_rate needs the airspeed)"))?;
            if rate >= speed {
                return Err(r.invalid(
                    "climb_rate",
                    format!("{rate} m/s must be below the airspeed {speed} m/s"),
                ));
            }
            Ok(rate / speed)
        }
        (None, None) => Err(r.missing("climb_rate (or climb_gradient)")),
    }
}

/// The segment's duration: given, or (cruise) its `distance` over its airspeed.
fn duration(
    r: &TableReader,
    kind: SegmentKind,
    airspeed: Airspeed,
) -> Result<Option<f64>, InputError> {
    let duration = segment_field("duration").read(r)?;
    let distance = segment_field("distance").read(r)?;
    match (duration, distance) {
        (Some(_), Some(_)) => {
            Err(r.invalid("distance", "give duration or distance, not both".into()))
        }
        (_, None) => Ok(duration),
        (None, Some(d)) => match (kind, airspeed) {
            (SegmentKind::Cruise, Airspeed::Speed(v)) => Ok(Some(d / v)),
            _ => Err(r.invalid(
                "distance",
                "a distance is for cruise segments given a speed; give a duration".into(),
            )),
        },
    }
}

/// The segment's weighting (default 1). `weight`, its older spelling, is refused: in
/// `[aircraft]` the same word is a mass with units, and `weight = 7000` in a segment was
/// taken as a factor of 7000 on its lost energy (issue 39, item 7).
fn weighting(r: &TableReader) -> Result<f64, InputError> {
    if r.value("weight").is_some() {
        return Err(r.invalid(
            "weight",
            "a segment has no weight of its own (the aircraft's is [aircraft] weight, a mass with units, and fuel burned changes it); a segment's factor in the mission's lost energy is `weighting` (a number, default 1)".into(),
        ));
    }
    Ok(segment_field("weighting").read(r)?.unwrap_or(1.0))
}
