//! The checks of a team scenario that involve several of its parts: one
//! barycenter and at most one formation, robots that start apart and
//! outside every obstacle, a goal each robot's place can be reached at,
//! a start that is not already the end, and steps that do not diverge.

use nsb_core::error::Number;
use nsb_core::nalgebra::Vector2;

use super::super::error::ScenarioError;
use super::super::simulation::SimulationPart;
use super::super::source::Source;
use super::super::task::{RawList, entry};
use super::robots::TeamPart;
use super::{TeamEntry, TeamMember, TeamTask, TeamTaskKind, centred};

/// The member index of the one barycenter task and of the formation, if any.
pub(super) fn roles(
    src: &Source<'_>,
    list: &RawList,
    entries: &[TeamEntry],
) -> Result<(usize, Option<usize>), ScenarioError> {
    let of = |kind| -> Vec<usize> {
        (0..entries.len())
            .filter(|&i| entries[i].kind == kind)
            .collect()
    };
    let (bary, form) = (of(TeamTaskKind::Barycenter), of(TeamTaskKind::Formation));
    // The second entry of a kind there must be at most one of.
    let twice = |which: &[usize], kind: TeamTaskKind, rule: &str| {
        let second = which[1];
        src.invalid(
            Some(list.get_ref()[second].span()),
            &format!("tasks[{second}].kind"),
            format!("{} {kind} tasks given; {rule}", which.len()),
        )
    };
    let barycenter = match bary.as_slice() {
        [b] => entries[*b].members.start,
        [] => {
            return Err(src.invalid(
                Some(list.span()),
                "tasks",
                format!(
                    "no task of kind \"{}\"; exactly one barycenter task is required (the run \
                     ends when the barycenter reaches its goal)",
                    TeamTaskKind::Barycenter
                ),
            ));
        }
        _ => {
            return Err(twice(
                &bary,
                TeamTaskKind::Barycenter,
                "exactly one barycenter task is allowed (the run ends when it arrives)",
            ));
        }
    };
    let formation = match form.as_slice() {
        [] => None,
        [f] => Some(entries[*f].members.start),
        _ => {
            return Err(twice(
                &form,
                TeamTaskKind::Formation,
                "at most one formation task is allowed (its error ends the run)",
            ));
        }
    };
    Ok((barycenter, formation))
}

/// The obstacles of `members`, one per obstacle entry (each robot has the
/// same), with the entry's index and name.
fn obstacles<'m>(
    entries: &'m [TeamEntry],
    members: &'m [TeamMember],
) -> impl Iterator<Item = (usize, &'m str, &'m nsb_core::task::Obstacle<f64, 2>)> {
    entries
        .iter()
        .enumerate()
        .filter_map(|(i, e)| match &members.get(e.members.start)?.task {
            TeamTask::Obstacle { obstacle, .. } => Some((i, e.name.as_str(), obstacle)),
            _ => None,
        })
}

