//! Obstacle shapes and their closest points: what the distance task σ1 is
//! measured to (the paper's future work: obstacles that are not points).

use nalgebra::SVector;

use crate::error::{Error, Param};
use crate::limits::{check, check_vector};
use crate::names::names;
use crate::real::{Real, norm, tolerance};
use crate::task::outline::{
    DEFAULT_VERTICES, OutlineError, Pieces, Polygon, Polyline, nearest_on_polygon,
    nearest_on_polyline,
};

/// The closest point of a shape to the robot, and what the distance task needs from it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Nearest<T: Real, const N: usize> {
    /// σ1: the signed distance from the robot to the shape's surface
    /// (negative inside a polygon or circle, or within an inflation radius).
    pub clearance: T,
    /// The outward unit normal r̂ at the robot, the gradient of σ1 (eq. 13);
    /// `None` where it is undefined (the robot exactly on a point obstacle, a
    /// segment, a polyline, or the centre of a circle).
    pub normal: Option<SVector<T, N>>,
    /// The point of the shape's surface nearest the robot.
    pub point: SVector<T, N>,
    /// The distance from the robot to the shape's reference point and the
    /// shape's radius around it, which define `rng` in eq. (18): the centre
    /// and radius of a circle; the nearest point of the outline and its
    /// inflation radius otherwise.
    pub reach: (T, T),
}

/// The closest point to `p` on the segment `[a, b]`.
pub(crate) fn closest_on_segment<T: Real, const N: usize>(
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

/// What an obstacle task keeps its distance from; `V` is the vertex capacity
/// of its outlines (see [`outline`](crate::task::outline) for the memory it costs).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Shape<T: Real, const N: usize, const V: usize = DEFAULT_VERTICES> {
    /// A disc of `radius ≥ 0` (0: the paper's point obstacle).
    Circle {
        /// The centre `p_o`.
        centre: SVector<T, N>,
        /// The radius `R`.
        radius: T,
    },
    /// A line segment (a wall); inflated, it becomes a two-point [`Polyline`].
    Segment {
        /// One end.
        a: SVector<T, N>,
        /// The other end.
        b: SVector<T, N>,
    },
    /// A simple polygon, convex or concave (a box, a room's furniture).
    Polygon(Polygon<T, N, V>),
    /// An open chain of segments (a wall with corners).
    Polyline(Polyline<T, N, V>),
}

/// Which kind of [`Shape`], without its geometry: what `shape = "..."` names.
///
/// # Example
/// ```
/// use nsb_core::task::ShapeKind;
/// assert_eq!("segment".parse::<ShapeKind>(), Ok(ShapeKind::Segment));
/// assert_eq!(ShapeKind::ALL.len(), 4);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ShapeKind {
    /// [`Shape::Circle`] (radius 0: the paper's point).
    Circle,
    /// [`Shape::Segment`].
    Segment,
    /// [`Shape::Polygon`].
    Polygon,
    /// [`Shape::Polyline`].
    Polyline,
}

names!(ShapeKind, "obstacle shape", [
    Circle => "circle",
    Segment => "segment",
    Polygon => "polygon",
    Polyline => "polyline",
]);

impl<T: Real, const N: usize> Shape<T, N> {
    /// A circle ([`Shape::new_circle`] with the default capacity).
    pub fn circle(centre: SVector<T, N>, radius: T) -> Result<Self, Error> {
        Self::new_circle(centre, radius)
    }

    /// A segment ([`Shape::new_segment`] with the default capacity).
    ///
    /// # Example
    /// ```
    /// use nsb_core::{Error, task::Shape};
    /// use nsb_core::nalgebra::Vector2;
    /// let p = Vector2::new(1.0, 2.0);
    /// assert_eq!(Shape::segment(p, p), Err(Error::CoincidentEnds));
    /// ```
    pub fn segment(a: SVector<T, N>, b: SVector<T, N>) -> Result<Self, Error> {
        Self::new_segment(a, b)
    }
}

impl<T: Real, const N: usize, const V: usize> Shape<T, N, V> {
    /// A circle, checking the centre and the radius `≥ 0` against their bounds.
    pub fn new_circle(centre: SVector<T, N>, radius: T) -> Result<Self, Error> {
        Ok(Shape::Circle {
            centre: check_vector(centre, Param::Position)?,
            radius: check(radius, Param::Radius)?,
        })
    }

    /// A segment from `a` to `b`, two distinct points within bounds (a
    /// segment of no length is a point: use a circle of radius 0).
    pub fn new_segment(a: SVector<T, N>, b: SVector<T, N>) -> Result<Self, Error> {
        let (a, b) = (
            check_vector(a, Param::Position)?,
            check_vector(b, Param::Position)?,
        );
        if a == b {
            return Err(Error::CoincidentEnds);
        }
        Ok(Shape::Segment { a, b })
    }

    /// The same shape inflated by `radius ≥ 0` more: a circle's radius
    /// grows, an outline's radius grows, a segment becomes a two-point
    /// [`Polyline`] of that radius (a capsule). Inflating by the robot's own
    /// radius lets `d` and `thr` stay clearances between the two surfaces.
    ///
    /// # Example
    /// ```
    /// use nsb_core::task::Shape;
    /// use nsb_core::nalgebra::Vector2;
    /// let wall = Shape::segment(Vector2::new(0.0, 0.0), Vector2::new(4.0, 0.0)).unwrap();
    /// let fat = wall.inflated(0.5).unwrap();
    /// assert_eq!(fat.radius(), 0.5);
    /// assert_eq!(fat.nearest(&Vector2::new(2.0, 3.0)).clearance, 2.5);
    /// ```
    pub fn inflated(self, radius: T) -> Result<Self, Error> {
        let radius = check(radius, Param::Radius)?;
        let grown = check(self.radius() + radius, Param::Radius)?;
        Ok(match self {
            Shape::Circle { centre, .. } => Shape::Circle {
                centre,
                radius: grown,
            },
            Shape::Segment { .. } if radius == T::zero() => self,
            Shape::Segment { a, b } => Shape::Polyline(
                Polyline::from_vertices(&[a, b])
                    .map_err(|_| Error::CapacityExceeded { capacity: V })?
                    .with_radius(grown)?,
            ),
            Shape::Polygon(p) => Shape::Polygon(p.with_radius(grown)?),
            Shape::Polyline(l) => Shape::Polyline(l.with_radius(grown)?),
        })
    }

