//! Teams of planar robots: a team scenario ([`TeamScenario`], read from a
//! file with a `[team]` table), the controller it builds for its size
//! ([`TeamController`]), and a recorded run ([`simulate`], [`TeamTrace`],
//! [`TeamSummary`]).
//!
//! A team of `n` robots is one configuration `p ∈ R^{2n}`, so its
//! controller's dimension `N = 2n` is a compile-time constant: every size
//! from [`MIN_ROBOTS`] to [`MAX_ROBOTS`] is compiled in, and the one place
//! that chooses among them is a `match` on the size (`size.rs`).

pub(crate) mod controller;
pub(crate) mod size;
mod summary;
mod trace;

pub use crate::scenario::team::{
    MAX_ROBOTS, MAX_TEAM_TASKS, MIN_ROBOTS, TeamEntry, TeamMember, TeamScenario, TeamTask,
    TeamTaskKind,
};
pub use controller::TeamController;
pub use summary::TeamSummary;
pub use trace::{TeamRow, TeamTaskRow, TeamTrace, simulate};
