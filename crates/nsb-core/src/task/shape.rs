//! Obstacle shapes and their closest points: what the distance task σ1 is
//! measured to (the paper's future work: obstacles that are not points).

use nalgebra::SVector;

use crate::error::{Error, Param};
use crate::limits::{check, check_vector};
use crate::names::names;
use crate::real::{Real, norm, tolerance};

/// The most vertices a [`Polygon`] holds (fixed, so no allocation).
pub const MAX_VERTICES: usize = 8;

/// The closest point of a shape to the robot, and what the distance task needs from it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Nearest<T: Real, const N: usize> {
    /// σ1: the signed distance from the robot to the shape's surface
    /// (negative inside a polygon or circle).
    pub clearance: T,
    /// The outward unit normal r̂ at the robot, the gradient of σ1 (eq. 13);
    /// `None` where it is undefined (the robot exactly on a point obstacle, a
    /// segment, or the centre of a circle).
    pub normal: Option<SVector<T, N>>,
    /// The point of the shape's surface nearest the robot.
    pub point: SVector<T, N>,
    /// The distance from the robot to the shape's reference point and the
    /// shape's radius around it, which define `rng` in eq. (18): the centre
    /// and radius of a circle, the nearest point and 0 otherwise.
    pub reach: (T, T),
}

/// A convex polygon in the plane of the first two coordinates (extruded along
/// any further axes), vertices counter-clockwise.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Polygon<T: Real, const N: usize> {
    vertices: [SVector<T, N>; MAX_VERTICES],
    len: usize,
}

/// The problem with a polygon's vertices.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum PolygonError {
    /// Fewer than 3 or more than [`MAX_VERTICES`] vertices.
    VertexCount(usize),
    /// A vertex is not finite or out of range (see [`crate::limits`]).
    Vertex {
        /// The vertex's index in the list given.
        index: usize,
        /// What is wrong with it.
        error: Error,
    },
    /// The vertices do not form a strictly convex polygon (or repeat a point).
    NotConvex,
}

impl core::fmt::Display for PolygonError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            PolygonError::VertexCount(n) => {
                write!(f, "a polygon needs 3 to {MAX_VERTICES} vertices, got {n}")
            }
            PolygonError::Vertex { index, error } => write!(f, "vertex {index}: {error}"),
            PolygonError::NotConvex => {
                f.write_str("polygon vertices must form a strictly convex polygon, listed in order")
            }
        }
    }
}

impl core::error::Error for PolygonError {}

fn cross<T: Real, const N: usize>(o: &SVector<T, N>, a: &SVector<T, N>, b: &SVector<T, N>) -> T {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

impl<T: Real, const N: usize> Polygon<T, N> {
    /// A convex polygon from its vertices in order (either orientation; stored
    /// counter-clockwise). Needs `N ≥ 2`.
    ///
    /// # Example
    /// ```
    /// use nsb_core::task::shape::Polygon;
    /// use nsb_core::nalgebra::Vector2;
    /// let square = [Vector2::new(0.0, 0.0), Vector2::new(0.0, 1.0),
    ///               Vector2::new(1.0, 1.0), Vector2::new(1.0, 0.0)]; // clockwise
    /// let p = Polygon::new(&square).unwrap();
    /// assert_eq!(p.vertices().len(), 4);
    /// ```
    pub fn new(vertices: &[SVector<T, N>]) -> Result<Self, PolygonError> {
        let n = vertices.len();
        if !(3..=MAX_VERTICES).contains(&n) || N < 2 {
            return Err(PolygonError::VertexCount(n));
        }
        for (index, v) in vertices.iter().enumerate() {
            check_vector(*v, Param::Position)
                .map_err(|error| PolygonError::Vertex { index, error })?;
        }
        let mut stored = [SVector::zeros(); MAX_VERTICES];
        stored[..n].copy_from_slice(vertices);
        let turn = |i: usize| cross(&stored[i], &stored[(i + 1) % n], &stored[(i + 2) % n]);
        let sign = turn(0);
        if sign == T::zero() {
            return Err(PolygonError::NotConvex);
        }
        // Strict convexity: every turn has the sign of the first, and the
        // boundary winds once (the angles add up to one turn, checked by
        // requiring every vertex to be strictly inside the other edges' half-planes).
        for i in 0..n {
            if turn(i) * sign <= T::zero() {
                return Err(PolygonError::NotConvex);
            }
            for j in 0..n {
                if j != i && j != (i + 1) % n {
                    let side = cross(&stored[i], &stored[(i + 1) % n], &stored[j]);
                    if side * sign <= T::zero() {
                        return Err(PolygonError::NotConvex);
                    }
                }
            }
        }
        if sign < T::zero() {
            stored[..n].reverse();
        }
        Ok(Self {
            vertices: stored,
            len: n,
        })
    }

    /// The vertices, counter-clockwise.
    pub fn vertices(&self) -> &[SVector<T, N>] {
        &self.vertices[..self.len]
    }

    fn edges(&self) -> impl Iterator<Item = (SVector<T, N>, SVector<T, N>)> + '_ {
        let v = self.vertices();
        (0..v.len()).map(move |i| (v[i], v[(i + 1) % v.len()]))
    }
}

