//! The ranges every parameter is checked against, and why they are what they are.
//!
//! nsb assumes no unit: the paper's centimetres and seconds are one choice,
//! metres another. Whatever the unit, every quantity a constructor accepts is
//! finite and at most [`MAX_MAGNITUDE`] = 10⁹ in absolute value, and every
//! quantity that must be positive is at least [`MIN_POSITIVE`] = 10⁻⁹. That
//! leaves eighteen orders of magnitude for a scenario (a 0.1 mm look-ahead on a
//! 1000 km map in millimetres fits) and keeps every product the control law
//! forms (a gain times a distance, a speed times Δt, a squared distance, a
//! turn rate `u/b`) far inside the range of `f64` and `f32`, so no overflow or
//! underflow can turn a command, a task output or a metric into NaN or ∞.
//!
//! # Example
//! ```
//! use nsb_core::limits::{Bound, MAX_MAGNITUDE};
//! assert!(Bound::Magnitude.holds(-MAX_MAGNITUDE));
//! assert!(!Bound::Magnitude.holds(1.7e308));
//! assert_eq!(Bound::Positive.to_string(), "[1e-9, 1e9]");
//! ```

use core::fmt;

use nalgebra::SVector;

use crate::error::{Error, Param};
use crate::real::{Real, lit, to_f64};

/// The largest magnitude of any coordinate, length, speed, gain or time.
pub const MAX_MAGNITUDE: f64 = 1e9;

/// The smallest value of a quantity that must be positive.
pub const MIN_POSITIVE: f64 = 1e-9;

/// The allowed values of a [`Param`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Bound {
    /// `[−MAX_MAGNITUDE, MAX_MAGNITUDE]`: coordinates, velocities, angles of heading.
    Magnitude,
    /// `[MIN_POSITIVE, MAX_MAGNITUDE]`: lengths, speeds, gains, times.
    Positive,
    /// `[0, MAX_MAGNITUDE]`: radii, weights, dead-bands.
    NonNegative,
    /// `(0, π/2]` rad: a cone's half-angle.
    Angle,
    /// A whole number of steps, `[1, MAX_MAGNITUDE]`.
    Count,
}

impl Bound {
    /// Whether `x` is allowed.
    pub fn holds(self, x: f64) -> bool {
        let within = x.abs() <= MAX_MAGNITUDE;
        match self {
            Bound::Magnitude => within,
            Bound::Positive => within && x >= MIN_POSITIVE,
            Bound::NonNegative => within && x >= 0.0,
            // π/2 rounded to f32 (a hair above π/2), so that `f32`'s π/2 is allowed too.
            Bound::Angle => x > 0.0 && x <= core::f32::consts::FRAC_PI_2 as f64,
            Bound::Count => within && x >= 1.0,
        }
    }
}

impl fmt::Display for Bound {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Bound::Magnitude => write!(f, "[-{MAX_MAGNITUDE:e}, {MAX_MAGNITUDE:e}]"),
            Bound::Positive => write!(f, "[{MIN_POSITIVE:e}, {MAX_MAGNITUDE:e}]"),
            Bound::NonNegative => write!(f, "[0, {MAX_MAGNITUDE:e}]"),
            Bound::Angle => f.write_str("(0, π/2] rad"),
            Bound::Count => write!(f, "[1, {MAX_MAGNITUDE:e}] steps"),
        }
    }
}

/// Checks `x` against the bound of `param`: the one validation every
/// constructor and front end uses.
///
/// # Example
/// ```
/// use nsb_core::{Error, Param, limits::check};
/// assert_eq!(check(8.0_f64, Param::Desired), Ok(8.0));
/// assert_eq!(check(f64::NAN, Param::Desired), Err(Error::NotFinite(Param::Desired)));
/// assert_eq!(
///     check(-1.0_f64, Param::Desired),
///     Err(Error::OutOfRange { param: Param::Desired, value: -1.0 })
/// );
/// ```
pub fn check<T: Real>(x: T, param: Param) -> Result<T, Error> {
    if !x.is_finite() {
        return Err(Error::NotFinite(param));
    }
    let value = to_f64(x);
    if param.bound().holds(value) {
        Ok(x)
    } else {
        Err(Error::OutOfRange { param, value })
    }
}

/// Checks every coordinate of `v` against the bound of `param`.
pub fn check_vector<T: Real, const N: usize>(
    v: SVector<T, N>,
    param: Param,
) -> Result<SVector<T, N>, Error> {
    for x in v.iter() {
        check(*x, param)?;
    }
    Ok(v)
}

/// Whether every coordinate of `p` is a configuration the controller accepts:
/// finite and within `±MAX_MAGNITUDE`. One comparison per coordinate, so the
/// control step can afford it.
#[inline]
pub fn in_range<T: Real, const N: usize>(p: &SVector<T, N>) -> bool {
    let max = lit::<T>(MAX_MAGNITUDE);
    // `x.abs() <= max` is false for NaN, so this also refuses NaN and ±∞.
    p.iter().all(|x| x.abs() <= max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_take_their_ends_and_refuse_beyond() {
        assert!(Bound::Positive.holds(MIN_POSITIVE));
        assert!(Bound::Positive.holds(MAX_MAGNITUDE));
        assert!(!Bound::Positive.holds(MIN_POSITIVE / 2.0));
        assert!(!Bound::Positive.holds(MAX_MAGNITUDE * 1.5));
        assert!(Bound::NonNegative.holds(0.0));
        assert!(!Bound::NonNegative.holds(-1.0));
        assert!(Bound::Angle.holds(core::f64::consts::FRAC_PI_2));
        assert!(!Bound::Angle.holds(0.0));
        assert!(!Bound::Angle.holds(1.6));
        assert!(Bound::Count.holds(1.0));
        assert!(!Bound::Count.holds(0.0));
        assert!(!Bound::Magnitude.holds(f64::NAN));
    }

    #[test]
    fn in_range_refuses_non_finite_and_huge() {
        use nalgebra::Vector2;
        assert!(in_range(&Vector2::new(1e9_f64, -1e9)));
        assert!(!in_range(&Vector2::new(1.1e9_f64, 0.0)));
        assert!(!in_range(&Vector2::new(f64::NAN, 0.0)));
        assert!(!in_range(&Vector2::new(0.0, f32::INFINITY)));
    }
}
