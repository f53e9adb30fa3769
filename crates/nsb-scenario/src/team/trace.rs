//! One simulated team run with every sample recorded: the source of the
//! team CSV files and plots.
//!
//! nsb-core's [`Simulation`](nsb_core::sim::Simulation) ends a run at a
//! goal task; a team has none (its barycenter is not a configuration), so
//! the loop is here, with the same order of checks and the same meaning of
//! each outcome: diverged, reached, stuck (at every stall window), timed
//! out, then one step.

use nsb_core::Scheme;
use nsb_core::limits::in_range;
use nsb_core::nalgebra::{SVector, Vector2};
use nsb_core::robot::{Holonomic, Robot};
use nsb_core::sim::Outcome;
use nsb_core::task::team::{self, Team};
use nsb_core::task::{Measure, TaskOutput};

use crate::team::TeamScenario;
use crate::team::controller::TeamController;
use crate::team::size::with_team_size;
use crate::team::summary::{End, Metrics, TeamSummary};

/// What one task of the team's controller reported at one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TeamTaskRow {
    /// The task value: an obstacle's clearance σ (distance from the robot to
    /// its surface), a keep-apart pair's distance `‖pᵢ − pⱼ‖`, or the error
    /// norm `‖σ̃‖` of the barycenter, formation or spread.
    pub sigma: f64,
    /// The activation level in `[0, 1]` (1 for the tasks that are always active).
    pub activation: f64,
}

/// One step: the state the controller saw and what it commanded.
#[derive(Clone, Debug, PartialEq)]
pub struct TeamRow {
    /// Sample time `k·Δt`, s.
    pub t: f64,
    /// Each robot's position `pᵢ`.
    pub positions: Vec<[f64; 2]>,
    /// Each robot's commanded velocity `vᵢ`.
    pub commands: Vec<[f64; 2]>,
    /// The barycenter's error `‖σ̃_b‖`: its distance to its goal (where the
    /// goal is at `t`).
    pub barycenter_error: f64,
    /// The formation error `‖σ̃_f‖`, if there is a formation.
    pub formation_error: Option<f64>,
    /// One entry per task of the controller, in priority order.
    pub tasks: Vec<TeamTaskRow>,
    /// Each obstacle entry's representative point (its centre) at `t`, in
    /// the order of [`TeamScenario::obstacles`].
    pub obstacles: Vec<[f64; 2]>,
}

/// A whole team run.
#[derive(Clone, Debug, PartialEq)]
pub struct TeamTrace {
    /// The scheme that ran.
    pub scheme: Scheme,
    /// Every step, in order.
    pub samples: Vec<TeamRow>,
    /// The run's metrics.
    pub summary: TeamSummary,
    /// Where the robots ended (after the last step's motion).
    pub final_positions: Vec<[f64; 2]>,
}

/// Runs `scenario` under `scheme` to the end, recording every step.
///
/// # Example
/// ```
/// use nsb_scenario::team::{TeamScenario, simulate};
/// let s = TeamScenario::from_path("../../scenarios/formation.toml".as_ref()).unwrap();
/// let trace = simulate(&s, nsb_core::Scheme::Nsb);
/// assert_eq!(trace.summary.outcome, "reached");
/// assert_eq!(trace.samples[0].positions.len(), 4);
/// ```
pub fn simulate(scenario: &TeamScenario, scheme: Scheme) -> TeamTrace {
    with_team_size!(scenario.robots(), N => run::<N>(scenario, scheme))
}

/// `p`'s robots as planar points.
fn points<const N: usize>(p: &SVector<f64, N>) -> Vec<[f64; 2]> {
    (0..N / 2)
        .map(|i| {
            let b = team::block(p, i);
            [b.x, b.y]
        })
        .collect()
}

/// `‖σ̃_b‖` and `‖σ̃_f‖` at `p`, to the targets the tasks hold now.
fn errors<const N: usize>(
    c: &TeamController<N>,
    s: &TeamScenario,
    p: &SVector<f64, N>,
) -> (f64, Option<f64>) {
    let b = team::barycenter(p);
    let bary = match &c.slots()[s.barycenter_member()].task {
        Team::Barycenter(t) => (t.target() - b).norm(),
        _ => unreachable!("the barycenter member is a barycenter task"),
    };
    let form = s.formation_member().map(|f| match &c.slots()[f].task {
        Team::Formation(t) => {
            (t.desired() - p + SVector::<f64, N>::from_fn(|k, _| b[k % 2])).norm()
        }
        _ => unreachable!("the formation member is a formation task"),
    });
    (bary, form)
}

