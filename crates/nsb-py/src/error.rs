//! Every mapping from a Rust error to a Python exception lives here, so that
//! the module raises one consistent family: [`NsbError`] (a `ValueError`) for
//! wrong values, `TypeError` for wrong types, and never `PanicException`.

use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyTypeError, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    nsb,
    NsbError,
    PyValueError,
    "Raised when a value given to nsb is wrong: a parameter out of range, a position that is not finite, an array of the wrong shape or an unknown name. A subclass of ValueError."
);

pyo3::create_exception!(
    nsb,
    ScenarioError,
    NsbError,
    "Raised when a scenario file or string is invalid. The message names the source, the line and column when known, the field and the problem, as the `nsb` command line prints it."
);

/// A wrong value: `what` names the argument or parameter, `problem` says why.
pub fn invalid(what: &str, problem: impl std::fmt::Display) -> PyErr {
    NsbError::new_err(format!("{what}: {problem}"))
}

/// A wrong type: `what` names the argument, `expected` what it should be.
pub fn wrong_type(what: &str, expected: &str, got: &Bound<'_, PyAny>) -> PyErr {
    let got = got
        .get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".to_owned());
    PyTypeError::new_err(format!("{what}: expected {expected}, got {got}"))
}

/// A parameter the core refused; `context` is the Python constructor that got it.
pub fn core(context: &str, err: nsb_core::Error) -> PyErr {
    invalid(context, err)
}

/// An unknown scheme name.
pub fn unknown_scheme(name: &str) -> PyErr {
    invalid(
        "scheme",
        format!(
            "unknown scheme {name:?}: expected one of \"lcs\", \"msc\", \"nsb\", \"nsb-strict\""
        ),
    )
}

/// An invalid scenario: the message is the scenario library's, complete.
pub fn scenario(err: impl std::fmt::Display) -> PyErr {
    ScenarioError::new_err(err.to_string())
}

/// A scenario file that could not be read: `OSError` (`FileNotFoundError`
/// for a missing file) when the operating system refused it, else the
/// [`ScenarioError`] of an invalid scenario (too large, not UTF-8).
pub fn scenario_file(err: &nsb_scenario::ScenarioError) -> PyErr {
    let Some(kind) = err.io_error_kind() else {
        return scenario(err);
    };
    let args = (
        err.raw_os_error().unwrap_or(0),
        err.problem().to_owned(),
        err.origin().to_owned(),
    );
    match kind {
        std::io::ErrorKind::NotFound => PyFileNotFoundError::new_err(args),
        // OSError picks its subclass from the errno (PermissionError, ...).
        _ => PyOSError::new_err(args),
    }
}
