//! Closed-loop simulation: a controller driving a robot until it reaches the
//! goal or runs out of time, with the summary metrics of the paper's section IV.
//!
//! **Time convention.** Sample `k` is taken at `t_k = k·Δt`, `k = 0` at the
//! start. The paper's printed times are MATLAB's 1-based sample index × Δt,
//! i.e. `(k + 1)·Δt`, one step later: its 2.25 s detection is our sample at
//! 2.20 s. [`Summary::paper_time`] converts.

use nalgebra::SVector;

use crate::controller::Controller;
use crate::error::{Error, Param};
use crate::limits::{check, in_range};
use crate::real::{Real, norm, to_f64};
use crate::robot::Robot;
use crate::task::Task;

/// The fixed settings of a simulation run.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Settings<T: Real> {
    dt: T,
    tolerance: T,
    duration: T,
    stall: Option<Stall<T>>,
}

/// The stall detector: a run that moves less than `min_displacement` over
/// `window` consecutive steps is stuck (a local minimum) and ends there,
/// instead of running to the time limit.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Stall<T> {
    window: usize,
    min_displacement: T,
}

impl<T: Real> Stall<T> {
    /// A detector over `window ≥ 1` steps with threshold `min_displacement > 0`.
    pub fn new(window: usize, min_displacement: T) -> Result<Self, Error> {
        let steps = window as f64;
        if !Param::StallWindow.bound().holds(steps) {
            return Err(Error::OutOfRange {
                param: Param::StallWindow,
                value: steps,
            });
        }
        Ok(Self {
            window,
            min_displacement: check(min_displacement, Param::MinDisplacement)?,
        })
    }

    /// The window, in steps.
    pub fn window(&self) -> usize {
        self.window
    }

    /// The smallest displacement over a window that counts as progress.
    pub fn min_displacement(&self) -> T {
        self.min_displacement
    }
}

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// Still running.
    Running,
    /// The goal was reached within the tolerance.
    Reached,
    /// The stall detector fired: the robot stopped making progress.
    Stuck,
    /// The duration limit was hit.
    TimedOut,
    /// The robot's position became NaN, infinite or larger than
    /// [`MAX_MAGNITUDE`](crate::limits::MAX_MAGNITUDE): a numerical failure
    /// (a user task or robot model gone wrong), never taken for arrival.
    Diverged,
}

crate::names::names!(Outcome, "outcome", [
    Running => "running",
    Reached => "reached",
    Stuck => "stuck",
    TimedOut => "timed_out",
    Diverged => "diverged",
]);

impl<T: Real> Settings<T> {
    /// Time step `dt`, the distance `tolerance` within which the goal counts
    /// as reached, and the `duration` limit; each within its [`Param::bound`].
    ///
    /// The goal itself is the controller's goal task (see
    /// [`Controller::goal`]): one source of truth, which moves when the goal does.
    pub fn new(dt: T, tolerance: T, duration: T) -> Result<Self, Error> {
        Ok(Self {
            dt: check(dt, Param::TimeStep)?,
            tolerance: check(tolerance, Param::Tolerance)?,
            duration: check(duration, Param::Duration)?,
            stall: None,
        })
    }

    /// Ends runs that stop making progress (see [`Stall`]).
    pub fn with_stall(mut self, stall: Stall<T>) -> Self {
        self.stall = Some(stall);
        self
    }

    /// The stall detector, if any.
    pub fn stall(&self) -> Option<Stall<T>> {
        self.stall
    }

    /// The time step Δt.
    pub fn dt(&self) -> T {
        self.dt
    }

    /// The goal tolerance.
    pub fn tolerance(&self) -> T {
        self.tolerance
    }

    /// The duration limit.
    pub fn duration(&self) -> T {
        self.duration
    }

    /// The most steps a run takes: `⌈duration / dt⌉`.
    pub fn max_steps(&self) -> usize {
        let steps = to_f64((self.duration / self.dt).ceil());
        if steps >= usize::MAX as f64 {
            usize::MAX
        } else {
            steps as usize
        }
    }
}

/// One simulated step: the state the controller saw and what it commanded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample<T: Real, const N: usize> {
    /// The sample index `k`.
    pub k: usize,
    /// The sample time `k·Δt`.
    pub t: T,
    /// The robot's position `p_k`.
    pub position: SVector<T, N>,
    /// The commanded velocity `v_k`.
    pub command: SVector<T, N>,
}

