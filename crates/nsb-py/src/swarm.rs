//! `nsb.Swarm`: the swarm engine (`nsb-swarm`), thousands of robots with one
//! NSB stack each, stepped with the GIL released.

use std::sync::Arc;

use nsb_core::error::UnknownName;
use nsb_swarm::{Model, Parked, PerRobot, Report, Swarm, SwarmOptions};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::convert::{check_points, optional_real, points_array, real};
use crate::error::{invalid, swarm as swarm_err, wrong_type};
use crate::scheme::scheme_from;
use crate::swarm_scenario::PySwarmScenario;
use crate::task::{PyObstacle, rule_from};

/// Rows of two floats from an (N, 2) array-like, checked within the core's range.
fn rows(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<[f64; 2]>> {
    let a = points_array(obj, what)?;
    let view = a.as_array();
    check_points(&view, what)?;
    Ok(view.outer_iter().map(|r| [r[0], r[1]]).collect())
}

/// A count or an index given as a Python int, refused below `at_least`
/// with the `NsbError` that names it (rather than pyo3's `OverflowError`).
fn count(x: i64, what: &str, at_least: i64) -> PyResult<usize> {
    usize::try_from(x)
        .ok()
        .filter(|_| x >= at_least)
        .ok_or_else(|| {
            invalid(
                &format!("Swarm: {what}"),
                format!("must be ≥ {at_least}, got {x}"),
            )
        })
}

/// A float for every robot, or one each from an `(n,)` array-like.
enum Values {
    All(f64),
    Each(Vec<f64>),
}

impl Values {
    fn read(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Self> {
        if let Ok(x) = real(obj) {
            return Ok(Values::All(x));
        }
        let a = obj
            .extract::<numpy::PyArrayLikeDyn<'_, f64, numpy::AllowTypeChange>>()
            .map_err(|_| wrong_type(what, "a float or an array-like of shape (n,)", obj))?;
        let view = a.as_array();
        if view.ndim() != 1 {
            return Err(invalid(
                &format!("Swarm: {what}"),
                format!(
                    "expected a float or shape (n,), got {} dimensions",
                    view.ndim()
                ),
            ));
        }
        Ok(Values::Each(view.iter().copied().collect()))
    }

    fn per_robot(&self) -> PerRobot<'_> {
        match self {
            Values::All(x) => PerRobot::All(*x),
            Values::Each(v) => PerRobot::Each(v),
        }
    }
}

/// The robot model named `model`, with its parameters.
fn model_from(
    model: &str,
    look_ahead: Option<f64>,
    wheel_base: Option<f64>,
    max_wheel_speed: Option<f64>,
) -> PyResult<Model> {
    match model {
        "holonomic" => {
            if look_ahead.is_some() || wheel_base.is_some() || max_wheel_speed.is_some() {
                return Err(invalid(
                    "Swarm: model",
                    "look_ahead, wheel_base and max_wheel_speed are for model=\"unicycle\"",
                ));
            }
            Ok(Model::Holonomic)
        }
        "unicycle" => {
            let need = |x: Option<f64>, name: &str| {
                x.ok_or_else(|| {
                    invalid(
                        &format!("Swarm: {name}"),
                        "model=\"unicycle\" needs it (a float > 0)",
                    )
                })
            };
            Ok(Model::Unicycle {
                look_ahead: need(look_ahead, "look_ahead")?,
                wheel_base: need(wheel_base, "wheel_base")?,
                max_wheel_speed,
            })
        }
        other => Err(invalid(
            "Swarm: model",
            format!("unknown model {other:?}: expected \"holonomic\" or \"unicycle\""),
        )),
    }
}

/// The mode named `parked` ([`Parked::name`]).
fn parked_from(parked: &str) -> PyResult<Parked> {
    parked
        .parse()
        .map_err(|e: UnknownName| invalid("Swarm: parked", e.given(parked)))
}

/// The static obstacles' shapes, from a sequence of `nsb.Obstacle`; an
/// outline longer than the swarm's capacity goes in as polylines (the same
/// distance outside: see `Shape::pieces`).
fn obstacle_shapes(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<nsb_core::task::Shape<f64, 2>>> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(Vec::new());
    };
    let expected = "a sequence of nsb.Obstacle";
    let iter = obj
        .try_iter()
        .map_err(|_| wrong_type("obstacles", expected, obj))?;
    let mut shapes = Vec::new();
    for (i, item) in iter.enumerate() {
        let item = item?;
        let o = item
            .cast::<PyObstacle>()
            .map_err(|_| wrong_type(&format!("obstacles[{i}]"), "an nsb.Obstacle", &item))?;
        shapes.extend(o.get().inner.shape().pieces());
    }
    Ok(shapes)
}

