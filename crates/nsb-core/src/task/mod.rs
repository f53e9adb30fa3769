//! Task functions (behaviours), eq. (1)–(6): a value σ = f(p), its Jacobian,
//! and the CLIK velocity `v_i = J_i† (σ̇_{i,d} + Λ_i σ̃_i)` each task proposes.
//!
//! Built-in tasks: [`Goal`] (eq. 19–22) and [`Obstacle`] (eq. 10–15: point,
//! circle, segment, polygon or polyline, inflated by a radius). Write your own by implementing [`Task`]; combine several kinds in
//! one controller with an enum, as [`Builtin`] does.

mod builtin;
pub mod escape;
mod goal;
mod obstacle;
pub mod outline;
mod ray;
pub mod shape;
pub mod team;
mod wall_follow;

pub use builtin::{Builtin, TaskKind};
pub use escape::Escape;
pub use goal::Goal;
pub use obstacle::{Distance, Measured, Memory, Obstacle};
pub use outline::{DEFAULT_VERTICES, OutlineError, Pieces, Polygon, Polyline};
pub use shape::{Nearest, Shape, ShapeKind};
pub use wall_follow::WallFollow;

use nalgebra::SVector;

use crate::activation::{Approach, ReferenceVelocity};
use crate::linalg::Jacobian;
use crate::real::Real;

/// What a task sees at one control step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Context<T: Real, const N: usize> {
    /// The robot configuration `p` (eq. 1).
    pub position: SVector<T, N>,
    /// The velocity the lower-priority tasks propose at this step.
    pub lower: SVector<T, N>,
    /// The velocity commanded at the previous step.
    pub previous: SVector<T, N>,
}

impl<T: Real, const N: usize> Context<T, N> {
    /// A context at `position` with both reference velocities zero.
    pub fn at(position: SVector<T, N>) -> Self {
        Self {
            position,
            lower: SVector::zeros(),
            previous: SVector::zeros(),
        }
    }

    /// The reference velocity `v_d` of eq. (17) that `which` selects.
    pub fn reference(&self, which: ReferenceVelocity) -> SVector<T, N> {
        match which {
            ReferenceVelocity::LowerPriority => self.lower,
            ReferenceVelocity::Previous => self.previous,
        }
    }
}

/// What a task measured, for reports and plots.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Measure<T: Real, const N: usize> {
    /// Nothing beyond the velocity (a task with no meaningful value to report).
    None,
    /// The task value is the configuration itself, σ = p (eq. 19).
    Position(SVector<T, N>),
    /// A distance task (eq. 10) with the geometry of eq. (16)–(18).
    Distance(Approach<T>),
    /// The norm of the task error `‖σ̃‖ = ‖σ_d − σ‖` (eq. 5) of a task that
    /// tracks a target (a team's barycenter, formation or spread).
    Error(T),
}

/// One task's result at one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaskOutput<T: Real, const N: usize> {
    /// Eq. (6): the velocity the task proposes on its own, `v_i`.
    pub velocity: SVector<T, N>,
    /// Eq. (2): the task Jacobian `J_i`.
    pub jacobian: Jacobian<T, N>,
    /// The activation level in `[0, 1]`: 0 off, 1 on, in between for smooth rules.
    pub activation: T,
    /// What the task measured.
    pub measure: Measure<T, N>,
}

impl<T: Real, const N: usize> TaskOutput<T, N> {
    /// An inactive output with zero velocity and a zero Jacobian (projector `I`).
    pub fn inactive() -> Self {
        Self {
            velocity: SVector::zeros(),
            jacobian: Jacobian::from_row(SVector::zeros()),
            activation: T::zero(),
            measure: Measure::None,
        }
    }

    /// Whether the task is active at all (level above zero).
    pub fn is_active(&self) -> bool {
        self.activation > T::zero()
    }

    /// The distance geometry, for distance tasks.
    pub fn approach(&self) -> Option<&Approach<T>> {
        match &self.measure {
            Measure::Distance(a) => Some(a),
            _ => None,
        }
    }
}

/// A behaviour: a task function with its Jacobian and CLIK velocity (eq. 1–6).
///
/// `evaluate` takes `&mut self` so that a task can keep state between steps
/// (the hysteresis rule remembers whether it was active).
///
/// # Example: a task of your own
/// ```
/// use nsb_core::prelude::*;
/// use nsb_core::nalgebra::Vector2;
///
/// /// Keep the robot's y coordinate at a given height (σ = y, J = [0 1]).
/// struct Height { y: f64, gain: f64 }
///
/// impl Task<f64, 2> for Height {
///     fn evaluate(&mut self, ctx: &Context<f64, 2>) -> TaskOutput<f64, 2> {
///         let jacobian = Jacobian::from_row(Vector2::new(0.0, 1.0));
///         let error = Vector2::new(self.gain * (self.y - ctx.position.y), 0.0);
///         TaskOutput {
///             velocity: jacobian.pseudo_inverse_apply(&error, 0.0),
///             jacobian,
///             activation: 1.0,
///             measure: Measure::None,
///         }
///     }
/// }
///
/// let mut c = Controller::<f64, Height, 2, 1>::new(Scheme::Nsb);
/// c.push(Height { y: 3.0, gain: 1.0 }).unwrap();
/// assert_eq!(c.step(&Vector2::new(0.0, 1.0)), Vector2::new(0.0, 2.0));
/// ```
pub trait Task<T: Real, const N: usize> {
    /// Evaluates the task at `ctx.position`.
    fn evaluate(&mut self, ctx: &Context<T, N>) -> TaskOutput<T, N>;

    /// Forgets any state kept between steps.
    fn reset(&mut self) {}

    /// Whether the task's output depends only on the [`Context`] of the step,
    /// not on state left by earlier steps, nor on `ctx.previous`. Batch
    /// evaluation ([`Controller::is_memoryless`](crate::Controller::is_memoryless))
    /// then needs no copy of the controller per point. The default, `false`,
    /// is always safe.
    fn is_memoryless(&self) -> bool {
        false
    }

    /// Advances the task's own motion by `dt` after a step (a moving obstacle
    /// or goal); the default does nothing.
    fn advance(&mut self, dt: T) {
        let _ = dt;
    }

    /// Where the task drives the robot, if it is a goal: a
    /// [`Simulation`](crate::sim::Simulation) ends when the robot is within
    /// its tolerance of where this is *now* (a moving goal moves the end
    /// with it). The default, `None`, is right for every other task.
    fn goal(&self) -> Option<SVector<T, N>> {
        None
    }

    /// Whether the task's Jacobian has full rank `N` at every configuration
    /// (go-to-goal, `J = I`): its null space is `{0}`, so under NSB every task
    /// ranked below it is ignored (see [`Controller::shadowed`](crate::Controller::shadowed)).
    /// The default, `false`, claims nothing.
    fn is_full_rank(&self) -> bool {
        false
    }
}
