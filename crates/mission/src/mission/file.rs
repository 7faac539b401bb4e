//! The mission file (TOML):
//!
//! ```toml
//! name = "TBM 850 loiter-dash"
//! propeller = "props/tbm850.toml"   # a path relative to this file, or an inline [propeller] table
//! [aircraft]
//! weight = "7394 lb"
//! wing_area = "193.75 ft2"
//! aspect_ratio = 8.216
//! oswald_efficiency = 0.8            # default 0.8 (the paper's)
//! # cd0 = 0.013                      # optional: given, or derived from a dash segment
//! [model]                            # optional: tip_loss, compressibility, stations
//! [[segment]]
//! name = "dash"
//! kind = "dash"                      # dash | loiter | power | thrust | max-efficiency
//! speed = "300 kt"                   # or advance_ratio (loiter: neither)
//! rpm = 2000
//! altitude = "0 ft"
//! power = "850 hp"                   # or power_coefficient (dash, power)
//! # thrust = "800 lbf" | thrust_coefficient = 0.05 | level_flight = true   (thrust)
//! duration = "1 h"                   # optional, for mission energy
//! # evaluate = "thrust" | "power"    # constraint for other blades here
//! # weighting = 1.0                  # the segment's factor in the mission's lost energy
//! ```

use super::fields::aircraft_field;
use super::is_timed;
use super::{Aircraft, Engine, Mission, MissionObjective, Segment, SegmentKind, ThrustSpec};
use crate::aero::section::Compressibility;
use crate::aero::strip::{ModelOptions, Wake};
use crate::aero::tiploss::TipLoss;
use crate::input::InputError;
use crate::input::{TableReader, read_table};
use crate::names::Named;
use crate::propeller::Propeller;
use crate::units::Kind;
use std::path::Path;
use toml::Value;

/// Reads and validates a mission file.
pub fn load(path: &Path) -> Result<Mission, InputError> {
    let table = read_table(path)?;
    let base = path.parent().unwrap_or(Path::new("."));
    from_table(&table, base, &default_name(path))
}

/// The mission's name when the file gives none: the file's stem.
pub fn default_name(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_default()
}

