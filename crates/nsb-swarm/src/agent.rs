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
use crate::options::{MAX_TASKS, Parked};

/// What a keep-apart level keeps apart from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Key {
    /// Another robot, by index.
    Robot(u32),
    /// A static obstacle, by index in the options' list.
    Obstacle(u32),
}

impl Key {
    /// The key as one integer in the keys' order (robots first, by index),
    /// so that a candidate's key is one comparison.
    #[inline]
    fn code(self) -> u64 {
        match self {
            Key::Robot(j) => u64::from(j),
            Key::Obstacle(s) => 1 << 32 | u64::from(s),
        }
    }

    /// The key of [`Key::code`] `code`.
    #[inline]
    fn from_code(code: u64) -> Self {
        if code >> 32 == 0 {
            Key::Robot(code as u32)
        } else {
            Key::Obstacle(code as u32)
        }
    }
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

    /// Moves the controlled point by `v dt`: a unicycle with a `drive` by
    /// the wheels set for that displacement over its Euler step (see
    /// [`Drive::command`]), one without (moved by a host) by the look-ahead
    /// model's continuous-time inverse.
    fn apply(&mut self, v: &Vector2<f64>, dt: f64, drive: Option<&Drive>) {
        match self {
            Body::Holonomic(r) => r.apply(v, dt),
            Body::Unicycle(r) => r.apply(&drive.map_or(*v, |d| d.command(*v)), dt),
        }
    }

    /// A unicycle's drive for this step, when the swarm moves it itself
    /// ([`Recipe::own_motion`]).
    fn drive(&self, r: &Recipe) -> Option<Drive> {
        match self {
            Body::Unicycle(u) if r.own_motion => Some(Drive::of(u, r.dt)),
            _ => None,
        }
    }
}

/// A unicycle's knot window, in steps (50 s at the benchmarks' Δt of
/// 0.25 s): chosen on 700 runs of `swarm_worlds.py`'s generator's unicycle
/// worlds (699 finish with it, 696 with 100 steps, 686 without), then run
/// on 300 fresh ones (299 finish, 293 without). See the crate docs, "Knots".
pub(crate) const UNKNOT_WINDOW: usize = 200;

/// The most keep-apart levels a robot holds: one slot of [`MAX_TASKS`] is its goal.
const LEVELS: usize = MAX_TASKS - 1;

// A step marks its matched candidates in one `u32` (see `update_levels`).
const _: () = assert!(LEVELS <= 32);
// The inequality pass holds every level's guard and damper and a
// unicycle's four sides of its reach: none is ever dropped.
const _: () = assert!(2 * LEVELS + 4 <= halfplane::MAX_PLANES);

/// One keep-apart level of a robot's stack: a neighbour or a static obstacle,
/// with its distance task's state and latest output.
#[derive(Clone, Copy, Debug)]
pub struct KeepApart {
    /// What it keeps apart from, as its [`Key::code`]: the levels are
    /// matched to the step's candidates by code.
    code: u64,
    /// A neighbour's circle (centre and radius `R`) as its task holds it.
    centre: Vector2<f64>,
    radius: f64,
    /// The velocity fed forward (eq. 4): the shared one of a neighbour, 0 for an obstacle.
    velocity: Vector2<f64>,
    memory: Memory<f64>,
    activation: f64,
    /// The latest gap σ.
    gap: f64,
    // Its `d` and `thr` (the recipe's for a neighbour, grown by the robot's
    // radius for a static obstacle) and its σ at contact are not kept: the
    // step derives them (see `Zone`), and a level is read every step.
}

/// One detected level's half-planes of a step (see [`Agent::settle`]):
/// computed with the command, used once, never stored with the robot.
#[derive(Clone, Copy, Debug)]
struct LevelPlanes {
    /// The level's gap σ, which orders the inequality pass.
    gap: f64,
    /// The damper's half-plane.
    damper: HalfPlane,
    /// The contact guard's bound (on the damper's normal), for a level inside `d`.
    guard: Option<f64>,
}

