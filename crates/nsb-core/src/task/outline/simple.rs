//! Whether a closed chain of vertices is a simple polygon, with exact sign
//! tests on the first two coordinates (O(n²) pairs of edges, once, when the
//! polygon is built).

use core::cmp::Ordering;

use nalgebra::SVector;

use super::OutlineError;
use crate::real::Real;

/// The cross product `(a − o) × (b − o)` in the plane of the first two coordinates.
pub(crate) fn cross<T: Real, const N: usize>(
    o: &SVector<T, N>,
    a: &SVector<T, N>,
    b: &SVector<T, N>,
) -> T {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Twice the signed area (positive counter-clockwise), shoelace formula.
pub(super) fn area2<T: Real, const N: usize>(v: &[SVector<T, N>]) -> T {
    let n = v.len();
    (0..n).fold(T::zero(), |s, i| {
        let (a, b) = (&v[i], &v[(i + 1) % n]);
        s + (a[0] * b[1] - b[0] * a[1])
    })
}

/// No two vertices the same point (in the plane).
pub(super) fn distinct<T: Real, const N: usize>(
    v: &[SVector<T, N>],
    n: usize,
) -> Result<(), OutlineError> {
    for first in 0..n {
        for second in first + 1..n {
            if v[first][0] == v[second][0] && v[first][1] == v[second][1] {
                return Err(OutlineError::CoincidentVertices { first, second });
            }
        }
    }
    Ok(())
}

fn sign<T: Real>(x: T) -> Ordering {
    x.partial_cmp(&T::zero()).unwrap_or(Ordering::Equal)
}

/// Whether `p`, known to be on the line through `a` and `b`, lies within the
/// segment's bounding box (then on the segment).
fn within<T: Real, const N: usize>(
    a: &SVector<T, N>,
    b: &SVector<T, N>,
    p: &SVector<T, N>,
) -> bool {
    (0..2).all(|k| p[k] >= a[k].min(b[k]) && p[k] <= a[k].max(b[k]))
}

/// Whether the closed segments `[a, b]` and `[c, d]` share a point.
fn meet<T: Real, const N: usize>(
    a: &SVector<T, N>,
    b: &SVector<T, N>,
    c: &SVector<T, N>,
    d: &SVector<T, N>,
) -> bool {
    let (o1, o2) = (sign(cross(a, b, c)), sign(cross(a, b, d)));
    let (o3, o4) = (sign(cross(c, d, a)), sign(cross(c, d, b)));
    if o1 != o2 && o3 != o4 {
        return true;
    }
    (o1 == Ordering::Equal && within(a, b, c))
        || (o2 == Ordering::Equal && within(a, b, d))
        || (o3 == Ordering::Equal && within(c, d, a))
        || (o4 == Ordering::Equal && within(c, d, b))
}

/// The polygon's edges neither cross nor touch, except consecutive edges at
/// their shared vertex (and those must not fold back onto each other).
pub(super) fn check<T: Real, const N: usize>(v: &[SVector<T, N>]) -> Result<(), OutlineError> {
    let n = v.len();
    let edge = |i: usize| (&v[i], &v[(i + 1) % n]);
    for i in 0..n {
        // Consecutive edges i and i + 1 meet at vertex i + 1: they overlap
        // beyond it only if they are collinear and turn back.
        let (a, b) = edge(i);
        let c = &v[(i + 2) % n];
        let back = (a[0] - b[0]) * (c[0] - b[0]) + (a[1] - b[1]) * (c[1] - b[1]);
        if cross(a, b, c) == T::zero() && back > T::zero() {
            return Err(OutlineError::SelfIntersecting {
                first: i,
                second: (i + 1) % n,
            });
        }
        for j in i + 2..n {
            if i == 0 && j == n - 1 {
                continue; // the last edge and the first are consecutive too
            }
            let (c, d) = edge(j);
            if meet(a, b, c, d) {
                return Err(OutlineError::SelfIntersecting {
                    first: i,
                    second: j,
                });
            }
        }
    }
    Ok(())
}