/// The report as a new dict (see `Swarm.run`).
fn report_dict<'py>(py: Python<'py>, r: &Report) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("robots", r.robots)?;
    d.set_item("steps", r.steps)?;
    d.set_item("reached", r.reached)?;
    d.set_item("stuck", r.stuck)?;
    d.set_item("timed_out", r.timed_out)?;
    d.set_item("diverged", r.diverged)?;
    d.set_item("running", r.running)?;
    d.set_item("not_arrived", r.not_arrived())?;
    d.set_item("makespan", r.makespan)?;
    let c = &r.contacts;
    d.set_item("contacts_now", c.pairs_now)?;
    d.set_item("contact_pair_steps", c.pair_steps)?;
    d.set_item("most_contacts", c.most_pairs)?;
    d.set_item("robots_touched", c.robots_touched)?;
    match c.closest {
        Some(p) => {
            let closest = PyDict::new(py);
            closest.set_item("distance", p.distance)?;
            closest.set_item("gap", p.gap)?;
            closest.set_item("robots", p.robots)?;
            closest.set_item("step", p.step)?;
            d.set_item("closest", closest)?;
        }
        None => d.set_item("closest", py.None())?,
    }
    Ok(d)
}

/// A read-only `(n, 2)` float64 array, a copy of `flat` (two per robot).
fn copy_pairs<'py>(py: Python<'py>, flat: &[f64]) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let a = PyArray1::from_slice(py, flat).reshape([flat.len() / 2, 2])?;
    a.call_method1("setflags", (false,))?;
    Ok(a)
}

/// The pool for `threads` (checked, ≥ 1), and the count. One thread steps on
/// the caller's (see `Swarm::set_serial`): a pool of one would hand every
/// step over to its thread and back.
fn pool_for(threads: Option<i64>) -> PyResult<(Option<Arc<rayon::ThreadPool>>, Option<usize>)> {
    let threads = threads.map(|t| count(t, "threads", 1)).transpose()?;
    let pool = match threads {
        None | Some(1) => None,
        Some(t) => Some(Arc::new(
            rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build()
                .map_err(|e| invalid("Swarm: threads", e))?,
        )),
    };
    Ok((pool, threads))
}