/// The detected levels' half-planes, lowest priority first (the order the
/// command visits the levels in); only what a step fills is written.
type Planes = heapless::Vec<LevelPlanes, LEVELS>;

impl KeepApart {
    /// What it keeps apart from: `(true, j)` for robot j, `(false, s)` for static obstacle s.
    pub fn followed(&self) -> (bool, usize) {
        match self.key() {
            Key::Robot(j) => (true, j as usize),
            Key::Obstacle(s) => (false, s as usize),
        }
    }

    /// What it keeps apart from.
    #[inline]
    fn key(&self) -> Key {
        Key::from_code(self.code)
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
    /// Which robots' published state (point, velocity, outcome) the latest
    /// publishing changed, if it kept track (see [`World::still`]).
    pub changed: Option<&'a [bool]>,
}

impl World<'_> {
    /// Whether robot i reads at this step what it read at the one before:
    /// neither it nor any robot in its list or its levels changed at the
    /// publishing between. A robot that joined its list changed; one that
    /// left it changed too, and mattered only if it was a candidate, which
    /// a level follows (every candidate robot is given one).
    fn still(&self, i: usize, levels: &[KeepApart]) -> bool {
        let Some(changed) = self.changed else {
            return false;
        };
        let moved = |j: usize| changed.get(j).copied().unwrap_or(true);
        !moved(i)
            && self.neighbours.of(i).iter().all(|&j| !moved(j as usize))
            && levels.iter().all(|l| match l.key() {
                Key::Robot(j) => !moved(j as usize),
                Key::Obstacle(_) => true,
            })
    }
}

/// The swarm-wide parameters of every robot's stack, resolved from the options.
#[derive(Clone, Debug)]
pub(crate) struct Recipe {
    pub dt: f64,
    pub scheme: Scheme,
    pub neighbours: usize,
    pub clearance: f64,
    /// `0.5 · clearance`, which every neighbour's level reads twice a step.
    pub half_clearance: f64,
    pub detection: f64,
    pub look_ahead: f64,
    pub largest_radius: f64,
    /// A neighbour's distance task (see [`neighbour_task`]), without its
    /// escape: a step reads it as it is, not field by field.
    pub distance: Distance<f64>,
    pub escape: Option<f64>,
    /// The escape of the levels for static obstacles.
    pub obstacle_escape: Option<f64>,
    pub reciprocal: bool,
    pub inequalities: bool,
    pub stall_window: Option<usize>,
    pub parked: Parked,
    /// A neighbour's escape side is chosen in the neighbour's frame, from
    /// the pair's relative velocity of the step before (see
    /// `Pass::choose_side`): unicycles. Holonomic robots keep nsb-core's
    /// side, from the reference velocity alone: a relative side (then from
    /// the reference velocity relative to the neighbour's) sped up holonomic
    /// random swaps too, but slowed the classic circle (its last robot home
    /// at step 2 305 instead of 1 809); the pair's side moved the circles'
    /// makespans by −10 % to +7 % (chaos, no trend), and the holonomic runs
    /// are the benchmarks' reference.
    pub relative_sides: bool,
    /// The window, in steps, of a unicycle's way out of a knot (see
    /// [`Agent::unknot`]): [`UNKNOT_WINDOW`]; `None` for holonomic robots,
    /// whose 150 random worlds all finish without it (and whose runs are the
    /// benchmarks' reference: with it, the circles' makespans moved by
    /// −19 % to +24 %, chaos without a trend).
    pub unknot: Option<usize>,
    /// The swarm moves its robots itself (its own steps), by nsb-core's
    /// Euler step: a unicycle's command is then sought within its wheels'
    /// reach and realised exactly over the step (see `drive`). Off while a
    /// host's [`Swarm::command`](crate::Swarm::command) steps it: the host
    /// moves the robots by a model of its own, and gets the look-ahead
    /// model's continuous-time commands.
    pub own_motion: bool,
}

/// The distance task of a neighbour's level from a keep-apart task with
/// everything but its shape, velocity and escape: `prototype`, with no escape (each robot's own is set where one is read).
pub(crate) fn neighbour_task(prototype: &Obstacle<f64, 2>) -> Distance<f64> {
    Distance {
        desired: prototype.desired(),
        detection: prototype.detection(),
        gain: prototype.gain(),
        rule: prototype.rule(),
        reference: prototype.reference(),
        escape: Escape::None,
    }
}

