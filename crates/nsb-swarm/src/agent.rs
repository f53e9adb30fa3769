//! One robot: its own NSB stack, kept from step to step, whose keep-apart
//! levels follow its nearest neighbours and obstacles, and its body.
//!
//! The stack is nsb-core's tasks without nsb-core's [`Controller`]: each
//! keep-apart level holds only what a distance task needs ([`Distance`]'s
//! parameters, its [`Memory`], the neighbour's circle and velocity), about a
//! tenth of a general task slot, and the levels are combined by the same
//! [`Scheme::combine`] the controller uses, so a robot's command is the one a
//! controller holding the same tasks would give, bit for bit.

use nsb_core::linalg::saturate;
use nsb_core::nalgebra::Vector2;
use nsb_core::prelude::*;
use nsb_core::task::{Distance, Escape, Memory};

use crate::halfplane::{self, HalfPlane};
use crate::neighbours::Neighbours;
use crate::options::MAX_TASKS;

/// What a keep-apart level keeps apart from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Key {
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

/// The most keep-apart levels a robot holds: one slot of [`MAX_TASKS`] is its goal.
const LEVELS: usize = MAX_TASKS - 1;

/// One keep-apart level of a robot's stack: a neighbour or a static obstacle,
/// with its distance task's state and latest output.
#[derive(Clone, Copy, Debug)]
pub struct KeepApart {
    key: Key,
    /// A neighbour's circle (centre and radius `R`) as its task holds it.
    centre: Vector2<f64>,
    radius: f64,
    /// The velocity fed forward (eq. 4): the shared one of a neighbour, 0 for an obstacle.
    velocity: Vector2<f64>,
    /// `d` and `thr`: grown by the robot's radius for a static obstacle.
    desired: f64,
    detection: f64,
    memory: Memory<f64>,
    activation: f64,
    /// The latest gap σ.
    gap: f64,
    /// The task's σ at contact: half the clearance for a neighbour that
    /// takes half (see the crate docs), the body's radius for a static obstacle.
    contact: f64,
}

/// A step's half-planes, by level (see [`Agent::settle`]): computed with the
/// command, used once, never stored with the robot.
struct Planes {
    /// The damper's, for a detected level.
    damper: [Option<HalfPlane>; LEVELS],
    /// The contact guard's, for a level inside `d`.
    guard: [Option<HalfPlane>; LEVELS],
}

impl KeepApart {
    /// What it keeps apart from: `(true, j)` for robot j, `(false, s)` for static obstacle s.
    pub fn followed(&self) -> (bool, usize) {
        match self.key {
            Key::Robot(j) => (true, j as usize),
            Key::Obstacle(s) => (false, s as usize),
        }
    }

    /// Its activation at the latest step (0 inactive, 1 active).
    pub fn activation(&self) -> f64 {
        self.activation
    }

    /// The gap σ at the latest step (0 is contact; a neighbour's is measured
    /// to the circle the reciprocal damper places, see the crate docs).
    pub fn gap(&self) -> f64 {
        self.gap
    }

    /// Its memory: whether it was active, and the tangential escape's side.
    pub fn memory(&self) -> Memory<f64> {
        self.memory
    }

    /// The velocity fed forward (eq. 4).
    pub fn velocity(&self) -> Vector2<f64> {
        self.velocity
    }
}

/// What all robots read during a step: the state at step k and the recipe.
pub(crate) struct World<'a> {
    pub positions: &'a [[f64; 2]],
    pub velocities: &'a [[f64; 2]],
    pub radii: &'a [f64],
    /// Whether each robot is running (reacts to its neighbours).
    pub running: &'a [bool],
    /// Each robot's neighbours within reach (see [`crate::neighbours`]).
    pub neighbours: &'a Neighbours,
    pub obstacles: &'a [Shape<f64, 2>],
    pub recipe: &'a Recipe,
    /// The step being taken, `k`.
    pub step: usize,
}

/// The swarm-wide parameters of every robot's stack, resolved from the options.
#[derive(Clone, Debug)]
pub(crate) struct Recipe {
    pub dt: f64,
    pub scheme: Scheme,
    pub neighbours: usize,
    pub clearance: f64,
    pub detection: f64,
    pub look_ahead: f64,
    pub largest_radius: f64,
    /// A keep-apart task with everything but its shape, velocity and escape.
    pub prototype: Obstacle<f64, 2>,
    pub escape: Option<f64>,
    /// The escape of the levels for static obstacles.
    pub obstacle_escape: Option<f64>,
    pub reciprocal: bool,
    pub inequalities: bool,
    pub stall_window: Option<usize>,
}

