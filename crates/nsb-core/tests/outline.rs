//! Polygons (concave included) and polylines: distances and normals against
//! brute force, the L and the U, inflation, validation, and the memory a task costs.

use approx::assert_relative_eq;
use nsb_core::nalgebra::Vector2;
use nsb_core::prelude::*;
use nsb_core::task::{OutlineError, outline::DEFAULT_VERTICES};
use proptest::prelude::*;

type V = Vector2<f64>;

fn v(x: f64, y: f64) -> V {
    V::new(x, y)
}

/// Brute force: the boundary sampled finely, and the inside decided by
/// winding-angle sum (a method the code does not use).
fn brute(vertices: &[V], closed: bool, p: &V) -> (f64, bool) {
    let n = vertices.len();
    let edges = if closed { n } else { n - 1 };
    let mut best = f64::INFINITY;
    for i in 0..edges {
        let (a, b) = (vertices[i], vertices[(i + 1) % n]);
        for k in 0..=2000 {
            let q = a + (b - a) * (k as f64 / 2000.0);
            best = best.min((p - q).norm());
        }
    }
    let winding: f64 = (0..n)
        .map(|i| {
            let (a, b) = (vertices[i] - p, vertices[(i + 1) % n] - p);
            a.perp(&b).atan2(a.dot(&b))
        })
        .sum();
    (best, closed && winding.abs() > std::f64::consts::PI)
}