impl Recipe {
    /// Whether a robot with this outcome steps (and reacts to its
    /// neighbours, taking its half of each avoidance): while on its way,
    /// and once arrived if it yields.
    pub fn steps(&self, outcome: Outcome) -> bool {
        outcome == Outcome::Running || (outcome == Outcome::Reached && self.parked == Parked::Yield)
    }
}

/// One robot's private state, updated only by its own step.
///
/// In declared order (`repr(C)`): what every step reads first, then the
/// levels from their length up, then what only a stall window or a static
/// obstacle reads. A step of a robot with k levels then touches one run of
/// about `240 + 88 k` bytes, not a head, the levels and a tail 1 KB
/// apart, so the next line is the one the hardware fetches anyway.
#[derive(Clone, Debug)]
#[repr(C)]
pub(crate) struct Agent {
    pub body: Body,
    pub goal_task: Goal<f64, 2>,
    escape: Escape<f64>,
    speed_limit: Option<f64>,
    /// The latest command (the reference of tasks that read the previous one).
    previous: Vector2<f64>,
    pub velocity: Vector2<f64>,
    /// The goal tolerance as a bound on the squared distance (see [`below_root`]).
    arrival: f64,
    pub max_speed: f64,
    pub outcome: Outcome,
    /// The latest step left the robot as it found it (a parked holonomic
    /// robot at rest, see [`Rest`]): with what it read unchanged, the next
    /// would too, so it is skipped. Cleared wherever a robot is changed
    /// from outside a step ([`Agent::stir`]).
    quiet: bool,
    /// The keep-apart levels, highest priority first; the goal below them.
    levels: heapless::Vec<KeepApart, LEVELS>,
    /// The escape of the levels for static obstacles (`escape` unless set).
    pub obstacle_escape: Escape<f64>,
    pub stall_distance: f64,
    /// Where the stall window began; `None`: a window begins at the next
    /// boundary, untested (the robot has just set off again, see
    /// [`Agent::depart`]).
    checkpoint: Option<Vector2<f64>>,
    /// Where the robot was at the latest knot window's boundary it ran
    /// through (see [`Agent::unknot`]); `None` until the first, so the
    /// window from the start, while a crowd spreads out, goes untested. An
    /// arrival does not reset it: a robot pushed off its goal and on its
    /// way again is tested at the next boundary against where it was
    /// before it arrived (and within `stall_distance` of its goal, not at all).
    knot_from: Option<Vector2<f64>>,
    /// The steps skipped at rest, for the tests that they are taken.
    #[cfg(test)]
    pub(crate) skipped: usize,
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
            goal_task,
            escape,
            obstacle_escape: escape,
            speed_limit,
            previous: Vector2::zeros(),
            checkpoint: Some(body.position()),
            knot_from: None,
            #[cfg(test)]
            skipped: 0,
            body,
            velocity: Vector2::zeros(),
            outcome: Outcome::Running,
            quiet: false,
            arrival: below_root(tolerance),
            max_speed,
            stall_distance: 0.0,
        };
        agent.check_arrival();
        agent
    }

    /// `‖p − g‖ < tolerance`, bit for bit, without the square root that the
    /// step's end would wait on.
    fn home(&self) -> bool {
        (self.body.position() - self.goal_task.target()).norm_squared() < self.arrival
    }

    fn check_arrival(&mut self) {
        if self.home() {
            self.outcome = Outcome::Reached;
            self.velocity = Vector2::zeros();
        }
    }

    /// Step k for robot `i`: neighbours and obstacles into the levels, the
    /// stack's command from the state at step k, then the motion. Returns
    /// whether it stepped (see [`Recipe::steps`]).
    #[inline]
    pub(crate) fn step(&mut self, i: usize, world: &World<'_>) -> bool {
        match self.outcome {
            Outcome::Running => self.advance(i, world),
            Outcome::Reached if world.recipe.parked == Parked::Yield => self.park(i, world),
            _ => return false,
        }
        true
    }

    /// [`Agent::step`] for a robot that has arrived: a parked robot that
    /// its latest step left as it was, reading what that step read, is at
    /// a fixed point of the step (the same bits), so it is not stepped.
    /// Out of line: the robots on their way never pay for it.
    #[inline(never)]
    fn park(&mut self, i: usize, world: &World<'_>) {
        if self.quiet && world.still(i, &self.levels) {
            #[cfg(test)]
            {
                self.skipped += 1;
            }
            return;
        }
        self.quiet = false;
        let rest = world.changed.and_then(|_| Rest::of(self));
        self.advance(i, world);
        self.quiet = rest.is_some_and(|rest| rest.is(self));
    }

    /// [`Agent::step`] in full, for a robot that steps.
    #[inline(never)]
    fn advance(&mut self, i: usize, world: &World<'_>) {
        let r = world.recipe;
        debug_assert!(r.steps(self.outcome), "a robot that does not step");
        let p = self.body.position();
        // The goal's part of the command first: it reads nothing the levels
        // change, and its square root and division then overlap the gather
        // instead of holding up every level's test of it.
        let goal = self.goal(&p, r);
        let mut near = Near::new();
        self.gather(i, &p, world, &mut near);
        let distances = self.update_levels(i, world, &near);
        let mut planes = Planes::new();
        let v = self.command(i, &p, goal, world, &distances, &mut planes);
        let drive = self.body.drive(r);
        let v = if r.inequalities {
            self.settle(v, &planes, drive.as_ref())
        } else {
            // Within the wheels' reach, where the step moves the point exactly.
            drive.map_or(v, |d| d.clip(v))
        };
        self.body.apply(&v, r.dt, drive.as_ref());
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
        if self.outcome == Outcome::Running {
            self.check_arrival();
        } else if !self.home() {
            // A parked robot pushed out of its tolerance is on its way again
            // until it is back: `Reached` says where a robot is, so a run
            // ends only once every robot is home at the same time.
            self.depart();
        }
        let k = world.step + 1;
        if let (Outcome::Running, Some(window)) = (self.outcome, r.unknot)
            && k.is_multiple_of(window)
        {
            self.unknot(moved);
        }
        if let (Outcome::Running, Some(window)) = (self.outcome, r.stall_window)
            && k.is_multiple_of(window)
        {
            if self.held(self.checkpoint, moved) {
                self.outcome = Outcome::Stuck;
                self.velocity = Vector2::zeros();
            }
            self.checkpoint = Some(moved);
        }
    }

    /// A knot's way out, at the end of each window of [`Recipe::unknot`]
    /// steps: a robot on its way that moved less than `stall_distance` over
    /// the window, and is not within that of its goal, reverses the escape
    /// side of each neighbour's level. A knot (robots at `d` from each
    /// other, each escape balanced by the goals' pull and the parked robots
    /// around) holds its robots as long as each other, so the partners
    /// reverse theirs at the same step and a pair's sides stay alike; the
    /// knot then turns the other way round. Not the stall detector: a robot
    /// waiting its turn in a crowd that reverses gives way the other way,
    /// and nothing stops.
    fn unknot(&mut self, moved: Vector2<f64>) {
        if self.held(self.knot_from, moved) {
            for level in &mut self.levels {
                if let Key::Robot(_) = level.key() {
                    level.memory.escape_side = level.memory.escape_side.map(|s| -s);
                }
            }
        }
        self.knot_from = Some(moved);
    }

    /// Whether a window that began at `from` (`None`: untested) and ends at
    /// `moved` held the robot: less than `stall_distance` travelled, and
    /// not within that of its goal. Nearer its goal than the progress a
    /// window asks for, a robot cannot make that progress: held there
    /// (pushed off its goal by a passing neighbour, say), it is not in a
    /// local minimum.
    fn held(&self, from: Option<Vector2<f64>>, moved: Vector2<f64>) -> bool {
        from.is_some_and(|from| {
            (moved - from).norm() < self.stall_distance
                && (moved - self.goal_task.target()).norm() >= self.stall_distance
        })
    }

    /// An arrived robot on its way again (pushed out of its goal tolerance,
    /// or given a new goal). Its stall window restarts: measured from where
    /// it stood before it arrived, a robot pushed a little off its goal
    /// would be stuck at the next window's end, having travelled nothing.
    pub(crate) fn depart(&mut self) {
        self.outcome = Outcome::Running;
        self.checkpoint = None;
    }

    /// Marks the robot changed from outside a step: its next step is taken
    /// in full (see [`Agent::quiet`](Agent)).
    pub(crate) fn stir(&mut self) {
        self.quiet = false;
    }

    /// Whether its next step may be skipped (see [`Agent::park`]).
    #[cfg(test)]
    pub(crate) fn quiet(&self) -> bool {
        self.quiet
    }

    /// The stack's command at `p`, as nsb-core's `Controller::step` gives it:
    /// the goal, then each keep-apart level from the lowest priority up, each
    /// seeing what the levels below it propose; saturated at the speed limit;
    /// zero if not finite. Each level first follows its neighbour (see
    /// [`follow`], at its neighbour's centre distance in `distances`); a
    /// detected level's half-planes go to `planes`.
    fn command(
        &mut self,
        i: usize,
        p: &Vector2<f64>,
        goal: Vector2<f64>,
        world: &World<'_>,
        distances: &[f64; LEVELS],
        planes: &mut Planes,
    ) -> Vector2<f64> {
        let own_velocity = self.velocity;
        let n = self.levels.len();
        // Every level follows its neighbour and is sighted first, in a pass
        // of its own: neither reads what the levels' pass changes, so their
        // square roots and divisions no longer wait behind the level above.
        let damper = world.recipe.distance.rule == Rule::Damper;
        let mut seen = [(0.0, None); LEVELS];
        for ((level, &distance), seen) in self.levels.iter_mut().zip(distances).zip(&mut seen) {
            if let Key::Robot(j) = level.key() {
                let contact = follow(level, i, j as usize, p, distance, &own_velocity, world);
                *seen = (contact, if damper { sight(level, p) } else { None });
            }
        }
        if !nsb_core::limits::in_range(p) {
            // No command, but the levels have followed their neighbours all the same.
            self.previous = Vector2::zeros();
            return self.previous;
        }
        let r = world.recipe;
        let mut pass = Pass {
            ctx: Context {
                position: *p,
                lower: goal,
                previous: self.previous,
            },
            recipe: r,
            velocities: world.velocities,
            escape: self.escape,
            planes,
            outputs: heapless::Vec::new(),
        };
        for (level, &(contact, sight)) in self.levels.iter_mut().zip(&seen[..n]).rev() {
            // Each kind of level measured and taken apart: no shape or
            // measure of either kind to pass between them.
            match level.key() {
                Key::Robot(_) => pass.take_neighbour(level, contact, sight, p),
                Key::Obstacle(o) => {
                    let zone = obstacle_zone(i, world);
                    let near = world.obstacles[o as usize].nearest(p);
                    let contact = zone.desired - r.clearance;
                    pass.take_at(level, zone, self.obstacle_escape, contact, &near);
                }
            }
        }
        let v = if r.scheme == Scheme::NsbStrict {
            let goal = self.goal_task.evaluate(&pass.ctx);
            nsb_core::coordination::nsb::strict(pass.outputs.iter().rev().chain([&goal]))
        } else {
            pass.ctx.lower
        };
        let v = match self.speed_limit {
            Some(limit) => saturate(v, limit),
            None => v,
        };
        // `0 · x` is ±0 for a finite x and NaN for ±∞ or NaN: both
        // coordinates finite in one comparison, behind a branch (a
        // command is almost never infinite).
        self.previous = if v.x * 0.0 + v.y * 0.0 == 0.0 {
            v
        } else {
            not_finite()
        };
        self.previous
    }

    /// The goal's part of the stack's command at `p`: what the goal task
    /// proposes, combined over nothing below it. Only the strict scheme
    /// keeps the goal's output (and evaluates it again at the end: the task
    /// is memoryless); the others read its velocity alone, so the rest of
    /// the output is never built.
    #[inline(always)]
    fn goal(&mut self, p: &Vector2<f64>, r: &Recipe) -> Vector2<f64> {
        let ctx = Context {
            position: *p,
            lower: Vector2::zeros(),
            previous: self.previous,
        };
        r.scheme.combine(
            &self.goal_task.evaluate(&ctx),
            &Tuning::default(),
            ctx.lower,
        )
    }

    /// The nearest neighbours (at most K) and obstacles within the detection
    /// gap, nearest first (ties by key), at most `MAX_TASKS − 1` in all.
    fn gather(&self, i: usize, p: &Vector2<f64>, world: &World<'_>, near: &mut Near) {
        let r = world.recipe;
        let own = world.radii[i] + r.look_ahead;
        let mut found = Nearest {
            cap: LEVELS.min(r.neighbours),
            items: near,
        };
        // Every robot whose point is within the largest reach of any pair,
        // `thr + 2 (largest radius + look-ahead)`, found by the grid's sweep
        // (pairs of two entries: a robot is never its own neighbour).
        for &j in world.neighbours.of(i) {
            debug_assert_ne!(j as usize, i, "a robot in its own list");
            let (j, q) = (j as usize, &world.positions[j as usize]);
            let (dx, dy) = (q[0] - p.x, q[1] - p.y);
            let contact = own + world.radii[j] + r.look_ahead;
            let within = r.detection + contact;
            let d2 = dx * dx + dy * dy;
            if d2 < within * within {
                let distance = d2.sqrt();
                found.offer(Candidate {
                    gap: distance - contact,
                    code: Key::Robot(j as u32).code(),
                    distance,
                });
            }
        }
        // The K nearest are the list the obstacles join, up to every level.
        found.cap = LEVELS;
        for (s, shape) in world.obstacles.iter().enumerate() {
            let gap = shape.nearest(p).clearance - own;
            if gap < r.detection {
                found.offer(Candidate {
                    gap,
                    code: Key::Obstacle(s as u32).code(),
                    distance: 0.0,
                });
            }
        }
    }

    /// Keeps the levels of neighbours still near, drops the others and adds
    /// new ones below the kept ones, above the goal (where they are and how
    /// fast they move is [`follow`]ed with the command). A kept level never
    /// moves, so its task keeps its state (hysteresis memory, escape side):
    /// the priority among neighbours is the order they came near in (the
    /// inequality pass takes them nearest first). Returns each level's
    /// candidate's centre distance, by level (see [`Candidate::distance`]).
    fn update_levels(&mut self, i: usize, world: &World<'_>, near: &[Candidate]) -> [f64; LEVELS] {
        let mut distances = [0.0; LEVELS];
        // Each level finds its candidate (its key compared with every
        // candidate's, the first match taken); the levels that keep one
        // close up in order, the others are dropped. Every candidate, not up
        // to the match: a scan's exit at a match, at another place for every
        // level, is a branch the predictor loses, where the full pass ends
        // alike for all of a robot's levels. One bit per candidate, in a
        // register: an array of flags written byte by byte and read back as
        // a word stalls the store buffer.
        let mut matched = 0u32;
        let mut kept = 0;
        for l in 0..self.levels.len() {
            let code = self.levels[l].code;
            let hit = near
                .iter()
                .enumerate()
                .fold(0u32, |hit, (k, c)| hit | u32::from(c.code == code) << k);
            if hit != 0 {
                let c = hit.trailing_zeros() as usize;
                matched |= 1 << c;
                if kept != l {
                    self.levels[kept] = self.levels[l];
                }
                distances[kept] = near[c].distance;
                kept += 1;
            }
        }
        self.levels.truncate(kept);
        // The new ones below, in the order of `near` (nearest first).
        for (k, c) in near.iter().enumerate() {
            if matched & 1 << k != 0 {
                continue;
            }
            if let Some(level) = self.new_level(i, Key::from_code(c.code), world) {
                let at = self.levels.len();
                if self.levels.push(level).is_ok() {
                    distances[at] = c.distance;
                }
            }
        }
        distances
    }

    /// The keep-apart level enforced as inequalities over the stack's command
    /// `v` (see [`crate::halfplane`]): every detected neighbour's and
    /// obstacle's damper constraint `r̂·v ≥ λ (d − σ) + r̂·u`, nearest first.
    fn settle(&self, v: Vector2<f64>, planes: &Planes, drive: Option<&Drive>) -> Vector2<f64> {
        let max_speed = self.max_speed.min(1e9);
        // A branch, not the select the compiler makes of `into_disc`
        // inline: a sparse swarm's command is rarely clipped, and the
        // select waits on a square root and a division every step.
        let clipped = if v.norm_squared() > max_speed * max_speed {
            into_disc_cold(v, max_speed)
        } else {
            v
        };
        // A unicycle's command is also what its wheels can do (see `drive`).
        let clipped = drive.map_or(clipped, |d| d.clip(clipped));
        // Where no plane binds the command (most robots of a sparse swarm),
        // the pass keeps it as it is: no order to build. Every plane tested,
        // not up to the first that binds: that exit, at another plane for
        // every robot, is a branch the predictor loses.
        let binds = planes.iter().fold(false, |binds, l| {
            binds
                | l.damper.violated(&clipped)
                | l.guard.is_some_and(|bound| {
                    HalfPlane {
                        normal: l.damper.normal,
                        bound,
                    }
                    .violated(&clipped)
                })
        });
        if !binds {
            return clipped;
        }
        // The detected levels by gap, nearest first; ties keep the level
        // order (`planes` holds the lowest priority first: read backwards).
        let mut order = heapless::Vec::<usize, LEVELS>::new();
        for (k, l) in planes.iter().enumerate().rev() {
            let _ = order.push(k);
            let mut at = order.len() - 1;
            while at > 0 && l.gap < planes[order[at - 1]].gap {
                order[at] = order[at - 1];
                at -= 1;
            }
            order[at] = k;
        }
        // A unicycle's reach first (what no damper may ask beyond), then
        // the contact guards, then the dampers, each nearest first.
        let mut sorted = heapless::Vec::<HalfPlane, { halfplane::MAX_PLANES }>::new();
        for plane in drive.into_iter().flat_map(Drive::planes) {
            let _ = sorted.push(plane);
        }
        for &k in &order {
            if let Some(bound) = planes[k].guard {
                let _ = sorted.push(HalfPlane {
                    normal: planes[k].damper.normal,
                    bound,
                });
            }
        }
        for &k in &order {
            let _ = sorted.push(planes[k].damper);
        }
        // From the command as the wheels would clip it, so that a plane
        // that starts to bind moves a unicycle's command continuously (a
        // holonomic robot's is clipped to the disc within `solve`).
        let preferred = if drive.is_some() { clipped } else { v };
        halfplane::solve(preferred, &mut sorted, max_speed)
    }

    /// A fresh keep-apart level for `key`, seen from robot `i`.
    fn new_level(&self, i: usize, key: Key, world: &World<'_>) -> Option<KeepApart> {
        let r = world.recipe;
        let (centre, radius) = match key {
            Key::Robot(j) => {
                let j = j as usize;
                let radius = world.radii[i] + world.radii[j] + 2.0 * r.look_ahead;
                (Vector2::from(world.positions[j]), radius)
            }
            Key::Obstacle(s) => {
                // The shape inflated by the body: d and thr grow by its radius
                // (checked as the obstacle task checks them).
                let zone = obstacle_zone(i, world);
                let shape = world.obstacles[s as usize];
                Obstacle::new(shape, zone.desired, zone.detection).ok()?;
                (shape.centre(), 0.0)
            }
        };
        Some(KeepApart {
            code: key.code(),
            centre,
            radius,
            velocity: Vector2::zeros(),
            memory: Memory::default(),
            activation: 0.0,
            gap: f64::INFINITY,
        })
    }

    /// The keep-apart levels, highest priority first.
    pub(crate) fn levels(&self) -> &[KeepApart] {
        &self.levels
    }
}

