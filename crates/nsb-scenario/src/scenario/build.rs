//! From the raw TOML to a validated [`Scenario`]: each table read by its own
//! module ([`super::meta`], [`super::robot`], [`super::simulation`],
//! [`super::task`]), then the checks that involve several of them (the
//! record limit, the goal outside every forbidden zone, exactly one goal).
//! The ranges are those of `docs/scenario-format.md`; nsb-core's
//! constructors check them again.

use super::error::ScenarioError;
use super::limits::Limits;
use super::raw::RawFile;
use super::source::Source;
use super::task::Start;
use super::{Model, Scenario, meta, robot, simulation, task};

/// Parses and validates `text`.
pub(super) fn build(text: &str, origin: &str, limits: &Limits) -> Result<Scenario, ScenarioError> {
    let src = Source { origin, text };
    let raw: RawFile = toml::from_str(text).map_err(|e| ScenarioError::toml(origin, text, &e))?;
    let meta = meta::meta(&src, raw.scenario.as_ref())?;
    let robot = robot::robot(&src, raw.robot.as_ref())?;
    let sim = simulation::simulation(&src, raw.simulation.as_ref())?;
    let list = task::list(&src, raw.tasks.as_ref())?;
    simulation::check_records(&src, &sim, list.get_ref().len(), meta.schemes.len(), limits)?;
    let tasks = task::tasks(&src, list)?;
    let goal = task::goal_index(&src, list, &tasks)?;
    let wheel_limit = matches!(robot.model, Model::Unicycle(u) if u.max_wheel_speed.is_some());
    let start = Start {
        position: robot.start,
        span: robot.start_span,
        capped: robot.speed_limit.is_some() || wheel_limit,
    };
    task::check(&src, list, &tasks, goal, &start, &sim)?;
    Ok(Scenario {
        name: meta.name,
        description: meta.description,
        origin: origin.to_owned(),
        schemes: meta.schemes,
        model: robot.model,
        start: robot.start,
        speed_limit: robot.speed_limit,
        dt: sim.dt,
        duration: sim.duration,
        goal_tolerance: sim.goal_tolerance,
        stall: sim.stall,
        goal: task::goal_position(&tasks[goal]),
        tasks,
    })
}
