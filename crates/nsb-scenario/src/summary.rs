//! The results-table row of one run, built from nsb-core's
//! [`nsb_core::sim::Summary`] metrics.

use nsb_core::Scheme;
use nsb_core::sim::Summary;
use serde::Serialize;

use crate::scenario::{MAX_TASKS, Scenario};

/// One row of the results table. The serde field names are the stable JSON
/// names of `nsb run --format json` (documented in `docs/scenario-format.md`).
///
/// Times are sample times `k·Δt` (nsb-core's convention); the paper prints
/// `(k + 1)·Δt`, see [`RunSummary::paper_time`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunSummary {
    /// The scheme's name: `lcs`, `msc`, `nsb` or `nsb-strict`.
    pub scheme: String,
    /// Whether the robot came within the goal tolerance before the duration limit.
    pub reached_goal: bool,
    /// `steps·Δt` when the goal was reached, else `null`, in s.
    pub time_to_goal: Option<f64>,
    /// Length of the travelled path, in the scenario's length unit (cm).
    pub path_length: f64,
    /// Smallest clearance σ to each obstacle (distance to its surface), in task order.
    pub min_clearance: Vec<f64>,
    /// Time spent inside any forbidden zone (`σ < d`), in s.
    pub time_in_forbidden: f64,
    /// How many times the robot entered a forbidden zone.
    pub forbidden_entries: usize,
    /// Time of the first sample inside a detection zone (`σ < thr`), or `null`, in s.
    pub first_detection_time: Option<f64>,
    /// Time of the first sample inside a forbidden zone, or `null`, in s.
    pub first_forbidden_time: Option<f64>,
    /// Control steps taken.
    pub steps: usize,
    /// How the run ended: `"reached"` (the goal), `"stuck"` (the stall
    /// detector fired: a local minimum), `"timed_out"` (the duration limit)
    /// or `"diverged"` (the robot's state stopped being finite: a numerical
    /// failure, never taken for arrival).
    pub outcome: &'static str,
}

impl RunSummary {
    /// The row of a run of `scheme` on `scenario` whose metrics are `summary`.
    pub fn new(scenario: &Scenario, scheme: Scheme, summary: &Summary<f64, MAX_TASKS>) -> Self {
        let min_clearance = scenario
            .obstacles()
            .iter()
            // Every step evaluates every obstacle, and a run takes at least
            // one step (the start is outside the goal tolerance), so this is
            // always `Some`; NaN never reaches the output.
            .map(|o| summary.min_clearance(o.task).unwrap_or(f64::INFINITY))
            .collect();
        Self {
            scheme: scheme.name().to_owned(),
            reached_goal: summary.reached_goal(),
            time_to_goal: summary.time_to_goal(),
            path_length: summary.path_length(),
            min_clearance,
            time_in_forbidden: summary.time_in_forbidden(),
            forbidden_entries: summary.forbidden_entries(),
            first_detection_time: summary.first_detection().map(|k| summary.time(k)),
            first_forbidden_time: summary.first_forbidden().map(|k| summary.time(k)),
            steps: summary.steps(),
            outcome: summary.outcome().name(),
        }
    }

    /// A sample time `t = k·Δt` as the paper prints it, `(k + 1)·Δt`.
    ///
    /// # Example
    /// ```
    /// assert_eq!(nsb_scenario::summary::RunSummary::paper_time(2.2, 0.05), 2.25);
    /// ```
    pub fn paper_time(t: f64, dt: f64) -> f64 {
        // Round to the sample grid so that 2.2 + 0.05 prints as 2.25.
        ((t / dt).round() + 1.0) * dt
    }
}