/// The value a task reported, as [`TeamTaskRow::sigma`] describes it.
fn sigma<const N: usize>(out: &TaskOutput<f64, N>) -> f64 {
    match out.measure {
        Measure::Distance(a) => a.clearance,
        Measure::Error(e) => e,
        // Every team task reports a distance or an error once evaluated.
        Measure::None | Measure::Position(_) => f64::NAN,
    }
}

/// The obstacle centre of member `m` (an obstacle task) now.
fn centre<const N: usize>(c: &TeamController<N>, m: usize) -> [f64; 2] {
    match &c.slots()[m].task {
        Team::Obstacle(o) => {
            let x = o.obstacle().centre();
            [x.x, x.y]
        }
        _ => unreachable!("obstacle members are obstacle tasks"),
    }
}

fn run<const N: usize>(s: &TeamScenario, scheme: Scheme) -> TeamTrace {
    let mut c = s
        .controller::<N>(scheme)
        .unwrap_or_else(|| unreachable!("simulate() dispatches on the team's size"));
    let start = SVector::<f64, N>::from_fn(|k, _| s.starts()[k / 2][k % 2]);
    let mut robot = Holonomic::new(start)
        .unwrap_or_else(|_| unreachable!("the starts were checked when the file was read"));
    let settings = s.settings();
    let (dt, max_steps) = (settings.dt(), settings.max_steps());
    let mut metrics = Metrics::new(s);
    let obstacle_members: Vec<Vec<(usize, usize)>> = metrics.obstacle_members().to_vec();
    let robot_of = |m: usize| match &s.members()[m].task {
        crate::team::TeamTask::Obstacle { robot, .. } => *robot,
        _ => 0,
    };
    let mut samples = Vec::new();
    let mut checkpoint = start;
    let mut k: usize = 0;
    let outcome = loop {
        let p = robot.position();
        if !in_range(&p) {
            break Outcome::Diverged;
        }
        let (bary, form) = errors(&c, s, &p);
        if bary < s.goal_tolerance() && form.is_none_or(|f| f < s.formation_tolerance()) {
            break Outcome::Reached;
        }
        if let Some(stall) = settings.stall()
            && k > 0
            && k.is_multiple_of(stall.window())
        {
            let moved = (0..N / 2)
                .map(|i| (team::block(&p, i) - team::block(&checkpoint, i)).norm())
                .fold(0.0, f64::max);
            if moved < stall.min_displacement() {
                break Outcome::Stuck;
            }
            checkpoint = p;
        }
        if k >= max_steps {
            break Outcome::TimedOut;
        }
        let obstacles = obstacle_members
            .iter()
            .map(|members| centre(&c, members[0].0))
            .collect();
        let v = c.step(&p);
        let tasks: Vec<TeamTaskRow> = c
            .slots()
            .iter()
            .map(|slot| TeamTaskRow {
                sigma: sigma(slot.output()),
                activation: slot.output().activation,
            })
            .collect();
        let positions = points(&p);
        metrics.positions(&positions);
        metrics.clearances(|m| tasks[m].sigma);
        metrics.forbidden(
            c.slots()
                .iter()
                .any(|slot| slot.output().approach().is_some_and(|a| a.forbidden())),
        );
        if let Some(f) = s.formation_member() {
            metrics.formation_error(tasks[f].sigma);
        }
        samples.push(TeamRow {
            t: dt * k as f64,
            positions,
            commands: points(&v),
            barycenter_error: tasks[s.barycenter_member()].sigma,
            formation_error: s.formation_member().map(|f| tasks[f].sigma),
            tasks,
            obstacles,
        });
        robot.apply(&v, dt);
        c.advance(dt);
        k += 1;
    };
    let end = robot.position();
    let final_positions = points(&end);
    if in_range(&end) {
        metrics.positions(&final_positions);
        metrics.clearances(|m| match &c.slots()[m].task {
            Team::Obstacle(o) => {
                let p = Vector2::from(final_positions[robot_of(m)]);
                o.obstacle().shape().nearest(&p).clearance
            }
            _ => f64::INFINITY,
        });
    }
    let (barycenter_error, formation_error) = errors(&c, s, &end);
    if let Some(f) = formation_error.filter(|_| in_range(&end)) {
        metrics.formation_error(f);
    }
    let summary = metrics.finish(End {
        scheme: scheme.name(),
        outcome,
        steps: k,
        dt,
        barycenter_error,
        formation_error,
    });
    TeamTrace {
        scheme,
        samples,
        summary,
        final_positions,
    }
}
