//! Quantities with units at the edges of the program.
//!
//! Every dimensional input is written as a number followed by a unit (`"110 in"`,
//! `"300 kt"`, `"850 hp"`); [`parse`] turns it into SI (m, m/s, W, N, m², rad, s)
//! and names the field when the unit is unknown or of the wrong kind. Inside the
//! engine everything is SI and angles are radians; degrees appear only in output.
//!
//! Conversion factors are the exact international definitions (1 in = 0.0254 m,
//! 1 ft = 0.3048 m, 1 kt = 1852/3600 m/s, 1 lb = 0.45359237 kg, g0 = 9.80665 m/s²,
//! 1 hp = 550 ft·lbf/s = 745.69987 W), as quoted in `docs/model.md` section 8.

use std::fmt;
use thiserror::Error;

/// Standard gravity [m/s²], used to turn a mass into a weight.
pub const STANDARD_GRAVITY: f64 = 9.80665;
/// One international foot [m].
pub const FOOT: f64 = 0.3048;
/// One inch [m].
pub const INCH: f64 = 0.0254;
/// One international knot [m/s].
pub const KNOT: f64 = 1852.0 / 3600.0;
/// One pound (mass) [kg].
pub const POUND: f64 = 0.453_592_37;
/// One pound-force [N].
pub const POUND_FORCE: f64 = POUND * STANDARD_GRAVITY;
/// One mechanical horsepower, 550 ft·lbf/s [W].
pub const HORSEPOWER: f64 = 550.0 * FOOT * POUND_FORCE;

/// The units people read results in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum UnitSystem {
    /// m, m/s, kW, N, kg.
    Si,
    /// ft, kt, hp, lbf, lb.
    #[default]
    Us,
    /// Both, side by side.
    Both,
}

crate::named!(UnitSystem {
    Si => "si",
    Us => "us",
    Both => "both",
});

impl UnitSystem {
    /// Whether SI columns are shown.
    pub fn si(self) -> bool {
        self != UnitSystem::Us
    }

    /// Whether US customary columns are shown.
    pub fn us(self) -> bool {
        self != UnitSystem::Si
    }
}

/// The physical kind of a quantity; each kind has its own set of accepted units.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Length,
    Speed,
    Power,
    Force,
    /// A weight: a force, or a mass that is turned into its weight under standard gravity.
    Weight,
    Area,
    Angle,
    Duration,
    /// Brake specific fuel consumption: fuel mass per shaft work [kg/J].
    FuelConsumption,
}

impl Kind {
    /// The kind's name with its article ("a length", "an area", "an angle").
    pub fn with_article(self) -> String {
        let name = self.to_string();
        let article = if name.starts_with(['a', 'e', 'i', 'o', 'u']) {
            "an"
        } else {
            "a"
        };
        format!("{article} {name}")
    }

