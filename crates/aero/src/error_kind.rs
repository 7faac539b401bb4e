//! The kinds of error, below every layer that raises one (`error::Error::kind`).

/// What an error means, whichever layer raised it: each front end takes its exit code and
/// its exception class from it (issue 38, item 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// A missing, malformed or out-of-range field or value.
    BadInput,
    /// A well-formed case the model or the aircraft cannot fly (a supersonic section, an
    /// unreachable target, more power than the engine gives).
    Infeasible,
    /// An iteration that did not settle (a displaced wake), refused rather than reported.
    NotConverged,
    /// Writing the results failed.
    Io,
    /// A fault of the program itself.
    Internal,
}

impl ErrorKind {
    /// The process exit code: 2 for bad input and infeasible cases (and an iteration that
    /// did not settle: the case's own), 1 for I/O and internal faults.
    pub fn exit_code(self) -> i32 {
        match self {
            ErrorKind::BadInput | ErrorKind::Infeasible | ErrorKind::NotConverged => 2,
            ErrorKind::Io | ErrorKind::Internal => 1,
        }
    }
}
