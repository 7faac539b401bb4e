//! The numeric fields of a mission: one table per place (segment, aircraft) giving each
//! field's name, its kind of quantity and the values it accepts. The mission reader reads
//! and checks every field through it, and a sweep sets the same fields on a parsed
//! [`Mission`](super::Mission) through it, so that a swept value is held to the same rules
//! as a value in the file.

use super::{Aircraft, Airspeed, PowerSpec, Segment, ThrustSpec};
use crate::input::{InputError, TableReader};
use crate::units::Kind;

/// The values a field accepts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Accepts {
    /// Any finite value (an altitude: the atmosphere checks its own range).
    Finite,
    Positive,
    NonNegative,
    /// `0 < v <= 1`.
    UpToOne,
    /// `0 < v < 1`.
    BelowOne,
}

/// One numeric field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Field {
    pub name: &'static str,
    /// The kind of quantity (written with a unit), or `None` for a plain number.
    pub kind: Option<Kind>,
    /// The SI unit in which messages state a value (empty for numbers).
    pub si_unit: &'static str,
    pub accepts: Accepts,
}

impl Field {
    const fn quantity(
        name: &'static str,
        kind: Kind,
        si_unit: &'static str,
        accepts: Accepts,
    ) -> Self {
        Self {
            name,
            kind: Some(kind),
            si_unit,
            accepts,
        }
    }

    const fn number(name: &'static str, accepts: Accepts) -> Self {
        Self {
            name,
            kind: None,
            si_unit: "",
            accepts,
        }
    }

    /// `Ok` if the field accepts `v` (in SI), else what would be valid.
    pub fn check(&self, v: f64) -> Result<(), String> {
        let ok = v.is_finite()
            && match self.accepts {
                Accepts::Finite => true,
                Accepts::Positive => v > 0.0,
                Accepts::NonNegative => v >= 0.0,
                Accepts::UpToOne => v > 0.0 && v <= 1.0,
                Accepts::BelowOne => v > 0.0 && v < 1.0,
            };
        if ok {
            return Ok(());
        }
        let shown = if self.si_unit.is_empty() {
            format!("{v}")
        } else {
            format!("{v} {}", self.si_unit)
        };
        Err(match self.accepts {
            Accepts::Finite => format!("{shown} must be a finite number"),
            Accepts::Positive => format!("{shown} must be positive"),
            Accepts::NonNegative => format!("{shown} must not be negative"),
            Accepts::UpToOne => format!("{shown} must be in (0, 1]"),
            Accepts::BelowOne => format!("{shown} must be in (0, 1)"),
        })
    }

    /// Reads the field from `r` (with its unit, if a quantity) and checks its value.
    pub fn read(&self, r: &TableReader) -> Result<Option<f64>, InputError> {
        self.read_as(r, self.name)
    }

    /// As [`read`](Self::read), under another key (an older spelling).
    pub fn read_as(&self, r: &TableReader, key: &str) -> Result<Option<f64>, InputError> {
        let v = match self.kind {
            Some(kind) => r.quantity(key, kind)?,
            None => r.number(key)?,
        };
        if let Some(v) = v {
            self.check(v).map_err(|m| r.invalid(key, m))?;
        }
        Ok(v)
    }
}

/// The numeric fields of a `[[segment]]`.
pub const SEGMENT_FIELDS: [Field; 20] = [
    Field::quantity("speed", Kind::Speed, "m/s", Accepts::NonNegative),
    Field::quantity("altitude", Kind::Length, "m", Accepts::Finite),
    Field::quantity("power", Kind::Power, "W", Accepts::Positive),
    Field::quantity("thrust", Kind::Force, "N", Accepts::Positive),
    Field::quantity("duration", Kind::Duration, "s", Accepts::NonNegative),
    Field::number("rpm", Accepts::Positive),
    Field::number("advance_ratio", Accepts::NonNegative),
    Field::number("power_coefficient", Accepts::Positive),
    Field::number("thrust_coefficient", Accepts::Positive),
    Field::number("weighting", Accepts::NonNegative),
    Field::quantity("distance", Kind::Length, "m", Accepts::Positive),
    Field::quantity("climb_rate", Kind::Speed, "m/s", Accepts::Positive),
    Field::number("climb_gradient", Accepts::Positive),
    Field::number("friction", Accepts::NonNegative),
    Field::number("cl_ground", Accepts::NonNegative),
    Field::number("delta_cd", Accepts::NonNegative),
    Field::number("cl_max", Accepts::Positive),
    Field::number("liftoff_factor", Accepts::Positive),
    Field::quantity("screen_height", Kind::Length, "m", Accepts::Positive),
    Field::quantity("max_takeoff_distance", Kind::Length, "m", Accepts::Positive),
];

