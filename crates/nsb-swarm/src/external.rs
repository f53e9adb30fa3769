//! The swarm inside an external simulator: the simulator owns the states.
//!
//! Each step the host hands over where every robot is (and, for unicycles,
//! where it faces), how fast it moves and whether it still runs; the swarm
//! puts those states into its robots, steps every controller once from them
//! and hands back one [`Command`] per robot. Nothing else is rebuilt: each
//! robot's tasks keep their state from step to step (hysteresis memory,
//! escape side, the velocity its neighbours see, the stall window), and the
//! step is the engine's own, so 1 and 2 threads give the same bits.
//!
//! The swarm's own motion of the step (its Euler prediction) is discarded:
//! the next call overwrites it with what the simulator did.

use nsb_core::limits::{check, check_vector};
use nsb_core::nalgebra::Vector2;
use nsb_core::prelude::*;

use super::Swarm;
use crate::agent::Body;
use crate::error::SwarmError;
use crate::options::{Model, Parked};

/// The swarm as a host's [`Swarm::command`] steps it, its own recipe back
/// when this is dropped (also if the step unwinds):
/// - The host says who runs: one that does not is held (an obstacle moved
///   by the host), whatever the swarm's own runs do on arrival.
/// - The host moves the robots by a model of its own (forward Euler or
///   not): the commands are the look-ahead model's continuous-time `(v, ω)`
///   at the sensed heading, without the swarm's discrete inverse or its
///   wheels' reach (any wheel limit still scales them).
struct Hosted<'a> {
    swarm: &'a mut Swarm,
    parked: Parked,
}

impl<'a> Hosted<'a> {
    fn new(swarm: &'a mut Swarm) -> Self {
        let parked = std::mem::replace(&mut swarm.recipe.parked, Parked::Hold);
        swarm.recipe.own_motion = false;
        Self { swarm, parked }
    }
}

impl Drop for Hosted<'_> {
    fn drop(&mut self) {
        self.swarm.recipe.parked = self.parked;
        self.swarm.recipe.own_motion = true;
    }
}

impl std::ops::Deref for Hosted<'_> {
    type Target = Swarm;
    fn deref(&self) -> &Swarm {
        self.swarm
    }
}

impl std::ops::DerefMut for Hosted<'_> {
    fn deref_mut(&mut self) -> &mut Swarm {
        self.swarm
    }
}

/// A robot's body at the sensed state and its sensed point velocity.
type SensedBody = (Body, Option<Vector2<f64>>);

/// The states a simulator reports for one step, one entry per robot.
///
/// # Example
/// ```
/// use nsb_swarm::{Sensed, Swarm, SwarmOptions};
/// // Two robots head-on; the simulator owns the states.
/// let mut s = Swarm::new(&[[0.0, 0.0], [4.0, 0.0]], &[[4.0, 0.0], [0.0, 0.0]],
///                        0.2, 1.0, 0.1, SwarmOptions::default()).unwrap();
/// let at = [[1.5, 0.0], [2.5, 0.0]];
/// let commands = s.command(&Sensed { positions: &at, ..Sensed::default() }).unwrap();
/// assert!(commands[0].velocity[0] < 1.0); // it slows down for the other
/// ```
#[derive(Clone, Copy, Debug, Default)]
pub struct Sensed<'a> {
    /// The centre of each robot's disc (a unicycle's axle).
    pub positions: &'a [[f64; 2]],
    /// Each robot's heading, rad: needed for unicycles, unused otherwise.
    pub headings: Option<&'a [f64]>,
    /// The world velocity of each robot's controlled point (a unicycle's
    /// look-ahead point), what its neighbours feed forward. `None`: the
    /// velocity the robot was last commanded.
    pub velocities: Option<&'a [[f64; 2]]>,
    /// Whether each robot still runs. One that does not (arrived, stopped,
    /// or not driven by this swarm: a moving obstacle) gets no command and
    /// is kept apart from in full, its velocity fed forward. `None`: all run.
    pub active: Option<&'a [bool]>,
}

/// One robot's command for the step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Command {
    /// The world velocity of the controlled point, after the keep-apart
    /// half-planes and the speed limit.
    pub velocity: [f64; 2],
    /// A unicycle's forward speed `v` for that velocity (the look-ahead
    /// model's continuous-time inverse, scaled by the robots' wheel limit
    /// if they have one: see [`unlimited_unicycle`]); a holonomic robot's speed.
    pub forward: f64,
    /// A unicycle's turn rate `ω`; 0 for a holonomic robot.
    pub turn_rate: f64,
}

