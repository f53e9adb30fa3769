//! A differential-drive (unicycle) robot driven through a look-ahead point:
//! the paper's future work, non-holonomic robots.

use nalgebra::{SVector, Vector2};

use crate::error::{Error, Param};
use crate::limits::{check, check_vector};
use crate::real::{Real, lit};
use crate::robot::Robot;

/// Wheel speeds and body rates of one command, after the wheel limits.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Wheels<T> {
    /// Forward speed of the axle centre, `v`.
    pub forward: T,
    /// Turn rate, `ω`.
    pub turn_rate: T,
    /// Left wheel's ground speed, `v − ω L/2`.
    pub left: T,
    /// Right wheel's ground speed, `v + ω L/2`.
    pub right: T,
}

/// A unicycle / differential-drive robot with state (x, y, heading).
///
/// NSB commands a velocity `u` for a point `b` ahead of the axle,
/// `p = (x + b cos φ, y + b sin φ)`, the classical feedback-linearising
/// output: `ṗ = R(φ) [v, b ω]ᵀ`, so
/// `v = cos φ u_x + sin φ u_y` and `ω = (−sin φ u_x + cos φ u_y) / b`, which
/// is invertible for `b > 0`: the point follows `u` exactly in continuous time.
/// The wheels then turn at `v ∓ ω L/2`; if either exceeds the wheel-speed
/// limit, both are scaled by the same factor, which scales `(v, ω)` and thus
/// `ṗ` without changing its direction. The state is integrated by forward Euler.
///
/// # Example
/// ```
/// use nsb_core::prelude::*;
/// use nsb_core::robot::Unicycle;
/// use nsb_core::nalgebra::Vector2;
/// let mut r = Unicycle::new(Vector2::new(0.0_f64, 0.0), 0.0, 2.0, 10.0).unwrap()
///     .with_max_wheel_speed(6.0).unwrap();
/// assert_eq!(r.position(), Vector2::new(2.0, 0.0)); // the look-ahead point
/// r.apply(&Vector2::new(0.0, 5.0), 0.05); // sideways: a pure turn, wheels at ±12.5 before the limit
/// let w = r.wheels();
/// assert!(w.left.abs() <= 6.0 && w.right.abs() <= 6.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Unicycle<T: Real> {
    axle: Vector2<T>,
    heading: T,
    look_ahead: T,
    wheel_base: T,
    max_wheel_speed: Option<T>,
    wheels: Wheels<T>,
}

impl<T: Real> Unicycle<T> {
    /// A robot with its axle centre at `axle`, `heading` φ (rad), look-ahead
    /// `b > 0` and wheel base (track width) `L > 0`, with no wheel limit;
    /// each checked against its [`Param::bound`].
    pub fn new(axle: Vector2<T>, heading: T, look_ahead: T, wheel_base: T) -> Result<Self, Error> {
        Ok(Self {
            axle: check_vector(axle, Param::State)?,
            heading: wrap(check(heading, Param::Heading)?),
            look_ahead: check(look_ahead, Param::LookAhead)?,
            wheel_base: check(wheel_base, Param::WheelBase)?,
            max_wheel_speed: None,
            wheels: Wheels::stopped(),
        })
    }

    /// A robot whose look-ahead point starts at `point` with heading φ.
    pub fn with_point_at(
        point: Vector2<T>,
        heading: T,
        look_ahead: T,
        wheel_base: T,
    ) -> Result<Self, Error> {
        let mut r = Self::new(point, heading, look_ahead, wheel_base)?;
        r.axle = point - r.forward() * r.look_ahead;
        Ok(r)
    }

    /// Limits each wheel's ground speed to `max`.
    pub fn with_max_wheel_speed(mut self, max: T) -> Result<Self, Error> {
        self.max_wheel_speed = Some(check(max, Param::MaxWheelSpeed)?);
        Ok(self)
    }

    /// The axle centre (x, y).
    pub fn axle(&self) -> Vector2<T> {
        self.axle
    }

    /// The heading φ in (−π, π].
    pub fn heading(&self) -> T {
        self.heading
    }

    /// The look-ahead distance b.
    pub fn look_ahead(&self) -> T {
        self.look_ahead
    }

    /// The wheel base L.
    pub fn wheel_base(&self) -> T {
        self.wheel_base
    }

    /// The wheel-speed limit, if any.
    pub fn max_wheel_speed(&self) -> Option<T> {
        self.max_wheel_speed
    }

    /// The wheel speeds of the latest command, after the limit.
    pub fn wheels(&self) -> Wheels<T> {
        self.wheels
    }

    fn forward(&self) -> Vector2<T> {
        Vector2::new(self.heading.cos(), self.heading.sin())
    }

    /// Maps a look-ahead point velocity `u` to wheel speeds within the limit.
    pub fn wheels_for(&self, u: &Vector2<T>) -> Wheels<T> {
        let (s, c) = self.heading.sin_cos();
        let mut forward = c * u.x + s * u.y;
        let mut turn_rate = (c * u.y - s * u.x) / self.look_ahead;
        let half = self.wheel_base * lit::<T>(0.5);
        let mut left = forward - turn_rate * half;
        let mut right = forward + turn_rate * half;
        if let Some(max) = self.max_wheel_speed {
            let fastest = left.abs().max(right.abs());
            if fastest > max {
                let scale = max / fastest;
                forward *= scale;
                turn_rate *= scale;
                left *= scale;
                right *= scale;
            }
        }
        Wheels {
            forward,
            turn_rate,
            left,
            right,
        }
    }
}

impl<T: Real> Wheels<T> {
    /// Standing still.
    pub fn stopped() -> Self {
        Self {
            forward: T::zero(),
            turn_rate: T::zero(),
            left: T::zero(),
            right: T::zero(),
        }
    }
}

impl<T: Real> Robot<T, 2> for Unicycle<T> {
    fn position(&self) -> SVector<T, 2> {
        self.axle + self.forward() * self.look_ahead
    }

    fn apply(&mut self, v: &SVector<T, 2>, dt: T) {
        if !v.iter().all(|x| x.is_finite()) {
            self.wheels = Wheels::stopped();
            return;
        }
        self.wheels = self.wheels_for(v);
        self.axle += self.forward() * (self.wheels.forward * dt);
        self.heading = wrap(self.heading + self.wheels.turn_rate * dt);
    }
}

/// An angle in (−π, π]. One turn is added or removed in the common case
/// (a step turns less than half a turn); larger angles go through `atan2`,
/// which keeps any finite angle finite and in range.
fn wrap<T: Real>(h: T) -> T {
    let pi = T::pi();
    let h = if h > pi && h <= pi * lit(3.0) {
        h - T::two_pi()
    } else if h <= -pi && h > -pi * lit(3.0) {
        h + T::two_pi()
    } else {
        h
    };
    if h > pi || h <= -pi {
        let (s, c) = h.sin_cos();
        s.atan2(c)
    } else {
        h
    }
}
