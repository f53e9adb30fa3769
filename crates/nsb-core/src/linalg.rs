//! Allocation-free linear algebra for task Jacobians: pseudo-inverses (eq. 3),
//! null-space projectors (eq. 9) and norm saturation.
//!
//! Every matrix is a fixed-size nalgebra type. A task Jacobian `J ∈ R^{m×N}` is
//! stored as an `N×N` matrix whose first `m` rows are used ([`Jacobian`]): the
//! unused rows are zero, which changes neither `J†J` nor `JᵀJ`.

use nalgebra::{SMatrix, SVector};

use crate::real::{Real, norm, sqrt, tolerance};

/// A task Jacobian `J ∈ R^{m×N}` (eq. 2) with `1 ≤ m ≤ N` rows.
///
/// Rows beyond `m` are kept at zero by construction, so the type cannot hold a
/// Jacobian wider than the configuration or with stray entries in unused rows.
///
/// # Example
/// ```
/// use nsb_core::linalg::Jacobian;
/// use nsb_core::nalgebra::Vector2;
/// // Eq. (12): the obstacle task's Jacobian is the unit row r̂ᵀ.
/// let j = Jacobian::<f64, 2>::from_row(Vector2::new(0.6, 0.8));
/// assert_eq!(j.dim(), 1);
/// assert!((j.apply(&Vector2::new(1.0, 1.0))[0] - 1.4).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Jacobian<T: Real, const N: usize> {
    rows: SMatrix<T, N, N>,
    dim: usize,
}

impl<T: Real, const N: usize> Jacobian<T, N> {
    /// A one-row Jacobian `J = aᵀ` (a scalar task such as eq. 12).
    pub fn from_row(a: SVector<T, N>) -> Self {
        let mut rows = SMatrix::<T, N, N>::zeros();
        rows.set_row(0, &a.transpose());
        Self { rows, dim: 1 }
    }

    /// The identity Jacobian `J = I` of a task whose value is the configuration itself (eq. 21).
    pub fn identity() -> Self {
        Self {
            rows: SMatrix::identity(),
            dim: N,
        }
    }

    /// A Jacobian from its rows, or `None` if there are none or more than `N`.
    pub fn from_rows(rows: &[SVector<T, N>]) -> Option<Self> {
        if rows.is_empty() || rows.len() > N {
            return None;
        }
        let mut m = SMatrix::<T, N, N>::zeros();
        for (i, r) in rows.iter().enumerate() {
            m.set_row(i, &r.transpose());
        }
        Some(Self {
            rows: m,
            dim: rows.len(),
        })
    }

    /// The task dimension `m`.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Row `i` of `J` (zero for `i ≥ m`).
    pub fn row(&self, i: usize) -> SVector<T, N> {
        self.rows.row(i).transpose()
    }

    /// The padded `N×N` matrix: the first `m` rows are `J`, the others zero.
    pub fn padded(&self) -> &SMatrix<T, N, N> {
        &self.rows
    }

    /// Eq. (2): `σ̇ = J v`, padded with zeros beyond `m`.
    pub fn apply(&self, v: &SVector<T, N>) -> SVector<T, N> {
        self.rows * v
    }

    /// The orthogonal projector onto the row space of `J`, i.e. the exact `J†J`.
    ///
    /// Built by modified Gram–Schmidt on the rows with a rank threshold of
    /// `√ε · max(1, ‖row‖)`: a row (or what is left of it once the earlier rows
    /// are removed) shorter than that is dependent and contributes nothing. The
    /// result is therefore symmetric and idempotent to rounding, whatever the
    /// rank, and a zero Jacobian gives the zero projector.
    pub fn row_space_projector(&self) -> SMatrix<T, N, N> {
        self.projector_onto(|row| row)
    }

    /// The orthogonal projector onto the row space of `J N̄`, for an orthogonal
    /// projector `N̄` (the augmented null-space projector of the strict NSB).
    ///
    /// Two details keep strict priority to rounding where the plain
    /// projector of the product `J N̄` loses it:
    /// - each row is restricted again after it is orthogonalised against the
    ///   task's earlier rows: when a row is nearly in the span of the higher
    ///   tasks (or of its own earlier rows), what is left is short and its
    ///   rounding error (relative to `‖Jᵢ‖`, not to its own length) leaks back
    ///   into that span; the second product with `N̄` removes the leak;
    /// - the rank threshold is relative to the unrestricted row `‖Jᵢ‖`, so
    ///   what is left of a dependent row is treated as dependent whatever the
    ///   Jacobian's scale.
    pub(crate) fn restricted_row_space_projector(
        &self,
        projector: &SMatrix<T, N, N>,
    ) -> SMatrix<T, N, N> {
        self.projector_onto(|row| projector * row)
    }

