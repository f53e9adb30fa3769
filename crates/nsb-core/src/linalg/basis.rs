//! An orthonormal basis of a Jacobian's row space, without allocation: what
//! both the projector matrix `J†J` and its matrix-free application are made of.

use nalgebra::{SMatrix, SVector};

use crate::linalg::is_unit;
use crate::linalg::jacobian::negligible;
use crate::real::{Real, lit, norm};

/// At most `N` orthonormal vectors (a row space has rank ≤ N).
pub(crate) struct Basis<T: Real, const N: usize> {
    vectors: [SVector<T, N>; N],
    rank: usize,
}

impl<T: Real, const N: usize> Basis<T, N> {
    pub(crate) fn new() -> Self {
        Self {
            vectors: [SVector::zeros(); N],
            rank: 0,
        }
    }

    /// Adds `w` (already restricted, with nothing to orthogonalise against)
    /// unless it is negligible next to the length of `row`, the row it came from.
    pub(crate) fn push_single(&mut self, w: SVector<T, N>, row: &SVector<T, N>) {
        if self.rank >= N {
            return;
        }
        // ‖w‖ = 1 exactly (see `is_unit`) and ‖row‖ ≤ 2: 1 exceeds the threshold
        // `√ε · max(1, ‖row‖)`, and `w / 1 = w`; no square root or division needed.
        if is_unit(w.norm_squared()) && row.norm_squared() <= lit(4.0) {
            self.vectors[self.rank] = w;
            self.rank += 1;
            return;
        }
        let length = norm(&w);
        if !negligible(length, norm(row)) {
            self.vectors[self.rank] = w / length;
            self.rank += 1;
        }
    }

    /// Modified Gram–Schmidt with one re-orthogonalisation pass on
    /// `restrict(row)`, thresholded against the row's original length.
    pub(crate) fn push(
        &mut self,
        row: SVector<T, N>,
        restrict: &impl Fn(SVector<T, N>) -> SVector<T, N>,
    ) {
        let mut w = restrict(row);
        for q in &self.vectors[..self.rank] {
            w -= q * q.dot(&w);
        }
        // Second pass: restrict and re-orthogonalise again. For nearly dependent
        // rows the first pass cancels most of `w`, and its rounding error (relative
        // to the original row) would otherwise dominate what is left.
        w = restrict(w);
        for q in &self.vectors[..self.rank] {
            w -= q * q.dot(&w);
        }
        self.push_single(w, &row);
    }

    /// `Σ q qᵀ`: the orthogonal projector onto the span.
    pub(crate) fn projector(&self) -> SMatrix<T, N, N> {
        let mut p = SMatrix::<T, N, N>::zeros();
        for q in &self.vectors[..self.rank] {
            p += q * q.transpose();
        }
        p
    }

    /// `v − a Σ q (q·v)`: `v` with the share `a` of its part in the span removed.
    pub(crate) fn remove(&self, v: &SVector<T, N>, a: T) -> SVector<T, N> {
        let mut out = *v;
        for q in &self.vectors[..self.rank] {
            out -= q * (q.dot(v) * a);
        }
        out
    }
}
