//! Move to goal, eq. (19)–(22).

use nalgebra::SVector;

use crate::error::{Error, Param};
use crate::limits::{check, check_vector};
use crate::linalg::{Jacobian, saturate};
use crate::real::Real;
use crate::task::{Context, Measure, Task, TaskOutput};

/// Move to a goal: σ = p (19), σ_d = p_g (20), J = I (21), so
/// eq. (22): `v = ṗ_g + Λ (p_g − p)`, norm-saturated.
///
/// Its projector is `N = I − I = 0`: nothing ranked below it survives, so it
/// belongs last in the priority list.
///
/// # Example
/// ```
/// use nsb_core::prelude::*;
/// use nsb_core::nalgebra::Vector2;
/// let mut goal = Goal::<f64, 2>::new(Vector2::new(40.0, -3.0), 1.0).unwrap().with_max_speed(5.0).unwrap();
/// let out = goal.evaluate(&Context::at(Vector2::new(0.0, 0.0)));
/// assert!((out.velocity.norm() - 5.0).abs() < 1e-12); // saturated at 5 cm/s
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Goal<T: Real, const N: usize> {
    target: SVector<T, N>,
    target_velocity: SVector<T, N>,
    gain: T,
    max_speed: Option<T>,
}

impl<T: Real, const N: usize> Goal<T, N> {
    /// A goal at `target` with CLIK gain `Λ = gain·I`, no saturation.
    /// Every value is checked against its [`Param::bound`].
    pub fn new(target: SVector<T, N>, gain: T) -> Result<Self, Error> {
        Ok(Self {
            target: check_vector(target, Param::Position)?,
            target_velocity: SVector::zeros(),
            gain: check(gain, Param::Gain)?,
            max_speed: None,
        })
    }

    /// Saturates the task velocity at `max_speed` (the paper's 5 cm/s).
    pub fn with_max_speed(mut self, max_speed: T) -> Result<Self, Error> {
        self.max_speed = Some(check(max_speed, Param::MaxSpeed)?);
        Ok(self)
    }

    /// The feed-forward term `σ̇_d = ṗ_g` of eq. (4) for a moving goal; a
    /// [`Simulation`](crate::sim::Simulation) also moves the goal by it.
    pub fn with_target_velocity(mut self, velocity: SVector<T, N>) -> Result<Self, Error> {
        self.target_velocity = check_vector(velocity, Param::Velocity)?;
        Ok(self)
    }

    /// Moves the goal (e.g. a tracked target).
    pub fn set_target(&mut self, target: SVector<T, N>) -> Result<(), Error> {
        self.target = check_vector(target, Param::Position)?;
        Ok(())
    }

    /// The goal position `p_g`.
    pub fn target(&self) -> SVector<T, N> {
        self.target
    }

    /// The gain λ of `Λ = λI`.
    pub fn gain(&self) -> T {
        self.gain
    }

    /// The saturation speed, if any.
    pub fn max_speed(&self) -> Option<T> {
        self.max_speed
    }

    /// The feed-forward goal velocity `ṗ_g` (zero unless set).
    pub fn target_velocity(&self) -> SVector<T, N> {
        self.target_velocity
    }
}

impl<T: Real, const N: usize> Task<T, N> for Goal<T, N> {
    fn evaluate(&mut self, ctx: &Context<T, N>) -> TaskOutput<T, N> {
        let v = self.target_velocity + (self.target - ctx.position) * self.gain;
        TaskOutput {
            velocity: match self.max_speed {
                Some(max) => saturate(v, max),
                None => v,
            },
            jacobian: Jacobian::identity(),
            activation: T::one(),
            measure: Measure::Position(ctx.position),
        }
    }

    fn is_memoryless(&self) -> bool {
        true
    }

    fn advance(&mut self, dt: T) {
        self.target += self.target_velocity * dt;
    }

    fn goal(&self) -> Option<SVector<T, N>> {
        Some(self.target)
    }

    fn is_full_rank(&self) -> bool {
        true
    }
}
