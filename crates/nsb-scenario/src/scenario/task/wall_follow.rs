//! `kind = "wall_follow"`: follow the surface of an obstacle listed above.

use nsb_core::task::{Builtin, WallFollow};

use super::super::TaskSpec;
use super::super::error::ScenarioError;
use super::super::source::Bound;
use super::entry::Entry;

/// Default half-angle of the wall-following cone, rad.
const DEFAULT_CONE: f64 = 0.5;

/// The keys a wall-following task reads besides [`super::entry::EVERY_KIND`].
pub(crate) const KEYS: &[&str] = &["obstacle", "engage", "speed", "cone"];

const ORDER: &str = "wall_follow must be listed below (after) the obstacle task it follows";

/// A wall-following task around an obstacle of `earlier`.
pub(super) fn wall_follow(
    e: &Entry<'_>,
    earlier: &[TaskSpec],
) -> Result<Builtin<f64, 2>, ScenarioError> {
    let (src, t) = (e.src, e.raw);
    e.only("a task of kind \"wall_follow\"", KEYS)?;
    let found = followed(e, earlier)?;
    let r_span = t.obstacle.as_ref().map(|r| r.span());
    let Some(o) = earlier[found].obstacle() else {
        return Err(src.invalid(
            r_span,
            &e.field("obstacle"),
            format!(
                "tasks[{found}] (`{}`) is a task of kind \"{}\", not an obstacle",
                earlier[found].name,
                earlier[found].kind()
            ),
        ));
    };
    let engage = src.or(
        &e.field("engage"),
        &t.engage,
        Bound::Positive,
        o.detection(),
    )?;
    let speed_raw = src.required(
        &e.field("speed"),
        &t.speed,
        e.span.clone(),
        "the wall-following speed (cm/s, > 0)",
    )?;
    let speed = src.number(&e.field("speed"), speed_raw, Bound::Positive)?;
    let cone = cone(e)?;
    let w = WallFollow::new(*o.shape(), engage, speed, cone)
        .and_then(|w| w.with_velocity(o.velocity()))
        .map_err(|err| e.core("engage", err))?;
    Ok(w.into())
}

/// The index in `earlier` of the task `obstacle` names, by name or index.
fn followed(e: &Entry<'_>, earlier: &[TaskSpec]) -> Result<usize, ScenarioError> {
    let src = e.src;
    let r = src.required(
        &e.field("obstacle"),
        &e.raw.obstacle,
        e.span.clone(),
        "the obstacle to follow, by task name (\"box\") or task index (0)",
    )?;
    let refuse = |problem: String| src.invalid(Some(r.span()), &e.field("obstacle"), problem);
    match r.get_ref() {
        toml::Value::String(name) => {
            earlier.iter().position(|t| &t.name == name).ok_or_else(|| {
                refuse(format!(
                    "no obstacle task named `{name}` above this task; {ORDER}"
                ))
            })
        }
        toml::Value::Integer(k) => usize::try_from(*k)
            .ok()
            .filter(|&k| k < earlier.len())
            .ok_or_else(|| {
                refuse(match earlier.len() {
                    0 => format!("no task with index {k} above this task (none is); {ORDER}"),
                    n => format!(
                        "no task with index {k} above this task (indices 0 to {} are); {ORDER}",
                        n - 1
                    ),
                })
            }),
        _ => Err(refuse(
            "expected a task name (string) or a task index (integer)".into(),
        )),
    }
}

/// The half-angle of the cone, in (0, π/2].
fn cone(e: &Entry<'_>) -> Result<f64, ScenarioError> {
    let cone = e
        .src
        .or(&e.field("cone"), &e.raw.cone, Bound::Positive, DEFAULT_CONE)?;
    if cone > std::f64::consts::FRAC_PI_2 {
        return Err(e.src.invalid(
            e.raw.cone.as_ref().map(|c| c.span()),
            &e.field("cone"),
            format!("{cone} is out of range; allowed range: (0, π/2] rad"),
        ));
    }
    Ok(cone)
}
