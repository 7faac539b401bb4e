//! Reading TOML input files: typed fields with units, and errors that name the field.

use crate::units::{self, Kind};
use std::path::Path;
use thiserror::Error;
use toml::Value;

/// A problem with an input file or a command-line value; always names the field.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum InputError {
    #[error("{path}: cannot read the file: {message}")]
    Io { path: String, message: String },
    #[error("{path}{}: malformed TOML: {message}", line.map(|l| format!(", line {l}")).unwrap_or_default())]
    Toml {
        path: String,
        message: String,
        line: Option<usize>,
    },
    #[error("{field}: {message}")]
    Field { field: String, message: String },
    #[error(transparent)]
    Unit(#[from] crate::units::UnitError),
}

impl InputError {
    /// A field-level error: `field` is the dotted path (`propeller.span.x`).
    pub fn field(field: &str, message: String) -> Self {
        InputError::Field {
            field: field.to_string(),
            message,
        }
    }
}

/// Largest input file read [bytes]: every real input is a few kB; this refuses a device
/// or a wrong file before it is read into memory.
pub const MAX_INPUT_BYTES: u64 = 16 * 1024 * 1024;

/// Reads a text input file of at most [`MAX_INPUT_BYTES`]; errors name the file.
pub fn read_text(path: &Path) -> Result<String, InputError> {
    use std::io::Read;
    let io = |e: std::io::Error| InputError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    let file = std::fs::File::open(path).map_err(io)?;
    let mut text = String::new();
    file.take(MAX_INPUT_BYTES + 1)
        .read_to_string(&mut text)
        .map_err(io)?;
    if text.len() as u64 > MAX_INPUT_BYTES {
        return Err(InputError::Io {
            path: path.display().to_string(),
            message: format!(
                "larger than {} MiB; this is not a proptrade input file",
                MAX_INPUT_BYTES / (1024 * 1024)
            ),
        });
    }
    Ok(text)
}

/// Reads and parses a TOML file; errors name the file (and the line of a syntax error).
pub fn read_table(path: &Path) -> Result<toml::Table, InputError> {
    parse_table(&read_text(path)?, &path.display().to_string())
}

/// Parses a TOML file's text; errors name `source` (the file) and the line.
pub fn parse_table(text: &str, source: &str) -> Result<toml::Table, InputError> {
    text.parse().map_err(|e: toml::de::Error| InputError::Toml {
        path: source.to_string(),
        message: e.message().to_string(),
        line: e.span().map(|s| text[..s.start].lines().count().max(1)),
    })
}

/// Reads typed fields from a TOML table, naming `prefix.key` in every error.
pub struct TableReader<'a> {
    table: &'a toml::Table,
    prefix: String,
}

/// `value` as a TOML table, or an error naming `field`.
pub fn as_table<'a>(value: &'a toml::Value, field: &str) -> Result<&'a toml::Table, InputError> {
    value
        .as_table()
        .ok_or_else(|| InputError::field(field, "must be a table".into()))
}

impl<'a> TableReader<'a> {
    /// A reader of `value`, which must be a table (else an error naming `prefix`).
    pub fn of(value: &'a toml::Value, prefix: &str) -> Result<Self, InputError> {
        Ok(Self::new(as_table(value, prefix)?, prefix))
    }

    pub fn new(table: &'a toml::Table, prefix: &str) -> Self {
        Self {
            table,
            prefix: prefix.to_string(),
        }
    }

    pub fn name(&self, key: &str) -> String {
        if self.prefix.is_empty() {
            key.to_string()
        } else {
            format!("{}.{key}", self.prefix)
        }
    }

    pub fn missing(&self, key: &str) -> InputError {
        InputError::field(&self.name(key), "missing (required)".to_string())
    }

    pub fn invalid(&self, key: &str, message: String) -> InputError {
        InputError::field(&self.name(key), message)
    }

    /// Fails on keys other than `allowed` (most often a typo).
    pub fn only(&self, allowed: &[&str]) -> Result<(), InputError> {
        match self.table.keys().find(|k| !allowed.contains(&k.as_str())) {
            Some(k) => Err(self.invalid(
                k,
                format!("unknown key; expected one of: {}", allowed.join(", ")),
            )),
            None => Ok(()),
        }
    }

