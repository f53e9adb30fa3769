//! From the raw TOML to a validated [`Scenario`]: defaults, ranges and the
//! checks that involve several keys (`d < thr`, the goal outside every
//! forbidden zone, exactly one goal). The ranges are those of
//! `docs/scenario-format.md`; nsb-core's constructors check them again.

use std::ops::Range;
use std::path::Path;

use nsb_core::activation::{ReferenceVelocity, Rule};
use nsb_core::nalgebra::Vector2;
use nsb_core::task::{Builtin, Escape, Goal, Obstacle, Polygon, Shape, WallFollow};
use nsb_core::{Scheme, Tuning};
use toml::Spanned;

use super::error::{ErrorKind, ScenarioError};
use super::raw::{RawEscape, RawFile, RawRobot, RawSimulation, RawTask};
use super::{MAX_TASKS, Model, Scenario, StallSpec, TaskSpec, UnicycleSpec};

/// Default time step Δt, s (the paper's 50 ms).
const DEFAULT_DT: f64 = 0.05;
/// Default duration limit, s.
const DEFAULT_DURATION: f64 = 60.0;
/// Default goal tolerance, cm (our choice for the paper, see `nsb_core::paper`).
const DEFAULT_GOAL_TOLERANCE: f64 = 0.8;
/// Default stall window, s: twenty 50 ms steps.
const DEFAULT_STALL_WINDOW: f64 = 1.0;
/// Default least progress over a stall window, cm: a robot at the paper's
/// 5 cm/s covers 5 cm a second, one held in a local minimum ~0.
const DEFAULT_STALL_MIN_DISPLACEMENT: f64 = 0.05;
/// Default unicycle wheel base, cm.
const DEFAULT_WHEEL_BASE: f64 = 10.0;
/// Default half-angle of the wall-following cone, rad.
const DEFAULT_CONE: f64 = 0.5;
/// Most task values a run may record, steps × (tasks + 1): every step of a
/// [`crate::trace::Trace`] is kept in memory (about 60 bytes each), so a typo
/// in `duration` or `dt` must not exhaust it.
const MAX_RECORDS: f64 = 20_000_000.0;

/// The allowed range of a number.
#[derive(Clone, Copy)]
enum Bound {
    /// `(0, ∞)`.
    Positive,
    /// `[0, ∞)`.
    NonNegative,
    /// Any finite number.
    Finite,
}

impl Bound {
    fn text(self) -> &'static str {
        match self {
            Bound::Positive => "(0, ∞)",
            Bound::NonNegative => "[0, ∞)",
            Bound::Finite => "any finite number",
        }
    }

    fn holds(self, x: f64) -> bool {
        match self {
            Bound::Positive => x > 0.0,
            Bound::NonNegative => x >= 0.0,
            Bound::Finite => true,
        }
    }
}

/// The text being read, for locating errors.
struct Source<'a> {
    origin: &'a str,
    text: &'a str,
}

impl Source<'_> {
    fn invalid(&self, span: Option<Range<usize>>, field: &str, problem: String) -> ScenarioError {
        ScenarioError::new(
            ErrorKind::Invalid,
            self.origin,
            self.text,
            span,
            field,
            problem,
        )
    }

    fn number(&self, field: &str, v: &Spanned<f64>, bound: Bound) -> Result<f64, ScenarioError> {
        let x = *v.get_ref();
        if !x.is_finite() {
            return Err(self.invalid(
                Some(v.span()),
                field,
                format!(
                    "must be a finite number, got {x}; allowed range: {}",
                    bound.text()
                ),
            ));
        }
        if !bound.holds(x) {
            return Err(self.invalid(
                Some(v.span()),
                field,
                format!("{x} is out of range; allowed range: {}", bound.text()),
            ));
        }
        Ok(x)
    }

    fn optional(
        &self,
        field: &str,
        v: &Option<Spanned<f64>>,
        bound: Bound,
    ) -> Result<Option<f64>, ScenarioError> {
        v.as_ref().map(|v| self.number(field, v, bound)).transpose()
    }

    fn or(
        &self,
        field: &str,
        v: &Option<Spanned<f64>>,
        bound: Bound,
        default: f64,
    ) -> Result<f64, ScenarioError> {
        Ok(self.optional(field, v, bound)?.unwrap_or(default))
    }

    fn point(
        &self,
        field: &str,
        v: &Spanned<[Spanned<f64>; 2]>,
    ) -> Result<[f64; 2], ScenarioError> {
        let [x, y] = v.get_ref();
        Ok([
            self.number(&format!("{field}[0]"), x, Bound::Finite)?,
            self.number(&format!("{field}[1]"), y, Bound::Finite)?,
        ])
    }

    fn required<'v, T>(
        &self,
        field: &str,
        v: &'v Option<T>,
        around: Option<Range<usize>>,
        what: &str,
    ) -> Result<&'v T, ScenarioError> {
        v.as_ref()
            .ok_or_else(|| self.invalid(around, field, format!("missing: {what} is required")))
    }
}

