//! Motor Schema Control (Arkin, fig. 2): cooperative linear combination.

use nalgebra::SVector;

use crate::coordination::Tuning;
use crate::real::Real;
use crate::task::TaskOutput;

/// Adds the task's weighted, activation-scaled velocity to the sum of the
/// tasks below: `Σ wᵢ aᵢ vᵢ`. Nothing is projected, so a lower task can push
/// against a higher one (the robot enters the forbidden zone, fig. 6).
///
/// # Example
/// ```
/// use nsb_core::prelude::*;
/// use nsb_core::coordination::msc;
/// use nsb_core::nalgebra::Vector2;
/// let mut out = TaskOutput::<f64, 2>::inactive();
/// out.activation = 1.0;
/// out.velocity = Vector2::new(1.0, 0.0);
/// let w = Tuning::new(2.0, 0.0).unwrap();
/// assert_eq!(msc::blend(&out, &w, Vector2::new(0.0, 1.0)), Vector2::new(2.0, 1.0));
/// ```
#[inline]
pub fn blend<T: Real, const N: usize>(
    out: &TaskOutput<T, N>,
    tuning: &Tuning<T>,
    below: SVector<T, N>,
) -> SVector<T, N> {
    if out.is_active() {
        below + out.velocity * (out.activation * tuning.weight())
    } else {
        below
    }
}
