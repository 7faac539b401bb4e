//! `proptrade map`: the off-design performance map of a propeller file's blade.

use super::args::MapArgs;
use super::commands::{options, quantity, table_output, to_json};
use proptrade::map::{MapCondition, MapPoint};
use proptrade::propeller::Propeller;
use proptrade::report::{self, table};
use proptrade::units::{self, Kind};
use proptrade::{InputError, Result};
use serde::Serialize;

/// The most points along one axis of a map.
const MAX_COUNT: usize = 10_000;

fn range(flag: &str, text: &str, kind: Option<Kind>) -> Result<Vec<f64>> {
    Ok(units::parse_range(flag, text, kind, MAX_COUNT)
        .map_err(|m| InputError::field(flag, format!("'{text}': {m}")))?
        .values)
}

/// `proptrade map`.
pub fn map(args: &MapArgs) -> Result<String> {
    if let Some(out) = &args.out {
        report::output::check(out)?;
    }
    let propeller = Propeller::load(&args.propeller)?;
    let altitude = quantity("--altitude", &args.altitude, Kind::Length)?;
    if !(args.rpm > 0.0 && args.rpm.is_finite()) {
        return Err(InputError::field("--rpm", format!("{} must be positive", args.rpm)).into());
    }
    let n_d = args.rpm / 60.0 * propeller.diameter;
    let advance_ratios = match (&args.advance_ratio, &args.speed) {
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
    if let Some(bad) = advance_ratios.iter().find(|&&j| j <= 0.0) {
        return Err(InputError::field(
            "--advance-ratio",
            format!("{bad} must be positive (a static propeller has no advance ratio to map)"),
        )
        .into());
    }
    let pitches = match (&args.pitch_range, args.pitch.as_slice()) {
        (Some(r), _) => range("--pitch-range", r, Some(Kind::Angle))?,
        (None, []) => vec![propeller.blade_angle(0.75).ok_or_else(|| {
            InputError::field(
                "propeller.span.beta",
                "the map flies the file's blade: give its blade angles".into(),
            )
        })?],
        (None, given) => given
            .iter()
            .map(|p| quantity("--pitch", p, Kind::Angle))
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
    let at = MapCondition {
        rpm: args.rpm,
        altitude,
    };
    let options = options(&args.model);
    let points = proptrade::map::map(&propeller, None, &advance_ratios, &pitches, at, &options)?;
    let title = format!(
        "{}: off-design map at {} rpm, {} m ({} wake)",
        propeller.name,
        table::short_number(args.rpm, 6),
        table::short_number(altitude, 6),
        options.wake
    );
    let written = (args.out.as_deref())
        .map(|out| report::map::write(&points, &title, out))
        .transpose()?;
    table_output(
        args.format,
        &title,
        &report::map::frame_of(&points)?,
        || {
            #[derive(Serialize)]
            struct Out<'a> {
                propeller: &'a str,
                rpm: f64,
                altitude_m: f64,
                wake: &'static str,
                points: &'a [MapPoint],
            }
            to_json(&Out {
                propeller: &propeller.name,
                rpm: args.rpm,
                altitude_m: altitude,
                wake: options.wake.name(),
                points: &points,
            })
        },
        written,
    )
}