    fn units(self) -> &'static [(&'static str, f64)] {
        match self {
            Kind::Length => &[
                ("m", 1.0),
                ("cm", 0.01),
                ("mm", 0.001),
                ("km", 1000.0),
                ("ft", FOOT),
                ("in", INCH),
                ("nmi", 1852.0),
            ],
            Kind::Speed => &[
                ("m/s", 1.0),
                ("km/h", 1.0 / 3.6),
                ("kt", KNOT),
                ("kts", KNOT),
                ("knots", KNOT),
                ("mph", 1609.344 / 3600.0),
                ("ft/s", FOOT),
                ("ft/min", FOOT / 60.0),
                ("m/min", 1.0 / 60.0),
            ],
            Kind::Power => &[
                ("W", 1.0),
                ("kW", 1000.0),
                ("MW", 1.0e6),
                ("hp", HORSEPOWER),
                // Shaft horsepower (turboprops): the same mechanical horsepower.
                ("shp", HORSEPOWER),
            ],
            Kind::Force => &[("N", 1.0), ("kN", 1000.0), ("lbf", POUND_FORCE)],
            Kind::Weight => &[
                ("N", 1.0),
                ("kN", 1000.0),
                ("lbf", POUND_FORCE),
                ("kg", STANDARD_GRAVITY),
                ("lb", POUND_FORCE),
            ],
            Kind::Area => &[
                ("m2", 1.0),
                ("m^2", 1.0),
                ("ft2", FOOT * FOOT),
                ("ft^2", FOOT * FOOT),
                ("in2", INCH * INCH),
                ("in^2", INCH * INCH),
            ],
            Kind::Angle => &[
                ("rad", 1.0),
                ("deg", std::f64::consts::PI / 180.0),
                ("°", std::f64::consts::PI / 180.0),
            ],
            Kind::Duration => &[("s", 1.0), ("min", 60.0), ("h", 3600.0), ("hr", 3600.0)],
            Kind::FuelConsumption => &[
                ("kg/J", 1.0),
                ("lb/hp/h", POUND / (HORSEPOWER * 3600.0)),
                ("lb/(hp h)", POUND / (HORSEPOWER * 3600.0)),
                ("lb/hp/hr", POUND / (HORSEPOWER * 3600.0)),
                ("lb/shp/h", POUND / (HORSEPOWER * 3600.0)),
                ("lb/shp/hr", POUND / (HORSEPOWER * 3600.0)),
                ("g/kW/h", 1e-3 / (1e3 * 3600.0)),
                ("g/kWh", 1e-3 / (1e3 * 3600.0)),
                ("g/(kW h)", 1e-3 / (1e3 * 3600.0)),
                ("kg/kW/h", 1.0 / (1e3 * 3600.0)),
                ("kg/kWh", 1.0 / (1e3 * 3600.0)),
            ],
        }
    }

    /// The accepted unit symbols, comma-separated.
    pub fn accepted(self) -> String {
        let names: Vec<&str> = self.units().iter().map(|(u, _)| *u).collect();
        names.join(", ")
    }

    fn all() -> [Kind; 9] {
        [
            Kind::Length,
            Kind::Speed,
            Kind::Power,
            Kind::Force,
            Kind::Weight,
            Kind::Area,
            Kind::Angle,
            Kind::Duration,
            Kind::FuelConsumption,
        ]
    }
}

impl fmt::Display for Kind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self {
            Kind::Length => "length",
            Kind::Speed => "speed",
            Kind::Power => "power",
            Kind::Force => "force",
            Kind::Weight => "weight",
            Kind::Area => "area",
            Kind::Angle => "angle",
            Kind::Duration => "duration",
            Kind::FuelConsumption => "specific fuel consumption",
        };
        f.write_str(s)
    }
}

/// Why a quantity string could not be read; always names the field.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum UnitError {
    #[error("{field}: '{text}' is not a number followed by a unit (for example \"{example}\")")]
    Malformed {
        field: String,
        text: String,
        example: String,
    },
    #[error("{field}: '{text}' has no unit; {} needs one of: {accepted}", .kind.with_article())]
    MissingUnit {
        field: String,
        text: String,
        kind: Kind,
        accepted: String,
    },
    #[error("{field}: '{unit}' is a unit of {found}, but {} is expected ({accepted})", .kind.with_article())]
    WrongKind {
        field: String,
        unit: String,
        found: Kind,
        kind: Kind,
        accepted: String,
    },
    #[error("{field}: unknown unit '{unit}' for {}; use one of: {accepted}", .kind.with_article())]
    UnknownUnit {
        field: String,
        unit: String,
        kind: Kind,
        accepted: String,
    },
}

fn example(kind: Kind) -> &'static str {
    match kind {
        Kind::Length => "110 in",
        Kind::Speed => "300 kt",
        Kind::Power => "850 hp",
        Kind::Force => "800 lbf",
        Kind::Weight => "7394 lb",
        Kind::Area => "193.75 ft2",
        Kind::Angle => "26 deg",
        Kind::Duration => "3 h",
        Kind::FuelConsumption => "0.58 lb/hp/h",
    }
}

