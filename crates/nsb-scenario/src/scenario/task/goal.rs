//! `kind = "goal"`: move to goal (eq. 19–22), fixed or moving, and the step
//! size that keeps it from diverging.

use nsb_core::error::Number;
use nsb_core::nalgebra::Vector2;
use nsb_core::task::{Goal, TaskKind};
use nsb_core::{Param, defaults};

use super::super::TaskSpec;
use super::super::error::ScenarioError;
use super::super::simulation::SimulationPart;
use super::entry::Entry;

/// The keys a goal reads besides [`super::entry::EVERY_KIND`].
pub(crate) const KEYS: &[&str] = &["position", "velocity", "max_speed", "gain"];

/// A goal task.
pub(super) fn goal(e: &Entry<'_>) -> Result<crate::PlanarTask, ScenarioError> {
    let (src, t) = (e.src, e.raw);
    e.only(&format!("a task of kind \"{}\"", TaskKind::Goal), KEYS)?;
    let position = src.required(
        &e.field("position"),
        &t.position,
        e.span.clone(),
        "the goal position [x, y]",
    )?;
    let position = src.point(&e.field("position"), position, Param::Position)?;
    let velocity = match &t.velocity {
        Some(v) => Some(src.point(&e.field("velocity"), v, Param::Velocity)?),
        None => None,
    };
    let gain = src.or(&e.field("gain"), &t.gain, Param::Gain, defaults::GAIN)?;
    let max_speed = src.optional(&e.field("max_speed"), &t.max_speed, Param::MaxSpeed)?;
    let keys = [(Param::Position, "position"), (Param::Gain, "gain")];
    let mut goal = Goal::new(Vector2::from(position), gain)
        .map_err(|err| e.core_of(&keys, "position", err))?;
    if let Some(v) = velocity {
        goal = goal
            .with_target_velocity(Vector2::from(v))
            .map_err(|err| e.core("velocity", err))?;
    }
    if let Some(m) = max_speed {
        goal = goal
            .with_max_speed(m)
            .map_err(|err| e.core("max_speed", err))?;
    }
    Ok(goal.into())
}

/// Refuses a goal step that diverges. Away from the obstacles the goal alone
/// moves the robot, and forward Euler multiplies its distance to the goal by
/// `|1 − dt·λ|` each step, with λ the gain (times the weight, under MSC); a
/// moving goal's feed-forward velocity does not change that factor. From
/// `dt·λ = 2` on, each step overshoots the goal by as much as the last or
/// more; with nothing capping the speed (the goal's `max_speed`, or
/// `capped`: the robot's `speed_limit` or a unicycle's `max_wheel_speed`) the
/// position grows until the run diverges.
pub(super) fn check_step(
    e: &Entry<'_>,
    spec: &TaskSpec,
    sim: &SimulationPart,
    capped: bool,
) -> Result<(), ScenarioError> {
    let Some(goal) = spec.goal() else {
        return Ok(());
    };
    let weight = spec.tuning.weight().max(1.0);
    // Each factor within its bound (at most 1e9): the product is finite.
    let step = sim.settings.dt() * goal.gain() * weight;
    if capped || goal.max_speed().is_some() || step < 2.0 {
        return Ok(());
    }
    let (field, span) = match (&sim.dt_span, &e.raw.gain, &e.raw.weight) {
        (Some(dt), _, _) => ("simulation.dt".to_owned(), Some(dt.clone())),
        (None, Some(g), _) => (e.field("gain"), Some(g.span())),
        (None, None, Some(w)) => (e.field("weight"), Some(w.span())),
        (None, None, None) => (e.field("gain"), e.span.clone()),
    };
    Err(e.src.invalid(
        span,
        &field,
        format!(
            "dt × gain × max(1, weight) = {} for the goal task `{}` ({}) must be less \
             than 2 when nothing caps the speed: each step would overshoot the goal by more \
             than the last, until the run diverges; lower dt or gain, or set the \
             goal's max_speed",
            Number(step),
            spec.name,
            e.base
        ),
    ))
}
