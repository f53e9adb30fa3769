//! `nsb.Goal`, `nsb.Obstacle` and `nsb.WallFollow`: the built-in tasks as
//! immutable Python values, each with the scheme settings (MSC weight, LCS
//! dead-band) it carries into a controller.

use nsb_core::activation::{ReferenceVelocity, Rule, RuleKind};
use nsb_core::error::UnknownName;
use nsb_core::nalgebra::Vector2;
use nsb_core::scan::{Scan, ScanPoint};
use nsb_core::task::{
    Builtin, Escape, Goal, Obstacle, OutlineError, Polygon, Polyline, Shape, ShapeKind, WallFollow,
};
use nsb_core::{Tuning, defaults};
use nsb_scenario::outline::outline;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyDictMethods};

use crate::convert::{optional_point, optional_real, point, real, vector};
use crate::error::{core, invalid, wrong_type};

/// The activation rule named `name`, with `band` for the rules that take
/// one; `context` is the Python constructor that got them.
pub(crate) fn rule_from(context: &str, name: &str, band: Option<f64>) -> PyResult<Rule<f64>> {
    let kind: RuleKind = name
        .parse()
        .map_err(|e: UnknownName| invalid(&format!("{context}: activation"), e.given(name)))?;
    kind.rule(band).map_err(|e| core(context, e))
}

fn reference_from(name: &str) -> PyResult<ReferenceVelocity> {
    name.parse()
        .map_err(|e: UnknownName| invalid("Obstacle: reference", e.given(name)))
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
        #[pyo3(from_py_with = real)] gain: f64,
        #[pyo3(from_py_with = optional_real)] max_speed: Option<f64>,
        velocity: Option<&Bound<'_, PyAny>>,
        #[pyo3(from_py_with = real)] weight: f64,
        #[pyo3(from_py_with = real)] dead_band: f64,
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
    if t.weight() != defaults::WEIGHT {
        s += &format!(", weight={}", t.weight());
    }
    if t.dead_band() != defaults::DEAD_BAND {
        s += &format!(", dead_band={}", t.dead_band());
    }
    s
}

/// Keep a clearance `d` from an obstacle, eq. (10)–(15):
/// `v1 = r̂ (λ1 (d − σ1) + r̂·u)`, projector `N1 = I − r̂ r̂ᵀ`, with σ1 the
/// distance to the obstacle's closest point and r̂ the unit vector from it
/// to the robot.
///
/// `Obstacle(centre, d, thr, radius=...)` is a point or circle (the paper's
/// point obstacle when `radius` is 0); `Obstacle.segment(a, b, d, thr)` a
/// wall, `Obstacle.polygon(vertices, d, thr)` any simple polygon (concave
/// too) and `Obstacle.polyline(vertices, d, thr)` an open chain of walls
/// take the same keyword arguments, `radius` inflating each shape (give the
/// robot's own radius, and `d` and `thr` stay clearances between the two
/// surfaces); `Obstacle.from_scan(...)` makes point obstacles from a range
/// scan. `d` and `thr` are measured from the (inflated) surface.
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
///     velocity: The obstacle's own velocity u, shape (2,): fed forward as
///         σ̇_d (eq. 4); `nsb.simulate` and `Controller.advance` move it.
///     escape: A local-minimum remedy, `{"tangential": speed}` (a bias of up
///         to `speed` along the tangent, in the task's null space), or None.
///     weight: MSC weight (≥ 0).
///     dead_band: LCS dead-band (≥ 0): below this speed the output counts as null.
#[pyclass(name = "Obstacle", module = "nsb", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyObstacle {
    pub(crate) inner: nsb_scenario::PlanarObstacle,
    pub(crate) tuning: Tuning<f64>,
}

