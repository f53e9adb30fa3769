//! Obstacle points from a planar range scan: a wall, a corner, two robots,
//! max-range and non-finite returns, a full turn's seam.

use std::f64::consts::{PI, TAU};

use approx::assert_relative_eq;
use nsb_core::nalgebra::Vector2;
use nsb_core::scan::{Scan, ScanPoint};

type V = Vector2<f64>;

const BEAMS: usize = 360;
const MAX: f64 = 10.0;

/// A 360-beam full-turn scan from `origin` (heading 0) of a world given as
/// segments: each beam's nearest hit, `MAX` for none (ray–segment by hand).
fn simulate(origin: V, walls: &[(V, V)], discs: &[(V, f64)]) -> Vec<f64> {
    (0..BEAMS)
        .map(|i| {
            let a = -PI + i as f64 * TAU / BEAMS as f64;
            let d = V::new(a.cos(), a.sin());
            let mut best = MAX;
            for &(p, q) in walls {
                let e = q - p;
                let den = d.perp(&e);
                if den.abs() < 1e-12 {
                    continue;
                }
                let w = p - origin;
                let t = w.perp(&e) / den;
                let s = w.perp(&d) / den;
                if t > 0.0 && (0.0..=1.0).contains(&s) {
                    best = best.min(t);
                }
            }
            for &(c, r) in discs {
                let w = origin - c;
                let b = w.dot(&d);
                let disc = b * b - (w.norm_squared() - r * r);
                if disc >= 0.0 {
                    let t = -b - disc.sqrt();
                    if t > 0.0 {
                        best = best.min(t);
                    }
                }
            }
            best
        })
        .collect()
}

fn points(ranges: &[f64], origin: V, gap: f64, k: usize) -> Vec<ScanPoint<f64>> {
    let scan = Scan::new(-PI, TAU / BEAMS as f64, ranges, MAX).unwrap();
    let mut out = vec![ScanPoint::default(); k];
    scan.obstacle_points(&origin, 0.0, gap, &mut out)
        .unwrap()
        .to_vec()
}

#[test]
fn a_wall_gives_its_foot() {
    let origin = V::new(1.0, 2.0);
    let wall = (V::new(-20.0, 5.0), V::new(20.0, 5.0));
    let got = points(&simulate(origin, &[wall], &[]), origin, 0.5, 4);
    assert_eq!(got.len(), 1, "{got:?}");
    assert_relative_eq!(got[0].point, V::new(1.0, 5.0), epsilon = 1e-9);
    assert_relative_eq!(got[0].range, 3.0, epsilon = 1e-9);
}

#[test]
fn a_corner_is_one_cluster_with_the_nearer_wall_s_foot() {
    let origin = V::new(0.0, 0.0);
    let corner = V::new(3.0, 2.0);
    let walls = [(V::new(-20.0, 2.0), corner), (corner, V::new(3.0, -20.0))];
    let got = points(&simulate(origin, &walls, &[]), origin, 0.5, 4);
    assert_eq!(got.len(), 1, "{got:?}");
    assert_relative_eq!(got[0].point, V::new(0.0, 2.0), epsilon = 1e-9);
}

#[test]
fn two_robots_give_two_points_nearest_first() {
    let origin = V::new(0.0, 0.0);
    let discs = [(V::new(4.0, 0.0), 0.5), (V::new(0.0, -2.0), 0.5)];
    let got = points(&simulate(origin, &[], &discs), origin, 0.5, 4);
    assert_eq!(got.len(), 2, "{got:?}");
    assert_relative_eq!(got[0].point, V::new(0.0, -1.5), epsilon = 1e-9);
    assert_relative_eq!(got[1].point, V::new(3.5, 0.0), epsilon = 1e-9);
    // K = 1 keeps the nearer.
    let one = points(&simulate(origin, &[], &discs), origin, 0.5, 1);
    assert_eq!(one, got[..1]);
}

#[test]
fn max_range_nan_and_infinite_returns_are_ignored() {
    let mut ranges = vec![MAX; BEAMS];
    assert!(points(&ranges, V::zeros(), 0.5, 4).is_empty());
    ranges[10] = f64::NAN;
    ranges[20] = f64::INFINITY;
    ranges[30] = f64::NEG_INFINITY;
    ranges[40] = -1.0;
    ranges[50] = MAX + 1.0;
    assert!(points(&ranges, V::zeros(), 0.5, 4).is_empty());
    ranges[180] = 2.0; // beam 180 points along +x
    let got = points(&ranges, V::zeros(), 0.5, 4);
    assert_eq!(got.len(), 1);
    assert_eq!(got[0].beam, 180);
    assert_relative_eq!(got[0].point, V::new(2.0, 0.0), epsilon = 1e-12);
    // range_min drops short returns.
    let scan = Scan::new(-PI, TAU / BEAMS as f64, &ranges, MAX)
        .unwrap()
        .with_range_min(2.5)
        .unwrap();
    let mut out = [ScanPoint::default(); 2];
    assert!(
        scan.obstacle_points(&V::zeros(), 0.0, 0.5, &mut out)
            .unwrap()
            .is_empty()
    );
}

#[test]
fn a_full_turn_joins_the_cluster_across_its_seam() {
    // A wall behind the robot (−x), seen by the first and last beams.
    let origin = V::new(0.0, 0.0);
    let wall = (V::new(-3.0, -20.0), V::new(-3.0, 20.0));
    let got = points(&simulate(origin, &[wall], &[]), origin, 0.5, 4);
    assert_eq!(got.len(), 1, "{got:?}");
    assert_relative_eq!(got[0].point, V::new(-3.0, 0.0), epsilon = 1e-9);
}

#[test]
fn the_pose_moves_and_turns_the_points() {
    let ranges = [2.0];
    let scan = Scan::new(0.0, 0.1, &ranges, MAX).unwrap();
    let mut out = [ScanPoint::default(); 1];
    let got = scan
        .obstacle_points(&V::new(1.0, 1.0), PI / 2.0, 0.5, &mut out)
        .unwrap();
    assert_relative_eq!(got[0].point, V::new(1.0, 3.0), epsilon = 1e-12);
}

#[test]
fn bad_scan_parameters_are_refused() {
    let r = [1.0];
    assert!(Scan::new(0.0, 0.0, &r, MAX).is_err());
    assert!(Scan::new(f64::NAN, 0.1, &r, MAX).is_err());
    assert!(Scan::new(0.0, 0.1, &r, 0.0).is_err());
    assert!(
        Scan::new(0.0, 0.1, &r, MAX)
            .unwrap()
            .with_range_min(MAX)
            .is_err()
    );
    let mut out = [ScanPoint::default(); 1];
    let scan = Scan::new(0.0, 0.1, &r, MAX).unwrap();
    assert!(
        scan.obstacle_points(&V::zeros(), 0.0, 0.0, &mut out)
            .is_err()
    );
}