/// Refuses robots that start inside an obstacle, on one another, or (with a
/// `radius`) overlapping.
pub(super) fn starts(
    src: &Source<'_>,
    team: &TeamPart,
    entries: &[TeamEntry],
    members: &[TeamMember],
) -> Result<(), ScenarioError> {
    for (r, start) in team.starts.iter().enumerate() {
        let at = || Some(team.start_spans[r].clone());
        let field = format!("team.starts[{r}]");
        for (i, name, o) in obstacles(entries, members) {
            let s = o.shape().nearest(&Vector2::from(*start)).clearance;
            if s <= 0.0 {
                return Err(src.invalid(
                    at(),
                    &field,
                    format!(
                        "robot {r} starts inside obstacle `{name}` (tasks[{i}]): distance to \
                         its surface {}",
                        Number(s)
                    ),
                ));
            }
        }
        for (q, other) in team.starts[..r].iter().enumerate() {
            let apart = (Vector2::from(*start) - Vector2::from(*other)).norm();
            let least = team.radius.map_or(0.0, |radius| 2.0 * radius);
            if apart == 0.0 {
                return Err(src.invalid(
                    at(),
                    &field,
                    format!("robots {q} and {r} start at the same point"),
                ));
            }
            if apart < least {
                return Err(src.invalid(
                    at(),
                    &field,
                    format!(
                        "robots {q} and {r} start {} apart, less than 2 × radius = {}: they overlap",
                        Number(apart),
                        Number(least)
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// Where each robot ends up when the team has arrived: the barycenter's
/// target plus its offset in the shape (for a fixed target and a formation).
fn places(target: [f64; 2], shape: &[[f64; 2]]) -> Vec<Vector2<f64>> {
    shape
        .iter()
        .map(|s| Vector2::new(target[0] + s[0], target[1] + s[1]))
        .collect()
}

/// What [`goal`] reads of the scenario.
pub(super) struct Goal<'a> {
    pub barycenter: usize,
    pub formation: Option<usize>,
    pub entries: &'a [TeamEntry],
    pub members: &'a [TeamMember],
    pub tolerance: f64,
    pub formation_tolerance: f64,
}

/// Refuses a goal at which a robot's place lies inside a forbidden zone, and
/// a team that starts where the run would end.
pub(super) fn goal(
    src: &Source<'_>,
    list: &RawList,
    team: &TeamPart,
    g: &Goal<'_>,
) -> Result<(), ScenarioError> {
    let TeamTask::Barycenter {
        target, velocity, ..
    } = &g.members[g.barycenter].task
    else {
        return Ok(());
    };
    let entry_index = g.members[g.barycenter].entry;
    let at = list.get_ref()[entry_index]
        .get_ref()
        .position
        .as_ref()
        .map(|p| p.span());
    let shape = g.formation.and_then(|f| match &g.members[f].task {
        TeamTask::Formation { offsets, .. } => Some(centred(offsets)),
        _ => None,
    });
    if let (Some(shape), [0.0, 0.0]) = (&shape, velocity) {
        for (r, place) in places(*target, shape).iter().enumerate() {
            for (i, name, o) in obstacles(g.entries, g.members) {
                let c = o.shape().nearest(place).clearance;
                if c < o.desired() {
                    return Err(src.invalid(
                        at.clone(),
                        &format!("tasks[{entry_index}].position"),
                        format!(
                            "robot {r}'s place at the goal (the barycenter's goal plus its \
                             formation offset) lies inside the forbidden zone of obstacle \
                             `{name}` (tasks[{i}]): its clearance is {}, less than d = {}; \
                             move the goal, the shape or the obstacle",
                            Number(c),
                            Number(o.desired())
                        ),
                    ));
                }
            }
        }
    }
    let n = team.starts.len() as f64;
    let mean = team
        .starts
        .iter()
        .fold(Vector2::zeros(), |m, p| m + Vector2::from(*p))
        / n;
    let to_goal = (Vector2::from(*target) - mean).norm();
    let shape_error = shape.map_or(0.0, |shape| {
        let relative = centred(&team.starts);
        relative
            .iter()
            .zip(&shape)
            .map(|(p, s)| (p[0] - s[0]).powi(2) + (p[1] - s[1]).powi(2))
            .sum::<f64>()
            .sqrt()
    });
    if to_goal < g.tolerance && shape_error < g.formation_tolerance {
        return Err(src.invalid(
            Some(team.starts_span.clone()),
            "team.starts",
            format!(
                "the team starts where the run ends: its barycenter is {} from the goal \
                 (goal_tolerance = {}) and its formation error is {} (formation_tolerance \
                 = {}); there is nothing to simulate",
                Number(to_goal),
                Number(g.tolerance),
                Number(shape_error),
                Number(g.formation_tolerance)
            ),
        ));
    }
    Ok(())
}

/// Refuses a barycenter or formation step that diverges. Alone, either task
/// multiplies its error by `1 − dt·λ` each step (the barycenter moves by
/// the same `w` for every robot; the formation's velocity has zero mean, so
/// `J_f v_f = v_f`), and from `dt·λ = 2` on each step overshoots by as much
/// as the last or more; the barycenter's `max_speed` or the team's
/// `speed_limit` bounds the speed instead.
pub(super) fn steps(
    src: &Source<'_>,
    list: &RawList,
    members: &[TeamMember],
    sim: &SimulationPart,
    capped: bool,
) -> Result<(), ScenarioError> {
    if capped {
        return Ok(());
    }
    for m in members {
        let (gain, what) = match &m.task {
            TeamTask::Barycenter {
                gain,
                max_speed: None,
                ..
            } => (*gain, " or the barycenter's max_speed"),
            TeamTask::Formation { gain, .. } => (*gain, ""),
            _ => continue,
        };
        let step = sim.settings.dt() * gain * m.tuning.weight().max(1.0);
        if step < 2.0 {
            continue;
        }
        let e = entry(src, list, m.entry);
        let (field, span) = match (&sim.dt_span, &e.raw.gain, &e.raw.weight) {
            (Some(dt), _, _) => ("simulation.dt".to_owned(), Some(dt.clone())),
            (None, Some(g), _) => (e.field("gain"), Some(g.span())),
            (None, None, Some(w)) => (e.field("weight"), Some(w.span())),
            (None, None, None) => (e.field("gain"), e.span.clone()),
        };
        return Err(src.invalid(
            span,
            &field,
            format!(
                "dt × gain × max(1, weight) = {} for the task `{}` ({}) must be less than 2 \
                 when nothing caps the speed: each step would overshoot by more than the \
                 last, until the run diverges; lower dt or gain, or set the team's \
                 speed_limit{what}",
                Number(step),
                m.name,
                e.base
            ),
        ));
    }
    Ok(())
}
