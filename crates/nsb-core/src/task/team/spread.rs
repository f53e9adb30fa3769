//! The team's spread (variance) about its barycenter.

use nalgebra::SVector;

use crate::error::{Error, Param};
use crate::limits::check;
use crate::linalg::Jacobian;
use crate::linalg::jacobian::spread_means;
use crate::real::{Real, lit};
use crate::task::team::robots;
use crate::task::{Context, Measure, Task, TaskOutput};

/// Keep the team's spread: `σ_v = (1/n) Σ ‖pᵢ − p_b‖²` at `σ_v,d`,
/// `J_v = (2/n)[(p₁ − p_b)ᵀ … (pₙ − p_b)ᵀ]` (one row; the `p_b` terms of the
/// derivative cancel because `Σ (pᵢ − p_b) = 0`).
///
/// Where every robot is at the barycenter `J_v = 0`: the task is singular
/// and proposes nothing (its projector is then `I`).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Spread<T: Real, const N: usize> {
    desired: T,
    gain: T,
}

impl<T: Real, const N: usize> Spread<T, N> {
    /// The spread to `desired` (a squared length, `≥ 0`) with CLIK gain `λ`.
    pub fn new(desired: T, gain: T) -> Result<Self, Error> {
        robots::<N>()?;
        Ok(Self {
            desired: check(desired, Param::Spread)?,
            gain: check(gain, Param::Gain)?,
        })
    }

    /// The desired spread `σ_v,d`.
    pub fn desired(&self) -> T {
        self.desired
    }

    /// The gain λ.
    pub fn gain(&self) -> T {
        self.gain
    }
}

/// `σ_v` and `J_v` at `p`.
pub(crate) fn spread<T: Real, const N: usize>(p: &SVector<T, N>) -> (T, SVector<T, N>) {
    let relative = p - spread_means(p);
    let n = lit::<T>((N / 2) as f64);
    (relative.norm_squared() / n, relative * (lit::<T>(2.0) / n))
}

impl<T: Real, const N: usize> Task<T, N> for Spread<T, N> {
    fn evaluate(&mut self, ctx: &Context<T, N>) -> TaskOutput<T, N> {
        let (sigma, row) = spread(&ctx.position);
        let jacobian = Jacobian::from_row(row);
        let error = self.desired - sigma;
        let mut y = SVector::zeros();
        y[0] = self.gain * error;
        TaskOutput {
            velocity: jacobian.pseudo_inverse_apply(&y, T::zero()),
            jacobian,
            activation: T::one(),
            measure: Measure::Error(error.abs()),
        }
    }

    fn is_memoryless(&self) -> bool {
        true
    }
}
