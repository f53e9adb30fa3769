//! The engine: all robots in flat arrays, stepped together.
//!
//! One step `k → k + 1`, with the published state `(p_k, v_k, outcome_k)`
//! read by every robot and written by none until the step ends:
//!
//! 1. each running robot i (in parallel, fixed chunks) gathers its `K`
//!    nearest neighbours by gap `σ_ij = ‖p_i − p_j‖ − (r_i + r_j)` from its
//!    list of neighbours within reach, updates its keep-apart slots, steps its NSB controller
//!    (`v = v_1 + N_1 (v_2 + N_2 (… + v_goal))`, eq. 8), enforces the damper
//!    half-planes `n_j·v ≥ λ (d − σ'_j) + n_j·u'_j` ([`crate::halfplane`]) and
//!    moves: `p_{k+1} = p_k + v Δt` (or the unicycle's Euler step);
//! 2. the new states are published, the grid rebuilt, and one sweep of it
//!    over the pairs of nearby robots counts contacts (`‖c_i − c_j‖ < r_i + r_j`
//!    between disc centres) and makes every robot's list of neighbours.

use nsb_core::limits::check;
use nsb_core::nalgebra::Vector2;
use nsb_core::prelude::*;
use rayon::prelude::*;

use crate::CHUNK;
use crate::agent::{Agent, Body, KeepApart, Recipe, World};
use crate::contacts::{Bodies, Contacts};
use crate::error::SwarmError;
use crate::grid::Grid;
use crate::neighbours::Neighbours;
use crate::options::{MAX_TASKS, Model, Parked, SwarmOptions};
use crate::pages::Huge;
use crate::prefetch;
use crate::publish::{Moved, Published};
use crate::report::Report;

// A child of this module, so that the external-simulator API reaches the
// swarm's fields without widening them.
#[path = "external.rs"]
pub(crate) mod external;

#[cfg(test)]
#[path = "quiet_tests.rs"]
mod quiet_tests;

/// One value for every robot, or one each.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PerRobot<'a> {
    /// The same for all robots.
    All(f64),
    /// One per robot, in robot order.
    Each(&'a [f64]),
}

impl From<f64> for PerRobot<'_> {
    fn from(x: f64) -> Self {
        PerRobot::All(x)
    }
}

impl<'a> From<&'a [f64]> for PerRobot<'a> {
    fn from(x: &'a [f64]) -> Self {
        PerRobot::Each(x)
    }
}

impl<'a> From<&'a Vec<f64>> for PerRobot<'a> {
    fn from(x: &'a Vec<f64>) -> Self {
        PerRobot::Each(x)
    }
}

impl PerRobot<'_> {
    fn expand(self, n: usize, what: &'static str) -> Result<Vec<f64>, SwarmError> {
        match self {
            PerRobot::All(x) => Ok(vec![x; n]),
            PerRobot::Each(v) if v.len() == n => Ok(v.to_vec()),
            PerRobot::Each(v) => Err(SwarmError::Length {
                what,
                expected: n,
                got: v.len(),
            }),
        }
    }
}

/// A swarm of robots, each with its own NSB stack (see the crate docs).
///
/// # Example
/// ```
/// use nsb_swarm::{Swarm, SwarmOptions};
/// use nsb_core::sim::Outcome;
/// // Two robots swap places head-on.
/// let mut s = Swarm::new(&[[0.0, 0.0], [10.0, 0.0]], &[[10.0, 0.0], [0.0, 0.0]],
///                        0.5, 1.0, 0.1, SwarmOptions::default()).unwrap();
/// let report = s.run(1000);
/// assert!(s.outcomes().iter().all(|o| *o == Outcome::Reached));
/// assert_eq!(report.contacts.robots_touched, 0);
/// ```
#[derive(Clone, Debug)]
pub struct Swarm {
    /// On huge pages where the kernel allows ([`crate::pages`]).
    agents: Huge<Agent>,
    /// Each robot's state as its latest step (or [`Swarm::publish`]) left it.
    moved: Vec<Moved>,
    positions: Vec<[f64; 2]>,
    velocities: Vec<[f64; 2]>,
    centres: Vec<[f64; 2]>,
    outcomes: Vec<Outcome>,
    present: Vec<bool>,
    running: Vec<bool>,
    touched: Vec<bool>,
    goals: Vec<[f64; 2]>,
    radii: Vec<f64>,
    max_speeds: Vec<f64>,
    obstacles: Vec<Shape<f64, 2>>,
    recipe: Recipe,
    grid: Grid,
    neighbours: Neighbours,
    steps: usize,
    last_arrival: Option<usize>,
    contacts: Contacts,
    serial: bool,
    /// Which robots' published state the latest publishing changed (see
    /// `World::still`), valid if `tracked`.
    changed: Vec<bool>,
    tracked: bool,
    /// Whether the next publishing keeps track: some robot is parked and
    /// steps (before, no step could be skipped, and the sparse ring's
    /// publishing is not made longer).
    tracking: bool,
}

