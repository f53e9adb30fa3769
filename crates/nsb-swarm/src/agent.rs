//! One robot: its own controller, kept from step to step, whose keep-apart
//! slots follow its nearest neighbours and obstacles, and its body.

use nsb_core::nalgebra::Vector2;
use nsb_core::prelude::*;
use nsb_core::task::Escape;

use crate::grid::Grid;
use crate::halfplane::{self, HalfPlane};
use crate::options::MAX_TASKS;

/// What an avoidance slot keeps apart from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Key {
    /// Another robot, by index.
    Robot(u32),
    /// A static obstacle, by index in the options' list.
    Obstacle(u32),
}

/// A neighbour or obstacle in reach this step, with its gap (0 is contact).
#[derive(Clone, Copy, Debug)]
struct Candidate {
    gap: f64,
    key: Key,
}

/// The robot's body: what turns a command into motion.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Body {
    Holonomic(Holonomic<f64, 2>),
    Unicycle(Unicycle<f64>),
}

impl Body {
    pub(crate) fn position(&self) -> Vector2<f64> {
        match self {
            Body::Holonomic(r) => r.position(),
            Body::Unicycle(r) => r.position(),
        }
    }

    /// The centre of the robot's disc: the axle of a unicycle.
    pub(crate) fn centre(&self) -> Vector2<f64> {
        match self {
            Body::Holonomic(r) => r.position(),
            Body::Unicycle(r) => r.axle(),
        }
    }

    fn apply(&mut self, v: &Vector2<f64>, dt: f64) {
        match self {
            Body::Holonomic(r) => r.apply(v, dt),
            Body::Unicycle(r) => r.apply(v, dt),
        }
    }
}

/// The controller type every robot runs.
pub(crate) type Stack = Controller<f64, Builtin<f64, 2>, 2, MAX_TASKS>;

/// What all robots read during a step: the state at step k and the recipe.
pub(crate) struct World<'a> {
    pub positions: &'a [[f64; 2]],
    pub velocities: &'a [[f64; 2]],
    pub radii: &'a [f64],
    /// Whether each robot is running (reacts to its neighbours).
    pub running: &'a [bool],
    pub grid: &'a Grid,
    pub obstacles: &'a [Shape<f64, 2>],
    pub recipe: &'a Recipe,
    /// The step being taken, `k`.
    pub step: usize,
}

/// The swarm-wide parameters of every robot's stack, resolved from the options.
#[derive(Clone, Debug)]
pub(crate) struct Recipe {
    pub dt: f64,
    pub neighbours: usize,
    pub clearance: f64,
    pub detection: f64,
    pub look_ahead: f64,
    pub largest_radius: f64,
    /// A keep-apart task with everything but its shape, velocity and escape.
    pub prototype: Obstacle<f64, 2>,
    pub escape: Option<f64>,
    /// The escape of the tasks for static obstacles.
    pub obstacle_escape: Option<f64>,
    pub reciprocal: bool,
    pub inequalities: bool,
    pub stall_window: Option<usize>,
}

/// One robot's private state, updated only by its own step.
#[derive(Clone, Debug)]
pub(crate) struct Agent {
    pub stack: Stack,
    /// `keys[s]` is what avoidance slot `s` keeps apart from; the goal is the
    /// last slot and has no key.
    keys: heapless::Vec<Key, MAX_TASKS>,
    pub body: Body,
    pub velocity: Vector2<f64>,
    pub outcome: Outcome,
    pub goal: Vector2<f64>,
    pub tolerance: f64,
    pub max_speed: f64,
    pub stall_distance: f64,
    checkpoint: Vector2<f64>,
}

impl Agent {
    pub(crate) fn new(
        stack: Stack,
        body: Body,
        goal: Vector2<f64>,
        tolerance: f64,
        max_speed: f64,
    ) -> Self {
        let mut agent = Self {
            stack,
            keys: heapless::Vec::new(),
            checkpoint: body.position(),
            body,
            velocity: Vector2::zeros(),
            outcome: Outcome::Running,
            goal,
            tolerance,
            max_speed,
            stall_distance: 0.0,
        };
        agent.check_arrival();
        agent
    }

    fn check_arrival(&mut self) {
        if (self.body.position() - self.goal).norm() < self.tolerance {
            self.outcome = Outcome::Reached;
            self.velocity = Vector2::zeros();
        }
    }

