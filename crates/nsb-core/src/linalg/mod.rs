//! Allocation-free linear algebra for task Jacobians: pseudo-inverses (eq. 3),
//! null-space projectors (eq. 9) and norm saturation.
//!
//! Every matrix is a fixed-size nalgebra type. A [`Jacobian`] is stored by
//! its structure (one row, a few rows, the identity, a team's barycenter or
//! formation), so that applying a projector costs what the task uses.

mod basis;
pub(crate) mod jacobian;

pub use jacobian::{Jacobian, MAX_ROWS};

use nalgebra::SVector;

use crate::real::{Real, norm, sqrt, tolerance};

/// The unit tangent `t̂ ⟂ r̂` obtained by turning `r̂` a quarter turn
/// counter-clockwise in the plane of the first two coordinates, or `None`
/// when `N < 2` or `r̂` has no component in that plane.
///
/// # Example
/// ```
/// use nsb_core::linalg::planar_tangent;
/// use nsb_core::nalgebra::Vector2;
/// assert_eq!(planar_tangent(&Vector2::new(1.0, 0.0)), Some(Vector2::new(0.0, 1.0)));
/// ```
pub fn planar_tangent<T: Real, const N: usize>(r_hat: &SVector<T, N>) -> Option<SVector<T, N>> {
    if N < 2 {
        return None;
    }
    let mut t = SVector::<T, N>::zeros();
    t[0] = -r_hat[1];
    t[1] = r_hat[0];
    if is_unit(t.norm_squared()) {
        return Some(t);
    }
    let length = norm(&t);
    (length > tolerance::<T>()).then(|| t / length)
}

/// Whether the correctly rounded `√n2` (IEEE 754's `sqrt`, which [`sqrt`]
/// is on every target) is exactly 1: for `n2 ∈ [1, 1 + ε]` and no other
/// value (`√(1 + ε)` lies just below the midpoint `1 + ε/2`; the largest
/// value below 1 has a root below 1). A vector `v` divided by its own norm
/// (an obstacle's r̂ = offset/‖offset‖) has such a squared norm about 70 %
/// of the time, and then `v / ‖v‖ = v` bit for bit: callers skip the square
/// root and the division, the longest latencies of a projector, without
/// changing one bit of the result.
#[inline(always)]
pub(crate) fn is_unit<T: Real>(n2: T) -> bool {
    n2 >= T::one() && n2 <= T::one() + T::default_epsilon()
}

/// Scales `v` down to norm `max` if it is longer; shorter vectors pass unchanged.
///
/// This is the velocity saturation of the paper's section IV (5 cm/s), which
/// keeps the direction of `v`. A non-positive `max` gives the zero vector.
/// Squared norms are compared, so the limit is exact for `max` above
/// `√T::MIN_POSITIVE` (≈1.5e-154 for `f64`, 1.1e-19 for `f32`); a `v` whose
/// squared norm overflows is scaled with the overflow-free [`norm`].
///
/// # Example
/// ```
/// use nsb_core::linalg::saturate;
/// use nsb_core::nalgebra::Vector2;
/// let v = saturate(Vector2::new(30.0, 40.0), 5.0);
/// assert!((v - Vector2::new(3.0, 4.0)).norm() < 1e-12);
/// ```
pub fn saturate<T: Real, const N: usize>(v: SVector<T, N>, max: T) -> SVector<T, N> {
    if max <= T::zero() {
        return SVector::zeros();
    }
    let n2 = v.norm_squared();
    if !n2.is_finite() {
        // ‖v‖² overflowed (huge entries): scale by the overflow-free norm, so the
        // direction is kept instead of collapsing to `v · (max/∞) = 0`.
        let length = norm(&v);
        if length > max { v * (max / length) } else { v }
    } else if n2 > max * max {
        v * (max / sqrt(n2))
    } else {
        v
    }
}

/// [`saturate`], bit for bit, without a branch on whether `v` is over the
/// limit: the square root and the division are taken every time, and a `v`
/// within the limit is multiplied by exactly 1 (which leaves every entry as
/// it is). For batches of scattered rows (a velocity field), about a third
/// of which are over the limit (32 % of the paper's, BENCHMARKS.md): there
/// the branch is mispredicted often enough to cost more than the square
/// root; for one robot stepping along its path it is predicted and
/// [`saturate`] is faster.
#[inline(always)]
pub(crate) fn saturate_unpredictable<T: Real, const N: usize>(
    v: SVector<T, N>,
    max: T,
) -> SVector<T, N> {
    let n2 = v.norm_squared();
    if max <= T::zero() || !n2.is_finite() {
        return saturate(v, max);
    }
    let scale = max / sqrt(n2);
    v * if n2 > max * max { scale } else { T::one() }
}

