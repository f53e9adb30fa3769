#![doc = include_str!("../README.md")]
#![deny(missing_docs)]

pub mod lidar;
pub mod outline;
pub mod robot;
pub mod scenario;
pub mod summary;
pub mod swarm;
pub mod team;
pub mod trace;

pub use scenario::{
    MAX_TASKS, MAX_VERTICES, PlanarController, PlanarObstacle, PlanarShape, PlanarTask,
    PlanarWallFollow, Scenario, ScenarioError,
};
pub use summary::RunSummary;
pub use trace::{Row, TaskRow, Trace, simulate};
