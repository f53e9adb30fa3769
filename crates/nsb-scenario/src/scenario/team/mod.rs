//! Team scenarios: `[team]` instead of `[robot]`, a team of 2 to 8 planar
//! robots controlled as one configuration `p = [p₁; …; pₙ] ∈ R^{2n}` by
//! nsb-core's team tasks (format: `docs/scenario-format.md`, "Teams").
//!
//! A `[[tasks]]` entry is one task of the priority list, or several of
//! nsb-core's: an `obstacle` entry is one
//! [`RobotObstacle`](nsb_core::task::team::RobotObstacle) per robot, a
//! `keep_apart` entry one [`KeepApart`](nsb_core::task::team::KeepApart) per
//! pair. Those are the scenario's [`TeamMember`]s, in priority order.
//!
//! # Example
//! ```
//! use nsb_scenario::team::TeamScenario;
//! let s = TeamScenario::from_toml_str(r#"
//!     [team]
//!     starts = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]
//!     [[tasks]]
//!     kind = "obstacle"
//!     centre = [30.0, 2.0]
//!     radius = 3.0
//!     d = 2.0
//!     thr = 4.0
//!     [[tasks]]
//!     kind = "keep_apart"
//!     d = 2.0
//!     thr = 3.0
//!     [[tasks]]
//!     kind = "formation"
//!     offsets = [[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0]]
//!     [[tasks]]
//!     kind = "barycenter"
//!     position = [60.0, 2.0]
//! "#, "<string>").unwrap();
//! assert_eq!(s.robots(), 4);
//! // 4 robot obstacles, 6 pairs, the formation and the barycenter.
//! assert_eq!(s.members().len(), 4 + 6 + 1 + 1);
//! assert_eq!(s.members()[5].name, "keep_apart1_0_2");
//! assert_eq!(s.goal(), [60.0, 2.0]);
//! ```

mod build;
mod check;
mod keep_apart;
mod kind;
mod raw;
mod robots;
mod tasks;

use std::ops::Range;
use std::path::Path;

use nsb_core::activation::Rule;
use nsb_core::sim::Settings;
use nsb_core::task::Obstacle;
use nsb_core::{Scheme, Tuning};

use super::read::parse_file;
use super::{Limits, ObstacleInfo, ScenarioError, StallSpec};

pub use kind::TeamTaskKind;

/// The fewest robots a team scenario may have.
pub const MIN_ROBOTS: usize = 2;
/// The most robots a team scenario may have (each team size is a
/// controller of its own, `N = 2n`, compiled in).
pub const MAX_ROBOTS: usize = 8;
/// The most tasks a team's controller holds, after the entries are
/// expanded (one per robot for an obstacle, one per pair for keep-apart).
pub const MAX_TEAM_TASKS: usize = 64;

/// One task of a team's controller, as the file gives it. It holds planar
/// values only, so that one type serves every team size; it is built into
/// nsb-core's [`Team<f64, N>`](nsb_core::task::team::Team) for the team's
/// `N = 2n` ([`TeamTask::build`]).
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum TeamTask {
    /// The barycenter to `target` ([`nsb_core::task::team::Barycenter`]).
    Barycenter {
        /// The target `σ_b,d` at the start.
        target: [f64; 2],
        /// The target's own velocity `σ̇_b,d` (zero for a fixed goal).
        velocity: [f64; 2],
        /// The gain λ.
        gain: f64,
        /// The saturation of the barycenter's velocity, if any.
        max_speed: Option<f64>,
    },
    /// Each robot at its offset from the barycenter ([`nsb_core::task::team::Formation`]).
    Formation {
        /// One offset per robot, as given (the core re-centres them on their mean).
        offsets: Vec<[f64; 2]>,
        /// The gain λ.
        gain: f64,
    },
    /// The team's spread ([`nsb_core::task::team::Spread`]).
    Spread {
        /// The desired spread `σ_v,d`, a squared length.
        desired: f64,
        /// The gain λ.
        gain: f64,
    },
    /// Robot `robot` avoids `obstacle` ([`nsb_core::task::team::RobotObstacle`]).
    Obstacle {
        /// The robot.
        robot: usize,
        /// The obstacle task, as a one-robot scenario gives it.
        obstacle: Obstacle<f64, 2>,
    },
    /// Robots `robots.0` and `robots.1` keep at least `d` apart
    /// ([`nsb_core::task::team::KeepApart`]).
    KeepApart {
        /// The two robots.
        robots: (usize, usize),
        /// The least distance `d`.
        d: f64,
        /// The detection distance `thr`.
        thr: f64,
        /// The gain λ.
        gain: f64,
        /// The activation rule.
        rule: Rule<f64>,
    },
}

