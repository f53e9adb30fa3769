//! Robot models: what turns a commanded velocity into motion.

mod unicycle;

pub use unicycle::{Unicycle, Wheels};

use nalgebra::SVector;

use crate::error::{Error, Param};
use crate::limits::check_vector;
use crate::real::Real;

/// A robot whose controlled point `p ∈ R^N` follows a commanded velocity.
///
/// The holonomic point robot of the paper (section III) is [`Holonomic`]; the
/// non-holonomic [`Unicycle`] maps the command of a point ahead of its axle to
/// its wheels.
pub trait Robot<T: Real, const N: usize> {
    /// The controlled point `p` the tasks are written for.
    fn position(&self) -> SVector<T, N>;

    /// Applies the commanded velocity `v` of the controlled point for `dt`.
    fn apply(&mut self, v: &SVector<T, N>, dt: T);
}

/// A holonomic point robot, `ṗ = v`, integrated by forward Euler.
///
/// The overall speed saturation is the controller's
/// [`with_speed_limit`](crate::Controller::with_speed_limit), so the command
/// this model receives is already the one the robot can follow.
///
/// # Example
/// ```
/// use nsb_core::prelude::*;
/// use nsb_core::nalgebra::Vector2;
/// let mut r = Holonomic::new(Vector2::new(0.0, 0.0)).unwrap();
/// r.apply(&Vector2::new(5.0, 0.0), 0.05);
/// assert_eq!(r.position(), Vector2::new(0.25, 0.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Holonomic<T: Real, const N: usize> {
    position: SVector<T, N>,
}

impl<T: Real, const N: usize> Holonomic<T, N> {
    /// A robot at `start` (each coordinate within [`Param::State`]'s bound).
    pub fn new(start: SVector<T, N>) -> Result<Self, Error> {
        Ok(Self {
            position: check_vector(start, Param::State)?,
        })
    }
}

impl<T: Real, const N: usize> Robot<T, N> for Holonomic<T, N> {
    fn position(&self) -> SVector<T, N> {
        self.position
    }

    fn apply(&mut self, v: &SVector<T, N>, dt: T) {
        self.position += v * dt;
    }
}
