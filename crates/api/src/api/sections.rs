//! `map` (a blade's off-design map), `polar` (the section a station uses) and `goldstein`
//! (the tip-loss factor).

use super::ConditionRequest;
use super::request::{HasUnknown, Quantity, Unknown, at_most_one};
use crate::Result;
use crate::aero::flap::{self, Flap};
use crate::aero::goldstein_table;
use crate::aero::section::Compressibility;
use crate::aero::strip::{Condition, ModelOptions, Station, StripModel};
use crate::aero::tiploss;
use crate::input::InputError;
use crate::propeller::{Propeller, REYNOLDS_RANGE};
use crate::report::{self, table};
use crate::units::Kind;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// `polar`: the station, where the section is taken (a condition, or a Reynolds and Mach
/// number; with neither, the section's reference Reynolds number at Mach 0), the angles of
/// attack, and optionally a trailing-edge flap.
#[derive(Debug, Clone, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
#[serde(default)]
pub struct PolarRequest {
    /// Station x = r/R (between the hub ratio and 1).
    #[cfg_attr(feature = "cli", arg(long, default_value_t = 0.75))]
    pub x: f64,
    /// Advance ratio J = V/(n D) of an operating condition (needs --rpm).
    #[cfg_attr(
        feature = "cli",
        arg(long, short = 'J', conflicts_with = "speed", requires = "rpm")
    )]
    pub advance_ratio: Option<f64>,
    /// Airspeed of an operating condition (e.g. "300 kt"; needs --rpm).
    #[cfg_attr(feature = "cli", arg(long, requires = "rpm"))]
    pub speed: Option<Quantity>,
    /// Rotational speed [rev/min] of an operating condition.
    #[cfg_attr(feature = "cli", arg(long))]
    pub rpm: Option<f64>,
    /// Geometric altitude of an operating condition (ISA 1976; default sea level).
    #[cfg_attr(feature = "cli", arg(long, allow_hyphen_values = true))]
    pub altitude: Option<Quantity>,
    /// Reynolds number, instead of a condition (default: the section's reference).
    #[cfg_attr(feature = "cli", arg(long, conflicts_with_all = ["rpm", "speed", "advance_ratio"]))]
    pub reynolds: Option<f64>,
    /// Mach number, instead of a condition (default 0).
    #[cfg_attr(feature = "cli", arg(long, conflicts_with_all = ["rpm", "speed", "advance_ratio"]))]
    pub mach: Option<f64>,
    /// Compressibility correction of the section's lift slope at the condition's Mach
    /// number (none also drops the drag rise). A section's polar depends on no other model
    /// option (tip loss and stations shape a blade's integrals, not a section).
    #[cfg_attr(feature = "cli", arg(long, value_parser = super::request::named::<Compressibility>(), default_value_t = Compressibility::Kaplan))]
    pub compressibility: Compressibility,
    /// Angles of attack: from, to and step [deg].
    #[cfg_attr(feature = "cli", arg(long, num_args = 3, value_names = ["FROM", "TO", "STEP"], default_values_t = [-10.0, 25.0, 0.5], allow_hyphen_values = true))]
    pub alpha: Vec<f64>,
    /// A trailing-edge camber flap of this chord fraction (0.05 to 0.5) on the section,
    /// deflected by --flap-deflection (docs/model.md §8e).
    #[cfg_attr(feature = "cli", arg(long, requires = "flap_deflection"))]
    pub flap_chord: Option<f64>,
    /// The flap's deflection, trailing edge down positive (e.g. "5 deg").
    #[cfg_attr(
        feature = "cli",
        arg(long, requires = "flap_chord", allow_hyphen_values = true)
    )]
    pub flap_deflection: Option<Quantity>,
    /// The share of thin-airfoil theory's flap effectiveness (default 0.8, assumed).
    #[cfg_attr(feature = "cli", arg(long, default_value_t = flap::DEFAULT_EFFECTIVENESS))]
    pub flap_effectiveness: f64,
    /// The flap's drag factor k of Delta Cd = k c_f/c delta^2 (default 0.5, assumed).
    #[cfg_attr(feature = "cli", arg(long, default_value_t = flap::DEFAULT_DRAG_FACTOR))]
    pub flap_drag_factor: f64,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", arg(skip))]
    pub unknown: Unknown,
}

impl Default for PolarRequest {
    fn default() -> Self {
        Self {
            x: 0.75,
            advance_ratio: None,
            speed: None,
            rpm: None,
            altitude: None,
            reynolds: None,
            mach: None,
            compressibility: Compressibility::Kaplan,
            alpha: vec![-10.0, 25.0, 0.5],
            flap_chord: None,
            flap_deflection: None,
            flap_effectiveness: flap::DEFAULT_EFFECTIVENESS,
            flap_drag_factor: flap::DEFAULT_DRAG_FACTOR,
            unknown: Unknown::new(),
        }
    }
}

impl HasUnknown for PolarRequest {
    fn unknown(&self) -> &Unknown {
        &self.unknown
    }
}