/// Parses and validates `text`.
pub(super) fn build(text: &str, origin: &str) -> Result<Scenario, ScenarioError> {
    let src = Source { origin, text };
    let raw: RawFile = toml::from_str(text).map_err(|e| ScenarioError::toml(origin, text, &e))?;

    // [scenario]
    let (name, description, schemes) = match &raw.scenario {
        Some(meta) => {
            let meta = meta.get_ref();
            let name = match &meta.name {
                Some(n) => scenario_name(&src, n)?,
                None => default_name(origin),
            };
            let description = meta
                .description
                .as_ref()
                .map(|d| d.get_ref().clone())
                .unwrap_or_default();
            let schemes = match &meta.schemes {
                Some(s) => parse_schemes(&src, s)?,
                None => default_schemes(),
            };
            (name, description, schemes)
        }
        None => (default_name(origin), String::new(), default_schemes()),
    };

    // [robot]
    let robot = src.required("robot", &raw.robot, None, "the [robot] table with `start`")?;
    let robot_span = Some(robot.span());
    let robot = robot.get_ref();
    let model = robot_model(&src, robot)?;
    let start_raw = src.required(
        "robot.start",
        &robot.start,
        robot_span,
        "the start position [x, y]",
    )?;
    let start = src.point("robot.start", start_raw)?;
    let speed_limit = src.optional("robot.speed_limit", &robot.speed_limit, Bound::Positive)?;

    // [simulation]
    let (dt, duration, goal_tolerance) = match &raw.simulation {
        Some(sim) => {
            let s = sim.get_ref();
            let dt = src.or("simulation.dt", &s.dt, Bound::Positive, DEFAULT_DT)?;
            let duration = src.or(
                "simulation.duration",
                &s.duration,
                Bound::Positive,
                DEFAULT_DURATION,
            )?;
            let tolerance = src.or(
                "simulation.goal_tolerance",
                &s.goal_tolerance,
                Bound::Positive,
                DEFAULT_GOAL_TOLERANCE,
            )?;
            (dt, duration, tolerance)
        }
        None => (DEFAULT_DT, DEFAULT_DURATION, DEFAULT_GOAL_TOLERANCE),
    };
    let stall = stall(&src, raw.simulation.as_ref().map(|s| s.get_ref()))?;

    // [[tasks]]
    let tasks_raw = match &raw.tasks {
        Some(t) if !t.get_ref().is_empty() => t,
        Some(t) => {
            return Err(src.invalid(
                Some(t.span()),
                "tasks",
                "the task list is empty; give at least one [[tasks]] entry of kind \"goal\"".into(),
            ));
        }
        None => {
            return Err(src.invalid(
                None,
                "tasks",
                "the task list is empty; give at least one [[tasks]] entry of kind \"goal\"".into(),
            ));
        }
    };
    if tasks_raw.get_ref().len() > MAX_TASKS {
        let extra = &tasks_raw.get_ref()[MAX_TASKS];
        return Err(src.invalid(
            Some(extra.span()),
            "tasks",
            format!(
                "too many tasks: {} given, at most {MAX_TASKS} allowed",
                tasks_raw.get_ref().len()
            ),
        ));
    }
    let steps = (duration / dt).ceil();
    let records = steps * (tasks_raw.get_ref().len() + 1) as f64;
    if records > MAX_RECORDS {
        let span = raw.simulation.as_ref().and_then(|s| {
            let s = s.get_ref();
            s.duration.as_ref().or(s.dt.as_ref()).map(|v| v.span())
        });
        return Err(src.invalid(
            span,
            "simulation.duration",
            format!(
                "duration / dt = {steps} steps for {} tasks would record {records} values, \
                 more than the {MAX_RECORDS} allowed; shorten duration or lengthen dt",
                tasks_raw.get_ref().len()
            ),
        ));
    }
    let mut tasks = Vec::with_capacity(tasks_raw.get_ref().len());
    for (i, t) in tasks_raw.get_ref().iter().enumerate() {
        let spec = task(&src, i, t, &tasks)?;
        tasks.push(spec);
    }

    // Exactly one goal: the run ends when the robot reaches it.
    let goals: Vec<usize> = (0..tasks.len())
        .filter(|&i| tasks[i].goal().is_some())
        .collect();
    let goal_index = match goals.as_slice() {
        [g] => *g,
        [] => {
            return Err(src.invalid(
                Some(tasks_raw.span()),
                "tasks",
                "no task of kind \"goal\"; exactly one goal task is required (the run ends there)"
                    .into(),
            ));
        }
        [_, second, ..] => {
            return Err(src.invalid(
                Some(tasks_raw.get_ref()[*second].span()),
                &format!("tasks[{second}].kind"),
                format!(
                    "{} goal tasks given; exactly one goal task is allowed (the run ends there)",
                    goals.len()
                ),
            ));
        }
    };
    let goal_spec = tasks[goal_index]
        .goal()
        .map(|g| [g.target().x, g.target().y]);
    let goal = goal_spec.unwrap_or_else(|| unreachable!("goal_index is a goal task"));
    let goal_span = tasks_raw.get_ref()[goal_index]
        .get_ref()
        .position
        .as_ref()
        .map(|p| p.span());

    // Geometry that no scheme could cope with.
    for (i, t) in tasks.iter().enumerate() {
        let Some(o) = t.obstacle() else { continue };
        let clearance = |p: [f64; 2]| o.shape().nearest(&Vector2::from(p)).clearance;
        let g = clearance(goal);
        if g < o.desired() {
            return Err(src.invalid(
                goal_span.clone(),
                &format!("tasks[{goal_index}].position"),
                format!(
                    "the goal lies inside the forbidden zone of obstacle `{}` (tasks[{i}]): \
                     its clearance is {g}, less than d = {}; move the goal or the obstacle",
                    t.name,
                    o.desired()
                ),
            ));
        }
        let s = clearance(start);
        if s <= 0.0 {
            return Err(src.invalid(
                Some(start_raw.span()),
                "robot.start",
                format!(
                    "the start lies inside obstacle `{}` (tasks[{i}]): distance to its surface {s}",
                    t.name
                ),
            ));
        }
    }
    let to_goal = (Vector2::from(goal) - Vector2::from(start)).norm();
    if to_goal < goal_tolerance {
        return Err(src.invalid(
            Some(start_raw.span()),
            "robot.start",
            format!(
                "the start is already within goal_tolerance = {goal_tolerance} of the goal \
                 (distance {to_goal}); there is nothing to simulate"
            ),
        ));
    }

    Ok(Scenario {
        name,
        description,
        origin: origin.to_owned(),
        schemes,
        model,
        start,
        speed_limit,
        dt,
        duration,
        goal_tolerance,
        stall,
        tasks,
        goal,
    })
}