impl Command {
    /// `(v, ω)` within `[forward_min, forward_max] × [−turn_max, turn_max]`,
    /// each clipped at its own limit.
    ///
    /// Scaling both by one factor at the turn-rate limit (as a wheel-speed
    /// limit does) keeps the look-ahead point's direction but, with a short
    /// look-ahead, cuts the forward speed to almost nothing whenever the
    /// command has a sideways part: a crowd of robots all slowed to a crawl
    /// gridlocks. Clipped apart, the robot keeps its forward progress while
    /// it turns as fast as it can.
    ///
    /// # Example
    /// ```
    /// use nsb_swarm::Command;
    /// let c = Command { velocity: [0.5, 0.5], forward: 0.5, turn_rate: 6.0 };
    /// assert_eq!(c.clipped(-1.0, 1.0, 2.0), (0.5, 2.0));
    /// ```
    pub fn clipped(&self, forward_min: f64, forward_max: f64, turn_max: f64) -> (f64, f64) {
        let v = self.forward.max(forward_min).min(forward_max);
        let w = self.turn_rate.max(-turn_max).min(turn_max);
        (v, w)
    }
}

impl Swarm {
    /// One step driven by an external simulator: the robots take the states
    /// in `sensed`, every running robot's controller steps once from them
    /// (the same step as [`Swarm::step`]), and the commands come back, one
    /// per robot (zero for those that do not run).
    ///
    /// An error names the argument and the robot; the swarm is left as it
    /// was before the call.
    pub fn command(&mut self, sensed: &Sensed<'_>) -> Result<Vec<Command>, SwarmError> {
        let bodies = self.sensed_bodies(sensed)?;
        let n = self.agents.len();
        let headings = sensed.headings.unwrap_or(&[]);
        for (i, (body, velocity)) in bodies.into_iter().enumerate() {
            let a = &mut self.agents[i];
            a.stir();
            a.body = body;
            if let Some(v) = velocity {
                a.velocity = v;
            }
            let runs = sensed.active.is_none_or(|act| act[i]);
            a.outcome = if runs {
                Outcome::Running
            } else {
                Outcome::Reached
            };
            if !runs {
                a.velocity = velocity.unwrap_or_else(Vector2::zeros);
            }
        }
        let running = {
            let mut hosted = Hosted::new(self);
            hosted.publish();
            let running: Vec<bool> = hosted.running.clone();
            hosted.step();
            running
        };
        // Who runs, as the swarm's own steps will read it (the step above
        // published it under `Hold`); that publishing tracked nothing, so
        // the next step skips no robot and these flags need no tracking.
        let recipe = &self.recipe;
        for (running, outcome) in self.running.iter_mut().zip(&self.outcomes) {
            *running = recipe.steps(*outcome);
        }
        let mut commands = vec![Command::default(); n];
        let dt = self.recipe.dt;
        for (i, c) in commands.iter_mut().enumerate() {
            let a = &self.agents[i];
            if !running[i] || a.outcome == Outcome::Diverged {
                continue;
            }
            *c = match a.body {
                Body::Holonomic(r) => {
                    // Read off the motion, not `a.velocity`: that is zeroed
                    // when the step lands within the goal tolerance, and the
                    // host, not the swarm, says when a robot has arrived.
                    let v = (r.position() - Vector2::from(sensed.positions[i])) / dt;
                    Command {
                        velocity: v.into(),
                        forward: v.norm(),
                        turn_rate: 0.0,
                    }
                }
                Body::Unicycle(u) => {
                    let w = u.wheels();
                    // The point velocity the wheels were set for, at the
                    // sensed heading: ṗ = v f + b ω f⊥.
                    let (s, co) = headings[i].sin_cos();
                    let b = u.look_ahead();
                    Command {
                        velocity: [
                            w.forward * co - b * w.turn_rate * s,
                            w.forward * s + b * w.turn_rate * co,
                        ],
                        forward: w.forward,
                        turn_rate: w.turn_rate,
                    }
                }
            };
            // What the neighbours see it do next step, unless the host says.
            self.agents[i].velocity = Vector2::from(c.velocity);
            self.agents[i].stir();
            self.moved[i].velocity = c.velocity;
        }
        Ok(commands)
    }