    /// Modified Gram–Schmidt with one re-orthogonalisation pass on the rows
    /// mapped by `restrict` (applied before each pass), thresholded against
    /// each row's original length.
    fn projector_onto(
        &self,
        restrict: impl Fn(SVector<T, N>) -> SVector<T, N>,
    ) -> SMatrix<T, N, N> {
        // One row (every distance task): the loop below with nothing to
        // orthogonalise against, written out so that no empty loop, basis
        // array or second norm of the same row is left in the hot path.
        if self.dim == 1 {
            let original = self.row(0);
            let w = restrict(restrict(original));
            let length = norm(&w);
            let mut p = SMatrix::<T, N, N>::zeros();
            if length > tolerance::<T>() * T::one().max(norm(&original)) {
                let q = w / length;
                p += q * q.transpose();
            }
            return p;
        }
        let mut basis = [SVector::<T, N>::zeros(); N];
        let mut rank = 0;
        for i in 0..self.dim {
            let original = self.row(i);
            let mut w = restrict(original);
            for q in &basis[..rank] {
                w -= q * q.dot(&w);
            }
            // Second pass: restrict and re-orthogonalise again. For nearly dependent
            // rows the first pass cancels most of `w`, and its rounding error (relative
            // to the original row) would otherwise dominate what is left.
            w = restrict(w);
            for q in &basis[..rank] {
                w -= q * q.dot(&w);
            }
            let length = norm(&w);
            if length > tolerance::<T>() * T::one().max(norm(&original)) {
                basis[rank] = w / length;
                rank += 1;
            }
        }
        let mut p = SMatrix::<T, N, N>::zeros();
        for q in &basis[..rank] {
            p += q * q.transpose();
        }
        p
    }

    /// Eq. (9): the null-space projector `N = I − J†J`, from the exact thresholded `J†J`.
    ///
    /// # Example
    /// ```
    /// use nsb_core::linalg::Jacobian;
    /// use nsb_core::nalgebra::{Matrix2, Vector2};
    /// let r = Vector2::new(0.6, 0.8);
    /// let n = Jacobian::<f64, 2>::from_row(r).null_space_projector();
    /// // Eq. (15): N1 = I − r̂ r̂ᵀ.
    /// assert!((n - (Matrix2::identity() - r * r.transpose())).norm() < 1e-12);
    /// ```
    pub fn null_space_projector(&self) -> SMatrix<T, N, N> {
        SMatrix::<T, N, N>::identity() - self.row_space_projector()
    }

    /// Eq. (3): the pseudo-inverse applied to a task-space vector, `J† y`.
    ///
    /// `damping = 0` gives the exact (rank-thresholded) Moore–Penrose solution; a
    /// positive `damping` μ gives the damped least-squares (singularity-robust)
    /// inverse `Jᵀ (J Jᵀ + μ² I)⁻¹ y`, which stays bounded by `‖y‖ / (2μ)` near a
    /// singularity. Only the first `m` entries of `y` are read.
    ///
    /// Implementation: with `P = J†J` from [`Self::row_space_projector`] and
    /// `G = JᵀJ`, the matrix `G + μ²I + (I − P)` is symmetric positive definite
    /// and its inverse maps `Jᵀy` (which lies in the row space) to the
    /// (damped) minimum-norm solution, so one Cholesky solve does both cases.
    /// If the factorisation ever fails the result is the zero vector, never NaN.
    pub fn pseudo_inverse_apply(&self, y: &SVector<T, N>, damping: T) -> SVector<T, N> {
        let mut y_used = *y;
        for i in self.dim..N {
            y_used[i] = T::zero();
        }
        let jt_y = self.rows.transpose() * y_used;
        let p = self.row_space_projector();
        let gram = self.rows.transpose() * self.rows;
        let system =
            gram + SMatrix::<T, N, N>::identity() * (damping * damping) + (SMatrix::identity() - p);
        match system.cholesky() {
            Some(chol) => p * chol.solve(&jt_y),
            None => SVector::zeros(),
        }
    }
}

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
    let length = norm(&t);
    (length > tolerance::<T>()).then(|| t / length)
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

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Vector2};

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