/// A section polar, as `polar --format json` prints it.
#[derive(Debug, Serialize)]
pub struct PolarRun {
    pub propeller: String,
    pub x: f64,
    pub mach: f64,
    pub reynolds: f64,
    pub kind: &'static str,
    pub warnings: Vec<String>,
    pub points: Vec<report::polar::PolarPoint>,
    /// Where the section is taken (station, Reynolds and Mach numbers), for titles.
    #[serde(skip)]
    pub place: String,
}

impl PolarRun {
    /// The polar's table.
    pub fn frame(&self) -> Result<table::Frame> {
        Ok(report::polar::frame_of(&self.points)?)
    }

    /// Writes the table and the plots into `out` (atomically).
    pub fn write(&self, out: &Path) -> Result<PathBuf> {
        Ok(report::polar::write(&self.points, &self.place, out)?)
    }
}

/// `polar`.
pub fn polar(propeller: &Propeller, request: &PolarRequest) -> Result<PolarRun> {
    let r = request;
    if !(r.x >= propeller.hub_ratio && r.x < 1.0) {
        return Err(InputError::field(
            "--x",
            format!(
                "{} must be from the hub ratio {} to below 1",
                r.x, propeller.hub_ratio
            ),
        )
        .into());
    }
    let &[from, to, step] = r.alpha.as_slice() else {
        return Err(InputError::field(
            "--alpha",
            format!(
                "give three angles, FROM TO STEP in deg, not {}",
                r.alpha.len()
            ),
        )
        .into());
    };
    if !(from < to && step > 0.0 && (to - from) / step <= 10_000.0 && from >= -90.0 && to <= 90.0) {
        return Err(InputError::field(
            "--alpha",
            "give FROM TO STEP in deg with -90 <= FROM < TO <= 90 and at most 10000 steps".into(),
        )
        .into());
    }
    let mut station = polar_station(r, propeller)?;
    let shift = match (r.flap_chord, &r.flap_deflection) {
        (Some(e), Some(d)) => {
            let delta = d.value("--flap-deflection", Kind::Angle)?;
            let flap = polar_flap(e, delta, r.flap_effectiveness, r.flap_drag_factor)?;
            station.extra_drag = flap.drag_per_deflection_squared() * delta * delta;
            flap.angle_per_deflection() * delta
        }
        // The propeller file's own flap, where it sets one (its drag is the station's).
        (None, None) => propeller
            .flap
            .map_or(0.0, |f| flap::at_station(&f, station.x).0),
        (Some(_), None) => {
            return Err(InputError::field(
                "--flap-deflection",
                "give the flap's deflection with its chord (--flap-chord)".into(),
            )
            .into());
        }
        (None, Some(_)) => {
            return Err(InputError::field(
                "--flap-chord",
                "give the flap's chord fraction with its deflection (--flap-deflection)".into(),
            )
            .into());
        }
    };
    let points = report::polar::sample(&station, from, to, step, shift);
    Ok(PolarRun {
        propeller: propeller.name.clone(),
        x: station.x,
        mach: station.polar.mach,
        reynolds: station.reynolds,
        kind: match (&station.parametric, &station.table) {
            (Some(_), _) => "parametric",
            (None, Some(_)) => "table",
            (None, None) => "quartic",
        },
        warnings: Vec::new(),
        place: report::polar::describe(&station),
        points,
    })
}

/// The flap of `polar`'s fields, checked as the mission file's is.
fn polar_flap(e: f64, delta: f64, eta: f64, k: f64) -> Result<Flap> {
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
    Ok(Flap {
        chord_fraction: e,
        effectiveness: eta,
        drag_factor: k,
    })
}