    /// The raw value of `key`, if present.
    pub fn value(&self, key: &str) -> Option<&'a Value> {
        self.table.get(key)
    }

    pub fn string(&self, key: &str) -> Result<Option<String>, InputError> {
        match self.table.get(key) {
            None => Ok(None),
            Some(Value::String(s)) => Ok(Some(s.clone())),
            Some(other) => {
                Err(self.invalid(key, format!("must be a string, found {}", other.type_str())))
            }
        }
    }

    pub fn integer(&self, key: &str) -> Result<Option<i64>, InputError> {
        match self.table.get(key) {
            None => Ok(None),
            Some(Value::Integer(i)) => Ok(Some(*i)),
            // Whole floats within i64's exact range (2^53); larger ones are not counts.
            Some(Value::Float(f)) if f.fract() == 0.0 && f.abs() < 9.007_199_254_740_992e15 => {
                Ok(Some(*f as i64))
            }
            Some(other) => Err(self.invalid(
                key,
                format!("must be a whole number, found {}", describe(other)),
            )),
        }
    }

    pub fn number(&self, key: &str) -> Result<Option<f64>, InputError> {
        match self.table.get(key) {
            None => Ok(None),
            Some(v) => number_value(v).map(Some).ok_or_else(|| {
                self.invalid(key, format!("must be a number, found {}", describe(v)))
            }),
        }
    }

    /// A quantity written with its unit, as a string (`"110 in"`).
    pub fn quantity(&self, key: &str, kind: Kind) -> Result<Option<f64>, InputError> {
        match self.table.get(key) {
            None => Ok(None),
            Some(v) => quantity_value(&self.name(key), v, kind).map(Some),
        }
    }

    pub fn number_array(&self, key: &str) -> Result<Option<Vec<f64>>, InputError> {
        match self.table.get(key) {
            None => Ok(None),
            Some(Value::Array(items)) => items
                .iter()
                .enumerate()
                .map(|(i, v)| {
                    number_value(v).ok_or_else(|| {
                        InputError::field(
                            &format!("{}[{i}]", self.name(key)),
                            format!("must be a number, found {}", describe(v)),
                        )
                    })
                })
                .collect::<Result<Vec<_>, _>>()
                .map(Some),
            Some(v) => Err(self.invalid(
                key,
                format!("must be an array of numbers, found {}", describe(v)),
            )),
        }
    }

    /// A scalar or an array of `n` numbers, as `n` values.
    pub fn spread(&self, key: &str, n: usize) -> Result<Option<Vec<f64>>, InputError> {
        match self.table.get(key) {
            None => Ok(None),
            Some(Value::Array(_)) => {
                let v = self.number_array(key)?.unwrap_or_default();
                self.check_length(key, v.len(), n)?;
                Ok(Some(v))
            }
            Some(_) => Ok(self.number(key)?.map(|s| vec![s; n])),
        }
    }

    /// A scalar or an array of `n` quantities with units, as `n` SI values.
    pub fn spread_quantity(
        &self,
        key: &str,
        kind: Kind,
        n: usize,
    ) -> Result<Option<Vec<f64>>, InputError> {
        match self.table.get(key) {
            None => Ok(None),
            Some(Value::Array(items)) => {
                self.check_length(key, items.len(), n)?;
                items
                    .iter()
                    .enumerate()
                    .map(|(i, v)| quantity_value(&format!("{}[{i}]", self.name(key)), v, kind))
                    .collect::<Result<Vec<_>, _>>()
                    .map(Some)
            }
            Some(v) => Ok(Some(vec![quantity_value(&self.name(key), v, kind)?; n])),
        }
    }

    fn check_length(&self, key: &str, len: usize, n: usize) -> Result<(), InputError> {
        if len == n {
            Ok(())
        } else {
            Err(self.invalid(
                key,
                format!(
                    "has {len} values but x has {n}; give one value per station or a single scalar"
                ),
            ))
        }
    }
}

fn number_value(v: &Value) -> Option<f64> {
    match v {
        Value::Float(f) if f.is_finite() => Some(*f),
        Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

fn describe(v: &Value) -> String {
    match v {
        Value::String(s) => format!("the string \"{s}\""),
        other => format!("{} {other}", other.type_str()),
    }
}

pub(crate) fn quantity_value(field: &str, v: &Value, kind: Kind) -> Result<f64, InputError> {
    match v {
        Value::String(s) => Ok(units::parse(field, s, kind)?),
        Value::Integer(_) | Value::Float(_) => Err(InputError::field(
            field,
            format!(
                "the number {v} needs a unit: write it as a string with one, such as \"{v} {}\" ({} units: {})",
                default_unit(kind),
                kind,
                kind.accepted()
            ),
        )),
        other => Err(InputError::field(
            field,
            format!(
                "must be a quantity string with a unit, found {}",
                other.type_str()
            ),
        )),
    }
}

fn default_unit(kind: Kind) -> &'static str {
    match kind {
        Kind::Length => "m",
        Kind::Speed => "kt",
        Kind::Power => "hp",
        Kind::Force => "N",
        Kind::Weight => "lb",
        Kind::Area => "m2",
        Kind::Angle => "deg",
        Kind::Duration => "h",
        Kind::FuelConsumption => "lb/hp/h",
    }
}