/// One robot's private state, updated only by its own step.
#[derive(Clone, Debug)]
pub(crate) struct Agent {
    /// The keep-apart levels, highest priority first; the goal below them.
    levels: heapless::Vec<KeepApart, LEVELS>,
    pub goal_task: Goal<f64, 2>,
    escape: Escape<f64>,
    /// The escape of the levels for static obstacles (`escape` unless set).
    pub obstacle_escape: Escape<f64>,
    speed_limit: Option<f64>,
    /// The latest command (the reference of tasks that read the previous one).
    previous: Vector2<f64>,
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
        goal_task: Goal<f64, 2>,
        escape: Escape<f64>,
        speed_limit: Option<f64>,
        body: Body,
        tolerance: f64,
        max_speed: f64,
    ) -> Self {
        let mut agent = Self {
            levels: heapless::Vec::new(),
            goal: goal_task.target(),
            goal_task,
            escape,
            obstacle_escape: escape,
            speed_limit,
            previous: Vector2::zeros(),
            checkpoint: body.position(),
            body,
            velocity: Vector2::zeros(),
            outcome: Outcome::Running,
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

    /// Step k for robot `i`: neighbours and obstacles into the levels, the
    /// stack's command from the state at step k, then the motion.
    pub(crate) fn step(&mut self, i: usize, world: &World<'_>) {
        if self.outcome != Outcome::Running {
            return;
        }
        let r = world.recipe;
        let p = self.body.position();
        let mut near = heapless::Vec::<Candidate, MAX_TASKS>::new();
        self.gather(i, &p, world, &mut near);
        self.update_levels(i, world, &near);
        let mut planes = Planes {
            damper: [None; LEVELS],
            guard: [None; LEVELS],
        };
        let v = self.command(&p, world, &mut planes);
        let v = if r.inequalities {
            self.settle(v, &planes)
        } else {
            v
        };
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

    /// The stack's command at `p`, as nsb-core's `Controller::step` gives it:
    /// the goal, then each keep-apart level from the lowest priority up, each
    /// seeing what the levels below it propose; saturated at the speed limit;
    /// zero if not finite.
    fn command(
        &mut self,
        p: &Vector2<f64>,
        world: &World<'_>,
        planes: &mut Planes,
    ) -> Vector2<f64> {
        if !nsb_core::limits::in_range(p) {
            self.previous = Vector2::zeros();
            return self.previous;
        }
        let r = world.recipe;
        let scheme = r.scheme;
        let tuning = Tuning::default();
        let mut ctx = Context {
            position: *p,
            lower: Vector2::zeros(),
            previous: self.previous,
        };
        let goal = self.goal_task.evaluate(&ctx);
        ctx.lower = scheme.combine(&goal, &tuning, ctx.lower);
        let mut outputs = [TaskOutput::<f64, 2>::inactive(); LEVELS];
        let strict = scheme == Scheme::NsbStrict;
        let lazy = scheme == Scheme::Nsb;
        let mut params = Distance {
            desired: 0.0,
            detection: 0.0,
            gain: r.prototype.gain(),
            rule: r.prototype.rule(),
            reference: r.prototype.reference(),
            escape: self.escape,
        };
        for (s, level) in self.levels.iter_mut().enumerate().rev() {
            let near = match level.key {
                Key::Robot(_) => Shape::<f64, 2>::Circle {
                    centre: level.centre,
                    radius: level.radius,
                }
                .nearest(p),
                Key::Obstacle(o) => world.obstacles[o as usize].nearest(p),
            };
            params.desired = level.desired;
            params.detection = level.detection;
            params.escape = match level.key {
                Key::Robot(_) => self.escape,
                Key::Obstacle(_) => self.obstacle_escape,
            };
            let m = params.measure(&near, &level.velocity, &level.memory, &ctx);
            let a = &m.approach;
            level.activation = m.activation;
            level.gap = a.clearance;
            let fed = m.r_hat.dot(&level.velocity);
            planes.damper[s] = a.detected().then_some(HalfPlane {
                normal: m.r_hat,
                bound: a.gain * (a.desired - a.clearance) + fed,
            });
            // Inside d, the damper asks for more than the speed may give (two
            // neighbours on either side, both inside): the guard, taken
            // before every damper plane, lets this robot's share of the gap
            // close by at most half in a step, so no pair touches whatever
            // the dampers give up.
            planes.guard[s] = (a.clearance < a.desired).then_some(HalfPlane {
                normal: m.r_hat,
                bound: -0.5 * (a.clearance - level.contact) / r.dt + fed,
            });
            if lazy && m.activation <= 0.0 {
                // NSB passes an inactive level's `below` through unchanged.
                params.forget(&m, &mut level.memory);
                continue;
            }
            let out = params.finish(&m, &mut level.memory);
            ctx.lower = scheme.combine(&out, &tuning, ctx.lower);
            if strict {
                outputs[s] = out;
            }
        }
        let v = if strict {
            let n = self.levels.len();
            nsb_core::coordination::nsb::strict(outputs[..n].iter().chain([&goal]))
        } else {
            ctx.lower
        };
        let v = match self.speed_limit {
            Some(limit) => saturate(v, limit),
            None => v,
        };
        self.previous = if v.iter().all(|x| x.is_finite()) {
            v
        } else {
            Vector2::zeros()
        };
        self.previous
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
        let room = LEVELS.min(r.neighbours);
        let mut found = Nearest::new(room);
        // Every robot whose point is within the largest reach of any pair,
        // `thr + 2 (largest radius + look-ahead)`, found by the grid's sweep.
        for &j in world.neighbours.of(i) {
            let (j, q) = (j as usize, &world.positions[j as usize]);
            let (dx, dy) = (q[0] - p.x, q[1] - p.y);
            let contact = own + world.radii[j] + r.look_ahead;
            let within = r.detection + contact;
            let d2 = dx * dx + dy * dy;
            if d2 < within * within && j != i {
                found.offer(Candidate {
                    gap: d2.sqrt() - contact,
                    key: Key::Robot(j as u32),
                });
            }
        }
        // With no obstacle yet, the K nearest are the list the obstacles join.
        for c in found.as_slice() {
            let _ = near.push(*c);
        }
        for (s, shape) in world.obstacles.iter().enumerate() {
            let gap = shape.nearest(p).clearance - own;
            if gap < r.detection {
                insert_sorted(
                    near,
                    LEVELS,
                    Candidate {
                        gap,
                        key: Key::Obstacle(s as u32),
                    },
                );
            }
        }
    }

    /// Keeps the levels of neighbours still near (updating where they are and
    /// how fast they move), drops the others and adds new ones below the
    /// kept ones, above the goal. A kept level never moves, so its task keeps
    /// its state (hysteresis memory, escape side): the priority among
    /// neighbours is the order they came near in (the inequality pass takes
    /// them nearest first).
    fn update_levels(&mut self, i: usize, world: &World<'_>, near: &[Candidate]) {
        // Each level finds its candidate (one pass of key comparisons); the
        // levels that keep one close up in order, the others are dropped.
        let mut matched = [false; MAX_TASKS];
        let mut kept = 0;
        for l in 0..self.levels.len() {
            let key = self.levels[l].key;
            if let Some(c) = near.iter().position(|c| c.key == key) {
                matched[c] = true;
                self.levels[kept] = self.levels[l];
                self.follow(kept, i, world);
                kept += 1;
            }
        }
        self.levels.truncate(kept);
        // The new ones below, in the order of `near` (nearest first).
        for (c, _) in near.iter().zip(matched).filter(|(_, m)| !m) {
            let Some(level) = self.new_level(i, c.key, world) else {
                continue;
            };
            if self.levels.push(level).is_ok() {
                self.follow(self.levels.len() - 1, i, world);
            }
        }
    }

    /// Level `l`'s neighbour where it is now and how fast it moves (see
    /// [`Agent::share`]); a static obstacle's level has nothing to follow.
    fn follow(&mut self, l: usize, i: usize, world: &World<'_>) {
        if let Key::Robot(j) = self.levels[l].key {
            let (centre, velocity, half) = self.share(i, j as usize, world);
            let level = &mut self.levels[l];
            // As `Obstacle::set_centre` moves a circle: by the difference.
            level.centre += centre - level.centre;
            level.velocity = velocity;
            // σ' = ½ (σ + d) when shared: ½ d at contact.
            level.contact = if half {
                0.5 * world.recipe.clearance
            } else {
                0.0
            };
        }
    }

    /// The keep-apart level enforced as inequalities over the stack's command
    /// `v` (see [`crate::halfplane`]): every detected neighbour's and
    /// obstacle's damper constraint `r̂·v ≥ λ (d − σ) + r̂·u`, nearest first.
    fn settle(&self, v: Vector2<f64>, planes: &Planes) -> Vector2<f64> {
        let levels = &self.levels;
        // The detected levels by gap, nearest first; ties keep the level order.
        let mut order = [0usize; LEVELS];
        let mut n = 0;
        for (l, level) in levels.iter().enumerate() {
            if planes.damper[l].is_some() {
                let mut at = n;
                while at > 0 && level.gap < levels[order[at - 1]].gap {
                    order[at] = order[at - 1];
                    at -= 1;
                }
                order[at] = l;
                n += 1;
            }
        }
        // The contact guards first, then the dampers, each nearest first.
        let mut sorted = [HalfPlane {
            normal: Vector2::zeros(),
            bound: 0.0,
        }; halfplane::MAX_PLANES];
        let guards = order[..n].iter().filter_map(|&l| planes.guard[l]);
        let dampers = order[..n].iter().filter_map(|&l| planes.damper[l]);
        let mut count = 0;
        for (to, plane) in sorted.iter_mut().zip(guards.chain(dampers)) {
            *to = plane;
            count += 1;
        }
        halfplane::solve(v, &sorted[..count], self.max_speed.min(1e9))
    }

    /// Where robot i's keep-apart task for neighbour j puts the obstacle,
    /// and how fast it says it moves: the reciprocal damper (see the crate
    /// docs). With share α of the avoidance, the circle of radius
    /// `R = r_i + r_j (+ 2b)` is placed `R + α σ + (1 − α) d` from `p_i`
    /// towards `p_j` (so its gap σ' obeys `σ' − d = α (σ − d)`), moving at
    /// `(1 − α) v_i + α v_j`. α = ½ for a running neighbour (it does its half),
    /// 1 for one that has stopped, or without reciprocity.
    /// Whether the avoidance is shared is the third value.
    fn share(&self, i: usize, j: usize, world: &World<'_>) -> (Vector2<f64>, Vector2<f64>, bool) {
        let r = world.recipe;
        let p = self.body.position();
        let q = Vector2::from(world.positions[j]);
        let u = Vector2::from(world.velocities[j]);
        if !(r.reciprocal && world.running[j]) {
            return (q, u, false);
        }
        let offset = q - p;
        let distance = offset.norm();
        if distance <= 0.0 {
            return (q, u, false);
        }
        let reach = world.radii[i] + world.radii[j] + 2.0 * r.look_ahead;
        let gap = distance - reach;
        let placed = reach + 0.5 * gap + 0.5 * r.clearance;
        (
            p + offset * (placed / distance),
            (self.velocity + u) * 0.5,
            true,
        )
    }

    /// A fresh keep-apart level for `key`, seen from robot `i`.
    fn new_level(&self, i: usize, key: Key, world: &World<'_>) -> Option<KeepApart> {
        let r = world.recipe;
        let (centre, radius, desired, detection) = match key {
            Key::Robot(j) => {
                let j = j as usize;
                let radius = world.radii[i] + world.radii[j] + 2.0 * r.look_ahead;
                let o = &r.prototype;
                (
                    Vector2::from(world.positions[j]),
                    radius,
                    o.desired(),
                    o.detection(),
                )
            }
            Key::Obstacle(s) => {
                // The shape inflated by the body: d and thr grow by its radius
                // (checked as the obstacle task checks them).
                let own = world.radii[i] + r.look_ahead;
                let shape = world.obstacles[s as usize];
                let o = Obstacle::new(shape, r.clearance + own, r.detection + own).ok()?;
                (shape.centre(), 0.0, o.desired(), o.detection())
            }
        };
        Some(KeepApart {
            key,
            centre,
            radius,
            velocity: Vector2::zeros(),
            desired,
            detection,
            memory: Memory::default(),
            activation: 0.0,
            gap: f64::INFINITY,
            contact: desired - r.clearance,
        })
    }

    /// The keep-apart levels, highest priority first.
    pub(crate) fn levels(&self) -> &[KeepApart] {
        &self.levels
    }
}

/// `a` comes before `b`: by gap, then key (a total order: gaps are finite).
#[inline]
fn before(a: &Candidate, b: &Candidate) -> bool {
    a.gap < b.gap || (a.gap == b.gap && a.key < b.key)
}

/// The K nearest candidates so far, sorted by [`before`]: a crowd offers
/// dozens within reach, most of them farther than the K-th, which costs one
/// comparison; a nearer one is put in place by one insertion-sort pass.
struct Nearest {
    cap: usize,
    len: usize,
    items: [Candidate; LEVELS],
}

impl Nearest {
    fn new(cap: usize) -> Self {
        Self {
            cap: cap.min(LEVELS),
            len: 0,
            items: [Candidate {
                gap: f64::INFINITY,
                key: Key::Robot(0),
            }; LEVELS],
        }
    }

    #[inline]
    fn offer(&mut self, c: Candidate) {
        if self.len == self.cap {
            if self.cap == 0 || !before(&c, &self.items[self.cap - 1]) {
                return;
            }
        } else {
            self.len += 1;
        }
        let mut at = self.len - 1;
        while at > 0 && before(&c, &self.items[at - 1]) {
            self.items[at] = self.items[at - 1];
            at -= 1;
        }
        self.items[at] = c;
    }

    fn as_slice(&self) -> &[Candidate] {
        &self.items[..self.len]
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
