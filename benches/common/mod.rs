//! What the benches share: the two robot positions of the paper's scenario.
//!
//! Included by each bench with `mod common;` (a `benches/*.rs` file is its own crate).

#![allow(dead_code)] // each bench uses its own subset

use nsb::Real;
use nsb::nalgebra::{SVector, Vector2};
use nsb::prelude::*;
use nsb::real::lit;

/// Room for the growth benches' largest count plus the goal.
pub const GROWTH_CAP: usize = 33;
/// The growth benches' obstacle counts.
pub const GROWTH_COUNTS: [usize; 6] = [1, 2, 4, 8, 16, 32];

/// The start position `[0, 0]` cm: σ1 ≈ 20.6 cm, outside the detection zone
/// (thr = 10 cm), so the obstacle task is off and only the goal acts.
pub fn outside<T: Real>() -> SVector<T, 2> {
    Vector2::new(lit(0.0), lit(0.0))
}

/// A point of the paper's NSB run at sample k = 53 (2.65 s): σ1 ≈ 7.88 cm < d
/// and heading at the obstacle, so the avoidance task is on (eq. 16) and the
/// null-space projection of eq. (15) is taken.
pub fn inside<T: Real>() -> SVector<T, 2> {
    Vector2::new(lit(13.21289), lit(-0.99097))
}

/// The growth benches' controller: `obstacles` point obstacles on a circle of
/// radius 5 cm around the robot at the origin (σ = 5 < d = 8), each with
/// [`Rule::Always`] so that every task takes its full path (evaluation,
/// projector, composition) at every step, then the paper's goal.
pub fn growth(scheme: Scheme, obstacles: usize) -> Controller<f64, Builtin<f64, 2>, 2, GROWTH_CAP> {
    let mut c = Controller::new(scheme).with_speed_limit(5.0).unwrap();
    for i in 0..obstacles {
        let angle = std::f64::consts::TAU * (i as f64 + 0.25) / obstacles as f64;
        let centre = Vector2::new(5.0 * angle.cos(), 5.0 * angle.sin());
        let obstacle = Obstacle::point(centre, 8.0, 10.0)
            .unwrap()
            .with_gain(10.0)
            .unwrap()
            .with_rule(Rule::Always);
        c.push(obstacle.into()).unwrap();
    }
    let goal = Goal::new(Vector2::new(40.0, -3.0), 1.0)
        .unwrap()
        .with_max_speed(5.0)
        .unwrap();
    c.push(goal.into()).unwrap();
    c
}