/// Scales the team command `v = [v₁; …; vₙ]` by one factor so that no
/// robot's `‖vᵢ‖` exceeds `max` (see
/// [`Controller::with_robot_speed_limit`](crate::Controller::with_robot_speed_limit)).
///
/// # Example
/// ```
/// use nsb_core::linalg::saturate_robots;
/// use nsb_core::nalgebra::Vector4;
/// let v = saturate_robots(Vector4::new(3.0, 4.0, 1.0, 0.0), 1.0);
/// assert!((v - Vector4::new(0.6, 0.8, 0.2, 0.0)).norm() < 1e-12);
/// ```
pub fn saturate_robots<T: Real, const N: usize>(v: SVector<T, N>, max: T) -> SVector<T, N> {
    let fastest = v
        .as_slice()
        .chunks_exact(2)
        .map(|b| norm(&nalgebra::Vector2::new(b[0], b[1])))
        .fold(T::zero(), |m, s| m.max(s));
    if fastest > max {
        v * (max / fastest)
    } else {
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, SMatrix, Vector2};

    /// Entries whose squares overflow: the norm and the saturation keep the
    /// direction (before, `‖v‖² = ∞` made `saturate` return the zero vector and
    /// an obstacle's r̂ = offset/∞ = 0, hence 0·∞ = NaN in its velocity).
    #[test]
    fn huge_vectors_keep_their_direction() {
        let v = Vector2::new(3e200_f64, -4e200);
        assert!((norm(&v) / 5e200 - 1.0).abs() < 1e-15);
        let s = saturate(v, 5.0);
        assert!((s - Vector2::new(3.0, -4.0)).norm() < 1e-12, "{s}");
        let v32 = Vector2::new(3e30_f32, 4e30);
        assert!((saturate(v32, 5.0) - Vector2::new(3.0, 4.0)).norm() < 1e-5);
        // An infinite entry has an infinite norm, a NaN entry a NaN one.
        assert_eq!(norm(&Vector2::new(f64::INFINITY, 1.0)), f64::INFINITY);
        assert!(norm(&Vector2::new(f64::NAN, 1.0)).is_nan());
        // A limit whose square overflows still passes shorter vectors unchanged.
        assert_eq!(
            saturate(Vector2::new(1e100, 0.0), 1e300),
            Vector2::new(1e100, 0.0)
        );
    }

    /// The batch's saturation is `saturate` bit for bit: below, at and above
    /// the limit (`‖v‖² = max²` exactly, and the ulps around it), zeros of
    /// either sign, huge and non-finite entries, a non-positive limit.
    #[test]
    fn saturate_unpredictable_is_saturate() {
        let same = |v: Vector2<f64>, max: f64| {
            let (a, b) = (saturate(v, max), saturate_unpredictable(v, max));
            let bits = |x: Vector2<f64>| [x.x.to_bits(), x.y.to_bits()];
            assert_eq!(bits(a), bits(b), "{v:?} {max}");
        };
        for k in 0..4000 {
            let a = f64::from(k) * 0.6180339887;
            let r = f64::from(k % 97) * 0.1;
            same(Vector2::new(r * a.cos(), r * a.sin()), 5.0);
            same(
                Vector2::new(r * a.cos(), r * a.sin()) * 1e-3,
                2e-3_f64.sqrt(),
            );
        }
        let three_four = Vector2::new(3.0, 4.0);
        for s in (5.0_f64.to_bits() - 4..=5.0_f64.to_bits() + 4).map(f64::from_bits) {
            same(three_four, s);
            same(three_four * (s / 5.0), 5.0);
        }
        for v in [
            Vector2::new(0.0, -0.0),
            Vector2::new(-0.0, 0.0),
            Vector2::new(3e200, -4e200),
            Vector2::new(f64::INFINITY, 1.0),
            Vector2::new(f64::NAN, 1.0),
        ] {
            same(v, 5.0);
            same(v, 0.0);
            same(v, -1.0);
        }
        assert_eq!(
            saturate_unpredictable(Vector2::new(3.0_f32, 4.0), 2.5),
            Vector2::new(1.5, 2.0)
        );
    }

    /// `is_unit` is exactly "the square root is 1", in both precisions: the
    /// values around its ends, and vectors normalised by their norm.
    #[test]
    fn is_unit_is_where_the_root_is_one() {
        let one = 1.0_f64.to_bits();
        for x in (one - 8..=one + 8).map(f64::from_bits) {
            assert_eq!(is_unit(x), sqrt(x) == 1.0, "{x:e}");
        }
        let one = 1.0_f32.to_bits();
        for x in (one - 8..=one + 8).map(f32::from_bits) {
            assert_eq!(is_unit(x), sqrt(x) == 1.0, "{x:e}");
        }
        assert!(is_unit(1.0_f64 + f64::EPSILON) && !is_unit(1.0_f64 + 2.0 * f64::EPSILON));
        assert!(!is_unit(1.0_f32 - f32::EPSILON / 2.0) && is_unit(1.0_f32 + f32::EPSILON));
        // Normalised vectors: the fast path and the division agree bit for bit.
        let mut hits = 0;
        for k in 0..2000 {
            let a = f64::from(k) * 0.7318;
            let v = Vector2::new(a.cos() * (1.0 + f64::from(k)), a.sin() * 3.1);
            let r = v / norm(&v);
            let n2 = r.norm_squared();
            assert_eq!(is_unit(n2), sqrt(n2) == 1.0);
            if is_unit(n2) {
                hits += 1;
                assert_eq!(r / sqrt(n2), r);
            }
        }
        assert!(hits > 1000, "{hits}");
    }

    /// `restricted_row_space_projector(I)` is `row_space_projector`, and with a
    /// projector it spans exactly the restricted rows.
    #[test]
    fn restricted_projector() {
        let j = Jacobian::<f64, 2>::from_row(Vector2::new(1.0, 1.0));
        let identity = SMatrix::<f64, 2, 2>::identity();
        assert!(
            (j.restricted_row_space_projector(&identity) - j.row_space_projector()).norm() < 1e-15
        );
        let n = Jacobian::from_row(Vector2::new(1.0, 0.0)).null_space_projector();
        let p = j.restricted_row_space_projector(&n);
        assert!((p - Matrix2::new(0.0, 0.0, 0.0, 1.0)).norm() < 1e-15, "{p}");
    }
}
