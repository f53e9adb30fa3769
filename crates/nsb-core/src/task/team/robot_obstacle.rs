//! One robot of a team keeps its clearance from an obstacle.

use nalgebra::{SVector, Vector2};

use crate::error::Error;
use crate::linalg::Jacobian;
use crate::real::Real;
use crate::task::team::{block, robot_index, set_block};
use crate::task::{Context, Measure, Obstacle, Task, TaskOutput};

/// Robot `i`'s obstacle avoidance: the single-robot [`Obstacle`] task (eq.
/// 10–15, any shape, any activation rule) acting on block `i` of the team
/// configuration. Its row is `r̂ᵀ` in block `i` and zero elsewhere, so its
/// projector removes only robot `i`'s approach and leaves every other robot free.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RobotObstacle<T: Real, const N: usize> {
    robot: usize,
    obstacle: Obstacle<T, 2>,
}

impl<T: Real, const N: usize> RobotObstacle<T, N> {
    /// `obstacle` for robot `robot` of the team (`N = 2n`, `robot < n`).
    pub fn new(robot: usize, obstacle: Obstacle<T, 2>) -> Result<Self, Error> {
        Ok(Self {
            robot: robot_index::<N>(robot)?,
            obstacle,
        })
    }

    /// The robot.
    pub fn robot(&self) -> usize {
        self.robot
    }

    /// The obstacle task, as robot `i` sees it.
    pub fn obstacle(&self) -> &Obstacle<T, 2> {
        &self.obstacle
    }

    /// The obstacle task, to move it between steps (its state is kept).
    pub fn obstacle_mut(&mut self) -> &mut Obstacle<T, 2> {
        &mut self.obstacle
    }
}

/// Robot `i`'s view of a team context.
fn robot_context<T: Real, const N: usize>(ctx: &Context<T, N>, robot: usize) -> Context<T, 2> {
    Context {
        position: block(&ctx.position, robot),
        lower: block(&ctx.lower, robot),
        previous: block(&ctx.previous, robot),
    }
}

/// A planar vector placed in robot `i`'s block of a team vector.
pub(crate) fn embed<T: Real, const N: usize>(v: &Vector2<T>, robot: usize) -> SVector<T, N> {
    let mut out = SVector::zeros();
    set_block(&mut out, robot, v);
    out
}

impl<T: Real, const N: usize> Task<T, N> for RobotObstacle<T, N> {
    fn evaluate(&mut self, ctx: &Context<T, N>) -> TaskOutput<T, N> {
        let out = self.obstacle.evaluate(&robot_context(ctx, self.robot));
        TaskOutput {
            velocity: embed(&out.velocity, self.robot),
            jacobian: Jacobian::from_row(embed(&out.jacobian.row(0), self.robot)),
            activation: out.activation,
            measure: match out.measure {
                Measure::Distance(a) => Measure::Distance(a),
                Measure::Error(e) => Measure::Error(e),
                Measure::None | Measure::Position(_) => Measure::None,
            },
        }
    }

    fn is_memoryless(&self) -> bool {
        self.obstacle.is_memoryless()
    }

    fn reset(&mut self) {
        self.obstacle.reset();
    }

    fn advance(&mut self, dt: T) {
        self.obstacle.advance(dt);
    }
}