    /// Step k for robot `i`: neighbours and obstacles into the slots, the
    /// controller's command from the state at step k, then the motion.
    pub(crate) fn step(&mut self, i: usize, world: &World<'_>) {
        if self.outcome != Outcome::Running {
            return;
        }
        let r = world.recipe;
        let p = self.body.position();
        let mut near = heapless::Vec::<Candidate, MAX_TASKS>::new();
        self.gather(i, &p, world, &mut near);
        self.update_slots(i, world, &near);
        let v = self.stack.step(&p);
        let v = if r.inequalities { self.settle(v) } else { v };
        self.body.apply(&v, r.dt);
        let moved = self.body.position();
        if !nsb_core::limits::in_range(&moved) {
            self.outcome = Outcome::Diverged;
            self.velocity = Vector2::zeros();
            return;
        }
        self.velocity = match self.body {
            Body::Holonomic(_) => v,
            // The look-ahead point's velocity after the wheel limits and the
            // Euler step: what the neighbours will see it do.
            Body::Unicycle(_) => (moved - p) / r.dt,
        };
        self.check_arrival();
        let k = world.step + 1;
        if let (Outcome::Running, Some(window)) = (self.outcome, r.stall_window)
            && k.is_multiple_of(window)
        {
            if (moved - self.checkpoint).norm() < self.stall_distance {
                self.outcome = Outcome::Stuck;
                self.velocity = Vector2::zeros();
            }
            self.checkpoint = moved;
        }
    }

    /// The nearest neighbours (at most K) and obstacles within the detection
    /// gap, nearest first (ties by key), at most `MAX_TASKS − 1` in all.
    fn gather(
        &self,
        i: usize,
        p: &Vector2<f64>,
        world: &World<'_>,
        near: &mut heapless::Vec<Candidate, MAX_TASKS>,
    ) {
        let r = world.recipe;
        let own = world.radii[i] + r.look_ahead;
        let reach = r.detection + own + r.largest_radius + r.look_ahead;
        let room = (MAX_TASKS - 1).min(r.neighbours);
        let mut robots = heapless::Vec::<Candidate, MAX_TASKS>::new();
        world.grid.for_each_near(&[p.x, p.y], reach, |j| {
            if j == i {
                return;
            }
            let q = world.positions[j];
            let (dx, dy) = (q[0] - p.x, q[1] - p.y);
            let contact = own + world.radii[j] + r.look_ahead;
            let within = r.detection + contact;
            let d2 = dx * dx + dy * dy;
            if d2 < within * within {
                let gap = d2.sqrt() - contact;
                insert_sorted(
                    &mut robots,
                    room,
                    Candidate {
                        gap,
                        key: Key::Robot(j as u32),
                    },
                );
            }
        });
        for c in robots {
            insert_sorted(near, MAX_TASKS - 1, c);
        }
        for (s, shape) in world.obstacles.iter().enumerate() {
            let gap = shape.nearest(p).clearance - own;
            if gap < r.detection {
                insert_sorted(
                    near,
                    MAX_TASKS - 1,
                    Candidate {
                        gap,
                        key: Key::Obstacle(s as u32),
                    },
                );
            }
        }
    }

    /// Keeps the slots of neighbours still near (updating where they are and
    /// how fast they move), drops the others and adds new ones below the
    /// kept ones, above the goal. A kept slot never moves, so its task keeps
    /// its state (hysteresis memory, escape side) and no slot is copied: the
    /// priority among neighbours is the order they came near in (the
    /// inequality pass takes them nearest first).
    fn update_slots(&mut self, i: usize, world: &World<'_>, near: &[Candidate]) {
        // Drop the slots whose neighbour is no longer near.
        let mut s = self.keys.len();
        while s > 0 {
            s -= 1;
            if !near.iter().any(|c| c.key == self.keys[s]) {
                self.keys.remove(s);
                self.stack.remove(s);
            }
        }
        for c in near {
            let slot = match self.keys.iter().position(|k| *k == c.key) {
                Some(at) => at,
                None => {
                    let Some(task) = self.new_task(i, c.key, world) else {
                        continue;
                    };
                    let at = self.keys.len();
                    if self.stack.insert(at, task.into()).is_err() || self.keys.push(c.key).is_err()
                    {
                        continue;
                    }
                    at
                }
            };
            if let Key::Robot(j) = c.key {
                let j = j as usize;
                let (centre, velocity) = self.share(i, j, world);
                if let Builtin::Obstacle(o) = &mut self.stack.slots_mut()[slot].task {
                    // Published positions and velocities are finite and in
                    // range (a robot whose state leaves the range is diverged
                    // and stops), and so is a point between two of them.
                    let _ = o.set_centre(centre);
                    let _ = o.set_velocity(velocity);
                }
            }
        }
    }

