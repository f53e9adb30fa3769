//! Reading every world's scenario TOML costs about a third of a paper-sized
//! run, so a sweep reads one world per (obstacle count, grid point) in full
//! (its **prototype**) and runs the other worlds of that count on the
//! prototype's controller with their own start, goal and obstacle shapes
//! written in through nsb-core's setters (`Obstacle::set_shape`,
//! `Goal::set_target`). The tasks are otherwise the same values the reader
//! built, so a run is the same bits as one of the world's own scenario (the
//! tests hold every row to `nsb run` on the exported world).
//!
//! A world takes the full path instead whenever the shortcut could differ:
//! a unicycle with a drawn start (its axle is placed behind the start by the
//! reader), or a world the reader would refuse (a goal within some
//! obstacle's `d`, a start inside one, a start within the goal tolerance),
//! so that its error is the reader's.

use nsb_core::nalgebra::Vector2;
use nsb_core::robot::Holonomic;
use nsb_core::task::{Builtin, Shape};
use nsb_scenario::robot::PlanarRobot;
use nsb_scenario::scenario::{Model, PlanarController, Scenario};

use crate::spec::SweepSpec;
use crate::world::World;

/// The prototypes of a sweep: `[count * points + point]`.
pub(crate) struct Prototypes {
    scenarios: Vec<Option<Scenario>>,
}

/// A world's run set up without reading its TOML.
pub(crate) struct Setup {
    /// The controller with the world's positions, for the scheme asked.
    pub controller: PlanarController,
    /// The robot at the world's start.
    pub robot: PlanarRobot,
}

impl Prototypes {
    /// For each obstacle count, the first world of `0..worlds` that has it,
    /// read at every grid point (worlds that cannot be drawn or read are
    /// skipped: the run reports them).
    pub(crate) fn new(spec: &SweepSpec) -> Self {
        let counts = spec.obstacles.as_ref().map_or(0, |o| o.count[1] as usize) + 1;
        let points = spec.points();
        let mut scenarios: Vec<Option<Scenario>> = vec![None; counts * points];
        let mut missing = spec
            .obstacles
            .as_ref()
            .map_or(1, |o| (o.count[1] - o.count[0] + 1) as usize);
        for k in 0..spec.worlds {
            if missing == 0 {
                break;
            }
            let Ok(world) = spec.world(k) else { continue };
            let n = world.obstacles.len();
            if scenarios[n * points].is_some() {
                continue;
            }
            let read: Option<Vec<Scenario>> =
                (0..points).map(|p| spec.scenario(&world, p).ok()).collect();
            if let Some(read) = read {
                for (p, s) in read.into_iter().enumerate() {
                    scenarios[n * points + p] = Some(s);
                }
                missing -= 1;
            }
        }
        Self { scenarios }
    }

    /// The prototype for `world` at point `p`, if there is one and the
    /// world may use it.
    pub(crate) fn for_world(&self, spec: &SweepSpec, world: &World, p: usize) -> Option<&Scenario> {
        let s = self
            .scenarios
            .get(world.obstacles.len() * spec.points() + p)?
            .as_ref()?;
        let holonomic = matches!(s.model(), Model::Holonomic);
        (holonomic || world.start.is_none()).then_some(s)
    }
}

/// The run of `world` under the prototype's controller for `scheme`, or
/// `None` where the reader would refuse the world or build it otherwise.
pub(crate) fn setup(
    spec: &SweepSpec,
    proto: &Scenario,
    world: &World,
    scheme: nsb_core::Scheme,
) -> Option<Setup> {
    let mut controller = proto.controller(scheme);
    let drawn = world.obstacles.len();
    let slots = controller.slots_mut();
    for (slot, c) in slots.iter_mut().zip(&world.obstacles) {
        let Builtin::Obstacle(o) = &mut slot.task else {
            return None;
        };
        o.set_shape(Shape::circle(Vector2::from(c.centre), c.radius).ok()?);
        if let Some(v) = c.velocity {
            o.set_velocity(Vector2::from(v)).ok()?;
        }
    }
    if let Some(goal) = world.goal {
        let Builtin::Goal(g) = &mut slots.get_mut(drawn + spec.goal_task)?.task else {
            return None;
        };
        g.set_target(Vector2::from(goal)).ok()?;
    }
    let start = Vector2::from(world.start.unwrap_or(proto.start()));
    let goal = Vector2::from(world.goal.unwrap_or(proto.goal()));
    // The reader's checks of where start and goal are (nsb-scenario's
    // `task::check`): where one fails, the full path gives its message.
    for slot in slots.iter() {
        if let Builtin::Obstacle(o) = &slot.task {
            let near = |p: &Vector2<f64>| o.shape().nearest(p).clearance;
            if near(&goal) < o.desired() || near(&start) <= 0.0 {
                return None;
            }
        }
    }
    if (goal - start).norm() < proto.goal_tolerance() {
        return None;
    }
    let robot = match world.start {
        Some(_) => PlanarRobot::Holonomic(Holonomic::new(start).ok()?),
        None => PlanarRobot::for_scenario(proto),
    };
    Some(Setup { controller, robot })
}
