//! `nsb.TeamScenario`: a team scenario file (`[team]`) read by the same
//! library as the command line, and its runs: the CLI's team CSV and summary
//! JSON as NumPy arrays and a dict, bit for bit.

use std::path::PathBuf;

use nsb_scenario::team::{TeamScenario, simulate};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::error::scenario as scenario_error;
use crate::scenario::read_file;
use crate::scheme::scheme_from;
use crate::summary::summary_dict;

/// `points[k][i]` as a float64 array of shape (k, n, 2).
pub(crate) fn frames<'py>(
    py: Python<'py>,
    points: &[&[[f64; 2]]],
    n: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let flat: Vec<f64> = points
        .iter()
        .flat_map(|f| f.iter().flatten().copied())
        .collect();
    Ok(PyArray1::from_vec(py, flat)
        .reshape([points.len(), n, 2])?
        .into_any())
}

/// `(n, 2)` float64 array of `points`.
pub(crate) fn pairs<'py>(
    py: Python<'py>,
    points: &[[f64; 2]],
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = points.iter().flatten().copied().collect();
    PyArray1::from_vec(py, flat).reshape([points.len(), 2])
}

/// A parsed and validated team scenario: 2 to 8 robots controlled as one
/// configuration by team tasks (format: `docs/scenario-format.md`, "Teams").
///
/// Build one with `TeamScenario.from_toml(path)` or
/// `TeamScenario.from_str(text)` (or `nsb.load(path)`); `simulate(scheme)`
/// runs it as `nsb run` does.
#[pyclass(name = "TeamScenario", module = "nsb", frozen)]
pub struct PyTeamScenario {
    pub(crate) inner: TeamScenario,
}

#[pymethods]
impl PyTeamScenario {
    /// Reads and validates the team scenario file at `path`.
    ///
    /// Args:
    ///     path: The TOML file, a `str` or `os.PathLike`.
    ///
    /// Raises:
    ///     ScenarioError: The file is not a valid team scenario; the message
    ///         is "<file>:<line>:<col>: <field>: <problem>".
    ///     OSError: The file cannot be read.
    #[staticmethod]
    fn from_toml(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let inner = read_file(py, &path, TeamScenario::from_toml_str)?;
        Ok(Self { inner })
    }

    /// Parses and validates a team scenario from TOML text.
    ///
    /// Args:
    ///     text: The TOML text.
    ///     origin: How messages name the source (default "<string>").
    #[staticmethod]
    #[pyo3(signature = (text, origin = "<string>"))]
    fn from_str(text: &str, origin: &str) -> PyResult<Self> {
        let inner = TeamScenario::from_toml_str(text, origin).map_err(scenario_error)?;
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

    /// How many robots the team has.
    #[getter]
    fn robots(&self) -> usize {
        self.inner.robots()
    }

    /// Each robot's start, shape (n, 2).
    #[getter]
    fn starts<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        pairs(py, self.inner.starts())
    }

    /// The barycenter's goal at the start, shape (2,).
    #[getter]
    fn goal<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.inner.goal())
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

    /// The names of the controller's tasks, in priority order (the CSV
    /// column prefixes: an obstacle entry is one task per robot, a
    /// keep-apart entry one per pair).
    #[getter]
    fn task_names(&self) -> Vec<String> {
        self.inner
            .members()
            .iter()
            .map(|m| m.name.clone())
            .collect()
    }

    /// Runs the scenario under `scheme`, exactly as `nsb run` does (the
    /// GIL released).
    ///
    /// Args:
    ///     scheme: "nsb", "nsb-strict", "lcs" or "msc".
    ///
    /// Returns:
    ///     A dict: `scheme`; `t`, shape (k,), the sample times; `positions`
    ///     and `commands`, shape (k, n, 2), each robot's position and
    ///     commanded velocity at each sample (the CLI CSV's `x<i>,y<i>` and
    ///     `vx<i>,vy<i>`); `barycenter_error`, shape (k,); `formation_error`,
    ///     shape (k,), or None without a formation; `final_positions`,
    ///     shape (n, 2); `summary`, the dict of the CLI's summary JSON.
    fn simulate<'py>(&self, py: Python<'py>, scheme: &str) -> PyResult<Bound<'py, PyDict>> {
        let scheme = scheme_from(scheme)?;
        let trace = py.detach(|| simulate(&self.inner, scheme));
        let n = self.inner.robots();
        let d = PyDict::new(py);
        d.set_item("scheme", scheme.name())?;
        let t: Vec<f64> = trace.samples.iter().map(|r| r.t).collect();
        d.set_item("t", PyArray1::from_vec(py, t))?;
        let positions: Vec<&[[f64; 2]]> = trace.samples.iter().map(|r| &r.positions[..]).collect();
        d.set_item("positions", frames(py, &positions, n)?)?;
        let commands: Vec<&[[f64; 2]]> = trace.samples.iter().map(|r| &r.commands[..]).collect();
        d.set_item("commands", frames(py, &commands, n)?)?;
        let bary: Vec<f64> = trace.samples.iter().map(|r| r.barycenter_error).collect();
        d.set_item("barycenter_error", PyArray1::from_vec(py, bary))?;
        match self.inner.formation_member() {
            Some(_) => {
                let f: Vec<f64> = trace
                    .samples
                    .iter()
                    .map(|r| r.formation_error.unwrap_or(f64::NAN))
                    .collect();
                d.set_item("formation_error", PyArray1::from_vec(py, f))?;
            }
            None => d.set_item("formation_error", py.None())?,
        }
        d.set_item("final_positions", pairs(py, &trace.final_positions)?)?;
        d.set_item(
            "summary",
            summary_dict(py, serde_json::to_string(&trace.summary))?,
        )?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "TeamScenario(name={:?}, origin={:?}, <{} robots>)",
            self.inner.name,
            self.inner.origin(),
            self.inner.robots()
        )
    }
}