fn default_schemes() -> Vec<Scheme> {
    vec![Scheme::Lcs, Scheme::Msc, Scheme::Nsb]
}

/// The file stem of `origin`, or `scenario` when it is not a path.
fn default_name(origin: &str) -> String {
    if origin.starts_with('<') {
        return "scenario".into();
    }
    Path::new(origin)
        .file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| valid_name(s))
        .unwrap_or("scenario")
        .to_owned()
}

/// Names end up in file names and CSV headers: keep them plain.
fn valid_name(s: &str) -> bool {
    !s.is_empty()
        && s.len() <= 64
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
}

fn name_problem(s: &str) -> String {
    format!("invalid name `{s}`; use 1 to 64 ASCII letters, digits, `_` or `-`")
}

fn scenario_name(src: &Source<'_>, n: &Spanned<String>) -> Result<String, ScenarioError> {
    if valid_name(n.get_ref()) {
        Ok(n.get_ref().clone())
    } else {
        Err(src.invalid(Some(n.span()), "scenario.name", name_problem(n.get_ref())))
    }
}

fn parse_schemes(
    src: &Source<'_>,
    list: &Spanned<Vec<Spanned<String>>>,
) -> Result<Vec<Scheme>, ScenarioError> {
    if list.get_ref().is_empty() {
        return Err(src.invalid(
            Some(list.span()),
            "scenario.schemes",
            "the list is empty; give one or more of lcs, msc, nsb, nsb-strict".into(),
        ));
    }
    let mut out = Vec::new();
    for (i, s) in list.get_ref().iter().enumerate() {
        let field = format!("scenario.schemes[{i}]");
        let scheme: Scheme = s.get_ref().parse().map_err(|_| {
            src.invalid(
                Some(s.span()),
                &field,
                format!(
                    "unknown scheme `{}`; expected one of lcs, msc, nsb, nsb-strict",
                    s.get_ref()
                ),
            )
        })?;
        if out.contains(&scheme) {
            return Err(src.invalid(
                Some(s.span()),
                &field,
                format!("scheme `{scheme}` is listed twice"),
            ));
        }
        out.push(scheme);
    }
    Ok(out)
}

