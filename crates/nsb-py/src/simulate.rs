//! `nsb.simulate`: one closed-loop run recorded by the scenario library's
//! `Trace` (the very data the command line writes to CSV), as NumPy arrays.

use nsb_scenario::summary::RunSummary;
use nsb_scenario::trace::{Trace, simulate as run};
use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::error::invalid;
use crate::scenario::PyScenario;
use crate::scheme::scheme_from;
use crate::task::task_object;

/// A read-only 1-D array, so that a `Result` cannot drift from its run.
fn column<'py, T: numpy::Element>(py: Python<'py>, v: Vec<T>) -> PyResult<Py<PyArray1<T>>> {
    let a = Array1::from(v).into_pyarray(py);
    a.call_method1("setflags", (false,))?;
    Ok(a.unbind())
}

/// A read-only (n, 2) array from rows of pairs.
fn pairs(py: Python<'_>, rows: impl Iterator<Item = [f64; 2]>) -> PyResult<Py<PyArray2<f64>>> {
    let flat: Vec<f64> = rows.flat_map(|r| r.into_iter()).collect();
    let n = flat.len() / 2;
    let a = Array2::from_shape_vec((n, 2), flat)
        .map_err(|e| invalid("simulate", e))?
        .into_pyarray(py);
    a.call_method1("setflags", (false,))?;
    Ok(a.unbind())
}

/// One task's record over a whole run (`Result.tasks[i]`); every array has
/// one entry per step.
#[pyclass(name = "TaskTrace", module = "nsb", frozen)]
pub struct PyTaskTrace {
    /// The task's name in the scenario (the CSV column prefix).
    #[pyo3(get)]
    name: String,
    /// "goal", "obstacle" or "wall_follow".
    #[pyo3(get)]
    kind: &'static str,
    /// The task itself, an `nsb.Goal`, `nsb.Obstacle` or `nsb.WallFollow`
    /// (as the scenario gives it, at the start).
    #[pyo3(get)]
    task: Py<PyAny>,
    /// Obstacle: the clearance σ1 (eq. 10); goal: the distance to the goal;
    /// wall following: the clearance to the followed shape; shape (steps,).
    #[pyo3(get)]
    sigma: Py<PyArray1<f64>>,
    /// The velocity the task proposes on its own, `v_i` (eq. 6); shape (steps, 2).
    #[pyo3(get)]
    velocity: Py<PyArray2<f64>>,
    /// The activation level in [0, 1]; shape (steps,).
    #[pyo3(get)]
    activation: Py<PyArray1<f64>>,
    /// Whether the task was active (activation > 0); bool, shape (steps,).
    #[pyo3(get)]
    active: Py<PyArray1<bool>>,
    /// Obstacle: θ of eq. (17) in rad, NaN where the reference velocity is zero; None for goals.
    #[pyo3(get)]
    theta: Option<Py<PyArray1<f64>>>,
    /// Obstacle: rng of eq. (18) in rad; None for goals.
    #[pyo3(get)]
    rng: Option<Py<PyArray1<f64>>>,
    /// Obstacle: its centre at each sample time (it moves if it has a
    /// velocity), shape (steps, 2); None for other tasks.
    #[pyo3(get)]
    centre: Option<Py<PyArray2<f64>>>,
}

#[pymethods]
impl PyTaskTrace {
    fn __repr__(&self) -> String {
        format!("TaskTrace(name={:?}, kind={:?})", self.name, self.kind)
    }
}

/// One simulated run (from `nsb.simulate`): every step as NumPy arrays, read-only.
///
/// Sample `k` is taken at `t[k] = k·Δt` (the paper prints `(k + 1)·Δt`).
#[pyclass(name = "Result", module = "nsb", frozen)]
pub struct PyRunResult {
    /// The scheme that ran.
    #[pyo3(get)]
    scheme: &'static str,
    /// The scenario that ran.
    #[pyo3(get)]
    scenario: Py<PyScenario>,
    /// Sample times `k·Δt`, s; shape (steps,).
    #[pyo3(get)]
    t: Py<PyArray1<f64>>,
    /// Robot positions `p_k`; shape (steps, 2).
    #[pyo3(get)]
    p: Py<PyArray2<f64>>,
    /// Commanded velocities `v_k`; shape (steps, 2).
    #[pyo3(get)]
    v: Py<PyArray2<f64>>,
    /// Where the robot ended, after the last step's motion; shape (2,).
    #[pyo3(get)]
    final_position: Py<PyArray1<f64>>,
    /// A unicycle's heading φ at each sample, rad, shape (steps,); None for a holonomic robot.
    #[pyo3(get)]
    heading: Option<Py<PyArray1<f64>>>,
    /// A unicycle's wheel ground speeds (left, right) for each step's command,
    /// after the wheel limit, shape (steps, 2); None for a holonomic robot.
    #[pyo3(get)]
    wheels: Option<Py<PyArray2<f64>>>,
    /// Each task's record, in priority order.
    tasks: Vec<Py<PyTaskTrace>>,
    /// The summary, as the scenario library made it.
    summary: RunSummary,
    steps: usize,
}

#[pymethods]
impl PyRunResult {
    /// Each task's record (`nsb.TaskTrace`), in priority order.
    #[getter]
    fn tasks<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(py, self.tasks.iter().map(|t| t.clone_ref(py)))
    }

    /// The run's metrics as a dict with the command line's JSON field names:
    /// scheme, reached_goal, time_to_goal, path_length, min_clearance,
    /// time_in_forbidden, forbidden_entries, first_detection_time,
    /// first_forbidden_time, steps, outcome. A new dict on every access.
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        summary_dict(py, &self.summary)
    }

    /// How the run ended: "reached", "stuck" (the stall detector fired) or "timed_out".
    #[getter]
    fn outcome(&self) -> &'static str {
        self.summary.outcome
    }

    /// Whether the stall detector ended the run (`outcome == "stuck"`).
    #[getter]
    fn stuck(&self) -> bool {
        self.summary.outcome == "stuck"
    }

    /// The number of steps recorded.
    fn __len__(&self) -> usize {
        self.steps
    }

    fn __repr__(&self) -> String {
        format!(
            "Result(scheme={:?}, scenario={:?}, steps={})",
            self.scheme,
            self.scenario.get().inner.name,
            self.steps
        )
    }
}

