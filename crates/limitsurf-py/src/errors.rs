//! The library's errors as Python exceptions.

use pyo3::create_exception;
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::PyErr;

create_exception!(
    limitsurf,
    LimitsurfError,
    PyValueError,
    "Bad input to limitsurf: a malformed or unsupported mesh, a parameter out of range. \
     The message is the one the command line prints."
);

/// The Python exception for a library error: `OSError` for files, `RuntimeError` for an
/// internal error (a bug to report), `LimitsurfError` for everything the caller can fix.
pub fn to_py(e: limitsurf::Error) -> PyErr {
    match e {
        limitsurf::Error::Io { .. } => PyOSError::new_err(e.to_string()),
        limitsurf::Error::Internal(_) => {
            PyRuntimeError::new_err(format!("internal error (please report): {e}"))
        }
        _ => LimitsurfError::new_err(e.to_string()),
    }
}

/// A `LimitsurfError` naming the argument that is wrong.
pub fn argument(name: &str, why: impl std::fmt::Display) -> PyErr {
    LimitsurfError::new_err(format!("{name}: {why}"))
}