/// `[robot]`: the model and its own keys.
fn robot_model(src: &Source<'_>, robot: &RawRobot) -> Result<Model, ScenarioError> {
    let name = robot.model.as_ref().map(|m| m.get_ref().as_str());
    let unicycle_keys = [
        ("heading", robot.heading.as_ref().map(|v| v.span())),
        ("look_ahead", robot.look_ahead.as_ref().map(|v| v.span())),
        ("wheel_base", robot.wheel_base.as_ref().map(|v| v.span())),
        (
            "max_wheel_speed",
            robot.max_wheel_speed.as_ref().map(|v| v.span()),
        ),
    ];
    match name {
        None | Some("holonomic") => {
            if let Some((key, span)) = unicycle_keys.into_iter().find(|(_, s)| s.is_some()) {
                return Err(src.invalid(
                    span,
                    &format!("robot.{key}"),
                    format!("`{key}` applies only to model = \"unicycle\""),
                ));
            }
            Ok(Model::Holonomic)
        }
        Some("unicycle") => {
            let heading = src.or("robot.heading", &robot.heading, Bound::Finite, 0.0)?;
            let b = src.required(
                "robot.look_ahead",
                &robot.look_ahead,
                robot.model.as_ref().map(|m| m.span()),
                "the look-ahead distance b of the controlled point (cm, > 0)",
            )?;
            let look_ahead = src.number("robot.look_ahead", b, Bound::Positive)?;
            let wheel_base = src.or(
                "robot.wheel_base",
                &robot.wheel_base,
                Bound::Positive,
                DEFAULT_WHEEL_BASE,
            )?;
            let max_wheel_speed = src.optional(
                "robot.max_wheel_speed",
                &robot.max_wheel_speed,
                Bound::Positive,
            )?;
            Ok(Model::Unicycle(UnicycleSpec {
                heading,
                look_ahead,
                wheel_base,
                max_wheel_speed,
            }))
        }
        Some(other) => Err(src.invalid(
            robot.model.as_ref().map(|m| m.span()),
            "robot.model",
            format!("unknown robot model `{other}`; expected `holonomic` or `unicycle`"),
        )),
    }
}

