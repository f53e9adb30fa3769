//! Layered Control System (Brooks' subsumption architecture, fig. 1).

use nalgebra::SVector;

use crate::coordination::Tuning;
use crate::real::Real;
use crate::task::TaskOutput;

/// One level of subsumption: the task's output if it is not null, else what
/// the levels below decided (`below`).
///
/// "Null" means inactive or slower than the task's dead-band. With no
/// dead-band an avoidance task's CLIK output only decays geometrically
/// towards zero as σ1 → d and never becomes null, so the robot would stay on
/// the boundary for ever: the dead-band is LCS's own parameter (NSB and MSC
/// need none). Applied from the lowest priority up, this yields the output of
/// the highest-priority non-null task.
///
/// # Example
/// ```
/// use nsb_core::prelude::*;
/// use nsb_core::coordination::lcs;
/// use nsb_core::nalgebra::Vector2;
/// let mut out = TaskOutput::<f64, 2>::inactive();
/// out.activation = 1.0;
/// out.velocity = Vector2::new(0.1, 0.0);
/// let below = Vector2::new(5.0, 0.0);
/// let band = Tuning::new(1.0, 0.3).unwrap();
/// assert_eq!(lcs::subsume(&out, &band, below), below); // 0.1 < 0.3: null, goal wins
/// assert_eq!(lcs::subsume(&out, &Tuning::default(), below), out.velocity);
/// ```
#[inline]
pub fn subsume<T: Real, const N: usize>(
    out: &TaskOutput<T, N>,
    tuning: &Tuning<T>,
    below: SVector<T, N>,
) -> SVector<T, N> {
    if !out.is_active() {
        return below;
    }
    let v = out.velocity * out.activation;
    let band = tuning.dead_band();
    if v.norm_squared() > band * band && v != SVector::<T, N>::zeros() {
        v
    } else {
        below
    }
}