    /// Moves static obstacle `index` (any shape, e.g. a box carried along):
    /// from the next step every robot keeps apart from it where it is now,
    /// and the levels that follow it keep their state (memory, escape side).
    /// Its velocity is not fed forward: a host that knows a moving disc's
    /// velocity does better to make it a robot that does not run (see
    /// [`Sensed::active`]).
    pub fn move_obstacle(&mut self, index: usize, shape: Shape<f64, 2>) -> Result<(), SwarmError> {
        let count = self.obstacles.len();
        if index >= count {
            return Err(SwarmError::Length {
                what: "obstacles",
                expected: index + 1,
                got: count,
            });
        }
        super::check_shape(&shape).map_err(|error| SwarmError::Obstacle { index, error })?;
        self.obstacles[index] = shape;
        // Every robot may read it: none is at rest where it was.
        for a in self.agents.iter_mut() {
            a.stir();
        }
        Ok(())
    }

    /// Each robot's body at the sensed state and its sensed point velocity,
    /// all checked before anything changes.
    fn sensed_bodies(&self, sensed: &Sensed<'_>) -> Result<Vec<SensedBody>, SwarmError> {
        let n = self.agents.len();
        let length = |what, got: usize| {
            if got == n {
                Ok(())
            } else {
                Err(SwarmError::Length {
                    what,
                    expected: n,
                    got,
                })
            }
        };
        length("positions", sensed.positions.len())?;
        if let Some(v) = sensed.velocities {
            length("velocities", v.len())?;
        }
        if let Some(a) = sensed.active {
            length("active", a.len())?;
        }
        let unicycle = matches!(self.agents.first().map(|a| a.body), Some(Body::Unicycle(_)));
        let headings = match (unicycle, sensed.headings) {
            (true, None) => {
                return Err(SwarmError::Length {
                    what: "headings",
                    expected: n,
                    got: 0,
                });
            }
            (true, Some(h)) => {
                length("headings", h.len())?;
                h
            }
            (false, _) => &[][..],
        };
        let err = |index, what| move |error| SwarmError::Robot { index, what, error };
        let mut out = Vec::with_capacity(n);
        for (i, a) in self.agents.iter().enumerate() {
            let centre = check_vector(Vector2::from(sensed.positions[i]), Param::Position)
                .map_err(err(i, "positions"))?;
            let body = match a.body {
                Body::Holonomic(_) => {
                    Body::Holonomic(Holonomic::new(centre).map_err(err(i, "positions"))?)
                }
                Body::Unicycle(u) => {
                    let heading = check(headings[i], Param::Heading).map_err(err(i, "headings"))?;
                    let mut fresh = Unicycle::new(centre, heading, u.look_ahead(), u.wheel_base())
                        .map_err(err(i, "positions"))?;
                    if let Some(m) = u.max_wheel_speed() {
                        fresh = fresh.with_max_wheel_speed(m).map_err(err(i, "positions"))?;
                    }
                    Body::Unicycle(fresh)
                }
            };
            let velocity = match sensed.velocities {
                Some(v) => Some(
                    check_vector(Vector2::from(v[i]), Param::Velocity)
                        .map_err(err(i, "velocities"))?,
                ),
                None => None,
            };
            out.push((body, velocity));
        }
        Ok(out)
    }

    /// The look-ahead `b` of the swarm's unicycles (`None` for holonomic
    /// robots): the host adds `b (cos θ, sin θ)` to a centre to get the
    /// controlled point.
    pub fn unicycle_look_ahead(&self) -> Option<f64> {
        match self.agents.first()?.body {
            Body::Unicycle(u) => Some(u.look_ahead()),
            Body::Holonomic(_) => None,
        }
    }
}

/// The unicycle model an external host should build the swarm with so that
/// [`Swarm::command`] returns the look-ahead model's continuous-time `(v, ω)` (no wheel
/// limit binds; the host applies its own limits, see [`Command::clipped`]):
/// the wheel limit is set above anything a command within `max_speed` needs.
pub fn unlimited_unicycle(look_ahead: f64, wheel_base: f64, max_speed: f64) -> Model {
    Model::Unicycle {
        look_ahead,
        wheel_base,
        max_wheel_speed: Some(2.0 * max_speed * (1.0 + wheel_base / (2.0 * look_ahead))),
    }
}
