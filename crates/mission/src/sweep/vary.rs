//! A varied field: `SEGMENT.FIELD=START..END:COUNT` parsed against the mission.

use super::MAX_POINTS;
use crate::input::InputError;
use crate::mission::fields::{self, Field, MECHANISM_FIELDS, SEGMENT_FIELDS};
use crate::units;

/// One varied field.
#[derive(Debug, Clone, PartialEq)]
pub struct Vary {
    /// The segment's name, `aircraft`, `engine`, `propeller`, or a mechanism's name.
    pub table: String,
    /// `table` names a `[[mechanism]]`: the sweep designs it at every point.
    pub mechanism: bool,
    pub field: String,
    /// Column label, with the unit of `START` (e.g. `dash.speed_kt`).
    pub label: String,
    /// The unit of `START` as written (`kt`; empty for plain numbers).
    pub unit: String,
    /// Values in the file's SI units.
    pub values: Vec<f64>,
    /// The same values in the unit of `START`, for tables.
    pub shown: Vec<f64>,
}

fn vary_error(spec: &str, message: String) -> InputError {
    InputError::field(&format!("--vary {spec}"), message)
}

/// Parses `SEGMENT.FIELD=START..END:COUNT` (or `MECHANISM.limit=...`) against the
/// mission's segment and mechanism names.
pub fn parse_vary(
    spec: &str,
    segments: &[String],
    mechanisms: &[String],
) -> Result<Vary, InputError> {
    let (target, range) = spec.split_once('=').ok_or_else(|| {
        vary_error(
            spec,
            "expected SEGMENT.FIELD=START..END:COUNT, e.g. dash.speed=220kt..320kt:11".into(),
        )
    })?;
    let (table, field) = target.rsplit_once('.').ok_or_else(|| {
        vary_error(
            spec,
            format!(
                "'{target}' is not SEGMENT.FIELD (or aircraft.FIELD, engine.FIELD, propeller.diameter, MECHANISM.limit)"
            ),
        )
    })?;
    let is_segment = segments.iter().any(|s| s == table);
    let mechanism = mechanisms.iter().any(|m| m == table);
    let fields: &'static [Field] = if let Some(f) = fields::of_place(table) {
        f
    } else if is_segment && mechanism {
        return Err(vary_error(
            spec,
            format!("'{table}' names both a segment and a mechanism; rename one of them"),
        ));
    } else if mechanism {
        &MECHANISM_FIELDS
    } else if is_segment {
        &SEGMENT_FIELDS
    } else {
        let mut known = segments.join(", ");
        if !mechanisms.is_empty() {
            known.push_str(&format!("; mechanisms: {}", mechanisms.join(", ")));
        }
        return Err(vary_error(
            spec,
            format!("no segment or mechanism '{table}'; the mission has segments: {known}"),
        ));
    };
    let field_spec = fields::find(fields, field).ok_or_else(|| {
        let names: Vec<&str> = fields.iter().map(|f| f.name).collect();
        vary_error(
            spec,
            format!(
                "'{field}' cannot be varied; use one of: {}",
                names.join(", ")
            ),
        )
    })?;
    let (values, shown, written) = grid_values(spec, target, range, field_spec)?;
    let unit = written.replace('/', "_per_").replace('^', "");
    let label = if unit.is_empty() {
        target.to_string()
    } else {
        format!("{target}_{unit}")
    };
    Ok(Vary {
        table: table.to_string(),
        mechanism,
        field: field.to_string(),
        label,
        unit: written,
        values,
        shown,
    })
}

/// The `START..END:COUNT` part of a vary: the values in SI, the same in the unit of
/// `START`, and that unit as written.
fn grid_values(
    spec: &str,
    target: &str,
    range: &str,
    field_spec: &Field,
) -> Result<(Vec<f64>, Vec<f64>, String), InputError> {
    let r = units::parse_range(
        &format!("--vary {target}"),
        range,
        field_spec.kind,
        MAX_POINTS,
    )
    .map_err(|m| vary_error(spec, m))?;
    let shown = r.values.iter().map(|v| v / r.unit_factor).collect();
    Ok((r.values, shown, r.unit))
}
