//! On the target itself: nsb-core's square root (the FPU's `vsqrt.f32` with
//! the `hw-sqrt` feature) gives the same bits as libm's software `sqrtf`.
//!
//! Both are IEEE-754 square roots, correctly rounded, so they must agree on
//! every input; this checks a stride through all 2³¹ non-negative bit patterns
//! (normals, subnormals, zero, infinity) plus the special values. NaN inputs
//! and negative numbers give NaN on both sides (payloads may differ).

/// Bit patterns skipped between two checked inputs: 2³¹ / 1021 ≈ 2.1 million checks.
const STRIDE: u32 = 1021;

/// Checks `nsb_core::real::sqrt` against `libm::sqrtf`; returns how many
/// inputs were compared, or the first input on which they differ.
pub fn check() -> Result<u32, f32> {
    let specials = [
        0.0,
        -0.0,
        f32::INFINITY,
        f32::MIN_POSITIVE,
        f32::MAX,
        1.0,
        2.0,
        -1.0,
    ];
    let mut n = 0;
    let mut compare = |x: f32| {
        n += 1;
        let hw = nsb_core::real::sqrt(x);
        let sw = libm::sqrtf(x);
        if hw.to_bits() == sw.to_bits() || (hw.is_nan() && sw.is_nan()) {
            Ok(())
        } else {
            Err(x)
        }
    };
    for x in specials {
        compare(x)?;
    }
    let mut bits = 0u32;
    while bits < 0x7f80_0000 {
        compare(f32::from_bits(bits))?;
        bits += STRIDE;
    }
    Ok(n)
}