/// The stall detector of `[simulation]`: on unless `stall_detection = false`.
fn stall(
    src: &Source<'_>,
    sim: Option<&RawSimulation>,
) -> Result<Option<StallSpec>, ScenarioError> {
    let Some(s) = sim else {
        return Ok(Some(StallSpec {
            window: DEFAULT_STALL_WINDOW,
            min_displacement: DEFAULT_STALL_MIN_DISPLACEMENT,
        }));
    };
    let window = src.or(
        "simulation.stall_window",
        &s.stall_window,
        Bound::Positive,
        DEFAULT_STALL_WINDOW,
    )?;
    let min_displacement = src.or(
        "simulation.stall_min_displacement",
        &s.stall_min_displacement,
        Bound::Positive,
        DEFAULT_STALL_MIN_DISPLACEMENT,
    )?;
    let on = s.stall_detection.as_ref().is_none_or(|b| *b.get_ref());
    if !on {
        let given = s
            .stall_window
            .as_ref()
            .map(|v| ("stall_window", v.span()))
            .or(s
                .stall_min_displacement
                .as_ref()
                .map(|v| ("stall_min_displacement", v.span())));
        if let Some((key, span)) = given {
            return Err(src.invalid(
                Some(span),
                &format!("simulation.{key}"),
                "has no effect with stall_detection = false; remove one of them".into(),
            ));
        }
    }
    Ok(on.then_some(StallSpec {
        window,
        min_displacement,
    }))
}

/// Every optional key of a task entry with its span, to refuse those that do
/// not belong to the task's kind (or shape).
fn given_keys(t: &RawTask) -> Vec<(&'static str, Range<usize>)> {
    fn sp<T>(v: &Option<Spanned<T>>) -> Option<Range<usize>> {
        v.as_ref().map(|v| v.span())
    }
    [
        ("position", sp(&t.position)),
        ("max_speed", sp(&t.max_speed)),
        ("centre", sp(&t.centre)),
        ("radius", sp(&t.radius)),
        ("d", sp(&t.d)),
        ("thr", sp(&t.thr)),
        ("activation", sp(&t.activation)),
        ("band", sp(&t.band)),
        ("reference", sp(&t.reference)),
        ("shape", sp(&t.shape)),
        ("a", sp(&t.a)),
        ("b", sp(&t.b)),
        ("vertices", sp(&t.vertices)),
        ("velocity", sp(&t.velocity)),
        ("escape", sp(&t.escape)),
        ("obstacle", sp(&t.obstacle)),
        ("engage", sp(&t.engage)),
        ("speed", sp(&t.speed)),
        ("cone", sp(&t.cone)),
        ("gain", sp(&t.gain)),
    ]
    .into_iter()
    .filter_map(|(k, s)| s.map(|s| (k, s)))
    .collect()
}

/// Refuses the first key of `t` not in `allowed`.
fn only(
    src: &Source<'_>,
    base: &str,
    t: &RawTask,
    what: &str,
    allowed: &[&str],
) -> Result<(), ScenarioError> {
    match given_keys(t)
        .into_iter()
        .find(|(k, _)| !allowed.contains(k))
    {
        Some((key, span)) => Err(src.invalid(
            Some(span),
            &format!("{base}.{key}"),
            format!("`{key}` does not apply to {what}"),
        )),
        None => Ok(()),
    }
}

