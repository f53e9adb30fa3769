//! The command's pass over a robot's levels: each level follows its
//! neighbour and is measured, the common one (a neighbour under the damper,
//! inactive under NSB) inline and lean, the others by nsb-core's general path.

use nsb_core::linalg::planar_tangent;
use nsb_core::nalgebra::Vector2;
use nsb_core::prelude::*;
use nsb_core::real::{norm, tolerance};
use nsb_core::task::{Distance, Measured, Nearest as ShapeNearest};

use super::{KeepApart, Key, LEVELS, LevelPlanes, Planes, Recipe, World};
use crate::halfplane::HalfPlane;

/// The command's pass over the levels, from the lowest priority up: what
/// the levels below propose (`ctx.lower`) and what each level leaves.
pub(super) struct Pass<'a> {
    pub(super) ctx: Context<f64, 2>,
    /// The swarm's parameters: a neighbour's distance task is
    /// [`Recipe::distance`] with the robot's escape.
    pub(super) recipe: &'a Recipe,
    /// The published velocities at step k: a neighbour's own, which
    /// [`Pass::choose_side`] reads (a level holds the shared one).
    pub(super) velocities: &'a [[f64; 2]],
    /// The escape of the levels for neighbours.
    pub(super) escape: Escape<f64>,
    pub(super) planes: &'a mut Planes,
    /// The strict scheme's outputs, lowest priority first (NSB and the
    /// others need none: each level is combined as it comes).
    pub(super) outputs: heapless::Vec<TaskOutput<f64, 2>, LEVELS>,
}

/// A level's `d` and `thr`: the recipe's for a neighbour, grown by the
/// robot's radius for a static obstacle (as its task was checked, see
/// `Agent::new_level`). The same for all of a robot's neighbours, so a
/// step derives them instead of reading them from every level.
#[derive(Clone, Copy, Debug)]
pub(super) struct Zone {
    pub(super) desired: f64,
    pub(super) detection: f64,
}

