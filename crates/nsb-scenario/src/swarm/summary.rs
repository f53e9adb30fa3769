//! The results-table row of one swarm run.

use nsb_core::Scheme;
use nsb_core::sim::Outcome;
use nsb_swarm::Report;
use serde::Serialize;

use super::run::RobotRow;

/// One row of a swarm's results table. The serde field names are the
/// stable JSON names of `nsb run --format json` on a swarm scenario
/// (documented in `docs/scenario-format.md`, "Swarms").
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SwarmSummary {
    /// The scheme's name: `lcs`, `msc`, `nsb` or `nsb-strict`.
    pub scheme: String,
    /// Whether every robot reached its goal.
    pub reached_goal: bool,
    /// `makespan · Δt` when every robot arrived, else `null`, in s.
    pub time_to_goal: Option<f64>,
    /// `reached` when every robot arrived; else `diverged` if some robot
    /// diverged, `timed_out` if some robot was still running at the
    /// duration, otherwise `stuck`.
    pub outcome: &'static str,
    /// Steps taken.
    pub steps: usize,
    /// Robots.
    pub robots: usize,
    /// Robots that reached their goal.
    pub reached: usize,
    /// Robots the stall detector stopped.
    pub stuck: usize,
    /// Robots still running at the duration.
    pub timed_out: usize,
    /// Robots whose state left the valid range.
    pub diverged: usize,
    /// The step at which the last robot arrived, once all have, else `null`.
    pub makespan: Option<usize>,
    /// The mean time to arrive of the robots that did, s (`null` if none did).
    pub mean_arrival_time: Option<f64>,
    /// Pairs of robots in contact (centres closer than the sum of the
    /// radii), summed over every state of the run.
    pub contact_pair_steps: usize,
    /// The most pairs in contact at one state.
    pub most_contacts: usize,
    /// Robots that touched another at some state.
    pub robots_touched: usize,
    /// The distance between the centres of the closest pair seen (among
    /// pairs that came within the clearance `d`), else `null`.
    pub closest_distance: Option<f64>,
    /// That distance less the two radii: negative is overlap.
    pub closest_gap: Option<f64>,
    /// The closest pair's robots, the smaller index first.
    pub closest_robots: Option<[usize; 2]>,
    /// The state at which it happened (0 is the start).
    pub closest_step: Option<usize>,
}

impl SwarmSummary {
    /// The row of a run that ended with `report` and `robots`.
    pub(crate) fn new(scheme: Scheme, r: &Report, dt: f64, robots: &[RobotRow]) -> Self {
        let outcome = if r.reached == r.robots {
            Outcome::Reached
        } else if r.diverged > 0 {
            Outcome::Diverged
        } else if r.timed_out > 0 {
            Outcome::TimedOut
        } else {
            Outcome::Stuck
        };
        let arrivals: Vec<f64> = robots
            .iter()
            .filter_map(|x| x.arrival_step)
            .map(|k| k as f64 * dt)
            .collect();
        let c = r.contacts;
        Self {
            scheme: scheme.name().to_owned(),
            reached_goal: outcome == Outcome::Reached,
            time_to_goal: r.makespan.map(|m| m as f64 * dt),
            outcome: outcome.name(),
            steps: r.steps,
            robots: r.robots,
            reached: r.reached,
            stuck: r.stuck,
            timed_out: r.timed_out,
            diverged: r.diverged,
            makespan: r.makespan,
            mean_arrival_time: (!arrivals.is_empty())
                .then(|| arrivals.iter().sum::<f64>() / arrivals.len() as f64),
            contact_pair_steps: c.pair_steps,
            most_contacts: c.most_pairs,
            robots_touched: c.robots_touched,
            closest_distance: c.closest.map(|p| p.distance),
            closest_gap: c.closest.map(|p| p.gap),
            closest_robots: c.closest.map(|p| [p.robots.0, p.robots.1]),
            closest_step: c.closest.map(|p| p.step),
        }
    }
}