/// The metrics of one run, accumulated without allocation.
///
/// Obstacle metrics are kept per task slot (`None` for tasks that are not
/// distance tasks); "forbidden" means `σ < d` for any obstacle and
/// "detection" `σ < thr` for any obstacle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Summary<T: Real, const CAP: usize> {
    dt: T,
    steps: usize,
    outcome: Outcome,
    path_length: T,
    min_clearance: [Option<T>; CAP],
    forbidden_steps: usize,
    forbidden_entries: usize,
    first_detection: Option<usize>,
    first_forbidden: Option<usize>,
    was_forbidden: bool,
}

impl<T: Real, const CAP: usize> Summary<T, CAP> {
    fn new(dt: T) -> Self {
        Self {
            dt,
            steps: 0,
            outcome: Outcome::Running,
            path_length: T::zero(),
            min_clearance: [None; CAP],
            forbidden_steps: 0,
            forbidden_entries: 0,
            first_detection: None,
            first_forbidden: None,
            was_forbidden: false,
        }
    }

    /// The time of sample `k`, `k·Δt`.
    pub fn time(&self, k: usize) -> T {
        // `k as T`, rounded once, as `convert(k as f64)` would round it; but with
        // no `f64` on the way, which a Cortex-M4F only has in software.
        self.dt * T::from_usize(k).unwrap_or_else(|| nalgebra::convert::<f64, T>(k as f64))
    }

    /// The paper's printed time of sample `k`, `(k + 1)·Δt` (see the module docs).
    pub fn paper_time(&self, k: usize) -> T {
        self.time(k + 1)
    }

    /// Control steps taken.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// How the run ended (or [`Outcome::Running`]).
    pub fn outcome(&self) -> Outcome {
        self.outcome
    }

    /// Whether the goal was reached within the tolerance.
    pub fn reached_goal(&self) -> bool {
        self.outcome == Outcome::Reached
    }

    /// Whether the stall detector ended the run.
    pub fn stuck(&self) -> bool {
        self.outcome == Outcome::Stuck
    }

    /// The time at which the goal was reached, `steps·Δt`.
    pub fn time_to_goal(&self) -> Option<T> {
        self.reached_goal().then(|| self.time(self.steps))
    }

    /// The length of the travelled path.
    pub fn path_length(&self) -> T {
        self.path_length
    }

    /// The smallest clearance σ seen from the obstacle task in slot `i`.
    pub fn min_clearance(&self, i: usize) -> Option<T> {
        self.min_clearance.get(i).copied().flatten()
    }

    /// The smallest clearance to any obstacle.
    pub fn min_clearance_any(&self) -> Option<T> {
        self.min_clearance
            .iter()
            .flatten()
            .copied()
            .reduce(|a, b| a.min(b))
    }

    /// Samples spent inside a forbidden zone.
    pub fn forbidden_steps(&self) -> usize {
        self.forbidden_steps
    }

    /// Time spent inside a forbidden zone.
    pub fn time_in_forbidden(&self) -> T {
        self.time(self.forbidden_steps)
    }

    /// How many times the robot entered a forbidden zone.
    pub fn forbidden_entries(&self) -> usize {
        self.forbidden_entries
    }

    /// The first sample inside a detection zone.
    pub fn first_detection(&self) -> Option<usize> {
        self.first_detection
    }

    /// The first sample inside a forbidden zone.
    pub fn first_forbidden(&self) -> Option<usize> {
        self.first_forbidden
    }

    fn record<K, const N: usize>(&mut self, k: usize, slots: &[crate::controller::Slot<T, K, N>]) {
        let mut forbidden = false;
        for (i, slot) in slots.iter().enumerate() {
            if let Some(a) = slot.output().approach() {
                let m = &mut self.min_clearance[i];
                *m = Some(m.map_or(a.clearance, |m| m.min(a.clearance)));
                if a.detected() && self.first_detection.is_none() {
                    self.first_detection = Some(k);
                }
                forbidden |= a.forbidden();
            }
        }
        if forbidden {
            self.forbidden_steps += 1;
            self.first_forbidden.get_or_insert(k);
            if !self.was_forbidden {
                self.forbidden_entries += 1;
            }
        }
        self.was_forbidden = forbidden;
    }
}