fn task(
    src: &Source<'_>,
    i: usize,
    t: &Spanned<RawTask>,
    earlier: &[TaskSpec],
) -> Result<TaskSpec, ScenarioError> {
    let base = format!("tasks[{i}]");
    let span = Some(t.span());
    let t = t.get_ref();
    let kind = t.kind.get_ref().as_str();
    let f = |key: &str| format!("{base}.{key}");
    let tuning = Tuning::new(
        src.or(&f("weight"), &t.weight, Bound::NonNegative, 1.0)?,
        src.or(&f("dead_band"), &t.dead_band, Bound::NonNegative, 0.0)?,
    );
    let core_err =
        |key: &str, e: nsb_core::Error| src.invalid(span.clone(), &f(key), e.to_string());
    let tuning = tuning.map_err(|e| core_err("weight", e))?;
    let count = earlier.iter().filter(|e| e.kind() == kind).count();
    let kind_text = format!("a task of kind \"{kind}\"");
    let (default_name, task) = match kind {
        "goal" => {
            only(
                src,
                &base,
                t,
                &kind_text,
                &["position", "max_speed", "gain"],
            )?;
            let position = src.required(
                &f("position"),
                &t.position,
                span.clone(),
                "the goal position [x, y]",
            )?;
            let position = src.point(&f("position"), position)?;
            let gain = src.or(&f("gain"), &t.gain, Bound::Positive, 1.0)?;
            let max_speed = src.optional(&f("max_speed"), &t.max_speed, Bound::Positive)?;
            let mut goal =
                Goal::new(Vector2::from(position), gain).map_err(|e| core_err("gain", e))?;
            if let Some(m) = max_speed {
                goal = goal
                    .with_max_speed(m)
                    .map_err(|e| core_err("max_speed", e))?;
            }
            ("goal".to_owned(), goal.into())
        }
        "obstacle" => (
            format!("obstacle{}", count + 1),
            obstacle(src, &base, span.clone(), t)?,
        ),
        "wall_follow" => {
            only(
                src,
                &base,
                t,
                &kind_text,
                &["obstacle", "engage", "speed", "cone"],
            )?;
            (
                format!("wall_follow{}", count + 1),
                wall_follow(src, &base, span.clone(), t, earlier)?,
            )
        }
        other => {
            return Err(src.invalid(
                Some(t.kind.span()),
                &f("kind"),
                format!(
                    "unknown task kind `{other}`; expected \"goal\", \"obstacle\" or \"wall_follow\""
                ),
            ));
        }
    };
    let name = match &t.name {
        None => default_name,
        Some(n) => {
            if !valid_name(n.get_ref()) {
                return Err(src.invalid(Some(n.span()), &f("name"), name_problem(n.get_ref())));
            }
            n.get_ref().clone()
        }
    };
    if let Some(j) = earlier.iter().position(|e| e.name == name) {
        let at = t.name.as_ref().map(|n| n.span()).or(span);
        return Err(src.invalid(
            at,
            &f("name"),
            format!("task name `{name}` is already used by tasks[{j}]; names must be unique"),
        ));
    }
    Ok(TaskSpec { name, task, tuning })
}

