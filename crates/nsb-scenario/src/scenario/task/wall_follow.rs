//! `kind = "wall_follow"`: follow the surface of an obstacle listed above.

use nsb_core::task::{TaskKind, WallFollow};
use nsb_core::{Param, defaults};

use super::super::TaskSpec;
use super::super::error::ScenarioError;
use super::entry::Entry;

/// The keys a wall-following task reads besides [`super::entry::EVERY_KIND`].
pub(crate) const KEYS: &[&str] = &["obstacle", "engage", "speed", "cone"];

const ORDER: &str = "wall_follow must be listed below (after) the obstacle task it follows";

/// A wall-following task around an obstacle of `earlier`.
pub(super) fn wall_follow(
    e: &Entry<'_>,
    earlier: &[TaskSpec],
) -> Result<crate::PlanarTask, ScenarioError> {
    let (src, t) = (e.src, e.raw);
    e.only(
        &format!("a task of kind \"{}\"", TaskKind::WallFollow),
        KEYS,
    )?;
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
    // Engages by default where the obstacle's detection zone begins.
    let engage = src.or(&e.field("engage"), &t.engage, Param::Engage, o.detection())?;
    let speed_raw = src.required(
        &e.field("speed"),
        &t.speed,
        e.span.clone(),
        "the wall-following speed (cm/s, > 0)",
    )?;
    let speed = src.number(&e.field("speed"), speed_raw, Param::WallSpeed)?;
    let cone = src.or(&e.field("cone"), &t.cone, Param::Cone, defaults::CONE)?;
    let keys = [
        (Param::Engage, "engage"),
        (Param::WallSpeed, "speed"),
        (Param::Cone, "cone"),
    ];
    let w = WallFollow::new(*o.shape(), engage, speed, cone)
        .map_err(|err| e.core_of(&keys, "engage", err))?
        // The obstacle's velocity, checked when the obstacle was read.
        .with_velocity(o.velocity())
        .map_err(|err| e.core("obstacle", err))?;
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