/// Builds a mission from a parsed file; `base` resolves a propeller path.
pub fn from_table(
    table: &toml::Table,
    base: &Path,
    default_name: &str,
) -> Result<Mission, InputError> {
    let top = TableReader::new(table, "");
    top.only(&[
        "name",
        "propeller",
        "aircraft",
        "engine",
        "model",
        "segment",
        "notes",
        "objective",
        "reference",
        "variable_twist",
        "mechanism",
    ])?;
    let name = top
        .string("name")?
        .unwrap_or_else(|| default_name.to_string());
    let propeller = match table.get("propeller") {
        None => return Err(top.missing("propeller")),
        Some(Value::String(p)) => {
            let path = base.join(p);
            Propeller::load(&path).map_err(|e| match e {
                InputError::Io { message, .. } => InputError::field(
                    "propeller",
                    format!(
                        "cannot read '{}' (paths are relative to the mission file): {message}",
                        path.display()
                    ),
                ),
                other => other,
            })?
        }
        Some(v @ Value::Table(_)) => Propeller::from_toml_in(v, "propeller", &name, base)?,
        Some(_) => {
            return Err(top.invalid(
                "propeller",
                "must be a path to a propeller file or a [propeller] table".into(),
            ));
        }
    };
    let aircraft = match table.get("aircraft") {
        None => None,
        Some(Value::Table(t)) => Some(aircraft(t)?),
        Some(_) => return Err(top.invalid("aircraft", "must be a table".into())),
    };
    let engine = match table.get("engine") {
        None => None,
        Some(Value::Table(t)) => Some(engine(t)?),
        Some(_) => return Err(top.invalid("engine", "must be a table".into())),
    };
    let variable_twist_mass = match table.get("variable_twist") {
        None => None,
        Some(v) => variable_twist_mass(v)?,
    };
    let options = match table.get("model") {
        None => ModelOptions::for_inputs(),
        Some(Value::Table(t)) => model_options(t)?,
        Some(_) => return Err(top.invalid("model", "must be a table".into())),
    };
    let raw_segments = match table.get("segment") {
        Some(Value::Array(items)) if !items.is_empty() => items,
        Some(_) => {
            return Err(top.invalid("segment", "must be one or more [[segment]] tables".into()));
        }
        None => return Err(top.missing("segment ([[segment]] tables)")),
    };
    let mut segments = Vec::new();
    for (i, raw) in raw_segments.iter().enumerate() {
        let t = crate::input::as_table(raw, &format!("segment[{i}]"))?;
        let seg = super::segment_file::segment(t, i, aircraft.as_ref())?;
        if segments.iter().any(|s: &Segment| s.name == seg.name) {
            return Err(InputError::field(
                &format!("segment[{}].name", seg.name),
                "is used by two segments; names must be unique".into(),
            ));
        }
        segments.push(seg);
    }
    let has_dash = segments.iter().any(|s| s.kind == SegmentKind::Dash);
    let has_cd0 = aircraft.as_ref().is_some_and(|a| a.cd0.is_some());
    for s in &segments {
        let needs_cd0 = s.kind == SegmentKind::Loiter
            || s.kind == SegmentKind::Climb
            || s.kind == SegmentKind::Takeoff
            || s.thrust == Some(ThrustSpec::LevelFlight);
        if needs_cd0 && !has_cd0 && !has_dash {
            return Err(InputError::field(
                &format!("segment[{}]", s.name),
                format!(
                    "a {} segment needs the aircraft's CD0: give aircraft.cd0, or add a dash segment that derives it",
                    match s.kind {
                        SegmentKind::Loiter => "loiter",
                        SegmentKind::Takeoff => "takeoff",
                        _ => "level-flight",
                    }
                ),
            ));
        }
    }
    // A take-off starts the mission from brake release at the aircraft's weight, with the
    // engine's power.
    for (i, s) in segments.iter().enumerate() {
        if s.kind != SegmentKind::Takeoff {
            continue;
        }
        let at = format!("segment[{}]", s.name);
        if i > 0 {
            return Err(InputError::field(
                &format!("{at}.kind"),
                format!(
                    "a take-off starts the mission from brake release at the aircraft's weight: make it the first segment (it is number {})",
                    i + 1
                ),
            ));
        }
        if engine.is_none() {
            return Err(InputError::field(
                &format!("{at}.kind"),
                "a take-off is flown at the engine's power: give an [engine] table with max_power"
                    .into(),
            ));
        }
    }
    // One source of CD0 per study: given, or derived from the (first) dash.
    if has_cd0 && let Some(dash) = segments.iter().find(|s| s.kind == SegmentKind::Dash) {
        return Err(InputError::field(
            "aircraft.cd0",
            format!(
                "is given, and segment[{}] derives CD0 from its thrust: give one or the other",
                dash.name
            ),
        ));
    }
    if is_timed(&segments) && segments.iter().all(|s| s.duration.unwrap_or(0.0) == 0.0) {
        return Err(InputError::field(
            "segment.duration",
            "every duration is 0 s: give some segment a positive duration, or none at all (then every segment counts one second)".into(),
        ));
    }
    let objective = match top.string("objective")? {
        None => MissionObjective::default(),
        Some(text) => {
            MissionObjective::from_name(&text).map_err(|m| top.invalid("objective", m))?
        }
    };
    if objective == MissionObjective::Fuel && engine.and_then(|e| e.sfc).is_none() {
        return Err(top.invalid(
            "objective",
            "\"fuel\" needs the engine's fuel consumption: give engine.sfc (for example \"0.58 lb/hp/h\")".into(),
        ));
    }
    if engine.and_then(|e| e.sfc).is_none()
        && let Some(s) = segments.iter().find(|s| s.steps.is_some())
    {
        return Err(InputError::field(
            &format!("segment[{}].steps", s.name),
            "integrates the fuel burned: it applies only with engine.sfc; remove it or give the engine an sfc".into(),
        ));
    }
    if engine.and_then(|e| e.sfc).is_some() && !is_timed(&segments) {
        return Err(InputError::field(
            "engine.sfc",
            "fuel is burned over time: give the segments durations (or distances), or remove sfc"
                .into(),
        ));
    }
    let references = super::reference::read(
        table.get("reference"),
        &segments.iter().map(|s| s.name.clone()).collect::<Vec<_>>(),
    )?;
    let mechanisms = super::mechanism_file::read(table.get("mechanism"), propeller.hub_ratio)?;
    // A mechanism's mass enters the mission through the aircraft's weight only: without an
    // aircraft it would be ignored, so it is refused.
    if aircraft.is_none() {
        let needs = |field: String| {
            InputError::field(
                &field,
                "a mass needs an [aircraft] (its weight carries it through the mission); add one, or remove the mass".into(),
            )
        };
        if variable_twist_mass.is_some() {
            return Err(needs("variable_twist.mass".into()));
        }
        if let Some(i) = mechanisms.iter().position(|m| m.mass.is_some()) {
            return Err(needs(format!("mechanism[{i}].mass")));
        }
    }
    Ok(Mission {
        name,
        mechanisms,
        authority: Vec::new(),
        propeller,
        aircraft,
        engine,
        segments,
        options,
        objective,
        units: file_units(raw_segments),
        references,
        variable_twist_mass,
    })
}