/// The most robots (and static obstacles) a swarm holds: indices are `u32`.
const MOST: usize = u32::MAX as usize;

fn robot_err(index: usize, what: &'static str) -> impl Fn(nsb_core::Error) -> SwarmError {
    move |error| SwarmError::Robot { index, what, error }
}

fn core_err(what: &'static str) -> impl Fn(nsb_core::Error) -> SwarmError {
    move |error| SwarmError::Core { what, error }
}

impl Swarm {
    /// Robots that start at `starts` and go to `goals` (one each), with
    /// `radius` and `max_speed` for all or one each, stepped every `dt`.
    ///
    /// Every value is checked (by nsb-core's bounds, see
    /// [`nsb_core::limits`]) and an error names the robot and the argument.
    pub fn new<'a>(
        starts: &[[f64; 2]],
        goals: &[[f64; 2]],
        radius: impl Into<PerRobot<'a>>,
        max_speed: impl Into<PerRobot<'a>>,
        dt: f64,
        options: SwarmOptions,
    ) -> Result<Self, SwarmError> {
        let n = starts.len();
        // Robots and obstacles are indexed by `u32` in the neighbour index
        // and the levels' keys: memory runs out long before, but say so.
        for (what, got) in [("starts", n), ("obstacles", options.obstacles.len())] {
            if got > MOST {
                return Err(SwarmError::TooMany {
                    what,
                    got,
                    most: MOST,
                });
            }
        }
        if goals.len() != n {
            return Err(SwarmError::Length {
                what: "goals",
                expected: n,
                got: goals.len(),
            });
        }
        let radii = radius.into().expand(n, "radii")?;
        let max_speeds = max_speed.into().expand(n, "max_speeds")?;
        let dt = check(dt, Param::TimeStep).map_err(core_err("dt"))?;
        for i in 0..n {
            check(radii[i], Param::Radius).map_err(robot_err(i, "radii"))?;
            check(max_speeds[i], Param::MaxSpeed).map_err(robot_err(i, "max_speeds"))?;
        }
        for (index, shape) in options.obstacles.iter().enumerate() {
            check_shape(shape).map_err(|error| SwarmError::Obstacle { index, error })?;
        }
        let recipe = resolve(&options, dt, &radii, &max_speeds)?;
        if let Some(keys) = options.jitter_keys.as_ref().filter(|k| k.len() != n) {
            return Err(SwarmError::Length {
                what: "jitter_keys",
                expected: n,
                got: keys.len(),
            });
        }
        let agents = Huge::try_from_fn(n, |i| {
            let (start, goal) = (Vector2::from(starts[i]), Vector2::from(goals[i]));
            agent(i, start, goal, radii[i], max_speeds[i], &options, &recipe)
        })?;
        let mut swarm = Self {
            positions: vec![[0.0; 2]; n],
            velocities: vec![[0.0; 2]; n],
            centres: vec![[0.0; 2]; n],
            outcomes: vec![Outcome::Running; n],
            present: vec![true; n],
            running: vec![true; n],
            touched: vec![false; n],
            goals: goals.to_vec(),
            radii,
            max_speeds,
            obstacles: options.obstacles,
            recipe,
            grid: Grid::default(),
            neighbours: Neighbours::default(),
            steps: 0,
            last_arrival: None,
            contacts: Contacts::default(),
            serial: false,
            changed: vec![true; n],
            tracked: false,
            tracking: false,
            moved: agents.iter().map(Moved::of).collect(),
            agents,
        };
        swarm.publish();
        Ok(swarm)
    }

    /// One step for every robot on its way and every parked one that yields
    /// ([`Parked`](crate::Parked)): each computes its command from the
    /// state at step k (no robot sees another's step k + 1), then all move.
    /// Returns whether any robot was still on its way (a yielding robot
    /// pushed out of its goal tolerance is on its way again).
    pub fn step(&mut self) -> bool {
        if !self.outcomes.contains(&Outcome::Running) {
            return false;
        }
        let world = World {
            positions: &self.positions,
            velocities: &self.velocities,
            radii: &self.radii,
            running: &self.running,
            neighbours: &self.neighbours,
            obstacles: &self.obstacles,
            recipe: &self.recipe,
            step: self.steps,
            changed: self.tracked.then_some(&self.changed[..]),
        };
        let step_chunk = |(c, (chunk, moved)): (usize, (&mut [Agent], &mut [Moved]))| {
            // Robots are contiguous across chunks: the address `AHEAD`
            // robots on may be the next chunk's (or past the last robot:
            // a prefetch never faults).
            let ahead = chunk.as_ptr().wrapping_add(prefetch::AHEAD);
            for (o, (a, m)) in chunk.iter_mut().zip(moved).enumerate() {
                prefetch::ask(ahead.wrapping_add(o).cast());
                if a.step(c * CHUNK + o, &world) {
                    *m = Moved::of(a);
                }
            }
        };
        if self.on_threads() {
            self.agents
                .par_chunks_mut(CHUNK)
                .zip(self.moved.par_chunks_mut(CHUNK))
                .enumerate()
                .for_each(step_chunk);
        } else {
            self.agents
                .chunks_mut(CHUNK)
                .zip(self.moved.chunks_mut(CHUNK))
                .enumerate()
                .for_each(step_chunk);
        }
        self.steps += 1;
        self.publish_moved();
        true
    }

    /// Steps until no robot is running or `max_steps` more steps are taken;
    /// the robots still running then are [timed out](Outcome::TimedOut) (and
    /// stop: a run ends once).
    pub fn run(&mut self, max_steps: usize) -> Report {
        self.on_workers(|swarm| {
            for _ in 0..max_steps {
                if !swarm.step() {
                    break;
                }
            }
        });
        let published = self
            .outcomes
            .iter_mut()
            .zip(&mut self.velocities)
            .zip(&mut self.running);
        let mut stopped = false;
        for ((a, m), ((o, v), running)) in
            self.agents.iter_mut().zip(&mut self.moved).zip(published)
        {
            if a.outcome == Outcome::Running {
                a.outcome = Outcome::TimedOut;
                a.velocity = Vector2::zeros();
                *o = Outcome::TimedOut;
                *v = [0.0; 2];
                *running = false;
                *m = Moved::of(a);
                stopped = true;
            }
        }
        if stopped {
            // Published here, not by a publishing: `changed` cannot tell the
            // neighbours of these robots that they stopped (and stopped
            // sharing their gaps), so the next step skips no robot.
            self.tracked = false;
        }
        self.report()
    }

    /// Copies every robot's state into the flat arrays the next step reads,
    /// re-indexes them and counts contacts at the new state (after the
    /// robots' states were changed from outside a step).
    fn publish(&mut self) {
        for (m, a) in self.moved.iter_mut().zip(self.agents.iter()) {
            *m = Moved::of(a);
        }
        self.publish_moved();
    }

    /// [`Swarm::publish`] from what the robots' steps left in `moved`
    /// (a robot that did not run left what it had).
    fn publish_moved(&mut self) {
        self.tracked = self.tracking;
        let parallel = self.on_threads();
        let spread = parallel && self.moved.len() >= crate::PUBLISH_IN_PARALLEL;
        let (tracked, recipe) = (self.tracked, &self.recipe);
        let (arrived, parked) = Published {
            moved: &self.moved,
            positions: &mut self.positions,
            centres: &mut self.centres,
            velocities: &mut self.velocities,
            present: &mut self.present,
            running: &mut self.running,
            outcomes: &mut self.outcomes,
            changed: &mut self.changed,
        }
        .publish_all(spread, tracked, recipe);
        if arrived {
            self.last_arrival = Some(self.steps);
        }
        self.tracking = parked && self.recipe.parked == Parked::Yield;
        let r = &self.recipe;
        // Neighbours are the pairs of points within the longest gather
        // reach, `thr + 2 (largest radius + look-ahead)`; contacts need
        // pairs within `2 (largest radius + look-ahead) + d`. Both with a
        // margin for rounding (each robot's gather tests its own, exact
        // reach), in cells wider than both (see `Grid::collect_pairs`).
        let body = 2.0 * (r.largest_radius + r.look_ahead);
        let points_within = (body + r.clearance) * 1.001;
        let link_within = (r.detection + body).max(points_within) * (1.0 + 1e-9);
        let present = &self.present;
        self.grid
            .rebuild(&self.positions, link_within / 0.99, |i| present[i], spread);
        let bodies = Bodies {
            centres: &self.centres,
            radii: &self.radii,
            grid: &self.grid,
            reach: r.clearance,
            link_within,
        };
        self.contacts.record(
            self.steps,
            &bodies,
            &mut self.touched,
            &mut self.neighbours,
            parallel,
        );
    }

    /// Runs `f` with the swarm on a worker thread of the current rayon pool
    /// when the swarm steps on threads (see [`Swarm::set_serial`]), else
    /// here: for a loop of steps, as [`Swarm::run`] runs its own.
    ///
    /// Each step forks and joins twice (the robots' steps, the pair sweep;
    /// from 16 384 robots also the publishing). From a thread outside the
    /// pool, each fork hands the work to the pool and puts the caller to
    /// sleep until a worker wakes it, two thread switches a fork that cost
    /// more than a sparse step of a few hundred robots. On a worker, the
    /// caller takes its share of the work, and only the other workers
    /// wake: 1 000 robots of the tiled circle, on two threads, went from
    /// 0.68 s to 0.54 s for the whole run (one thread: 0.70 s).
    ///
    /// ```
    /// use nsb_swarm::{Swarm, SwarmOptions};
    /// let mut swarm = Swarm::new(
    ///     &[[0.0, 0.0], [10.0, 0.0]],
    ///     &[[10.0, 0.0], [0.0, 0.0]],
    ///     0.5, 1.0, 0.1, SwarmOptions::default(),
    /// ).unwrap();
    /// // Record each step's positions, as `run` steps.
    /// let trail = swarm.on_workers(|s| {
    ///     let mut trail = vec![s.positions().to_vec()];
    ///     while s.step() && s.steps() < 1_000 {
    ///         trail.push(s.positions().to_vec());
    ///     }
    ///     trail
    /// });
    /// assert!(trail.len() > 1);
    /// assert_eq!(swarm.report().reached, 2);
    /// ```
    pub fn on_workers<R: Send>(&mut self, f: impl FnOnce(&mut Self) -> R + Send) -> R {
        if self.on_threads() {
            rayon::scope(|_| f(self))
        } else {
            f(self)
        }
    }

    /// Whether this swarm's steps split their work over rayon's threads.
    fn on_threads(&self) -> bool {
        !self.serial && crate::parallel()
    }

    /// With `serial`, every step runs on the calling thread alone, whatever
    /// rayon's pools: one thread without a pool's hand-off each step (which
    /// costs more than a small swarm's step). The same bits either way.
    pub fn set_serial(&mut self, serial: bool) {
        self.serial = serial;
    }

    /// The number of robots.
    pub fn len(&self) -> usize {
        self.agents.len()
    }

    /// Whether the swarm has no robot.
    pub fn is_empty(&self) -> bool {
        self.agents.is_empty()
    }

    /// Steps taken.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// The time step Δt.
    pub fn dt(&self) -> f64 {
        self.recipe.dt
    }

    /// Each robot's controlled point (the look-ahead point of a unicycle).
    pub fn positions(&self) -> &[[f64; 2]] {
        &self.positions
    }

    /// The positions as one flat slice `[x0, y0, x1, y1, …]` (a NumPy `(n, 2)` view).
    pub fn positions_flat(&self) -> &[f64] {
        self.positions.as_flattened()
    }

    /// The centre of each robot's disc (the axle of a unicycle, else the position).
    pub fn centres(&self) -> &[[f64; 2]] {
        &self.centres
    }

    /// Each robot's velocity over the latest step (zero once it has stopped).
    pub fn velocities(&self) -> &[[f64; 2]] {
        &self.velocities
    }

    /// The velocities as one flat slice `[vx0, vy0, …]`.
    pub fn velocities_flat(&self) -> &[f64] {
        self.velocities.as_flattened()
    }

    /// Each robot's outcome: running, reached, stuck, timed out or diverged.
    pub fn outcomes(&self) -> &[Outcome] {
        &self.outcomes
    }

    /// Each robot's goal.
    pub fn goals(&self) -> &[[f64; 2]] {
        &self.goals
    }

    /// Each robot's radius.
    pub fn radii(&self) -> &[f64] {
        &self.radii
    }

    /// Each robot's max speed.
    pub fn max_speeds(&self) -> &[f64] {
        &self.max_speeds
    }

    /// Moves robot `i`'s goal (its goal task keeps its place and gains);
    /// a robot that had arrived sets off again.
    pub fn set_goal(&mut self, i: usize, goal: [f64; 2]) -> Result<(), SwarmError> {
        let robots = self.agents.len();
        let Some(a) = self.agents.get_mut(i) else {
            return Err(SwarmError::NoRobot { index: i, robots });
        };
        let target = Vector2::from(goal);
        a.goal_task
            .set_target(target)
            .map_err(robot_err(i, "goals"))?;
        if a.outcome == Outcome::Reached {
            a.depart();
        }
        a.stir();
        self.goals[i] = goal;
        self.outcomes[i] = a.outcome;
        Ok(())
    }

    /// Robot `i`'s keep-apart levels, highest priority first, each with its
    /// task's state and latest output (its goal task lies below them all).
    pub fn keep_apart(&self, i: usize) -> Option<&[KeepApart]> {
        self.agents.get(i).map(|a| a.levels())
    }

    /// What robot `i`'s keep-apart levels follow, highest priority first (as
    /// [`Swarm::keep_apart`]): `(true, j)` for robot j, `(false, s)` for
    /// static obstacle s.
    pub fn followed(&self, i: usize) -> Vec<(bool, usize)> {
        self.agents.get(i).map_or_else(Vec::new, |a| {
            a.levels().iter().map(KeepApart::followed).collect()
        })
    }

    /// Robot `i`'s heading, for unicycles.
    pub fn heading(&self, i: usize) -> Option<f64> {
        match self.agents.get(i)?.body {
            Body::Unicycle(u) => Some(u.heading()),
            Body::Holonomic(_) => None,
        }
    }

    /// Contacts so far.
    pub fn contacts(&self) -> &Contacts {
        &self.contacts
    }

    /// The run so far in numbers.
    pub fn report(&self) -> Report {
        Report::new(self.steps, &self.outcomes, self.last_arrival, self.contacts)
    }

    /// Bytes held by the swarm's arrays and index (not counting the allocator's overhead).
    pub fn bytes(&self) -> usize {
        use std::mem::size_of;
        let n = self.agents.capacity();
        n * (size_of::<Agent>() + size_of::<Moved>())
            + (self.positions.capacity() * 3 + self.goals.capacity()) * size_of::<[f64; 2]>()
            + (self.radii.capacity() + self.max_speeds.capacity()) * size_of::<f64>()
            + self.outcomes.capacity() * size_of::<Outcome>()
            + (self.present.capacity() + self.running.capacity() + self.touched.capacity())
            + self.grid.bytes()
            + self.neighbours.bytes()
    }
}

