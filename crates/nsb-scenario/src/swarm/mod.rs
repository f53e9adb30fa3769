//! Swarms of planar robots: a swarm scenario ([`SwarmScenario`], read from
//! a file with a `[swarm]` table), stepped by nsb-swarm's engine, and a
//! recorded run ([`simulate`], [`SwarmTrace`], [`SwarmSummary`]).

mod run;
mod summary;

pub use crate::scenario::swarm::{MAX_ROBOT_STEPS, MAX_SWARM_ROBOTS, SwarmScenario};
pub use run::{RobotRow, SwarmTrace, simulate};
pub use summary::SwarmSummary;
