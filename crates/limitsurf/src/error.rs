//! Errors, split by who must act (DESIGN.md §2).
//!
//! * [`Error::InvalidInput`] — the caller's data is wrong: the message names the line,
//!   face, edge or vertex at fault. The CLI exits with code 2.
//! * [`Error::Unsupported`] — the data is well formed but asks for something limitsurf
//!   does not do (yet); the message says what is supported. Exit code 2.
//! * [`Error::Io`] — the operating system refused a read or write. Exit code 2.
//! * [`Error::Internal`] — an invariant of limitsurf itself broke: a bug, please report it.
//!   Exit code 1.

use std::fmt;

/// The library's error type.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The input is malformed or violates a documented precondition.
    #[error("{0}")]
    InvalidInput(InvalidInput),
    /// The input is valid but uses a configuration limitsurf does not support.
    #[error("unsupported: {0}")]
    Unsupported(String),
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file concerned.
        path: String,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// A broken internal invariant: a bug in limitsurf.
    #[error("internal error (please report): {0}")]
    Internal(String),
}

/// What is wrong with the input, and where.
#[derive(Debug, Clone, PartialEq)]
pub struct InvalidInput {
    /// Where the problem is, e.g. `"cube.obj:12"` or `"face 7"`; may be empty.
    pub location: String,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for InvalidInput {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.location.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "{}: {}", self.location, self.message)
        }
    }
}

impl Error {
    /// An invalid-input error with a location (`"line 3"`, `"face 7"`, ...).
    pub fn invalid(location: impl Into<String>, message: impl Into<String>) -> Self {
        Error::InvalidInput(InvalidInput {
            location: location.into(),
            message: message.into(),
        })
    }

    /// True for errors caused by the caller's input or configuration (CLI exit code 2).
    pub fn is_user_error(&self) -> bool {
        !matches!(self, Error::Internal(_))
    }

    /// Prefix the location of an invalid-input error, e.g. with a file name.
    pub fn in_file(self, file: &str) -> Self {
        match self {
            Error::InvalidInput(mut e) => {
                e.location = if e.location.is_empty() {
                    file.to_string()
                } else {
                    format!("{file}:{}", e.location)
                };
                Error::InvalidInput(e)
            }
            other => other,
        }
    }
}

/// Shorthand for `Result<T, limitsurf::Error>`.
pub type Result<T> = std::result::Result<T, Error>;