#[pymethods]
impl PyObstacle {
    #[new]
    #[pyo3(signature = (centre, d, thr, *, radius = 0.0, gain = 1.0, activation = "geometric", band = None, reference = "lower_priority", velocity = None, escape = None, weight = 1.0, dead_band = 0.0))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        centre: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = real)] d: f64,
        #[pyo3(from_py_with = real)] thr: f64,
        #[pyo3(from_py_with = real)] radius: f64,
        #[pyo3(from_py_with = real)] gain: f64,
        activation: &str,
        #[pyo3(from_py_with = optional_real)] band: Option<f64>,
        reference: &str,
        velocity: Option<&Bound<'_, PyAny>>,
        escape: Option<&Bound<'_, PyAny>>,
        #[pyo3(from_py_with = real)] weight: f64,
        #[pyo3(from_py_with = real)] dead_band: f64,
    ) -> PyResult<Self> {
        let centre = point(centre, "Obstacle: centre")?;
        let shape = Shape::new_circle(centre, radius).map_err(|e| core("Obstacle", e))?;
        let common = Common {
            gain,
            activation,
            band,
            reference,
            velocity,
            escape,
            weight,
            dead_band,
        };
        common.build(shape, d, thr)
    }

    /// A wall: the segment from `a` to `b` (distinct points, shape (2,) each),
    /// inflated by `radius` (≥ 0). The keyword arguments are those of `Obstacle`.
    #[staticmethod]
    #[pyo3(signature = (a, b, d, thr, *, radius = 0.0, gain = 1.0, activation = "geometric", band = None, reference = "lower_priority", velocity = None, escape = None, weight = 1.0, dead_band = 0.0))]
    #[allow(clippy::too_many_arguments)]
    fn segment(
        a: &Bound<'_, PyAny>,
        b: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = real)] d: f64,
        #[pyo3(from_py_with = real)] thr: f64,
        #[pyo3(from_py_with = real)] radius: f64,
        #[pyo3(from_py_with = real)] gain: f64,
        activation: &str,
        #[pyo3(from_py_with = optional_real)] band: Option<f64>,
        reference: &str,
        velocity: Option<&Bound<'_, PyAny>>,
        escape: Option<&Bound<'_, PyAny>>,
        #[pyo3(from_py_with = real)] weight: f64,
        #[pyo3(from_py_with = real)] dead_band: f64,
    ) -> PyResult<Self> {
        let a = point(a, "Obstacle.segment: a")?;
        let b = point(b, "Obstacle.segment: b")?;
        let shape = Shape::new_segment(a, b)
            .and_then(|s| s.inflated(radius))
            .map_err(|e| core("Obstacle.segment", e))?;
        let common = Common {
            gain,
            activation,
            band,
            reference,
            velocity,
            escape,
            weight,
            dead_band,
        };
        common.build(shape, d, thr)
    }

    /// A simple polygon, convex or concave, with `vertices` in order around
    /// it (either orientation; no two edges crossing), inflated by `radius`
    /// (≥ 0, e.g. the robot's own radius). `vertices` is one point per row,
    /// shape (k, 2), or per column, shape (2, k) as IR-SIM holds them;
    /// 3 ≤ k ≤ 64; a (2, 2) array is read by rows. The keyword arguments are
    /// those of `Obstacle`.
    #[staticmethod]
    #[pyo3(signature = (vertices, d, thr, *, radius = 0.0, gain = 1.0, activation = "geometric", band = None, reference = "lower_priority", velocity = None, escape = None, weight = 1.0, dead_band = 0.0))]
    #[allow(clippy::too_many_arguments)]
    fn polygon(
        vertices: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = real)] d: f64,
        #[pyo3(from_py_with = real)] thr: f64,
        #[pyo3(from_py_with = real)] radius: f64,
        #[pyo3(from_py_with = real)] gain: f64,
        activation: &str,
        #[pyo3(from_py_with = optional_real)] band: Option<f64>,
        reference: &str,
        velocity: Option<&Bound<'_, PyAny>>,
        escape: Option<&Bound<'_, PyAny>>,
        #[pyo3(from_py_with = real)] weight: f64,
        #[pyo3(from_py_with = real)] dead_band: f64,
    ) -> PyResult<Self> {
        let common = Common {
            gain,
            activation,
            band,
            reference,
            velocity,
            escape,
            weight,
            dead_band,
        };
        let shape = outline_shape(vertices, ShapeKind::Polygon, radius)?;
        common.build(shape, d, thr)
    }

    /// An open chain of walls through `vertices` in order (2 ≤ k ≤ 64 points,
    /// no two consecutive ones equal; it may cross itself), inflated by
    /// `radius` (≥ 0). `vertices` as for `Obstacle.polygon` (IR-SIM's
    /// linestrings are (2, k)). It has no inside. The keyword arguments are
    /// those of `Obstacle`.
    #[staticmethod]
    #[pyo3(signature = (vertices, d, thr, *, radius = 0.0, gain = 1.0, activation = "geometric", band = None, reference = "lower_priority", velocity = None, escape = None, weight = 1.0, dead_band = 0.0))]
    #[allow(clippy::too_many_arguments)]
    fn polyline(
        vertices: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = real)] d: f64,
        #[pyo3(from_py_with = real)] thr: f64,
        #[pyo3(from_py_with = real)] radius: f64,
        #[pyo3(from_py_with = real)] gain: f64,
        activation: &str,
        #[pyo3(from_py_with = optional_real)] band: Option<f64>,
        reference: &str,
        velocity: Option<&Bound<'_, PyAny>>,
        escape: Option<&Bound<'_, PyAny>>,
        #[pyo3(from_py_with = real)] weight: f64,
        #[pyo3(from_py_with = real)] dead_band: f64,
    ) -> PyResult<Self> {
        let common = Common {
            gain,
            activation,
            band,
            reference,
            velocity,
            escape,
            weight,
            dead_band,
        };
        let shape = outline_shape(vertices, ShapeKind::Polyline, radius)?;
        common.build(shape, d, thr)
    }

    /// Point obstacles from a planar range scan (a 2-D lidar), at most `k`:
    /// the nearest return of each cluster of returns, the `k` nearest
    /// clusters, nearest first (the rule of `nsb_core::scan`: returns that
    /// are NaN, infinite, ≤ 0, below `range_min` or at/above `range_max`
    /// are ignored; a new cluster starts where consecutive hit points are
    /// farther apart than `gap` plus the beam spacing on a surface 10° from
    /// grazing). Each point becomes `Obstacle(point, d, thr, radius=radius,
    /// ...)`: give the robot's own radius as `radius`.
    ///
    /// Args:
    ///     ranges: One range per beam, shape (n,).
    ///     angle_min: The first beam's angle in the sensor frame, rad.
    ///     angle_increment: The angle between beams, rad (≠ 0).
    ///     range_max: Returns at or beyond this are no hit (> 0).
    ///     position: The sensor's position, shape (2,).
    ///     heading: The sensor's heading, rad (0: the beams' angles are world angles).
    ///     d, thr: Clearance and detection distance of each obstacle.
    ///     k: The most obstacles returned (≥ 1).
    ///     gap: The distance that separates clusters (> 0); default `d`.
    ///     range_min: Shorter returns are ignored (≥ 0, < range_max).
    ///     radius: Each obstacle's radius (≥ 0).
    ///
    /// Returns:
    ///     A list of `nsb.Obstacle`, nearest first (empty if nothing is in range).
    #[staticmethod]
    #[pyo3(signature = (ranges, angle_min, angle_increment, range_max, position, d, thr, *, heading = 0.0, k = 8, gap = None, range_min = 0.0, radius = 0.0, gain = 1.0, activation = "geometric", band = None, reference = "lower_priority", escape = None, weight = 1.0, dead_band = 0.0))]
    #[allow(clippy::too_many_arguments)]
    fn from_scan(
        ranges: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = real)] angle_min: f64,
        #[pyo3(from_py_with = real)] angle_increment: f64,
        #[pyo3(from_py_with = real)] range_max: f64,
        position: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = real)] d: f64,
        #[pyo3(from_py_with = real)] thr: f64,
        #[pyo3(from_py_with = real)] heading: f64,
        k: usize,
        #[pyo3(from_py_with = optional_real)] gap: Option<f64>,
        #[pyo3(from_py_with = real)] range_min: f64,
        #[pyo3(from_py_with = real)] radius: f64,
        #[pyo3(from_py_with = real)] gain: f64,
        activation: &str,
        #[pyo3(from_py_with = optional_real)] band: Option<f64>,
        reference: &str,
        escape: Option<&Bound<'_, PyAny>>,
        #[pyo3(from_py_with = real)] weight: f64,
        #[pyo3(from_py_with = real)] dead_band: f64,
    ) -> PyResult<Vec<Self>> {
        const WHAT: &str = "Obstacle.from_scan";
        let ranges = scan_ranges(ranges, &format!("{WHAT}: ranges"))?;
        let position = point(position, &format!("{WHAT}: position"))?;
        if k == 0 {
            return Err(invalid(&format!("{WHAT}: k"), "must be at least 1, got 0"));
        }
        let scan = Scan::new(angle_min, angle_increment, &ranges, range_max)
            .and_then(|s| s.with_range_min(range_min))
            .map_err(|e| core(WHAT, e))?;
        let mut out = vec![ScanPoint::default(); k.min(ranges.len().max(1))];
        let found = scan
            .obstacle_points(&position, heading, gap.unwrap_or(d), &mut out)
            .map_err(|e| core(WHAT, e))?;
        found
            .iter()
            .map(|p| {
                let common = Common {
                    gain,
                    activation,
                    band,
                    reference,
                    velocity: None,
                    escape,
                    weight,
                    dead_band,
                };
                let shape = Shape::new_circle(p.point, radius).map_err(|e| core(WHAT, e))?;
                common.build(shape, d, thr)
            })
            .collect()
    }

    /// The shape: "circle", "segment", "polygon" or "polyline" (an inflated
    /// segment is a two-point "polyline").
    #[getter]
    fn shape(&self) -> &'static str {
        self.inner.shape().kind().name()
    }

    /// The shape's defining points, shape (k, 2): a circle's centre (k = 1),
    /// a segment's ends (k = 2), a polygon's vertices (counter-clockwise) or
    /// a polyline's, in order.
    #[getter]
    fn vertices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        rows(py, shape_points(self.inner.shape()))
    }

    /// The outline of the points within `offset` (≥ 0) of the surface, as a
    /// closed polyline of shape (n, 2): `outline(d)` bounds the forbidden
    /// zone, `outline(thr)` the detection zone, `outline()` the shape itself.
    #[pyo3(signature = (offset = 0.0))]
    fn outline<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = real)] offset: f64,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        if !(offset.is_finite() && offset >= 0.0) {
            return Err(invalid(
                "Obstacle.outline: offset",
                format!("must be finite and ≥ 0, got {offset}"),
            ));
        }
        rows(
            py,
            outline(self.inner.shape(), offset)
                .into_iter()
                .map(|(x, y)| [x, y])
                .collect(),
        )
    }

    /// The local-minimum remedy as `{"tangential": speed}`, or None.
    #[getter]
    fn escape<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        match self.inner.escape() {
            Escape::Tangential { speed } => {
                let d = PyDict::new(py);
                d.set_item("tangential", speed)?;
                Ok(Some(d))
            }
            _ => Ok(None),
        }
    }

    /// The obstacle centre `p_o` (a segment's midpoint, a polygon's vertex
    /// mean), shape (2,).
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

    /// The obstacle radius: a circle's, or the inflation of another shape.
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
        self.inner.rule().kind().name()
    }

    /// The band of the "hysteresis" and "smooth" rules, else None.
    #[getter]
    fn band(&self) -> Option<f64> {
        self.inner.rule().band()
    }

    /// The reference velocity of the geometric test: "lower_priority" or "previous".
    #[getter]
    fn reference(&self) -> &'static str {
        self.inner.reference().name()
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
        let pair = |p: [f64; 2]| format!("({}, {})", p[0], p[1]);
        let pts = shape_points(o.shape());
        let mut s = match o.shape() {
            Shape::Segment { .. } => format!("Obstacle.segment({}, {}", pair(pts[0]), pair(pts[1])),
            Shape::Polygon(_) | Shape::Polyline(_) => {
                let list: Vec<String> = pts.iter().map(|&p| pair(p)).collect();
                format!("Obstacle.{}([{}]", o.shape().kind().name(), list.join(", "))
            }
            _ => format!("Obstacle({}", pair(pts[0])),
        };
        s += &format!(", d={}, thr={}", o.desired(), o.detection());
        if o.radius() != 0.0 {
            s += &format!(", radius={}", o.radius());
        }
        s += &format!(", gain={}", o.gain());
        s += &format!(", activation={:?}", o.rule().kind().name());
        if let Some(b) = o.rule().band() {
            s += &format!(", band={b}");
        }
        if o.reference() != ReferenceVelocity::default() {
            s += &format!(", reference={:?}", o.reference().name());
        }
        let v = o.velocity();
        if v != Vector2::zeros() {
            s += &format!(", velocity=({}, {})", v.x, v.y);
        }
        if let Escape::Tangential { speed } = o.escape() {
            s += &format!(", escape={{'tangential': {speed}}}");
        }
        s + &tuning_repr(&self.tuning) + ")"
    }
}

