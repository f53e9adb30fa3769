//! `[[tasks]]`: the task list, each entry's kind, name and tuning, the
//! one-goal rule and the geometry no scheme could cope with. One builder per
//! kind: [`goal`], [`obstacle`], [`wall_follow`].

pub(super) mod entry;
mod goal;
pub(super) mod obstacle;
mod wall_follow;

#[cfg(test)]
mod tests;

use std::ops::Range;

use nsb_core::error::Number;
use nsb_core::nalgebra::Vector2;
use nsb_core::task::TaskKind;
use nsb_core::{Param, Tuning, defaults};
use toml::Spanned;

use super::error::ScenarioError;
use super::raw::RawTask;
use super::simulation::SimulationPart;
use super::source::Source;
use super::{MAX_TASKS, TaskSpec};
use entry::Entry;

/// The task list as the file gives it.
pub(super) type RawList = Spanned<Vec<Spanned<RawTask>>>;

/// The list, refused if missing, empty or longer than [`MAX_TASKS`].
pub(super) fn list<'r>(
    src: &Source<'_>,
    raw: Option<&'r RawList>,
) -> Result<&'r RawList, ScenarioError> {
    let empty = "the task list is empty; give at least one [[tasks]] entry of kind \"goal\"";
    let list = match raw {
        Some(t) if !t.get_ref().is_empty() => t,
        Some(t) => return Err(src.invalid(Some(t.span()), "tasks", empty.into())),
        None => return Err(src.invalid(None, "tasks", empty.into())),
    };
    let n = list.get_ref().len();
    if n > MAX_TASKS {
        return Err(src.invalid(
            Some(list.get_ref()[MAX_TASKS].span()),
            "tasks",
            format!("too many tasks: {n} given, at most {MAX_TASKS} allowed"),
        ));
    }
    Ok(list)
}

/// Builds every task in order: a task can refer only to those above it.
pub(super) fn tasks(src: &Source<'_>, list: &RawList) -> Result<Vec<TaskSpec>, ScenarioError> {
    let mut tasks = Vec::with_capacity(list.get_ref().len());
    for i in 0..list.get_ref().len() {
        let spec = task(&entry(src, list, i), &tasks)?;
        tasks.push(spec);
    }
    Ok(tasks)
}

/// Entry `i` of `list` (the team format reads the same entries).
pub(super) fn entry<'a>(src: &'a Source<'a>, list: &'a RawList, i: usize) -> Entry<'a> {
    let t = &list.get_ref()[i];
    Entry {
        src,
        base: format!("tasks[{i}]"),
        span: Some(t.span()),
        raw: t.get_ref(),
    }
}

/// The entry's MSC weight and LCS dead-band, read by every kind.
pub(super) fn tuning(e: &Entry<'_>) -> Result<Tuning<f64>, ScenarioError> {
    let (src, t) = (e.src, e.raw);
    let weight = src.or(
        &e.field("weight"),
        &t.weight,
        Param::Weight,
        defaults::WEIGHT,
    )?;
    let dead_band = src.or(
        &e.field("dead_band"),
        &t.dead_band,
        Param::DeadBand,
        defaults::DEAD_BAND,
    )?;
    let keys = [(Param::Weight, "weight"), (Param::DeadBand, "dead_band")];
    Tuning::new(weight, dead_band).map_err(|err| e.core_of(&keys, "weight", err))
}

fn task(e: &Entry<'_>, earlier: &[TaskSpec]) -> Result<TaskSpec, ScenarioError> {
    let tuning = tuning(e)?;
    let kind: TaskKind = e.kind()?;
    let count = earlier.iter().filter(|s| s.kind() == kind).count();
    let (default_name, task) = match kind {
        TaskKind::Goal => (kind.name().to_owned(), goal::goal(e)?),
        TaskKind::Obstacle => (format!("{kind}{}", count + 1), obstacle::obstacle(e)?),
        TaskKind::WallFollow => (
            format!("{kind}{}", count + 1),
            wall_follow::wall_follow(e, earlier)?,
        ),
    };
    let name = e.name(default_name, earlier.iter().map(|s| s.name.as_str()))?;
    Ok(TaskSpec { name, task, tuning })
}

