//! Scenario files: a robot, a prioritised task list and the schemes to compare,
//! read from TOML (format: `docs/scenario-format.md`), validated, and turned
//! into nsb-core's [`nsb_core::Controller`] and [`nsb_core::sim::Settings`].
//!
//! # Example
//! ```
//! use nsb_scenario::scenario::Scenario;
//! use nsb_core::Scheme;
//! let s = Scenario::from_toml_str(r#"
//!     [robot]
//!     start = [0.0, 0.0]
//!     [[tasks]]
//!     kind = "obstacle"
//!     centre = [20.0, -5.0]
//!     d = 8.0
//!     thr = 10.0
//!     [[tasks]]
//!     kind = "goal"
//!     position = [40.0, -3.0]
//! "#, "<string>").unwrap();
//! assert_eq!(s.schemes(), &[Scheme::Lcs, Scheme::Msc, Scheme::Nsb]);
//! assert_eq!(s.obstacles().len(), 1);
//! assert_eq!(s.goal(), [40.0, -3.0]);
//! ```

mod any;
mod build;
mod error;
mod lidar;
mod limits;
mod locate;
mod meta;
mod model;
mod point;
mod raw;
mod read;
mod robot;
mod shape;
mod simulation;
mod source;
pub(crate) mod swarm;
mod task;
pub(crate) mod team;
mod warning;

use std::path::Path;

use nsb_core::sim::Settings;
use nsb_core::task::{Builtin, Goal, Obstacle, Shape, TaskKind, WallFollow};
use nsb_core::{Controller, Scheme, Tuning};

use crate::robot::PlanarRobot;

pub use any::AnyScenario;
pub use error::{ErrorKind, ScenarioError};
pub use lidar::{LidarSpec, MAX_BEAMS, MAX_POINTS};
pub use limits::{DEFAULT_MAX_RECORDS, Limits};
pub use model::{Model, ModelKind, UnicycleSpec};
use read::parse_file;
pub use read::{MAX_FILE_BYTES, read_text};
pub use warning::Warning;

/// The most tasks a scenario may list (the capacity of [`PlanarController`]).
pub const MAX_TASKS: usize = 64;

/// The most vertices a polygon or polyline of a scenario (or of Python's
/// `nsb.Obstacle`) holds: a 64-point circle outline fits. Every task of a
/// [`PlanarController`] pays for it (about 1 KiB a task; see
/// [`nsb_core::task::outline`]), a small price off a microcontroller.
pub const MAX_VERTICES: usize = 64;

/// A task of a scenario: any built-in planar task, outlines of up to [`MAX_VERTICES`].
pub type PlanarTask = Builtin<f64, 2, MAX_VERTICES>;

/// An obstacle task of a scenario.
pub type PlanarObstacle = Obstacle<f64, 2, MAX_VERTICES>;

/// A wall-following task of a scenario.
pub type PlanarWallFollow = WallFollow<f64, 2, MAX_VERTICES>;

/// An obstacle shape of a scenario.
pub type PlanarShape = Shape<f64, 2, MAX_VERTICES>;

/// The controller a scenario builds: any mix of built-in planar tasks.
pub type PlanarController = Controller<f64, PlanarTask, 2, MAX_TASKS>;

/// One task of the list, in priority order (highest first).
#[derive(Clone, Debug, PartialEq)]
pub struct TaskSpec {
    /// The task's name: used in CSV column names, plot legends and messages.
    pub name: String,
    /// The task, built with nsb-core's validated constructors.
    pub task: PlanarTask,
    /// Its MSC weight and LCS dead-band.
    pub tuning: Tuning<f64>,
}

impl TaskSpec {
    /// The obstacle, for an obstacle task.
    pub fn obstacle(&self) -> Option<&PlanarObstacle> {
        match &self.task {
            Builtin::Obstacle(o) => Some(o),
            _ => None,
        }
    }

    /// The goal, for a goal task.
    pub fn goal(&self) -> Option<&Goal<f64, 2>> {
        match &self.task {
            Builtin::Goal(g) => Some(g),
            _ => None,
        }
    }