/// The keyword arguments every obstacle constructor shares.
struct Common<'a, 'py> {
    gain: f64,
    activation: &'a str,
    band: Option<f64>,
    reference: &'a str,
    velocity: Option<&'a Bound<'py, PyAny>>,
    escape: Option<&'a Bound<'py, PyAny>>,
    weight: f64,
    dead_band: f64,
}

impl Common<'_, '_> {
    fn build(self, shape: nsb_scenario::PlanarShape, d: f64, thr: f64) -> PyResult<PyObstacle> {
        let velocity =
            optional_point(self.velocity, "Obstacle: velocity")?.unwrap_or_else(Vector2::zeros);
        let rule = rule_from("Obstacle", self.activation, self.band)?;
        let reference = reference_from(self.reference)?;
        let escape = escape_from(self.escape)?;
        let inner = Obstacle::new(shape, d, thr)
            .and_then(|o| o.with_gain(self.gain))
            .and_then(|o| o.with_velocity(velocity))
            .map_err(|e| core("Obstacle", e))?
            .with_rule(rule)
            .with_reference(reference)
            .with_escape(escape);
        let tuning = Tuning::new(self.weight, self.dead_band).map_err(|e| core("Obstacle", e))?;
        Ok(PyObstacle { inner, tuning })
    }
}