/// The station whose section `polar` shows: at the operating condition, or at the given
/// (or the section's reference) Reynolds and Mach numbers.
fn polar_station(r: &PolarRequest, propeller: &Propeller) -> Result<Station> {
    let options = ModelOptions {
        compressibility: r.compressibility,
        ..Default::default()
    };
    let at_condition = r.rpm.is_some() || r.advance_ratio.is_some() || r.speed.is_some();
    if at_condition {
        if let Some(flag) = [("--reynolds", r.reynolds), ("--mach", r.mach)]
            .iter()
            .find_map(|(f, v)| v.map(|_| *f))
        {
            return Err(InputError::field(
                flag,
                "cannot be given with an operating condition (--rpm, --advance-ratio, --speed), which sets it".into(),
            )
            .into());
        }
        let condition = ConditionRequest {
            advance_ratio: r.advance_ratio,
            speed: r.speed.clone(),
            rpm: r.rpm,
            altitude: r.altitude.clone(),
        };
        let cond = condition.condition(propeller)?;
        return Ok(StripModel::new(propeller, &cond, &options)?.station_at(r.x)?);
    }
    let mach = r.mach.unwrap_or(0.0);
    if !(0.0..1.0).contains(&mach) {
        return Err(
            InputError::field("--mach", format!("{mach} must be from 0 to below 1")).into(),
        );
    }
    let reynolds = match (r.reynolds, propeller.reference_reynolds(r.x)) {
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
    Ok(model.station_with_flow(r.x, mach, reynolds)?)
}

/// `goldstein`: the blade count, the wake pitch (as 1/l, l or J = pi l; one of them) and
/// the stations (default 0.1, 0.2, ..., 0.9, 0.95, 0.975, 1).
#[derive(Debug, Clone, Default, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
#[cfg_attr(
    feature = "cli",
    command(group(clap::ArgGroup::new("wake").required(true).args(["inv_pitch", "pitch", "advance_ratio"])))
)]
#[serde(default)]
pub struct GoldsteinRequest {
    /// Number of blades B (>= 2).
    #[cfg_attr(feature = "cli", arg(long, required = true))]
    pub blades: Option<u32>,
    /// Inverse wake pitch 1/l, as in Tibery & Wrench's tables.
    #[cfg_attr(feature = "cli", arg(long))]
    pub inv_pitch: Option<f64>,
    /// Wake pitch l = J/pi (pitch of the helical sheets over 2 pi R; not a blade angle).
    #[cfg_attr(feature = "cli", arg(long = "wake-pitch", alias = "pitch"))]
    pub pitch: Option<f64>,
    /// Advance ratio J (l = J/pi).
    #[cfg_attr(feature = "cli", arg(long, short = 'J'))]
    pub advance_ratio: Option<f64>,
    /// Stations x to print; default 0.1, 0.2, ..., 0.9, 0.95, 0.975, 1.
    #[cfg_attr(feature = "cli", arg(long, value_delimiter = ','))]
    pub x: Option<Vec<f64>>,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", arg(skip))]
    pub unknown: Unknown,
}

impl HasUnknown for GoldsteinRequest {
    fn unknown(&self) -> &Unknown {
        &self.unknown
    }
}

/// One station of [`GoldsteinTable`].
#[derive(Debug, Serialize)]
pub struct GoldsteinRow {
    pub x: f64,
    pub goldstein_g0: f64,
    pub goldstein_k: f64,
    pub prandtl_g0: f64,
}

/// Goldstein's factor over the span, beside Prandtl's, as `goldstein --format json`
/// prints it.
#[derive(Debug, Serialize)]
pub struct GoldsteinTable {
    pub blades: u32,
    pub pitch: f64,
    pub inv_pitch: f64,
    pub advance_ratio: f64,
    /// Empty: the lifting line has no regime to warn of; kept so that every command's
    /// JSON has `warnings`.
    pub warnings: Vec<String>,
    pub points: Vec<GoldsteinRow>,
}

impl GoldsteinTable {
    /// The table.
    pub fn frame(&self) -> Result<table::Frame> {
        let p = &self.points;
        Ok(table::frame(vec![
            table::float_column("x", p.iter().map(|r| r.x)),
            table::float_column("goldstein_g0", p.iter().map(|r| r.goldstein_g0)),
            table::float_column("goldstein_k", p.iter().map(|r| r.goldstein_k)),
            table::float_column("prandtl_g0", p.iter().map(|r| r.prandtl_g0)),
        ])?)
    }
}

/// `goldstein`.
pub fn goldstein(request: &GoldsteinRequest) -> Result<GoldsteinTable> {
    let r = request;
    let blades = r.blades.ok_or_else(|| {
        InputError::field("--blades", "give the number of blades B (>= 2)".into())
    })?;
    at_most_one(&[
        ("--inv-pitch", r.inv_pitch.is_some()),
        ("--wake-pitch", r.pitch.is_some()),
        ("--advance-ratio", r.advance_ratio.is_some()),
    ])?;
    let pitch = match (r.inv_pitch, r.pitch, r.advance_ratio) {
        (Some(inv), _, _) if inv > 0.0 => 1.0 / inv,
        (Some(inv), _, _) => {
            return Err(InputError::field("--inv-pitch", format!("{inv} must be positive")).into());
        }
        (_, Some(l), _) => l,
        (_, _, Some(j)) => j / std::f64::consts::PI,
        _ => {
            return Err(InputError::field(
                "--inv-pitch",
                "give the wake pitch: --inv-pitch, --wake-pitch or --advance-ratio".into(),
            )
            .into());
        }
    };
    let solution = goldstein_table::cached(blades, pitch)?;
    let xs = r.x.clone().unwrap_or_else(|| {
        vec![
            0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 0.975, 1.0,
        ]
    });
    if let Some(bad) = xs.iter().find(|x| !(**x > 0.0 && **x <= 1.0)) {
        return Err(InputError::field("--x", format!("{bad} must be in (0, 1]")).into());
    }
    let j = pitch * std::f64::consts::PI;
    Ok(GoldsteinTable {
        warnings: Vec::new(),
        blades,
        pitch,
        inv_pitch: 1.0 / pitch,
        advance_ratio: j,
        points: xs
            .iter()
            .map(|&x| GoldsteinRow {
                x,
                goldstein_g0: solution.factor(x),
                goldstein_k: solution.circulation(x),
                prandtl_g0: tiploss::prandtl(f64::from(blades), j, x),
            })
            .collect(),
    })
}
