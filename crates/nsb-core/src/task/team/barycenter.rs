//! The team's barycenter to a goal, or along a path with feed-forward.

use nalgebra::{SVector, Vector2};

use crate::error::{Error, Param};
use crate::limits::{check, check_vector};
use crate::linalg::{Jacobian, saturate};
use crate::real::{Real, norm};
use crate::task::team::{barycenter, robots};
use crate::task::{Context, Measure, Task, TaskOutput};

/// Move the team's barycenter: `σ_b = (1/n) Σ pᵢ`, `J_b = (1/n)[I₂ … I₂]`.
///
/// `J_b J_bᵀ = I/n`, so `J_b† = n J_bᵀ` and eq. (6) is, in closed form,
/// `v_b = n J_bᵀ w = [w; …; w]` with `w = σ̇_b,d + λ (σ_b,d − σ_b)`
/// (saturated at `max_speed`): every robot gets the same velocity `w`.
/// Its projector `I − (11ᵀ/n) ⊗ I₂` leaves every motion that keeps the
/// barycenter where it is (formation changes) to the tasks below.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Barycenter<T: Real, const N: usize> {
    target: Vector2<T>,
    target_velocity: Vector2<T>,
    gain: T,
    max_speed: Option<T>,
}

impl<T: Real, const N: usize> Barycenter<T, N> {
    /// The barycenter to `target` with CLIK gain `λ`; `N = 2n`.
    pub fn new(target: Vector2<T>, gain: T) -> Result<Self, Error> {
        robots::<N>()?;
        Ok(Self {
            target: check_vector(target, Param::Position)?,
            target_velocity: Vector2::zeros(),
            gain: check(gain, Param::Gain)?,
            max_speed: None,
        })
    }

    /// Saturates `w`, the velocity every robot is given, at `max_speed`.
    pub fn with_max_speed(mut self, max_speed: T) -> Result<Self, Error> {
        self.max_speed = Some(check(max_speed, Param::MaxSpeed)?);
        Ok(self)
    }

    /// The feed-forward `σ̇_b,d` of a barycenter that follows a path; the
    /// target moves by it at each [`Task::advance`].
    pub fn with_target_velocity(mut self, velocity: Vector2<T>) -> Result<Self, Error> {
        self.target_velocity = check_vector(velocity, Param::Velocity)?;
        Ok(self)
    }

    /// Moves the target (a path's next point).
    pub fn set_target(&mut self, target: Vector2<T>) -> Result<(), Error> {
        self.target = check_vector(target, Param::Position)?;
        Ok(())
    }

    /// The target `σ_b,d`.
    pub fn target(&self) -> Vector2<T> {
        self.target
    }

    /// The feed-forward velocity `σ̇_b,d`.
    pub fn target_velocity(&self) -> Vector2<T> {
        self.target_velocity
    }

    /// The gain λ.
    pub fn gain(&self) -> T {
        self.gain
    }

    /// The saturation of `w`, if any.
    pub fn max_speed(&self) -> Option<T> {
        self.max_speed
    }
}

impl<T: Real, const N: usize> Task<T, N> for Barycenter<T, N> {
    fn evaluate(&mut self, ctx: &Context<T, N>) -> TaskOutput<T, N> {
        let error = self.target - barycenter(&ctx.position);
        let w = self.target_velocity + error * self.gain;
        let w = match self.max_speed {
            Some(max) => saturate(w, max),
            None => w,
        };
        TaskOutput {
            velocity: SVector::from_fn(|k, _| w[k % 2]),
            // `N` was checked to be even when the task was built.
            jacobian: Jacobian::barycenter().unwrap_or_else(Jacobian::identity),
            activation: T::one(),
            measure: Measure::Error(norm(&error)),
        }
    }

    fn is_memoryless(&self) -> bool {
        true
    }

    fn advance(&mut self, dt: T) {
        self.target += self.target_velocity * dt;
    }
}
