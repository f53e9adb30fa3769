//! Outlines of obstacle shapes and of their offset zones (σ < d, σ < thr) as
//! closed polylines, for the plots (the SVG figures and Python's `nsb.plot`).
//!
//! The set of points within `r` of a convex shape is the convex hull of the
//! discs of radius `r` around its vertices (a segment's two ends, a
//! polygon's corners), so the offset outline is that hull of sampled circles:
//! straight edges shifted out by `r`, joined by round corners. A concave
//! polygon or a polyline of more than two points is traced on a grid
//! instead (marching squares). Offsets are from the inflated surface (σ = offset).

mod contour;

use nsb_core::task::Shape;

/// Points per full circle.
const SAMPLES: usize = 180;

fn circle_points(c: (f64, f64), r: f64) -> Vec<(f64, f64)> {
    (0..=SAMPLES)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / SAMPLES as f64;
            (c.0 + r * a.cos(), c.1 + r * a.sin())
        })
        .collect()
}

/// The convex hull of `points`, counter-clockwise and closed (Andrew's monotone chain).
fn hull(mut points: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    points.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    points.dedup();
    if points.len() < 3 {
        return points;
    }
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut lower: Vec<(f64, f64)> = Vec::new();
    for &p in &points {
        while lower.len() >= 2 && cross(lower[lower.len() - 2], lower[lower.len() - 1], p) <= 0.0 {
            lower.pop();
        }
        lower.push(p);
    }
    let mut upper: Vec<(f64, f64)> = Vec::new();
    for &p in points.iter().rev() {
        while upper.len() >= 2 && cross(upper[upper.len() - 2], upper[upper.len() - 1], p) <= 0.0 {
            upper.pop();
        }
        upper.push(p);
    }
    lower.pop();
    lower.extend(upper);
    lower
}

/// Whether the outline is convex: a segment, a two-point polyline, a convex polygon.
fn convex(shape: &crate::PlanarShape) -> bool {
    let v = shape.outline();
    match shape {
        Shape::Polyline(_) => v.len() <= 2,
        Shape::Polygon(_) => (0..v.len()).all(|i| {
            let (a, b, c) = (v[i], v[(i + 1) % v.len()], v[(i + 2) % v.len()]);
            (b - a).perp(&(c - b)) >= 0.0
        }),
        _ => true,
    }
}

/// The corners of a shape (a circle's centre).
fn corners(shape: &crate::PlanarShape) -> Vec<(f64, f64)> {
    match shape {
        Shape::Circle { centre, .. } => vec![(centre.x, centre.y)],
        Shape::Segment { a, b } => vec![(a.x, a.y), (b.x, b.y)],
        Shape::Polygon(_) | Shape::Polyline(_) => {
            shape.outline().iter().map(|v| (v.x, v.y)).collect()
        }
    }
}

/// The closed outline of the points within `offset ≥ 0` of `shape`'s
/// (inflated) surface; for `offset = 0` and no inflation, the shape itself
/// (a segment: its two ends; a polyline: its vertices, open).
///
/// # Example
/// ```
/// use nsb_scenario::outline::outline;
/// use nsb_core::task::Shape;
/// use nsb_core::nalgebra::Vector2;
/// let wall = Shape::new_segment(Vector2::new(0.0, 0.0), Vector2::new(10.0, 0.0)).unwrap();
/// let zone = outline(&wall, 3.0); // a stadium 16 × 6
/// assert!(zone.iter().all(|&(x, y)| x >= -3.0 - 1e-9 && x <= 13.0 + 1e-9 && y.abs() <= 3.0 + 1e-9));
/// assert_eq!(zone.first(), zone.last());
/// ```
pub fn outline(shape: &crate::PlanarShape, offset: f64) -> Vec<(f64, f64)> {
    if let Shape::Circle { centre, radius } = shape {
        return circle_points((centre.x, centre.y), radius + offset);
    }
    let c = corners(shape);
    let reach = offset + shape.radius();
    if reach <= 0.0 {
        let mut closed = c.clone();
        if matches!(shape, Shape::Polygon(_)) {
            closed.push(c[0]);
        }
        return closed;
    }
    if !convex(shape) {
        return contour::contour(shape, offset);
    }
    let mut h = hull(c.iter().flat_map(|&p| circle_points(p, reach)).collect());
    if let Some(&first) = h.first() {
        h.push(first);
    }
    h
}