/// Every coordinate and radius of a shape within nsb-core's bounds (shapes
/// can be written as enum literals, past their checked constructors).
fn check_shape(shape: &Shape<f64, 2>) -> Result<(), nsb_core::Error> {
    use nsb_core::limits::check_vector;
    match shape {
        Shape::Circle { centre, radius } => {
            check_vector(*centre, Param::Position)?;
            check(*radius, Param::Radius).map(|_| ())
        }
        Shape::Segment { a, b } => {
            check_vector(*a, Param::Position)?;
            check_vector(*b, Param::Position).map(|_| ())
        }
        Shape::Polygon(_) | Shape::Polyline(_) => shape
            .outline()
            .iter()
            .try_for_each(|v| check_vector(*v, Param::Position).map(|_| ()))
            .and_then(|()| check(shape.radius(), Param::Radius).map(|_| ())),
    }
}

/// The options with every default filled in, checked.
fn resolve(
    o: &SwarmOptions,
    dt: f64,
    radii: &[f64],
    max_speeds: &[f64],
) -> Result<Recipe, SwarmError> {
    let largest_radius = radii.iter().copied().fold(0.0, f64::max);
    let option = |what, value: f64, ok: bool, expected| {
        if ok && value.is_finite() {
            Ok(value)
        } else {
            Err(SwarmError::Option {
                what,
                value,
                expected,
            })
        }
    };
    let n = o.neighbours as f64;
    option(
        "neighbours",
        n,
        o.neighbours < MAX_TASKS,
        "at most 11 (MAX_TASKS − 1)",
    )?;
    let (clearance, detection) = o.gaps(dt, max_speeds);
    let clearance = check(clearance, Param::Desired).map_err(core_err("clearance"))?;
    let gain = o.gain.unwrap_or(1.0 / dt);
    if o.rule == nsb_core::activation::Rule::Damper {
        option(
            "gain",
            gain,
            gain * dt <= 1.0 + 1e-12,
            "at most 1/dt (gain·dt ≤ 1) for the damper rule",
        )?;
    }
    for (what, escape) in [("escape", o.escape), ("obstacle_escape", o.obstacle_escape)] {
        if let Some(e) = escape {
            option(
                what,
                e,
                e > 0.0 && e <= 10.0,
                "in (0, 10] (a fraction of max speed)",
            )?;
        }
    }
    option(
        "jitter",
        o.jitter,
        (0.0..=1.0).contains(&o.jitter),
        "in [0, 1]",
    )?;
    if let Some(w) = o.stall_window {
        option("stall_window", w as f64, w >= 1, "at least 1 step")?;
    }
    let look_ahead = o.model.look_ahead();
    let prototype = Obstacle::circle(Vector2::zeros(), 0.0, clearance, detection)
        .map_err(core_err("detection"))?
        .with_gain(gain)
        .map_err(core_err("gain"))?
        .with_rule(o.rule);
    let unicycle = matches!(o.model, Model::Unicycle { .. });
    Ok(Recipe {
        dt,
        scheme: o.scheme,
        neighbours: o.neighbours,
        clearance,
        half_clearance: 0.5 * clearance,
        detection,
        look_ahead,
        largest_radius,
        distance: crate::agent::neighbour_task(&prototype),
        escape: o.escape,
        obstacle_escape: o.obstacle_escape.or(o.escape),
        reciprocal: o.reciprocal,
        inequalities: o.inequalities && o.rule == nsb_core::activation::Rule::Damper,
        stall_window: o.stall_window,
        parked: o.parked,
        relative_sides: unicycle,
        unknot: unicycle.then_some(crate::agent::UNKNOT_WINDOW),
        own_motion: true,
    })
}

