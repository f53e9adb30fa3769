//! Outlines of obstacle shapes and of their offset zones (σ < d, σ < thr) as
//! closed polylines, for the plots (the SVG figures and Python's `nsb.plot`).
//!
//! The set of points within `r` of a convex shape is the convex hull of the
//! discs of radius `r` around its vertices (a segment's two ends, a
//! polygon's corners), so the offset outline is that hull of sampled circles:
//! straight edges shifted out by `r`, joined by round corners.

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

/// The closed outline of the points within `offset ≥ 0` of `shape`'s surface;
/// for `offset = 0`, the shape itself (a segment: its two ends).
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
    if offset <= 0.0 {
        let mut closed = c.clone();
        if c.len() > 2 {
            closed.push(c[0]);
        }
        return closed;
    }
    let mut h = hull(c.iter().flat_map(|&p| circle_points(p, offset)).collect());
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
}
