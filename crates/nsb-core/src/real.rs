//! The scalar type the whole crate is generic over.

use nalgebra::{RealField, SVector};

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
    // `T`'s own sqrt, not [`sqrt`]: of a constant the compiler folds it (libm's
    // sqrtf is plain Rust), while `hw-sqrt`'s `vsqrt.f32` would run at every call.
    T::default_epsilon().sqrt()
}

/// The square root of `x`, correctly rounded as IEEE 754 requires (used by
/// every norm of eq. 10–13 and by the speed saturation).
///
/// With the `hw-sqrt` feature on a hard-float ARM target (`thumbv7em-none-eabihf`,
/// a Cortex-M4F) an `f32` goes to the FPU's `vsqrt.f32`, one instruction
/// instead of libm's software `sqrtf`; both are correctly rounded, so the
/// result is the same bit for bit. Everywhere else it is `T`'s own `sqrt`
/// (libm without std).
///
/// # Example
/// ```
/// assert_eq!(nsb_core::real::sqrt(2.25_f32), 1.5);
/// assert_eq!(nsb_core::real::sqrt(2.0_f64), 2.0_f64.sqrt());
/// ```
#[inline(always)]
pub fn sqrt<T: Real>(x: T) -> T {
    #[cfg(all(feature = "hw-sqrt", target_arch = "arm", target_abi = "eabihf"))]
    {
        use core::any::Any;
        // `T` is a concrete type after monomorphisation, so this test folds away.
        if let Some(&x) = (&x as &dyn Any).downcast_ref::<f32>() {
            let root = hw::sqrtf(x);
            if let Some(&root) = (&root as &dyn Any).downcast_ref::<T>() {
                return root;
            }
        }
    }
    x.sqrt()
}

/// The Euclidean norm `‖v‖`, through [`sqrt`] (so `hw-sqrt` applies to it);
/// the same bits as nalgebra's `v.norm()`, which is `sqrt(v.norm_squared())` too,
/// whenever `‖v‖²` is finite.
///
/// When `‖v‖²` overflows (entries beyond `√T::MAX`, ≈1.8e19 for `f32` and
/// ≈1.3e154 for `f64`) the norm is computed from `v / max|vᵢ|` instead, so a
/// finite vector always has a finite norm (an infinite one only if the norm
/// itself exceeds `T::MAX`), and `v / ‖v‖` stays a unit vector rather than zero.
///
/// # Example
/// ```
/// use nsb_core::nalgebra::Vector2;
/// assert_eq!(nsb_core::real::norm(&Vector2::new(3.0_f32, 4.0)), 5.0);
/// assert_eq!(nsb_core::real::norm(&Vector2::new(3e30_f32, 4e30)), 5e30);
/// ```
#[inline(always)]
pub fn norm<T: Real, const N: usize>(v: &SVector<T, N>) -> T {
    let n2 = v.norm_squared();
    if n2.is_finite() {
        sqrt(n2)
    } else {
        scaled_norm(v)
    }
}

/// `‖v‖` as `m·‖v/m‖` with `m = max|vᵢ|`: the overflow-free path of [`norm`].
/// A vector with a NaN entry has a NaN norm (`max` would skip the NaN, and a
/// zero norm would make a NaN position look like one at the goal).
#[cold]
fn scaled_norm<T: Real, const N: usize>(v: &SVector<T, N>) -> T {
    // NaN is the one value that compares as unordered with itself.
    if let Some(nan) = v.iter().find(|x| x.partial_cmp(x).is_none()) {
        return *nan;
    }
    let m = v.iter().fold(T::zero(), |m, x| m.max(x.abs()));
    if m.is_finite() && m > T::zero() {
        m * sqrt((v / m).norm_squared())
    } else {
        m
    }
}

/// Converts `x` to `f64` (exact for `f32` and `f64`), for error messages and reports.
#[inline]
pub fn to_f64<T: Real>(x: T) -> f64 {
    nalgebra::try_convert::<T, f64>(x).unwrap_or(f64::NAN)
}

#[cfg(all(feature = "hw-sqrt", target_arch = "arm", target_abi = "eabihf"))]
#[allow(unsafe_code)]
mod hw {
    // `vsqrt.f32` as a two-instruction leaf function: stable Rust cannot name the
    // FPU's `s` registers in inline `asm!` on this target (the `sreg` class wants
    // the unstable `vfp2` feature), but the hard-float ABI passes and returns an
    // `f32` in `s0`, so an assembly function needs no register operands at all.
    core::arch::global_asm!(
        ".section .text.nsb_core_vsqrtf,\"ax\",%progbits",
        ".global nsb_core_vsqrtf",
        ".type nsb_core_vsqrtf,%function",
        // The assembler's FPU for these two lines: FPv4-SP-D16 is the least of the
        // FPUs eabihf cores have (Cortex-M4F), and `vsqrt.f32` encodes the same on all.
        ".fpu fpv4-sp-d16",
        ".thumb_func",
        "nsb_core_vsqrtf:",
        "vsqrt.f32 s0, s0",
        "bx lr",
        ".size nsb_core_vsqrtf, . - nsb_core_vsqrtf",
    );

    unsafe extern "C" {
        fn nsb_core_vsqrtf(x: f32) -> f32;
    }

    /// The FPU's IEEE-754 square root, round to nearest (the FPSCR's reset mode).
    #[inline(always)]
    pub fn sqrtf(x: f32) -> f32 {
        // SAFETY: the function above follows the AAPCS-VFP: it reads `s0`,
        // writes the root to `s0` and returns; it touches no memory. Every
        // eabihf target has the single-precision FPU it runs on.
        unsafe { nsb_core_vsqrtf(x) }
    }
}
