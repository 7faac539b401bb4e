//! Errors and typed outcomes of the mission layer.

use crate::aero::strip::StripError;
use crate::atmosphere::AltitudeError;
use crate::input::InputError;
use crate::optimize::OptimizeError;
use thiserror::Error;

/// Why a mission study cannot be run.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MissionError {
    #[error(transparent)]
    Input(#[from] InputError),
    #[error(transparent)]
    Altitude(#[from] AltitudeError),
    #[error(transparent)]
    Strip(#[from] StripError),
    #[error(transparent)]
    Optimize(#[from] OptimizeError),
    #[error(
        "segment[{segment}]: the dash thrust is less than the induced drag alone (CD0 = {cd0:.5}); raise the dash power or lower the speed"
    )]
    NonPositiveCd0 { segment: String, cd0: f64 },
    #[error("segment[{segment}]: {source}")]
    Segment {
        segment: String,
        source: Box<MissionError>,
    },
}

impl MissionError {
    /// This error, said of segment `segment`.
    pub fn in_segment(self, segment: &str) -> Self {
        MissionError::Segment {
            segment: segment.to_string(),
            source: Box::new(self),
        }
    }
}

/// Why a blade cannot fly a segment (a cell of the cross-evaluation).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CrossFailure {
    /// No collective pitch meets the segment's constraint.
    #[error(transparent)]
    NoPitch(#[from] StripError),
    /// The aircraft would fly the segment above its maximum lift coefficient.
    #[error(
        "the aircraft flies at CL = {cl:.3} there, above its cl_max = {cl_max:.3} (below the stall speed)"
    )]
    AboveClMax { cl: f64, cl_max: f64 },
    /// The blade needs more shaft power there than the engine gives.
    #[error("needs {needed_hp:.1} hp, more than the {available_hp:.1} hp the engine gives there")]
    EnginePower { needed_hp: f64, available_hp: f64 },
    /// The segment cannot be flown at the weight the aircraft has there (fuel burned).
    #[error("at the weight the aircraft has there: {message}")]
    AtWeight { message: String },
    /// The blade could not fly an earlier segment, so it never gets here.
    #[error("not flown: the blade cannot fly the earlier segment {segment}")]
    NotReached { segment: String },
}

/// Why a study has no verdict (fixed against variable twist).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum NoVerdict {
    #[error("the {segment} blade cannot fly its own segment: {reason}")]
    OwnBladeCannotFly { segment: String, reason: String },
    #[error(
        "no single-segment blade can fly every segment, so there is no feasible start for the best fixed blade (for one: the {blade} blade at {segment}: {reason})"
    )]
    NoFeasibleStart {
        blade: String,
        segment: String,
        reason: String,
    },
}
