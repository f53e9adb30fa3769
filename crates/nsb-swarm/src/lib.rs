#![doc = include_str!("../README.md")]
#![deny(missing_docs)]

mod agent;
pub mod contacts;
#[cfg(test)]
mod draws;
pub mod error;
mod grid;
pub mod halfplane;
pub mod layout;
mod neighbours;
pub mod options;
mod pages;
mod prefetch;
mod publish;
pub mod report;
mod swarm;

pub use agent::{KeepApart, Key};
pub use contacts::{Closest, Contacts};
pub use error::SwarmError;
pub use nsb_core::sim::Outcome;
pub use options::{MAX_TASKS, Model, Parked, SwarmOptions};
pub use report::Report;
pub use swarm::external::{Command, Sensed, unlimited_unicycle};
pub use swarm::{PerRobot, Swarm};

/// Robots per parallel work item: fixed, so that the work split (and any
/// reduction over it) does not depend on the number of threads.
const CHUNK: usize = 64;

/// Robots from which a publishing (the published arrays and the index) is
/// split over rayon's threads too, as the steps and the pair sweep always
/// are: below, its fork-joins cost more than they share (two threads at
/// 250–4 000 robots lost 10–30 % with it, and gained from 64 000 robots).
const PUBLISH_IN_PARALLEL: usize = 16_384;

/// Whether to split a step's work over rayon's threads. On one thread the
/// same chunks run in a plain loop, in the same order and with the same bits,
/// without the pool's wake-up and join every step (a fifth of the time of a
/// 250-robot step).
fn parallel() -> bool {
    rayon::current_num_threads() > 1
}