/// `escape`: None or `{"tangential": speed}`.
fn escape_from(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Escape<f64>> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(Escape::None);
    };
    let dict = obj.cast::<PyDict>().map_err(|_| {
        wrong_type(
            "Obstacle: escape",
            "None or a dict {\"tangential\": speed}",
            obj,
        )
    })?;
    let mut escape = Escape::None;
    for (key, value) in dict.iter() {
        let key: String = key
            .extract()
            .map_err(|_| wrong_type("Obstacle: escape", "a dict with str keys", &key))?;
        match key.as_str() {
            "tangential" => {
                let speed = real(&value).map_err(|_| {
                    wrong_type("Obstacle: escape[\"tangential\"]", "a number", &value)
                })?;
                escape = Escape::tangential(speed)
                    .map_err(|e| invalid("Obstacle: escape[\"tangential\"]", e))?;
            }
            other => {
                return Err(invalid(
                    "Obstacle: escape",
                    format!("unknown remedy {other:?}: expected {{\"tangential\": speed}}"),
                ));
            }
        }
    }
    if escape == Escape::None {
        return Err(invalid(
            "Obstacle: escape",
            "give the remedy, e.g. {\"tangential\": 2.0}, or None",
        ));
    }
    Ok(escape)
}

/// A polygon or polyline from Python vertices, inflated by `radius`.
fn outline_shape(
    vertices: &Bound<'_, PyAny>,
    kind: ShapeKind,
    radius: f64,
) -> PyResult<nsb_scenario::PlanarShape> {
    let what = format!("Obstacle.{}", kind.name());
    let field = format!("{what}: vertices");
    let v = crate::convert::vertices(vertices, &field)?;
    let bad = |e: OutlineError| invalid(&field, format!("a {} {e}", kind.name()));
    let shape = match kind {
        ShapeKind::Polyline => Shape::Polyline(Polyline::from_vertices(&v).map_err(bad)?),
        _ => Shape::Polygon(Polygon::from_vertices(&v).map_err(bad)?),
    };
    shape.inflated(radius).map_err(|e| core(&what, e))
}