/// Robot `i`'s body and stack.
fn agent(
    i: usize,
    start: Vector2<f64>,
    goal: Vector2<f64>,
    radius: f64,
    max_speed: f64,
    o: &SwarmOptions,
    r: &Recipe,
) -> Result<Agent, SwarmError> {
    let body = match o.model {
        Model::Holonomic => Body::Holonomic(Holonomic::new(start).map_err(robot_err(i, "starts"))?),
        Model::Unicycle {
            look_ahead,
            wheel_base,
            max_wheel_speed,
        } => {
            let to_goal = goal - start;
            let heading = if to_goal.norm() > 0.0 {
                to_goal.y.atan2(to_goal.x)
            } else {
                0.0
            };
            let u = Unicycle::with_point_at(start, heading, look_ahead, wheel_base)
                .map_err(robot_err(i, "starts"))?
                .with_max_wheel_speed(max_wheel_speed.unwrap_or(max_speed))
                .map_err(core_err("max_wheel_speed"))?;
            Body::Unicycle(u)
        }
    };
    let speed_limit = if o.speed_limit {
        Some(check(max_speed, Param::SpeedLimit).map_err(robot_err(i, "max_speeds"))?)
    } else {
        None
    };
    let key = o.jitter_keys.as_ref().map_or(i as u64, |k| k[i]);
    let cruise = max_speed * (1.0 - o.jitter * unit_hash(key));
    let goal_task = Goal::new(goal, o.goal_gain.unwrap_or(1.0 / r.dt))
        .map_err(robot_err(i, "goals"))?
        .with_max_speed(cruise)
        .map_err(robot_err(i, "max_speeds"))?;
    let escape = match r.escape {
        Some(f) => Escape::Tangential {
            speed: f * max_speed,
        },
        None => Escape::None,
    };
    let tolerance = o
        .goal_tolerance
        .unwrap_or((max_speed * r.dt).max(2.0 * r.look_ahead));
    let tolerance = check(tolerance, Param::Tolerance).map_err(core_err("goal_tolerance"))?;
    let mut a = Agent::new(goal_task, escape, speed_limit, body, tolerance, max_speed);
    a.obstacle_escape = match r.obstacle_escape {
        Some(f) => Escape::Tangential {
            speed: f * max_speed,
        },
        None => Escape::None,
    };
    a.stall_distance = o.stall_distance.unwrap_or(radius);
    Ok(a)
}

/// A number in `[0, 1)` drawn from `key` alone (SplitMix64's finaliser): the
/// same for a robot on every run, machine and thread count.
fn unit_hash(key: u64) -> f64 {
    let mut z = key.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}