    /// The wall-following task, for a `wall_follow` task.
    pub fn wall_follow(&self) -> Option<&PlanarWallFollow> {
        match &self.task {
            Builtin::WallFollow(w) => Some(w),
            _ => None,
        }
    }

    /// The task's kind (its name: `.kind().name()`).
    pub fn kind(&self) -> TaskKind {
        self.task.kind()
    }
}

/// An obstacle's geometry, for plots and reports.
#[derive(Clone, Debug, PartialEq)]
pub struct ObstacleInfo {
    /// The task's name.
    pub name: String,
    /// The task's index in the priority list.
    pub task: usize,
    /// Centre `p_o` of a circle; the representative point of other shapes
    /// (a segment's midpoint, a polygon's vertex mean), at the start.
    pub centre: [f64; 2],
    /// Radius `R` of a circle (0 for a point obstacle), the inflation
    /// radius of other shapes (0 for a segment).
    pub radius: f64,
    /// The shape at the start of a run.
    pub shape: PlanarShape,
    /// The obstacle's own velocity (zero for a fixed obstacle), cm/s.
    pub velocity: [f64; 2],
    /// Desired clearance `d` from the surface (eq. 11): the forbidden zone is `σ < d`.
    pub d: f64,
    /// Detection distance `thr` from the surface (eq. 16).
    pub thr: f64,
}

/// The stall detector of `[simulation]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StallSpec {
    /// The window, s.
    pub window: f64,
    /// The least displacement over a window that counts as progress, cm.
    pub min_displacement: f64,
}

/// A parsed and validated scenario file.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// The scenario's name: `[scenario].name`, else the file stem. Output files
    /// are named `<name>-<scheme>.csv` and so on.
    pub name: String,
    /// `[scenario].description`, empty if not given.
    pub description: String,
    origin: String,
    schemes: Vec<Scheme>,
    model: Model,
    start: [f64; 2],
    speed_limit: Option<f64>,
    /// The robot at its start, built when the file was read.
    robot: PlanarRobot,
    /// Δt, tolerance, duration and stall detector, built when the file was read.
    settings: Settings<f64>,
    stall: Option<StallSpec>,
    tasks: Vec<TaskSpec>,
    /// The index of the goal task in `tasks`.
    goal: usize,
    warnings: Vec<Warning>,
    lidar: Option<LidarSpec>,
}

impl Scenario {
    /// Reads ([`read_text`]) and validates the scenario file at `path`,
    /// within the default [`Limits`].
    pub fn from_path(path: &Path) -> Result<Scenario, ScenarioError> {
        Self::from_path_with(path, &Limits::default())
    }

    /// Reads ([`read_text`]) and validates the scenario file at `path`,
    /// within `limits`.
    pub fn from_path_with(path: &Path, limits: &Limits) -> Result<Scenario, ScenarioError> {
        parse_file(path, limits, Self::from_toml_str_with)
    }

