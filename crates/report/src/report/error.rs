//! Errors of the report layer.

use crate::input::InputError;
use thiserror::Error;

/// Why results could not be written.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ReportError {
    /// An I/O or formatting fault while writing results.
    #[error("{context}: {message}")]
    Output { context: String, message: String },
    /// The user's request cannot be honoured (for example `--out` names a folder that
    /// proptrade did not write).
    #[error(transparent)]
    Refused(#[from] InputError),
}

impl ReportError {
    /// An output fault: `context` says what was being written.
    pub fn output(context: impl Into<String>, message: impl ToString) -> Self {
        ReportError::Output {
            context: context.into(),
            message: message.to_string(),
        }
    }

    /// Whether this is a fault of the machine (I/O), not of the user's request.
    pub fn is_io_fault(&self) -> bool {
        matches!(self, ReportError::Output { .. })
    }
}

/// The report layer's result type.
pub type ReportResult<T> = Result<T, ReportError>;
