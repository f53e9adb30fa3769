//! A deterministic way out of the local minimum the paper's conclusion names:
//! robot, obstacle and goal on one line.

use nalgebra::SVector;

use crate::error::{Error, Param};
use crate::limits::check;
use crate::linalg::planar_tangent;
use crate::real::{Real, norm, tolerance};

/// What an active obstacle task adds to escape a local minimum.
///
/// When the goal lies straight behind an obstacle, the goal velocity is
/// parallel to r̂, NSB's projection `N1 v2` (eq. 15) is zero and the robot
/// stops on the circle `σ1 = d`. [`Escape::Tangential`] adds a velocity along
/// the tangent t̂ ⟂ r̂ (in the plane of the first two coordinates). It lies in
/// the avoidance task's null space, so `J1 v` is unchanged and priority holds.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Escape<T> {
    /// Nothing: the paper's behaviour (the robot can stall, see `collinear.toml`).
    #[default]
    None,
    /// A tangential bias of up to `speed`, full when the reference velocity is
    /// collinear with r̂ and fading to zero as its tangential part grows, so it
    /// only matters where NSB alone would stall. Its side is chosen when the
    /// obstacle task first uses it: the side of the reference velocity's
    /// tangential part, counter-clockwise on a tie, so runs are reproducible.
    /// The obstacle keeps that side until the robot leaves its detection zone,
    /// so crossing the goal line in front of a flat wall cannot flip it.
    Tangential {
        /// The largest bias speed (same unit as the velocities).
        speed: T,
    },
}

impl<T: Real> Escape<T> {
    /// [`Escape::Tangential`] with a validated speed (see [`Param::EscapeSpeed`]).
    pub fn tangential(speed: T) -> Result<Self, Error> {
        Ok(Escape::Tangential {
            speed: check(speed, Param::EscapeSpeed)?,
        })
    }

    /// The bias velocity for outward normal `r_hat` and reference velocity
    /// `v_ref`, and the side (±1 about the counter-clockwise tangent) it used:
    /// `side` if given (a side chosen earlier), else the reference velocity's.
    /// `None` for [`Escape::None`] or where the tangent is undefined.
    ///
    /// # Example
    /// ```
    /// use nsb_core::task::Escape;
    /// use nsb_core::nalgebra::Vector2;
    /// let e = Escape::tangential(2.0_f64).unwrap();
    /// // Goal straight behind the obstacle: full bias, counter-clockwise.
    /// let (b, side) = e.bias(&Vector2::new(-1.0, 0.0), &Vector2::new(5.0, 0.0), None);
    /// assert!((b - Vector2::new(0.0, -2.0)).norm() < 1e-12);
    /// // A side chosen earlier is kept.
    /// let (b, _) = e.bias(&Vector2::new(-1.0, 0.0), &Vector2::new(5.0, 0.0), Some(-1.0));
    /// assert!((b - Vector2::new(0.0, 2.0)).norm() < 1e-12);
    /// assert_eq!(side, Some(1.0));
    /// ```
    #[inline]
    pub fn bias<const N: usize>(
        &self,
        r_hat: &SVector<T, N>,
        v_ref: &SVector<T, N>,
        side: Option<T>,
    ) -> (SVector<T, N>, Option<T>) {
        let Escape::Tangential { speed } = *self else {
            return (SVector::zeros(), None);
        };
        let Some(t) = planar_tangent(r_hat) else {
            return (SVector::zeros(), None);
        };
        let v_norm = norm(v_ref);
        let (own_side, fade) = if v_norm > tolerance::<T>() {
            let s = t.dot(v_ref) / v_norm;
            (
                if s < T::zero() { -T::one() } else { T::one() },
                T::one() - s.abs(),
            )
        } else {
            (T::one(), T::one())
        };
        let side = side.unwrap_or(own_side);
        (t * (side * fade * speed), Some(side))
    }
}
