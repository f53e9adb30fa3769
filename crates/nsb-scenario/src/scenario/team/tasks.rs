//! A team's `[[tasks]]`: each entry's kind, name and tuning, its keys, and
//! its expansion into the controller's tasks (one per robot for an
//! obstacle, one per pair for keep-apart). The obstacle's keys are read by
//! the one-robot builder, so both formats accept exactly the same obstacles.

use nsb_core::task::Builtin;
use nsb_core::{Param, defaults};

use super::super::error::ScenarioError;
use super::super::source::Source;
use super::super::task::entry::Entry;
use super::super::task::{RawList, entry, obstacle, tuning};
use super::keep_apart;
use super::{MAX_TEAM_TASKS, TeamEntry, TeamMember, TeamTask, TeamTaskKind};

/// The keys each kind reads besides the name, weight and dead-band (an
/// obstacle reads those of [`obstacle::KEYS`] and its shape's).
pub(crate) fn keys(kind: TeamTaskKind) -> &'static [&'static str] {
    match kind {
        TeamTaskKind::Barycenter => &["position", "velocity", "max_speed", "gain"],
        TeamTaskKind::Formation => &["offsets", "gain"],
        TeamTaskKind::KeepApart => keep_apart::KEYS,
        TeamTaskKind::Obstacle => obstacle::KEYS,
        TeamTaskKind::Spread => &["spread", "gain"],
    }
}

/// The list, refused if missing or empty.
pub(super) fn list<'r>(
    src: &Source<'_>,
    raw: Option<&'r RawList>,
) -> Result<&'r RawList, ScenarioError> {
    let empty = format!(
        "the task list is empty; give at least one [[tasks]] entry of kind \"{}\"",
        TeamTaskKind::Barycenter
    );
    match raw {
        Some(t) if !t.get_ref().is_empty() => Ok(t),
        Some(t) => Err(src.invalid(Some(t.span()), "tasks", empty)),
        None => Err(src.invalid(None, "tasks", empty)),
    }
}

/// Every entry in order, and the controller's tasks they expand to.
pub(super) fn tasks(
    src: &Source<'_>,
    list: &RawList,
    robots: usize,
) -> Result<(Vec<TeamEntry>, Vec<TeamMember>), ScenarioError> {
    let mut entries: Vec<TeamEntry> = Vec::new();
    let mut members: Vec<TeamMember> = Vec::new();
    for i in 0..list.get_ref().len() {
        let e = entry(src, list, i);
        let kind: TeamTaskKind = e.kind()?;
        let count = entries.iter().filter(|x| x.kind == kind).count();
        let default = match kind {
            TeamTaskKind::Obstacle | TeamTaskKind::KeepApart => format!("{kind}{}", count + 1),
            _ => kind.name().to_owned(),
        };
        let name = e.name(default, entries.iter().map(|s| s.name.as_str()))?;
        let tuning = tuning(&e)?;
        let tasks = entry_tasks(&e, kind, &name, robots)?;
        if members.len() + tasks.len() > MAX_TEAM_TASKS {
            return Err(src.invalid(
                e.span.clone(),
                "tasks",
                format!(
                    "too many tasks: the entries up to {} make {} tasks of the team's \
                     controller (one per robot for an obstacle, one per pair for \
                     keep_apart), at most {MAX_TEAM_TASKS} allowed",
                    e.base,
                    members.len() + tasks.len()
                ),
            ));
        }
        let start = members.len();
        for (member, task) in tasks {
            if let Some(other) = members.iter().find(|m| m.name == member) {
                return Err(e.src.invalid(
                    e.raw.name.as_ref().map(|n| n.span()).or(e.span.clone()),
                    &e.field("name"),
                    format!(
                        "task name `{member}` is already used by tasks[{}]; names must be unique",
                        other.entry
                    ),
                ));
            }
            members.push(TeamMember {
                name: member,
                entry: i,
                task,
                tuning,
            });
        }
        entries.push(TeamEntry {
            name,
            kind,
            members: start..members.len(),
        });
    }
    Ok((entries, members))
}