/// The numeric fields of `[aircraft]`.
pub const AIRCRAFT_FIELDS: [Field; 7] = [
    Field::quantity("weight", Kind::Weight, "N", Accepts::Positive),
    Field::quantity("wing_area", Kind::Area, "m2", Accepts::Positive),
    Field::number("aspect_ratio", Accepts::Positive),
    Field::number("oswald_efficiency", Accepts::UpToOne),
    Field::number("cd0", Accepts::BelowOne),
    Field::number("cl_max", Accepts::Positive),
    Field::number("min_speed_ratio", Accepts::Positive),
];

/// The numeric fields of `[engine]` that a sweep may vary.
pub const ENGINE_FIELDS: [Field; 3] = [
    Field::quantity("max_power", Kind::Power, "W", Accepts::Positive),
    Field::quantity("sfc", Kind::FuelConsumption, "kg/J", Accepts::Positive),
    Field::number("lapse_exponent", Accepts::NonNegative),
];

/// The numeric fields of the propeller that a sweep may vary.
pub const PROPELLER_FIELDS: [Field; 1] = [Field::quantity(
    "diameter",
    Kind::Length,
    "m",
    Accepts::Positive,
)];

/// The numeric fields of a `[[mechanism]]` that a sweep may vary.
pub const MECHANISM_FIELDS: [Field; 2] = [
    Field::quantity("limit", Kind::Angle, "rad", Accepts::NonNegative),
    Field::quantity("mass", Kind::Weight, "N", Accepts::NonNegative),
];

/// The field `name` of `fields`.
pub fn find(fields: &'static [Field], name: &str) -> Option<&'static Field> {
    fields.iter().find(|f| f.name == name)
}

/// The segment field `name`, which the reader knows exists.
pub(super) fn segment_field(name: &str) -> &'static Field {
    find(&SEGMENT_FIELDS, name).expect("a field of SEGMENT_FIELDS")
}

/// The aircraft field `name`, which the reader knows exists.
pub(super) fn aircraft_field(name: &str) -> &'static Field {
    find(&AIRCRAFT_FIELDS, name).expect("a field of AIRCRAFT_FIELDS")
}

/// Sets field `name` of `segment` to `v` (SI, already checked). A field that sets how the
/// segment flies (speed, advance ratio, power, thrust) can only be changed where the
/// segment uses it; the message says what the segment uses instead.
pub fn set_segment(segment: &mut Segment, name: &str, v: f64) -> Result<(), String> {
    let uses = |what: &str| Err(format!("segment {} has no {name}: it {what}", segment.name));
    match name {
        "altitude" => segment.altitude = v,
        "rpm" => segment.rpm = v,
        "duration" => segment.duration = Some(v),
        "weighting" => segment.weighting = v,
        "speed" | "advance_ratio" => match (&mut segment.airspeed, name) {
            (Airspeed::Speed(s), "speed") | (Airspeed::AdvanceRatio(s), "advance_ratio") => *s = v,
            (Airspeed::Speed(_), _) => return uses("is given a speed"),
            (Airspeed::AdvanceRatio(_), _) => return uses("is given an advance_ratio"),
            (Airspeed::Endurance, _) => return uses("flies at its maximum-endurance speed"),
            (Airspeed::Takeoff, _) => return uses("is a take-off run, from rest to lift-off"),
        },
        "power" | "power_coefficient" => match (&mut segment.power, name) {
            (Some(PowerSpec::Power(p)), "power")
            | (Some(PowerSpec::Coefficient(p)), "power_coefficient") => *p = v,
            (Some(_), _) => return uses("is given the other of power and power_coefficient"),
            (None, _) => return uses("is not set by a power"),
        },
        "thrust" | "thrust_coefficient" => match (&mut segment.thrust, name) {
            (Some(ThrustSpec::Thrust(t)), "thrust")
            | (Some(ThrustSpec::Coefficient(t)), "thrust_coefficient") => *t = v,
            _ => return uses("is not given this thrust field"),
        },
        // A cruise's distance is its duration at its speed.
        "distance" => match (segment.kind, segment.airspeed) {
            (super::SegmentKind::Cruise, Airspeed::Speed(speed)) => {
                segment.duration = Some(v / speed)
            }
            _ => return uses("is not a cruise given a speed"),
        },
        // A climb's rate or gradient sets sin(gamma) (as the reader does).
        "climb_rate" | "climb_gradient" => match (&mut segment.thrust, segment.airspeed) {
            (Some(ThrustSpec::Climb { sin_gamma }), Airspeed::Speed(speed)) => {
                let sine = if name == "climb_rate" {
                    v / speed
                } else {
                    v / (1.0 + v * v).sqrt()
                };
                if sine >= 1.0 {
                    return Err(format!(
                        "a climb rate of {v} m/s is not below the airspeed {speed} m/s"
                    ));
                }
                *sin_gamma = sine;
            }
            _ => return uses("is not a climb given a speed"),
        },
        "friction"
        | "cl_ground"
        | "delta_cd"
        | "cl_max"
        | "liftoff_factor"
        | "screen_height"
        | "max_takeoff_distance" => {
            let Some(spec) = segment.takeoff.as_mut() else {
                return uses("is not a takeoff");
            };
            match name {
                "friction" => spec.friction = v,
                "cl_ground" => spec.cl_ground = v,
                "delta_cd" => spec.delta_cd = v,
                "cl_max" => spec.cl_max = v,
                "liftoff_factor" => spec.liftoff_factor = v,
                "screen_height" => spec.screen_height = v,
                _ => spec.max_distance = Some(v),
            }
            spec.check().map_err(|(key, m)| format!("{key}: {m}"))?;
        }
        _ => return Err(format!("'{name}' cannot be varied by a sweep")),
    }
    Ok(())
}

