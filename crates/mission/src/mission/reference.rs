//! Published values to set beside the study's own (`[[reference]]` in a mission file): a
//! paper's table, a test report, another tool's run. Each names its source, the segment
//! and, for a value of one blade flown at another segment, the blade.

use crate::input::{InputError, TableReader, as_table};
use crate::names::Named;
use toml::Value;

/// A quantity that a reference may state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    AdvanceRatio,
    ThrustCoefficient,
    PowerCoefficient,
    Efficiency,
    Beta75Deg,
    TotalTwistDeg,
    SpeedKt,
    ThrustLbf,
    PowerHp,
    Cl,
    Cd0,
    Cdi,
    Cd,
    /// Shaft power of the blade at the segment less the segment's own blade's [hp].
    PowerVsOwnHp,
    /// Efficiency of the blade at the segment relative to the segment's own blade [%].
    EfficiencyVsOwnPercent,
}

crate::named!(Quantity {
    AdvanceRatio => "advance_ratio",
    ThrustCoefficient => "ct",
    PowerCoefficient => "cp",
    Efficiency => "efficiency",
    Beta75Deg => "beta75_deg",
    TotalTwistDeg => "total_twist_deg",
    SpeedKt => "speed_kt",
    ThrustLbf => "thrust_lbf",
    PowerHp => "power_hp",
    Cl => "cl",
    Cd0 => "cd0",
    Cdi => "cdi",
    Cd => "cd",
    PowerVsOwnHp => "power_vs_own_hp",
    EfficiencyVsOwnPercent => "efficiency_vs_own_percent",
});

impl Quantity {
    /// Whether the quantity compares a blade with the segment's own (needs `blade`).
    pub fn is_relative(self) -> bool {
        matches!(
            self,
            Quantity::PowerVsOwnHp | Quantity::EfficiencyVsOwnPercent
        )
    }
}

/// One `[[reference]]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Reference {
    /// Where the values come from (`"Dorfling & Rokhsaz 2015, Table 5"`).
    pub source: String,
    pub segment: String,
    /// The blade (its design segment) flown at `segment`; `None`: the segment's own blade.
    pub blade: Option<String>,
    /// The published values (by quantity name).
    pub values: Vec<(Quantity, f64)>,
}

/// Reads the `[[reference]]` tables; `segments` are the mission's segment names.
pub fn read(value: Option<&Value>, segments: &[String]) -> Result<Vec<Reference>, InputError> {
    let items = match value {
        None => return Ok(Vec::new()),
        Some(Value::Array(items)) => items,
        Some(_) => {
            return Err(InputError::field(
                "reference",
                "must be one or more [[reference]] tables".into(),
            ));
        }
    };
    items
        .iter()
        .enumerate()
        .map(|(i, item)| one(as_table(item, &format!("reference[{i}]"))?, i, segments))
        .collect()
}

fn one(t: &toml::Table, i: usize, segments: &[String]) -> Result<Reference, InputError> {
    let r = TableReader::new(t, &format!("reference[{i}]"));
    let known = |name: &str| segments.iter().any(|s| s == name);
    let source = r.string("source")?.ok_or_else(|| r.missing("source"))?;
    let segment = r.string("segment")?.ok_or_else(|| r.missing("segment"))?;
    if !known(&segment) {
        return Err(r.invalid(
            "segment",
            format!(
                "no segment '{segment}'; the mission has: {}",
                segments.join(", ")
            ),
        ));
    }
    let blade = r.string("blade")?;
    if let Some(b) = &blade
        && !known(b)
    {
        return Err(r.invalid(
            "blade",
            format!(
                "no blade '{b}' (blades are named by their design segment: {})",
                segments.join(", ")
            ),
        ));
    }
    let mut values = Vec::new();
    for (key, v) in t {
        if ["source", "segment", "blade"].contains(&key.as_str()) {
            continue;
        }
        let q = Quantity::from_name(key).map_err(|m| r.invalid(key, m))?;
        let x = match v {
            Value::Float(x) => *x,
            Value::Integer(n) => *n as f64,
            _ => return Err(r.invalid(key, "must be a number".into())),
        };
        if !x.is_finite() {
            return Err(r.invalid(key, format!("{x} must be finite")));
        }
        if q.is_relative() && blade.is_none() {
            return Err(r.invalid(
                key,
                "compares a blade with the segment's own: give the blade".into(),
            ));
        }
        values.push((q, x));
    }
    if values.is_empty() {
        return Err(r.invalid(
            "segment",
            format!(
                "states no value; give some of: {}",
                Quantity::names().join(", ")
            ),
        ));
    }
    Ok(Reference {
        source,
        segment,
        blade,
        values,
    })
}
