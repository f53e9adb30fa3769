//! `nsb.Controller`: the core's stepping controller over built-in tasks, and
//! what one step reports about each task (`nsb.Step`, `nsb.TaskStep`).

use nsb_core::Slot;
use nsb_core::limits::in_range;
use nsb_core::nalgebra::Vector2;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::convert::{check_points, optional_real, point, points_array, real, vector};
use crate::error::{core, invalid, out_of_memory, warn_shadowed, wrong_type};
use crate::scenario::PyScenario;
use crate::scheme::scheme_from;
use crate::task::{extract_task, task_object};
use crate::tasks::PyTasks;

use nsb_scenario::TaskRow;

/// From this many rows on, `step_many` splits them over rayon's threads
/// (`RAYON_NUM_THREADS`, else one per core); below, a thread's start costs
/// more than it saves.
const PARALLEL_ROWS: usize = 32_768;

/// Rows per parallel work item of `step_many`.
const RUN: usize = 8192;
pub use nsb_scenario::{MAX_TASKS, PlanarController as Planar};

/// What one task contributed at one step: its kind and the scenario
/// library's [`TaskRow`], the very numbers `nsb.simulate` and the CLI's CSV hold.
#[derive(Clone, Debug)]
pub struct Contribution {
    /// "goal", "obstacle" or "wall_follow".
    pub kind: &'static str,
    /// σ, the task's velocity, activation, θ and rng.
    pub row: TaskRow,
}

impl Contribution {
    /// Reads a slot's latest output, evaluated at `position`.
    pub fn of(slot: &Slot<f64, nsb_scenario::PlanarTask, 2>, position: &Vector2<f64>) -> Self {
        Self {
            kind: slot.task.kind().name(),
            row: TaskRow::from_output(&slot.task, slot.output(), position),
        }
    }
}

/// One task's contribution at one step of `Controller.step_detailed`.
#[pyclass(name = "TaskStep", module = "nsb", frozen)]
pub struct PyTaskStep {
    c: Contribution,
}

#[pymethods]
impl PyTaskStep {
    /// "goal", "obstacle" or "wall_follow".
    #[getter]
    fn kind(&self) -> &'static str {
        self.c.kind
    }

    /// The velocity the task proposes on its own, `v_i` (eq. 6), shape (2,).
    #[getter]
    fn velocity<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &Vector2::from(self.c.row.velocity))
    }

    /// Whether the task is active (activation level above zero).
    #[getter]
    fn active(&self) -> bool {
        self.c.row.activation > 0.0
    }

    /// The activation level in [0, 1] (0 or 1 except for the "smooth" rule).
    #[getter]
    fn activation(&self) -> f64 {
        self.c.row.activation
    }

    /// Obstacle: the clearance σ1 (eq. 10); goal: the distance to the goal.
    #[getter]
    fn sigma(&self) -> f64 {
        self.c.row.sigma
    }

    /// Obstacle: θ of eq. (17) in radians; None for goals or a zero reference velocity.
    #[getter]
    fn theta(&self) -> Option<f64> {
        self.c.row.theta
    }

    /// Obstacle: rng of eq. (18) in radians; None for goals.
    #[getter]
    fn rng(&self) -> Option<f64> {
        self.c.row.rng
    }

    fn __repr__(&self) -> String {
        let c = &self.c.row;
        let opt = |x: Option<f64>| x.map_or("None".to_owned(), |v| v.to_string());
        format!(
            "TaskStep(kind={:?}, velocity=({}, {}), active={}, sigma={}, theta={}, rng={})",
            self.c.kind,
            c.velocity[0],
            c.velocity[1],
            if c.activation > 0.0 { "True" } else { "False" },
            c.sigma,
            opt(c.theta),
            opt(c.rng)
        )
    }
}

/// The result of `Controller.step_detailed`: the command and each task's part.
#[pyclass(name = "Step", module = "nsb", frozen)]
pub struct PyStep {
    command: Vector2<f64>,
    tasks: Vec<Py<PyTaskStep>>,
}

