//! Outlines drawn point by point: simple polygons (concave included) and
//! polylines (open chains), each with a radius that inflates it.
//!
//! # Capacity and memory
//! The vertices are stored inline (no allocation) in an array of a fixed
//! capacity `V`, a const parameter with the default [`DEFAULT_VERTICES`]
//! (8). Every task of a [`Builtin`](crate::task::Builtin) list is as large as
//! its largest variant, so the capacity is paid by every task, circles and
//! goals included: a default of 8 keeps `Builtin<f64, 2>` at 248 bytes (240
//! before outlines had a radius), which a swarm robot pays per task slot. A
//! program that draws real outlines picks its own capacity where it chooses
//! its task type, e.g. `Builtin<f64, 2, 64>` for a 64-point circle outline
//! (`nsb-scenario` and Python use 64); [`Polygon::to_capacity`] moves an
//! outline between capacities. The short constructors (`Polygon::new`,
//! `Shape::circle`, `Obstacle::point` ...) build the default capacity, so
//! that code which never names a capacity needs no annotation; the
//! capacity-generic ones are `from_vertices`, `Shape::new_circle`,
//! `Shape::new_segment` and [`Obstacle::new`](crate::task::Obstacle::new). Storing outlines apart from the tasks would
//! need a store the task reaches at every step (a lifetime or an index on
//! every task), which the [`Task`](crate::task::Task) trait does not have.
//!
//! # Geometry
//! Both kinds live in the plane of the first two coordinates. Distances are
//! to the nearest edge (every edge is tried, so concave outlines need nothing
//! special); a polygon has an inside (even–odd crossing test), a polyline
//! none. See [`Shape::nearest`](crate::task::Shape::nearest).

mod nearest;
#[cfg(feature = "serde")]
mod serde;
mod simple;

use nalgebra::SVector;

use crate::error::{Error, Param};
use crate::limits::{check, check_vector};
use crate::real::Real;

pub(crate) use nearest::{nearest_on_polygon, nearest_on_polyline};

/// The default vertex capacity `V` of [`Polygon`], [`Polyline`] and the
/// shapes and tasks that hold them (see the [module docs](self) for why it is
/// small).
pub const DEFAULT_VERTICES: usize = 8;

/// Why an outline's vertices were refused. Each message is a predicate,
/// to follow the outline's name ("a polygon has edges 1 and 3 that cross").
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum OutlineError {
    /// Fewer vertices than the kind needs (3 for a polygon, 2 for a polyline).
    TooFewVertices {
        /// How many were given.
        given: usize,
        /// How many the kind needs at least.
        least: usize,
    },
    /// More vertices than the capacity `V` holds.
    TooManyVertices {
        /// How many were given.
        given: usize,
        /// The capacity.
        capacity: usize,
    },
    /// Outlines live in the plane of the first two coordinates: `N ≥ 2`.
    Dimension(usize),
    /// A vertex is not finite or out of range (see [`crate::limits`]).
    Vertex {
        /// The vertex's index in the list given.
        index: usize,
        /// What is wrong with it.
        error: Error,
    },
    /// Two vertices are the same point (for a polyline: two consecutive ones).
    CoincidentVertices {
        /// The first vertex's index.
        first: usize,
        /// The second vertex's index.
        second: usize,
    },
    /// Two edges of a polygon cross or touch (edge `i` joins vertex `i` to
    /// vertex `i + 1`, the last one back to vertex 0): it is not simple.
    SelfIntersecting {
        /// The first edge's index.
        first: usize,
        /// The second edge's index.
        second: usize,
    },
}

impl core::fmt::Display for OutlineError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match *self {
            OutlineError::TooFewVertices { given, least } => {
                write!(f, "needs at least {least} vertices, got {given}")
            }
            OutlineError::TooManyVertices { given, capacity } => {
                write!(f, "holds at most {capacity} vertices, got {given}")
            }
            OutlineError::Dimension(n) => {
                write!(
                    f,
                    "outlines need a configuration of at least 2 coordinates, got {n}"
                )
            }
            OutlineError::Vertex { index, error } => write!(f, "vertex {index}: {error}"),
            OutlineError::CoincidentVertices { first, second } => {
                write!(f, "has vertices {first} and {second} at the same point")
            }
            OutlineError::SelfIntersecting { first, second } => write!(
                f,
                "has edges {first} and {second} that cross or touch: a polygon must be \
                 simple (its vertices listed in order around it)"
            ),
        }
    }
}

impl core::error::Error for OutlineError {}

/// The checked vertices and radius both kinds share.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Vertices<T: Real, const N: usize, const V: usize> {
    points: [SVector<T, N>; V],
    radius: T,
    // u32, not usize: with f32 the whole outline packs without padding.
    len: u32,
}