/// The index of the one goal task: the run ends when the robot reaches it.
pub(super) fn goal_index(
    src: &Source<'_>,
    list: &RawList,
    tasks: &[TaskSpec],
) -> Result<usize, ScenarioError> {
    let goals: Vec<usize> = (0..tasks.len())
        .filter(|&i| tasks[i].goal().is_some())
        .collect();
    match goals.as_slice() {
        [g] => Ok(*g),
        [] => Err(src.invalid(
            Some(list.span()),
            "tasks",
            format!(
                "no task of kind \"{}\"; exactly one goal task is required (the run ends there)",
                TaskKind::Goal
            ),
        )),
        [_, second, ..] => Err(src.invalid(
            Some(list.get_ref()[*second].span()),
            &format!("tasks[{second}].kind"),
            format!(
                "{} goal tasks given; exactly one goal task is allowed (the run ends there)",
                goals.len()
            ),
        )),
    }
}

/// Where the robot starts, for the checks that involve it.
pub(super) struct Start {
    pub position: [f64; 2],
    pub span: Range<usize>,
    /// Whether the robot caps its own speed (`speed_limit`, a wheel limit).
    pub capped: bool,
}

/// Refuses geometry no scheme could cope with, and a goal step that diverges:
/// a goal inside a forbidden zone, a start inside an obstacle or already at
/// the goal.
pub(super) fn check(
    src: &Source<'_>,
    list: &RawList,
    tasks: &[TaskSpec],
    goal: usize,
    start: &Start,
    sim: &SimulationPart,
) -> Result<(), ScenarioError> {
    let Some(target) = tasks[goal].goal().map(|g| g.target()) else {
        return Ok(());
    };
    let goal_span = list.get_ref()[goal]
        .get_ref()
        .position
        .as_ref()
        .map(|p| p.span());
    for (i, t) in tasks.iter().enumerate() {
        let Some(o) = t.obstacle() else { continue };
        let clearance = |p: &Vector2<f64>| o.shape().nearest(p).clearance;
        let g = clearance(&target);
        if g < o.desired() {
            return Err(src.invalid(
                goal_span.clone(),
                &format!("tasks[{goal}].position"),
                format!(
                    "the goal lies inside the forbidden zone of obstacle `{}` (tasks[{i}]): \
                     its clearance is {}, less than d = {}; move the goal or the obstacle",
                    t.name,
                    Number(g),
                    Number(o.desired())
                ),
            ));
        }
        let s = clearance(&Vector2::from(start.position));
        if s <= 0.0 {
            return Err(src.invalid(
                Some(start.span.clone()),
                "robot.start",
                format!(
                    "the start lies inside obstacle `{}` (tasks[{i}]): distance to its surface {}",
                    t.name,
                    Number(s)
                ),
            ));
        }
    }
    check_start(src, start, target, sim.settings.tolerance())?;
    goal::check_step(&entry(src, list, goal), &tasks[goal], sim, start.capped)
}

/// Refuses a start already within the goal tolerance.
fn check_start(
    src: &Source<'_>,
    start: &Start,
    goal: Vector2<f64>,
    tolerance: f64,
) -> Result<(), ScenarioError> {
    let to_goal = (goal - Vector2::from(start.position)).norm();
    if to_goal < tolerance {
        return Err(src.invalid(
            Some(start.span.clone()),
            "robot.start",
            format!(
                "the start is already within goal_tolerance = {} of the goal \
                 (distance {}); there is nothing to simulate",
                Number(tolerance),
                Number(to_goal)
            ),
        ));
    }
    Ok(())
}