/// The summary as a new dict, equal to what `json.loads` makes of the
/// command line's JSON: the same keys in the same order, and None where the
/// JSON has null (a time that did not occur, or a float JSON cannot hold:
/// serde_json writes a non-finite one as null).
fn summary_dict<'py>(py: Python<'py>, s: &RunSummary) -> PyResult<Bound<'py, PyDict>> {
    // Destructured so that a new field of `RunSummary` fails to compile here
    // rather than go missing from the dict.
    let RunSummary {
        scheme,
        reached_goal,
        time_to_goal,
        path_length,
        min_clearance,
        time_in_forbidden,
        forbidden_entries,
        first_detection_time,
        first_forbidden_time,
        steps,
        outcome,
    } = s;
    let json = |x: f64| x.is_finite().then_some(x);
    let d = PyDict::new(py);
    d.set_item("scheme", scheme)?;
    d.set_item("reached_goal", reached_goal)?;
    d.set_item("time_to_goal", time_to_goal.and_then(json))?;
    d.set_item("path_length", json(*path_length))?;
    let clearances: Vec<Option<f64>> = min_clearance.iter().map(|&x| json(x)).collect();
    d.set_item("min_clearance", clearances)?;
    d.set_item("time_in_forbidden", json(*time_in_forbidden))?;
    d.set_item("forbidden_entries", forbidden_entries)?;
    d.set_item("first_detection_time", first_detection_time.and_then(json))?;
    d.set_item("first_forbidden_time", first_forbidden_time.and_then(json))?;
    d.set_item("steps", steps)?;
    d.set_item("outcome", outcome)?;
    Ok(d)
}

/// Converts a finished run to Python, task by task.
fn result(py: Python<'_>, scenario: Py<PyScenario>, trace: Trace) -> PyResult<PyRunResult> {
    let samples = &trace.samples;
    let specs = scenario.get().inner.tasks().to_vec();
    let mut tasks = Vec::with_capacity(specs.len());
    let mut obstacle_index = 0;
    for (i, spec) in specs.iter().enumerate() {
        let rows = || samples.iter().map(move |r| &r.tasks[i]);
        let obstacle = spec.obstacle().is_some();
        let centre = if obstacle {
            let j = obstacle_index;
            obstacle_index += 1;
            Some(pairs(py, samples.iter().map(|r| r.obstacles[j]))?)
        } else {
            None
        };
        let theta = rows().map(|t| t.theta.unwrap_or(f64::NAN)).collect();
        let rng = rows().map(|t| t.rng.unwrap_or(f64::NAN)).collect();
        tasks.push(Py::new(
            py,
            PyTaskTrace {
                name: spec.name.clone(),
                kind: spec.kind().name(),
                task: task_object(py, &spec.task, spec.tuning)?,
                sigma: column(py, rows().map(|t| t.sigma).collect())?,
                velocity: pairs(py, rows().map(|t| t.velocity))?,
                activation: column(py, rows().map(|t| t.activation).collect())?,
                active: column(py, rows().map(|t| t.activation > 0.0).collect())?,
                theta: if obstacle {
                    Some(column(py, theta)?)
                } else {
                    None
                },
                rng: if obstacle {
                    Some(column(py, rng)?)
                } else {
                    None
                },
                centre,
            },
        )?);
    }
    Ok(PyRunResult {
        steps: samples.len(),
        scheme: trace.scheme.name(),
        t: column(py, samples.iter().map(|r| r.t).collect())?,
        p: pairs(py, samples.iter().map(|r| r.position))?,
        v: pairs(py, samples.iter().map(|r| r.command))?,
        final_position: column(py, trace.final_position.to_vec())?,
        heading: if samples.iter().all(|r| r.heading.is_some()) && !samples.is_empty() {
            Some(column(
                py,
                samples.iter().filter_map(|r| r.heading).collect(),
            )?)
        } else {
            None
        },
        wheels: if samples.iter().all(|r| r.wheels.is_some()) && !samples.is_empty() {
            Some(pairs(py, samples.iter().filter_map(|r| r.wheels))?)
        } else {
            None
        },
        tasks,
        summary: trace.summary,
        scenario,
    })
}

/// Runs `scenario` under `scheme` to the end (goal reached, stuck in a local
/// minimum, or duration limit), recording every step, with the GIL released
/// while it runs.
///
/// The trajectory is the one the command line writes to its CSV for the same
/// scenario and scheme, bit for bit.
///
/// Args:
///     scenario: An `nsb.Scenario`.
///     scheme: "nsb", "nsb-strict", "lcs" or "msc".
///
/// Returns:
///     An `nsb.Result` with arrays `t`, `p`, `v`, per-task records `tasks`
///     and the `summary` dict.
#[pyfunction]
#[pyo3(signature = (scenario, scheme = "nsb"))]
pub fn simulate(py: Python<'_>, scenario: Py<PyScenario>, scheme: &str) -> PyResult<PyRunResult> {
    let scheme = scheme_from(scheme)?;
    let trace = {
        let s = &scenario.get().inner;
        py.detach(|| run(s, scheme))
    };
    result(py, scenario, trace)
}