impl<T: Real, const N: usize, const V: usize> Vertices<T, N, V> {
    /// Checks count, dimension and each vertex; `least` is the kind's minimum.
    fn new(given: &[SVector<T, N>], least: usize) -> Result<Self, OutlineError> {
        let n = given.len();
        if N < 2 {
            return Err(OutlineError::Dimension(N));
        }
        if n < least {
            return Err(OutlineError::TooFewVertices { given: n, least });
        }
        if n > V {
            return Err(OutlineError::TooManyVertices {
                given: n,
                capacity: V,
            });
        }
        for (index, v) in given.iter().enumerate() {
            check_vector(*v, Param::Position)
                .map_err(|error| OutlineError::Vertex { index, error })?;
        }
        let mut points = [SVector::zeros(); V];
        points[..n].copy_from_slice(given);
        Ok(Self {
            points,
            radius: T::zero(),
            len: n as u32,
        })
    }

    fn as_slice(&self) -> &[SVector<T, N>] {
        &self.points[..self.len as usize]
    }

    fn with_radius(mut self, radius: T) -> Result<Self, Error> {
        self.radius = check(radius, Param::Radius)?;
        Ok(self)
    }

    fn to_capacity<const W: usize>(self) -> Result<Vertices<T, N, W>, OutlineError> {
        let mut v = Vertices::<T, N, W>::new(self.as_slice(), 0)?;
        v.radius = self.radius;
        Ok(v)
    }

    fn translate(&mut self, delta: &SVector<T, N>) {
        for v in &mut self.points[..self.len as usize] {
            *v += delta;
        }
    }
}

/// A simple polygon (convex or concave, no two edges crossing) in the plane
/// of the first two coordinates, inflated by a radius `≥ 0`; at most `V`
/// vertices, stored counter-clockwise.
///
/// # Example
/// ```
/// use nsb_core::task::Polygon;
/// use nsb_core::nalgebra::Vector2;
/// // An L: concave, listed clockwise (stored counter-clockwise).
/// let l = [(0.0, 0.0), (0.0, 2.0), (1.0, 2.0), (1.0, 1.0), (2.0, 1.0), (2.0, 0.0)]
///     .map(|(x, y)| Vector2::new(x, y));
/// let p = Polygon::new(&l).unwrap().with_radius(0.2).unwrap();
/// assert_eq!((p.vertices().len(), p.radius()), (6, 0.2));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Polygon<T: Real, const N: usize, const V: usize = DEFAULT_VERTICES>(Vertices<T, N, V>);

impl<T: Real, const N: usize> Polygon<T, N> {
    /// [`Polygon::from_vertices`] with the default capacity ([`DEFAULT_VERTICES`]).
    pub fn new(vertices: &[SVector<T, N>]) -> Result<Self, OutlineError> {
        Self::from_vertices(vertices)
    }
}

impl<T: Real, const N: usize, const V: usize> Polygon<T, N, V> {
    /// A polygon from its vertices in order around it (either orientation):
    /// 3 to `V` finite, distinct points whose edges do not cross or touch
    /// (collinear vertices along an edge are allowed). Radius 0.
    pub fn from_vertices(vertices: &[SVector<T, N>]) -> Result<Self, OutlineError> {
        let mut v = Vertices::new(vertices, 3)?;
        let n = vertices.len();
        simple::distinct(vertices, n)?;
        simple::check(vertices)?;
        if simple::area2(vertices) < T::zero() {
            v.points[..n].reverse();
        }
        Ok(Self(v))
    }

    /// The same polygon inflated by `radius ≥ 0` (every distance to it is
    /// measured `radius` farther out: a robot's own radius, or a margin).
    pub fn with_radius(self, radius: T) -> Result<Self, Error> {
        Ok(Self(self.0.with_radius(radius)?))
    }

    /// The vertices, counter-clockwise.
    pub fn vertices(&self) -> &[SVector<T, N>] {
        self.0.as_slice()
    }

    /// The inflation radius.
    pub fn radius(&self) -> T {
        self.0.radius
    }

    /// The same polygon with capacity `W`; refused if it has more than `W` vertices.
    ///
    /// # Example
    /// ```
    /// use nsb_core::task::Polygon;
    /// use nsb_core::nalgebra::Vector2;
    /// let circle: Vec<_> = (0..64)
    ///     .map(|k| { let a = k as f64 * std::f64::consts::TAU / 64.0; Vector2::new(a.cos(), a.sin()) })
    ///     .collect();
    /// let big = Polygon::<f64, 2, 64>::from_vertices(&circle).unwrap();
    /// assert!(big.to_capacity::<8>().is_err());
    /// assert_eq!(big.to_capacity::<128>().unwrap().vertices(), big.vertices());
    /// ```
    pub fn to_capacity<const W: usize>(self) -> Result<Polygon<T, N, W>, OutlineError> {
        Ok(Polygon(self.0.to_capacity()?))
    }

    pub(crate) fn translate(&mut self, delta: &SVector<T, N>) {
        self.0.translate(delta);
    }
}