/// A swarm: `n` planar robots, each running its own NSB stack (keep-apart
/// from its nearest neighbours and the static obstacles, then its goal),
/// stepped together by the Rust engine with the GIL released. Neighbours
/// come from a uniform grid; robots step in parallel with the same bits for
/// any number of threads. Distances are gaps (0 is contact).
///
/// Every keyword left at None takes the engine's default, named below (from
/// `dt`, the largest max speed `V` and the radii).
///
/// Args:
///     starts: Start positions, an array-like of shape (n, 2).
///     goals: Goal positions, shape (n, 2).
///     radius: Each robot's radius (> 0): a float, or shape (n,).
///     max_speed: Each robot's max speed (> 0): a float, or shape (n,).
///     dt: The time step, s (> 0).
///     scheme: How each robot combines its tasks: "nsb" (default),
///         "nsb-strict", "lcs" or "msc".
///     neighbours: K, the most neighbours a robot keeps apart from (its
///         nearest by gap, at most 11). None: 10.
///     clearance: d, the gap kept from neighbours and obstacles. None: 3 V dt.
///     detection: thr, the gap within which a neighbour or an obstacle gets
///         a task. None: d + 3 V dt.
///     activation: The keep-apart rule: "damper" (default: a robot outside
///         d stays outside), "geometric" (the paper's), "hysteresis", ...
///     band: The band of the "hysteresis" and "smooth" rules.
///     gain: λ of the keep-apart tasks. None: 1/dt (at most that for "damper").
///     escape: The tangential escape speed as a fraction of max speed;
///         0 turns it off. None: 0.25.
///     obstacle_escape: The same for the tasks that keep apart from static
///         obstacles; 0 turns it off. None: escape. A larger one takes a
///         robot farther along a long face before the goal's pull back
///         balances it (1: past faces seen at up to 30° from the goal).
///     reciprocal: Whether two running robots each take half of their
///         avoidance. None: True.
///     inequalities: Whether the keep-apart level is enforced as
///         half-planes after the NSB step (damper only). None: True.
///     goal_gain: Λ of the goal task. None: 1/dt.
///     parked: What a robot does once it has arrived: "yield" (default: it
///         keeps stepping its stack, gives way to a neighbour that presses
///         it and returns to its goal; pushed out of its goal tolerance it
///         is "running" again until it is back) or "hold" (it stops for
///         good, an obstacle the others avoid). `command` (a simulator
///         driving the swarm) always holds the robots it says do not run.
///     goal_tolerance: Distance within which a robot has arrived (and
///         yields or holds there, see parked). None: one step of travel,
///         max_speed·dt (at least twice a unicycle's look-ahead).
///     speed_limit: Whether each command is saturated at the robot's max
///         speed. None: True.
///     stall_window: The stall detector's window in steps: a robot on its
///         way that moves less than stall_distance over it, farther than
///         stall_distance from its goal at its end, is "stuck" and stops.
///         None: no detector.
///     stall_distance: Movement below which a robot is stuck over the
///         window. None: its radius.
///     jitter: Deterministic spread of cruising speeds in [0, 1] (breaks the
///         circle swap's symmetry). None: 0.3.
///     jitter_keys: The key each robot's jitter hashes, one non-negative
///         int per robot. None: its index. Tiled copies of one layout give
///         each robot its index within its copy, so all copies get the
///         same spread of speeds.
///     obstacles: Static obstacles, a sequence of `nsb.Obstacle`: only their
///         shapes are used (the swarm's clearance and detection apply).
///     model: "holonomic" (default) or "unicycle" (differential drive,
///         driven through the point look_ahead ahead of its axle).
///     look_ahead: The unicycle's look-ahead b (> 0).
///     wheel_base: The unicycle's wheel base L (> 0).
///     max_wheel_speed: Each wheel's largest speed. None: max_speed.
///     threads: Threads to step with (≥ 1). None: rayon's global pool (one
///         per core). Results are identical for any number.
///
/// Raises:
///     NsbError: A value out of range, naming the argument and, for
///         per-robot values, the robot (`radius[3]`).
#[pyclass(name = "Swarm", module = "nsb")]
pub struct PySwarm {
    inner: Swarm,
    pool: Option<Arc<rayon::ThreadPool>>,
    threads: Option<usize>,
}

impl PySwarm {
    /// Steps once in this swarm's thread pool (or the global one).
    fn step_inner(&mut self) -> bool {
        let swarm = &mut self.inner;
        match &self.pool {
            Some(pool) => pool.install(|| swarm.step()),
            // One hand-off to the global pool for the step, not one for
            // each of its forks (see `Swarm::on_workers`).
            None => swarm.on_workers(Swarm::step),
        }
    }
}

