//! Every team task as one type, for a controller whose stack mixes them.

use nalgebra::SVector;

use crate::real::Real;
use crate::task::team::{Barycenter, Formation, KeepApart, RobotObstacle, Spread};
use crate::task::{Context, Task, TaskOutput};

/// Any team task; dispatch is a `match`, not a virtual call.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[non_exhaustive]
pub enum Team<T: Real, const N: usize> {
    /// [`Barycenter`].
    Barycenter(Barycenter<T, N>),
    /// [`Formation`].
    Formation(Formation<T, N>),
    /// [`Spread`].
    Spread(Spread<T, N>),
    /// [`RobotObstacle`].
    Obstacle(RobotObstacle<T, N>),
    /// [`KeepApart`].
    KeepApart(KeepApart<T, N>),
}

macro_rules! each {
    ($self:ident, $t:ident => $e:expr) => {
        match $self {
            Team::Barycenter($t) => $e,
            Team::Formation($t) => $e,
            Team::Spread($t) => $e,
            Team::Obstacle($t) => $e,
            Team::KeepApart($t) => $e,
        }
    };
}

impl<T: Real, const N: usize> Task<T, N> for Team<T, N> {
    #[inline]
    fn evaluate(&mut self, ctx: &Context<T, N>) -> TaskOutput<T, N> {
        each!(self, t => t.evaluate(ctx))
    }

    fn reset(&mut self) {
        each!(self, t => t.reset())
    }

    fn is_memoryless(&self) -> bool {
        each!(self, t => t.is_memoryless())
    }

    fn advance(&mut self, dt: T) {
        each!(self, t => t.advance(dt))
    }

    fn goal(&self) -> Option<SVector<T, N>> {
        None
    }
}

macro_rules! from {
    ($($variant:ident($ty:ident)),*) => {$(
        impl<T: Real, const N: usize> From<$ty<T, N>> for Team<T, N> {
            fn from(t: $ty<T, N>) -> Self {
                Team::$variant(t)
            }
        }
    )*};
}

from!(
    Barycenter(Barycenter),
    Formation(Formation),
    Spread(Spread),
    Obstacle(RobotObstacle),
    KeepApart(KeepApart)
);
