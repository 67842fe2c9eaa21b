//! The one place where core errors become Python exceptions.
//!
//! Bad input — a malformed array, a NaN, an out-of-range setting, a condition that cannot be
//! trimmed — is `ValueError` with the core's own message; a failure to write a recording is
//! `OSError`. Every binding returns `Result<_, Error>` (or `PyResult`) and converts here.

use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::PyErr;

/// An error on its way to Python.
#[derive(Debug)]
pub enum Error {
    /// Bad input: `ValueError`.
    Value(String),
    /// A file could not be written: `OSError`.
    Io(String),
}

macro_rules! value_errors {
    ($($t:ty),* $(,)?) => {
        $(impl From<$t> for Error {
            fn from(e: $t) -> Error {
                Error::Value(e.to_string())
            }
        })*
    };
}

value_errors!(
    acsim::ModelError,
    acsim::SimError,
    acsim::TrimError,
    acsim::DataError,
    acsim::linearize::UnknownVariable,
    crate::config::TaskError,
    acsim::control::ControlError,
    numpy::AsSliceError,
    numpy::BorrowError,
);

#[cfg(feature = "rerun")]
impl From<acsim::recording::RecordingError> for Error {
    fn from(e: acsim::recording::RecordingError) -> Error {
        Error::Io(e.to_string())
    }
}

impl From<Error> for PyErr {
    fn from(e: Error) -> PyErr {
        match e {
            Error::Value(m) => PyValueError::new_err(m),
            Error::Io(m) => PyOSError::new_err(m),
        }
    }
}

/// A `ValueError` with `message`.
pub fn value(message: impl Into<String>) -> Error {
    Error::Value(message.into())
}

/// Shorthand for binding results.
pub type Result<T> = core::result::Result<T, Error>;