/// A controller driving a robot, stepped one sample at a time.
///
/// # Example: the paper's NSB run
/// ```
/// use nsb_core::prelude::*;
/// use nsb_core::nalgebra::Vector2;
/// let mut c = Controller::<f64, Builtin<f64, 2>, 2, 2>::new(Scheme::Nsb)
///     .with_speed_limit(5.0).unwrap();
/// c.push(Obstacle::point(Vector2::new(20.0, -5.0), 8.0, 10.0).unwrap()
///     .with_gain(10.0).unwrap().into()).unwrap();
/// c.push(Goal::new(Vector2::new(40.0, -3.0), 1.0).unwrap()
///     .with_max_speed(5.0).unwrap().into()).unwrap();
/// let robot = Holonomic::new(Vector2::zeros()).unwrap();
/// let settings = Settings::new(0.05, 0.8, 60.0).unwrap();
/// let summary = Simulation::new(c, robot, settings).run();
/// assert!(summary.reached_goal());
/// assert_eq!(summary.first_detection(), Some(44)); // t = 2.20 s (paper: 2.25 s)
/// assert_eq!(summary.first_forbidden(), Some(53)); // t = 2.65 s (paper: 2.7 s)
/// ```
#[derive(Clone, Debug)]
pub struct Simulation<T: Real, K, R, const N: usize, const CAP: usize> {
    controller: Controller<T, K, N, CAP>,
    robot: R,
    settings: Settings<T>,
    summary: Summary<T, CAP>,
    checkpoint: SVector<T, N>,
    /// `settings.max_steps()`, computed once: it goes through `f64`, which a
    /// Cortex-M4F only has in software (≈120 instructions a step).
    max_steps: usize,
}

