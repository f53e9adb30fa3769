//! From the raw TOML to a validated [`Scenario`]: defaults, ranges and the
//! checks that involve several keys (`d < thr`, the goal outside every
//! forbidden zone, exactly one goal). The ranges are those of
//! `docs/scenario-format.md`; nsb-core's constructors check them again.

use std::ops::Range;
use std::path::Path;

use nsb_core::activation::{ReferenceVelocity, Rule};
use nsb_core::nalgebra::Vector2;
use nsb_core::task::{Goal, Obstacle};
use nsb_core::{Scheme, Tuning};
use toml::Spanned;

use super::error::{ErrorKind, ScenarioError};
use super::raw::{RawFile, RawTask};
use super::{MAX_TASKS, Model, Scenario, TaskSpec};

/// Default time step Δt, s (the paper's 50 ms).
const DEFAULT_DT: f64 = 0.05;
/// Default duration limit, s.
const DEFAULT_DURATION: f64 = 60.0;
/// Default goal tolerance, cm (our choice for the paper, see `nsb_core::paper`).
const DEFAULT_GOAL_TOLERANCE: f64 = 0.8;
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
    let model = match &robot.model {
        None => Model::Holonomic,
        Some(m) => match m.get_ref().as_str() {
            "holonomic" => Model::Holonomic,
            other => {
                return Err(src.invalid(
                    Some(m.span()),
                    "robot.model",
                    format!(
                        "unknown robot model `{other}`; expected `holonomic` (the only model so far)"
                    ),
                ));
            }
        },
    };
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
        let clearance = |p: [f64; 2]| (Vector2::from(p) - o.centre()).norm() - o.radius();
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

/// Refuses a key that does not belong to the task's kind.
fn refuse<T>(
    src: &Source<'_>,
    base: &str,
    kind: &str,
    key: &str,
    v: &Option<Spanned<T>>,
) -> Result<(), ScenarioError> {
    match v {
        Some(v) => Err(src.invalid(
            Some(v.span()),
            &format!("{base}.{key}"),
            format!("`{key}` does not apply to a task of kind \"{kind}\""),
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
    let count = earlier
        .iter()
        .filter(|e| e.goal().is_some() == (kind == "goal"))
        .count();
    let (default_name, task) = match kind {
        "goal" => {
            refuse(src, &base, kind, "centre", &t.centre)?;
            refuse(src, &base, kind, "radius", &t.radius)?;
            refuse(src, &base, kind, "d", &t.d)?;
            refuse(src, &base, kind, "thr", &t.thr)?;
            refuse(src, &base, kind, "activation", &t.activation)?;
            refuse(src, &base, kind, "band", &t.band)?;
            refuse(src, &base, kind, "reference", &t.reference)?;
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
        "obstacle" => {
            refuse(src, &base, kind, "position", &t.position)?;
            refuse(src, &base, kind, "max_speed", &t.max_speed)?;
            let centre = src.required(
                &f("centre"),
                &t.centre,
                span.clone(),
                "the obstacle centre [x, y]",
            )?;
            let centre = src.point(&f("centre"), centre)?;
            let radius = src.or(&f("radius"), &t.radius, Bound::NonNegative, 0.0)?;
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
            let rule = rule(src, &base, t, band)?;
            let reference = match &t.reference {
                None => ReferenceVelocity::LowerPriority,
                Some(r) => match r.get_ref().as_str() {
                    "lower_priority" => ReferenceVelocity::LowerPriority,
                    "previous" => ReferenceVelocity::Previous,
                    other => {
                        return Err(src.invalid(
                            Some(r.span()),
                            &f("reference"),
                            format!("unknown reference velocity `{other}`; expected `lower_priority` or `previous`"),
                        ));
                    }
                },
            };
            let o = Obstacle::circle(Vector2::from(centre), radius, d, thr)
                .map_err(|e| core_err("d", e))?
                .with_gain(gain)
                .map_err(|e| core_err("gain", e))?
                .with_rule(rule)
                .with_reference(reference);
            (format!("obstacle{}", count + 1), o.into())
        }
        other => {
            return Err(src.invalid(
                Some(t.kind.span()),
                &f("kind"),
                format!("unknown task kind `{other}`; expected \"goal\" or \"obstacle\""),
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
