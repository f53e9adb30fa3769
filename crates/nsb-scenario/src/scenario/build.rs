//! From the raw TOML to a validated [`Scenario`]: each table read by its own
//! module ([`super::meta`], [`super::robot`], [`super::simulation`],
//! [`super::task`]), then the checks that involve several of them (the
//! record limit, the goal outside every forbidden zone, exactly one goal).
//! Every value is checked against its [`nsb_core::Param::bound`] as it is
//! read, and the robot, the settings and the controller are built once with
//! nsb-core's constructors, so that what passes is what the core accepts.

use nsb_core::{Param, Scheme};

use super::error::ScenarioError;
use super::limits::Limits;
use super::locate::line_column;
use super::raw::{RawFile, RawRobot};
use super::source::Source;
use super::task::{RawList, Start};
use super::{
    Model, PlanarController, Scenario, TaskSpec, Warning, build_controller, lidar, meta, robot,
    simulation, task,
};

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
        span: robot.start_span.clone(),
        capped: robot.speed_limit.is_some() || wheel_limit,
    };
    task::check(&src, list, &tasks, goal, &start, &sim)?;
    let spans: Vec<_> = list.get_ref().iter().map(|t| t.span()).collect();
    let lidar = lidar::lidar(&src, raw.robot.as_ref(), &tasks, &spans)?;
    let controller = controller(&src, &raw, list, robot.speed_limit, &tasks)?;
    Ok(Scenario {
        name: meta.name,
        description: meta.description,
        origin: origin.to_owned(),
        schemes: meta.schemes,
        model: robot.model,
        start: robot.start,
        speed_limit: robot.speed_limit,
        robot: robot.robot,
        settings: sim.settings,
        stall: sim.stall,
        warnings: shadowed(&src, list, &tasks, &controller),
        goal,
        tasks,
        lidar,
    })
}

/// The controller the scenario describes, built once so that
/// [`Scenario::controller`] cannot fail.
fn controller(
    src: &Source<'_>,
    raw: &RawFile,
    list: &RawList,
    speed_limit: Option<f64>,
    tasks: &[TaskSpec],
) -> Result<PlanarController, ScenarioError> {
    build_controller(Scheme::Nsb, speed_limit, tasks).map_err(|e| match e.param() {
        Some(Param::SpeedLimit) => {
            let robot = raw.robot.as_ref().map(|r| r.get_ref());
            let span = robot
                .and_then(|r: &RawRobot| r.speed_limit.as_ref())
                .map(|v| v.span());
            src.invalid(span, "robot.speed_limit", e.to_string())
        }
        _ => src.invalid(Some(list.span()), "tasks", e.to_string()),
    })
}

/// A task of full rank above others: NSB passes nothing below it.
fn shadowed(
    src: &Source<'_>,
    list: &RawList,
    tasks: &[TaskSpec],
    controller: &PlanarController,
) -> Vec<Warning> {
    let Some((i, below)) = controller.shadowed() else {
        return Vec::new();
    };
    let tasks_below = if below == 1 {
        "the 1 task below it is".to_owned()
    } else {
        format!("the {below} tasks below it are")
    };
    vec![Warning {
        origin: src.origin.to_owned(),
        position: line_column(src.text, list.get_ref()[i].get_ref().kind.span().start),
        field: format!("tasks[{i}]"),
        message: format!(
            "task `{}` has full rank (its null space is {{0}}): under NSB {tasks_below} \
             ignored; list it last",
            tasks[i].name
        ),
    }]
}
