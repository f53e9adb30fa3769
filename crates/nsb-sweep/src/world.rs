//! Drawing world `k`: ChaCha8 seeded with the master seed, stream `k`, so a
//! world depends only on (seed, k): not on the thread, the machine or the
//! order in which worlds are drawn.
//!
//! A draw takes, in this order: the obstacle count, each obstacle's centre,
//! radius, then (if `speed` is given) speed and direction; the start; the
//! goal. A draw is impossible when the start or the goal lies within
//! `keep_out` of a drawn obstacle's surface (or within a base obstacle's
//! `d`, or `keep_out`, of its surface), or the goal is closer to the start
//! than `min_separation` or the goal tolerance. Then the whole world is
//! drawn again from where the stream is, up to `max_redraws` times; after
//! that the sweep is refused, naming the world and what failed.

use nsb_core::nalgebra::Vector2;
use nsb_scenario::scenario::ScenarioError;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

use crate::spec::{Area, SweepSpec};

/// A drawn circular obstacle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    /// Its centre at the start, cm.
    pub centre: [f64; 2],
    /// Its radius, cm (0: a point obstacle).
    pub radius: f64,
    /// Its velocity, cm/s, when `[sweep.obstacles].speed` is given.
    pub velocity: Option<[f64; 2]>,
}

/// One drawn world.
#[derive(Clone, Debug, PartialEq)]
pub struct World {
    /// Its index `k`.
    pub index: usize,
    /// The drawn start (`None`: the base scenario's).
    pub start: Option<[f64; 2]>,
    /// The drawn goal (`None`: the base scenario's).
    pub goal: Option<[f64; 2]>,
    /// The drawn obstacles, highest priority first.
    pub obstacles: Vec<Circle>,
    /// How many draws were refused before this one.
    pub redraws: usize,
}

/// Uniform draws from one stream.
struct Draw(ChaCha8Rng);

impl Draw {
    /// Uniform in `[0, 1)`: the top 53 bits of the next word (stable, unlike
    /// a distribution crate's choice, so worlds stay the same across versions).
    fn unit(&mut self) -> f64 {
        (self.0.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    fn between(&mut self, [lo, hi]: [f64; 2]) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    fn whole(&mut self, [lo, hi]: [u32; 2]) -> u32 {
        let n = f64::from(hi - lo + 1);
        (lo + (self.unit() * n) as u32).min(hi)
    }

    fn point(&mut self, a: &Area) -> [f64; 2] {
        let x = self.between([a.min[0], a.max[0]]);
        let y = self.between([a.min[1], a.max[1]]);
        [x, y]
    }
}

/// Why draws of a world were refused, counted.
#[derive(Default)]
struct Refusals {
    start: usize,
    goal: usize,
    separation: usize,
}

impl SweepSpec {
    /// World `k` (any `k`, also past [`SweepSpec::worlds`]).
    ///
    /// Errors: the world's draws ran out (see the module docs).
    pub fn world(&self, k: usize) -> Result<World, ScenarioError> {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(k as u64);
        let mut draw = Draw(rng);
        let mut refused = Refusals::default();
        for redraws in 0..=self.max_redraws {
            let world = self.draw_once(&mut draw, k, redraws);
            let start = world.start.unwrap_or(self.base.start());
            let goal = world.goal.unwrap_or(self.base.goal());
            if !self.clear(&world, start) {
                refused.start += 1;
            } else if !self.clear(&world, goal) {
                refused.goal += 1;
            } else if distance(start, goal) < self.min_separation() {
                refused.separation += 1;
            } else {
                return Ok(world);
            }
        }
        Err(self.sweep_error(format!(
            "world {k}: no possible draw in {} tries (start within keep-out of an obstacle: \
             {}, goal within keep-out: {}, goal too close to the start: {}); widen \
             [sweep.start] or [sweep.goal], lower [sweep.obstacles] count or keep_out, or \
             raise sweep.max_redraws",
            self.max_redraws + 1,
            refused.start,
            refused.goal,
            refused.separation
        )))
    }

    fn draw_once(&self, draw: &mut Draw, k: usize, redraws: usize) -> World {
        let obstacles = match &self.obstacles {
            Some(o) => (0..draw.whole(o.count))
                .map(|_| {
                    let centre = draw.point(&o.area);
                    let radius = draw.between(o.radius);
                    let velocity = o.speed.map(|s| {
                        let speed = draw.between(s);
                        let angle = std::f64::consts::TAU * draw.unit();
                        [speed * angle.cos(), speed * angle.sin()]
                    });
                    Circle {
                        centre,
                        radius,
                        velocity,
                    }
                })
                .collect(),
            None => Vec::new(),
        };
        let start = self.start.as_ref().map(|a| draw.point(a));
        let goal = self.goal.as_ref().map(|g| draw.point(&g.area));
        World {
            index: k,
            start,
            goal,
            obstacles,
            redraws,
        }
    }

    /// Whether `p` keeps out of every obstacle, drawn or in the base scenario.
    fn clear(&self, world: &World, p: [f64; 2]) -> bool {
        let keep_out = self.obstacles.as_ref().map_or(0.0, |o| o.keep_out);
        let drawn = world
            .obstacles
            .iter()
            .all(|c| distance(p, c.centre) - c.radius >= keep_out);
        let v = Vector2::new(p[0], p[1]);
        drawn
            && self
                .base
                .obstacles()
                .iter()
                .all(|o| o.shape.nearest(&v).clearance >= keep_out.max(o.d))
    }

    /// The least start–goal distance: `min_separation`, and beyond the goal
    /// tolerance (where a run would end before its first step).
    fn min_separation(&self) -> f64 {
        let tolerance = self.base.goal_tolerance() * (1.0 + 1e-9);
        self.goal
            .as_ref()
            .map_or(0.0, |g| g.min_separation)
            .max(tolerance)
    }
}

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}
