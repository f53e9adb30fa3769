//! The results-table row of one team run, and the metrics it is
//! accumulated from, step by step.

use nsb_core::nalgebra::Vector2;
use nsb_core::sim::Outcome;
use serde::Serialize;

use crate::team::{TeamScenario, TeamTask};

/// One row of a team's results table. The serde field names are the stable
/// JSON names of `nsb run --format json` on a team scenario (documented in
/// `docs/scenario-format.md`, "Teams").
///
/// Every minimum is taken over every sample (the state each step's command
/// was computed at) and the final state.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TeamSummary {
    /// The scheme's name: `lcs`, `msc`, `nsb` or `nsb-strict`.
    pub scheme: String,
    /// Whether the run ended by arriving (outcome `reached`).
    pub reached_goal: bool,
    /// `steps·Δt` when the team arrived, else `null`, in s.
    pub time_to_goal: Option<f64>,
    /// How the run ended: `reached` (the barycenter within `goal_tolerance`
    /// of its goal and the formation error below `formation_tolerance`),
    /// `stuck` (no robot moved `stall_min_displacement` over a stall
    /// window), `timed_out` or `diverged` (nsb-core's [`Outcome`] names).
    pub outcome: &'static str,
    /// Control steps taken.
    pub steps: usize,
    /// The smallest clearance σ of each robot to each obstacle:
    /// `min_clearance[k][i]` for the `k`-th obstacle entry and robot `i`.
    pub min_clearance: Vec<Vec<f64>>,
    /// The smallest distance between two robots.
    pub min_robot_distance: f64,
    /// How many times two robots came closer than twice the team's
    /// `radius` (each pair counted once per contact); `null` without a radius.
    pub collisions: Option<usize>,
    /// Time with some robot inside a forbidden zone (an obstacle's σ < d,
    /// or a keep-apart pair closer than its d), in s.
    pub time_in_forbidden: f64,
    /// How many times the team entered a forbidden zone.
    pub forbidden_entries: usize,
    /// The largest formation error `‖σ̃_f‖` seen; `null` without a formation.
    pub max_formation_error: Option<f64>,
    /// The formation error at the end; `null` without a formation.
    pub final_formation_error: Option<f64>,
    /// The barycenter's distance `‖σ̃_b‖` to its goal (where it is then) at the end.
    pub final_barycenter_error: f64,
}

/// What a run accumulates.
pub(crate) struct Metrics {
    /// `(member index, robot)` of each obstacle member, by obstacle entry.
    obstacles: Vec<Vec<(usize, usize)>>,
    min_clearance: Vec<Vec<f64>>,
    min_robot_distance: f64,
    radius: Option<f64>,
    in_contact: Vec<bool>,
    collisions: usize,
    forbidden_steps: usize,
    forbidden_entries: usize,
    was_forbidden: bool,
    max_formation_error: Option<f64>,
}

impl Metrics {
    pub(crate) fn new(s: &TeamScenario) -> Self {
        let obstacles: Vec<Vec<(usize, usize)>> = s
            .entries()
            .iter()
            .filter_map(|e| {
                let members: Vec<(usize, usize)> = e
                    .members
                    .clone()
                    .filter_map(|m| match &s.members()[m].task {
                        TeamTask::Obstacle { robot, .. } => Some((m, *robot)),
                        _ => None,
                    })
                    .collect();
                (!members.is_empty()).then_some(members)
            })
            .collect();
        let n = s.robots();
        Self {
            min_clearance: obstacles
                .iter()
                .map(|o| vec![f64::INFINITY; o.len()])
                .collect(),
            obstacles,
            min_robot_distance: f64::INFINITY,
            radius: s.radius(),
            in_contact: vec![false; n * n],
            collisions: 0,
            forbidden_steps: 0,
            forbidden_entries: 0,
            was_forbidden: false,
            max_formation_error: None,
        }
    }

    /// The robots' positions at a sample or at the end.
    pub(crate) fn positions(&mut self, p: &[[f64; 2]]) {
        for i in 0..p.len() {
            for j in i + 1..p.len() {
                let d = (Vector2::from(p[i]) - Vector2::from(p[j])).norm();
                self.min_robot_distance = self.min_robot_distance.min(d);
                if let Some(r) = self.radius {
                    let contact = d < 2.0 * r;
                    let was = &mut self.in_contact[i * p.len() + j];
                    if contact && !*was {
                        self.collisions += 1;
                    }
                    *was = contact;
                }
            }
        }
    }

    /// A formation error at a sample or at the end.
    pub(crate) fn formation_error(&mut self, e: f64) {
        self.max_formation_error = Some(self.max_formation_error.map_or(e, |m| m.max(e)));
    }

    /// The clearance of each obstacle member (`clearance(m)` for member
    /// `m`) at a sample or at the end.
    pub(crate) fn clearances(&mut self, clearance: impl Fn(usize) -> f64) {
        for (k, members) in self.obstacles.iter().enumerate() {
            for (slot, &(m, _)) in members.iter().enumerate() {
                let min = &mut self.min_clearance[k][slot];
                *min = min.min(clearance(m));
            }
        }
    }

    /// Whether some distance task is inside its forbidden zone at a sample.
    pub(crate) fn forbidden(&mut self, forbidden: bool) {
        if forbidden {
            self.forbidden_steps += 1;
            if !self.was_forbidden {
                self.forbidden_entries += 1;
            }
        }
        self.was_forbidden = forbidden;
    }

    /// The obstacle members of each obstacle entry, with their robots.
    pub(crate) fn obstacle_members(&self) -> &[Vec<(usize, usize)>] {
        &self.obstacles
    }

    /// The row of the run.
    pub(crate) fn finish(self, end: End) -> TeamSummary {
        let reached = end.outcome == Outcome::Reached;
        TeamSummary {
            scheme: end.scheme.to_owned(),
            reached_goal: reached,
            time_to_goal: reached.then_some(end.dt * end.steps as f64),
            outcome: end.outcome.name(),
            steps: end.steps,
            min_clearance: self.min_clearance,
            min_robot_distance: self.min_robot_distance,
            collisions: self.radius.map(|_| self.collisions),
            time_in_forbidden: end.dt * self.forbidden_steps as f64,
            forbidden_entries: self.forbidden_entries,
            max_formation_error: self.max_formation_error,
            final_formation_error: end.formation_error,
            final_barycenter_error: end.barycenter_error,
        }
    }
}

/// How a run ended.
pub(crate) struct End {
    pub scheme: &'static str,
    pub outcome: Outcome,
    pub steps: usize,
    pub dt: f64,
    pub barycenter_error: f64,
    pub formation_error: Option<f64>,
}
