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
    /// The take-off segment's own blade cannot take the aircraft off.
    #[error("its own blade cannot take the aircraft off: {0}")]
    Takeoff(CrossFailure),
    #[error("segment[{segment}]: {source}")]
    Segment {
        segment: String,
        source: Box<MissionError>,
    },
}

impl MissionError {
    /// What the error means (the kind of its source; a dash thrust below the induced
    /// drag is infeasible).
    pub fn kind(&self) -> crate::error_kind::ErrorKind {
        use crate::error_kind::ErrorKind;
        match self {
            Self::Input(_) | Self::Altitude(_) => ErrorKind::BadInput,
            Self::Strip(e) => e.kind(),
            Self::Optimize(e) => e.kind(),
            Self::NonPositiveCd0 { .. } | Self::Takeoff(_) => ErrorKind::Infeasible,
            Self::Segment { source, .. } => source.kind(),
        }
    }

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
    #[error("{}", engine_power_message(*needed_hp, *available_hp))]
    EnginePower { needed_hp: f64, available_hp: f64 },
    /// One step of a flight in fuel failed: which, at what mass, and why.
    #[error("step {step} of {steps}{}: {source}", mass_kg.map_or(String::new(), |m| format!(" (mass {m:.1} kg, {:.1} lb)", m / crate::units::POUND)))]
    AtStep {
        step: usize,
        steps: usize,
        mass_kg: Option<f64>,
        source: Box<CrossFailure>,
    },
    /// The segment cannot be flown at the weight the aircraft has there (fuel burned).
    #[error("at the weight the aircraft has there: {message}")]
    AtWeight { message: String },
    /// The blade cannot take the aircraft off (or not to the screen height).
    #[error(transparent)]
    Takeoff(#[from] super::takeoff::TakeoffFailure),
    /// The blade could not fly an earlier segment, so it never gets here.
    #[error("not flown: the blade cannot fly the earlier segment {segment}")]
    NotReached { segment: String },
}

/// "needs X hp (Y kW), more than the Z hp (W kW) the engine gives there", with as many
/// decimals as it takes for the two powers to read differently (1 to 4).
fn engine_power_message(needed_hp: f64, available_hp: f64) -> String {
    let kw = |hp: f64| hp * crate::units::HORSEPOWER / 1000.0;
    let d = (1..=4)
        .find(|&d| {
            format!("{needed_hp:.d$}") != format!("{available_hp:.d$}")
                && format!("{:.d$}", kw(needed_hp)) != format!("{:.d$}", kw(available_hp))
        })
        .unwrap_or(4);
    format!(
        "needs {needed_hp:.d$} hp ({:.d$} kW), more than the {available_hp:.d$} hp ({:.d$} kW) the engine gives there",
        kw(needed_hp),
        kw(available_hp)
    )
}

impl CrossFailure {
    /// How far past the engine's power a blade is (`needed / available - 1`), when that is
    /// why it fails.
    pub fn engine_excess(&self) -> Option<f64> {
        match self {
            CrossFailure::EnginePower {
                needed_hp,
                available_hp,
            } => Some(needed_hp / available_hp - 1.0),
            CrossFailure::AtStep { source, .. } => source.engine_excess(),
            _ => None,
        }
    }

    /// The aircraft's mass [kg] at the step of a flight that failed, when it is known.
    pub fn failed_at_mass(&self) -> Option<f64> {
        match self {
            CrossFailure::AtStep { mass_kg, .. } => *mass_kg,
            _ => None,
        }
    }

    /// Whether the blade needs more power than the engine gives (at a step or not).
    pub fn is_engine_limit(&self) -> bool {
        match self {
            CrossFailure::EnginePower { .. } => true,
            CrossFailure::AtStep { source, .. } => source.is_engine_limit(),
            _ => false,
        }
    }

    /// Whether the failure is at an earlier segment (this one is never reached).
    pub fn is_not_reached(&self) -> bool {
        matches!(self, CrossFailure::NotReached { .. })
    }
}

/// Why a study has no verdict (fixed against variable twist).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum NoVerdict {
    /// Variable twist flies every segment, and no fixed blade that proptrade finds does:
    /// that is the answer.
    #[error(
        "only variable twist flies this mission: no fixed blade that proptrade finds flies every segment (the nearest, the {blade} blade, fails at {segment}: {reason})"
    )]
    OnlyVariableTwistFlies {
        blade: String,
        segment: String,
        reason: String,
    },
    #[error("the {segment} blade cannot fly its own segment: {reason}")]
    OwnBladeCannotFly { segment: String, reason: String },
}