impl Pass<'_> {
    /// Level `level` in `zone` with `escape`, whose shape is nearest at
    /// `near`, with σ `contact` at contact, over the levels below: the
    /// general path (obstacles, a robot at a neighbour's centre).
    #[inline(never)]
    pub(super) fn take_at(
        &mut self,
        level: &mut KeepApart,
        zone: Zone,
        escape: Escape<f64>,
        contact: f64,
        near: &ShapeNearest<f64, 2>,
    ) {
        let params = Distance {
            desired: zone.desired,
            detection: zone.detection,
            escape,
            ..self.recipe.distance
        };
        let m = params.measure(near, &level.velocity, &level.memory, &self.ctx);
        self.combine(level, &m, contact, &params);
    }

    /// A neighbour's level, with σ `contact` at contact (see [`follow`]),
    /// over the levels below: an inactive one under NSB inline (most
    /// levels), the others out of line.
    #[inline(always)]
    pub(super) fn take_neighbour(
        &mut self,
        level: &mut KeepApart,
        contact: f64,
        sight: Sight,
        p: &Vector2<f64>,
    ) {
        let params = &self.recipe.distance;
        let zone = Zone {
            desired: params.desired,
            detection: params.detection,
        };
        match measure_circle(params, zone, level, sight, &self.ctx) {
            // NSB passes an inactive level's `below` through unchanged.
            Some(m) if self.recipe.scheme == Scheme::Nsb && m.activation <= 0.0 => {
                self.record(level, &m, contact);
                // An inactive level's memory reads no escape.
                params.forget(&m, &mut level.memory);
            }
            Some(m) => self.combine_neighbour(level, &m, contact),
            None => self.take_circle(level, contact, p),
        }
    }

    /// [`Pass::take_neighbour`]'s level measured as `m`, out of line (an
    /// active one, or any under another scheme than NSB): the inline path
    /// keeps the common case's code small, this one reuses its measure.
    #[inline(never)]
    fn combine_neighbour(&mut self, level: &mut KeepApart, m: &Measured<f64, 2>, contact: f64) {
        let params = Distance {
            escape: self.escape,
            ..self.recipe.distance
        };
        self.combine(level, m, contact, &params);
    }

    /// A neighbour's level by the general path: another rule than the
    /// damper, or `p` at the circle's centre (see [`measure_circle`]).
    #[inline(never)]
    fn take_circle(&mut self, level: &mut KeepApart, contact: f64, p: &Vector2<f64>) {
        let near = Shape::<f64, 2>::Circle {
            centre: level.centre,
            radius: level.radius,
        }
        .nearest(p);
        let params = &self.recipe.distance;
        let zone = Zone {
            desired: params.desired,
            detection: params.detection,
        };
        self.take_at(level, zone, self.escape, contact, &near);
    }

    /// A level measured as `m` by `params` over the levels below.
    #[inline(always)]
    fn combine(
        &mut self,
        level: &mut KeepApart,
        m: &Measured<f64, 2>,
        contact: f64,
        params: &Distance<f64>,
    ) {
        self.record(level, m, contact);
        let scheme = self.recipe.scheme;
        if scheme == Scheme::Nsb && m.activation <= 0.0 {
            params.forget(m, &mut level.memory);
            return;
        }
        if self.recipe.relative_sides && level.memory.escape_side.is_none() {
            self.choose_side(level, m, params);
        }
        let out = params.finish(m, &mut level.memory);
        if scheme == Scheme::Nsb {
            // `Scheme::combine` for NSB, with the output kept nowhere else.
            self.ctx.lower = nsb_core::coordination::nsb::nested(&out, self.ctx.lower);
            return;
        }
        self.ctx.lower = scheme.combine(&out, &Tuning::default(), self.ctx.lower);
        if scheme == Scheme::NsbStrict {
            let _ = self.outputs.push(out);
        }
    }

    /// The escape side of a robot's level as it becomes active, in the
    /// neighbour's frame: the side of the tangent `t` towards which the
    /// pair's relative velocity of the step before points, the sign of
    /// `t·(u_i − u_j)` (`u_i` this robot's stack command then, `ctx.previous`;
    /// `u_j` the neighbour's published velocity). For a pair both the
    /// relative velocity and the normal change sign, so two robots that
    /// choose in the same step, each having moved as its stack commanded
    /// (no plane of the inequality pass binding, no wheel limit), pick the
    /// same side of their own normals and go round each other. By the ground
    /// velocity alone, two robots head-on whose goals lie off their line on
    /// the same side (one's right is the other's left) each turn towards its
    /// goal: the same way over the ground, so they slide along side by side,
    /// face to face, until the goals' pull back balances the escapes, a knot
    /// no robot leaves (`swarm_worlds.py`'s world 17: two unicycles 1.5 m
    /// apart between two parked ones for 1 200 steps). The reference
    /// velocity passing the neighbour, `t·(v_ref − u_j)`, undid that knot
    /// but mixes one robot's wish with the other's motion, so in a jam the
    /// two of a pair could still disagree (world 80's knots). Where the
    /// pair's motion has no tangential part (exactly head-on, or both at
    /// rest): `t·(v_ref − u_j)`; where that has none either, nsb-core's rule
    /// (`v_ref` alone, counter-clockwise on a tie). Obstacles keep
    /// nsb-core's rule.
    #[cold]
    #[inline(never)]
    fn choose_side(&self, level: &mut KeepApart, m: &Measured<f64, 2>, params: &Distance<f64>) {
        let (Key::Robot(j), Escape::Tangential { .. }) = (level.key(), params.escape) else {
            return;
        };
        let Some(t) = planar_tangent(&m.r_hat) else {
            return;
        };
        let u = Vector2::from(self.velocities[j as usize]);
        let pair = t.dot(&(self.ctx.previous - u));
        let across = if pair != 0.0 {
            pair
        } else {
            t.dot(&(m.v_ref - u))
        };
        if across != 0.0 {
            level.memory.escape_side = Some(if across < 0.0 { -1.0 } else { 1.0 });
        }
    }

    /// What the level keeps of its measure `m`, and its half-planes if
    /// detected (the guard's from σ `contact` at contact).
    #[inline(always)]
    fn record(&mut self, level: &mut KeepApart, m: &Measured<f64, 2>, contact: f64) {
        let a = &m.approach;
        level.activation = m.activation;
        level.gap = a.clearance;
        if a.detected() {
            let fed = m.r_hat.dot(&level.velocity);
            let _ = self.planes.push(LevelPlanes {
                gap: a.clearance,
                damper: HalfPlane {
                    normal: m.r_hat,
                    bound: a.gain * (a.desired - a.clearance) + fed,
                },
                // Inside d, the damper asks for more than the speed may give
                // (two neighbours on either side, both inside): the guard,
                // taken before every damper plane, lets this robot's share of
                // the gap close by at most half in a step, so no pair touches
                // whatever the dampers give up.
                guard: (a.clearance < a.desired)
                    .then(|| -0.5 * (a.clearance - contact) / self.recipe.dt + fed),
            });
        }
    }
}

/// Where a neighbour level's circle lies from the robot: `‖p − c‖` and r̂,
/// or `None` where r̂ is undefined (`p` at the centre). See [`sight`].
pub(super) type Sight = Option<(f64, Vector2<f64>)>;

