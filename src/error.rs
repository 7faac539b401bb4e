//! Errors of the input layer, and the crate-wide [`Error`] that the CLI maps to exit codes.

use thiserror::Error;

/// A problem with an input file or a command-line value; always names the field.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum InputError {
    #[error("{path}: cannot read the file: {message}")]
    Io { path: String, message: String },
    #[error("{path}{}: malformed TOML: {message}", line.map(|l| format!(", line {l}")).unwrap_or_default())]
    Toml {
        path: String,
        message: String,
        line: Option<usize>,
    },
    #[error("{field}: {message}")]
    Field { field: String, message: String },
    #[error(transparent)]
    Unit(#[from] crate::units::UnitError),
}

impl InputError {
    /// A field-level error: `field` is the dotted path (`propeller.span.x`).
    pub fn field(field: &str, message: String) -> Self {
        InputError::Field {
            field: field.to_string(),
            message,
        }
    }
}

/// Every error the library returns.
#[derive(Debug, Error)]
pub enum Error {
    #[error(transparent)]
    Input(#[from] InputError),
    #[error(transparent)]
    Altitude(#[from] crate::atmosphere::AltitudeError),
    #[error(transparent)]
    Goldstein(#[from] crate::aero::goldstein::GoldsteinError),
    #[error(transparent)]
    Strip(#[from] crate::aero::strip::StripError),
    #[error(transparent)]
    Optimize(#[from] crate::optimize::OptimizeError),
    #[error("{context}: {message}")]
    Output { context: String, message: String },
    #[error("segment[{segment}]: {source}")]
    Segment { segment: String, source: Box<Error> },
}

impl Error {
    /// 2 for anything the user can fix in the input (every variant but output failures),
    /// 1 for failures writing results.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Output { .. } => 1,
            Error::Segment { source, .. } => source.exit_code(),
            _ => 2,
        }
    }

    /// This error, said of segment `segment`.
    pub fn in_segment(self, segment: &str) -> Self {
        Error::Segment {
            segment: segment.to_string(),
            source: Box::new(self),
        }
    }

    /// An output failure (writing a file or directory).
    pub fn output(context: impl Into<String>, message: impl ToString) -> Self {
        Error::Output {
            context: context.into(),
            message: message.to_string(),
        }
    }
}

/// The crate's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;
