//! Where a ray meets a shape: what a simulated range sensor measures.

use nalgebra::SVector;

use crate::real::{Real, sqrt};
use crate::task::Shape;

fn cross<T: Real, const N: usize>(a: &SVector<T, N>, b: &SVector<T, N>) -> T {
    a[0] * b[1] - a[1] * b[0]
}

fn least<T: Real>(a: Option<T>, b: Option<T>) -> Option<T> {
    match (a, b) {
        (Some(x), Some(y)) => Some(if y < x { y } else { x }),
        (x, None) => x,
        (None, y) => y,
    }
}

/// The least `t > 0` where `o + t·d` meets the circle of `radius` around `c`.
fn circle<T: Real, const N: usize>(
    o: &SVector<T, N>,
    d: &SVector<T, N>,
    c: &SVector<T, N>,
    radius: T,
) -> Option<T> {
    let (wx, wy) = (o[0] - c[0], o[1] - c[1]);
    let b = wx * d[0] + wy * d[1];
    let disc = b * b - (wx * wx + wy * wy - radius * radius);
    if disc < T::zero() || radius <= T::zero() {
        return None;
    }
    let s = sqrt(disc);
    [-b - s, -b + s].into_iter().find(|&t| t > T::zero())
}

/// The `t > 0` where `o + t·d` crosses the segment `[a, b]` (parallel: none).
fn segment<T: Real, const N: usize>(
    o: &SVector<T, N>,
    d: &SVector<T, N>,
    a: &SVector<T, N>,
    b: &SVector<T, N>,
) -> Option<T> {
    let e = b - a;
    let den = cross(d, &e);
    if den == T::zero() {
        return None;
    }
    let w = a - o;
    let t = cross(&w, &e) / den;
    let s = cross(&w, d) / den;
    (t > T::zero() && s >= T::zero() && s <= T::one()).then_some(t)
}

/// The segment `[a, b]` inflated by `r`: its two sides and its round ends.
fn capsule<T: Real, const N: usize>(
    o: &SVector<T, N>,
    d: &SVector<T, N>,
    a: &SVector<T, N>,
    b: &SVector<T, N>,
    r: T,
) -> Option<T> {
    if r <= T::zero() {
        return segment(o, d, a, b);
    }
    let e = b - a;
    let len = sqrt(e[0] * e[0] + e[1] * e[1]);
    let mut n = SVector::<T, N>::zeros();
    n[0] = -e[1] * r / len;
    n[1] = e[0] * r / len;
    let sides = least(
        segment(o, d, &(a + n), &(b + n)),
        segment(o, d, &(a - n), &(b - n)),
    );
    least(sides, least(circle(o, d, a, r), circle(o, d, b, r)))
}

impl<T: Real, const N: usize, const V: usize> Shape<T, N, V> {
    /// The distance along the unit `direction` from `origin` to where the
    /// ray first meets the shape's (inflated) surface, in the plane of the
    /// first two coordinates; `None` if it never does. A point (a circle of
    /// radius 0) is never hit; from inside a circle or polygon the ray
    /// meets the surface on its way out.
    ///
    /// # Example
    /// ```
    /// use nsb_core::task::Shape;
    /// use nsb_core::nalgebra::Vector2;
    /// let wall = Shape::segment(Vector2::new(3.0, -1.0), Vector2::new(3.0, 1.0)).unwrap();
    /// assert_eq!(wall.ray(&Vector2::zeros(), &Vector2::new(1.0, 0.0)), Some(3.0));
    /// assert_eq!(wall.ray(&Vector2::zeros(), &Vector2::new(-1.0, 0.0)), None);
    /// ```
    pub fn ray(&self, origin: &SVector<T, N>, direction: &SVector<T, N>) -> Option<T> {
        match self {
            Shape::Circle { centre, radius } => circle(origin, direction, centre, *radius),
            Shape::Segment { a, b } => segment(origin, direction, a, b),
            Shape::Polygon(_) | Shape::Polyline(_) => {
                let v = self.outline();
                let closed = matches!(self, Shape::Polygon(_));
                let edges = if closed { v.len() } else { v.len() - 1 };
                let r = self.radius();
                (0..edges).fold(None, |best, i| {
                    let (a, b) = (&v[i], &v[(i + 1) % v.len()]);
                    least(best, capsule(origin, direction, a, b, r))
                })
            }
        }
    }
}
