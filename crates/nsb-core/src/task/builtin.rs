//! The built-in tasks as one type, for controllers whose task list is read at run time.

use nalgebra::SVector;

use crate::names::names;
use crate::real::Real;
use crate::task::outline::DEFAULT_VERTICES;
use crate::task::{Context, Goal, Obstacle, Task, TaskOutput, WallFollow};

/// Which kind of [`Builtin`] task: what a scenario's `kind = "..."` names.
///
/// # Example
/// ```
/// use nsb_core::task::TaskKind;
/// assert_eq!("wall_follow".parse::<TaskKind>(), Ok(TaskKind::WallFollow));
/// assert_eq!(TaskKind::Goal.name(), "goal");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TaskKind {
    /// [`Goal`].
    Goal,
    /// [`Obstacle`].
    Obstacle,
    /// [`WallFollow`].
    WallFollow,
}

names!(TaskKind, "task kind", [
    Goal => "goal",
    Obstacle => "obstacle",
    WallFollow => "wall_follow",
]);

/// Any built-in task. A controller over `Builtin` can hold goals and obstacles
/// in any mix; dispatch is a `match`, not a virtual call.
///
/// # Example
/// ```
/// use nsb_core::prelude::*;
/// use nsb_core::nalgebra::Vector2;
/// let tasks: [Builtin<f64, 2>; 2] = [
///     Obstacle::point(Vector2::new(20.0, -5.0), 8.0, 10.0).unwrap().into(),
///     Goal::new(Vector2::new(40.0, -3.0), 1.0).unwrap().into(),
/// ];
/// assert!(matches!(tasks[1], Builtin::Goal(_)));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[non_exhaustive]
pub enum Builtin<T: Real, const N: usize, const V: usize = DEFAULT_VERTICES> {
    /// Move to goal, eq. (19)–(22).
    Goal(Goal<T, N>),
    /// Obstacle avoidance, eq. (10)–(15).
    Obstacle(Obstacle<T, N, V>),
    /// Wall following around an obstacle (a local-minimum remedy).
    WallFollow(WallFollow<T, N, V>),
}

impl<T: Real, const N: usize, const V: usize> Builtin<T, N, V> {
    /// The task's kind.
    pub fn kind(&self) -> TaskKind {
        match self {
            Builtin::Goal(_) => TaskKind::Goal,
            Builtin::Obstacle(_) => TaskKind::Obstacle,
            Builtin::WallFollow(_) => TaskKind::WallFollow,
        }
    }
}

impl<T: Real, const N: usize, const V: usize> Task<T, N> for Builtin<T, N, V> {
    #[inline]
    fn evaluate(&mut self, ctx: &Context<T, N>) -> TaskOutput<T, N> {
        match self {
            Builtin::Goal(g) => g.evaluate(ctx),
            Builtin::Obstacle(o) => o.evaluate(ctx),
            Builtin::WallFollow(w) => w.evaluate(ctx),
        }
    }

    fn is_memoryless(&self) -> bool {
        match self {
            Builtin::Goal(g) => g.is_memoryless(),
            Builtin::Obstacle(o) => o.is_memoryless(),
            Builtin::WallFollow(w) => w.is_memoryless(),
        }
    }

    fn reset(&mut self) {
        match self {
            Builtin::Goal(g) => g.reset(),
            Builtin::Obstacle(o) => o.reset(),
            Builtin::WallFollow(w) => w.reset(),
        }
    }

    fn advance(&mut self, dt: T) {
        match self {
            Builtin::Goal(g) => g.advance(dt),
            Builtin::Obstacle(o) => o.advance(dt),
            Builtin::WallFollow(w) => w.advance(dt),
        }
    }

    fn goal(&self) -> Option<SVector<T, N>> {
        match self {
            Builtin::Goal(g) => g.goal(),
            Builtin::Obstacle(o) => o.goal(),
            Builtin::WallFollow(w) => w.goal(),
        }
    }

    fn is_full_rank(&self) -> bool {
        matches!(self, Builtin::Goal(_))
    }
}

impl<T: Real, const N: usize, const V: usize> From<Goal<T, N>> for Builtin<T, N, V> {
    fn from(g: Goal<T, N>) -> Self {
        Builtin::Goal(g)
    }
}

impl<T: Real, const N: usize, const V: usize> From<WallFollow<T, N, V>> for Builtin<T, N, V> {
    fn from(w: WallFollow<T, N, V>) -> Self {
        Builtin::WallFollow(w)
    }
}

impl<T: Real, const N: usize, const V: usize> From<Obstacle<T, N, V>> for Builtin<T, N, V> {
    fn from(o: Obstacle<T, N, V>) -> Self {
        Builtin::Obstacle(o)
    }
}