/// An obstacle task: its shape, clearances, activation, motion and remedy.
fn obstacle(
    src: &Source<'_>,
    base: &str,
    span: Option<Range<usize>>,
    t: &RawTask,
) -> Result<Builtin<f64, 2>, ScenarioError> {
    let f = |key: &str| format!("{base}.{key}");
    let common = [
        "shape",
        "d",
        "thr",
        "activation",
        "band",
        "reference",
        "velocity",
        "escape",
        "gain",
    ];
    let shape_name = t.shape.as_ref().map_or("circle", |s| s.get_ref().as_str());
    let (own, what): (&[&str], _) = match shape_name {
        "circle" => (&["centre", "radius"], "an obstacle of shape \"circle\""),
        "segment" => (&["a", "b"], "an obstacle of shape \"segment\""),
        "polygon" => (&["vertices"], "an obstacle of shape \"polygon\""),
        other => {
            return Err(src.invalid(
                t.shape.as_ref().map(|s| s.span()),
                &f("shape"),
                format!(
                    "unknown obstacle shape `{other}`; expected \"circle\", \"segment\" or \"polygon\""
                ),
            ));
        }
    };
    let allowed: Vec<&str> = common.iter().chain(own).copied().collect();
    only(src, base, t, what, &allowed)?;
    let shape = match shape_name {
        "circle" => {
            let centre = src.required(
                &f("centre"),
                &t.centre,
                span.clone(),
                "the obstacle centre [x, y]",
            )?;
            let centre = src.point(&f("centre"), centre)?;
            let radius = src.or(&f("radius"), &t.radius, Bound::NonNegative, 0.0)?;
            Shape::circle(Vector2::from(centre), radius)
                .map_err(|e| src.invalid(span.clone(), &f("radius"), e.to_string()))?
        }
        "segment" => {
            let a_raw =
                src.required(&f("a"), &t.a, span.clone(), "the segment's end `a` [x, y]")?;
            let b_raw =
                src.required(&f("b"), &t.b, span.clone(), "the segment's end `b` [x, y]")?;
            let a = src.point(&f("a"), a_raw)?;
            let b = src.point(&f("b"), b_raw)?;
            if a == b {
                return Err(src.invalid(
                    Some(b_raw.span()),
                    &f("b"),
                    format!(
                        "the segment's ends coincide at {a:?}; give two distinct points \
                         (or a circle of radius 0)"
                    ),
                ));
            }
            Shape::segment(Vector2::from(a), Vector2::from(b))
                .map_err(|e| src.invalid(span.clone(), &f("a"), e.to_string()))?
        }
        _ => {
            let v_raw = src.required(
                &f("vertices"),
                &t.vertices,
                span.clone(),
                "the polygon's vertices [[x, y], ...] in order",
            )?;
            let mut vertices = Vec::with_capacity(v_raw.get_ref().len());
            for (j, v) in v_raw.get_ref().iter().enumerate() {
                vertices.push(Vector2::from(
                    src.point(&format!("{base}.vertices[{j}]"), v)?,
                ));
            }
            let polygon = Polygon::new(&vertices).map_err(|e| {
                src.invalid(
                    Some(v_raw.span()),
                    &f("vertices"),
                    format!("{e} (got {} vertices)", vertices.len()),
                )
            })?;
            Shape::Polygon(polygon)
        }
    };
    let d_raw = src.required(&f("d"), &t.d, span.clone(), "the desired clearance `d`")?;
    let d = src.number(&f("d"), d_raw, Bound::Positive)?;
    let thr_raw = src.required(
        &f("thr"),
        &t.thr,
        span.clone(),
        "the detection distance `thr`",
    )?;
    let thr = src.number(&f("thr"), thr_raw, Bound::Positive)?;
    if thr <= d {
        return Err(src.invalid(
            Some(thr_raw.span()),
            &f("thr"),
            format!(
                "thr = {thr} must be greater than d = {d} (the detection zone must contain \
                 the forbidden zone); allowed range: ({d}, ∞)"
            ),
        ));
    }
    let gain = src.or(&f("gain"), &t.gain, Bound::Positive, 1.0)?;
    let band = src.optional(&f("band"), &t.band, Bound::Positive)?;
    let rule = rule(src, base, t, band)?;
    let reference = match &t.reference {
        None => ReferenceVelocity::LowerPriority,
        Some(r) => match r.get_ref().as_str() {
            "lower_priority" => ReferenceVelocity::LowerPriority,
            "previous" => ReferenceVelocity::Previous,
            other => {
                return Err(src.invalid(
                    Some(r.span()),
                    &f("reference"),
                    format!(
                        "unknown reference velocity `{other}`; expected `lower_priority` or `previous`"
                    ),
                ));
            }
        },
    };
    let velocity = match &t.velocity {
        Some(v) => src.point(&f("velocity"), v)?,
        None => [0.0, 0.0],
    };
    let escape = match &t.escape {
        None => Escape::None,
        Some(e) => escape(src, base, e)?,
    };
    let core_err =
        |key: &str, e: nsb_core::Error| src.invalid(span.clone(), &f(key), e.to_string());
    let o = Obstacle::new(shape, d, thr)
        .map_err(|e| core_err("d", e))?
        .with_gain(gain)
        .map_err(|e| core_err("gain", e))?
        .with_velocity(Vector2::from(velocity))
        .map_err(|e| core_err("velocity", e))?
        .with_rule(rule)
        .with_reference(reference)
        .with_escape(escape);
    Ok(o.into())
}

/// `escape = { tangential = speed }`.
fn escape(
    src: &Source<'_>,
    base: &str,
    e: &Spanned<RawEscape>,
) -> Result<Escape<f64>, ScenarioError> {
    match &e.get_ref().tangential {
        Some(speed) => {
            let field = format!("{base}.escape.tangential");
            let speed = src.number(&field, speed, Bound::Positive)?;
            Escape::tangential(speed)
                .map_err(|err| src.invalid(Some(e.span()), &field, err.to_string()))
        }
        None => Err(src.invalid(
            Some(e.span()),
            &format!("{base}.escape"),
            "give the remedy, e.g. escape = { tangential = 2.0 } (bias speed, cm/s, > 0)".into(),
        )),
    }
}