/// What a parked holonomic robot's step may change of it: its point, its
/// velocity, its latest command and its levels, kept to tell whether the
/// step changed any bit of them (the rest of a parked robot's state a step
/// only reads; a robot that diverges is no longer parked).
struct Rest {
    position: Vector2<f64>,
    velocity: Vector2<f64>,
    previous: Vector2<f64>,
    levels: heapless::Vec<KeepApart, LEVELS>,
}

impl Rest {
    /// `a`'s, if it is holonomic (a unicycle's heading and wheels are more).
    fn of(a: &Agent) -> Option<Self> {
        match a.body {
            Body::Holonomic(h) => Some(Self {
                position: h.position(),
                velocity: a.velocity,
                previous: a.previous,
                levels: a.levels.clone(),
            }),
            Body::Unicycle(_) => None,
        }
    }

    /// Whether `a` is still at rest here, parked, bit for bit.
    fn is(&self, a: &Agent) -> bool {
        a.outcome == Outcome::Reached
            && same(self.position, a.body.position())
            && same(self.velocity, a.velocity)
            && same(self.previous, a.previous)
            && self.levels.len() == a.levels.len()
            && self.levels.iter().zip(&a.levels).all(|(x, y)| x.is(y))
    }
}

/// Two planar vectors (nalgebra's or published `[x, y]`) with the same bits.
pub(crate) fn same(a: impl Into<[f64; 2]>, b: impl Into<[f64; 2]>) -> bool {
    let (a, b) = (a.into(), b.into());
    a[0].to_bits() == b[0].to_bits() && a[1].to_bits() == b[1].to_bits()
}

