//! One simulated run with every sample recorded: the source of the CSV files,
//! the plots and the Python module's arrays.

use nsb_core::Scheme;
use nsb_core::nalgebra::Vector2;
use nsb_core::robot::Robot;
use nsb_core::sim::Simulation;
use nsb_core::task::{Builtin, TaskOutput};

use crate::lidar::Lidar;
use crate::robot::PlanarRobot;
use crate::scenario::Scenario;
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

impl TaskRow {
    /// What `task` reported in `out` when evaluated at `position`: the one
    /// place that turns a task's output into σ, θ and rng (the CSV, the plots
    /// and Python's `step_detailed` all read it).
    ///
    /// σ is the obstacle clearance (eq. 10), the goal distance `‖p_g − p‖`,
    /// or for wall following the clearance to the followed shape, with the
    /// goal and the shape where `task` holds them: pass the task as it was
    /// when `out` was computed (a simulation step moves a moving goal or
    /// shape on by one step).
    pub fn from_output(
        task: &crate::PlanarTask,
        out: &TaskOutput<f64, 2>,
        position: &Vector2<f64>,
    ) -> Self {
        let approach = out.approach();
        let sigma = match task {
            Builtin::Goal(g) => (g.target() - position).norm(),
            Builtin::Obstacle(_) => approach.map_or(f64::NAN, |a| a.clearance),
            Builtin::WallFollow(w) => w.shape().nearest(position).clearance,
            _ => f64::NAN,
        };
        TaskRow {
            sigma,
            velocity: [out.velocity.x, out.velocity.y],
            activation: out.activation,
            theta: approach.and_then(|a| a.theta()),
            rng: approach.map(|a| a.rng()),
        }
    }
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
    /// Each obstacle's representative point (its centre) at `t`, in the order
    /// of [`Scenario::obstacles`]; it moves for obstacles with a `velocity`.
    pub obstacles: Vec<[f64; 2]>,
    /// A unicycle's heading φ at `t`, rad.
    pub heading: Option<f64>,
    /// A unicycle's wheel speeds (left, right) for this step's command, after
    /// the wheel limit, cm/s.
    pub wheels: Option<[f64; 2]>,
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
/// use nsb_scenario::{scenario::Scenario, trace::simulate};
/// use nsb_core::Scheme;
/// let s = Scenario::from_path("../../scenarios/paper.toml".as_ref()).unwrap();
/// let trace = simulate(&s, Scheme::Msc);
/// assert_eq!(trace.summary.steps, 198); // 9.90 s; the paper prints 9.95 s
/// assert_eq!(trace.samples.len(), 198);
/// ```
pub fn simulate(scenario: &Scenario, scheme: Scheme) -> Trace {
    let robot = PlanarRobot::for_scenario(scenario);
    let mut sim = Simulation::new(scenario.controller(scheme), robot, scenario.settings());
    let obstacle_slots: Vec<usize> = scenario.obstacles().iter().map(|o| o.task).collect();
    let mut samples = Vec::new();
    // The tasks as they were at the sample time: a step advances a moving goal
    // and moving shapes, and σ is measured to where they were when sampled.
    let mut sampled: Vec<crate::PlanarTask> = Vec::new();
    let mut lidar = Lidar::of(scenario);
    loop {
        // What the lidar shows now, before the step uses it.
        if let Some(l) = &mut lidar {
            let p = sim.robot().position();
            let heading = sim.robot().heading().unwrap_or(0.0);
            l.sense(p, heading, sim.controller_mut());
        }
        // The state at the sample time, before the step moves robot and obstacles.
        sampled.clear();
        sampled.extend(sim.controller().slots().iter().map(|slot| slot.task));
        let heading = sim.robot().heading();
        // Where the obstacles are (not where the lidar saw them).
        let obstacles = match &lidar {
            Some(l) => l.centres(),
            None => obstacle_slots
                .iter()
                .map(|&i| match &sim.controller().slots()[i].task {
                    Builtin::Obstacle(o) => [o.centre().x, o.centre().y],
                    _ => unreachable!("obstacles() lists obstacle tasks"),
                })
                .collect(),
        };
        let Some(sample) = sim.step() else { break };
        if let Some(l) = &mut lidar {
            l.advance(scenario.dt());
        }
        let tasks = sim
            .controller()
            .slots()
            .iter()
            .zip(&sampled)
            .map(|(slot, task)| TaskRow::from_output(task, slot.output(), &sample.position))
            .collect();
        samples.push(Row {
            t: sample.t,
            position: [sample.position.x, sample.position.y],
            command: [sample.command.x, sample.command.y],
            tasks,
            obstacles,
            heading,
            wheels: sim.robot().wheels().map(|w| [w.left, w.right]),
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