/// Sets field `name` of `aircraft` to `v` (SI, already checked).
pub fn set_aircraft(aircraft: &mut Aircraft, name: &str, v: f64) -> Result<(), String> {
    match name {
        "weight" => aircraft.weight = v,
        "wing_area" => aircraft.wing_area = v,
        "aspect_ratio" => aircraft.aspect_ratio = v,
        "oswald_efficiency" => aircraft.oswald_efficiency = v,
        "cd0" => aircraft.cd0 = Some(v),
        "cl_max" => aircraft.cl_max = Some(v),
        "min_speed_ratio" => aircraft.min_speed_ratio = v,
        _ => return Err(format!("'{name}' is not an aircraft field")),
    }
    Ok(())
}

/// The fields a sweep may vary in `place`: `aircraft`, `engine`, `propeller`, or `None`
/// for a segment's.
pub fn of_place(place: &str) -> Option<&'static [Field]> {
    match place {
        "aircraft" => Some(&AIRCRAFT_FIELDS),
        "engine" => Some(&ENGINE_FIELDS),
        "propeller" => Some(&PROPELLER_FIELDS),
        _ => None,
    }
}

/// Sets field `name` of `place` (`aircraft`, `engine`, `propeller` or a segment's name)
/// of `mission` to `v` (SI), checked as the mission reader checks it.
pub fn set(mission: &mut super::Mission, place: &str, name: &str, v: f64) -> Result<(), String> {
    let is_segment = mission.segments.iter().any(|s| s.name == place);
    if of_place(place).is_none()
        && !is_segment
        && let Some(m) = mission.mechanisms.iter_mut().find(|m| m.name == place)
    {
        return set_mechanism(m, name, v);
    }
    let fields = of_place(place).unwrap_or(&SEGMENT_FIELDS);
    let what = of_place(place).map_or("a segment", |_| place);
    find(fields, name)
        .ok_or_else(|| format!("'{name}' is not {what} field"))?
        .check(v)?;
    match place {
        "aircraft" => match mission.aircraft.as_mut() {
            Some(a) => set_aircraft(a, name, v),
            None => Err("the mission has no [aircraft] table".into()),
        },
        "engine" => match mission.engine.as_mut() {
            Some(e) => set_engine(e, name, v),
            None => Err("the mission has no [engine] table".into()),
        },
        "propeller" => {
            mission.propeller.diameter = v;
            // Written blades then give the diameter in m.
            mission.propeller.diameter_text = None;
            Ok(())
        }
        segment => match mission.segments.iter_mut().find(|s| s.name == segment) {
            Some(s) => set_segment(s, name, v),
            None => Err(format!("the mission has no segment '{segment}'")),
        },
    }
}

/// Sets field `name` of a mechanism to `v` (SI), with the reader's ranges.
fn set_mechanism(
    m: &mut super::mechanism_file::MechanismSpec,
    name: &str,
    v: f64,
) -> Result<(), String> {
    find(&MECHANISM_FIELDS, name)
        .ok_or_else(|| format!("'{name}' is not a mechanism field (limit, mass)"))?
        .check(v)?;
    match name {
        "limit" => m.limit = super::mechanism_file::checked_limit(v)?,
        _ => m.mass = Some(super::mechanism_file::checked_mass(v)?),
    }
    Ok(())
}

/// Sets field `name` of `engine` to `v` (SI, already checked for sign); the reader's
/// ranges hold too.
pub fn set_engine(engine: &mut super::Engine, name: &str, v: f64) -> Result<(), String> {
    match name {
        "max_power" => engine.max_power = v,
        "sfc" if v < 1e-6 => engine.sfc = Some(v),
        "sfc" => return Err(format!("{} g/kWh must be below 3600 g/kWh", v * 3.6e9)),
        "lapse_exponent" if v <= 3.0 => engine.lapse_exponent = v,
        "lapse_exponent" => return Err(format!("{v} must be from 0 (flat rated) to 3")),
        _ => return Err(format!("'{name}' is not an engine field")),
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checks_state_what_is_valid() {
        let rpm = segment_field("rpm");
        assert_eq!(rpm.check(0.0), Err("0 must be positive".into()));
        assert!(rpm.check(f64::NAN).is_err());
        assert_eq!(
            segment_field("duration").check(-3.0),
            Err("-3 s must not be negative".into())
        );
        assert!(aircraft_field("oswald_efficiency").check(1.0).is_ok());
        assert!(aircraft_field("cd0").check(1.0).is_err());
    }
}