#[pymethods]
impl PyStep {
    /// The commanded velocity, shape (2,).
    #[getter]
    fn command<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &self.command)
    }

    /// Each task's contribution, in priority order (highest first).
    #[getter]
    fn tasks<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(py, self.tasks.iter().map(|t| t.clone_ref(py)))
    }

    fn __repr__(&self) -> String {
        format!(
            "Step(command=({}, {}), tasks=<{} tasks>)",
            self.command.x,
            self.command.y,
            self.tasks.len()
        )
    }
}

/// `step_many`'s rows `rows` (x, y pairs), each command handed to `write`,
/// and whether every row is one the core accepts: tested in the rows' loop,
/// where it costs nothing next to the step, rather than in a pass of its own
/// (the error, naming the row, comes after). A memoryless `base` gives every
/// row its own command as it is; otherwise a scratch copy is reset to `base`
/// before each row (`clone_from` copies only the tasks in use, where `clone`
/// would move all 64 slots).
fn run_rows(
    base: &Planar,
    memoryless: bool,
    rows: &[f64],
    mut write: impl FnMut(Vector2<f64>),
) -> bool {
    let mut scratch = base.clone();
    let mut accepted = true;
    let points = rows.chunks_exact(2).map(|r| {
        let p = Vector2::new(r[0], r[1]);
        accepted &= in_range(&p);
        p
    });
    if memoryless {
        // The core's batch loop (saturation without a branch: rows
        // scattered over the scene; the same bits).
        scratch.step_each(points, write);
    } else {
        for p in points {
            scratch.clone_from(base);
            write(scratch.step(&p));
        }
    }
    accepted
}

/// A behaviour-based controller: prioritised tasks combined by one scheme.
///
/// Tasks are given highest priority first. Each `step` evaluates them from
/// the lowest up, so that each obstacle's geometric test (eq. 16–18) sees the
/// velocity the tasks below it propose, then combines them by the scheme:
/// "nsb" (eq. 8/10), "nsb-strict" (augmented projectors), "lcs"
/// (subsumption) or "msc" (motor schemas).
///
/// The controller keeps state between steps: the previous command (the
/// "previous" reference velocity) and each hysteresis rule's memory.
///
/// Args:
///     tasks: The tasks, a sequence of `nsb.Goal`, `nsb.Obstacle` and
///         `nsb.WallFollow`, highest priority first (at most 64).
///     scheme: "nsb", "nsb-strict", "lcs" or "msc".
///     speed_limit: Saturation of the commanded speed (> 0), or None.
#[pyclass(name = "Controller", module = "nsb")]
#[derive(Clone)]
pub struct PyController {
    inner: Planar,
}

impl PyController {
    fn contributions(&self, p: &Vector2<f64>) -> impl Iterator<Item = Contribution> + '_ {
        let p = *p;
        self.inner
            .slots()
            .iter()
            .map(move |s| Contribution::of(s, &p))
    }
}

#[pymethods]
impl PyController {
    #[new]
    #[pyo3(signature = (tasks, scheme = "nsb", speed_limit = None))]
    fn new(
        py: Python<'_>,
        tasks: &Bound<'_, PyAny>,
        scheme: &str,
        #[pyo3(from_py_with = optional_real)] speed_limit: Option<f64>,
    ) -> PyResult<Self> {
        let scheme = scheme_from(scheme)?;
        let mut inner = Planar::new(scheme);
        if let Some(limit) = speed_limit {
            inner = inner
                .with_speed_limit(limit)
                .map_err(|e| core("Controller", e))?;
        }
        let iter = tasks.try_iter().map_err(|_| {
            wrong_type(
                "tasks",
                "a sequence of nsb.Goal, nsb.Obstacle and nsb.WallFollow",
                tasks,
            )
        })?;
        for (i, item) in iter.enumerate() {
            let (task, tuning) = extract_task(&item?, i)?;
            if inner.push_tuned(task, tuning).is_err() {
                return Err(invalid(
                    "tasks",
                    format!("a controller holds at most {MAX_TASKS} tasks"),
                ));
            }
        }
        if let Some((index, below)) = inner.shadowed() {
            warn_shadowed(py, index, below)?;
        }
        Ok(Self { inner })
    }