impl KeepApart {
    /// Every field the same, bit for bit.
    fn is(&self, other: &Self) -> bool {
        let bits = |x: f64| x.to_bits();
        let side = |m: &Memory<f64>| m.escape_side.map(bits);
        self.code == other.code
            && same(self.centre, other.centre)
            && bits(self.radius) == bits(other.radius)
            && same(self.velocity, other.velocity)
            && self.memory.was_active == other.memory.was_active
            && side(&self.memory) == side(&other.memory)
            && bits(self.activation) == bits(other.activation)
            && bits(self.gap) == bits(other.gap)
    }
}

/// The least `x` with `sqrt(x) ≥ t` (for a finite `t > 0`), so that
/// `sqrt(y) < t ⇔ y < x` for every `y ≥ 0` (NaN and ∞ too): the correctly
/// rounded square root never decreases, so the `y` whose root is below `t`
/// are all the doubles below one bound.
fn below_root(t: f64) -> f64 {
    // The swarm's checks give `t ≥ 1e-9`; a negative `t` would walk every double down.
    debug_assert!(t > 0.0 && t.is_finite(), "a tolerance {t}");
    let mut x = t * t;
    while x > 0.0 && x.next_down().sqrt() >= t {
        x = x.next_down();
    }
    while x.sqrt() < t {
        x = x.next_up();
    }
    x
}

/// The command in place of one that is not finite: zero, out of line, so
/// that the test is a branch (inline, the compiler makes a select of it,
/// a mask built and applied to every command).
#[cold]
#[inline(never)]
fn not_finite() -> Vector2<f64> {
    Vector2::zeros()
}

/// [`halfplane::into_disc`] out of line (see [`Agent::settle`]).
#[cold]
#[inline(never)]
fn into_disc_cold(v: Vector2<f64>, max_speed: f64) -> Vector2<f64> {
    halfplane::into_disc(v, max_speed)
}

/// The `d` and `thr` of robot i's levels for static obstacles: the
/// recipe's grown by its radius (and look-ahead).
fn obstacle_zone(i: usize, world: &World<'_>) -> Zone {
    let r = world.recipe;
    let own = world.radii[i] + r.look_ahead;
    Zone {
        desired: r.clearance + own,
        detection: r.detection + own,
    }
}

mod drive;
mod near;
mod pass;

use drive::Drive;
use near::{Candidate, Near, Nearest};
use pass::{Pass, Zone, follow, sight};

#[cfg(test)]
mod tests;