/// One task of the team's controller, in priority order.
#[derive(Clone, Debug, PartialEq)]
pub struct TeamMember {
    /// The task's name: the entry's, with `_r<i>` for robot `i`'s obstacle
    /// and `_<i>_<j>` for the pair `(i, j)` of a keep-apart entry. Used in
    /// CSV column names and messages.
    pub name: String,
    /// The index of the `[[tasks]]` entry it comes from.
    pub entry: usize,
    /// The task.
    pub task: TeamTask,
    /// The entry's MSC weight and LCS dead-band.
    pub tuning: Tuning<f64>,
}

/// One `[[tasks]]` entry of a team scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct TeamEntry {
    /// The entry's name.
    pub name: String,
    /// Its kind.
    pub kind: TeamTaskKind,
    /// Its tasks: indices into [`TeamScenario::members`].
    pub members: Range<usize>,
}

/// A parsed and validated team scenario file.
#[derive(Clone, Debug, PartialEq)]
pub struct TeamScenario {
    /// The scenario's name (`[scenario].name`, else the file stem).
    pub name: String,
    /// `[scenario].description`, empty if not given.
    pub description: String,
    origin: String,
    schemes: Vec<Scheme>,
    starts: Vec<[f64; 2]>,
    speed_limit: Option<f64>,
    radius: Option<f64>,
    formation_tolerance: f64,
    settings: Settings<f64>,
    stall: Option<StallSpec>,
    entries: Vec<TeamEntry>,
    members: Vec<TeamMember>,
    /// The member index of the barycenter task.
    barycenter: usize,
    /// The member index of the formation task, if any.
    formation: Option<usize>,
}

impl TeamScenario {
    /// Reads and validates the team scenario file at `path`, within the default [`Limits`].
    pub fn from_path(path: &Path) -> Result<TeamScenario, ScenarioError> {
        Self::from_path_with(path, &Limits::default())
    }

    /// Reads and validates the team scenario file at `path`, within `limits`.
    pub fn from_path_with(path: &Path, limits: &Limits) -> Result<TeamScenario, ScenarioError> {
        parse_file(path, limits, Self::from_toml_str_with)
    }

