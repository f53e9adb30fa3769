//! One simulated run with every sample recorded: the source of the CSV files,
//! the plots and the Python module's arrays.

use nsb_core::Scheme;
use nsb_core::nalgebra::Vector2;
use nsb_core::robot::{Holonomic, Robot};
use nsb_core::sim::Simulation;
use nsb_core::task::Measure;

use crate::scenario::{Model, Scenario};
use crate::summary::RunSummary;

/// What one task contributed at one step.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskRow {
    /// The task value: for an obstacle its clearance σ (eq. 10, distance to the
    /// surface); for the goal the distance `‖p_g − p‖` to the goal.
    pub sigma: f64,
    /// The velocity the task proposes on its own, `v_i` (eq. 6, 14, 22).
    pub velocity: [f64; 2],
    /// The activation level in `[0, 1]` (1 for the goal, which is always active).
    pub activation: f64,
    /// θ of eq. (17) in rad, for obstacles; `None` when the reference velocity is zero.
    pub theta: Option<f64>,
    /// rng of eq. (18) in rad, for obstacles.
    pub rng: Option<f64>,
}

/// One step: the state the controller saw and what every task proposed.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// Sample time `k·Δt`, s.
    pub t: f64,
    /// Robot position `p_k`.
    pub position: [f64; 2],
    /// Commanded velocity `v_k`.
    pub command: [f64; 2],
    /// One entry per task, in priority order.
    pub tasks: Vec<TaskRow>,
}

/// A whole run.
#[derive(Clone, Debug, PartialEq)]
pub struct Trace {
    /// The scheme that ran.
    pub scheme: Scheme,
    /// Every step, in order.
    pub samples: Vec<Row>,
    /// The run's metrics.
    pub summary: RunSummary,
    /// Where the robot ended (after the last step's motion).
    pub final_position: [f64; 2],
}

impl Trace {
    /// How many times obstacle task `task` switched on or off during the run:
    /// the chattering of the paper's fig. 10.
    pub fn activation_switches(&self, task: usize) -> usize {
        let on = |r: &Row| r.tasks.get(task).is_some_and(|t| t.activation > 0.0);
        self.samples
            .windows(2)
            .filter(|w| on(&w[0]) != on(&w[1]))
            .count()
    }

    /// The speed `level · ‖v_i‖` task `task` proposes at the first step it is
    /// active: for the paper's obstacle, the 1.17 cm/s reported at 2.7 s.
    pub fn first_avoidance_speed(&self, task: usize) -> Option<f64> {
        self.samples
            .iter()
            .filter_map(|r| r.tasks.get(task))
            .find(|t| t.activation > 0.0)
            .map(|t| t.activation * t.velocity[0].hypot(t.velocity[1]))
    }
}

/// Runs `scenario` under `scheme` to the end, recording every step.
///
/// # Example
/// ```
/// use nsb_cli::{scenario::Scenario, trace::simulate};
/// use nsb_core::Scheme;
/// let s = Scenario::from_path("../../scenarios/paper.toml".as_ref()).unwrap();
/// let trace = simulate(&s, Scheme::Msc);
/// assert_eq!(trace.summary.steps, 198); // 9.90 s; the paper prints 9.95 s
/// assert_eq!(trace.samples.len(), 198);
/// ```
pub fn simulate(scenario: &Scenario, scheme: Scheme) -> Trace {
    let robot = match scenario.model() {
        Model::Holonomic => Holonomic::new(Vector2::from(scenario.start()))
            .unwrap_or_else(|_| unreachable!("the start was validated")),
    };
    let mut sim = Simulation::new(scenario.controller(scheme), robot, scenario.settings());
    let goal = Vector2::from(scenario.goal());
    let mut samples = Vec::new();
    while let Some(sample) = sim.step() {
        let tasks = sim
            .controller()
            .slots()
            .iter()
            .map(|slot| {
                let out = slot.output();
                let (sigma, theta, rng) = match &out.measure {
                    Measure::Distance(a) => (a.clearance, a.theta(), Some(a.rng())),
                    Measure::Position(p) => ((goal - p).norm(), None, None),
                    _ => (f64::NAN, None, None),
                };
                TaskRow {
                    sigma,
                    velocity: [out.velocity.x, out.velocity.y],
                    activation: out.activation,
                    theta,
                    rng,
                }
            })
            .collect();
        samples.push(Row {
            t: sample.t,
            position: [sample.position.x, sample.position.y],
            command: [sample.command.x, sample.command.y],
            tasks,
        });
    }
    let end = sim.robot().position();
    Trace {
        scheme,
        summary: RunSummary::new(scenario, scheme, sim.summary()),
        samples,
        final_position: [end.x, end.y],
    }
}