/// A scan's ranges: any 1-D array-like of reals (NaN and ±inf allowed: they are no hit).
fn scan_ranges(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<f64>> {
    let a = crate::convert::float_array(obj, what, "a 1-D array-like of ranges")?;
    let view = a.as_array();
    if view.ndim() != 1 {
        return Err(invalid(
            what,
            format!(
                "expected a 1-D array of ranges, got {} dimensions",
                view.ndim()
            ),
        ));
    }
    Ok(view.iter().copied().collect())
}

fn shape_points(shape: &nsb_scenario::PlanarShape) -> Vec<[f64; 2]> {
    match shape {
        Shape::Circle { centre, .. } => vec![[centre.x, centre.y]],
        Shape::Segment { a, b } => vec![[a.x, a.y], [b.x, b.y]],
        Shape::Polygon(_) | Shape::Polyline(_) => {
            shape.outline().iter().map(|v| [v.x, v.y]).collect()
        }
    }
}

/// A new (n, 2) float64 array.
fn rows(py: Python<'_>, points: Vec<[f64; 2]>) -> PyResult<Bound<'_, PyArray2<f64>>> {
    let n = points.len();
    let flat: Vec<f64> = points.into_iter().flatten().collect();
    Ok(Array2::from_shape_vec((n, 2), flat)
        .map_err(|e| invalid("vertices", e))?
        .into_pyarray(py))
}

/// Circle an obstacle's boundary while the goal lies behind it: the paper's
/// "wall following" remedy for the local minimum of robot, obstacle and goal
/// in one line.
///
/// List it below the obstacle it follows and above the goal. It engages
/// when the robot is within `engage` of the obstacle's surface and the
/// velocity of the tasks below points into it within `cone` of −r̂, then
/// proposes `speed` along the tangent, on a side chosen once and kept; it
/// lets go once the goal no longer lies behind the obstacle.
///
/// Args:
///     obstacle: The `nsb.Obstacle` to follow (its shape and velocity).
///     speed: The speed along the wall (> 0).
///     engage: Engage within this distance of the surface (> 0); default the
///         obstacle's `thr`.
///     cone: Half-angle of the engagement cone, rad, in (0, π/2].
///     weight: MSC weight (≥ 0).
///     dead_band: LCS dead-band (≥ 0).
#[pyclass(name = "WallFollow", module = "nsb", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyWallFollow {
    pub(crate) inner: nsb_scenario::PlanarWallFollow,
    pub(crate) tuning: Tuning<f64>,
}

#[pymethods]
impl PyWallFollow {
    #[new]
    #[pyo3(signature = (obstacle, speed, *, engage = None, cone = 0.5, weight = 1.0, dead_band = 0.0))]
    fn new(
        obstacle: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = real)] speed: f64,
        #[pyo3(from_py_with = optional_real)] engage: Option<f64>,
        #[pyo3(from_py_with = real)] cone: f64,
        #[pyo3(from_py_with = real)] weight: f64,
        #[pyo3(from_py_with = real)] dead_band: f64,
    ) -> PyResult<Self> {
        let o = obstacle
            .cast::<PyObstacle>()
            .map_err(|_| wrong_type("WallFollow: obstacle", "nsb.Obstacle", obstacle))?
            .get()
            .inner;
        let inner = WallFollow::new(*o.shape(), engage.unwrap_or(o.detection()), speed, cone)
            .and_then(|w| w.with_velocity(o.velocity()))
            .map_err(|e| core("WallFollow", e))?;
        let tuning = Tuning::new(weight, dead_band).map_err(|e| core("WallFollow", e))?;
        Ok(Self { inner, tuning })
    }

    /// The speed along the wall.
    #[getter]
    fn speed(&self) -> f64 {
        self.inner.speed()
    }

    /// The distance from the surface within which it engages.
    #[getter]
    fn engage(&self) -> f64 {
        self.inner.engage()
    }

    /// The half-angle of the engagement cone, rad.
    #[getter]
    fn cone(&self) -> f64 {
        self.inner.cone()
    }

    /// The followed shape: "circle", "segment" or "polygon".
    #[getter]
    fn shape(&self) -> &'static str {
        self.inner.shape().kind().name()
    }

    /// The followed shape's defining points, shape (k, 2) (see `Obstacle.vertices`).
    #[getter]
    fn vertices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        rows(py, shape_points(self.inner.shape()))
    }

    /// The followed shape's velocity, shape (2,).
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
        let w = &self.inner;
        format!(
            "WallFollow(<{} obstacle>, speed={}, engage={}, cone={}{})",
            w.shape().kind().name(),
            w.speed(),
            w.engage(),
            w.cone(),
            tuning_repr(&self.tuning)
        )
    }
}

