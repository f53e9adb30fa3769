//! `nsb.Scenario`: a scenario file read and validated by the same library as
//! the `nsb` command line, so both accept and refuse exactly the same files.

use std::path::{Path, PathBuf};

use nsb_core::nalgebra::Vector2;
use nsb_scenario::Scenario;
use nsb_scenario::scenario::{AnyScenario, Limits, Model, ScenarioError, read_text};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::vector;
use crate::error::{scenario as scenario_error, scenario_file as scenario_file_error, warn};
use crate::swarm_scenario::PySwarmScenario;
use crate::task::task_object;
use crate::tasks::PyTasks;
use crate::team::PyTeamScenario;

/// A parsed and validated scenario: robot, prioritised tasks, simulation
/// settings and the schemes to compare (format: `docs/scenario-format.md`).
///
/// Build one with `Scenario.from_toml(path)` or `Scenario.from_str(text)`;
/// `Controller.from_scenario(scenario, scheme)` builds its controller and
/// `nsb.simulate(scenario, scheme)` runs it.
#[pyclass(name = "Scenario", module = "nsb", frozen)]
pub struct PyScenario {
    pub(crate) inner: Scenario,
}

/// The one-robot scenario of `any`, or the ScenarioError that names the
/// class that reads the file (a team or a swarm).
fn one_robot(any: AnyScenario, origin: &str) -> PyResult<Scenario> {
    let (what, class) = match any {
        AnyScenario::Robot(s) => return Ok(*s),
        AnyScenario::Team(_) => ("a team scenario ([team])", "nsb.TeamScenario"),
        AnyScenario::Swarm(_) => ("a swarm scenario ([swarm])", "nsb.SwarmScenario"),
    };
    Err(scenario_error(format!(
        "{origin}: {what}, not a one-robot one: read it with {class}.from_toml(path), or \
         nsb.load(path) for any kind"
    )))
}

/// Reads the file at `path` and hands its text to `parse` with the path as
/// the origin, the GIL released while parsing: every class's `from_toml`.
/// The file is read apart from parsing so that a missing one is Python's
/// usual FileNotFoundError, naming the path.
pub(crate) fn read_file<T: Send>(
    py: Python<'_>,
    path: &Path,
    parse: impl FnOnce(&str, &str) -> Result<T, ScenarioError> + Send,
) -> PyResult<T> {
    let origin = path.display().to_string();
    let text = read_text(path).map_err(|e| scenario_file_error(&e))?;
    py.detach(|| parse(&text, &origin)).map_err(scenario_error)
}

/// Reads and validates the scenario file at `path`, of any kind: one robot
/// (`[robot]`), a team (`[team]`) or a swarm (`[swarm]`), told apart by
/// their tables as `nsb run` does.
///
/// Args:
///     path: The TOML file, a `str` or `os.PathLike`.
///
/// Returns:
///     An `nsb.Scenario`, `nsb.TeamScenario` or `nsb.SwarmScenario`.
///
/// Raises:
///     ScenarioError: The file is not a valid scenario of its kind.
///     OSError: The file cannot be read.
#[pyfunction]
pub fn load(py: Python<'_>, path: PathBuf) -> PyResult<Py<PyAny>> {
    let any = read_file(py, &path, |text, origin| {
        AnyScenario::from_toml_str_with(text, origin, &Limits::default())
    })?;
    let origin = path.display().to_string();
    Ok(match any {
        AnyScenario::Team(t) => Py::new(py, PyTeamScenario { inner: *t })?.into_any(),
        AnyScenario::Swarm(s) => Py::new(py, PySwarmScenario { inner: *s })?.into_any(),
        other => Py::new(py, PyScenario::warned(py, one_robot(other, &origin)?)?)?.into_any(),
    })
}

impl PyScenario {
    /// The scenario, once its warnings (e.g. a goal ranked above other
    /// tasks) are issued as Python `UserWarning`s.
    fn warned(py: Python<'_>, inner: Scenario) -> PyResult<Self> {
        for w in inner.warnings() {
            warn(py, &w.to_string())?;
        }
        Ok(Self { inner })
    }
}

#[pymethods]
impl PyScenario {
    /// Reads and validates the scenario file at `path`.
    ///
    /// Args:
    ///     path: The TOML file, a `str` or `os.PathLike`.
    ///
    /// Returns:
    ///     The scenario.
    ///
    /// Raises:
    ///     ScenarioError: The file is not valid TOML or a value is wrong; the
    ///         message is "<file>:<line>:<col>: <field>: <problem>".
    ///     OSError: The file cannot be read (FileNotFoundError if missing);
    ///         a file too large or not UTF-8 is a ScenarioError.
    #[staticmethod]
    fn from_toml(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let any = read_file(py, &path, AnyScenario::from_toml_str)?;
        Self::warned(py, one_robot(any, &path.display().to_string())?)
    }