/// The controller's tasks of one entry, with their names.
fn entry_tasks(
    e: &Entry<'_>,
    kind: TeamTaskKind,
    name: &str,
    robots: usize,
) -> Result<Vec<(String, TeamTask)>, ScenarioError> {
    let what = format!("a team task of kind \"{kind}\"");
    if kind != TeamTaskKind::Obstacle {
        e.only(&what, keys(kind))?;
    }
    let one = |task| Ok(vec![(name.to_owned(), task)]);
    match kind {
        TeamTaskKind::Barycenter => one(barycenter(e)?),
        TeamTaskKind::Formation => one(formation(e, robots)?),
        TeamTaskKind::Spread => one(spread(e)?),
        TeamTaskKind::Obstacle => {
            let Builtin::Obstacle(o) = obstacle::obstacle(e)? else {
                unreachable!("the obstacle builder builds obstacles")
            };
            // Team tasks hold the core's default capacity.
            let o = o.to_capacity().map_err(|err| {
                e.src.invalid(
                    e.span_of("vertices"),
                    &e.field("vertices"),
                    format!("a team obstacle's outline {err}"),
                )
            })?;
            Ok((0..robots)
                .map(|robot| {
                    let task = TeamTask::Obstacle { robot, obstacle: o };
                    (format!("{name}_r{robot}"), task)
                })
                .collect())
        }
        TeamTaskKind::KeepApart => keep_apart::keep_apart(e, name, robots),
    }
}

fn gain(e: &Entry<'_>) -> Result<f64, ScenarioError> {
    e.src
        .or(&e.field("gain"), &e.raw.gain, Param::Gain, defaults::GAIN)
}

fn barycenter(e: &Entry<'_>) -> Result<TeamTask, ScenarioError> {
    let (src, t) = (e.src, e.raw);
    let position = src.required(
        &e.field("position"),
        &t.position,
        e.span.clone(),
        "the barycenter's goal [x, y]",
    )?;
    let target = src.point(&e.field("position"), position, Param::Position)?;
    let velocity = match &t.velocity {
        Some(v) => src.point(&e.field("velocity"), v, Param::Velocity)?,
        None => [0.0, 0.0],
    };
    Ok(TeamTask::Barycenter {
        target,
        velocity,
        gain: gain(e)?,
        max_speed: src.optional(&e.field("max_speed"), &t.max_speed, Param::MaxSpeed)?,
    })
}

fn formation(e: &Entry<'_>, robots: usize) -> Result<TeamTask, ScenarioError> {
    let src = e.src;
    let raw = src.required(
        &e.field("offsets"),
        &e.raw.offsets,
        e.span.clone(),
        "the shape: offsets = [[x, y], ...], one per robot",
    )?;
    let given = raw.get_ref().len();
    if given != robots {
        return Err(src.invalid(
            Some(raw.span()),
            &e.field("offsets"),
            format!("{given} offsets given; the team has {robots} robots, give one offset each"),
        ));
    }
    let mut offsets = Vec::with_capacity(given);
    for (i, p) in raw.get_ref().iter().enumerate() {
        offsets.push(src.point(&e.field(&format!("offsets[{i}]")), p, Param::Position)?);
    }
    Ok(TeamTask::Formation {
        offsets,
        gain: gain(e)?,
    })
}

fn spread(e: &Entry<'_>) -> Result<TeamTask, ScenarioError> {
    let src = e.src;
    let raw = src.required(
        &e.field("spread"),
        &e.raw.spread,
        e.span.clone(),
        "the desired spread σ_v,d (mean squared distance to the barycenter)",
    )?;
    Ok(TeamTask::Spread {
        desired: src.number(&e.field("spread"), raw, Param::Spread)?,
        gain: gain(e)?,
    })
}
