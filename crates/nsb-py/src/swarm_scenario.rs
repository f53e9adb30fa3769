//! `nsb.SwarmScenario`: a swarm scenario file (`[swarm]`) read by the same
//! library as the command line; `Swarm.from_scenario` builds its swarm,
//! whose `run(max_steps)` is `nsb run`'s, bit for bit.

use std::path::PathBuf;

use nsb_scenario::swarm::SwarmScenario;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use crate::error::scenario as scenario_error;
use crate::scenario::read_file;
use crate::team::pairs;

/// A parsed and validated swarm scenario: many robots, each with its own
/// NSB stack in the swarm engine (format: `docs/scenario-format.md`,
/// "Swarms").
///
/// Build one with `SwarmScenario.from_toml(path)` or
/// `SwarmScenario.from_str(text)` (or `nsb.load(path)`);
/// `nsb.Swarm.from_scenario(scenario, scheme)` builds its swarm, and
/// `swarm.run(scenario.max_steps)` is the run of `nsb run`.
#[pyclass(name = "SwarmScenario", module = "nsb", frozen)]
pub struct PySwarmScenario {
    pub(crate) inner: SwarmScenario,
}

impl PySwarmScenario {
    /// Reads the file at `path` (the GIL released while parsing).
    pub(crate) fn read(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let inner = read_file(py, &path, SwarmScenario::from_toml_str)?;
        Ok(Self { inner })
    }
}

#[pymethods]
impl PySwarmScenario {
    /// Reads and validates the swarm scenario file at `path`.
    ///
    /// Args:
    ///     path: The TOML file, a `str` or `os.PathLike`.
    ///
    /// Raises:
    ///     ScenarioError: The file is not a valid swarm scenario; the
    ///         message is "<file>:<line>:<col>: <field>: <problem>".
    ///     OSError: The file cannot be read.
    #[staticmethod]
    fn from_toml(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        Self::read(py, path)
    }

    /// Parses and validates a swarm scenario from TOML text.
    ///
    /// Args:
    ///     text: The TOML text.
    ///     origin: How messages name the source (default "<string>").
    #[staticmethod]
    #[pyo3(signature = (text, origin = "<string>"))]
    fn from_str(py: Python<'_>, text: &str, origin: &str) -> PyResult<Self> {
        let inner = py
            .detach(|| SwarmScenario::from_toml_str(text, origin))
            .map_err(scenario_error)?;
        Ok(Self { inner })
    }

    /// The scenario's name.
    #[getter]
    fn name(&self) -> &str {
        &self.inner.name
    }

    /// Where the scenario was read from.
    #[getter]
    fn origin(&self) -> &str {
        self.inner.origin()
    }

    /// The schemes the file asks to run.
    #[getter]
    fn schemes(&self) -> Vec<&'static str> {
        self.inner.schemes().iter().map(|s| s.name()).collect()
    }

    /// How many robots the swarm has.
    #[getter]
    fn robots(&self) -> usize {
        self.inner.robots()
    }

    /// Each robot's start, shape (n, 2).
    #[getter]
    fn starts<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        pairs(py, self.inner.starts())
    }

    /// Each robot's goal, shape (n, 2).
    #[getter]
    fn goals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        pairs(py, self.inner.goals())
    }

    /// Each robot's radius, shape (n,).
    #[getter]
    fn radii<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.radii())
    }

    /// Each robot's max speed, shape (n,).
    #[getter]
    fn max_speeds<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.max_speeds())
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

    /// The most steps of a run, ⌈duration / dt⌉: `Swarm.run(max_steps)`
    /// is the run of `nsb run`.
    #[getter]
    fn max_steps(&self) -> usize {
        self.inner.max_steps()
    }

    /// The clearance d every robot keeps (the file's, else the engine's default).
    #[getter]
    fn clearance(&self) -> f64 {
        self.inner.clearance()
    }

    fn __repr__(&self) -> String {
        format!(
            "SwarmScenario(name={:?}, origin={:?}, <{} robots>)",
            self.inner.name,
            self.inner.origin(),
            self.inner.robots()
        )
    }
}