    /// The radius the shape is inflated by: a circle's radius, an outline's
    /// inflation, 0 for a segment.
    pub fn radius(&self) -> T {
        match self {
            Shape::Circle { radius, .. } => *radius,
            Shape::Segment { .. } => T::zero(),
            Shape::Polygon(p) => p.radius(),
            Shape::Polyline(l) => l.radius(),
        }
    }

    /// The shape's kind (its name in scenario files and Python).
    pub fn kind(&self) -> ShapeKind {
        match self {
            Shape::Circle { .. } => ShapeKind::Circle,
            Shape::Segment { .. } => ShapeKind::Segment,
            Shape::Polygon(_) => ShapeKind::Polygon,
            Shape::Polyline(_) => ShapeKind::Polyline,
        }
    }

    /// The vertices of a polygon or polyline; empty for a circle or a segment.
    pub fn outline(&self) -> &[SVector<T, N>] {
        match self {
            Shape::Circle { .. } | Shape::Segment { .. } => &[],
            Shape::Polygon(p) => p.vertices(),
            Shape::Polyline(l) => l.vertices(),
        }
    }

    /// The same shape with vertex capacity `W` (refused if its outline has
    /// more than `W` vertices).
    pub fn to_capacity<const W: usize>(self) -> Result<Shape<T, N, W>, OutlineError> {
        Ok(match self {
            Shape::Circle { centre, radius } => Shape::Circle { centre, radius },
            Shape::Segment { a, b } => Shape::Segment { a, b },
            Shape::Polygon(p) => Shape::Polygon(p.to_capacity()?),
            Shape::Polyline(l) => Shape::Polyline(l.to_capacity()?),
        })
    }

    /// The shape in pieces of capacity `W` with the same distance from every
    /// point outside it: the shape itself if it fits, else its outline cut
    /// into polylines of up to `W` vertices (`W ≥ 2`) with its radius. The
    /// pieces of a polygon have no inside: use them where robots stay out
    /// (a swarm's static obstacles of a smaller capacity).
    ///
    /// # Example
    /// ```
    /// use nsb_core::task::{Polygon, Shape};
    /// use nsb_core::nalgebra::Vector2;
    /// let ring: Vec<_> = (0..64)
    ///     .map(|k| { let a = k as f64 * std::f64::consts::TAU / 64.0; Vector2::new(a.cos(), a.sin()) })
    ///     .collect();
    /// let big = Shape::Polygon(Polygon::<f64, 2, 64>::from_vertices(&ring).unwrap());
    /// let pieces: Vec<Shape<f64, 2>> = big.pieces().collect();
    /// assert_eq!(pieces.len(), 10); // 64 edges, 7 a piece
    /// let p = Vector2::new(3.0, 0.5);
    /// let nearest = pieces.iter().map(|s| s.nearest(&p).clearance).fold(f64::INFINITY, f64::min);
    /// assert!((nearest - big.nearest(&p).clearance).abs() < 1e-12);
    /// ```
    pub fn pieces<const W: usize>(self) -> Pieces<T, N, V, W> {
        Pieces::new(self)
    }

    /// The closest point of the shape to `p`, with σ1 and its gradient.
    ///
    /// Outside a convex shape the distance is differentiable with gradient
    /// the unit vector from the closest point to the robot; that point moves
    /// continuously along the boundary (also around a polygon's corners), so
    /// r̂ never jumps between edges and the task does not chatter there.
    /// Around a concave polygon or a polyline the nearest point can jump
    /// between edges where two are equally near (in a U's notch, on its
    /// axis): r̂ is then either edge's, consistently the first edge listed.
    /// Inside a polygon, σ1 is minus the distance to the nearest edge and r̂
    /// points to it (that edge's outward normal). An inflation radius `r`
    /// subtracts `r` from σ1 and leaves r̂ as it is.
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
            Shape::Polyline(line) => nearest_on_polyline(line, p),
        }
    }

    /// A representative point: a circle's centre, a segment's midpoint, an
    /// outline's vertex mean.
    pub fn centre(&self) -> SVector<T, N> {
        match self {
            Shape::Circle { centre, .. } => *centre,
            Shape::Segment { a, b } => (a + b) * crate::real::lit::<T>(0.5),
            Shape::Polygon(_) | Shape::Polyline(_) => {
                let v = self.outline();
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
            Shape::Polygon(poly) => poly.translate(delta),
            Shape::Polyline(line) => line.translate(delta),
        }
    }
}

pub(crate) fn outside<T: Real, const N: usize>(
    p: &SVector<T, N>,
    c: SVector<T, N>,
) -> Nearest<T, N> {
    let offset = p - c;
    let distance = norm(&offset);
    Nearest {
        clearance: distance,
        normal: (distance > tolerance::<T>()).then(|| offset / distance),
        point: c,
        reach: (distance, T::zero()),
    }
}
