//! The commands as library calls, for the command line and the Python package alike.
//!
//! Each command takes a request: its flags as fields (snake_case, `advance_ratio` for
//! `--advance-ratio`), quantities as unit strings (`"300 kt"`) or SI numbers, options as
//! their words (`"prandtl"`), and what a field left out defaults to on the command line.
//! It reads its inputs, runs the engine and returns the result that `--format json`
//! prints, with its tables, so that the command line and Python give one answer from one
//! piece of code. Requests deserialize from JSON (the Python package's keyword arguments);
//! a field that the command does not take is refused by name.

mod design;
mod files;
mod map;
mod paper;
mod point;
mod request;
mod sections;
mod source;
mod study;

pub use design::{BladeDesign, DesignLift, DesignRequest, design};
pub use files::{check_new_file, write_new_file};
pub use map::{MapRequest, MapRun, map, map_with_progress};
pub use paper::{PAPER_OUT, PaperRequest, PaperRun, merge, paper};
pub use point::{
    Analysis, AnalyzeRequest, ConditionRequest, ModelRequest, ObjectiveRequest, OptimizeRequest,
    Optimum, PitchRequest, analyze, optimize,
};
#[cfg(feature = "cli")]
pub use request::named;
pub use request::{HasUnknown, Quantity, from_json};
pub use sections::{GoldsteinRequest, GoldsteinTable, PolarRequest, PolarRun, goldstein, polar};
pub use source::Source;
pub use study::{
    MissionRequest, MissionRun, SweepRequest, SweepRun, mission, mission_with_progress,
    progress_bar, sweep, threads, working,
};