#[pymethods]
impl PySwarm {
    #[new]
    #[pyo3(signature = (
        starts, goals, *, radius, max_speed, dt, scheme = "nsb", neighbours = None,
        clearance = None, detection = None, activation = "damper", band = None, gain = None,
        escape = None, obstacle_escape = None, reciprocal = None, inequalities = None, goal_gain = None,
        parked = "yield", goal_tolerance = None, speed_limit = None, stall_window = None, stall_distance = None,
        jitter = None, jitter_keys = None, obstacles = None, model = "holonomic", look_ahead = None,
        wheel_base = None, max_wheel_speed = None, threads = None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        starts: &Bound<'_, PyAny>,
        goals: &Bound<'_, PyAny>,
        radius: &Bound<'_, PyAny>,
        max_speed: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = real)] dt: f64,
        scheme: &str,
        neighbours: Option<i64>,
        #[pyo3(from_py_with = optional_real)] clearance: Option<f64>,
        #[pyo3(from_py_with = optional_real)] detection: Option<f64>,
        activation: &str,
        #[pyo3(from_py_with = optional_real)] band: Option<f64>,
        #[pyo3(from_py_with = optional_real)] gain: Option<f64>,
        #[pyo3(from_py_with = optional_real)] escape: Option<f64>,
        #[pyo3(from_py_with = optional_real)] obstacle_escape: Option<f64>,
        reciprocal: Option<bool>,
        inequalities: Option<bool>,
        #[pyo3(from_py_with = optional_real)] goal_gain: Option<f64>,
        parked: &str,
        #[pyo3(from_py_with = optional_real)] goal_tolerance: Option<f64>,
        speed_limit: Option<bool>,
        stall_window: Option<i64>,
        #[pyo3(from_py_with = optional_real)] stall_distance: Option<f64>,
        #[pyo3(from_py_with = optional_real)] jitter: Option<f64>,
        jitter_keys: Option<Vec<u64>>,
        obstacles: Option<&Bound<'_, PyAny>>,
        model: &str,
        #[pyo3(from_py_with = optional_real)] look_ahead: Option<f64>,
        #[pyo3(from_py_with = optional_real)] wheel_base: Option<f64>,
        #[pyo3(from_py_with = optional_real)] max_wheel_speed: Option<f64>,
        threads: Option<i64>,
    ) -> PyResult<Self> {
        let starts = rows(starts, "starts")?;
        let goals = rows(goals, "goals")?;
        let radius = Values::read(radius, "radius")?;
        let max_speed = Values::read(max_speed, "max_speed")?;
        let defaults = SwarmOptions::default();
        let mut options = SwarmOptions {
            scheme: scheme_from(scheme)?,
            rule: rule_from("Swarm", activation, band)?,
            clearance,
            detection,
            gain,
            goal_gain,
            parked: parked_from(parked)?,
            goal_tolerance,
            stall_distance,
            obstacles: obstacle_shapes(obstacles)?,
            model: model_from(model, look_ahead, wheel_base, max_wheel_speed)?,
            ..defaults.clone()
        };
        if let Some(k) = neighbours {
            options.neighbours = count(k, "neighbours", 0)?;
        }
        if let Some(e) = escape {
            options.escape = (e != 0.0).then_some(e);
        }
        options.obstacle_escape = match obstacle_escape {
            Some(e) => (e != 0.0).then_some(e),
            None => options.escape,
        };
        options.reciprocal = reciprocal.unwrap_or(defaults.reciprocal);
        options.inequalities = inequalities.unwrap_or(defaults.inequalities);
        options.speed_limit = speed_limit.unwrap_or(defaults.speed_limit);
        if let Some(w) = stall_window {
            options.stall_window = Some(count(w, "stall_window", 1)?);
        }
        options.jitter = jitter.unwrap_or(defaults.jitter);
        options.jitter_keys = jitter_keys;
        let (pool, threads) = pool_for(threads)?;
        let inner = py
            .detach(|| {
                Swarm::new(
                    &starts,
                    &goals,
                    radius.per_robot(),
                    max_speed.per_robot(),
                    dt,
                    options,
                )
            })
            .map_err(swarm_err)?;
        let mut inner = inner;
        inner.set_serial(threads == Some(1));
        Ok(Self {
            inner,
            pool,
            threads,
        })
    }

    /// One step for every robot on its way and every parked one that yields,
    /// with the GIL released: each computes its command from the state at
    /// step k, then all move.
    ///
    /// Returns:
    ///     Whether any robot was still on its way (False: nothing moved).
    fn step(&mut self, py: Python<'_>) -> bool {
        py.detach(|| self.step_inner())
    }

    /// Steps until no robot is running or `max_steps` more steps are taken,
    /// with the GIL released; the robots still running then are timed out
    /// (a run ends once).
    ///
    /// Args:
    ///     max_steps: The most steps to take (≥ 0).
    ///
    /// Returns:
    ///     The report, a dict: robots, steps, reached, stuck, timed_out,
    ///     diverged, running, not_arrived, makespan (the step at which the
    ///     last robot arrived, or None), contacts_now, contact_pair_steps
    ///     (pairs in contact summed over every state), most_contacts,
    ///     robots_touched, closest (None, or a dict distance, gap, robots,
    ///     step: the closest pair among those that came within the clearance).
    fn run<'py>(&mut self, py: Python<'py>, max_steps: i64) -> PyResult<Bound<'py, PyDict>> {
        let max_steps = count(max_steps, "max_steps", 0)?;
        let report = py.detach(|| {
            let swarm = &mut self.inner;
            match &self.pool {
                Some(pool) => pool.install(|| swarm.run(max_steps)),
                None => swarm.run(max_steps),
            }
        });
        report_dict(py, &report)
    }

    /// The report so far, the dict `run` returns (without ending the run).
    #[getter]
    fn report<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        report_dict(py, &self.inner.report())
    }

    /// Moves robot `i`'s goal; its tasks keep their state.
    ///
    /// Args:
    ///     i: The robot's index.
    ///     goal: The new goal, an array-like of shape (2,).
    fn set_goal(&mut self, i: i64, goal: &Bound<'_, PyAny>) -> PyResult<()> {
        let i = count(i, "robot", 0)?;
        let g = crate::convert::point(goal, "goal")?;
        self.inner.set_goal(i, [g.x, g.y]).map_err(swarm_err)
    }

    /// One step driven by an external simulator, which owns the states:
    /// the robots take the states given, every running robot's controller
    /// steps once from them (its tasks keep their state between calls), and
    /// the commands come back. With the GIL released.
    ///
    /// Args:
    ///     positions: The centre of each robot's disc (a unicycle's axle),
    ///         shape (n, 2).
    ///     headings: Each robot's heading, rad, shape (n,): needed for
    ///         model="unicycle".
    ///     velocities: The world velocity of each robot's controlled point
    ///         (a unicycle's look-ahead point), shape (n, 2), fed forward to
    ///         its neighbours. None: the velocity last commanded.
    ///     active: Whether each robot still runs, a sequence of n bools. One
    ///         that does not (arrived, or not driven by this swarm: a moving
    ///         obstacle) gets a zero command and is kept apart from in full.
    ///         None: all run.
    ///
    /// Returns:
    ///     A float64 array of shape (n, 2): each holonomic robot's world
    ///     velocity; each unicycle's (v, ω), the look-ahead model's continuous-time
    ///     inverse (within the wheel limit; apply your own limits to v and
    ///     ω apart: scaling both at the turn limit stalls sideways motion).
    #[pyo3(signature = (positions, headings = None, velocities = None, active = None))]
    fn command<'py>(
        &mut self,
        py: Python<'py>,
        positions: &Bound<'py, PyAny>,
        headings: Option<&Bound<'py, PyAny>>,
        velocities: Option<&Bound<'py, PyAny>>,
        active: Option<Vec<bool>>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let positions = rows(positions, "positions")?;
        let velocities = velocities
            .filter(|v| !v.is_none())
            .map(|v| rows(v, "velocities"))
            .transpose()?;
        let headings = match headings.filter(|h| !h.is_none()) {
            None => None,
            Some(h) => match Values::read(h, "headings")? {
                Values::Each(v) => Some(v),
                Values::All(_) => {
                    return Err(invalid("Swarm.command: headings", "expected shape (n,)"));
                }
            },
        };
        let sensed = nsb_swarm::Sensed {
            positions: &positions,
            headings: headings.as_deref(),
            velocities: velocities.as_deref(),
            active: active.as_deref(),
        };
        let unicycle = self.inner.unicycle_look_ahead().is_some();
        let commands = py
            .detach(|| {
                let swarm = &mut self.inner;
                match &self.pool {
                    Some(pool) => pool.install(|| swarm.command(&sensed)),
                    None => swarm.command(&sensed),
                }
            })
            .map_err(swarm_err)?;
        let flat: Vec<f64> = commands
            .iter()
            .flat_map(|c| {
                if unicycle {
                    [c.forward, c.turn_rate]
                } else {
                    c.velocity
                }
            })
            .collect();
        PyArray1::from_vec(py, flat).reshape([commands.len(), 2])
    }

    /// Moves static obstacle `i` to a new shape: from the next step every
    /// robot keeps apart from it there, and the tasks that follow it keep
    /// their state. Its velocity is not fed forward (a moving disc whose
    /// velocity is known is better a robot that does not run, see
    /// `command`'s `active`).
    ///
    /// Args:
    ///     i: The obstacle's index in the engine's list: an `nsb.Obstacle`
    ///         given to the constructor in several pieces (a polygon or
    ///         polyline of more than 8 vertices, see `pieces`) takes that many
    ///         consecutive indices; pass the first, and a shape of as many pieces.
    ///     obstacle: An `nsb.Obstacle`: only its shape is used.
    fn move_obstacle(&mut self, i: i64, obstacle: &Bound<'_, PyObstacle>) -> PyResult<()> {
        let i = count(i, "obstacle", 0)?;
        for (k, piece) in obstacle.get().inner.shape().pieces().enumerate() {
            self.inner.move_obstacle(i + k, piece).map_err(swarm_err)?;
        }
        Ok(())
    }

    /// How many of the engine's obstacles an `nsb.Obstacle` becomes (a
    /// polygon or polyline of more than 8 vertices is cut into pieces, each
    /// its own keep-apart task): the indices it takes in `move_obstacle`.
    #[staticmethod]
    fn pieces(obstacle: &Bound<'_, PyObstacle>) -> usize {
        let pieces: Vec<nsb_core::task::Shape<f64, 2>> =
            obstacle.get().inner.shape().pieces().collect();
        pieces.len()
    }

    /// The gaps a swarm keeps, as its constructor derives them: `clearance`,
    /// else 3 V Δt; `detection`, else clearance + 3 V Δt (V the fastest
    /// robot's max speed). A host that wants a wider detection gap builds it
    /// on this clearance rather than restating the default.
    ///
    /// Args:
    ///     dt: The time step, s (positive).
    ///     max_speed: The fastest robot's max speed (not negative).
    ///     clearance: d, or None for the default.
    ///     detection: thr, or None for the default.
    ///
    /// Returns:
    ///     (clearance, detection).
    ///
    /// Raises:
    ///     ValueError: an argument not finite, dt not positive, or another negative.
    #[staticmethod]
    #[pyo3(signature = (dt, max_speed, clearance = None, detection = None))]
    fn gaps(
        #[pyo3(from_py_with = real)] dt: f64,
        #[pyo3(from_py_with = real)] max_speed: f64,
        #[pyo3(from_py_with = optional_real)] clearance: Option<f64>,
        #[pyo3(from_py_with = optional_real)] detection: Option<f64>,
    ) -> PyResult<(f64, f64)> {
        // (name, value, whether 0 is refused too)
        let checked = [
            ("dt", Some(dt), true),
            ("max_speed", Some(max_speed), false),
            ("clearance", clearance, false),
            ("detection", detection, false),
        ];
        for (name, value, positive) in checked {
            if let Some(x) = value
                && !(x.is_finite() && (x > 0.0 || (x == 0.0 && !positive)))
            {
                let need = if positive { "positive" } else { "not negative" };
                return Err(invalid(
                    &format!("Swarm.gaps: {name}"),
                    format!("{x} must be finite and {need}"),
                ));
            }
        }
        let options = SwarmOptions {
            clearance,
            detection,
            ..SwarmOptions::default()
        };
        Ok(options.gaps(dt, &[max_speed]))
    }

    /// The controlled points (a unicycle's look-ahead point), a read-only
    /// float64 copy of shape (n, 2): it does not change as the swarm steps.
    #[getter]
    fn positions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        copy_pairs(py, self.inner.positions_flat())
    }

    /// The velocities of the latest step, a read-only float64 copy of shape (n, 2).
    #[getter]
    fn velocities<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        copy_pairs(py, self.inner.velocities_flat())
    }

    /// The goals, a read-only float64 copy of shape (n, 2).
    #[getter]
    fn goals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let flat: Vec<f64> = self.inner.goals().iter().flatten().copied().collect();
        copy_pairs(py, &flat)
    }

    /// Each robot's radius, a float64 array of shape (n,).
    #[getter]
    fn radii<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.radii())
    }

    /// Each robot's outcome: "running", "reached", "stuck", "timed_out" or
    /// "diverged", a new list.
    #[getter]
    fn outcomes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(py, self.inner.outcomes().iter().map(|o| o.name()))
    }

    /// Steps taken so far.
    #[getter]
    fn steps(&self) -> usize {
        self.inner.steps()
    }

    /// The time step, s.
    #[getter]
    fn dt(&self) -> f64 {
        self.inner.dt()
    }

    /// The threads given to the constructor, or None (rayon's global pool).
    #[getter]
    fn threads(&self) -> Option<usize> {
        self.threads
    }

    /// The number of robots.
    fn __len__(&self) -> usize {
        self.inner.len()
    }

    fn __repr__(&self) -> String {
        format!(
            "Swarm(<{} robots>, steps={})",
            self.inner.len(),
            self.inner.steps()
        )
    }

    // ---- Swarm scenarios (`nsb.SwarmScenario`): one contiguous block. ----

    /// The swarm a swarm scenario file describes, at its start, exactly as
    /// `nsb run` builds it: `from_scenario(s, scheme).run(s.max_steps)` is
    /// the run whose results `nsb run` writes, bit for bit.
    ///
    /// Args:
    ///     scenario: An `nsb.SwarmScenario`, or the path of its file.
    ///     scheme: "nsb", "nsb-strict", "lcs" or "msc"; None: the scheme
    ///         the file lists, if it lists exactly one.
    ///     threads: Threads to step with (≥ 1); None: rayon's global pool.
    ///
    /// Raises:
    ///     ScenarioError: The file is not a valid swarm scenario.
    ///     NsbError: No scheme given and the file lists several.
    #[staticmethod]
    #[pyo3(signature = (scenario, scheme = None, threads = None))]
    fn from_scenario(
        py: Python<'_>,
        scenario: &Bound<'_, PyAny>,
        scheme: Option<&str>,
        threads: Option<i64>,
    ) -> PyResult<Self> {
        let read;
        let s = match scenario.cast::<PySwarmScenario>() {
            Ok(s) => &s.get().inner,
            Err(_) => {
                let path: std::path::PathBuf = scenario.extract().map_err(|_| {
                    wrong_type("scenario", "an nsb.SwarmScenario or a path", scenario)
                })?;
                read = PySwarmScenario::read(py, path)?;
                &read.inner
            }
        };
        let scheme = match (scheme, s.schemes()) {
            (Some(name), _) => scheme_from(name)?,
            (None, [only]) => *only,
            (None, listed) => {
                let names: Vec<&str> = listed.iter().map(|k| k.name()).collect();
                return Err(invalid(
                    "Swarm.from_scenario: scheme",
                    format!(
                        "the scenario lists {} schemes ({}); name the one to run",
                        names.len(),
                        names.join(", ")
                    ),
                ));
            }
        };
        let (pool, threads) = pool_for(threads)?;
        let mut inner = py.detach(|| s.swarm(scheme));
        inner.set_serial(threads == Some(1));
        Ok(Self {
            inner,
            pool,
            threads,
        })
    }
}
