//! A rigid formation: each robot at its offset from the barycenter.

use nalgebra::{SVector, Vector2};

use crate::error::{Error, Param};
use crate::limits::{check, check_vector};
use crate::linalg::Jacobian;
use crate::linalg::jacobian::spread_means;
use crate::real::{Real, norm};
use crate::task::team::{block, robots, set_block};
use crate::task::{Context, Measure, Task, TaskOutput};

/// Keep a shape: `σ_f = [p₁ − p_b; …; pₙ − p_b]` towards offsets `sᵢ`
/// (optionally rotated by an angle, e.g. with the direction of travel),
/// `J_f = (Iₙ − 11ᵀ/n) ⊗ I₂`.
///
/// `J_f` is a symmetric projector, so `J_f† = J_f`, and both `σ_f` and the
/// offsets have zero mean, so eq. (6) is `v_f = λ (s − σ_f)`. The offsets
/// are stored relative to their own mean: offsets with a non-zero mean
/// would ask the formation task to move the barycenter, which is the
/// barycenter task's job (and `J_f` could not do it anyway).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Formation<T: Real, const N: usize> {
    offsets: SVector<T, N>,
    rotation: T,
    gain: T,
}

impl<T: Real, const N: usize> Formation<T, N> {
    /// The shape `offsets = [s₁; …; sₙ]` (re-centred on their mean) with CLIK gain `λ`.
    pub fn new(offsets: SVector<T, N>, gain: T) -> Result<Self, Error> {
        robots::<N>()?;
        let offsets = check_vector(offsets, Param::Position)?;
        Ok(Self {
            offsets: offsets - spread_means(&offsets),
            rotation: T::zero(),
            gain: check(gain, Param::Gain)?,
        })
    }

    /// Rotates the shape by `angle` (rad) about the barycenter.
    pub fn set_rotation(&mut self, angle: T) -> Result<(), Error> {
        self.rotation = check(angle, Param::Heading)?;
        Ok(())
    }

    /// The shape's rotation, rad.
    pub fn rotation(&self) -> T {
        self.rotation
    }

    /// The offsets as given, less their mean (before the rotation).
    pub fn offsets(&self) -> SVector<T, N> {
        self.offsets
    }

    /// The desired `σ_f,d`: the offsets rotated by [`Formation::rotation`].
    pub fn desired(&self) -> SVector<T, N> {
        if self.rotation == T::zero() {
            return self.offsets;
        }
        let (s, c) = self.rotation.sin_cos();
        let mut out = SVector::zeros();
        for i in 0..N / 2 {
            let o = block(&self.offsets, i);
            set_block(
                &mut out,
                i,
                &Vector2::new(c * o.x - s * o.y, s * o.x + c * o.y),
            );
        }
        out
    }

    /// The gain λ.
    pub fn gain(&self) -> T {
        self.gain
    }
}

impl<T: Real, const N: usize> Task<T, N> for Formation<T, N> {
    fn evaluate(&mut self, ctx: &Context<T, N>) -> TaskOutput<T, N> {
        let sigma = ctx.position - spread_means(&ctx.position);
        let error = self.desired() - sigma;
        TaskOutput {
            velocity: error * self.gain,
            // `N` was checked to be even when the task was built.
            jacobian: Jacobian::formation().unwrap_or_else(Jacobian::identity),
            activation: T::one(),
            measure: Measure::Error(norm(&error)),
        }
    }

    fn is_memoryless(&self) -> bool {
        true
    }
}
