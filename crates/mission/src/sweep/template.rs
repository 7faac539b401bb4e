//! The swept mission, read once.

use super::{SweepError, Vary};
use crate::input::InputError;
use crate::mission::{Mission, fields, file};
use std::path::Path;

/// A mission, read and validated once, ready to be varied.
#[derive(Debug, Clone)]
pub struct Template {
    mission: Mission,
}

impl Template {
    /// A checksum of the parsed mission (propeller, aircraft, segments, model options):
    /// the parts of a sharded sweep merge only when it is the same.
    pub fn checksum(&self) -> String {
        use sha2::{Digest, Sha256};
        let digest = Sha256::digest(format!("{:?}", self.mission).as_bytes());
        digest.iter().map(|b| format!("{b:02x}")).collect()
    }

    /// Reads and validates a mission file (and its propeller file).
    pub fn load(path: &Path) -> Result<Self, SweepError> {
        Ok(Self::new(file::load(path)?))
    }

    /// A mission already read.
    pub fn new(mission: Mission) -> Self {
        Self { mission }
    }

    /// The mission as read.
    pub fn base(&self) -> &Mission {
        &self.mission
    }

    /// The mission's [model] options, to override (command-line flags).
    pub fn options_mut(&mut self) -> &mut crate::aero::strip::ModelOptions {
        &mut self.mission.options
    }

    /// Names of the mission's mechanisms.
    pub fn mechanism_names(&self) -> Vec<String> {
        self.mission
            .mechanisms
            .iter()
            .map(|m| m.name.clone())
            .collect()
    }

    /// Names of the mission's segments.
    pub fn segment_names(&self) -> Vec<String> {
        self.mission
            .segments
            .iter()
            .map(|s| s.name.clone())
            .collect()
    }

    /// The mission with the varied fields set to grid values `values` (one per vary, in
    /// SI), each checked as the mission reader checks it. Only the mechanisms that a vary
    /// names are kept (the sweep table has columns for those alone; the others would cost
    /// their design at every point for nothing).
    pub fn mission(&self, varies: &[Vary], values: &[f64]) -> Result<Mission, InputError> {
        let mut m = self.mission.clone();
        m.mechanisms
            .retain(|spec| varies.iter().any(|v| v.mechanism && v.table == spec.name));
        for (v, &x) in varies.iter().zip(values) {
            let error =
                |message: String| InputError::field(&format!("--vary {}", v.label), message);
            let set = fields::set(&mut m, &v.table, &v.field, x);
            set.map_err(error)?;
        }
        Ok(m)
    }
}
