#![doc = include_str!("../README.md")]
#![deny(missing_docs)]

mod compose;
mod reuse;
mod run;
pub mod spec;
mod split;
mod stats;
mod world;

pub use run::{Control, Results, RunRow, run_one};
pub use spec::{MAX_RUNS, SweepSpec};
pub use stats::{GroupSummary, Record, quantile, wilson95};
pub use world::{Circle, World};
