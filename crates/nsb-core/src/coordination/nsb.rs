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
#[inline(always)]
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
    out.velocity * a + out.jacobian.project_out(&below, a)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::Jacobian;
    use crate::task::Measure;
    use nalgebra::Vector2;

    fn task(row: Vector2<f64>, velocity: Vector2<f64>) -> TaskOutput<f64, 2> {
        TaskOutput {
            velocity,
            jacobian: Jacobian::from_row(row),
            activation: 1.0,
            measure: Measure::None,
        }
    }

    /// Regression (found by `tests/properties.rs`): two obstacle rows 1e-7 rad
    /// apart above a large goal velocity. Restricting the second row leaves a
    /// vector of length 1e-7 whose rounding error, relative to it, is 1e-9; built
    /// from it, the augmented projector leaked ~1e-9 of the goal velocity into
    /// task 1 (J1 v − J1 v1 ≈ 1e-7 here). With the second restriction it is rounding.
    #[test]
    fn strict_keeps_the_top_task_with_nearly_parallel_rows() {
        let r1 = Vector2::new(0.6, 0.8);
        let (s, c) = 1e-7_f64.sin_cos();
        let r2 = Vector2::new(c * r1.x - s * r1.y, s * r1.x + c * r1.y);
        let tasks = [
            task(r1, r1 * 0.3),
            task(r2, r2 * -0.2),
            TaskOutput {
                velocity: Vector2::new(100.0, -100.0),
                jacobian: Jacobian::identity(),
                activation: 1.0,
                measure: Measure::None,
            },
        ];
        let v = strict(tasks.iter());
        assert!(
            (r1.dot(&v) - 0.3).abs() < 1e-13,
            "J1 v − J1 v1 = {}",
            r1.dot(&v) - 0.3
        );
        // And the nested form holds level 1 as well.
        let nested_v = tasks
            .iter()
            .rev()
            .fold(Vector2::zeros(), |below, t| nested(t, below));
        assert!((r1.dot(&nested_v) - 0.3).abs() < 1e-13);
    }

    /// A row that is a huge multiple of a higher one is dependent on it, whatever
    /// its scale: the rank threshold is relative to the unrestricted row, so the
    /// rounding left of it does not take a degree of freedom from the tasks below.
    #[test]
    fn strict_treats_a_scaled_copy_as_dependent() {
        let r = Vector2::new(0.6, 0.8);
        let tasks = [
            task(r, r),
            task(r * 1e12, Vector2::zeros()),
            TaskOutput {
                velocity: Vector2::new(-0.8, 0.6) * 2.0,
                jacobian: Jacobian::identity(),
                activation: 1.0,
                measure: Measure::None,
            },
        ];
        let v = strict(tasks.iter());
        // The goal's tangential 2 cm/s survives in full.
        assert!(
            (v - (r + Vector2::new(-0.8, 0.6) * 2.0)).norm() < 1e-9,
            "{v}"
        );
    }
}
