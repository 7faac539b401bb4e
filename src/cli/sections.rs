//! The section-level commands: `polar` (the section polar a station uses) and
//! `goldstein` (the tip-loss factor).

use super::args::{ConditionArgs, Format, GoldsteinArgs, PolarArgs};
use super::commands::{condition, table_output, to_json};
use proptrade::aero::goldstein_table;
use proptrade::aero::strip::{Condition, Station, StripModel};
use proptrade::aero::tiploss;
use proptrade::propeller::Propeller;
use proptrade::propeller::REYNOLDS_RANGE;
use proptrade::report::{self, table};
use proptrade::{InputError, Result};
use serde::Serialize;

/// `proptrade polar`.
pub fn polar(args: &PolarArgs) -> Result<String> {
    if let Some(out) = &args.out {
        report::output::check(out)?;
    }
    let propeller = Propeller::load(&args.propeller)?;
    if !(args.x >= propeller.hub_ratio && args.x < 1.0) {
        return Err(InputError::field(
            "--x",
            format!(
                "{} must be from the hub ratio {} to below 1",
                args.x, propeller.hub_ratio
            ),
        )
        .into());
    }
    let (from, to, step) = (args.alpha[0], args.alpha[1], args.alpha[2]);
    if !(from < to && step > 0.0 && (to - from) / step <= 10_000.0 && from >= -90.0 && to <= 90.0) {
        return Err(InputError::field(
            "--alpha",
            "give FROM TO STEP in deg with -90 <= FROM < TO <= 90 and at most 10000 steps".into(),
        )
        .into());
    }
    let mut station = polar_station(args, &propeller)?;
    let shift = match (args.flap_chord, &args.flap_deflection) {
        (Some(e), Some(d)) => {
            let delta =
                super::commands::quantity("--flap-deflection", d, proptrade::units::Kind::Angle)?;
            let flap = flap(e, delta, args.flap_effectiveness, args.flap_drag_factor)?;
            station.extra_drag = flap.drag_per_deflection_squared() * delta * delta;
            flap.angle_per_deflection() * delta
        }
        _ => 0.0,
    };
    let points = report::polar::sample(&station, from, to, step, shift);
    let where_ = report::polar::describe(&station);
    let title = format!("{}: section at {where_}", propeller.name);
    let written = (args.out.as_deref())
        .map(|out| report::polar::write(&points, &where_, out))
        .transpose()?;
    table_output(
        args.format,
        &title,
        &report::polar::frame_of(&points)?,
        || {
            #[derive(Serialize)]
            struct Out<'a> {
                propeller: &'a str,
                x: f64,
                mach: f64,
                reynolds: f64,
                kind: &'static str,
                warnings: Vec<String>,
                points: &'a [report::polar::PolarPoint],
            }
            to_json(&Out {
                propeller: &propeller.name,
                x: station.x,
                mach: station.polar.mach,
                reynolds: station.reynolds,
                kind: match (&station.parametric, &station.table) {
                    (Some(_), _) => "parametric",
                    (None, Some(_)) => "table",
                    (None, None) => "quartic",
                },
                warnings: Vec::new(),
                points: &points,
            })
        },
        written,
    )
}

/// The station whose section `polar` shows: at the operating condition, or at the given
/// (or the section's reference) Reynolds and Mach numbers.
/// The flap of `polar`'s flags, checked as the mission file's is.
fn flap(e: f64, delta: f64, eta: f64, k: f64) -> Result<proptrade::aero::flap::Flap> {
    let bad = |flag: &str, message: String| Err(InputError::field(flag, message).into());
    if !(0.05..=0.5).contains(&e) {
        return bad(
            "--flap-chord",
            format!("{e} must be from 0.05 to 0.5 (the flap's share of the chord)"),
        );
    }
    if delta.is_nan() || delta.abs() > 30f64.to_radians() {
        return bad(
            "--flap-deflection",
            format!("{:.3} deg must be within +-30 deg", delta.to_degrees()),
        );
    }
    if !(0.01..=1.0).contains(&eta) {
        return bad(
            "--flap-effectiveness",
            format!("{eta} must be from 0.01 to 1"),
        );
    }
    if !(0.0..=10.0).contains(&k) {
        return bad("--flap-drag-factor", format!("{k} must be from 0 to 10"));
    }
    Ok(proptrade::aero::flap::Flap {
        chord_fraction: e,
        effectiveness: eta,
        drag_factor: k,
    })
}

