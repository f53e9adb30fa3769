//! `nsb.Goal` and `nsb.Obstacle`: the built-in tasks as immutable Python
//! values, each with the scheme settings (MSC weight, LCS dead-band) it
//! carries into a controller.

use nsb_core::Tuning;
use nsb_core::activation::{ReferenceVelocity, Rule};
use nsb_core::nalgebra::Vector2;
use nsb_core::task::{Builtin, Goal, Obstacle};
use numpy::PyArray1;
use pyo3::prelude::*;

use crate::convert::{optional_point, point, vector};
use crate::error::{core, invalid, wrong_type};

/// The rule names, as in scenario files.
const RULES: &str = "\"always\", \"inside\", \"geometric\", \"hysteresis\", \"smooth\"";

/// Builds an activation rule from its name and optional band.
fn rule_from(name: &str, band: Option<f64>) -> PyResult<Rule<f64>> {
    let need_band = |make: fn(f64) -> Result<Rule<f64>, nsb_core::Error>| match band {
        Some(b) => make(b).map_err(|e| core("Obstacle", e)),
        None => Err(invalid(
            "Obstacle",
            format!("activation {name:?} needs a `band` (how far beyond `d` it reaches, > 0)"),
        )),
    };
    let no_band = |rule: Rule<f64>| match band {
        None => Ok(rule),
        Some(_) => Err(invalid(
            "Obstacle",
            format!("activation {name:?} takes no `band`; only \"hysteresis\" and \"smooth\" do"),
        )),
    };
    match name {
        "always" => no_band(Rule::Always),
        "inside" => no_band(Rule::Inside),
        "geometric" => no_band(Rule::Geometric),
        "hysteresis" => need_band(Rule::hysteresis),
        "smooth" => need_band(Rule::smooth),
        _ => Err(invalid(
            "Obstacle",
            format!("unknown activation rule {name:?}: expected one of {RULES}"),
        )),
    }
}

/// The name and band of a rule.
pub fn rule_parts(rule: &Rule<f64>) -> (&'static str, Option<f64>) {
    match *rule {
        Rule::Always => ("always", None),
        Rule::Inside => ("inside", None),
        Rule::Geometric => ("geometric", None),
        Rule::Hysteresis { band } => ("hysteresis", Some(band)),
        Rule::Smooth { band } => ("smooth", Some(band)),
    }
}

fn reference_from(name: &str) -> PyResult<ReferenceVelocity> {
    match name {
        "lower_priority" => Ok(ReferenceVelocity::LowerPriority),
        "previous" => Ok(ReferenceVelocity::Previous),
        _ => Err(invalid(
            "Obstacle",
            format!("unknown reference {name:?}: expected \"lower_priority\" or \"previous\""),
        )),
    }
}

fn reference_name(r: ReferenceVelocity) -> &'static str {
    match r {
        ReferenceVelocity::LowerPriority => "lower_priority",
        ReferenceVelocity::Previous => "previous",
    }
}

/// Move to a goal, eq. (19)–(22): `v = ṗ_g + Λ (p_g − p)`, saturated at `max_speed`.
///
/// Its null-space projector is zero, so under NSB nothing ranked below it
/// survives: put it last.
///
/// Args:
///     target: The goal position `p_g`, shape (2,).
///     gain: The CLIK gain λ of `Λ = λI` (> 0; the paper's Λ2 = I is 1).
///     max_speed: Saturation of the task velocity (> 0), or None for none.
///     velocity: Feed-forward `ṗ_g` of a moving goal, shape (2,), default zero.
///     weight: MSC weight (≥ 0).
///     dead_band: LCS dead-band (≥ 0): below this speed the output counts as null.
#[pyclass(name = "Goal", module = "nsb", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyGoal {
    pub(crate) inner: Goal<f64, 2>,
    pub(crate) tuning: Tuning<f64>,
}

