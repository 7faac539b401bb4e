//! A trailing-edge camber flap on the blade: its geometry (`[propeller.flap]` of a propeller
//! file, and a `camber-flap` mechanism's), read and checked once for both. What a deflection
//! does to the sections is the aerodynamics' (`crate::aero::flap`, `docs/model.md` §8e).

use crate::input::{InputError, TableReader};
use crate::units::Kind;

/// Where the flap is and what it does per radian: a plain flap of chord fraction
/// `chord_fraction` over `x_start <= x <= x_end`, with the share `effectiveness` of
/// thin-airfoil theory's effectiveness and the drag factor `drag_factor`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlapGeometry {
    pub chord_fraction: f64,
    pub x_start: f64,
    pub x_end: f64,
    pub effectiveness: f64,
    pub drag_factor: f64,
}

impl FlapGeometry {
    /// Whether the station at `x` carries the flap.
    pub fn covers(&self, x: f64) -> bool {
        (self.x_start..=self.x_end).contains(&x)
    }
}

/// A blade's flap as set: its geometry and deflection [rad].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BladeFlap {
    pub geometry: FlapGeometry,
    pub deflection: f64,
}

/// The empirical factor `eta` of a plain flap's effectiveness by default (thin-airfoil
/// theory overpredicts it: viscous corrections lie below 1 and fall with the deflection).
/// Assumed, not calibrated against measured flap data in this version.
pub const DEFAULT_EFFECTIVENESS: f64 = 0.8;

/// The default coefficient `k` of the flap's drag increment `Delta Cd = k e delta^2`
/// (`delta` in radians). Assumed, not calibrated against measured flap data in this
/// version: `drag_factor` sets it from a section's data.
pub const DEFAULT_DRAG_FACTOR: f64 = 0.5;

/// The largest deflection a file may set [deg].
pub const MAX_DEFLECTION_DEG: f64 = 30.0;

/// The flap's keys besides its deflection.
pub const GEOMETRY_KEYS: [&str; 5] = [
    "chord_fraction",
    "x_start",
    "x_end",
    "effectiveness",
    "drag_factor",
];

/// Reads a flap's geometry from `r` (a blade of hub ratio `hub`): `chord_fraction` and
/// `x_start` required, `x_end` (default 1), `effectiveness` and `drag_factor` (defaults
/// [`DEFAULT_EFFECTIVENESS`], [`DEFAULT_DRAG_FACTOR`]).
pub fn read_geometry(r: &TableReader<'_>, hub: f64) -> Result<FlapGeometry, InputError> {
    let number = |key: &str, default: Option<f64>, range: (f64, f64), what: &str| {
        let v = match r.number(key)? {
            Some(v) => v,
            None => default.ok_or_else(|| r.missing(key))?,
        };
        if !(range.0..=range.1).contains(&v) {
            return Err(r.invalid(key, format!("{v} must be {what}")));
        }
        Ok(v)
    };
    let chord_fraction = number(
        "chord_fraction",
        None,
        (0.05, 0.5),
        "from 0.05 to 0.5 (the flap's share of the chord)",
    )?;
    let x_start = number("x_start", None, (0.0, 1.0), "from the hub ratio to 1")?;
    if x_start < hub {
        return Err(r.invalid(
            "x_start",
            format!("{x_start} is inside the hub (hub ratio {hub}): give x_start from {hub} to 1"),
        ));
    }
    let x_end = number("x_end", Some(1.0), (0.0, 1.0), "from the hub ratio to 1")?;
    if x_end <= x_start {
        return Err(r.invalid(
            "x_end",
            format!("{x_end} must be above x_start = {x_start}"),
        ));
    }
    let effectiveness = number(
        "effectiveness",
        Some(DEFAULT_EFFECTIVENESS),
        (0.01, 1.0),
        "from 0.01 to 1 (the share of thin-airfoil theory's flap effectiveness)",
    )?;
    let drag_factor = number(
        "drag_factor",
        Some(DEFAULT_DRAG_FACTOR),
        (0.0, 10.0),
        "from 0 to 10 (Delta Cd = drag_factor chord_fraction delta^2, delta in rad)",
    )?;
    Ok(FlapGeometry {
        chord_fraction,
        x_start,
        x_end,
        effectiveness,
        drag_factor,
    })
}

/// `[propeller.flap]`: the geometry and `deflection` (an angle, within
/// +-[`MAX_DEFLECTION_DEG`]).
pub fn read_blade_flap(
    value: &toml::Value,
    prefix: &str,
    hub: f64,
) -> Result<BladeFlap, InputError> {
    let table = crate::input::as_table(value, prefix)?;
    let r = TableReader::new(table, prefix);
    let mut keys = GEOMETRY_KEYS.to_vec();
    keys.push("deflection");
    r.only(&keys)?;
    let geometry = read_geometry(&r, hub)?;
    let deflection = r
        .quantity("deflection", Kind::Angle)?
        .ok_or_else(|| r.missing("deflection"))?;
    if deflection.abs() > MAX_DEFLECTION_DEG.to_radians() {
        return Err(r.invalid(
            "deflection",
            format!(
                "{:.4} deg must be within +-{MAX_DEFLECTION_DEG} deg",
                deflection.to_degrees()
            ),
        ));
    }
    Ok(BladeFlap {
        geometry,
        deflection,
    })
}

impl BladeFlap {
    /// The `[propeller.flap]` table as TOML text.
    pub fn to_toml(&self) -> String {
        let g = &self.geometry;
        format!(
            "\n[propeller.flap]\nchord_fraction = {:?}\nx_start = {:?}\nx_end = {:?}\neffectiveness = {:?}\ndrag_factor = {:?}\ndeflection = \"{:?} deg\"\n",
            g.chord_fraction,
            g.x_start,
            g.x_end,
            g.effectiveness,
            g.drag_factor,
            self.deflection.to_degrees()
        )
    }
}
