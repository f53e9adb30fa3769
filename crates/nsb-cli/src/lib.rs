//! Scenario files for nsb: parse and validate a TOML scenario, build
//! nsb-core's controllers from it, record every step of a run, summarise it
//! and write CSV, JSON and SVG plots. The `nsb` binary is a thin front end;
//! the Python module uses this library with `default-features = false`.
//!
//! - [`scenario`]: the file format (`docs/scenario-format.md`) and its validation;
//! - [`trace`]: [`trace::simulate`] runs one scheme and records every step;
//! - [`summary`]: the results-table row, [`summary::RunSummary`];
//! - [`output`]: CSV, table and JSON rendering, atomic file writes;
//! - `plot` (feature `plot`): the paper's figures 5–10 as SVG;
//! - `cli` (feature `cli`): the command line.
#![deny(missing_docs)]

#[cfg(feature = "cli")]
pub mod cli;
pub mod output;
#[cfg(feature = "plot")]
pub mod plot;
pub mod scenario;
pub mod summary;
pub mod trace;

pub use scenario::{MAX_TASKS, PlanarController, Scenario, ScenarioError};
pub use summary::RunSummary;
pub use trace::{Row, TaskRow, Trace, simulate};