#[pymethods]
impl PyGoal {
    #[new]
    #[pyo3(signature = (target, gain = 1.0, *, max_speed = None, velocity = None, weight = 1.0, dead_band = 0.0))]
    fn new(
        target: &Bound<'_, PyAny>,
        gain: f64,
        max_speed: Option<f64>,
        velocity: Option<&Bound<'_, PyAny>>,
        weight: f64,
        dead_band: f64,
    ) -> PyResult<Self> {
        let target = point(target, "Goal: target")?;
        let velocity = optional_point(velocity, "Goal: velocity")?.unwrap_or_else(Vector2::zeros);
        let mut inner = Goal::new(target, gain).map_err(|e| core("Goal", e))?;
        if let Some(m) = max_speed {
            inner = inner.with_max_speed(m).map_err(|e| core("Goal", e))?;
        }
        inner = inner
            .with_target_velocity(velocity)
            .map_err(|e| core("Goal", e))?;
        let tuning = Tuning::new(weight, dead_band).map_err(|e| core("Goal", e))?;
        Ok(Self { inner, tuning })
    }

    /// The goal position `p_g`, shape (2,).
    #[getter]
    fn target<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &self.inner.target())
    }

    /// The CLIK gain λ.
    #[getter]
    fn gain(&self) -> f64 {
        self.inner.gain()
    }

    /// The saturation speed, or None.
    #[getter]
    fn max_speed(&self) -> Option<f64> {
        self.inner.max_speed()
    }

    /// The feed-forward goal velocity `ṗ_g`, shape (2,).
    #[getter]
    fn velocity<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &self.inner.target_velocity())
    }

    /// The MSC weight.
    #[getter]
    fn weight(&self) -> f64 {
        self.tuning.weight()
    }

    /// The LCS dead-band.
    #[getter]
    fn dead_band(&self) -> f64 {
        self.tuning.dead_band()
    }

    fn __repr__(&self) -> String {
        let t = self.inner.target();
        let mut s = format!("Goal(({}, {}), gain={}", t.x, t.y, self.inner.gain());
        if let Some(m) = self.inner.max_speed() {
            s += &format!(", max_speed={m}");
        }
        let v = self.inner.target_velocity();
        if v != Vector2::zeros() {
            s += &format!(", velocity=({}, {})", v.x, v.y);
        }
        s + &tuning_repr(&self.tuning) + ")"
    }
}

fn tuning_repr(t: &Tuning<f64>) -> String {
    let mut s = String::new();
    if t.weight() != 1.0 {
        s += &format!(", weight={}", t.weight());
    }
    if t.dead_band() != 0.0 {
        s += &format!(", dead_band={}", t.dead_band());
    }
    s
}

/// Keep a clearance `d` from a point or circular obstacle, eq. (10)–(15):
/// `v1 = r̂ λ1 (d − σ1)`, projector `N1 = I − r̂ r̂ᵀ`.
///
/// `d` and `thr` are measured from the obstacle's surface (its centre when
/// `radius` is 0, the paper's point obstacle).
///
/// Args:
///     centre: The obstacle centre `p_o`, shape (2,).
///     d: The desired (minimum) clearance (> 0), eq. (11).
///     thr: The detection distance (> d), eq. (16).
///     radius: The obstacle radius (≥ 0).
///     gain: The CLIK gain λ1 (> 0; the paper uses 10).
///     activation: The activation rule, when the task is active:
///         "geometric" (eq. 16, the paper's), "always", "inside",
///         "hysteresis" or "smooth" (the names of scenario files).
///     band: The band beyond `d` of the "hysteresis" and "smooth" rules (> 0).
///     reference: The velocity `v_d` of the geometric test (eq. 17):
///         "lower_priority" (what the tasks below propose, the paper's) or
///         "previous" (the previous command).
///     velocity: The obstacle's own velocity, fed forward (eq. 4), shape (2,).
///     weight: MSC weight (≥ 0).
///     dead_band: LCS dead-band (≥ 0): below this speed the output counts as null.
#[pyclass(name = "Obstacle", module = "nsb", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyObstacle {
    pub(crate) inner: Obstacle<f64, 2>,
    pub(crate) tuning: Tuning<f64>,
}

