//! The scalar type the whole crate is generic over.

use nalgebra::RealField;

/// A real scalar usable by nsb: `f32` (Cortex-M4F) and `f64` share one implementation.
///
/// This is a shorthand for nalgebra's [`RealField`] plus [`Copy`]; it is implemented
/// for every type that has both, so there is nothing to implement by hand.
///
/// # Example
/// ```
/// use nsb_core::Real;
/// fn half<T: Real>(x: T) -> T { x * nsb_core::real::lit(0.5) }
/// assert_eq!(half(3.0_f32), 1.5);
/// assert_eq!(half(3.0_f64), 1.5);
/// ```
pub trait Real: RealField + Copy {}

impl<T: RealField + Copy> Real for T {}

/// Converts an `f64` literal to `T` (exact for `f64`, rounded to nearest for `f32`).
#[inline(always)]
pub fn lit<T: Real>(x: f64) -> T {
    nalgebra::convert(x)
}

/// The tolerance below which a vector or a Jacobian row is treated as zero:
/// the square root of the type's machine epsilon (≈1.5e-8 for `f64`, ≈3.5e-4 for `f32`).
#[inline(always)]
pub fn tolerance<T: Real>() -> T {
    T::default_epsilon().sqrt()
}

/// Converts `x` to `f64` (exact for `f32` and `f64`), for error messages and reports.
#[inline]
pub fn to_f64<T: Real>(x: T) -> f64 {
    nalgebra::try_convert::<T, f64>(x).unwrap_or(f64::NAN)
}