    /// Parses and validates a scenario from TOML text.
    ///
    /// Args:
    ///     text: The TOML text.
    ///     origin: How messages name the source (default "<string>").
    ///
    /// Returns:
    ///     The scenario.
    ///
    /// Raises:
    ///     ScenarioError: The text is not valid TOML or a value is wrong.
    #[staticmethod]
    #[pyo3(signature = (text, origin = "<string>"))]
    fn from_str(py: Python<'_>, text: &str, origin: &str) -> PyResult<Self> {
        let any = AnyScenario::from_toml_str(text, origin).map_err(scenario_error)?;
        Self::warned(py, one_robot(any, origin)?)
    }

    /// The scenario's name: `[scenario].name`, else the file stem.
    #[getter]
    fn name(&self) -> &str {
        &self.inner.name
    }

    /// `[scenario].description`, empty if not given.
    #[getter]
    fn description(&self) -> &str {
        &self.inner.description
    }

    /// Where the scenario was read from (a path, or the `origin` given).
    #[getter]
    fn origin(&self) -> &str {
        self.inner.origin()
    }

    /// The schemes the file asks to run, e.g. ["lcs", "msc", "nsb"].
    #[getter]
    fn schemes(&self) -> Vec<&'static str> {
        self.inner.schemes().iter().map(|s| s.name()).collect()
    }

    /// The robot model's name: "holonomic" or "unicycle".
    #[getter]
    fn model(&self) -> &'static str {
        self.inner.model().name()
    }

    /// A unicycle's parameters as a dict (heading, look_ahead, wheel_base,
    /// max_wheel_speed — None if unlimited), or None for a holonomic robot.
    /// `start` is the look-ahead point's start.
    #[getter]
    fn unicycle<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Model::Unicycle(u) = self.inner.model() else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        d.set_item("heading", u.heading)?;
        d.set_item("look_ahead", u.look_ahead)?;
        d.set_item("wheel_base", u.wheel_base)?;
        d.set_item("max_wheel_speed", u.max_wheel_speed)?;
        Ok(Some(d))
    }

    /// The stall detector as a dict (window in s, window_steps, min_displacement),
    /// or None if `stall_detection = false`.
    #[getter]
    fn stall<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let (Some(s), Some(steps)) = (self.inner.stall(), self.inner.stall_steps()) else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        d.set_item("window", s.window)?;
        d.set_item("window_steps", steps)?;
        d.set_item("min_displacement", s.min_displacement)?;
        Ok(Some(d))
    }

    /// The robot's start position, shape (2,).
    #[getter]
    fn start<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &Vector2::from(self.inner.start()))
    }

    /// The goal position, shape (2,).
    #[getter]
    fn goal<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &Vector2::from(self.inner.goal()))
    }

    /// The saturation of the commanded speed, or None.
    #[getter]
    fn speed_limit(&self) -> Option<f64> {
        self.inner.speed_limit()
    }

    /// The time step Δt, s.
    #[getter]
    fn dt(&self) -> f64 {
        self.inner.dt()
    }

    /// The duration limit, s.
    #[getter]
    fn duration(&self) -> f64 {
        self.inner.duration()
    }

    /// The distance to the goal at which a run ends.
    #[getter]
    fn goal_tolerance(&self) -> f64 {
        self.inner.goal_tolerance()
    }

    /// The tasks in priority order, as `nsb.Goal` / `nsb.Obstacle` /
    /// `nsb.WallFollow` values: an `nsb.Tasks`, a read-only snapshot.
    #[getter]
    fn tasks(&self, py: Python<'_>) -> PyResult<PyTasks> {
        let items = self
            .inner
            .tasks()
            .iter()
            .map(|t| task_object(py, &t.task, t.tuning))
            .collect::<PyResult<Vec<_>>>()?;
        PyTasks::new(py, items)
    }

    /// The tasks' names, in priority order (the CSV column prefixes).
    #[getter]
    fn task_names(&self) -> Vec<String> {
        self.inner.tasks().iter().map(|t| t.name.clone()).collect()
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario(name={:?}, origin={:?}, <{} tasks>)",
            self.inner.name,
            self.inner.origin(),
            self.inner.tasks().len()
        )
    }
}