#[pymethods]
impl PyObstacle {
    #[new]
    #[pyo3(signature = (centre, d, thr, *, radius = 0.0, gain = 1.0, activation = "geometric", band = None, reference = "lower_priority", velocity = None, weight = 1.0, dead_band = 0.0))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        centre: &Bound<'_, PyAny>,
        d: f64,
        thr: f64,
        radius: f64,
        gain: f64,
        activation: &str,
        band: Option<f64>,
        reference: &str,
        velocity: Option<&Bound<'_, PyAny>>,
        weight: f64,
        dead_band: f64,
    ) -> PyResult<Self> {
        let centre = point(centre, "Obstacle: centre")?;
        let velocity =
            optional_point(velocity, "Obstacle: velocity")?.unwrap_or_else(Vector2::zeros);
        let rule = rule_from(activation, band)?;
        let reference = reference_from(reference)?;
        let inner = Obstacle::circle(centre, radius, d, thr)
            .and_then(|o| o.with_gain(gain))
            .and_then(|o| o.with_velocity(velocity))
            .map_err(|e| core("Obstacle", e))?
            .with_rule(rule)
            .with_reference(reference);
        let tuning = Tuning::new(weight, dead_band).map_err(|e| core("Obstacle", e))?;
        Ok(Self { inner, tuning })
    }

    /// The obstacle centre `p_o`, shape (2,).
    #[getter]
    fn centre<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &self.inner.centre())
    }

    /// The desired clearance `d`.
    #[getter]
    fn d(&self) -> f64 {
        self.inner.desired()
    }

    /// The detection distance `thr`.
    #[getter]
    fn thr(&self) -> f64 {
        self.inner.detection()
    }

    /// The obstacle radius.
    #[getter]
    fn radius(&self) -> f64 {
        self.inner.radius()
    }

    /// The CLIK gain λ1.
    #[getter]
    fn gain(&self) -> f64 {
        self.inner.gain()
    }

    /// The activation rule's name.
    #[getter]
    fn activation(&self) -> &'static str {
        rule_parts(&self.inner.rule()).0
    }

    /// The band of the "hysteresis" and "smooth" rules, else None.
    #[getter]
    fn band(&self) -> Option<f64> {
        rule_parts(&self.inner.rule()).1
    }

    /// The reference velocity of the geometric test: "lower_priority" or "previous".
    #[getter]
    fn reference(&self) -> &'static str {
        reference_name(self.inner.reference())
    }

    /// The obstacle's own velocity, shape (2,).
    #[getter]
    fn velocity<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &self.inner.velocity())
    }

    /// The MSC weight.
    #[getter]
    fn weight(&self) -> f64 {
        self.tuning.weight()
    }

    /// The LCS dead-band.
    #[getter]
    fn dead_band(&self) -> f64 {
        self.tuning.dead_band()
    }

    fn __repr__(&self) -> String {
        let o = &self.inner;
        let c = o.centre();
        let mut s = format!(
            "Obstacle(({}, {}), d={}, thr={}",
            c.x,
            c.y,
            o.desired(),
            o.detection()
        );
        if o.radius() != 0.0 {
            s += &format!(", radius={}", o.radius());
        }
        s += &format!(", gain={}", o.gain());
        let (rule, band) = rule_parts(&o.rule());
        s += &format!(", activation={rule:?}");
        if let Some(b) = band {
            s += &format!(", band={b}");
        }
        if o.reference() != ReferenceVelocity::LowerPriority {
            s += &format!(", reference={:?}", reference_name(o.reference()));
        }
        let v = o.velocity();
        if v != Vector2::zeros() {
            s += &format!(", velocity=({}, {})", v.x, v.y);
        }
        s + &tuning_repr(&self.tuning) + ")"
    }
}

/// Reads one task given to `Controller(tasks=...)`: a Goal or an Obstacle.
pub fn extract_task(
    obj: &Bound<'_, PyAny>,
    index: usize,
) -> PyResult<(Builtin<f64, 2>, Tuning<f64>)> {
    if let Ok(g) = obj.cast::<PyGoal>() {
        let g = g.get();
        return Ok((g.inner.into(), g.tuning));
    }
    if let Ok(o) = obj.cast::<PyObstacle>() {
        let o = o.get();
        return Ok((o.inner.into(), o.tuning));
    }
    Err(wrong_type(
        &format!("tasks[{index}]"),
        "nsb.Goal or nsb.Obstacle",
        obj,
    ))
}

/// The Python value of a task held by a controller.
pub fn task_object(
    py: Python<'_>,
    task: &Builtin<f64, 2>,
    tuning: Tuning<f64>,
) -> PyResult<Py<PyAny>> {
    Ok(match task {
        Builtin::Goal(g) => Py::new(py, PyGoal { inner: *g, tuning })?.into_any(),
        Builtin::Obstacle(o) => Py::new(py, PyObstacle { inner: *o, tuning })?.into_any(),
        _ => py.None(),
    })
}
