//! `map`: a blade's off-design map over advance ratios (or airspeeds) and collective
//! settings, as a request and its run.

use super::ModelRequest;
use super::request::{HasUnknown, Quantity, Unknown, at_most_one};
use crate::Result;
use crate::input::InputError;
use crate::map::{MapCondition, MapPoint};
use crate::propeller::Propeller;
use crate::report::{self, table};
use crate::units::{self, Kind};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The most points along one axis of a map.
const MAX_COUNT: usize = 10_000;

/// `map`: the advance ratios or airspeeds (`START..END:COUNT`), the rpm, the altitude and
/// the collective settings (blade angles at x = 0.75; default: the file's own).
#[derive(Debug, Clone, Default, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
#[serde(default)]
pub struct MapRequest {
    /// Advance ratios START..END:COUNT (e.g. 0.2..2.4:23).
    #[cfg_attr(
        feature = "cli",
        arg(
            long,
            short = 'J',
            value_name = "START..END:COUNT",
            conflicts_with = "speed"
        )
    )]
    pub advance_ratio: Option<String>,
    /// Airspeeds START..END:COUNT (e.g. "60kt..320kt:27"), instead of advance ratios.
    #[cfg_attr(feature = "cli", arg(long, value_name = "START..END:COUNT"))]
    pub speed: Option<String>,
    /// Rotational speed [rev/min] (constant-speed propeller).
    #[cfg_attr(feature = "cli", arg(long, required = true))]
    pub rpm: Option<f64>,
    /// Geometric altitude, ISA 1976 (e.g. "15000 ft"; default sea level).
    #[cfg_attr(feature = "cli", arg(long, allow_hyphen_values = true))]
    pub altitude: Option<Quantity>,
    /// A collective setting: the blade angle at x = 0.75 (e.g. "25 deg"); repeat for
    /// several. Default: the file's own pitch.
    #[cfg_attr(feature = "cli", arg(long, allow_hyphen_values = true))]
    pub pitch: Vec<Quantity>,
    /// Collective settings START..END:COUNT (e.g. "15deg..45deg:7"), instead of --pitch.
    #[cfg_attr(
        feature = "cli",
        arg(
            long,
            value_name = "START..END:COUNT",
            conflicts_with = "pitch",
            allow_hyphen_values = true
        )
    )]
    pub pitch_range: Option<String>,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", command(flatten))]
    pub model: ModelRequest,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", arg(skip))]
    pub unknown: Unknown,
}

impl HasUnknown for MapRequest {
    fn unknown(&self) -> &Unknown {
        &self.unknown
    }
}

/// A map, as `map --format json` prints it.
#[derive(Debug, Serialize)]
pub struct MapRun {
    pub propeller: String,
    pub rpm: f64,
    pub altitude_m: f64,
    pub wake: crate::aero::strip::Wake,
    pub points: Vec<MapPoint>,
    /// The title of its table and plots.
    #[serde(skip)]
    pub title: String,
}

impl MapRun {
    /// The map's table.
    pub fn frame(&self) -> Result<table::Frame> {
        Ok(report::map::frame_of(&self.points)?)
    }

    /// Writes the table and the plots into `out` (atomically).
    pub fn write(&self, out: &Path) -> Result<PathBuf> {
        Ok(report::map::write(&self.points, &self.title, out)?)
    }
}

fn range(flag: &str, text: &str, kind: Option<Kind>) -> Result<Vec<f64>> {
    Ok(units::parse_range(flag, text, kind, MAX_COUNT)
        .map_err(|m| InputError::field(flag, format!("'{text}': {m}")))?
        .values)
}

/// `map`.
pub fn map(propeller: &Propeller, request: &MapRequest) -> Result<MapRun> {
    map_with_progress(propeller, request, false)
}

/// [`map`]; with `progress`, a progress bar of its advance ratios on stderr while it runs
/// (hidden where stderr is not a terminal).
pub fn map_with_progress(
    propeller: &Propeller,
    request: &MapRequest,
    progress: bool,
) -> Result<MapRun> {
    let r = request;
    let altitude = super::point::altitude(r.altitude.as_ref())?;
    let rpm = r
        .rpm
        .ok_or_else(|| InputError::field("--rpm", "give the rotational speed [rev/min]".into()))?;
    if !(rpm > 0.0 && rpm.is_finite()) {
        return Err(InputError::field("--rpm", format!("{rpm} must be positive")).into());
    }
    at_most_one(&[
        ("--advance-ratio", r.advance_ratio.is_some()),
        ("--speed", r.speed.is_some()),
    ])?;
    at_most_one(&[
        ("--pitch", !r.pitch.is_empty()),
        ("--pitch-range", r.pitch_range.is_some()),
    ])?;
    let n_d = rpm / 60.0 * propeller.diameter;
    let advance_ratios = match (&r.advance_ratio, &r.speed) {
        (Some(j), _) => range("--advance-ratio", j, None)?,
        (None, Some(v)) => range("--speed", v, Some(Kind::Speed))?
            .into_iter()
            .map(|v| v / n_d)
            .collect(),
        (None, None) => {
            return Err(InputError::field(
                "--advance-ratio",
                "give the advance ratios (e.g. --advance-ratio 0.2..2.4:23) or the airspeeds (--speed 60kt..320kt:27)".into(),
            )
            .into());
        }
    };
    if let Some(bad) = advance_ratios.iter().find(|&&j| j < 0.0 || j.is_nan()) {
        return Err(InputError::field(
            "--advance-ratio",
            format!("{bad} must be zero (static) or positive"),
        )
        .into());
    }
    let pitches = match (&r.pitch_range, r.pitch.as_slice()) {
        (Some(range_text), _) => range("--pitch-range", range_text, Some(Kind::Angle))?,
        (None, []) => vec![propeller.blade_angle(0.75).ok_or_else(|| {
            InputError::field(
                "propeller.span.beta",
                "the map flies the file's blade: give its blade angles".into(),
            )
        })?],
        (None, given) => given
            .iter()
            .map(|p| Ok(p.value("--pitch", Kind::Angle)?))
            .collect::<Result<_>>()?,
    };
    if let Some(bad) = pitches
        .iter()
        .find(|p| p.abs() >= std::f64::consts::FRAC_PI_2)
    {
        return Err(InputError::field(
            "--pitch",
            format!("{} deg must be within +-90 deg", bad.to_degrees()),
        )
        .into());
    }
    // The model a designed blade's file records, under the options given (the map's
    // title states the wake it was drawn in).
    let (options, _) = r.model.options_for(propeller)?;
    let at = MapCondition { rpm, altitude };
    let bar = super::study::progress_bar(if progress { advance_ratios.len() } else { 0 });
    bar.set_message("advance ratios");
    let points = crate::map::map(
        propeller,
        None,
        &advance_ratios,
        &pitches,
        at,
        &options,
        &|| bar.inc(1),
    );
    bar.finish_and_clear();
    let points = points?;
    Ok(MapRun {
        title: format!(
            "{}: off-design map at {} rpm, {} m ({} wake)",
            propeller.name,
            table::short_number(rpm, 6),
            table::short_number(altitude, 6),
            options.wake
        ),
        propeller: propeller.name.clone(),
        rpm,
        altitude_m: altitude,
        wake: options.wake,
        points,
    })
}
