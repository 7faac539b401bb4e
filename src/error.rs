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

impl Error {
    /// The process exit code: 1 for an I/O fault while writing results, 2 for anything
    /// that the user's input or the physics of the case causes.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Report(e) if e.is_io_fault() => 1,
            _ => 2,
        }
    }
}

/// The crate-level result type (used by the command line).
pub type Result<T, E = Error> = std::result::Result<T, E>;
