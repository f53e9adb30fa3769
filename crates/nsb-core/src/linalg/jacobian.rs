//! Task Jacobians stored by their structure, so that a step costs what the
//! tasks use: a one-row task (every distance task, eq. 12) is one vector and
//! its projector (eq. 15) is applied as `v − q (q·v)`, never as an `N×N`
//! matrix; the go-to-goal `J = I` (eq. 21) and the team tasks' barycenter and
//! formation Jacobians are not stored at all.

use nalgebra::{SMatrix, SVector};

use crate::linalg::basis::Basis;
use crate::linalg::is_unit;
use crate::real::{Real, lit, norm, tolerance};

/// The most rows of a Jacobian given row by row ([`Jacobian::from_rows`]):
/// a planar pose (x, y, θ) has three. Every task output holds a Jacobian, so
/// this bounds the size of all of them; the structured forms (identity,
/// barycenter, formation) have any number of rows and store none.
pub const MAX_ROWS: usize = 3;

/// A task Jacobian `J ∈ R^{m×N}` (eq. 2), `1 ≤ m ≤ N`.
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
    form: Form<T, N>,
}

/// How a Jacobian is stored. `N = 2n` for the team forms: `n` planar robots,
/// `p = [p₁; …; pₙ]`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
enum Form<T: Real, const N: usize> {
    /// `J = aᵀ`, one row.
    Row(SVector<T, N>),
    /// `2 ≤ m ≤ min(N, MAX_ROWS)` rows; entries beyond `m` are zero.
    Rows {
        rows: [SVector<T, N>; MAX_ROWS],
        dim: usize,
    },
    /// `J = I` (eq. 21).
    Identity,
    /// `J_b = (1/n) [I₂ … I₂]`, the barycenter's (2 rows).
    Barycenter,
    /// `J_f = (Iₙ − 11ᵀ/n) ⊗ I₂`, the rigid formation's (N rows, rank N − 2).
    Formation,
}

impl<T: Real, const N: usize> Jacobian<T, N> {
    /// A one-row Jacobian `J = aᵀ` (a scalar task such as eq. 12).
    pub fn from_row(a: SVector<T, N>) -> Self {
        Self { form: Form::Row(a) }
    }

    /// The identity Jacobian `J = I` of a task whose value is the configuration itself (eq. 21).
    pub fn identity() -> Self {
        Self {
            form: Form::Identity,
        }
    }

    /// A Jacobian from its rows, or `None` if there are none or more than
    /// `N` or [`MAX_ROWS`].
    pub fn from_rows(rows: &[SVector<T, N>]) -> Option<Self> {
        match rows {
            [] => None,
            [a] => Some(Self::from_row(*a)),
            _ if rows.len() > N || rows.len() > MAX_ROWS => None,
            _ => {
                let mut stored = [SVector::zeros(); MAX_ROWS];
                stored[..rows.len()].copy_from_slice(rows);
                Some(Self {
                    form: Form::Rows {
                        rows: stored,
                        dim: rows.len(),
                    },
                })
            }
        }
    }

    /// The barycenter's Jacobian `J_b = (1/n)[I₂ … I₂]` of a team of
    /// `n = N/2` planar robots, or `None` when `N` is odd.
    ///
    /// # Example
    /// ```
    /// use nsb_core::linalg::Jacobian;
    /// use nsb_core::nalgebra::Vector4;
    /// let j = Jacobian::<f64, 4>::barycenter().unwrap();
    /// let v = Vector4::new(1.0, 2.0, 3.0, 4.0); // robot 1 at (1, 2), robot 2 at (3, 4)
    /// assert_eq!(j.apply(&v), Vector4::new(2.0, 3.0, 0.0, 0.0));
    /// ```
    pub fn barycenter() -> Option<Self> {
        (N >= 2 && N.is_multiple_of(2)).then_some(Self {
            form: Form::Barycenter,
        })
    }

    /// The rigid formation's Jacobian `J_f = (Iₙ − 11ᵀ/n) ⊗ I₂` (each robot
    /// relative to the barycenter) of `n = N/2` planar robots, or `None` when
    /// `N` is odd.
    pub fn formation() -> Option<Self> {
        (N >= 2 && N.is_multiple_of(2)).then_some(Self {
            form: Form::Formation,
        })
    }

    /// The task dimension `m`.
    pub fn dim(&self) -> usize {
        match self.form {
            Form::Row(_) => 1,
            Form::Rows { dim, .. } => dim,
            Form::Barycenter => 2,
            Form::Identity | Form::Formation => N,
        }
    }

