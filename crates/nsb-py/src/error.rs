//! Every Python exception the module raises is made here, so that it raises
//! one consistent family: [`NsbError`] (a `ValueError`) for wrong values,
//! `TypeError` for wrong types, `OSError` for files that cannot be read,
//! `MemoryError` for results that cannot be allocated, and never
//! `PanicException`.

use nsb_core::Scheme;
use nsb_core::error::Number;
use nsb_core::limits::Bound as Range;
use pyo3::exceptions::{
    PyFileNotFoundError, PyMemoryError, PyOSError, PyOverflowError, PyTypeError, PyValueError,
};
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

/// An array of a dtype that is not a real number (bool, complex, str, object...).
pub fn wrong_dtype(what: &str, expected: &str, dtype: impl std::fmt::Display) -> PyErr {
    PyTypeError::new_err(format!(
        "{what}: expected {expected}, got an array of dtype {dtype}"
    ))
}

/// A point (a position, a velocity, a vertex) the core would refuse: a
/// coordinate that is not finite or lies beyond the core's range.
pub fn bad_point(what: &str, x: f64, y: f64) -> PyErr {
    let (x, y, range) = (Number(x), Number(y), Range::Magnitude);
    if x.0.is_finite() && y.0.is_finite() {
        invalid(
            what,
            format!("[{x}, {y}] is out of range; allowed range: {range}"),
        )
    } else {
        invalid(
            what,
            format!("must be finite, got [{x}, {y}]; allowed range: {range}"),
        )
    }
}

/// A point with a coordinate too large even for a float (an int ≥ 2**1024
/// in a list NumPy converts), refused as [`bad_point`] refuses infinity.
pub fn point_overflow(what: &str) -> PyErr {
    invalid(
        what,
        format!(
            "must be finite, got a number too large for a float; allowed range: {}",
            Range::Magnitude
        ),
    )
}

/// A parameter the core refused; `context` is the Python constructor that got it.
pub fn core(context: &str, err: nsb_core::Error) -> PyErr {
    invalid(context, err)
}

/// An unknown scheme name; the known ones are the core's.
pub fn unknown_scheme(name: &str) -> PyErr {
    let known: Vec<String> = Scheme::ALL
        .iter()
        .map(|s| format!("{:?}", s.name()))
        .collect();
    invalid(
        "scheme",
        format!(
            "unknown scheme {name:?}: expected one of {}",
            known.join(", ")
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

/// A result of `rows` rows of two float64 that cannot be allocated.
pub fn out_of_memory(what: &str, rows: usize) -> PyErr {
    let bytes = rows as u128 * 16;
    PyMemoryError::new_err(format!(
        "{what}: cannot allocate the result, {rows} rows of 2 floats ({bytes} bytes)"
    ))
}

/// Whether Python refused a number as a float because it is too large
/// (`OverflowError`, e.g. `float(10**400)`): the callers turn it into the
/// value error of the parameter that got it.
pub fn is_overflow(py: Python<'_>, err: &PyErr) -> bool {
    err.is_instance_of::<PyOverflowError>(py)
}

/// Warns (Python's `UserWarning`, pointing at the caller's line) that a task
/// of full rank stands above `below` other tasks, which NSB then ignores.
pub fn warn_shadowed(py: Python<'_>, index: usize, below: usize) -> PyResult<()> {
    let (tasks, are) = if below == 1 {
        ("task", "is")
    } else {
        ("tasks", "are")
    };
    let message = format!(
        "tasks[{index}] has full rank (a goal, J = I; its null space is {{0}}): \
         under NSB the {below} {tasks} below it {are} ignored; list it last"
    );
    warn(py, &message)
}

/// Warns with `message` as a `UserWarning` at the caller's line.
pub fn warn(py: Python<'_>, message: &str) -> PyResult<()> {
    let category = py.get_type::<pyo3::exceptions::PyUserWarning>();
    let message = std::ffi::CString::new(message).unwrap_or_default();
    PyErr::warn(py, &category, &message, 1)
}

/// The Python argument a swarm engine's argument name stands for: the
/// engine's per-robot arrays are plural (`radii`), `nsb.Swarm`'s keywords
/// are not (`radius`, a float or one per robot).
fn swarm_argument(what: &str) -> &str {
    match what {
        "radii" => "radius",
        "max_speeds" => "max_speed",
        other => other,
    }
}

/// A swarm the engine refused, as `nsb.NsbError` naming the `nsb.Swarm`
/// argument (and the robot's index, `radius[3]`) and the problem.
pub fn swarm(err: nsb_swarm::SwarmError) -> PyErr {
    use nsb_swarm::SwarmError as E;
    match err {
        E::Length {
            what,
            expected,
            got,
        } => invalid(
            &format!("Swarm: {}", swarm_argument(what)),
            format!("has {got} entries; expected {expected} (one per robot)"),
        ),
        E::Robot { index, what, error } => invalid(
            &format!("Swarm: {}[{index}] (robot {index})", swarm_argument(what)),
            error,
        ),
        E::Obstacle { index, error } => invalid(&format!("Swarm: obstacles[{index}]"), error),
        E::NoRobot { index, robots } => invalid(
            "Swarm: robot",
            format!("there is no robot {index}; the swarm has {robots}"),
        ),
        E::Core { what, error } => invalid(&format!("Swarm: {what}"), error),
        E::TooMany { what, got, most } => invalid(
            &format!("Swarm: {}", swarm_argument(what)),
            format!("has {got} entries; the engine indexes at most {most}"),
        ),
        E::Option {
            what,
            value,
            expected,
        } => invalid(
            &format!("Swarm: {what}"),
            format!("{} is out of range; it must be {expected}", Number(value)),
        ),
        // `SwarmError` is non-exhaustive: any later variant keeps its own message.
        other => invalid("Swarm", other),
    }
}
