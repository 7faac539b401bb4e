//! Where an input comes from: a file, or a table given in memory (the Python package's
//! dictionaries) with the folder that its relative paths (polar files, the mission's
//! propeller file) are taken from.

use crate::input::InputError;
use crate::mission::{Mission, file};
use crate::propeller::Propeller;
use std::path::{Path, PathBuf};

/// An input file, or its contents.
#[derive(Debug, Clone)]
pub enum Source {
    /// A TOML file.
    File(PathBuf),
    /// The file's table, with the folder its relative paths start from and the name that
    /// stands for the file's stem.
    Table {
        table: toml::Table,
        base: PathBuf,
        name: String,
    },
}

impl Source {
    /// A table from its JSON text (the same fields as the file; quantities as unit
    /// strings or SI numbers). JSON's `null` has no TOML counterpart and is refused.
    pub fn from_json(json: &str, base: &Path, name: &str) -> Result<Self, InputError> {
        let value: serde_json::Value = serde_json::from_str(json)
            .map_err(|e| InputError::field("input", format!("not a table: {e}")))?;
        let table = toml::Table::try_from(&value).map_err(|e| {
            InputError::field(
                "input",
                format!("{e} (give every field a value: a table has no null)"),
            )
        })?;
        Ok(Source::Table {
            table,
            base: base.to_path_buf(),
            name: name.to_string(),
        })
    }

    /// A table from a file's text (TOML).
    pub fn from_toml_text(text: &str, base: &Path, name: &str) -> Result<Self, InputError> {
        let table = crate::input::parse_table(text, name)?;
        Ok(Source::Table {
            table,
            base: base.to_path_buf(),
            name: name.to_string(),
        })
    }

    /// The propeller: a propeller file, or its `[propeller]` table (given alone or as
    /// the file's one table `{propeller = {...}}`).
    pub fn propeller(&self) -> Result<Propeller, InputError> {
        match self {
            Source::File(path) => Propeller::load(path),
            Source::Table { table, base, name } => {
                let inner = match (table.len(), table.get("propeller")) {
                    (1, Some(toml::Value::Table(t))) => t.clone(),
                    _ => table.clone(),
                };
                Propeller::from_toml_in(&toml::Value::Table(inner), "propeller", name, base)
            }
        }
    }

    /// The mission: a mission file, or its table.
    pub fn mission(&self) -> Result<Mission, InputError> {
        match self {
            Source::File(path) => file::load(path),
            Source::Table { table, base, name } => file::from_table(table, base, name),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PROPELLER: &str = r#"{"propeller": {"name": "P", "blades": 3, "diameter": "2 m",
        "hub_ratio": 0.2, "lift_slope": 6.3, "zero_lift_angle": "0 deg", "cl_at_min_drag": 0.0,
        "korn_factor": 0.87, "span": {"x": [0.2, 1.0], "chord_over_radius": 0.1,
        "thickness_ratio": [0.12, 0.06], "cd_min": [0.01, 0.007],
        "beta": ["40 deg", "15 deg"]}}}"#;

    #[test]
    fn a_table_is_the_file() {
        let from_json = Source::from_json(PROPELLER, Path::new("."), "given")
            .unwrap()
            .propeller()
            .unwrap();
        let value: serde_json::Value = serde_json::from_str(PROPELLER).unwrap();
        let text = toml::to_string(&value).unwrap();
        let from_text = Source::from_toml_text(&text, Path::new("."), "given")
            .unwrap()
            .propeller()
            .unwrap();
        assert_eq!(from_json.to_toml(), from_text.to_toml());
        assert_eq!(from_json.diameter, 2.0);
        // The [propeller] table alone is the same propeller.
        let inner = serde_json::to_string(&value["propeller"]).unwrap();
        let alone = Source::from_json(&inner, Path::new("."), "given")
            .unwrap()
            .propeller()
            .unwrap();
        assert_eq!(alone.to_toml(), from_json.to_toml());
    }

    #[test]
    fn nulls_and_bad_fields_are_refused_by_name() {
        let null = Source::from_json(r#"{"blades": null}"#, Path::new("."), "p").unwrap_err();
        assert!(null.to_string().contains("no null"), "{null}");
        let bad = PROPELLER.replace("0.2,", "1.2,");
        let e = Source::from_json(&bad, Path::new("."), "p")
            .unwrap()
            .propeller()
            .unwrap_err();
        assert!(e.to_string().starts_with("propeller.hub_ratio"), "{e}");
    }
}