/// The closest point to `p` on the segment `[a, b]`.
fn closest_on_segment<T: Real, const N: usize>(
    p: &SVector<T, N>,
    a: &SVector<T, N>,
    b: &SVector<T, N>,
) -> SVector<T, N> {
    let ab = b - a;
    let len2 = ab.norm_squared();
    if len2 <= T::zero() {
        return *a;
    }
    let t = ((p - a).dot(&ab) / len2).clamp(T::zero(), T::one());
    a + ab * t
}

/// What an obstacle task keeps its distance from.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Shape<T: Real, const N: usize> {
    /// A disc of `radius ≥ 0` (0: the paper's point obstacle).
    Circle {
        /// The centre `p_o`.
        centre: SVector<T, N>,
        /// The radius `R`.
        radius: T,
    },
    /// A line segment (a wall).
    Segment {
        /// One end.
        a: SVector<T, N>,
        /// The other end.
        b: SVector<T, N>,
    },
    /// A convex polygon (a box).
    Polygon(Polygon<T, N>),
}

/// Which kind of [`Shape`], without its geometry: what `shape = "..."` names.
///
/// # Example
/// ```
/// use nsb_core::task::ShapeKind;
/// assert_eq!("segment".parse::<ShapeKind>(), Ok(ShapeKind::Segment));
/// assert_eq!(ShapeKind::ALL.len(), 3);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ShapeKind {
    /// [`Shape::Circle`] (radius 0: the paper's point).
    Circle,
    /// [`Shape::Segment`].
    Segment,
    /// [`Shape::Polygon`].
    Polygon,
}

names!(ShapeKind, "obstacle shape", [
    Circle => "circle",
    Segment => "segment",
    Polygon => "polygon",
]);

impl<T: Real, const N: usize> Shape<T, N> {
    /// A circle, checking the centre and the radius `≥ 0` against their bounds.
    pub fn circle(centre: SVector<T, N>, radius: T) -> Result<Self, Error> {
        Ok(Shape::Circle {
            centre: check_vector(centre, Param::Position)?,
            radius: check(radius, Param::Radius)?,
        })
    }

    /// A segment from `a` to `b`, two distinct points within bounds (a
    /// segment of no length is a point: use a circle of radius 0).
    ///
    /// # Example
    /// ```
    /// use nsb_core::{Error, task::Shape};
    /// use nsb_core::nalgebra::Vector2;
    /// let p = Vector2::new(1.0, 2.0);
    /// assert_eq!(Shape::segment(p, p), Err(Error::CoincidentEnds));
    /// ```
    pub fn segment(a: SVector<T, N>, b: SVector<T, N>) -> Result<Self, Error> {
        let (a, b) = (
            check_vector(a, Param::Position)?,
            check_vector(b, Param::Position)?,
        );
        if a == b {
            return Err(Error::CoincidentEnds);
        }
        Ok(Shape::Segment { a, b })
    }

    /// The shape's kind (its name in scenario files and Python).
    pub fn kind(&self) -> ShapeKind {
        match self {
            Shape::Circle { .. } => ShapeKind::Circle,
            Shape::Segment { .. } => ShapeKind::Segment,
            Shape::Polygon(_) => ShapeKind::Polygon,
        }
    }