fn polar_station(args: &PolarArgs, propeller: &Propeller) -> Result<Station> {
    let f = &args.flow;
    let options = proptrade::aero::strip::ModelOptions {
        compressibility: args.compressibility,
        ..Default::default()
    };
    if let Some(rpm) = f.rpm {
        let condition_args = ConditionArgs {
            advance_ratio: f.advance_ratio,
            speed: f.speed.clone(),
            rpm,
            altitude: f.altitude.clone(),
        };
        let cond = condition(&condition_args, propeller)?;
        return Ok(StripModel::new(propeller, &cond, &options)?.station_at(args.x)?);
    }
    let mach = f.mach.unwrap_or(0.0);
    if !(0.0..1.0).contains(&mach) {
        return Err(
            InputError::field("--mach", format!("{mach} must be from 0 to below 1")).into(),
        );
    }
    let reynolds = match (f.reynolds, propeller.reference_reynolds(args.x)) {
        (Some(re), _) if (REYNOLDS_RANGE.0..=REYNOLDS_RANGE.1).contains(&re) => re,
        (Some(re), _) => {
            return Err(InputError::field(
                "--reynolds",
                format!(
                    "{re:e} must be from {:e} to {:e}",
                    REYNOLDS_RANGE.0, REYNOLDS_RANGE.1
                ),
            )
            .into());
        }
        (None, Some(re)) => re,
        // The quartic polar has no Reynolds number: any value shows the same polar.
        (None, None) => 1e6,
    };
    // A slow placeholder condition (tip speed 50 m/s at J = 1), whose kinematics do not
    // enter the section's polar.
    let rpm = 60.0 * 50.0 / (std::f64::consts::PI * propeller.diameter);
    let placeholder = Condition::new(1.0, rpm, 0.0)?;
    let model = StripModel::new(propeller, &placeholder, &options)?;
    Ok(model.station_with_flow(args.x, mach, reynolds)?)
}

/// `proptrade goldstein`.
pub fn goldstein(args: &GoldsteinArgs) -> Result<String> {
    let w = &args.wake;
    let pitch = match (w.inv_pitch, w.pitch, w.advance_ratio) {
        (Some(inv), _, _) if inv > 0.0 => 1.0 / inv,
        (Some(inv), _, _) => {
            return Err(InputError::field("--inv-pitch", format!("{inv} must be positive")).into());
        }
        (_, Some(l), _) => l,
        (_, _, Some(j)) => j / std::f64::consts::PI,
        _ => unreachable!("clap requires one of the wake arguments"),
    };
    let solution = goldstein_table::cached(args.blades, pitch)?;
    let xs = args.x.clone().unwrap_or_else(|| {
        vec![
            0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 0.975, 1.0,
        ]
    });
    if let Some(bad) = xs.iter().find(|x| !(**x > 0.0 && **x <= 1.0)) {
        return Err(InputError::field("--x", format!("{bad} must be in (0, 1]")).into());
    }
    let j = pitch * std::f64::consts::PI;
    let df = table::frame(vec![
        table::float_column("x", xs.iter().copied()),
        table::float_column("goldstein_g0", xs.iter().map(|&x| solution.factor(x))),
        table::float_column("goldstein_k", xs.iter().map(|&x| solution.circulation(x))),
        table::float_column(
            "prandtl_g0",
            xs.iter()
                .map(|&x| tiploss::prandtl(f64::from(args.blades), j, x)),
        ),
    ])?;
    Ok(match args.format {
        Format::Table => {
            format!(
                "Goldstein factor G0 = K/K_Betz, B = {}, l = {} (1/l = {}, J = {})",
                args.blades,
                table::format_number(pitch),
                table::format_number(1.0 / pitch),
                table::format_number(j)
            ) + "\n"
                + &table::to_text(&df)
        }
        Format::Csv => table::to_csv(&df)?,
        Format::Json => {
            #[derive(Serialize)]
            struct Row {
                x: f64,
                goldstein_g0: f64,
                goldstein_k: f64,
                prandtl_g0: f64,
            }
            #[derive(Serialize)]
            struct Out {
                blades: u32,
                pitch: f64,
                inv_pitch: f64,
                advance_ratio: f64,
                /// Empty: the lifting line has no regime to warn of; kept so that every
                /// command's JSON has `warnings`.
                warnings: Vec<String>,
                points: Vec<Row>,
            }
            let out = Out {
                warnings: Vec::new(),
                blades: args.blades,
                pitch,
                inv_pitch: 1.0 / pitch,
                advance_ratio: j,
                points: xs
                    .iter()
                    .map(|&x| Row {
                        x,
                        goldstein_g0: solution.factor(x),
                        goldstein_k: solution.circulation(x),
                        prandtl_g0: tiploss::prandtl(f64::from(args.blades), j, x),
                    })
                    .collect(),
            };
            to_json(&out)?
        }
    })
}