    /// Row `i` of `J` (zero for `i ≥ m`).
    pub fn row(&self, i: usize) -> SVector<T, N> {
        let mut e = SVector::zeros();
        match &self.form {
            Form::Row(a) if i == 0 => return *a,
            Form::Rows { rows, dim } if i < *dim => return rows[i],
            Form::Identity if i < N => e[i] = T::one(),
            Form::Barycenter if i < 2 => {
                let share = T::one() / robots::<T, N>();
                for k in (i..N).step_by(2) {
                    e[k] = share;
                }
            }
            // Column i of the symmetric J_f: e_i minus the barycenter's share.
            Form::Formation if i < N => {
                let share = T::one() / robots::<T, N>();
                for k in (i % 2..N).step_by(2) {
                    e[k] = -share;
                }
                e[i] += T::one();
            }
            _ => {}
        }
        e
    }

    /// The padded `N×N` matrix: the first `m` rows are `J`, the others zero.
    pub fn padded(&self) -> SMatrix<T, N, N> {
        let mut m = SMatrix::<T, N, N>::zeros();
        for i in 0..self.dim() {
            m.set_row(i, &self.row(i).transpose());
        }
        m
    }

    /// Eq. (2): `σ̇ = J v`, padded with zeros beyond `m`.
    pub fn apply(&self, v: &SVector<T, N>) -> SVector<T, N> {
        match &self.form {
            Form::Row(a) => {
                let mut out = SVector::zeros();
                out[0] = a.dot(v);
                out
            }
            Form::Rows { rows, dim } => {
                let mut out = SVector::<T, N>::zeros();
                for (o, r) in out.iter_mut().zip(&rows[..*dim]) {
                    *o = r.dot(v);
                }
                out
            }
            Form::Identity => *v,
            Form::Barycenter => {
                let mut out = SVector::zeros();
                let (x, y) = means(v);
                out[0] = x;
                out[1] = y;
                out
            }
            Form::Formation => v - spread_means(v),
        }
    }

    /// The orthogonal projector onto the row space of `J`, i.e. the exact `J†J`.
    ///
    /// Built by modified Gram–Schmidt on the rows with a rank threshold of
    /// `√ε · max(1, ‖row‖)`: a row (or what is left of it once the earlier rows
    /// are removed) shorter than that is dependent and contributes nothing. The
    /// result is therefore symmetric and idempotent to rounding, whatever the
    /// rank, and a zero Jacobian gives the zero projector.
    pub fn row_space_projector(&self) -> SMatrix<T, N, N> {
        match self.form {
            Form::Identity => SMatrix::identity(),
            Form::Barycenter => barycenter_projector(),
            Form::Formation => SMatrix::identity() - barycenter_projector(),
            _ => self.basis(|row| row).projector(),
        }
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

    /// `(I − a J†J) v`: `v` with the share `a ∈ [0, 1]` of its component in
    /// the row space of `J` removed (eq. 8 with a partly active task), in
    /// `O(mN)` for `m` rows without forming any `N×N` matrix.
    ///
    /// # Example
    /// ```
    /// use nsb_core::linalg::Jacobian;
    /// use nsb_core::nalgebra::Vector2;
    /// let j = Jacobian::<f64, 2>::from_row(Vector2::new(1.0, 0.0));
    /// assert_eq!(j.project_out(&Vector2::new(3.0, 4.0), 1.0), Vector2::new(0.0, 4.0));
    /// assert_eq!(j.project_out(&Vector2::new(3.0, 4.0), 0.5), Vector2::new(1.5, 4.0));
    /// ```
    #[inline(always)]
    pub fn project_out(&self, v: &SVector<T, N>, a: T) -> SVector<T, N> {
        match self.form {
            Form::Identity => v * (T::one() - a),
            Form::Barycenter => v - spread_means(v) * a,
            Form::Formation => v * (T::one() - a) + spread_means(v) * a,
            // The distance tasks' case, every step: one unit vector, no basis
            // array (`N` vectors zeroed) to build.
            Form::Row(row) => match unit(&row) {
                Some(q) => v - q * (q.dot(v) * a),
                None => *v,
            },
            Form::Rows { .. } => self.basis(|row| row).remove(v, a),
        }
    }

    /// The orthogonal projector onto the row space of `J N̄`, for an orthogonal
    /// projector `N̄` (the augmented null-space projector of the strict NSB).
    ///
    /// Two details keep strict priority to rounding where the plain projector
    /// of the product `J N̄` loses it:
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
        self.basis(|row| projector * row).projector()
    }

    /// An orthonormal basis of the rows mapped by `restrict` (see [`Basis`]).
    fn basis(&self, restrict: impl Fn(SVector<T, N>) -> SVector<T, N>) -> Basis<T, N> {
        let mut basis = Basis::new();
        if let Form::Row(a) = self.form {
            // One row (every distance task): nothing to orthogonalise against.
            basis.push_single(restrict(restrict(a)), &a);
            return basis;
        }
        for i in 0..self.dim() {
            basis.push(self.row(i), &restrict);
        }
        basis
    }

