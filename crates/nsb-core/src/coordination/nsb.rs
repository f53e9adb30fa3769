//! Null-Space-based Behavioural control, eq. (8)–(10), and its strict variant.
//!
//! **Nested** (eq. 8): `v = v1 + N1 (v2 + N2 (v3 + …))` with `Ni = I − Ji†Ji`
//! (eq. 9). Task 1 is never disturbed (`J1 v = J1 v1`), but task 3 can disturb
//! task 2, because `J2 N1 N2 ≠ 0` in general.
//!
//! **Strict** (augmented projector): `v = v1 + N̄1 v2 + N̄2 v3 + …` where `N̄k`
//! projects onto the null space of *all* of `J1 … Jk` stacked. Then every
//! level k is unaffected by all tasks below it:
//! `Jk v = Jk (v1 + N̄1 v2 + … + N̄k−1 vk)`. Both forms coincide for two tasks.
//!
//! An inactive task contributes no velocity and projects nothing (`N = I`);
//! a partly active one (level `a` in (0, 1)) contributes `a vi` and the
//! blended projector `I − a Ji†Ji`.

use nalgebra::{SMatrix, SVector};

use crate::real::Real;
use crate::task::TaskOutput;

/// One level of eq. (8): `a v + (I − a J†J) below`.
///
/// Applied from the lowest priority up, this is the nested NSB of eq. (8)/(10).
///
/// # Example
/// ```
/// use nsb_core::prelude::*;
/// use nsb_core::coordination::nsb;
/// use nsb_core::nalgebra::Vector2;
/// // Avoidance along x is active; the goal velocity's x part is removed (eq. 15).
/// let mut avoid = TaskOutput::<f64, 2>::inactive();
/// avoid.activation = 1.0;
/// avoid.jacobian = Jacobian::from_row(Vector2::new(1.0, 0.0));
/// avoid.velocity = Vector2::new(0.5, 0.0);
/// let v = nsb::nested(&avoid, Vector2::new(-3.0, 4.0));
/// assert_eq!(v, Vector2::new(0.5, 4.0));
/// ```
#[inline]
pub fn nested<T: Real, const N: usize>(
    out: &TaskOutput<T, N>,
    below: SVector<T, N>,
) -> SVector<T, N> {
    if !out.is_active() {
        return below;
    }
    let a = out.activation;
    // Nothing below to project (the lowest task, e.g. go-to-goal): `N·0 = 0`,
    // so skip building the projector, the costliest part of a level.
    if below.iter().all(|x| *x == T::zero()) {
        return out.velocity * a + below;
    }
    let projected = below - out.jacobian.row_space_projector() * below * a;
    out.velocity * a + projected
}

/// The strict (augmented-projector) NSB over tasks in priority order, highest first.
///
/// The augmented projector is built recursively without stacking Jacobians:
/// `N̄k = N̄k−1 − a (Jk N̄k−1)†(Jk N̄k−1)`, which is exact because the row space
/// of `Jk N̄k−1` lies in the range of the symmetric projector `N̄k−1`. A row of
/// `Jk` shorter than `√ε‖Jk,i‖` once restricted counts as dependent on the
/// higher tasks, so levels hold to that relative tolerance.
///
/// # Example
/// ```
/// use nsb_core::prelude::*;
/// use nsb_core::coordination::nsb;
/// use nsb_core::nalgebra::{Vector3};
/// let task = |row: Vector3<f64>, v: Vector3<f64>| TaskOutput {
///     velocity: v, jacobian: Jacobian::from_row(row), activation: 1.0, measure: Measure::None,
/// };
/// let tasks = [
///     task(Vector3::new(1.0, 0.0, 0.0), Vector3::new(1.0, 0.0, 0.0)),
///     task(Vector3::new(1.0, 1.0, 0.0), Vector3::new(0.0, 1.0, 0.0)),
///     task(Vector3::new(0.0, 1.0, 1.0), Vector3::new(0.0, 0.0, 5.0)),
/// ];
/// let v = nsb::strict(tasks.iter());
/// // Levels 1 and 2 see exactly what they would see without task 3.
/// let v12 = nsb::strict(tasks[..2].iter());
/// assert!((tasks[1].jacobian.apply(&v) - tasks[1].jacobian.apply(&v12)).norm() < 1e-12);
/// ```
pub fn strict<'a, T: Real, const N: usize>(
    outputs: impl IntoIterator<Item = &'a TaskOutput<T, N>>,
) -> SVector<T, N> {
    let mut projector = SMatrix::<T, N, N>::identity();
    let mut v = SVector::<T, N>::zeros();
    let mut active = outputs.into_iter().filter(|o| o.is_active()).peekable();
    while let Some(out) = active.next() {
        let a = out.activation;
        v += projector * out.velocity * a;
        // The last active task's projector would project nothing: don't build it.
        if active.peek().is_none() {
            break;
        }
        projector -= out.jacobian.restricted_row_space_projector(&projector) * a;
    }
    v
}
