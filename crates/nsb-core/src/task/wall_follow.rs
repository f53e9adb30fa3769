//! Wall following: the paper's second remedy for local minima.

use nalgebra::SVector;

use crate::error::{Error, Param};
use crate::limits::{check, check_vector};
use crate::linalg::{Jacobian, planar_tangent};
use crate::real::{Real, norm, tolerance};
use crate::task::outline::DEFAULT_VERTICES;
use crate::task::shape::Shape;
use crate::task::{Context, Measure, Task, TaskOutput};

/// Circle an obstacle's boundary while the goal lies behind it.
///
/// Ranked between an obstacle's avoidance task and the goal, it engages when
/// the robot is within `engage` of the obstacle's surface and the velocity the
/// tasks below propose (the goal's) points into the obstacle within a cone
/// of half-angle `cone` around −r̂. Engaged, it proposes `speed · t̂` along the
/// tangent t̂ ⟂ r̂ (plane of the first two coordinates), with σ the distance
/// travelled along t̂ and J = t̂ᵀ, so NSB keeps avoidance on top and the
/// goal's blocked push is projected away. The side is chosen once, at
/// engagement, towards the goal velocity's tangential part (counter-clockwise
/// on a tie), and kept: no chattering between sides. It lets go as soon as
/// the goal velocity no longer points into the obstacle (`r̂·v ≥ 0`) or the
/// robot is farther than `engage` from it.
///
/// # Example
/// ```
/// use nsb_core::prelude::*;
/// use nsb_core::task::WallFollow;
/// use nsb_core::nalgebra::Vector2;
/// let shape = Shape::circle(Vector2::new(20.0, 0.0), 0.0).unwrap();
/// let mut w = WallFollow::new(shape, 9.0, 3.0, 0.5).unwrap();
/// let mut ctx = Context::at(Vector2::new(12.0, 0.0));   // σ = 8, goal straight behind
/// ctx.lower = Vector2::new(5.0, 0.0);
/// let out = w.evaluate(&ctx);
/// assert!(out.is_active());
/// assert!((out.velocity - Vector2::new(0.0, -3.0)).norm() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct WallFollow<T: Real, const N: usize, const V: usize = DEFAULT_VERTICES> {
    shape: Shape<T, N, V>,
    velocity: SVector<T, N>,
    engage: T,
    speed: T,
    cone: T,
    cos_cone: T,
    side: Option<T>,
}

impl<T: Real, const N: usize, const V: usize> WallFollow<T, N, V> {
    /// Follow `shape` within `engage > 0` of its surface at `speed > 0`,
    /// engaging when the goal velocity is within `cone ∈ (0, π/2]` rad of
    /// pointing straight into the obstacle.
    pub fn new(shape: Shape<T, N, V>, engage: T, speed: T, cone: T) -> Result<Self, Error> {
        let cone = check(cone, Param::Cone)?;
        Ok(Self {
            shape,
            velocity: SVector::zeros(),
            engage: check(engage, Param::Engage)?,
            speed: check(speed, Param::WallSpeed)?,
            cone,
            cos_cone: cone.cos(),
            side: None,
        })
    }

    /// Moves the followed shape at `velocity` (the obstacle's own velocity).
    pub fn with_velocity(mut self, velocity: SVector<T, N>) -> Result<Self, Error> {
        self.velocity = check_vector(velocity, Param::Velocity)?;
        Ok(self)
    }

    /// The followed shape.
    pub fn shape(&self) -> &Shape<T, N, V> {
        &self.shape
    }

    /// The distance from the surface within which it engages.
    pub fn engage(&self) -> T {
        self.engage
    }

    /// The speed along the wall.
    pub fn speed(&self) -> T {
        self.speed
    }

    /// The half-angle of the engagement cone, rad.
    pub fn cone(&self) -> T {
        self.cone
    }

    /// The followed shape's velocity.
    pub fn velocity(&self) -> SVector<T, N> {
        self.velocity
    }

    /// Whether it is following the wall now.
    pub fn engaged(&self) -> bool {
        self.side.is_some()
    }
}

impl<T: Real, const N: usize, const V: usize> Task<T, N> for WallFollow<T, N, V> {
    fn evaluate(&mut self, ctx: &Context<T, N>) -> TaskOutput<T, N> {
        let near = self.shape.nearest(&ctx.position);
        let v = ctx.lower;
        let v_norm = norm(&v);
        let (Some(r_hat), true) = (near.normal, v_norm > tolerance::<T>()) else {
            self.side = None;
            return TaskOutput::inactive();
        };
        let Some(t) = planar_tangent(&r_hat) else {
            self.side = None;
            return TaskOutput::inactive();
        };
        let into = -r_hat.dot(&v) / v_norm;
        let near_enough = near.clearance < self.engage;
        self.side = match self.side {
            Some(side) if near_enough && into > T::zero() => Some(side),
            None if near_enough && into > self.cos_cone => Some(if t.dot(&v) < T::zero() {
                -T::one()
            } else {
                T::one()
            }),
            _ => None,
        };
        match self.side {
            Some(side) => {
                let t = t * side;
                TaskOutput {
                    velocity: t * self.speed,
                    jacobian: Jacobian::from_row(t),
                    activation: T::one(),
                    measure: Measure::None,
                }
            }
            None => TaskOutput::inactive(),
        }
    }

    fn reset(&mut self) {
        self.side = None;
    }

    fn advance(&mut self, dt: T) {
        self.shape.translate(&(self.velocity * dt));
    }
}