/// `points` moved by `delta`.
pub fn shifted(points: &[(f64, f64)], delta: (f64, f64)) -> Vec<(f64, f64)> {
    points
        .iter()
        .map(|&(x, y)| (x + delta.0, y + delta.1))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use nsb_core::nalgebra::Vector2;

    #[test]
    fn offset_outline_of_a_segment_is_at_the_offset_distance() {
        let s = Shape::new_segment(Vector2::new(0.0, 0.0), Vector2::new(10.0, 0.0)).unwrap();
        let o = outline(&s, 2.0);
        for &(x, y) in &o {
            let d = s.nearest(&Vector2::new(x, y)).clearance;
            // Hull chords between samples cut inside by at most r(1 − cos(π/SAMPLES)).
            assert!((d - 2.0).abs() < 2.0 * 2e-4, "({x}, {y}) at {d}");
        }
        let xs = o.iter().map(|p| p.0);
        assert!(xs.clone().fold(f64::INFINITY, f64::min) < -1.99);
        assert!(xs.fold(f64::NEG_INFINITY, f64::max) > 11.99);
    }

    #[test]
    fn a_polygon_outline_at_zero_offset_is_the_polygon_closed() {
        let sq = [
            Vector2::new(0.0, 0.0),
            Vector2::new(1.0, 0.0),
            Vector2::new(1.0, 1.0),
            Vector2::new(0.0, 1.0),
        ];
        let p = Shape::Polygon(nsb_core::task::Polygon::from_vertices(&sq).unwrap());
        let o = outline(&p, 0.0);
        assert_eq!(o.len(), 5);
        assert_eq!(o[0], o[4]);
        for &(x, y) in &outline(&p, 1.0) {
            let d = p.nearest(&Vector2::new(x, y)).clearance;
            assert!((d - 1.0).abs() < 1e-3, "({x}, {y}) at {d}");
        }
    }

    fn l_shape() -> crate::PlanarShape {
        let l = [
            (0.0, 0.0),
            (4.0, 0.0),
            (4.0, 1.0),
            (1.0, 1.0),
            (1.0, 4.0),
            (0.0, 4.0),
        ];
        let v: Vec<_> = l.iter().map(|&(x, y)| Vector2::new(x, y)).collect();
        Shape::Polygon(nsb_core::task::Polygon::from_vertices(&v).unwrap())
    }

    #[test]
    fn a_concave_zone_follows_the_notch_not_the_hull() {
        let l = l_shape();
        let zone = outline(&l, 0.5);
        assert_eq!(zone.first(), zone.last());
        // Cells are under 6.5 / 240 wide: the traced points lie that close to σ = 0.5.
        for &(x, y) in &zone {
            let d = l.nearest(&Vector2::new(x, y)).clearance;
            assert!((d - 0.5).abs() < 0.03, "({x}, {y}) at {d}");
        }
        // It passes through the crook, which a convex hull would span.
        assert!(
            zone.iter()
                .any(|&(x, y)| (x - 1.5).abs() < 0.05 && y > 1.0 && y < 4.0)
        );
        // Inflation counts: a 0.5 radius and offset 0 trace the same zone.
        let fat = l.inflated(0.5).unwrap();
        let same = outline(&fat, 0.0);
        assert_eq!(same.len(), zone.len());
    }

    #[test]
    fn a_polyline_at_zero_offset_is_open() {
        let v = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)].map(|(x, y)| Vector2::new(x, y));
        let p = Shape::Polyline(nsb_core::task::Polyline::from_vertices(&v).unwrap());
        assert_eq!(outline(&p, 0.0), vec![(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)]);
        let zone = outline(&p, 0.2);
        for &(x, y) in &zone {
            let d = p.nearest(&Vector2::new(x, y)).clearance;
            assert!((d - 0.2).abs() < 0.01, "({x}, {y}) at {d}");
        }
    }
}
