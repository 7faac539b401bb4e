//! What every request shares: quantities given as unit strings or SI numbers, and the
//! refusal of fields that a command does not take.

use crate::input::InputError;
use crate::units::{self, Kind};
use serde::Deserialize;
use serde::de::DeserializeOwned;
use std::collections::BTreeMap;

/// A quantity as the user wrote it: a number with its unit (`"300 kt"`, as in the input
/// files and on the command line) or a plain number in SI units (m, m/s, W, N, rad).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum Quantity {
    Si(f64),
    Text(String),
}

impl From<&str> for Quantity {
    fn from(text: &str) -> Self {
        Quantity::Text(text.to_string())
    }
}

impl From<String> for Quantity {
    fn from(text: String) -> Self {
        Quantity::Text(text)
    }
}

/// A quantity from the command line is its text (parsed with its unit by [`Quantity::value`]).
impl std::str::FromStr for Quantity {
    type Err = std::convert::Infallible;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        Ok(Quantity::Text(text.to_string()))
    }
}

/// A clap parser for a library option written as a word: the valid names (listed by
/// `--help`) come from the option's own table of names.
#[cfg(feature = "cli")]
pub fn named<T: crate::names::Named + Clone + Send + Sync + 'static>()
-> impl clap::builder::TypedValueParser<Value = T> {
    use clap::builder::TypedValueParser;
    clap::builder::PossibleValuesParser::new(T::names())
        .map(|s| T::from_name(&s).expect("clap accepted one of the names"))
}

impl Quantity {
    /// The value in SI units; `field` names the flag in an error.
    pub fn value(&self, field: &str, kind: Kind) -> Result<f64, InputError> {
        match self {
            Quantity::Text(text) => Ok(units::parse(field, text, kind)?),
            Quantity::Si(v) if v.is_finite() => Ok(*v),
            Quantity::Si(v) => Err(InputError::field(
                field,
                format!("{v} is not a finite number"),
            )),
        }
    }

    /// As written, for messages.
    pub fn text(&self) -> String {
        match self {
            Quantity::Text(text) => text.clone(),
            Quantity::Si(v) => v.to_string(),
        }
    }
}

/// The fields of a request that no part of it took (collected by `#[serde(flatten)]`).
pub(super) type Unknown = BTreeMap<String, serde_json::Value>;

/// A request of `command` from its JSON object (the Python package's keyword arguments):
/// a malformed field names itself, and a field that `command` does not take is refused.
pub fn from_json<T: DeserializeOwned + HasUnknown>(
    command: &str,
    json: &str,
) -> Result<T, InputError> {
    let request: T = serde_json::from_str(json).map_err(|e| malformed::<T>(command, json, &e))?;
    if let Some(name) = request.unknown().keys().next() {
        return Err(InputError::field(
            name,
            format!("is not an option of {command}"),
        ));
    }
    Ok(request)
}

/// The error of a request that does not deserialize, naming the field at fault: the one
/// whose removal lets the rest deserialize (the fields are optional, so a request without
/// the bad one is a valid one), else `command`. The message is serde's without its JSON
/// position (a Python caller wrote no JSON).
fn malformed<T: DeserializeOwned>(command: &str, json: &str, e: &serde_json::Error) -> InputError {
    let text = e.to_string();
    let message = match text.rfind(" at line ") {
        Some(at) => text[..at].to_string(),
        None => text,
    };
    let object: Option<serde_json::Map<String, serde_json::Value>> =
        serde_json::from_str(json).ok();
    let culprit = object.and_then(|object| {
        object.keys().find_map(|key| {
            let mut without = object.clone();
            without.remove(key);
            serde_json::from_value::<T>(serde_json::Value::Object(without))
                .is_ok()
                .then(|| key.clone())
        })
    });
    match culprit {
        Some(key) => InputError::field(&format!("--{}", key.replace('_', "-")), message),
        None => InputError::field(command, message),
    }
}

/// A request with a catch-all for the fields it does not take.
pub trait HasUnknown {
    fn unknown(&self) -> &BTreeMap<String, serde_json::Value>;
}

/// At most one of a group of fields that exclude each other (the command line's groups).
pub(super) fn at_most_one(given: &[(&str, bool)]) -> Result<(), InputError> {
    let set: Vec<&str> = given.iter().filter(|(_, g)| *g).map(|(n, _)| *n).collect();
    if set.len() > 1 {
        return Err(InputError::field(
            set[1],
            format!("cannot be given with {}: choose one", set[0]),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::api::{AnalyzeRequest, OptimizeRequest};

    #[test]
    fn requests_read_their_fields_and_refuse_others_by_name() {
        let r: AnalyzeRequest = from_json(
            "analyze",
            r#"{"advance_ratio": 1.2, "rpm": 2000, "speed": null, "altitude": "5000 ft",
                "thrust": 3000, "wake": "light", "stations": 24}"#,
        )
        .unwrap();
        assert_eq!(r.condition.advance_ratio, Some(1.2));
        assert_eq!(r.condition.rpm, Some(2000.0));
        assert_eq!(r.condition.speed, None);
        assert_eq!(r.pitch.thrust, Some(Quantity::Si(3000.0)));
        assert_eq!(r.model.wake, Some(crate::aero::strip::Wake::Light));
        assert_eq!(r.model.stations, Some(24));
        let unknown = from_json::<AnalyzeRequest>("analyze", r#"{"rpm": 2000, "thrust_n": 3}"#)
            .unwrap_err()
            .to_string();
        assert_eq!(unknown, "thrust_n: is not an option of analyze");
        // A field of another command is unknown here too.
        let other = from_json::<AnalyzeRequest>("analyze", r#"{"multiplier": 0.9}"#).unwrap_err();
        assert!(other.to_string().starts_with("multiplier:"), "{other}");
        assert!(from_json::<OptimizeRequest>("optimize", r#"{"multiplier": 0.9}"#).is_ok());
        let bad_word =
            from_json::<AnalyzeRequest>("analyze", r#"{"tip_loss": "betz"}"#).unwrap_err();
        assert!(
            bad_word
                .to_string()
                .contains("'betz' is not one of goldstein"),
            "{bad_word}"
        );
    }

    #[test]
    fn quantities_are_unit_strings_or_si_numbers() {
        let text = Quantity::from("300 kt")
            .value("--speed", Kind::Speed)
            .unwrap();
        assert!((text - 300.0 * 1852.0 / 3600.0).abs() < 1e-12);
        assert_eq!(Quantity::Si(154.3).value("--speed", Kind::Speed), Ok(154.3));
        assert!(
            Quantity::Si(f64::INFINITY)
                .value("--speed", Kind::Speed)
                .is_err()
        );
        let wrong = Quantity::from("300 km")
            .value("--speed", Kind::Speed)
            .unwrap_err();
        assert!(wrong.to_string().starts_with("--speed:"), "{wrong}");
    }

    #[test]
    fn groups_take_one_member() {
        assert!(at_most_one(&[("--a", true), ("--b", false)]).is_ok());
        let e = at_most_one(&[("--a", true), ("--b", true)]).unwrap_err();
        assert_eq!(e.to_string(), "--b: cannot be given with --a: choose one");
    }
}