    /// Parses and validates a scenario within the default [`Limits`];
    /// `origin` names the source in messages (a path, or `"<string>"`) and,
    /// if it is a path, gives the default name.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Scenario, ScenarioError> {
        Self::from_toml_str_with(text, origin, &Limits::default())
    }

    /// Parses and validates a scenario within `limits`; `origin` as for
    /// [`Scenario::from_toml_str`].
    pub fn from_toml_str_with(
        text: &str,
        origin: &str,
        limits: &Limits,
    ) -> Result<Scenario, ScenarioError> {
        build::build(text, origin, limits)
    }

    /// Where the scenario was read from.
    pub fn origin(&self) -> &str {
        &self.origin
    }

    /// The schemes the file asks to run (default: lcs, msc, nsb).
    pub fn schemes(&self) -> &[Scheme] {
        &self.schemes
    }

    /// The robot model.
    pub fn model(&self) -> Model {
        self.model
    }

    /// The robot's start position.
    pub fn start(&self) -> [f64; 2] {
        self.start
    }

    /// The saturation of the commanded speed, if any.
    pub fn speed_limit(&self) -> Option<f64> {
        self.speed_limit
    }

    /// The time step Δt.
    pub fn dt(&self) -> f64 {
        self.settings.dt()
    }

    /// The duration limit.
    pub fn duration(&self) -> f64 {
        self.settings.duration()
    }

    /// The distance to the goal at which a run ends.
    pub fn goal_tolerance(&self) -> f64 {
        self.settings.tolerance()
    }

    /// The goal task (the scenario's one task of kind `goal`).
    pub fn goal_task(&self) -> &Goal<f64, 2> {
        match &self.tasks[self.goal].task {
            Builtin::Goal(g) => g,
            _ => unreachable!("build() stores the index of a goal task"),
        }
    }

    /// The goal position at the start of a run (a moving goal moves on from
    /// there at [`Scenario::goal_velocity`]; a run ends where it is then).
    pub fn goal(&self) -> [f64; 2] {
        let p = self.goal_task().target();
        [p.x, p.y]
    }

    /// The goal's own velocity (`[0, 0]` for a fixed goal), cm/s.
    pub fn goal_velocity(&self) -> [f64; 2] {
        let v = self.goal_task().target_velocity();
        [v.x, v.y]
    }

    /// What the file says that is likely a mistake, though valid: a task of
    /// full rank ranked above others (see [`Controller::shadowed`]).
    pub fn warnings(&self) -> &[Warning] {
        &self.warnings
    }

    /// The tasks in priority order, highest first.
    pub fn tasks(&self) -> &[TaskSpec] {
        &self.tasks
    }

    /// The obstacle tasks, in priority order.
    pub fn obstacles(&self) -> Vec<ObstacleInfo> {
        self.tasks
            .iter()
            .enumerate()
            .filter_map(|(i, t)| {
                t.obstacle().map(|o| ObstacleInfo {
                    name: t.name.clone(),
                    task: i,
                    centre: [o.centre().x, o.centre().y],
                    radius: o.radius(),
                    shape: *o.shape(),
                    velocity: [o.velocity().x, o.velocity().y],
                    d: o.desired(),
                    thr: o.detection(),
                })
            })
            .collect()
    }

    /// Exactly the controller the file describes, for `scheme`.
    pub fn controller(&self, scheme: Scheme) -> PlanarController {
        build_controller(scheme, self.speed_limit, &self.tasks)
            .unwrap_or_else(|_| unreachable!("build() built this controller"))
    }

    /// The robot at its start (see [`PlanarRobot::for_scenario`]).
    pub(crate) fn robot(&self) -> PlanarRobot {
        self.robot
    }

    /// `[robot.lidar]`, if given: the robot then sees the obstacles only
    /// through a simulated scan (see [`crate::lidar`]).
    pub fn lidar(&self) -> Option<LidarSpec> {
        self.lidar
    }

    /// The stall detector, if on.
    pub fn stall(&self) -> Option<StallSpec> {
        self.stall
    }

    /// The stall window in steps, `max(1, round(window / Δt))`, if on.
    pub fn stall_steps(&self) -> Option<usize> {
        self.settings.stall().map(|s| s.window())
    }

    /// The simulation settings: Δt, goal tolerance, duration limit and the
    /// stall detector (the goal is the goal task's, wherever it is).
    pub fn settings(&self) -> Settings<f64> {
        self.settings
    }
}

/// The controller of `tasks` under `scheme`: what [`Scenario::controller`]
/// returns, and what [`build::build`] builds once to validate the file, so
/// that every scenario read builds without error.
fn build_controller(
    scheme: Scheme,
    speed_limit: Option<f64>,
    tasks: &[TaskSpec],
) -> Result<PlanarController, nsb_core::Error> {
    let mut c = PlanarController::new(scheme);
    if let Some(limit) = speed_limit {
        c = c.with_speed_limit(limit)?;
    }
    for t in tasks {
        c.push_tuned(t.task, t.tuning)?;
    }
    Ok(c)
}