/// `[variable_twist] mass`: the extra mass [kg] of a variable-twist mechanism over a fixed
/// hub (a mass, "9 kg" or "20 lb", or its weight in N or lbf).
fn variable_twist_mass(v: &Value) -> Result<Option<f64>, InputError> {
    let r = TableReader::of(v, "variable_twist")?;
    r.only(&["mass"])?;
    let Some(weight) = r.quantity("mass", Kind::Weight)? else {
        return Ok(None);
    };
    let mass = weight / crate::units::STANDARD_GRAVITY;
    if !(mass >= 0.0 && mass.is_finite() && mass < 1e6) {
        return Err(r.invalid(
            "mass",
            format!("{mass} kg must be zero or positive, and below 1e6 kg"),
        ));
    }
    Ok(Some(mass))
}

/// The units the file is written in: SI when the first segment's altitude is in m or km,
/// else US customary (the paper's).
fn file_units(segments: &[Value]) -> crate::units::UnitSystem {
    let altitude = segments
        .first()
        .and_then(|s| s.get("altitude"))
        .and_then(Value::as_str)
        .unwrap_or("");
    let unit = altitude
        .trim()
        .trim_start_matches(|c: char| c.is_ascii_digit() || ".+-eE ".contains(c));
    if unit == "m" || unit == "km" {
        crate::units::UnitSystem::Si
    } else {
        crate::units::UnitSystem::Us
    }
}

fn engine(t: &toml::Table) -> Result<Engine, InputError> {
    let r = TableReader::new(t, "engine");
    r.only(&["max_power", "lapse_exponent", "sfc", "name"])?;
    let sfc = r.quantity("sfc", Kind::FuelConsumption)?;
    if let Some(c) = sfc
        && !(c > 0.0 && c.is_finite() && c < 1e-6)
    {
        return Err(r.invalid(
            "sfc",
            format!(
                "{:.4} g/kWh must be positive and below 3600 g/kWh",
                c * 3.6e9
            ),
        ));
    }
    let max_power = r
        .quantity("max_power", Kind::Power)?
        .ok_or_else(|| r.missing("max_power"))?;
    if !(max_power > 0.0 && max_power.is_finite()) {
        return Err(r.invalid("max_power", format!("{max_power} W must be positive")));
    }
    let lapse_exponent = r.number("lapse_exponent")?.unwrap_or(0.0);
    if !(0.0..=3.0).contains(&lapse_exponent) {
        return Err(r.invalid(
            "lapse_exponent",
            format!("{lapse_exponent} must be from 0 (flat rated) to 3"),
        ));
    }
    Ok(Engine {
        max_power,
        lapse_exponent,
        sfc,
    })
}

fn aircraft(t: &toml::Table) -> Result<Aircraft, InputError> {
    let r = TableReader::new(t, "aircraft");
    r.only(&[
        "weight",
        "wing_area",
        "aspect_ratio",
        "oswald_efficiency",
        "cd0",
        "cl_max",
        "min_speed_ratio",
        "name",
    ])?;
    let required = |name: &str| {
        aircraft_field(name)
            .read(&r)?
            .ok_or_else(|| r.missing(name))
    };
    Ok(Aircraft {
        weight: required("weight")?,
        wing_area: required("wing_area")?,
        aspect_ratio: required("aspect_ratio")?,
        oswald_efficiency: aircraft_field("oswald_efficiency").read(&r)?.unwrap_or(0.8),
        cd0: aircraft_field("cd0").read(&r)?,
        cl_max: aircraft_field("cl_max").read(&r)?,
        min_speed_ratio: {
            let given = aircraft_field("min_speed_ratio").read(&r)?;
            if given.is_some() && r.value("cl_max").is_none() {
                return Err(r.invalid(
                    "min_speed_ratio",
                    "is a multiple of the stall speed, which needs cl_max: give aircraft.cl_max or remove it".into(),
                ));
            }
            let v = given.unwrap_or(1.2);
            if v < 1.0 {
                return Err(r.invalid("min_speed_ratio", format!("{v} must be at least 1")));
            }
            v
        },
    })
}

fn model_options(t: &toml::Table) -> Result<ModelOptions, InputError> {
    let r = TableReader::new(t, "model");
    r.only(&["tip_loss", "compressibility", "stations", "wake"])?;
    let mut o = ModelOptions::for_inputs();
    if let Some(s) = r.string("tip_loss")? {
        o.tip_loss = TipLoss::from_name(&s).map_err(|m| r.invalid("tip_loss", m))?;
    }
    if let Some(s) = r.string("compressibility")? {
        o.compressibility =
            Compressibility::from_name(&s).map_err(|m| r.invalid("compressibility", m))?;
    }
    if let Some(s) = r.string("wake")? {
        o.wake = Wake::from_name(&s).map_err(|m| r.invalid("wake", m))?;
    }
    if let Some(n) = r.integer("stations")? {
        let range = crate::aero::strip::STATION_RANGE;
        if n < 0 || !range.contains(&(n as usize)) {
            return Err(r.invalid(
                "stations",
                format!("{n} must be from {} to {}", range.start(), range.end()),
            ));
        }
        o.stations = n as usize;
    }
    Ok(o)
}