/// Splits `"110 in"` / `"220kt"` into the number and the unit text.
fn split_number(text: &str) -> Option<(f64, &str)> {
    let t = text.trim();
    let end = t
        .char_indices()
        .find(|&(i, c)| {
            !(c.is_ascii_digit()
                || c == '.'
                || c == '+'
                || c == '-'
                || ((c == 'e' || c == 'E')
                    && t[i + 1..]
                        .chars()
                        .next()
                        .is_some_and(|n| n.is_ascii_digit() || n == '-' || n == '+')))
        })
        .map_or(t.len(), |(i, _)| i);
    let value: f64 = t[..end].parse().ok()?;
    Some((value, t[end..].trim()))
}

/// Parses `text` as a quantity of `kind` and returns it in SI units.
///
/// `field` is the name reported in errors (for example `propeller.diameter`).
pub fn parse(field: &str, text: &str, kind: Kind) -> Result<f64, UnitError> {
    let Some((value, unit)) = split_number(text) else {
        return Err(UnitError::Malformed {
            field: field.to_string(),
            text: text.to_string(),
            example: example(kind).to_string(),
        });
    };
    if !value.is_finite() {
        return Err(UnitError::Malformed {
            field: field.to_string(),
            text: text.to_string(),
            example: example(kind).to_string(),
        });
    }
    if unit.is_empty() {
        return Err(UnitError::MissingUnit {
            field: field.to_string(),
            text: text.to_string(),
            kind,
            accepted: kind.accepted(),
        });
    }
    if let Some((_, factor)) = kind.units().iter().find(|(u, _)| *u == unit) {
        return Ok(value * factor);
    }
    if let Some(found) = Kind::all()
        .into_iter()
        .find(|k| k.units().iter().any(|(u, _)| *u == unit))
    {
        return Err(UnitError::WrongKind {
            field: field.to_string(),
            unit: unit.to_string(),
            found,
            kind,
            accepted: kind.accepted(),
        });
    }
    Err(UnitError::UnknownUnit {
        field: field.to_string(),
        unit: unit.to_string(),
        kind,
        accepted: kind.accepted(),
    })
}

/// A range `START..END:COUNT` of evenly spaced values.
#[derive(Debug, Clone, PartialEq)]
pub struct Range {
    /// The values in SI units.
    pub values: Vec<f64>,
    /// SI units per unit of `START` (1 for plain numbers).
    pub unit_factor: f64,
    /// The unit of `START` as written (empty for plain numbers).
    pub unit: String,
}

