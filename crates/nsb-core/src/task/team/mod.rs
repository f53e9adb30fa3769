//! Tasks of a team of `n` planar robots controlled as one system, the
//! setting NSB was born in (Antonelli, Arrichiello & Chiaverini's multi-robot
//! experiments): the configuration is `p = [p₁; …; pₙ] ∈ R^{2n}`, so a
//! controller over `N = 2n` steps the whole team, and a priority stack such
//! as *keep apart / avoid obstacles > formation > barycenter* gives each
//! level only what the levels above leave free.
//!
//! | task | σ | J |
//! | --- | --- | --- |
//! | [`Barycenter`] | `σ_b = (1/n) Σ pᵢ` | `J_b = (1/n)[I₂ … I₂]` |
//! | [`Formation`] | `σ_f = [p₁ − p_b; …; pₙ − p_b]` | `J_f = (Iₙ − 11ᵀ/n) ⊗ I₂` |
//! | [`Spread`] | `σ_v = (1/n) Σ ‖pᵢ − p_b‖²` | `J_v = (2/n)[(p₁ − p_b)ᵀ … (pₙ − p_b)ᵀ]` |
//! | [`RobotObstacle`] | robot i's clearance (eq. 10) | `r̂ᵀ` in block i |
//! | [`KeepApart`] | `σᵢⱼ = ‖pᵢ − pⱼ‖` | `[… r̂ᵀ (block i) … −r̂ᵀ (block j) …]` |
//!
//! The barycenter and the formation are orthogonal (`J_b J_fᵀ = 0`), so
//! either order keeps both when nothing else is active; the projection is for
//! the obstacle and keep-apart tasks above them. [`Team`] holds any of them in
//! one controller.
//!
//! # Example: four robots keep a square while their barycenter moves
//! ```
//! use nsb_core::prelude::*;
//! use nsb_core::task::team::{Barycenter, Formation, Team};
//! use nsb_core::nalgebra::{SVector, Vector2};
//! let square = SVector::<f64, 8>::from_column_slice(&[-1., -1., 1., -1., 1., 1., -1., 1.]);
//! let mut c = Controller::<f64, Team<f64, 8>, 8, 4>::new(Scheme::Nsb);
//! c.push(Formation::new(square, 2.0)?.into())?;
//! c.push(Barycenter::new(Vector2::new(10.0, 0.0), 1.0)?.into())?;
//! let mut p = SVector::<f64, 8>::from_column_slice(&[0., 0., 1., 0., 1., 1., 0., 1.]);
//! for _ in 0..400 {
//!     let v = c.step(&p);
//!     p += v * 0.05;
//! }
//! let b = nsb_core::task::team::barycenter(&p);
//! assert!((b - Vector2::new(10.0, 0.0)).norm() < 1e-3);
//! assert!((p - SVector::from_fn(|k, _| if k % 2 == 0 { 10.0 } else { 0.0 }) - square).norm() < 1e-3);
//! # Ok::<(), nsb_core::Error>(())
//! ```

mod barycenter;
mod formation;
mod keep_apart;
mod robot_obstacle;
mod spread;
mod team_task;

pub use barycenter::Barycenter;
pub use formation::Formation;
pub use keep_apart::KeepApart;
pub use robot_obstacle::RobotObstacle;
pub use spread::Spread;
pub use team_task::Team;

use nalgebra::{SVector, Vector2};

use crate::error::Error;
use crate::real::Real;

/// The number of robots of a team configuration, or [`Error::NotATeam`]
/// when `N` is not `2n` with `n ≥ 1`.
pub fn robots<const N: usize>() -> Result<usize, Error> {
    if N >= 2 && N.is_multiple_of(2) {
        Ok(N / 2)
    } else {
        Err(Error::NotATeam { dim: N })
    }
}

/// Checks that `robot` is one of the team's robots.
pub(crate) fn robot_index<const N: usize>(robot: usize) -> Result<usize, Error> {
    let robots = robots::<N>()?;
    if robot < robots {
        Ok(robot)
    } else {
        Err(Error::NoSuchRobot { robot, robots })
    }
}

/// The barycenter `p_b = (1/n) Σ pᵢ` of a team configuration.
pub fn barycenter<T: Real, const N: usize>(p: &SVector<T, N>) -> Vector2<T> {
    let (x, y) = crate::linalg::jacobian::means(p);
    Vector2::new(x, y)
}

/// Robot `i`'s block `pᵢ` of a team configuration (or velocity).
pub fn block<T: Real, const N: usize>(v: &SVector<T, N>, robot: usize) -> Vector2<T> {
    Vector2::new(v[2 * robot], v[2 * robot + 1])
}

/// `v` with robot `i`'s block set to `b`.
pub(crate) fn set_block<T: Real, const N: usize>(
    v: &mut SVector<T, N>,
    robot: usize,
    b: &Vector2<T>,
) {
    v[2 * robot] = b.x;
    v[2 * robot + 1] = b.y;
}