/// A wall-following task around an obstacle listed above it.
fn wall_follow(
    src: &Source<'_>,
    base: &str,
    span: Option<Range<usize>>,
    t: &RawTask,
    earlier: &[TaskSpec],
) -> Result<Builtin<f64, 2>, ScenarioError> {
    let f = |key: &str| format!("{base}.{key}");
    let r = src.required(
        &f("obstacle"),
        &t.obstacle,
        span.clone(),
        "the obstacle to follow, by task name (\"box\") or task index (0)",
    )?;
    let rule = "wall_follow must be listed below (after) the obstacle task it follows";
    let found = match r.get_ref() {
        toml::Value::String(name) => {
            earlier
                .iter()
                .position(|e| &e.name == name)
                .ok_or_else(|| {
                    src.invalid(
                        Some(r.span()),
                        &f("obstacle"),
                        format!("no obstacle task named `{name}` above this task; {rule}"),
                    )
                })?
        }
        toml::Value::Integer(k) => usize::try_from(*k)
            .ok()
            .filter(|&k| k < earlier.len())
            .ok_or_else(|| {
                src.invalid(
                    Some(r.span()),
                    &f("obstacle"),
                    match earlier.len() {
                        0 => format!("no task with index {k} above this task (none is); {rule}"),
                        n => format!(
                            "no task with index {k} above this task (indices 0 to {} are); {rule}",
                            n - 1
                        ),
                    },
                )
            })?,
        _ => {
            return Err(src.invalid(
                Some(r.span()),
                &f("obstacle"),
                "expected a task name (string) or a task index (integer)".into(),
            ));
        }
    };
    let Some(o) = earlier[found].obstacle() else {
        return Err(src.invalid(
            Some(r.span()),
            &f("obstacle"),
            format!(
                "tasks[{found}] (`{}`) is a task of kind \"{}\", not an obstacle",
                earlier[found].name,
                earlier[found].kind()
            ),
        ));
    };
    let engage = src.or(&f("engage"), &t.engage, Bound::Positive, o.detection())?;
    let speed_raw = src.required(
        &f("speed"),
        &t.speed,
        span.clone(),
        "the wall-following speed (cm/s, > 0)",
    )?;
    let speed = src.number(&f("speed"), speed_raw, Bound::Positive)?;
    let cone = src.or(&f("cone"), &t.cone, Bound::Positive, DEFAULT_CONE)?;
    if cone > std::f64::consts::FRAC_PI_2 {
        return Err(src.invalid(
            t.cone.as_ref().map(|c| c.span()),
            &f("cone"),
            format!("{cone} is out of range; allowed range: (0, π/2] rad"),
        ));
    }
    let w = WallFollow::new(*o.shape(), engage, speed, cone)
        .and_then(|w| w.with_velocity(o.velocity()))
        .map_err(|e| src.invalid(span, &f("engage"), e.to_string()))?;
    Ok(w.into())
}

/// The activation rule of an obstacle; `band` is required by exactly the
/// hysteresis and smooth rules.
fn rule(
    src: &Source<'_>,
    base: &str,
    t: &RawTask,
    band: Option<f64>,
) -> Result<Rule<f64>, ScenarioError> {
    let (name, span) = match &t.activation {
        None => ("geometric", None),
        Some(a) => (a.get_ref().as_str(), Some(a.span())),
    };
    let needs_band = matches!(name, "hysteresis" | "smooth");
    let band_span = t.band.as_ref().map(|b| b.span());
    match (needs_band, band) {
        (true, None) => {
            return Err(src.invalid(
                span,
                &format!("{base}.band"),
                format!("missing: activation \"{name}\" needs `band` (same unit as d), allowed range (0, ∞)"),
            ));
        }
        (false, Some(_)) if matches!(name, "always" | "inside" | "geometric") => {
            return Err(src.invalid(
                band_span,
                &format!("{base}.band"),
                format!(
                    "`band` applies only to activation \"hysteresis\" or \"smooth\", not \"{name}\""
                ),
            ));
        }
        _ => {}
    }
    let band = band.unwrap_or(1.0);
    let band_err = |p: String| src.invalid(band_span.clone(), &format!("{base}.band"), p);
    Ok(match name {
        "always" => Rule::Always,
        "inside" => Rule::Inside,
        "geometric" => Rule::Geometric,
        "hysteresis" => Rule::hysteresis(band).map_err(|e| band_err(e.to_string()))?,
        "smooth" => Rule::smooth(band).map_err(|e| band_err(e.to_string()))?,
        other => {
            return Err(src.invalid(
                span,
                &format!("{base}.activation"),
                format!(
                    "unknown activation rule `{other}`; expected one of always, inside, geometric, hysteresis, smooth"
                ),
            ));
        }
    })
}