/// Reads one task given to `Controller(tasks=...)`: a Goal, Obstacle or WallFollow.
pub fn extract_task(
    obj: &Bound<'_, PyAny>,
    index: usize,
) -> PyResult<(nsb_scenario::PlanarTask, Tuning<f64>)> {
    if let Ok(g) = obj.cast::<PyGoal>() {
        let g = g.get();
        return Ok((g.inner.into(), g.tuning));
    }
    if let Ok(o) = obj.cast::<PyObstacle>() {
        let o = o.get();
        return Ok((o.inner.into(), o.tuning));
    }
    if let Ok(w) = obj.cast::<PyWallFollow>() {
        let w = w.get();
        return Ok((w.inner.into(), w.tuning));
    }
    Err(wrong_type(
        &format!("tasks[{index}]"),
        "nsb.Goal, nsb.Obstacle or nsb.WallFollow",
        obj,
    ))
}

/// The Python value of a task held by a controller.
pub fn task_object(
    py: Python<'_>,
    task: &nsb_scenario::PlanarTask,
    tuning: Tuning<f64>,
) -> PyResult<Py<PyAny>> {
    Ok(match task {
        Builtin::Goal(g) => Py::new(py, PyGoal { inner: *g, tuning })?.into_any(),
        Builtin::Obstacle(o) => Py::new(py, PyObstacle { inner: *o, tuning })?.into_any(),
        Builtin::WallFollow(w) => Py::new(py, PyWallFollow { inner: *w, tuning })?.into_any(),
        _ => py.None(),
    })
}