/// A star-shaped (so simple), generally concave polygon from radii around a centre.
fn star(radii: &[f64]) -> Vec<V> {
    let n = radii.len();
    radii
        .iter()
        .enumerate()
        .map(|(k, r)| {
            let a = k as f64 * std::f64::consts::TAU / n as f64;
            v(r * a.cos(), r * a.sin())
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, rng_seed: proptest::test_runner::RngSeed::Fixed(12), ..ProptestConfig::default() })]

    #[test]
    fn polygon_distance_inside_and_normal_match_brute_force(
        radii in prop::collection::vec(0.5f64..3.0, 3..=8),
        px in -4.0f64..4.0, py in -4.0f64..4.0, r in 0.0f64..0.5,
    ) {
        let verts = star(&radii);
        let poly = Polygon::new(&verts).unwrap().with_radius(r).unwrap();
        let shape = Shape::Polygon(poly);
        let p = v(px, py);
        let near = shape.nearest(&p);
        let (d, inside) = brute(&verts, true, &p);
        prop_assume!(d > 1e-3);
        let signed = if inside { -d } else { d };
        prop_assert!((near.clearance - (signed - r)).abs() < 1e-4, "{} vs {}", near.clearance, signed - r);
        // The normal is the gradient of σ1: a small step along it raises σ1 by the step.
        let n = near.normal.unwrap();
        let h = 1e-6;
        let ahead = shape.nearest(&(p + n * h)).clearance;
        prop_assert!((ahead - near.clearance - h).abs() < 1e-8 + 1e-3 * h);
        prop_assert!((n.norm() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn polyline_distance_matches_brute_force(
        pts in prop::collection::vec((-3.0f64..3.0, -3.0f64..3.0), 2..=8),
        px in -4.0f64..4.0, py in -4.0f64..4.0,
    ) {
        let verts: Vec<V> = pts.iter().map(|&(x, y)| v(x, y)).collect();
        prop_assume!(verts.windows(2).all(|w| (w[0] - w[1]).norm() > 1e-6));
        let shape = Shape::Polyline(Polyline::new(&verts).unwrap());
        let p = v(px, py);
        let (d, _) = brute(&verts, false, &p);
        let near = shape.nearest(&p);
        prop_assert!((near.clearance - d).abs() < 1e-4);
        prop_assert!(near.clearance >= 0.0);
        prop_assert!((near.point - p).norm() - near.clearance < 1e-9);
    }
}

fn l_shape() -> Shape<f64, 2> {
    let l = [
        (0.0, 0.0),
        (2.0, 0.0),
        (2.0, 1.0),
        (1.0, 1.0),
        (1.0, 2.0),
        (0.0, 2.0),
    ];
    Shape::Polygon(Polygon::new(&l.map(|(x, y)| v(x, y))).unwrap())
}

#[test]
fn an_l_is_measured_from_its_inner_corner() {
    let s = l_shape();
    // In the crook, above the foot's top edge.
    let n = s.nearest(&v(1.5, 1.3));
    assert_relative_eq!(n.clearance, 0.3, epsilon = 1e-12);
    assert_relative_eq!(n.point, v(1.5, 1.0), epsilon = 1e-12);
    assert_relative_eq!(n.normal.unwrap(), v(0.0, 1.0), epsilon = 1e-12);
    // Inside the foot of the L: nearest edge is the bottom one.
    let n = s.nearest(&v(1.5, 0.2));
    assert_relative_eq!(n.clearance, -0.2, epsilon = 1e-12);
    assert_relative_eq!(n.normal.unwrap(), v(0.0, -1.0), epsilon = 1e-12);
    // Inside, off the reflex corner (1, 1): its distance, pointing to it.
    let n = s.nearest(&v(0.9, 0.9));
    assert_relative_eq!(n.clearance, -0.02_f64.sqrt(), epsilon = 1e-12);
    assert_relative_eq!(n.normal.unwrap(), v(1.0, 1.0).normalize(), epsilon = 1e-12);
    assert_relative_eq!(n.point, v(1.0, 1.0), epsilon = 1e-12);
}

#[test]
fn a_robot_in_a_u_notch_is_outside_and_pushed_from_the_nearest_arm() {
    // A U opening upwards: the notch is x in (1, 2), y > 1.
    let u = [
        (0.0, 0.0),
        (3.0, 0.0),
        (3.0, 3.0),
        (2.0, 3.0),
        (2.0, 1.0),
        (1.0, 1.0),
        (1.0, 3.0),
        (0.0, 3.0),
    ];
    let s = Shape::Polygon(Polygon::new(&u.map(|(x, y)| v(x, y))).unwrap());
    let n = s.nearest(&v(1.2, 2.0));
    assert_relative_eq!(n.clearance, 0.2, epsilon = 1e-12);
    assert_relative_eq!(n.normal.unwrap(), v(1.0, 0.0), epsilon = 1e-12);
    let n = s.nearest(&v(1.5, 1.3));
    assert_relative_eq!(n.clearance, 0.3, epsilon = 1e-12);
    assert_relative_eq!(n.normal.unwrap(), v(0.0, 1.0), epsilon = 1e-12);
    // The same notch as a polyline (no inside): the arms' walls only.
    let line = Polyline::new(&[v(1.0, 3.0), v(1.0, 1.0), v(2.0, 1.0), v(2.0, 3.0)]).unwrap();
    let n = Shape::Polyline(line).nearest(&v(1.5, 0.5));
    assert_relative_eq!(n.clearance, 0.5, epsilon = 1e-12);
    assert_relative_eq!(n.normal.unwrap(), v(0.0, -1.0), epsilon = 1e-12);
}

#[test]
fn inflation_shifts_every_shape_by_its_radius() {
    let p = v(5.0, 0.5);
    let base = [
        Shape::circle(v(0.0, 0.0), 1.0).unwrap(),
        Shape::segment(v(0.0, -1.0), v(0.0, 1.0)).unwrap(),
        l_shape(),
        Shape::Polyline(Polyline::new(&[v(0.0, -1.0), v(0.0, 1.0), v(-1.0, 2.0)]).unwrap()),
    ];
    for s in base {
        let fat = s.inflated(0.25).unwrap();
        let (a, b) = (s.nearest(&p), fat.nearest(&p));
        assert_relative_eq!(b.clearance, a.clearance - 0.25, epsilon = 1e-12);
        assert_relative_eq!(b.normal.unwrap(), a.normal.unwrap(), epsilon = 1e-12);
        assert_eq!(fat.radius(), s.radius() + 0.25);
        assert_eq!(b.reach.0 - b.reach.1, b.clearance);
    }
    assert!(l_shape().inflated(-1.0).is_err());
    assert!(l_shape().inflated(f64::NAN).is_err());
}

#[test]
fn a_64_point_circle_outline_fits_a_capacity_of_64() {
    let circle = star(&[1.0; 64]);
    assert_eq!(
        Polygon::new(&circle),
        Err(OutlineError::TooManyVertices {
            given: 64,
            capacity: DEFAULT_VERTICES
        })
    );
    let poly = Polygon::<f64, 2, 64>::from_vertices(&circle).unwrap();
    let o: Obstacle<f64, 2, 64> = Obstacle::polygon(poly, 0.5, 1.0).unwrap();
    let near = o.shape().nearest(&v(3.0, 0.0));
    assert_relative_eq!(near.clearance, 2.0, epsilon = 1e-12);
}

#[test]
fn bad_outlines_say_what_is_wrong() {
    let tri = [v(0.0, 0.0), v(1.0, 0.0)];
    assert_eq!(
        Polygon::new(&tri),
        Err(OutlineError::TooFewVertices { given: 2, least: 3 })
    );
    assert_eq!(
        Polyline::new(&tri[..1]),
        Err(OutlineError::TooFewVertices { given: 1, least: 2 })
    );
    let repeat = [v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(1.0, 0.0)];
    assert_eq!(
        Polygon::new(&repeat),
        Err(OutlineError::CoincidentVertices {
            first: 1,
            second: 3
        })
    );
    assert_eq!(
        Polyline::new(&[v(0.0, 0.0), v(1.0, 0.0), v(1.0, 0.0)]),
        Err(OutlineError::CoincidentVertices {
            first: 1,
            second: 2
        })
    );
    // A polyline may come back on itself; a polygon may not touch itself.
    assert!(Polyline::new(&[v(0.0, 0.0), v(2.0, 0.0), v(1.0, 1.0), v(1.0, -1.0)]).is_ok());
    let touching = [
        v(0.0, 0.0),
        v(4.0, 0.0),
        v(4.0, 4.0),
        v(2.0, 0.0),
        v(0.0, 4.0),
    ];
    let err = Polygon::new(&touching).unwrap_err();
    assert!(
        matches!(err, OutlineError::SelfIntersecting { .. }),
        "{err:?}"
    );
    assert!(err.to_string().contains("simple"), "{err}");
    let spike = [v(0.0, 0.0), v(2.0, 0.0), v(1.0, 0.0), v(1.0, 1.0)];
    assert!(matches!(
        Polygon::new(&spike),
        Err(OutlineError::SelfIntersecting { .. })
    ));
    // Collinear vertices along an edge are fine.
    assert!(Polygon::new(&[v(0.0, 0.0), v(1.0, 0.0), v(2.0, 0.0), v(2.0, 1.0)]).is_ok());
}

#[test]
fn memory_per_task_is_unchanged_at_the_default_capacity_up_to_the_radius() {
    // 240 bytes before outlines had a radius and polylines existed; the
    // radius adds one f64. A swarm robot holds 12 of these.
    assert_eq!(size_of::<Builtin<f64, 2>>(), 248);
    assert!(size_of::<Builtin<f32, 2>>() <= 128);
    assert!(size_of::<Builtin<f64, 2, 64>>() > 1024);
}
