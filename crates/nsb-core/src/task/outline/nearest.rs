//! The nearest point of a polygon or polyline, σ1 and its gradient: every
//! edge is tried (O(vertices) per step), so concave outlines are exact.

use nalgebra::SVector;

use super::simple::cross;
use super::{Polygon, Polyline};
use crate::real::{Real, norm, tolerance};
use crate::task::shape::{Nearest, closest_on_segment, outside};

/// The edge nearest `p`: squared distance, the closest point, the edge's
/// index and whether that point is inside the edge (not one of its ends).
struct Closest<T: Real, const N: usize> {
    d2: T,
    point: SVector<T, N>,
    edge: usize,
    interior: bool,
}

fn closest<T: Real, const N: usize>(
    p: &SVector<T, N>,
    v: &[SVector<T, N>],
    closed: bool,
) -> Closest<T, N> {
    let n = v.len();
    let edges = if closed { n } else { n - 1 };
    let mut best = Closest {
        d2: T::max_value().unwrap_or(T::one() / T::default_epsilon()),
        point: v[0],
        edge: 0,
        interior: false,
    };
    for i in 0..edges {
        let (a, b) = (&v[i], &v[(i + 1) % n]);
        let c = closest_on_segment(p, a, b);
        let d2 = (p - c).norm_squared();
        if d2 < best.d2 {
            best = Closest {
                d2,
                point: c,
                edge: i,
                interior: c != *a && c != *b,
            };
        }
    }
    best
}

/// The outward unit normal of a counter-clockwise polygon's edge `i` (its right side).
fn edge_normal<T: Real, const N: usize>(v: &[SVector<T, N>], i: usize) -> SVector<T, N> {
    let (a, b) = (&v[i], &v[(i + 1) % v.len()]);
    let mut n = SVector::<T, N>::zeros();
    n[0] = b[1] - a[1];
    n[1] = a[0] - b[0];
    let len = norm(&n);
    n / len
}

/// Even–odd crossing test in the plane of the first two coordinates.
fn contains<T: Real, const N: usize>(v: &[SVector<T, N>], p: &SVector<T, N>) -> bool {
    let n = v.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (&v[i], &v[(i + 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1]) {
            // The edge straddles the horizontal through p: where does it cross?
            let x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
            if p[0] < x {
                inside = !inside;
            }
        }
    }
    inside
}

/// Moves the nearest point out by the inflation radius (`reach = (distance, r)`,
/// like a circle of radius `r` around the nearest point).
fn inflate<T: Real, const N: usize>(mut near: Nearest<T, N>, r: T) -> Nearest<T, N> {
    if r > T::zero() {
        near.clearance -= r;
        near.reach.1 += r;
        if let Some(n) = near.normal {
            near.point += n * r;
        }
    }
    near
}

/// [`Shape::nearest`](crate::task::Shape::nearest) for a simple polygon.
///
/// Outside: the unit vector from the nearest boundary point, as for a point.
/// Inside: σ1 is minus the distance to the nearest boundary point and r̂
/// points from the robot to it (the gradient of that signed distance); on an
/// edge's interior that is the edge's outward normal, used exactly. On the
/// boundary itself, the nearest edge's outward normal.
pub(crate) fn nearest_on_polygon<T: Real, const N: usize, const V: usize>(
    poly: &Polygon<T, N, V>,
    p: &SVector<T, N>,
) -> Nearest<T, N> {
    let v = poly.vertices();
    let c = closest(p, v, true);
    let on_boundary = c.d2 <= tolerance::<T>() * tolerance::<T>();
    let near = if !contains(v, p) {
        let mut near = outside(p, c.point);
        if on_boundary {
            near.normal = Some(edge_normal(v, c.edge));
        }
        near
    } else {
        let (a, b) = (&v[c.edge], &v[(c.edge + 1) % v.len()]);
        let (depth, normal) = if c.interior || on_boundary {
            // The signed distance to the edge's line: the same as to the
            // edge here, and exactly the convex polygons' formula.
            let normal = edge_normal(v, c.edge);
            let len = norm(&(b - a));
            (cross(a, b, p) / len, normal)
        } else {
            let to = c.point - p;
            let depth = norm(&to);
            (depth, to / depth)
        };
        let mut point = *p + normal * depth;
        for i in 2..N {
            point[i] = p[i];
        }
        Nearest {
            clearance: -depth,
            normal: Some(normal),
            point,
            reach: (-depth, T::zero()),
        }
    };
    inflate(near, poly.radius())
}

/// [`Shape::nearest`](crate::task::Shape::nearest) for a polyline: the
/// nearest point of its nearest segment; no inside, so r̂ is undefined only
/// on the polyline itself.
pub(crate) fn nearest_on_polyline<T: Real, const N: usize, const V: usize>(
    line: &Polyline<T, N, V>,
    p: &SVector<T, N>,
) -> Nearest<T, N> {
    let c = closest(p, line.vertices(), false);
    inflate(outside(p, c.point), line.radius())
}
