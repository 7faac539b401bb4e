//! `paper` (the paper's Table 2 conditions and Table 3 optima reproduced) and `merge` (the
//! parts of a sharded sweep joined), for every front end.

use super::ModelRequest;
use super::request::{HasUnknown, Unknown};
use crate::Result;
use crate::aero::strip::{ModelOptions, Wake};
use crate::input::InputError;
use crate::paper::DataSource;
use crate::propeller::Propeller;
use crate::report;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// `paper`: the folder of the paper's tables (default: the copies compiled into
/// proptrade), the report's folder (default `out/paper`) and the model options (the
/// paper's light wake only).
#[derive(Debug, Clone, Default, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
#[serde(default)]
pub struct PaperRequest {
    /// Folder with the paper's tables (table1/2/3 CSV files, as in the repository's
    /// data/paper/); default: the copies compiled into proptrade.
    #[cfg_attr(feature = "cli", arg(long))]
    pub data: Option<PathBuf>,
    /// Output folder for the report (replaced atomically; default out/paper).
    #[cfg_attr(feature = "cli", arg(long))]
    pub out: Option<PathBuf>,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", command(flatten))]
    pub model: ModelRequest,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", arg(skip))]
    pub unknown: Unknown,
}

impl HasUnknown for PaperRequest {
    fn unknown(&self) -> &Unknown {
        &self.unknown
    }
}

/// The report `paper` wrote: its summary (the text the command prints before the path)
/// and the path of its `paper.md`.
#[derive(Debug, Clone)]
pub struct PaperRun {
    pub summary: String,
    pub report: PathBuf,
}

/// The report folder `paper` writes by default.
pub const PAPER_OUT: &str = "out/paper";

/// `paper`: `propeller` at the paper's conditions, its optima against the paper's, written
/// as a report (atomically; a folder proptrade did not write is refused before any work).
pub fn paper(propeller: &Propeller, request: &PaperRequest) -> Result<PaperRun> {
    let out = request
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(PAPER_OUT));
    report::output::check(&out)?;
    if request.model.wake.is_some_and(|w| w != Wake::Light) {
        return Err(InputError::field(
            "--wake",
            "the paper's cases are light-loading ones (its Eqs. 3-8): paper takes --wake light only".to_string(),
        )
        .into());
    }
    let source = match &request.data {
        Some(dir) => DataSource::Folder(dir),
        None => DataSource::Bundled,
    };
    let conditions = crate::paper::read_conditions(source)?;
    let reference = crate::paper::read_reference(source)?;
    let options = ModelOptions {
        wake: Wake::Light,
        ..request.model.options()?
    };
    let results = crate::paper::reproduce(propeller, &conditions, &options)?;
    let dir = report::paper::write(propeller, &results, &reference, &out)?;
    Ok(PaperRun {
        summary: report::paper::summary(&results, &reference)?,
        report: dir.join("paper.md"),
    })
}

/// `merge`: the parts of a sharded sweep (each folder a `sweep --shard I/N --out` wrote)
/// joined into `out`; returns the path of the merged `sweep.csv`.
pub fn merge(parts: &[PathBuf], out: &Path) -> Result<PathBuf> {
    let dir = report::sweep_merge::merge(parts, out)?;
    Ok(dir.join("sweep.csv"))
}