    /// The closest point of the shape to `p`, with σ1 and its gradient.
    ///
    /// Outside a convex shape the distance is differentiable with gradient
    /// the unit vector from the closest point to the robot; that point moves
    /// continuously along the boundary (also around a polygon's corners), so
    /// r̂ never jumps between edges and the task does not chatter there.
    /// Inside a polygon, σ1 is minus the distance to the nearest edge and r̂
    /// that edge's outward normal.
    // Always inlined (LLVM declines otherwise): the circle case is a few
    // instructions and most of its result is unused by the caller; measured
    // with callgrind, about 12 % fewer instructions per paper-scenario step.
    #[inline(always)]
    pub fn nearest(&self, p: &SVector<T, N>) -> Nearest<T, N> {
        match self {
            Shape::Circle { centre, radius } => {
                let offset = p - centre;
                let distance = norm(&offset);
                Nearest {
                    clearance: distance - *radius,
                    normal: (distance > tolerance::<T>()).then(|| offset / distance),
                    point: if distance > tolerance::<T>() {
                        centre + offset * (*radius / distance)
                    } else {
                        *centre
                    },
                    reach: (distance, *radius),
                }
            }
            Shape::Segment { a, b } => outside(p, closest_on_segment(p, a, b)),
            // Out of line: keeps the circle (the common case) small enough to inline.
            Shape::Polygon(poly) => nearest_on_polygon(poly, p),
        }
    }

    /// A representative point: a circle's centre, a segment's midpoint, a polygon's vertex mean.
    pub fn centre(&self) -> SVector<T, N> {
        match self {
            Shape::Circle { centre, .. } => *centre,
            Shape::Segment { a, b } => (a + b) * crate::real::lit::<T>(0.5),
            Shape::Polygon(poly) => {
                let v = poly.vertices();
                let sum = v.iter().fold(SVector::zeros(), |s, x| s + x);
                sum / nalgebra::convert::<f64, T>(v.len() as f64)
            }
        }
    }

    /// Moves the whole shape by `delta` (a moving obstacle).
    pub fn translate(&mut self, delta: &SVector<T, N>) {
        match self {
            Shape::Circle { centre, .. } => *centre += delta,
            Shape::Segment { a, b } => {
                *a += delta;
                *b += delta;
            }
            Shape::Polygon(poly) => {
                for v in &mut poly.vertices[..poly.len] {
                    *v += delta;
                }
            }
        }
    }
}

fn outside<T: Real, const N: usize>(p: &SVector<T, N>, c: SVector<T, N>) -> Nearest<T, N> {
    let offset = p - c;
    let distance = norm(&offset);
    Nearest {
        clearance: distance,
        normal: (distance > tolerance::<T>()).then(|| offset / distance),
        point: c,
        reach: (distance, T::zero()),
    }
}

/// [`Shape::nearest`] for a convex polygon: the closest boundary point outside,
/// the nearest edge's outward normal inside.
fn nearest_on_polygon<T: Real, const N: usize>(
    poly: &Polygon<T, N>,
    p: &SVector<T, N>,
) -> Nearest<T, N> {
    let mut best = poly.vertices()[0];
    let mut best_d2 = T::max_value().unwrap_or(T::one() / T::default_epsilon());
    let mut inside = true;
    let mut inner = (best_d2, SVector::<T, N>::zeros(), best);
    for (a, b) in poly.edges() {
        let c = closest_on_segment(p, &a, &b);
        let d2 = (p - c).norm_squared();
        if d2 < best_d2 {
            best_d2 = d2;
            best = c;
        }
        let side = cross(&a, &b, p);
        if side <= T::zero() {
            inside = false;
        }
        // Distance to the edge's line and its outward normal, for the inside case.
        let mut n = SVector::<T, N>::zeros();
        n[0] = b[1] - a[1];
        n[1] = a[0] - b[0];
        let len = norm(&n);
        if len > T::zero() {
            let depth = side / len;
            if depth < inner.0 {
                inner = (depth, n / len, c);
            }
        }
    }
    if inside {
        let (depth, normal, _) = inner;
        let mut on_edge = *p + normal * depth;
        for i in 2..N {
            on_edge[i] = p[i];
        }
        Nearest {
            clearance: -depth,
            normal: Some(normal),
            point: on_edge,
            reach: (-depth, T::zero()),
        }
    } else {
        outside(p, best)
    }
}