/// The [`Sight`] of `level`'s circle from `p`, as nsb-core's
/// `Shape::nearest` takes it. It reads no other level, so a step takes it
/// for every level as it follows them, ahead of the levels' pass: its
/// square root and divisions then wait on nothing the pass computes.
#[inline(always)]
pub(super) fn sight(level: &KeepApart, p: &Vector2<f64>) -> Sight {
    let offset = p - level.centre;
    let distance = norm(&offset);
    (distance > tolerance::<f64>()).then(|| (distance, offset / distance))
}

/// nsb-core's `Shape::nearest` of a neighbour level's circle (its
/// [`sight`]), then `Distance::measure` at it with `zone`'s `d` and `thr`
/// under the damper (`params` gives the rest): the same floating-point
/// operations in the same order, so the same bits, without the general
/// shape's other cases, its nearest point and the other rules' geometry.
/// `None` under another rule or where r̂ is undefined (`p` at the circle's
/// centre): the general path measures those.
#[inline(always)]
pub(super) fn measure_circle(
    params: &Distance<f64>,
    zone: Zone,
    level: &KeepApart,
    sight: Sight,
    ctx: &Context<f64, 2>,
) -> Option<Measured<f64, 2>> {
    if params.rule != Rule::Damper {
        return None;
    }
    let (distance, r_hat) = sight?;
    let v_ref = ctx.reference(params.reference);
    let towards = r_hat.dot(&level.velocity);
    let approach = Approach::new(
        distance,
        level.radius,
        zone.desired,
        zone.detection,
        -r_hat.dot(&v_ref),
        v_ref.norm_squared(),
    )
    .with_motion(-towards, params.gain);
    // `Rule::Damper.level`, inline.
    let activation = if approach.detected() && approach.too_fast() {
        1.0
    } else {
        0.0
    };
    Some(Measured {
        r_hat,
        v_ref,
        towards,
        approach,
        activation,
    })
}

/// Level `level`'s neighbour j where it is now and how fast it moves, seen
/// from robot i at `p` moving at `own_velocity`, `distance` from it (see
/// [`share`]). Returns
/// the level's σ at contact: half the clearance for a neighbour that takes
/// half (see the crate docs), else 0.
#[inline(always)]
pub(super) fn follow(
    level: &mut KeepApart,
    i: usize,
    j: usize,
    p: &Vector2<f64>,
    distance: f64,
    own_velocity: &Vector2<f64>,
    world: &World<'_>,
) -> f64 {
    let (centre, velocity, half) = share(level.radius, i, j, p, distance, own_velocity, world);
    // As `Obstacle::set_centre` moves a circle: by the difference.
    level.centre += centre - level.centre;
    level.velocity = velocity;
    // σ' = ½ (σ + d) when shared: ½ d at contact.
    if half {
        world.recipe.half_clearance
    } else {
        0.0
    }
}

/// Where robot i's keep-apart task for neighbour j puts the obstacle,
/// and how fast it says it moves: the reciprocal damper (see the crate
/// docs). With share α of the avoidance, the circle of radius
/// `R = r_i + r_j (+ 2b)` (`reach`, the level's radius) is placed
/// `R + α σ + (1 − α) d` from `p_i` towards `p_j` (so its gap σ' obeys
/// `σ' − d = α (σ − d)`), moving at `(1 − α) v_i + α v_j`. α = ½ for a
/// running neighbour (it does its half), 1 for one that has stopped, or
/// without reciprocity. Whether the avoidance is shared is the third value.
///
/// `distance` is `‖p_j − p_i‖` as the gather took it, `√(dx² + dy²)` of the
/// same differences: nalgebra's norm is `√(0 + (dx² + dy²))`, and `0 + s` is
/// `s` for every `s` but −0, which a sum of squares never is, so it is the
/// norm bit for bit, without a second square root on each level's path.
#[inline(always)]
fn share(
    reach: f64,
    i: usize,
    j: usize,
    p: &Vector2<f64>,
    distance: f64,
    own_velocity: &Vector2<f64>,
    world: &World<'_>,
) -> (Vector2<f64>, Vector2<f64>, bool) {
    let r = world.recipe;
    let q = Vector2::from(world.positions[j]);
    let u = Vector2::from(world.velocities[j]);
    if !(r.reciprocal && world.running[j]) {
        return (q, u, false);
    }
    debug_assert_eq!(
        reach,
        world.radii[i] + world.radii[j] + 2.0 * r.look_ahead,
        "a neighbour's level holds R"
    );
    let offset = q - p;
    debug_assert_eq!(
        distance.to_bits(),
        offset.norm().to_bits(),
        "the gather's distance"
    );
    if distance <= 0.0 {
        return (q, u, false);
    }
    let gap = distance - reach;
    let placed = reach + 0.5 * gap + r.half_clearance;
    (
        p + offset * (placed / distance),
        (own_velocity + u) * 0.5,
        true,
    )
}