/// An open chain of segments (a wall with corners, a lidar's trace) in the
/// plane of the first two coordinates, inflated by a radius `≥ 0`; 2 to `V`
/// vertices. It has no inside, and may cross itself.
///
/// # Example
/// ```
/// use nsb_core::task::Polyline;
/// use nsb_core::nalgebra::Vector2;
/// let u = [(0.0, 2.0), (0.0, 0.0), (3.0, 0.0), (3.0, 2.0)].map(|(x, y)| Vector2::new(x, y));
/// assert_eq!(Polyline::new(&u).unwrap().vertices().len(), 4);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Polyline<T: Real, const N: usize, const V: usize = DEFAULT_VERTICES>(Vertices<T, N, V>);

impl<T: Real, const N: usize> Polyline<T, N> {
    /// [`Polyline::from_vertices`] with the default capacity ([`DEFAULT_VERTICES`]).
    pub fn new(vertices: &[SVector<T, N>]) -> Result<Self, OutlineError> {
        Self::from_vertices(vertices)
    }
}

impl<T: Real, const N: usize, const V: usize> Polyline<T, N, V> {
    /// A polyline through `vertices` in order: 2 to `V` finite points, no two
    /// consecutive ones equal. Radius 0.
    pub fn from_vertices(vertices: &[SVector<T, N>]) -> Result<Self, OutlineError> {
        let v = Vertices::new(vertices, 2)?;
        if let Some(i) = (1..vertices.len()).find(|&i| vertices[i] == vertices[i - 1]) {
            return Err(OutlineError::CoincidentVertices {
                first: i - 1,
                second: i,
            });
        }
        Ok(Self(v))
    }

    /// The same polyline inflated by `radius ≥ 0`.
    pub fn with_radius(self, radius: T) -> Result<Self, Error> {
        Ok(Self(self.0.with_radius(radius)?))
    }

    /// The vertices, in the order given.
    pub fn vertices(&self) -> &[SVector<T, N>] {
        self.0.as_slice()
    }

    /// The inflation radius.
    pub fn radius(&self) -> T {
        self.0.radius
    }

    /// The same polyline with capacity `W`; refused if it has more than `W` vertices.
    pub fn to_capacity<const W: usize>(self) -> Result<Polyline<T, N, W>, OutlineError> {
        Ok(Polyline(self.0.to_capacity()?))
    }

    pub(crate) fn translate(&mut self, delta: &SVector<T, N>) {
        self.0.translate(delta);
    }
}

/// The pieces of [`Shape::pieces`](crate::task::Shape::pieces): the shape
/// itself if it fits capacity `W`, else its outline cut into polylines.
#[derive(Clone, Debug)]
pub struct Pieces<T: Real, const N: usize, const V: usize, const W: usize> {
    whole: Option<crate::task::Shape<T, N, W>>,
    outline: Vertices<T, N, V>,
    edges: usize,
    next: usize,
}

impl<T: Real, const N: usize, const V: usize, const W: usize> Pieces<T, N, V, W> {
    pub(crate) fn new(shape: crate::task::Shape<T, N, V>) -> Self {
        use crate::task::Shape;
        let (outline, edges) = match shape {
            Shape::Polygon(p) => (p.0, p.0.len as usize),
            Shape::Polyline(l) => (l.0, l.0.len as usize - 1),
            _ => (Vertices::empty(), 0),
        };
        match shape.to_capacity::<W>() {
            Ok(whole) => Self {
                whole: Some(whole),
                outline,
                edges: 0,
                next: 0,
            },
            Err(_) => Self {
                whole: None,
                outline,
                edges,
                next: 0,
            },
        }
    }
}

impl<T: Real, const N: usize, const V: usize> Vertices<T, N, V> {
    fn empty() -> Self {
        Self {
            points: [SVector::zeros(); V],
            radius: T::zero(),
            len: 0,
        }
    }
}

impl<T: Real, const N: usize, const V: usize, const W: usize> Iterator for Pieces<T, N, V, W> {
    type Item = crate::task::Shape<T, N, W>;

    fn next(&mut self) -> Option<Self::Item> {
        if let Some(whole) = self.whole.take() {
            return Some(whole);
        }
        // Each piece takes up to W − 1 edges (W vertices), sharing its end
        // vertex with the next piece's start.
        let per = W.checked_sub(1).filter(|&k| k > 0)?;
        if self.next >= self.edges {
            return None;
        }
        let end = (self.next + per).min(self.edges);
        let n = self.outline.len as usize;
        let mut buf = [SVector::zeros(); W];
        for (slot, i) in buf.iter_mut().zip(self.next..=end) {
            *slot = self.outline.points[i % n];
        }
        let count = end - self.next + 1;
        self.next = end;
        let line = Polyline::<T, N, W>::from_vertices(&buf[..count])
            .ok()?
            .with_radius(self.outline.radius)
            .ok()?;
        Some(crate::task::Shape::Polyline(line))
    }
}