    /// The controller a scenario describes, exactly as the command line builds it.
    ///
    /// Args:
    ///     scenario: An `nsb.Scenario`.
    ///     scheme: "nsb", "nsb-strict", "lcs" or "msc".
    ///
    /// Returns:
    ///     A new controller with the scenario's tasks and speed limit.
    #[staticmethod]
    #[pyo3(signature = (scenario, scheme = "nsb"))]
    fn from_scenario(scenario: &Bound<'_, PyScenario>, scheme: &str) -> PyResult<Self> {
        Ok(Self {
            inner: scenario.get().inner.controller(scheme_from(scheme)?),
        })
    }

    /// One control step at position `p`: the commanded velocity.
    ///
    /// Args:
    ///     p: The robot position, an array-like of shape (2,), finite.
    ///
    /// Returns:
    ///     The commanded velocity, a float64 array of shape (2,).
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        p: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let p = point(p, "p")?;
        Ok(vector(py, &self.inner.step(&p)))
    }

    /// One control step at `p`, with what each task contributed.
    ///
    /// Advances the controller exactly as `step` does.
    ///
    /// Args:
    ///     p: The robot position, an array-like of shape (2,), finite.
    ///
    /// Returns:
    ///     An `nsb.Step`: `command` (shape (2,)) and `tasks`, one
    ///     `nsb.TaskStep` per task in priority order (velocity, active,
    ///     activation, sigma, theta, rng).
    fn step_detailed(&mut self, py: Python<'_>, p: &Bound<'_, PyAny>) -> PyResult<PyStep> {
        let p = point(p, "p")?;
        let command = self.inner.step(&p);
        let tasks = self
            .contributions(&p)
            .map(|c| Py::new(py, PyTaskStep { c }))
            .collect::<PyResult<Vec<_>>>()?;
        Ok(PyStep { command, tasks })
    }

    /// The command at each of many positions, in one call with the GIL released.
    ///
    /// Each row is evaluated independently, as if it were the next `step`
    /// from the controller's current state: every row sees the same previous
    /// command (the "previous" reference velocity) and the same hysteresis
    /// memory, and the controller itself is left unchanged. So
    /// `c.step_many(points)[i]` equals `copy.copy(c).step(points[i])`; for
    /// controllers without state (the default "geometric" rule and
    /// "lower_priority" reference) it equals a loop of `c.step(points[i])`.
    /// Use it for velocity fields, not to simulate a trajectory. From 32 768
    /// rows on, the rows are split over threads (``RAYON_NUM_THREADS``, else
    /// one per core), with the same result.
    ///
    /// Args:
    ///     points: Robot positions, an array-like of shape (N, 2), finite.
    ///
    /// Returns:
    ///     The commanded velocities, a float64 array of shape (N, 2).
    ///
    /// Raises:
    ///     MemoryError: The result cannot be allocated.
    #[pyo3(signature = (points))]
    fn step_many<'py>(
        slf: &Bound<'py, Self>,
        points: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let py = slf.py();
        let array = points_array(points, "points")?;
        let view = array.as_array();
        let n = view.shape()[0];
        // Reserve the result before reading the input: a broadcast view costs
        // no memory however many rows it has, its result may not fit.
        let mut out = Vec::new();
        n.checked_mul(2)
            .and_then(|len| out.try_reserve_exact(len).ok())
            .ok_or_else(|| out_of_memory("points", n))?;
        // Read NumPy's own buffer when it is contiguous (row-major), else one copy.
        let mut copied = Vec::new();
        let ps: &[f64] = match view.as_slice() {
            Some(flat) => flat,
            None => {
                copied
                    .try_reserve_exact(2 * n)
                    .map_err(|_| out_of_memory("points", n))?;
                copied.extend(view.iter().copied());
                &copied
            }
        };
        // Work on a copy and drop the borrow before releasing the GIL, so that
        // other threads may step this controller meanwhile.
        let base = slf.try_borrow()?.inner.clone();
        let (flat, accepted) = py.detach(move || {
            // One scratch controller per run of rows (see `run_rows`). Rows
            // are independent, so runs of them on rayon's threads give the
            // same bits as one loop.
            let memoryless = base.is_memoryless();
            let accepted = if n >= PARALLEL_ROWS && rayon::current_num_threads() > 1 {
                use rayon::prelude::*;
                // Reserved above: no reallocation.
                out.resize(2 * n, 0.0);
                ps.par_chunks(2 * RUN)
                    .zip(out.par_chunks_mut(2 * RUN))
                    .map(|(rows, into)| {
                        let mut outs = into.chunks_exact_mut(2);
                        run_rows(&base, memoryless, rows, |v| {
                            if let Some(o) = outs.next() {
                                o[0] = v.x;
                                o[1] = v.y;
                            }
                        })
                    })
                    .reduce(|| true, |a, b| a & b)
            } else {
                // Pushed, not written over zeros: no pass to fill the
                // result first (reserved above: no reallocation).
                run_rows(&base, memoryless, ps, |v| {
                    out.push(v.x);
                    out.push(v.y);
                })
            };
            (out, accepted)
        });
        if !accepted {
            check_points(&view, "points")?;
        }
        let array = Array2::from_shape_vec((n, 2), flat).map_err(|e| invalid("points", e))?;
        Ok(array.into_pyarray(py))
    }

    /// Moves the tasks' own motion on by `dt`: moving obstacles (and the
    /// shapes wall-following tasks follow) by their velocity, moving goals by
    /// theirs. `nsb.simulate` does this after every step; call it yourself
    /// when you drive `step` in your own loop.
    ///
    /// Args:
    ///     dt: The time step, s (finite, > 0).
    fn advance(&mut self, #[pyo3(from_py_with = real)] dt: f64) -> PyResult<()> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(invalid("dt", format!("must be finite and > 0, got {dt}")));
        }
        self.inner.advance(dt);
        Ok(())
    }

    /// Forgets the previous command and every task's state (hysteresis memory).
    fn reset(&mut self) {
        self.inner.reset();
    }

    /// The scheme: "lcs", "msc", "nsb" or "nsb-strict". Settable; the tasks
    /// and their state are kept.
    #[getter]
    fn scheme(&self) -> &'static str {
        self.inner.scheme().name()
    }

    #[setter]
    fn set_scheme(&mut self, scheme: &str) -> PyResult<()> {
        self.inner.set_scheme(scheme_from(scheme)?);
        Ok(())
    }

    /// The speed limit of the command, or None.
    #[getter]
    fn speed_limit(&self) -> Option<f64> {
        self.inner.speed_limit()
    }

    /// The tasks in priority order (highest first), as `nsb.Goal` /
    /// `nsb.Obstacle` / `nsb.WallFollow` values (a moving obstacle where it
    /// is now): an `nsb.Tasks`, a read-only snapshot (`c.tasks[0] = x`
    /// raises `TypeError`, naming what to write instead).
    #[getter]
    fn tasks(&self, py: Python<'_>) -> PyResult<PyTasks> {
        let items = self
            .inner
            .slots()
            .iter()
            .map(|s| task_object(py, &s.task, *s.tuning()))
            .collect::<PyResult<Vec<_>>>()?;
        PyTasks::new(py, items)
    }

    /// The velocity commanded at the latest step, shape (2,) (zero before the first).
    #[getter]
    fn last_command<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &self.inner.last_command())
    }

    fn __len__(&self) -> usize {
        self.inner.slots().len()
    }

    fn __copy__(&self) -> Self {
        self.clone()
    }

    fn __deepcopy__(&self, _memo: &Bound<'_, PyDict>) -> Self {
        self.clone()
    }

    fn __repr__(&self) -> String {
        let limit = self
            .inner
            .speed_limit()
            .map_or("None".to_owned(), |l| l.to_string());
        format!(
            "Controller(<{} tasks>, scheme={:?}, speed_limit={})",
            self.inner.slots().len(),
            self.inner.scheme().name(),
            limit
        )
    }
}