    /// Eq. (3): the pseudo-inverse applied to a task-space vector, `J† y`.
    ///
    /// `damping = 0` gives the exact (rank-thresholded) Moore–Penrose solution; a
    /// positive `damping` μ gives the damped least-squares (singularity-robust)
    /// inverse `Jᵀ (J Jᵀ + μ² I)⁻¹ y`, which stays bounded by `‖y‖ / (2μ)` near a
    /// singularity. Only the first `m` entries of `y` are read.
    ///
    /// The structured forms have closed forms (`J_b† = n J_bᵀ`, `J_f† = J_f`,
    /// notes on the team tasks); rows given one by one are solved with
    /// `P = J†J` and `G = JᵀJ`: the matrix `G + μ²I + (I − P)` is symmetric
    /// positive definite and its inverse maps `Jᵀy` (which lies in the row
    /// space) to the (damped) minimum-norm solution, so one Cholesky solve does
    /// both cases. If the factorisation ever fails the result is the zero
    /// vector, never NaN.
    pub fn pseudo_inverse_apply(&self, y: &SVector<T, N>, damping: T) -> SVector<T, N> {
        let mu2 = damping * damping;
        match self.form {
            Form::Identity => y / (T::one() + mu2),
            // Jᵀ (J Jᵀ + μ²I)⁻¹ y with J Jᵀ = I/n: every robot gets y / (1 + nμ²).
            Form::Barycenter => {
                let scale = T::one() / (T::one() + robots::<T, N>() * mu2);
                SVector::from_fn(|k, _| y[k % 2] * scale)
            }
            // J_f is a symmetric projector: J_f (J_f + μ²I)⁻¹ = J_f / (1 + μ²).
            Form::Formation => (y - spread_means(y)) / (T::one() + mu2),
            Form::Row(a) => match unit(&a) {
                Some(_) => a * (y[0] / (a.norm_squared() + mu2)),
                None => SVector::zeros(),
            },
            Form::Rows { .. } => {
                let rows = self.padded();
                let mut y_used = *y;
                for i in self.dim()..N {
                    y_used[i] = T::zero();
                }
                let jt_y = rows.transpose() * y_used;
                let p = self.row_space_projector();
                let gram = rows.transpose() * rows;
                let system =
                    gram + SMatrix::<T, N, N>::identity() * mu2 + (SMatrix::identity() - p);
                match system.cholesky() {
                    Some(chol) => p * chol.solve(&jt_y),
                    None => SVector::zeros(),
                }
            }
        }
    }
}

/// `n = N/2`, the number of robots of a team configuration.
pub(crate) fn robots<T: Real, const N: usize>() -> T {
    lit::<T>((N / 2) as f64)
}

/// The mean x and mean y of the robots of `v = [x₁, y₁, …, xₙ, yₙ]`.
pub(crate) fn means<T: Real, const N: usize>(v: &SVector<T, N>) -> (T, T) {
    let (mut x, mut y) = (T::zero(), T::zero());
    for pair in v.as_slice().chunks_exact(2) {
        x += pair[0];
        y += pair[1];
    }
    let n = robots::<T, N>();
    (x / n, y / n)
}

/// `(11ᵀ/n ⊗ I₂) v`: every robot's block replaced by the mean of all blocks
/// (the barycenter projector `J_b†J_b` applied without forming it).
pub(crate) fn spread_means<T: Real, const N: usize>(v: &SVector<T, N>) -> SVector<T, N> {
    let (x, y) = means(v);
    SVector::from_fn(|k, _| if k % 2 == 0 { x } else { y })
}

/// `11ᵀ/n ⊗ I₂` as a matrix.
fn barycenter_projector<T: Real, const N: usize>() -> SMatrix<T, N, N> {
    let share = T::one() / robots::<T, N>();
    SMatrix::from_fn(|i, j| if i % 2 == j % 2 { share } else { T::zero() })
}

/// `a / ‖a‖`, or `None` for a row too short to count: the one-row case of
/// [`Basis`], with the same arithmetic.
fn unit<T: Real, const N: usize>(a: &SVector<T, N>) -> Option<SVector<T, N>> {
    // Already unit to rounding (an obstacle's r̂): `a / 1 = a`, and 1 is not negligible.
    if is_unit(a.norm_squared()) {
        return Some(*a);
    }
    let length = norm(a);
    (!negligible(length, length)).then(|| a / length)
}

/// Whether a vector is too short to count, relative to `scale` (the rank
/// threshold `√ε · max(1, scale)` of [`Jacobian::row_space_projector`]).
pub(crate) fn negligible<T: Real>(length: T, scale: T) -> bool {
    length <= tolerance::<T>() * T::one().max(scale)
}