    /// The keep-apart level enforced as inequalities over the NSB command
    /// `v` (see [`crate::halfplane`]): every detected neighbour's and
    /// obstacle's damper constraint `r̂·v ≥ λ (d − σ) + r̂·u`, nearest first.
    fn settle(&self, v: Vector2<f64>) -> Vector2<f64> {
        let mut planes = heapless::Vec::<(f64, HalfPlane), MAX_TASKS>::new();
        for slot in &self.stack.slots()[..self.keys.len()] {
            let (Builtin::Obstacle(o), Some(a)) = (&slot.task, slot.output().approach()) else {
                continue;
            };
            if a.detected() {
                let normal = slot.output().jacobian.row(0);
                let bound = a.gain * (a.desired - a.clearance) + normal.dot(&o.velocity());
                let plane = HalfPlane { normal, bound };
                // Nearest (smallest σ) first; ties keep the slot order.
                let at = planes
                    .iter()
                    .position(|(c, _)| a.clearance < *c)
                    .unwrap_or(planes.len());
                let _ = planes.insert(at, (a.clearance, plane));
            }
        }
        let mut sorted = [HalfPlane {
            normal: Vector2::zeros(),
            bound: 0.0,
        }; MAX_TASKS];
        for (to, (_, h)) in sorted.iter_mut().zip(&planes) {
            *to = *h;
        }
        halfplane::solve(v, &sorted[..planes.len()], self.max_speed.min(1e9))
    }

    /// Where robot i's keep-apart task for neighbour j puts the obstacle,
    /// and how fast it says it moves: the reciprocal damper (see the crate
    /// docs). With share α of the avoidance, the circle of radius
    /// `R = r_i + r_j (+ 2b)` is placed `R + α σ + (1 − α) d` from `p_i`
    /// towards `p_j` (so its gap σ' obeys `σ' − d = α (σ − d)`), moving at
    /// `(1 − α) v_i + α v_j`. α = ½ for a running neighbour (it does its half),
    /// 1 for one that has stopped, or without reciprocity.
    fn share(&self, i: usize, j: usize, world: &World<'_>) -> (Vector2<f64>, Vector2<f64>) {
        let r = world.recipe;
        let p = self.body.position();
        let q = Vector2::from(world.positions[j]);
        let u = Vector2::from(world.velocities[j]);
        if !(r.reciprocal && world.running[j]) {
            return (q, u);
        }
        let offset = q - p;
        let distance = offset.norm();
        if distance <= 0.0 {
            return (q, u);
        }
        let reach = world.radii[i] + world.radii[j] + 2.0 * r.look_ahead;
        let gap = distance - reach;
        let placed = reach + 0.5 * gap + 0.5 * r.clearance;
        (p + offset * (placed / distance), (self.velocity + u) * 0.5)
    }

    /// A fresh keep-apart task for `key`, seen from robot `i` at `p`.
    fn new_task(&self, i: usize, key: Key, world: &World<'_>) -> Option<Obstacle<f64, 2>> {
        let r = world.recipe;
        let fraction = match key {
            Key::Robot(_) => r.escape,
            Key::Obstacle(_) => r.obstacle_escape,
        };
        let escape = match fraction {
            Some(f) => Escape::Tangential {
                speed: f * self.max_speed,
            },
            None => Escape::None,
        };
        match key {
            Key::Robot(j) => {
                let j = j as usize;
                let mut o = r.prototype.with_escape(escape);
                o.set_shape(Shape::Circle {
                    centre: Vector2::from(world.positions[j]),
                    radius: world.radii[i] + world.radii[j] + 2.0 * r.look_ahead,
                });
                Some(o)
            }
            Key::Obstacle(s) => {
                // The shape inflated by the body: d and thr grow by its radius.
                let own = world.radii[i] + r.look_ahead;
                Obstacle::new(
                    world.obstacles[s as usize],
                    r.clearance + own,
                    r.detection + own,
                )
                .and_then(|o| o.with_gain(r.prototype.gain()))
                .map(|o| o.with_rule(r.prototype.rule()).with_escape(escape))
                .ok()
            }
        }
    }

    /// What the keep-apart slots follow, highest priority first.
    pub(crate) fn keys(&self) -> &[Key] {
        &self.keys
    }
}

/// Inserts `c` into `list` (sorted by gap, then key), keeping at most `cap`.
fn insert_sorted<const M: usize>(list: &mut heapless::Vec<Candidate, M>, cap: usize, c: Candidate) {
    let before = |a: &Candidate, b: &Candidate| a.gap < b.gap || (a.gap == b.gap && a.key < b.key);
    let at = list
        .iter()
        .position(|x| before(&c, x))
        .unwrap_or(list.len());
    if at >= cap {
        return;
    }
    if list.len() >= cap {
        list.pop();
    }
    let _ = list.insert(at, c);
}