/// Parses `START..END:COUNT` (`kind` given: each bound with its unit, e.g. `220kt..320kt:11`;
/// `None`: plain numbers), `COUNT` from 1 to `max_count`, `START <= END`. The error is the
/// message to attach to the field.
pub fn parse_range(
    field: &str,
    text: &str,
    kind: Option<Kind>,
    max_count: usize,
) -> Result<Range, String> {
    let (bounds, count) = text
        .rsplit_once(':')
        .ok_or("missing ':COUNT' (the number of values)")?;
    let count: usize = count
        .trim()
        .parse()
        .map_err(|_| format!("COUNT '{count}' is not a whole number"))?;
    if !(1..=max_count).contains(&count) {
        return Err(format!("COUNT must be from 1 to {max_count}"));
    }
    let (start, end) = bounds.split_once("..").ok_or("expected START..END:COUNT")?;
    let (lo, hi, unit_factor, unit) = match kind {
        Some(kind) => {
            let lo = parse(field, start, kind).map_err(|e| e.to_string())?;
            let hi = parse(field, end, kind).map_err(|e| e.to_string())?;
            let unit = start
                .trim()
                .trim_start_matches(|c: char| c.is_ascii_digit() || ".+-eE".contains(c))
                .trim();
            let factor = parse(field, &format!("1 {unit}"), kind).map_err(|e| e.to_string())?;
            (lo, hi, factor, unit.to_string())
        }
        None => {
            let number = |t: &str| {
                t.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| format!("'{t}' is not a number"))
            };
            (number(start)?, number(end)?, 1.0, String::new())
        }
    };
    if hi < lo {
        return Err(format!("END {end} is below START {start}"));
    }
    if count > 1 && hi == lo {
        return Err("START and END are equal: use COUNT = 1".into());
    }
    let values = (0..count)
        .map(|k| {
            if count == 1 {
                lo
            } else {
                lo + (hi - lo) * k as f64 / (count - 1) as f64
            }
        })
        .collect();
    Ok(Range {
        values,
        unit_factor,
        unit,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn converts_specific_fuel_consumption() {
        // Hand values: 0.58 lb/hp/h = 0.58 x 0.45359237 kg / (745.69987 W x 3600 s)
        // = 9.8000e-8 kg/J = 352.80 g/kWh; 350 g/kW/h = 9.7222e-8 kg/J.
        let us = parse("sfc", "0.58 lb/hp/h", Kind::FuelConsumption).unwrap();
        assert_relative_eq!(us, 9.800_02e-8, max_relative = 1e-5);
        assert_relative_eq!(us * 3.6e9, 352.801, max_relative = 1e-5);
        assert_relative_eq!(
            parse("sfc", "350 g/kW/h", Kind::FuelConsumption).unwrap(),
            350.0 / 3.6e9,
            max_relative = 1e-12
        );
        assert!(matches!(
            parse("sfc", "0.58 lb", Kind::FuelConsumption),
            Err(UnitError::WrongKind { .. })
        ));
        // Turboprop units: shaft horsepower is the mechanical horsepower, 745.69987 W.
        assert_eq!(
            parse("sfc", "0.58 lb/shp/h", Kind::FuelConsumption).unwrap(),
            us
        );
        assert_relative_eq!(
            parse("max_power", "850 shp", Kind::Power).unwrap(),
            850.0 * 745.699_871_582_270_2,
            max_relative = 1e-15
        );
    }

    #[test]
    fn converts_the_paper_units() {
        // Hand values: 110 in = 2.794 m; 300 kt = 154.333 m/s; 850 hp = 633.84 kW.
        assert_relative_eq!(parse("d", "110 in", Kind::Length).unwrap(), 2.794);
        assert_relative_eq!(
            parse("v", "300 kt", Kind::Speed).unwrap(),
            154.333_333,
            max_relative = 1e-8
        );
        assert_relative_eq!(
            parse("p", "850 hp", Kind::Power).unwrap(),
            850.0 * 745.699_87,
            max_relative = 1e-8
        );
        assert_relative_eq!(
            parse("w", "7394 lb", Kind::Weight).unwrap(),
            7394.0 * 4.448_221_6,
            max_relative = 1e-8
        );
        assert_relative_eq!(
            parse("s", "193.75 ft2", Kind::Area).unwrap(),
            18.000_0,
            max_relative = 1e-4
        );
        assert_relative_eq!(
            parse("a", "180 deg", Kind::Angle).unwrap(),
            std::f64::consts::PI
        );
        assert_relative_eq!(parse("t", "3 h", Kind::Duration).unwrap(), 10800.0);
        assert_relative_eq!(parse("h", "15000ft", Kind::Length).unwrap(), 4572.0);
        assert_relative_eq!(parse("x", "-1.5e3 m", Kind::Length).unwrap(), -1500.0);
    }

    #[test]
    fn errors_name_the_field_and_the_problem() {
        let e = parse("propeller.diameter", "110 furlong", Kind::Length).unwrap_err();
        assert!(matches!(e, UnitError::UnknownUnit { .. }));
        assert!(e.to_string().contains("propeller.diameter"));
        let e = parse("segment.speed", "300 hp", Kind::Speed).unwrap_err();
        assert!(matches!(
            e,
            UnitError::WrongKind {
                found: Kind::Power,
                ..
            }
        ));
        let e = parse("propeller.diameter", "110", Kind::Length).unwrap_err();
        assert!(matches!(e, UnitError::MissingUnit { .. }));
        let e = parse("propeller.diameter", "big", Kind::Length).unwrap_err();
        assert!(matches!(e, UnitError::Malformed { .. }));
    }
}