    /// Parses and validates a team scenario within the default [`Limits`];
    /// `origin` names the source in messages and gives the default name.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<TeamScenario, ScenarioError> {
        Self::from_toml_str_with(text, origin, &Limits::default())
    }

    /// Parses and validates a team scenario within `limits`.
    pub fn from_toml_str_with(
        text: &str,
        origin: &str,
        limits: &Limits,
    ) -> Result<TeamScenario, ScenarioError> {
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

    /// How many robots the team has, `n` (the controller's `N` is `2n`).
    pub fn robots(&self) -> usize {
        self.starts.len()
    }

    /// Each robot's start.
    pub fn starts(&self) -> &[[f64; 2]] {
        &self.starts
    }

    /// The per-robot speed limit (nsb-core's whole-command scaling,
    /// [`Controller::with_robot_speed_limit`](nsb_core::Controller::with_robot_speed_limit)), if any.
    pub fn speed_limit(&self) -> Option<f64> {
        self.speed_limit
    }

    /// The robots' radius, if given: two robots closer than twice it collide.
    pub fn radius(&self) -> Option<f64> {
        self.radius
    }

    /// The time step Δt.
    pub fn dt(&self) -> f64 {
        self.settings.dt()
    }

    /// The duration limit.
    pub fn duration(&self) -> f64 {
        self.settings.duration()
    }

    /// The distance of the barycenter to its target at which a run may end.
    pub fn goal_tolerance(&self) -> f64 {
        self.settings.tolerance()
    }

    /// The formation error `‖σ̃_f‖` below which a run may end.
    pub fn formation_tolerance(&self) -> f64 {
        self.formation_tolerance
    }

    /// Δt, goal tolerance, duration and stall detector.
    pub fn settings(&self) -> Settings<f64> {
        self.settings
    }

    /// The stall detector, if on.
    pub fn stall(&self) -> Option<StallSpec> {
        self.stall
    }

    /// The `[[tasks]]` entries, in priority order.
    pub fn entries(&self) -> &[TeamEntry] {
        &self.entries
    }

    /// The controller's tasks, in priority order, highest first.
    pub fn members(&self) -> &[TeamMember] {
        &self.members
    }

    /// The index in [`TeamScenario::members`] of the barycenter task.
    pub fn barycenter_member(&self) -> usize {
        self.barycenter
    }

    /// The index in [`TeamScenario::members`] of the formation task, if any.
    pub fn formation_member(&self) -> Option<usize> {
        self.formation
    }

    /// The barycenter's target at the start of a run.
    pub fn goal(&self) -> [f64; 2] {
        match &self.members[self.barycenter].task {
            TeamTask::Barycenter { target, .. } => *target,
            _ => unreachable!("build() stores the index of the barycenter task"),
        }
    }

    /// The barycenter target's own velocity (`[0, 0]` for a fixed goal).
    pub fn goal_velocity(&self) -> [f64; 2] {
        match &self.members[self.barycenter].task {
            TeamTask::Barycenter { velocity, .. } => *velocity,
            _ => unreachable!("build() stores the index of the barycenter task"),
        }
    }

    /// The formation's offsets less their mean (the shape about the
    /// barycenter), if there is a formation task.
    pub fn shape(&self) -> Option<Vec<[f64; 2]>> {
        let TeamTask::Formation { offsets, .. } = &self.members[self.formation?].task else {
            unreachable!("build() stores the index of the formation task")
        };
        Some(centred(offsets))
    }

    /// The obstacle entries, in priority order: `task` is the entry's index
    /// in [`TeamScenario::entries`].
    pub fn obstacles(&self) -> Vec<ObstacleInfo> {
        self.entries
            .iter()
            .enumerate()
            .filter_map(|(i, e)| {
                let TeamTask::Obstacle { obstacle: o, .. } = &self.members[e.members.start].task
                else {
                    return None;
                };
                Some(ObstacleInfo {
                    name: e.name.clone(),
                    task: i,
                    centre: [o.centre().x, o.centre().y],
                    radius: o.radius(),
                    shape: o.shape().to_capacity().ok()?,
                    velocity: [o.velocity().x, o.velocity().y],
                    d: o.desired(),
                    thr: o.detection(),
                })
            })
            .collect()
    }
}

/// `points` less their mean.
pub(crate) fn centred(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let n = points.len().max(1) as f64;
    let (sx, sy) = points
        .iter()
        .fold((0.0, 0.0), |(x, y), p| (x + p[0], y + p[1]));
    let (mx, my) = (sx / n, sy / n);
    points.iter().map(|p| [p[0] - mx, p[1] - my]).collect()
}

/// Every key some team kind reads besides the name, weight and dead-band
/// (an obstacle's shape keys are the one-robot format's).
#[cfg(test)]
pub(crate) fn keys() -> Vec<&'static str> {
    TeamTaskKind::ALL
        .iter()
        .flat_map(|&k| tasks::keys(k))
        .copied()
        .collect()
}
