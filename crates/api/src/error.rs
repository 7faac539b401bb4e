//! The crate-level [`Error`]: one variant per layer, each wrapping that layer's own error
//! enum. Only the command line uses it (to print the error and choose the exit code); the
//! library's functions return their layer's error.

use thiserror::Error;

/// Any error of the library, as the command line reports it.
#[derive(Debug, Error)]
pub enum Error {
    #[error(transparent)]
    Input(#[from] crate::input::InputError),
    #[error(transparent)]
    Altitude(#[from] crate::atmosphere::AltitudeError),
    #[error(transparent)]
    Goldstein(#[from] crate::aero::goldstein::GoldsteinError),
    #[error(transparent)]
    Strip(#[from] crate::aero::strip::StripError),
    #[error(transparent)]
    Optimize(#[from] crate::optimize::OptimizeError),
    #[error(transparent)]
    Mission(#[from] crate::mission::MissionError),
    #[error(transparent)]
    Sweep(#[from] crate::sweep::SweepError),
    #[error(transparent)]
    Paper(#[from] crate::paper::PaperError),
    #[error(transparent)]
    Map(#[from] crate::map::MapError),
    #[error(transparent)]
    Report(#[from] crate::report::ReportError),
}

pub use crate::error_kind::ErrorKind;

impl Error {
    /// What the error means ([`ErrorKind`]).
    pub fn kind(&self) -> ErrorKind {
        match self {
            Error::Input(_) | Error::Altitude(_) => ErrorKind::BadInput,
            Error::Goldstein(e) => crate::aero::goldstein::kind(e),
            Error::Strip(e) => e.kind(),
            Error::Optimize(e) => e.kind(),
            Error::Mission(e) => e.kind(),
            Error::Sweep(_) => ErrorKind::BadInput,
            Error::Paper(e) => match e {
                crate::paper::PaperError::Data(_) => ErrorKind::BadInput,
                crate::paper::PaperError::Strip { source, .. } => source.kind(),
                crate::paper::PaperError::Optimize { source, .. } => source.kind(),
            },
            Error::Map(e) => e.source.kind(),
            Error::Report(e) if e.is_io_fault() => ErrorKind::Io,
            // A request the report layer refuses (`--out` naming a folder proptrade did
            // not write).
            Error::Report(_) => ErrorKind::BadInput,
        }
    }

    /// The process exit code, from the error's kind ([`ErrorKind::exit_code`]).
    pub fn exit_code(&self) -> i32 {
        self.kind().exit_code()
    }
}

/// The crate-level result type (used by the command line).
pub type Result<T, E = Error> = std::result::Result<T, E>;
