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
//!
//! A simulation is as wide as its controller's capacity (64 tasks of up to
//! 64 vertices: 86 kB) whatever it holds, so building one per run would
//! copy that storage; each thread instead keeps one scratch simulation and
//! re-arms it for every run ([`Simulation::reset`], which copies only the
//! tasks in use).

use std::cell::RefCell;

use nsb_core::nalgebra::Vector2;
use nsb_core::robot::Holonomic;
use nsb_core::sim::{Settings, Simulation};
use nsb_core::task::Builtin;
use nsb_scenario::robot::PlanarRobot;
use nsb_scenario::scenario::{Model, PlanarController, PlanarTask, Scenario};
use nsb_scenario::{MAX_TASKS, PlanarShape};

use crate::spec::SweepSpec;
use crate::world::World;

/// A prototype: a world's scenario and its controller for each of its
/// schemes, built once (building one copies its 86 kB several times).
pub(crate) struct Prototype {
    /// The scenario as the reader built it.
    pub scenario: Scenario,
    /// `scenario.controller(scheme)` for each of `scenario.schemes()`.
    pub controllers: Vec<PlanarController>,
}

/// The prototypes of a sweep: `[count * points + point]`.
pub(crate) struct Prototypes {
    scenarios: Vec<Option<Prototype>>,
}

/// A run of a scenario's controller on its robot.
pub(crate) type PlanarSimulation = Simulation<f64, PlanarTask, PlanarRobot, 2, MAX_TASKS>;

thread_local! {
    /// This thread's scratch simulation (boxed: 86 kB), `None` until its
    /// first run.
    static SCRATCH: RefCell<Option<Box<PlanarSimulation>>> = const { RefCell::new(None) };
}

/// Calls `f` with this thread's scratch simulation re-armed for a run of
/// `controller` on `robot` with `settings`: the same run as
/// `Simulation::new(controller.clone(), robot, settings)`.
pub(crate) fn rearmed<O>(
    controller: &PlanarController,
    robot: PlanarRobot,
    settings: Settings<f64>,
    f: impl FnOnce(&mut PlanarSimulation) -> O,
) -> O {
    SCRATCH.with(|cell| {
        let mut scratch = cell.borrow_mut();
        let sim = match scratch.as_mut() {
            Some(sim) => {
                sim.reset(controller, robot, settings);
                sim
            }
            None => scratch.insert(Box::new(Simulation::new(
                controller.clone(),
                robot,
                settings,
            ))),
        };
        f(sim)
    })
}

/// A world's positions, checked, ready to be written into the prototype's
/// controller for each scheme.
pub(crate) struct Placed {
    /// The drawn obstacles' shapes and velocities, in task order.
    obstacles: Vec<(PlanarShape, Option<Vector2<f64>>)>,
    /// The goal task's index in the controller, and the drawn goal.
    goal: Option<(usize, Vector2<f64>)>,
    /// The robot at the world's start.
    pub robot: PlanarRobot,
}

impl Placed {
    /// Writes the world into `controller` (the prototype's, for any scheme).
    pub(crate) fn apply(&self, controller: &mut PlanarController) -> bool {
        let slots = controller.slots_mut();
        for (slot, (shape, velocity)) in slots.iter_mut().zip(&self.obstacles) {
            let Builtin::Obstacle(o) = &mut slot.task else {
                return false;
            };
            o.set_shape(*shape);
            if let Some(v) = velocity
                && o.set_velocity(*v).is_err()
            {
                return false;
            }
        }
        if let Some((i, goal)) = self.goal {
            let Some(Builtin::Goal(g)) = slots.get_mut(i).map(|s| &mut s.task) else {
                return false;
            };
            if g.set_target(goal).is_err() {
                return false;
            }
        }
        true
    }
}

impl Prototypes {
    /// For each obstacle count, the first world of `0..worlds` that has it,
    /// read at every grid point (worlds that cannot be drawn or read are
    /// skipped: the run reports them).
    pub(crate) fn new(spec: &SweepSpec) -> Self {
        let counts = spec.obstacles.as_ref().map_or(0, |o| o.count[1] as usize) + 1;
        let points = spec.points();
        let mut scenarios: Vec<Option<Prototype>> = (0..counts * points).map(|_| None).collect();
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
                    let controllers = s.schemes().iter().map(|&k| s.controller(k)).collect();
                    scenarios[n * points + p] = Some(Prototype {
                        scenario: s,
                        controllers,
                    });
                }
                missing -= 1;
            }
        }
        Self { scenarios }
    }

    /// The prototype for `world` at point `p`, if there is one and the
    /// world may use it.
    pub(crate) fn for_world(
        &self,
        spec: &SweepSpec,
        world: &World,
        p: usize,
    ) -> Option<&Prototype> {
        let s = self
            .scenarios
            .get(world.obstacles.len() * spec.points() + p)?
            .as_ref()?;
        let holonomic = matches!(s.scenario.model(), Model::Holonomic);
        (holonomic || world.start.is_none()).then_some(s)
    }
}

/// `world`'s positions for the prototype's controller, or `None` where the
/// reader would refuse the world or build it otherwise.
pub(crate) fn place(spec: &SweepSpec, proto: &Scenario, world: &World) -> Option<Placed> {
    let drawn = world.obstacles.len();
    let obstacles = world
        .obstacles
        .iter()
        .map(|c| {
            let shape = PlanarShape::new_circle(Vector2::from(c.centre), c.radius).ok()?;
            Some((shape, c.velocity.map(Vector2::from)))
        })
        .collect::<Option<Vec<_>>>()?;
    let start = Vector2::from(world.start.unwrap_or(proto.start()));
    let goal = Vector2::from(world.goal.unwrap_or(proto.goal()));
    // The reader's checks of where start and goal are (nsb-scenario's
    // `task::check`): where one fails, the full path gives its message.
    for (i, t) in proto.tasks().iter().enumerate() {
        let Some(o) = t.obstacle() else { continue };
        let shape = obstacles.get(i).map_or(o.shape(), |(s, _)| s);
        let near = |p: &Vector2<f64>| shape.nearest(p).clearance;
        if near(&goal) < o.desired() || near(&start) <= 0.0 {
            return None;
        }
    }
    if (goal - start).norm() < proto.goal_tolerance() {
        return None;
    }
    let robot = match world.start {
        Some(_) => PlanarRobot::Holonomic(Holonomic::new(start).ok()?),
        None => PlanarRobot::for_scenario(proto),
    };
    Some(Placed {
        obstacles,
        goal: world.goal.map(|_| (drawn + spec.goal_task, goal)),
        robot,
    })
}