impl<T, K, R, const N: usize, const CAP: usize> Simulation<T, K, R, N, CAP>
where
    T: Real,
    K: Task<T, N>,
    R: Robot<T, N>,
{
    /// A run of `controller` on `robot` with `settings`.
    pub fn new(controller: Controller<T, K, N, CAP>, robot: R, settings: Settings<T>) -> Self {
        Self {
            checkpoint: robot.position(),
            controller,
            robot,
            summary: Summary::new(settings.dt),
            max_steps: settings.max_steps(),
            settings,
        }
    }

    /// Re-arms this simulation in place for a new run of a copy of
    /// `controller` on `robot` with `settings`: the same run as
    /// `Simulation::new(controller.clone(), robot, settings)`, bit for bit.
    ///
    /// A simulation is `CAP` task slots wide whatever its controller holds
    /// (86 kB for nsb-scenario's 64 planar tasks of up to 64 vertices), and
    /// `new` takes the controller by value, so every run built with it
    /// copies that storage. Resetting one scratch simulation per thread
    /// copies only the tasks in use ([`Controller::clone_from`]) and
    /// allocates nothing, so a Monte-Carlo sweep (nsb-sweep) spends its time
    /// in steps instead.
    ///
    /// # Example
    /// ```
    /// use nsb_core::prelude::*;
    /// use nsb_core::paper;
    /// use nsb_core::nalgebra::Vector2;
    /// let template = paper::controller::<f64>(Scheme::Nsb);
    /// let settings = Settings::new(0.05, 0.8, 60.0).unwrap();
    /// let robot = |x| Holonomic::new(Vector2::new(x, 0.0)).unwrap();
    /// let mut sim = Simulation::new(template.clone(), robot(0.0), settings);
    /// for x in [0.0, 2.0] {
    ///     sim.reset(&template, robot(x), settings);
    ///     while sim.step().is_some() {}
    ///     let fresh = Simulation::new(template.clone(), robot(x), settings).run();
    ///     assert_eq!(*sim.summary(), fresh);
    /// }
    /// ```
    pub fn reset(&mut self, controller: &Controller<T, K, N, CAP>, robot: R, settings: Settings<T>)
    where
        K: Clone,
    {
        self.controller.clone_from(controller);
        self.checkpoint = robot.position();
        self.robot = robot;
        self.summary = Summary::new(settings.dt);
        self.max_steps = settings.max_steps();
        self.settings = settings;
    }

    /// Takes one step, or returns `None` once the goal is reached or time is up.
    pub fn step(&mut self) -> Option<Sample<T, N>> {
        if self.summary.outcome != Outcome::Running {
            return None;
        }
        let p = self.robot.position();
        let k = self.summary.steps;
        if !in_range(&p) {
            self.summary.outcome = Outcome::Diverged;
            return None;
        }
        // Where the goal is now: a moving goal moves the end of the run.
        if let Some(goal) = self.controller.goal()
            && norm(&(p - goal)) < self.settings.tolerance
        {
            self.summary.outcome = Outcome::Reached;
            return None;
        }
        if let Some(stall) = self.settings.stall
            && k > 0
            && k.is_multiple_of(stall.window)
        {
            if norm(&(p - self.checkpoint)) < stall.min_displacement {
                self.summary.outcome = Outcome::Stuck;
                return None;
            }
            self.checkpoint = p;
        }
        if k >= self.max_steps {
            self.summary.outcome = Outcome::TimedOut;
            return None;
        }
        let command = self.controller.step(&p);
        self.summary.record(k, self.controller.slots());
        self.robot.apply(&command, self.settings.dt);
        self.controller.advance(self.settings.dt);
        self.summary.path_length += norm(&(self.robot.position() - p));
        self.summary.steps += 1;
        Some(Sample {
            k,
            t: self.summary.time(k),
            position: p,
            command,
        })
    }

    /// Runs to the end and returns the summary.
    pub fn run(mut self) -> Summary<T, CAP> {
        while self.step().is_some() {}
        self.summary
    }

    /// The metrics so far.
    pub fn summary(&self) -> &Summary<T, CAP> {
        &self.summary
    }

    /// The controller, with each task's latest output.
    pub fn controller(&self) -> &Controller<T, K, N, CAP> {
        &self.controller
    }

    /// The controller, to change its tasks between steps (what a sensor
    /// saw: see `nsb_core::scan`); the run's summary keeps its slots.
    pub fn controller_mut(&mut self) -> &mut Controller<T, K, N, CAP> {
        &mut self.controller
    }

    /// The robot.
    pub fn robot(&self) -> &R {
        &self.robot
    }

    /// The settings.
    pub fn settings(&self) -> &Settings<T> {
        &self.settings
    }

    /// Whether the run has ended.
    pub fn is_done(&self) -> bool {
        self.summary.outcome != Outcome::Running
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::Vector2;

    use super::*;
    use crate::coordination::Scheme;
    use crate::robot::Holonomic;
    use crate::task::{Builtin, Goal, Obstacle};

    type Sim = Simulation<f64, Builtin<f64, 2>, Holonomic<f64, 2>, 2, 4>;

    /// A moving obstacle (its centre advances every step) and a goal, with
    /// `extra` more still obstacles below the goal.
    fn controller(scheme: Scheme, extra: usize) -> Controller<f64, Builtin<f64, 2>, 2, 4> {
        let mut c = Controller::new(scheme).with_speed_limit(5.0).unwrap();
        let moving = Obstacle::point(Vector2::new(20.0, -5.0), 8.0, 10.0)
            .unwrap()
            .with_gain(10.0)
            .unwrap()
            .with_velocity(Vector2::new(-0.5, 0.2))
            .unwrap();
        c.push(moving.into()).unwrap();
        c.push(Goal::new(Vector2::new(40.0, -3.0), 1.0).unwrap().into())
            .unwrap();
        for i in 0..extra {
            let o = Obstacle::point(Vector2::new(10.0 + 5.0 * i as f64, 8.0), 1.0, 2.0).unwrap();
            c.push(o.into()).unwrap();
        }
        c
    }

    fn robot(x: f64) -> Holonomic<f64, 2> {
        Holonomic::new(Vector2::new(x, 0.0)).unwrap()
    }

    /// Every sample and the summary.
    fn samples(sim: &mut Sim) -> (std::vec::Vec<Sample<f64, 2>>, Summary<f64, 4>) {
        let mut out = std::vec::Vec::new();
        while let Some(s) = sim.step() {
            out.push(s);
        }
        (out, *sim.summary())
    }

    /// A reset simulation runs the same samples as a new one, whatever the
    /// scratch held before: a finished run, a run stopped halfway (moved
    /// obstacle, outputs), more tasks, other settings and scheme.
    #[test]
    fn reset_is_a_new_run() {
        let stall = Stall::new(20, 0.01).unwrap();
        let long = Settings::new(0.05, 0.8, 60.0).unwrap().with_stall(stall);
        let short = Settings::new(0.1, 0.5, 3.0).unwrap();
        let mut scratch: Sim = Simulation::new(controller(Scheme::Lcs, 2), robot(5.0), short);
        for _ in 0..17 {
            scratch.step();
        }
        for (scheme, extra, x, settings) in [
            (Scheme::Nsb, 0, 0.0, long),
            (Scheme::Msc, 1, 1.0, long),
            (Scheme::Lcs, 2, -1.0, short),
            (Scheme::Nsb, 0, 0.0, long),
        ] {
            let template = controller(scheme, extra);
            scratch.reset(&template, robot(x), settings);
            assert!(!scratch.is_done());
            let mut fresh = Simulation::new(template.clone(), robot(x), settings);
            let want = samples(&mut fresh);
            assert!(
                want.0.len() > 10,
                "{scheme:?}: a run of a few steps tests little"
            );
            assert_eq!(
                samples(&mut scratch),
                want,
                "{scheme:?}, {extra} extra tasks"
            );
            assert_eq!(scratch.controller().slots().len(), 2 + extra);
            assert_eq!(scratch.settings(), &settings);
        }
    }
}
