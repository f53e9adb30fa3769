//! One swarm run to its end, with every robot's path length and arrival
//! and the states kept for the figure: the source of the swarm outputs.

use nsb_core::Scheme;
use nsb_core::sim::Outcome;
use nsb_swarm::Report;

use super::SwarmScenario;
use super::summary::SwarmSummary;

/// One robot at the end of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotRow {
    /// How its run ended.
    pub outcome: Outcome,
    /// The step at which it arrived, if it did.
    pub arrival_step: Option<usize>,
    /// The length of the path its controlled point travelled.
    pub path_length: f64,
    /// Where it ended.
    pub final_position: [f64; 2],
}

/// A whole swarm run.
#[derive(Clone, Debug, PartialEq)]
pub struct SwarmTrace {
    /// The scheme every robot ran.
    pub scheme: Scheme,
    /// The step of each kept state: the start, every
    /// [`record_every`](SwarmScenario::record_every)-th step and the last.
    pub frames: Vec<usize>,
    /// Every robot's position at each kept state (`positions[frame][robot]`).
    pub positions: Vec<Vec<[f64; 2]>>,
    /// Each robot at the end.
    pub robots: Vec<RobotRow>,
    /// The engine's report of the run.
    pub report: Report,
    /// The run's results-table row.
    pub summary: SwarmSummary,
}

/// Runs `scenario` under `scheme` to its end (every robot arrived, stuck or
/// diverged, or [`max_steps`](SwarmScenario::max_steps) taken, after which
/// the robots still running are timed out): exactly nsb-swarm's
/// `Swarm::run(max_steps)` on [`SwarmScenario::swarm`], stepped one step
/// at a time to keep the states.
///
/// # Example
/// ```
/// use nsb_scenario::swarm::{SwarmScenario, simulate};
/// let s = SwarmScenario::from_path("../../scenarios/circle-swap.toml".as_ref()).unwrap();
/// let run = simulate(&s, nsb_core::Scheme::Nsb);
/// assert_eq!(run.summary.outcome, "reached");
/// assert_eq!(run.report.reached, s.robots());
/// assert_eq!(run.report.contacts.pair_steps, 0);
/// ```
pub fn simulate(scenario: &SwarmScenario, scheme: Scheme) -> SwarmTrace {
    let mut swarm = scenario.swarm(scheme);
    let n = swarm.len();
    let every = scenario.record_every();
    let mut previous = swarm.positions().to_vec();
    let mut frames = vec![0];
    let mut positions = vec![previous.clone()];
    let mut path = vec![0.0; n];
    let mut arrival: Vec<Option<usize>> = vec![None; n];
    let max_steps = scenario.max_steps();
    // On the pool's workers, as `Swarm::run` steps (see `Swarm::on_workers`).
    swarm.on_workers(|swarm| {
        let mut taken = 0;
        while taken < max_steps && swarm.step() {
            taken += 1;
            let now = swarm.positions();
            for i in 0..n {
                let (dx, dy) = (now[i][0] - previous[i][0], now[i][1] - previous[i][1]);
                path[i] += dx.hypot(dy);
            }
            // The step from which a robot stayed home: a parked robot that
            // yields may be pushed out of its tolerance and arrive again.
            for (a, o) in arrival.iter_mut().zip(swarm.outcomes()) {
                if *o != Outcome::Reached {
                    *a = None;
                } else if a.is_none() {
                    *a = Some(taken);
                }
            }
            previous.copy_from_slice(now);
            if taken % every == 0 {
                frames.push(taken);
                positions.push(previous.clone());
            }
        }
    });
    let report = swarm.run(0);
    if frames.last() != Some(&swarm.steps()) {
        frames.push(swarm.steps());
        positions.push(swarm.positions().to_vec());
    }
    let robots: Vec<RobotRow> = (0..n)
        .map(|i| RobotRow {
            outcome: swarm.outcomes()[i],
            arrival_step: arrival[i],
            path_length: path[i],
            final_position: swarm.positions()[i],
        })
        .collect();
    let summary = SwarmSummary::new(scheme, &report, scenario.dt(), &robots);
    SwarmTrace {
        scheme,
        frames,
        positions,
        robots,
        report,
        summary,
    }
}
